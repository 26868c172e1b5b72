"""On-disk cache for symbolic derivations.

A derivation (a function returning sympy objects) decorated with
:func:`derivation` runs once; its result is pickled under the cache folder, keyed
by a hash of the sources the function's module reads (:mod:`brakelab.fingerprint`: the
module and every brakelab module it imports, transitively), the sympy version and the
arguments. A warm run re-derives nothing; editing any of those modules invalidates the entry.

The folder is ``$BRAKELAB_CACHE`` if set, else ``~/.cache/brakelab``. Set
``BRAKELAB_CACHE=off`` to disable the disk cache (results are still memoised in
memory for the process).
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import os
import pickle
from pathlib import Path

from brakelab.cachedir import cache_dir  # noqa: F401 - where the caches live, re-exported

#: every function decorated with :func:`derivation` in this process (imported modules only)
REGISTRY: list = []


def cache_path(func, *args, **kwargs) -> Path | None:
    """The cache file of ``func(*args, **kwargs)`` (``func`` undecorated), or None if off."""
    d = cache_dir()
    if d is None:
        return None
    key = (args, tuple(sorted(kwargs.items())))
    k = hashlib.sha256(repr(key).encode()).hexdigest()[:12]
    return d / f"{func.__module__}.{func.__qualname__}.{_source_hash(func)}.{k}.pkl"


def _source_hash(func) -> str:
    from brakelab import fingerprint

    return fingerprint.key(func.__module__, libs=("sympy",))[:16]


#: the envelope every entry is stored in: (FORMAT, the function's qualified name, the
#: type of the result, the result); an entry that does not unpack to it is derived again
FORMAT = "brakelab-derivation-1"


def _envelope(path: Path, fmt: str, func) -> tuple | None:
    """The 4-tuple envelope kept at ``path`` if it is one of format ``fmt`` stored for
    ``func``, else ``None`` (missing, truncated, garbage, another format or function)."""
    try:
        with path.open("rb") as f:
            env = pickle.load(f)
    except Exception:  # noqa: BLE001 - any unreadable entry is computed again
        return None
    if not (
        isinstance(env, tuple)
        and len(env) == 4
        and env[0] == fmt
        and env[1] == f"{func.__module__}.{func.__qualname__}"
    ):
        return None
    return env


def load_entry(path: Path, func):
    """The cached result of ``func`` at ``path``, or ``None`` if the entry is missing,
    truncated, garbage, stale or holds the wrong object (then it is derived again)."""
    env = _envelope(path, FORMAT, func)
    if env is None:
        return None
    kind, result = env[2], env[3]
    if f"{type(result).__module__}.{type(result).__qualname__}" != kind:
        return None
    return (result,)


def store_entry(path: Path, func, result) -> None:
    """Store ``result`` of ``func`` at ``path`` atomically (temporary file in the same
    folder, ``os.replace``); a cache that cannot be written only costs time."""
    from brakelab.errors import OutputPathError
    from brakelab.jsonio import atomic_write_bytes

    kind = f"{type(result).__module__}.{type(result).__qualname__}"
    try:
        data = pickle.dumps(
            (FORMAT, f"{func.__module__}.{func.__qualname__}", kind, result),
            protocol=pickle.HIGHEST_PROTOCOL,
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, data)
    except (
        OSError,
        OutputPathError,
        pickle.PicklingError,
        TypeError,
        AttributeError,
        RecursionError,
    ):
        pass


def derivation(func):
    """Cache ``func``'s result in memory and on disk (see module docstring)."""
    memo: dict = {}
    sig = inspect.signature(func)

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        # one key per call, however it is spelt: f(True, 5), f(True, n_c=5) and f(True)
        # with n_c=5 its default are the same derivation
        ba = sig.bind(*args, **kwargs)
        ba.apply_defaults()
        args, kwargs = ba.args, ba.kwargs
        key = (args, tuple(sorted(kwargs.items())))
        if key in memo:
            return memo[key]
        path = cache_path(func, *args, **kwargs)
        if path is not None and path.is_file():
            hit = load_entry(path, func)
            if hit is not None:
                memo[key] = hit[0]
                return memo[key]
        result = func(*args, **kwargs)
        memo[key] = result
        if path is not None:
            store_entry(path, func, result)
        return result

    wrapper.cache_clear = memo.clear
    REGISTRY.append(wrapper)
    return wrapper


