"""The generated-code cache (brakelab.codegen.generated), the results cache
(brakelab.cache.results) and the panels' static figure (brakelab.widgets.panel)."""

import base64
import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from brakelab import cache, codegen

# a fresh process: the drum brake's generated functions, whether sympy was imported, one
# value of the fused right-hand side, and the file the functions came from
_PROBE = textwrap.dedent("""
    import json, sys
    from brakelab.numeric import drum_brake as D
    f, jf = D._fused()
    p = D.case("table4")
    st = D.static_state(p)
    extra = (*D._sym_values(p, st["F_s0"]), p["k"], p["n"], p["d_max"], p["p_max"], D.rise(p))
    y = [0.1, 1e-3, 1e-3, 70.0, 0.01, -0.01]
    print(json.dumps({"sympy": "sympy" in sys.modules, "value": list(f(0.2, *y, *extra)),
                      "file": f.__code__.co_filename, "name": f.__name__,
                      "args": list(f.args)[:3], "doc": f.__doc__.splitlines()[0]}))
""")


def _probe(cache_dir):
    # the cache alone: not the shipped code (brakelab.codegen.SHIPPED), which would
    # serve the cold process
    env = {**os.environ, "BRAKELAB_CACHE": str(cache_dir), "BRAKELAB_SHIPPED": "off"}
    p = subprocess.run(
        [sys.executable, "-c", _PROBE], capture_output=True, text=True, env=env, timeout=600
    )
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.mark.full  # derives and lambdifies the drum brake in a fresh cache, in a new
#                    process (over a minute on 2 cores)
def test_warm_process_imports_generated_source_without_sympy(tmp_path):
    cold = _probe(tmp_path)
    assert cold["sympy"]  # built: derived and lambdified
    files = sorted((tmp_path / "generated").glob("brakelab_numeric_drum_brake__fused_*.py"))
    assert len(files) == 1
    warm = _probe(tmp_path)
    assert not warm["sympy"]  # loaded: sympy never imported
    assert warm["file"] == str(files[0])
    assert warm["value"] == cold["value"]  # the same function, bit for bit
    assert (
        (warm["name"], warm["args"], warm["doc"])
        == (cold["name"], cold["args"], cold["doc"])
        == (
            "drum_brake_rhs",
            ["t", "phi", "theta_1"],
            "Accelerations and braking torque of the drum brake.",
        )
    )
    # a broken file is not used: the functions are built again and the file rewritten
    files[0].write_text("this is not python")
    again = _probe(tmp_path)
    assert again["sympy"] and again["value"] == cold["value"]
    assert "RESULT" in files[0].read_text()


def test_generated_module_round_trip(tmp_path):
    # every kind of value a builder returns: functions (numpy and math), nested dicts,
    # tuples, plain values; nan in the generated source
    import sympy as sp

    x, y = sp.symbols("x y")
    f = codegen.numeric_function(
        sp.Piecewise((x, x > 0), (sp.nan, True)) + sp.sqrt(y), [x, y], "probe_np"
    )
    h = codegen.numeric_function(sp.sin(x), [x], "probe_np_sin")
    g = codegen.numeric_function([sp.sin(x) * y, y**2], [x, y], "probe_math", modules="math")
    out = {"f": f, "pair": (g, "label"), "n": 3, "h": h}
    path = tmp_path / "probe.py"
    codegen._store(path, out, "probe")
    back = codegen._load(path)
    assert back["n"] == 3 and back["pair"][1] == "label"
    assert back["f"].__name__ == "probe_np" and back["f"].args == ("x", "y")
    xs = np.array([-1.0, 2.0])
    np.testing.assert_array_equal(np.isnan(back["f"](xs, 4.0)), [True, False])
    assert back["f"](2.0, 4.0) == f(2.0, 4.0) == 4.0
    assert list(back["pair"][0](0.5, 3.0)) == list(g(0.5, 3.0))
    # both use sin, one from math, one from numpy: each loaded function keeps its own, so
    # its source and imports (what a compiled solver's key is made from) are the built one's
    import math

    assert back["pair"][0].__globals__["sin"] is math.sin
    assert back["h"].__globals__["sin"] is np.sin
    for built, loaded in ((f, back["f"]), (g, back["pair"][0]), (h, back["h"])):
        assert codegen.function_source(loaded, "_c") == codegen.function_source(built, "_c")


def test_results_cache_hits_and_keys(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    calls = []

    @cache.results
    def heavy(a, b=2.0, **kw):
        calls.append((a, b))
        return {"sum": np.array([a + b])}

    r1 = heavy(1.0)
    r2 = heavy(1.0, b=2)  # the same inputs, passed another way: loaded
    assert calls == [(1.0, 2.0)] and r1["sum"][0] == r2["sum"][0] == 3.0
    r2["sum"][0] = -1  # a caller's change does not reach the cache
    assert heavy(1, 2.0)["sum"][0] == 3.0 and len(calls) == 1
    heavy(1.0, b=2.5)
    heavy(1.0, extra="x")
    assert len(calls) == 3  # other inputs: computed
    monkeypatch.setenv("BRAKELAB_RESULTS", "off")
    heavy(1.0)
    assert len(calls) == 4  # switched off: computed


def test_results_cache_skips_what_it_cannot_key(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)
    calls = []

    @cache.results
    def f(x):
        calls.append(x)
        return 1

    f(object())
    f(object())
    assert len(calls) == 2
    with pytest.raises(cache.Unhashable):
        cache.fingerprint({1: object()})


@pytest.mark.parametrize("make", ["drum", "disc", "car", "closed_form"])
def test_panel_shows_its_figure_without_a_kernel(make):
    from PIL import Image

    from brakelab.widgets import brakes as WB
    from brakelab.widgets import car as WC
    from brakelab.widgets import closed_form as WF
    from brakelab.widgets.panel import STATIC_TEXT

    w = {
        "drum": WB.drum_widget,
        "disc": WB.disc_widget,
        "car": WC.explorer,
        "closed_form": WF.explorer,
    }[make]()
    data = w._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in data  # live with a kernel
    assert data["text/plain"] == STATIC_TEXT  # not the widget repr
    import io

    img = Image.open(io.BytesIO(base64.b64decode(data["image/png"])))
    assert img.format == "PNG" and img.size[0] > 400 and img.size[1] > 200
    assert len(set(np.asarray(img.convert("L")).ravel().tolist())) > 10  # a drawing
