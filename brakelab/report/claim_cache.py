"""Claim results kept on disk: a warm ``brakelab reproduce`` (or a chapter's
``run_claims``) loads a claim whose inputs did not change instead of running it again.

A claim function's :class:`~brakelab.report.registry.Result` and the files it wrote
(figures, tables) are a function of brakelab's code, its data files and the libraries
it runs on, nothing else (claims take no arguments but the output folder). The key of
an entry is therefore the hash of

- the claim function's name and the source of its own module,
- the source of every other brakelab module outside ``brakelab/report/claims`` (the
  numeric, symbolic, plots and report layers it calls),
- every data file (``data/*.toml``: the papers' values, parameter sets, cases),
- the versions of Python and of the numeric and plotting libraries, matplotlib's
  ``rcParams`` and the solver path (``BRAKELAB_COMPILED``),
- the formats and resolution the figures are written in.

An edit in ``claims/paper_A.py`` runs paper A's claims again and loads the others; an
edit in ``numeric/`` or ``data/`` runs every claim (their heavy results, sweeps and
simulations, are still kept by their own inputs' hash: :func:`brakelab.cache.results`).
A claim that raised is not kept. ``BRAKELAB_CACHE=off`` or ``BRAKELAB_RESULTS=off``
runs every claim. Entries live in ``$BRAKELAB_CACHE/claims``.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
import sys
from pathlib import Path

#: the envelope of an entry: (FORMAT, claim function's qualified name ``#`` the key it was
#: stored under (the file's stem), result dict, {relative path: bytes} of the files it
#: wrote); anything else (another format, function or key) is run again
FORMAT = "brakelab-claim-2"
_LIBS = ("numpy", "scipy", "sympy", "numba", "matplotlib", "pint")
#: counts in this process (the tests and benchmarks read them)
STATS = {"hit": 0, "miss": 0}


def _enabled_dir() -> Path | None:
    from brakelab.cache import cache_dir

    d = cache_dir()
    if d is None or os.environ.get("BRAKELAB_RESULTS") == "off":
        return None
    return d / "claims"


@functools.cache
def _shared_hash() -> str:
    """Hash of everything every claim depends on besides its own module."""
    from importlib.metadata import PackageNotFoundError, version

    from brakelab.data import data_dir

    root = Path(__file__).resolve().parents[1]        # brakelab/
    claims = root / "report" / "claims"
    h = hashlib.sha256(FORMAT.encode())
    for f in sorted(root.rglob("*.py")):
        if claims in f.parents:
            continue
        h.update(str(f.relative_to(root)).encode())
        h.update(f.read_bytes())
    for f in sorted(data_dir().rglob("*.toml")):
        h.update(str(f.relative_to(data_dir())).encode())
        h.update(f.read_bytes())
    for lib in _LIBS:
        try:
            h.update(f"{lib}={version(lib)}".encode())
        except PackageNotFoundError:
            h.update(f"{lib}=-".encode())
    h.update(sys.version.encode())
    h.update(os.environ.get("BRAKELAB_COMPILED", "").encode())
    return h.hexdigest()


def _rc_hash() -> str:
    import matplotlib

    items = sorted((k, repr(v)) for k, v in matplotlib.rcParams.items()
                   if not k.startswith("backend") and k != "interactive")
    return hashlib.sha256(repr(items).encode()).hexdigest()


@functools.cache
def _module_hash(module: str) -> str:
    mod = sys.modules.get(module)
    path = getattr(mod, "__file__", None)
    if path is None:
        raise LookupError(module)
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def entry_path(func, formats=("png", "svg")) -> Path | None:
    """The file of ``func``'s kept result, or None (cache off, source not found)."""
    d = _enabled_dir()
    if d is None:
        return None
    try:
        own = _module_hash(func.__module__)
    except LookupError:
        return None
    name = f"{func.__module__}.{func.__qualname__}"
    key = hashlib.sha256("|".join((name, own, _shared_hash(), _rc_hash(),
                                   repr(tuple(formats)))).encode()).hexdigest()[:24]
    return d / name / f"{key}.pkl"


def load(path: Path | None, func):
    """``(results, files)`` kept at ``path`` for ``func``, or None (missing, corrupt)."""
    if path is None or not path.is_file():
        return None
    try:
        with path.open("rb") as f:
            env = pickle.load(f)
    except Exception:  # noqa: BLE001 - an unreadable entry: run the claim again
        return None
    if not (isinstance(env, tuple) and len(env) == 4 and env[0] == FORMAT
            and env[1] == f"{func.__module__}.{func.__qualname__}#{path.stem}"
            and isinstance(env[2], dict) and isinstance(env[3], dict)):
        return None
    STATS["hit"] += 1
    return env[2], env[3]


def store(path: Path | None, func, results: dict, files: dict) -> None:
    """Keep ``results`` ({id: Result}) and ``files`` ({relative path: bytes}); a cache
    that cannot be written only costs time."""
    if path is None:
        return
    from brakelab.jsonio import atomic_write_bytes

    try:
        data = pickle.dumps((FORMAT, f"{func.__module__}.{func.__qualname__}#{path.stem}",
                             results, files),
                            protocol=pickle.HIGHEST_PROTOCOL)
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, data)
    except Exception:  # noqa: BLE001 - unpicklable result or unwritable folder
        pass
