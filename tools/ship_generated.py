"""Write the shipped generated code (``brakelab/generated/``, :data:`brakelab.codegen.SHIPPED`).

    BRAKELAB_CACHE=$(mktemp -d) .venv/bin/brakelab reproduce --out build/reproduction
    BRAKELAB_CACHE=<that folder> .venv/bin/python tools/ship_generated.py

Every call of brakelab's builders whose generated module the cache holds (what a cold
reproduction, and anything else run in that cache, built) is shipped, and so is every
call of :data:`VARIANTS` (built here first if the cache lacks it: the multibody variants
a student tries first, one switch away from the defaults, so that their first run derives
nothing): its module copied under its shipped key (without the sympy and Python versions;
built again first where the sources changed since); shipped files that are no longer
current are removed.
``tests/test_shipped_generated.py`` re-derives each shipped file and compares.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

from brakelab import codegen

#: (module, builder, arguments) shipped besides what the cache holds: the multibody
#: models' variants one ``--set`` away from their defaults that the report does not run,
#: and the car's compiled path.
#: The drum (bushings, n_c, armature) at Table 4's defaults (on, 5, armature): another
#: contact count 1-9 (9: the count of the data file's convergence note), the shoes without
#: bushings; the disc (bushings, n_c, levercam, armature) at (on, 6, on, armature):
#: without the lever-cam, without the bushings. Each costs a derivation here (seconds to a
#: minute), none at run time.
VARIANTS = (
    *(
        ("brakelab.numeric.drum_brake_mbs", "_generated_variant", ((True, n, True), False))
        for n in range(1, 10)
        if n != 5
    ),
    ("brakelab.numeric.drum_brake_mbs", "_generated_variant", ((False, 5, True), False)),
    ("brakelab.numeric.disc_brake_mbs", "_generated", ((True, 6, False, True),)),
    ("brakelab.numeric.disc_brake_mbs", "_generated", ((False, 6, True, True),)),
    # paper A's car on its compiled path, which the report does not take (scipy's is
    # repaid there) but the slider panels do (built beside them: brakelab.numeric.
    # car_compiled.build_beside), so that building it derives nothing
    *(
        ("brakelab.numeric.car_compiled", "scalar_functions", (system,))
        for system in ("standard", "steady")
    ),
)


def build_variants() -> None:
    """Build every call of :data:`VARIANTS` that the cache lacks into the cache (derived,
    not loaded from the shipped code: the scan below ships what the cache holds)."""
    import os

    old = os.environ.get("BRAKELAB_SHIPPED")
    os.environ["BRAKELAB_SHIPPED"] = "off"
    try:
        for module, name, args in VARIANTS:
            wrapper = getattr(importlib.import_module(module), name)
            if not wrapper.path(*args).is_file():
                wrapper(*args)
                print(f"built {module}.{name}{args!r}")
    finally:
        if old is None:
            os.environ.pop("BRAKELAB_SHIPPED")
        else:
            os.environ["BRAKELAB_SHIPPED"] = old


def built_from(file: Path) -> tuple:
    """``(builder, args)`` of a generated file (:func:`brakelab.codegen.header`), the
    builder undecorated. Here, not in the package: importing a module by the name a file
    holds would make brakelab's cache keys read the whole package (brakelab.fingerprint)."""
    module, name, args = codegen.header(file)
    wrapper = getattr(importlib.import_module(module), name)
    return getattr(wrapper, "__wrapped__", wrapper), args


def current(file: Path) -> bool:
    """Is the shipped ``file`` still what its builder's sources key? (A build loads such a
    file instead of storing it in the cache, so the scan above does not see it: it is kept,
    not removed.)"""
    try:
        builder, args = built_from(file)
    except Exception:  # noqa: BLE001 - not a generated file, or its builder is gone
        return False
    ship = codegen.shipped_path(builder, args)
    return ship is not None and ship.name == file.name


def main() -> int:
    src = codegen.generated_dir()
    if src is None or not src.is_dir():
        print(f"no generated code in the cache folder {src}", file=sys.stderr)
        return 2
    codegen.SHIPPED.mkdir(exist_ok=True)
    build_variants()
    keep, done = set(), set()
    for f in sorted(src.glob("brakelab_*.py")):
        builder, args = built_from(f)
        wrapper = getattr(sys.modules[builder.__module__], builder.__name__)
        if wrapper.path(*args) != f:  # built by older sources: derived again, here
            wrapper(*args)
            f = wrapper.path(*args)
            if f.name in done or not f.is_file():
                continue
        done.add(f.name)
        dest = codegen.shipped_path(builder, args)
        if dest.name in keep:
            continue
        # the file names the key it is stored under (codegen._load refuses another): the
        # shipped key here, the cache's key again when codegen copies it into a cache
        text = f.read_text().replace(f"KEY = {f.stem!r}", f"KEY = {dest.stem!r}", 1)
        dest.write_text(text)
        keep.add(dest.name)
        print(f"shipped {dest.name}")
    for f in codegen.SHIPPED.glob("*.gen"):
        if f.name not in keep and not current(f):
            f.unlink()
            print(f"removed {f.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
