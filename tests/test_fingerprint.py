"""The caches' keys (brakelab.fingerprint): derived from what a cached function's module
imports, transitively, so an edit to any module it reads recomputes, and an edit to a
module it does not read keeps the entries (a warm run after editing a widget or a plot
still loads the multibody evidence instead of spending minutes computing it again)."""

import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from brakelab import cache, codegen, fingerprint
from brakelab.data import data_dir

EVIDENCE = "brakelab.reproduction.drum_mbs_evidence"  # the module of the report's heavy result


@pytest.fixture
def copy(tmp_path):
    """A copy of the package and of its data folder: (package root, data folder)."""
    root = tmp_path / "brakelab"
    shutil.copytree(fingerprint.ROOT, root, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(data_dir(), tmp_path / "data")
    return root, tmp_path / "data"


def _read(root):
    """The package at ``root`` read afresh, as a new process reads it (each file's imports
    kept beside it, so only an edited file is parsed again)."""
    return fingerprint.Package(root, root.parent / "store" / "imports.pkl")


def _key(root, data, module=EVIDENCE):
    fingerprint.data_hash.cache_clear()  # the data files read afresh too
    pkg = _read(root)
    return fingerprint.key(module, data=(data,), libs=cache._RESULT_LIBS, pkg=pkg)


def _edit(path: Path):
    path.write_text(path.read_text() + "\n# an edit\n")


def _imported_at_import(module: str) -> set[str]:
    """The brakelab modules that importing ``module`` loads, in a fresh process."""
    code = (
        f"import json, sys, {module}\n"
        "print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] == 'brakelab')))"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    return set(json.loads(p.stdout))


def test_sources_hold_every_module_an_import_loads():
    # what Python loads when the evidence's module is imported is in its key's sources,
    # with the modules the hand-written list left out (units, data, the papers' values)
    src = fingerprint.package().sources(EVIDENCE)
    loaded = _imported_at_import(EVIDENCE)
    assert loaded - {"brakelab.fingerprint"} <= src, sorted(loaded - src)
    assert {
        "brakelab.units",
        "brakelab.data",
        "brakelab.params",
        "brakelab.symbolic.notation",
    } <= src
    # and only what it reads: no widget, no claim, no notebook helper
    assert not {m for m in src if m.startswith(("brakelab.widgets", "brakelab.report.claims"))}


def test_an_edit_to_units_or_a_function_level_import_recomputes(copy):
    root, data = copy
    k0 = _key(root, data)
    assert _key(root, data) == k0  # the same sources: the same key
    _edit(root / "units.py")
    k1 = _key(root, data)
    assert k1 != k0
    # a module the evidence reads only through an import inside a function (not loaded
    # when its module is imported): an edit there recomputes too
    pkg = _read(root)
    lazy = sorted(pkg.sources(EVIDENCE) - _imported_at_import(EVIDENCE))
    assert lazy, "every source is imported at the top: pick another probe"
    _edit(pkg.files[lazy[0]])
    assert _key(root, data) not in (k0, k1), lazy[0]


def test_an_edit_elsewhere_keeps_the_key(copy):
    # a widget, a chapter's plot and the CLI are not read by the evidence: editing them
    # must not throw away minutes of cold computation
    root, data = copy
    k0 = _key(root, data)
    for rel in ("widgets/brakes.py", "plots/drum_brake.py", "cli.py"):
        _edit(root / rel)
    assert _key(root, data) == k0
    _edit(data / "tkt300.toml")  # a data file: read at run time
    assert _key(root, data) != k0


def test_results_path_follows_the_sources(copy, monkeypatch, tmp_path):
    # the results cache end to end: its path for the same call moves when units.py changes
    root, data = copy
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "c"))
    monkeypatch.delenv("BRAKELAB_RESULTS", raising=False)  # the results cache on
    from brakelab.reproduction import drum_mbs_evidence

    func = drum_mbs_evidence.evidence.uncached

    def path():
        cache._results_code_hash.cache_clear()
        monkeypatch.setattr(fingerprint, "package", lambda: _read(root))
        monkeypatch.setattr("brakelab.data.data_dir", lambda: data)
        return cache.results_path(func)

    p0 = path()
    assert p0 is not None and path() == p0
    _edit(root / "units.py")
    assert path() != p0
    cache._results_code_hash.cache_clear()