# --- heavy numeric results ---------------------------------------------------------------
#: the libraries every numeric result may depend on (their versions are in every key, with
#: the sources the result's module reads and the data files: :func:`_results_code_hash`)
_RESULT_LIBS = ("numpy", "scipy", "sympy", "numba")


class Unhashable(TypeError):
    """An argument the results cache cannot fingerprint (the call is then not cached)."""


def fingerprint(obj) -> str:
    """A canonical text of ``obj`` for a cache key: numbers by their float repr, mappings
    (``Params`` by its values) sorted by key, arrays by dtype, shape and bytes.

    >>> fingerprint({"b": 1, "a": 2.0}) == fingerprint({"a": 2, "b": 1.0})
    True
    >>> fingerprint([0.1, "x", None, (True,)])
    "[0.1,'x',None,(True)]"
    """
    import numbers
    from collections.abc import Mapping

    import numpy as np

    if obj is None or isinstance(obj, bool | str):
        return repr(obj)
    if isinstance(obj, numbers.Real):
        return repr(float(obj))
    if isinstance(obj, np.ndarray):
        return f"array({obj.dtype.str},{obj.shape},{hashlib.sha256(obj.tobytes()).hexdigest()})"
    if isinstance(obj, Mapping):
        items = sorted((str(k), fingerprint(v)) for k, v in obj.items())
        return "{" + ",".join(f"{k}:{v}" for k, v in items) + "}"
    if isinstance(obj, list | tuple):
        inner = ",".join(fingerprint(x) for x in obj)
        return f"[{inner}]" if isinstance(obj, list) else f"({inner})"
    raise Unhashable(type(obj).__name__)


@functools.cache
def _results_code_hash(module: str) -> str:
    """The code part of the key of a result computed in ``module``: the sources it reads
    (the module and every brakelab module it imports, transitively: an edit to any of them
    recomputes, an edit elsewhere keeps the entries), the data files, the numeric
    libraries' versions and the solver path (``BRAKELAB_COMPILED``)."""
    from brakelab import fingerprint
    from brakelab.data import data_dir  # defaults read inside (the papers' values, cases)

    return fingerprint.key(
        module, data=(data_dir(),), libs=_RESULT_LIBS, env=("BRAKELAB_COMPILED",)
    )[:16]


def results_enabled() -> bool:
    """Is the results cache on? (off with ``BRAKELAB_CACHE=off`` or ``BRAKELAB_RESULTS=off``)"""
    return cache_dir() is not None and os.environ.get("BRAKELAB_RESULTS") != "off"


def results_path(func, *args, **kwargs) -> Path | None:
    """The file of ``func(*args, **kwargs)`` in the results cache (None: cache off, or an
    argument without a fingerprint)."""
    if not results_enabled():
        return None
    d = cache_dir()
    try:
        key = fingerprint((args, kwargs))
    except Unhashable:
        return None
    k = hashlib.sha256(f"{_results_code_hash(func.__module__)}|{key}".encode()).hexdigest()[:24]
    return d / "results" / f"{func.__module__}.{func.__qualname__}" / f"{k}.pkl"


#: counts of the results cache in this process: {"hit": n, "miss": n} (for the benchmarks)
RESULT_STATS = {"hit": 0, "miss": 0}


