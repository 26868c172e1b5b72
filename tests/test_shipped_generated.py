"""The shipped generated code (brakelab/generated/, brakelab.codegen.SHIPPED) is what the
derivations give today: every file's key is current (an edit of a source its key covers
makes it a miss, so it must be shipped again: tools/ship_generated.py) and re-deriving
its builder here gives the same values, names and functions (equal at random arguments
to rounding: the printed text depends on whether the derivation came from its pickle).
Without these, a fresh install could load code that the sources no longer derive."""

import importlib
import importlib.util
from pathlib import Path

import pytest

from brakelab import codegen

FILES = sorted(codegen.SHIPPED.glob("*.gen"))
TOOL = Path(__file__).resolve().parents[1] / "tools" / "ship_generated.py"


def built_from(file):
    """tools/ship_generated.py's ``built_from`` (the builder of a shipped file)."""
    spec = importlib.util.spec_from_file_location("ship_generated", TOOL)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.built_from(file)


def test_the_shipped_models_are_shipped():
    # the derivations a fresh reproduce, chapter or default command needs first: the
    # two-lever drum's, the multibody drum's and disc's variants the report runs, paper A's car
    names = {f.name.rsplit("_", 1)[0] for f in FILES}
    for stem in (
        "brakelab_numeric_drum_brake__generated",
        "brakelab_numeric_drum_brake_mbs__generated_variant",
        "brakelab_numeric_disc_brake_mbs__generated",
        "brakelab_numeric_car_generated",
        "brakelab_numeric_car_compiled_scalar_functions",  # the slider panels' kernels
    ):
        assert stem in names, stem


def test_the_variants_a_student_tries_first_are_shipped():
    # tools/ship_generated.py's VARIANTS (one --set away from a multibody model's
    # defaults): each has a current shipped file, so its first run derives nothing
    spec = importlib.util.spec_from_file_location("ship_generated", TOOL)
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert (
        "brakelab.numeric.drum_brake_mbs",
        "_generated_variant",
        ((True, 4, True), False),
    ) in tool.VARIANTS
    for module, name, args in tool.VARIANTS:
        wrapper = getattr(importlib.import_module(module), name)
        path = codegen.shipped_path(wrapper.__wrapped__, args)
        assert path is not None and path.is_file(), (module, name, args)


def _same(shipped, built, rng, where="RESULT"):
    """The two results alike: plain values equal, functions equal at random arguments."""
    import numpy as np

    if isinstance(shipped, dict):
        assert shipped.keys() == built.keys(), where
        for k in shipped:
            _same(shipped[k], built[k], rng, f"{where}[{k!r}]")
    elif isinstance(shipped, tuple | list) and not callable(shipped):
        assert len(shipped) == len(built), where
        for i, (a, b) in enumerate(zip(shipped, built, strict=True)):
            _same(a, b, rng, f"{where}[{i}]")
    elif callable(shipped):
        assert shipped.args == built.args and shipped.__name__ == built.__name__, where
        for _ in range(3):
            x = rng.uniform(0.5, 1.5, len(shipped.args))
            try:
                a = np.asarray(shipped(*x), float)
            except (ValueError, ZeroDivisionError, OverflowError) as e:
                with pytest.raises(type(e)):
                    built(*x)
                continue
            b = np.asarray(built(*x), float)
            # the same expressions, printed after or before a pickle of the derivation
            # (sympy distributes a rational over a sum when it rebuilds one: (R_i + R_o)/2
            # or R_i/2 + R_o/2): they differ by rounding, amplified by cancellation
            np.testing.assert_allclose(a, b, rtol=1e-8, atol=1e-10, err_msg=where)
    else:
        assert shipped == built, where


@pytest.mark.slow
@pytest.mark.parametrize("file", FILES, ids=[f.stem for f in FILES])
def test_shipped_file_is_current_and_rederives(file):
    import numpy as np

    builder, args = built_from(file)
    assert codegen.shipped_path(builder, args) == file, "stale: run tools/ship_generated.py"
    _same(codegen._load(file), builder(*args), np.random.default_rng(0))


def test_a_fresh_install_loads_the_shipped_code_without_sympy(tmp_path):
    # an empty cache folder: the two-lever drum's right-hand side comes from the shipped
    # file, and sympy is never imported
    import json
    import os
    import subprocess
    import sys

    probe = (
        "import json, sys\nfrom brakelab.numeric import drum_brake as D\nf, jf = D._fused()\n"
        "print(json.dumps({'sympy': 'sympy' in sys.modules, 'file': f.__code__.co_filename}))"
    )
    env = {**os.environ, "BRAKELAB_CACHE": str(tmp_path)}
    env.pop("BRAKELAB_SHIPPED", None)
    p = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, env=env, timeout=600
    )
    assert p.returncode == 0, p.stderr[-3000:]
    got = json.loads(p.stdout.strip().splitlines()[-1])
    assert not got["sympy"]
    assert got["file"].startswith(str(codegen.SHIPPED))
