"""Write the shipped generated code (``brakelab/generated/``, :data:`brakelab.codegen.SHIPPED`).

    BRAKELAB_CACHE=$(mktemp -d) .venv/bin/brakelab reproduce --out build/reproduction
    BRAKELAB_CACHE=<that folder> .venv/bin/python tools/ship_generated.py

Every call of brakelab's builders whose generated module the cache holds (what a cold
reproduction, and anything else run in that cache, built) is shipped: its module copied
under its shipped key (without the sympy and Python versions; built again first where the
sources changed since); shipped files that are no longer current are removed.
``tests/test_shipped_generated.py`` re-derives each shipped file and compares.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

from brakelab import codegen


def built_from(file: Path) -> tuple:
    """``(builder, args)`` of a generated file (:func:`brakelab.codegen.header`), the
    builder undecorated. Here, not in the package: importing a module by the name a file
    holds would make brakelab's cache keys read the whole package (brakelab.fingerprint)."""
    module, name, args = codegen.header(file)
    wrapper = getattr(importlib.import_module(module), name)
    return getattr(wrapper, "__wrapped__", wrapper), args


def main() -> int:
    src = codegen.generated_dir()
    if src is None or not src.is_dir():
        print(f"no generated code in the cache folder {src}", file=sys.stderr)
        return 2
    codegen.SHIPPED.mkdir(exist_ok=True)
    keep, done = set(), set()
    for f in sorted(src.glob("brakelab_*.py")):
        builder, args = built_from(f)
        wrapper = getattr(sys.modules[builder.__module__], builder.__name__)
        if wrapper.path(*args) != f:   # built by older sources: derived again, here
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
        if f.name not in keep:
            f.unlink()
            print(f"removed {f.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
