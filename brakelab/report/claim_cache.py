"""Claim results kept on disk: a warm ``brakelab reproduce`` (or a chapter's
``run_claims``) loads a claim whose inputs did not change instead of running it again.

A claim function's :class:`~brakelab.report.registry.Result` and the files it wrote
(figures, tables) are a function of brakelab's code, its data files and the libraries
it runs on, nothing else (claims take no arguments but the output folder). The key of
an entry is therefore the hash (:func:`brakelab.fingerprint.key`) of

- the claim function's name,
- the sources its module reads: the module and every brakelab module it imports,
  transitively (the numeric, symbolic, plots and report layers it calls), with those of
  the runner (:mod:`brakelab.report.build`); the other claim modules are left out (the
  registry imports them all to list them; a claim reads none of them, which
  ``tests/test_claim_cache.py`` checks),
- every data file (``data/``: the papers' values, parameter sets, cases, the claims'
  prose templates ``data/prose/*.md``),
- the versions of Python and of the numeric and plotting libraries, matplotlib's
  ``rcParams`` and the solver path (``BRAKELAB_COMPILED``),
- the formats and resolution the figures are written in.

An edit in ``claims/paper_A.py`` runs paper A's claims again and loads the others; an
edit in ``numeric/`` or ``data/`` runs every claim that reads it (their heavy results,
sweeps and simulations, are still kept by their own inputs' hash:
:func:`brakelab.cache.results`); an edit to a module no claim reads (a widget) runs none.
A claim that raised is not kept. ``BRAKELAB_CACHE=off`` or ``BRAKELAB_RESULTS=off``
runs every claim. Entries live in ``$BRAKELAB_CACHE/claims``.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
from pathlib import Path

from brakelab import data as data_files
from brakelab.cachedir import cache_dir
from brakelab.jsonio import atomic_write_bytes

#: the envelope of an entry: (FORMAT, claim function's qualified name ``#`` the key it was
#: stored under (the file's stem), result dict, {relative path: bytes} of the files it
#: wrote); anything else (another format, function or key) is run again
FORMAT = "brakelab-claim-2"
_LIBS = ("numpy", "scipy", "sympy", "numba", "matplotlib", "pint")
#: counts in this process (the tests and benchmarks read them)
STATS = {"hit": 0, "miss": 0}


def _enabled_dir() -> Path | None:
    d = cache_dir()
    if d is None or os.environ.get("BRAKELAB_RESULTS") == "off":
        return None
    return d / "claims"


#: the package of the claim modules
CLAIMS = "brakelab.report.claims"


@functools.cache
def _code_key(module: str) -> str:
    """The hash of everything the claims of ``module`` depend on besides matplotlib's
    settings and the formats (see the module docstring)."""
    from brakelab import fingerprint

    others = [m for m in fingerprint.package().files if m.startswith(CLAIMS + ".") and m != module]
    return fingerprint.key(
        module,
        modules=("brakelab.report.build",),
        leave_out=others,
        data=(data_files.data_dir(),),
        libs=_LIBS,
        env=("BRAKELAB_COMPILED",),
        extra=(FORMAT,),
    )


def _rc_hash() -> str:
    import matplotlib

    items = sorted(
        (k, repr(v))
        for k, v in matplotlib.rcParams.items()
        if not k.startswith("backend") and k != "interactive"
    )
    return hashlib.sha256(repr(items).encode()).hexdigest()


def entry_path(func, formats=("png", "svg")) -> Path | None:
    """The file of ``func``'s kept result, or None (cache off, source not found)."""
    d = _enabled_dir()
    if d is None:
        return None
    name = f"{func.__module__}.{func.__qualname__}"
    key = hashlib.sha256(
        "|".join((name, _code_key(func.__module__), _rc_hash(), repr(tuple(formats)))).encode()
    ).hexdigest()[:24]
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
    if not (
        isinstance(env, tuple)
        and len(env) == 4
        and env[0] == FORMAT
        and env[1] == f"{func.__module__}.{func.__qualname__}#{path.stem}"
        and isinstance(env[2], dict)
        and isinstance(env[3], dict)
    ):
        return None
    STATS["hit"] += 1
    return env[2], env[3]


def store(path: Path | None, func, results: dict, files: dict) -> None:
    """Keep ``results`` ({id: Result}) and ``files`` ({relative path: bytes}); a cache
    that cannot be written only costs time."""
    if path is None:
        return
    try:
        data = pickle.dumps(
            (FORMAT, f"{func.__module__}.{func.__qualname__}#{path.stem}", results, files),
            protocol=pickle.HIGHEST_PROTOCOL,
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, data)
    except Exception:  # noqa: BLE001 - unpicklable result or unwritable folder
        pass