def test_generated_code_and_claim_keys_follow_the_sources(copy, monkeypatch):
    from brakelab.numeric import drum_brake as D
    from brakelab.report import claim_cache

    root, data = copy
    builder = D._fused.__wrapped__
    monkeypatch.setattr(fingerprint, "package", lambda: _read(root))
    h0 = codegen.derivation_hash(builder)
    assert codegen.derivation_hash(builder) == h0
    c0 = claim_cache._code_key.__wrapped__("brakelab.report.claims.paper_A")
    _edit(root / "widgets" / "car.py")  # read by neither
    assert codegen.derivation_hash(builder) == h0
    assert claim_cache._code_key.__wrapped__("brakelab.report.claims.paper_A") == c0
    _edit(root / "report" / "claims" / "paper_B_drum.py")  # another claim module
    assert claim_cache._code_key.__wrapped__("brakelab.report.claims.paper_A") == c0
    _edit(root / "symbolic" / "drum_brake.py")  # the derivation it lambdifies
    assert codegen.derivation_hash(builder) != h0
    assert codegen.derivation_hash(builder, ("x",)) != codegen.derivation_hash(builder)
    _edit(root / "units.py")
    assert claim_cache._code_key.__wrapped__("brakelab.report.claims.paper_A") != c0


def test_no_claim_module_reads_another():
    # the claim cache leaves the other claim modules out of a claim's key: true only as
    # long as a claim reaches another claim module through the registry's listing alone
    pkg = fingerprint.package()
    claims = {m for m in pkg.files if m.startswith("brakelab.report.claims.")}
    assert len(claims) >= 2
    for m in claims:
        reached = pkg.sources(m, frozenset({"brakelab.report.registry"}))
        assert not (reached & claims) - {m}, (m, sorted((reached & claims) - {m}))


def _probe_package(tmp_path) -> Path:
    root = tmp_path / "probe" / "brakelab"
    (root / "sub").mkdir(parents=True)
    files = {
        "__init__.py": "",
        "listed.py": """
            import importlib
            PROVIDERS = ["brakelab.b", "brakelab.c.function"]
            def load(name):
                return importlib.import_module(name)
        """,
        "prefixed.py": """
            import importlib
            def load(x):
                return importlib.import_module(f"brakelab.sub.{x}")
        """,
        "discovered.py": """
            import importlib, pkgutil
            def every():
                from brakelab import sub
                for m in pkgutil.iter_modules(sub.__path__):
                    importlib.import_module(f"{sub.__name__}.{m.name}")
        """,
        "relative.py": "def f():\n    from .sub import one\n    from . import b\n",
        "blind.py": """
            import importlib
            PROG = "brakelab"                   # the command's name: not a module's
            def load(x):
                return importlib.import_module(x)
        """,
        "b.py": "",
        "c.py": "",
        "lone.py": "import os\n",
        "sub/__init__.py": "",
        "sub/one.py": "from brakelab import lone\n",
        "sub/two.py": "",
    }
    for name, text in files.items():
        (root / name).write_text(textwrap.dedent(text))
    return root


def test_imports_by_name_are_followed(tmp_path):
    pkg = fingerprint.Package(_probe_package(tmp_path))
    base = {"brakelab"}
    assert pkg.sources("brakelab.listed") == base | {"brakelab.listed", "brakelab.b", "brakelab.c"}
    every_sub = {"brakelab.sub", "brakelab.sub.one", "brakelab.sub.two", "brakelab.lone"}
    assert pkg.sources("brakelab.prefixed") == base | {"brakelab.prefixed"} | every_sub
    assert pkg.sources("brakelab.discovered") == base | {"brakelab.discovered"} | every_sub
    assert pkg.sources("brakelab.relative") == base | {
        "brakelab.relative",
        "brakelab.b",
        "brakelab.sub",
        "brakelab.sub.one",
        "brakelab.lone",
    }
    # a name the rules cannot read: the module is taken to read the whole package
    assert pkg.unresolved == ["brakelab.blind"]
    assert pkg.sources("brakelab.blind") == set(pkg.files)
    assert pkg.sources("brakelab.lone") == base | {"brakelab.lone"}


def test_every_import_by_name_in_brakelab_is_read():
    # the real package imports nothing by a name the rules miss (else a key would hold
    # the whole package, and any edit would recompute everything)
    assert fingerprint.package().unresolved == []


def test_a_warm_process_parses_only_what_changed(tmp_path, monkeypatch):
    root = _probe_package(tmp_path)
    store = tmp_path / "store" / "imports.pkl"
    parsed = []
    edges = fingerprint._edges
    monkeypatch.setattr(fingerprint, "_edges", lambda t, m, p: parsed.append(m) or edges(t, m, p))
    first = fingerprint.Package(root, store)
    assert len(parsed) == len(first.files) and store.is_file()
    parsed.clear()
    again = fingerprint.Package(root, store)
    assert parsed == [] and again._imports == first._imports
    _edit(root / "b.py")
    fingerprint.Package(root, store)
    assert parsed == ["brakelab.b"]
    store.write_bytes(b"not a pickle")  # unreadable: parsed again, no error
    parsed.clear()
    assert fingerprint.Package(root, store)._imports == first._imports and parsed