def results(func):
    """Keep ``func``'s results on disk, keyed by the hash of its inputs and of the code its
    module reads (:func:`results_path`): a sweep or a simulation run once by a chapter, a claim
    or a frame set is loaded, not recomputed, by every later process. Each call returns
    a fresh copy (callers may change what they get). Exceptions are not kept.
    ``func.cached(*args, **kwargs)`` says whether an entry exists, computing nothing (the
    report asks it before its claims run, to compute missing heavy results in parallel).
    ``BRAKELAB_CACHE=off`` or ``BRAKELAB_RESULTS=off`` (results only; the benchmarks
    time the computation) computes every call.
    """

    sig = inspect.signature(func)

    def entry(*args, **kwargs) -> Path | None:
        try:  # one key however the arguments are passed (positional, keyword, default)
            bound = sig.bind(*args, **kwargs)
            bound.apply_defaults()
            return results_path(func, **bound.arguments)
        except TypeError:
            return None

    def cached(*args, **kwargs) -> bool:
        """Is ``func(*args, **kwargs)`` in the results cache? (computes nothing; False
        when the cache is off or the call cannot be keyed)"""
        path = entry(*args, **kwargs)
        return path is not None and path.is_file()

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        path = entry(*args, **kwargs)
        if path is not None and path.is_file():
            hit = load_result(path, func)
            if hit is not None:
                RESULT_STATS["hit"] += 1
                return hit[0]
        RESULT_STATS["miss"] += 1
        out = func(*args, **kwargs)
        if path is not None:
            store_result(path, func, out)
        return out

    wrapper.uncached = func
    wrapper.cached = cached
    return wrapper


#: the envelope of a results entry: (RESULT_FORMAT, the function's qualified name, the
#: key the entry was stored under (its file's stem), the result); an entry that does not
#: unpack to it, or was stored under another key or function, is computed again
RESULT_FORMAT = "brakelab-result-1"


def load_result(path: Path, func):
    """``(result,)`` kept at ``path`` for ``func``, or ``None``: a missing, truncated,
    garbage or foreign entry (another format, function or key) is a miss."""
    env = _envelope(path, RESULT_FORMAT, func)
    if env is None or env[2] != path.stem:
        return None
    return (env[3],)


def store_result(path: Path, func, out) -> None:
    """Keep ``out`` at ``path`` in its envelope, atomically (:func:`brakelab.jsonio.
    atomic_write_bytes`: a temporary file in the folder, removed if the write fails, e.g.
    on a full disk); a cache that cannot be written only costs time."""
    from brakelab.errors import OutputPathError
    from brakelab.jsonio import atomic_write_bytes

    try:
        data = pickle.dumps(
            (RESULT_FORMAT, f"{func.__module__}.{func.__qualname__}", path.stem, out),
            protocol=pickle.HIGHEST_PROTOCOL,
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, data)
    except (
        OSError,
        OutputPathError,
        pickle.PicklingError,
        TypeError,
        AttributeError,
        RecursionError,
    ):
        pass


# --- the libraries' caches ----------------------------------------------------------------
_NUMBA_HEALED = False


def heal_numba_cache() -> None:
    """Make numba's on-disk cache (``cache=True``) read an index or data file that cannot
    be loaded (truncated, garbage: numba raises ``UnpicklingError`` and the call fails)
    as a miss: the function is compiled again and its entry rewritten. numba writes its
    files atomically itself (a temporary file, ``os.replace``, removed on failure).
    Called by the modules that compile with numba, before their first call."""
    global _NUMBA_HEALED
    if _NUMBA_HEALED:
        return
    try:
        from numba.core import caching
    except ImportError:  # pragma: no cover - numba is a dependency
        return
    cls = caching.IndexDataCacheFile
    load_index, load_data = cls._load_index, cls._load_data

    def _load_index(self):
        try:
            out = load_index(self)
        except FileNotFoundError:
            return {}
        except Exception:  # noqa: BLE001 - an index that cannot be read: empty
            return {}
        return out if isinstance(out, dict) else {}

    def _load_data(self, name):
        try:
            return load_data(self, name)
        except OSError:
            raise
        except Exception as e:  # noqa: BLE001 - numba's load() reads OSError as a miss
            raise OSError(f"numba cache entry {name} cannot be loaded: {e}") from None

    cls._load_index, cls._load_data = _load_index, _load_data
    _NUMBA_HEALED = True
