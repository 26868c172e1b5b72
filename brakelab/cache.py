"""On-disk cache for symbolic derivations.

A derivation (a function returning sympy objects) decorated with
:func:`derivation` runs once; its result is pickled under the cache folder, keyed
by a hash of the source of the function's module, the sympy version and the
arguments. A warm run re-derives nothing; editing the module invalidates the entry.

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
import sys
from pathlib import Path

#: every function decorated with :func:`derivation` in this process (imported modules only)
REGISTRY: list = []


def cache_dir() -> Path | None:
    env = os.environ.get("BRAKELAB_CACHE")
    if env == "off":
        return None
    return Path(env) if env else Path.home() / ".cache" / "brakelab"


def cache_path(func, *args, **kwargs) -> Path | None:
    """The cache file of ``func(*args, **kwargs)`` (``func`` undecorated), or None if off."""
    d = cache_dir()
    if d is None:
        return None
    key = (args, tuple(sorted(kwargs.items())))
    k = hashlib.sha256(repr(key).encode()).hexdigest()[:12]
    return d / f"{func.__module__}.{func.__qualname__}.{_source_hash(func)}.{k}.pkl"


def _source_hash(func) -> str:
    import sympy  # here, not at import: a warm process loads generated code without sympy

    mod = sys.modules[func.__module__]
    try:
        src = inspect.getsource(mod)
    except (OSError, TypeError):
        src = func.__qualname__
    h = hashlib.sha256()
    h.update(src.encode())
    h.update(sympy.__version__.encode())
    h.update(sys.version.split()[0].encode())
    return h.hexdigest()[:16]


#: the envelope every entry is stored in: (FORMAT, the function's qualified name, the
#: type of the result, the result); an entry that does not unpack to it is derived again
FORMAT = "brakelab-derivation-1"


def load_entry(path: Path, func):
    """The cached result of ``func`` at ``path``, or ``None`` if the entry is missing,
    truncated, garbage, stale or holds the wrong object (then it is derived again)."""
    try:
        with path.open("rb") as f:
            env = pickle.load(f)
    except Exception:  # noqa: BLE001 - any unreadable entry is derived again
        return None
    if not (isinstance(env, tuple) and len(env) == 4 and env[0] == FORMAT
            and env[1] == f"{func.__module__}.{func.__qualname__}"):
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
        data = pickle.dumps((FORMAT, f"{func.__module__}.{func.__qualname__}", kind, result),
                            protocol=pickle.HIGHEST_PROTOCOL)
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, data)
    except (OSError, OutputPathError, pickle.PicklingError, TypeError, AttributeError,
            RecursionError):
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
#: the sources every numeric result may depend on (hashed into every key, with the data
#: files and the versions of the numeric libraries): an edit anywhere there recomputes
#: everything
_RESULT_SOURCES = ("numeric", "symbolic", "reproduction", "codegen.py", "params.py",
                   "simulate.py", "targets.py", "cache.py", "errors.py")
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
def _results_code_hash() -> str:
    from importlib.metadata import PackageNotFoundError, version

    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for name in _RESULT_SOURCES:
        path = root / name
        for f in sorted(path.rglob("*.py")) if path.is_dir() else [path]:
            h.update(str(f.relative_to(root)).encode())
            h.update(f.read_bytes())
    from brakelab.data import data_dir  # defaults read inside (the papers' values, cases)

    for f in sorted(data_dir().rglob("*.toml")):
        h.update(f.name.encode())
        h.update(f.read_bytes())
    for lib in _RESULT_LIBS:
        try:
            h.update(f"{lib}={version(lib)}".encode())
        except PackageNotFoundError:
            h.update(f"{lib}=-".encode())
    h.update(sys.version.split()[0].encode())
    h.update(os.environ.get("BRAKELAB_COMPILED", "").encode())  # which solver path
    return h.hexdigest()[:16]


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
    k = hashlib.sha256(f"{_results_code_hash()}|{key}".encode()).hexdigest()[:24]
    return d / "results" / f"{func.__module__}.{func.__qualname__}" / f"{k}.pkl"


#: counts of the results cache in this process: {"hit": n, "miss": n} (for the benchmarks)
RESULT_STATS = {"hit": 0, "miss": 0}


def results(func):
    """Keep ``func``'s results on disk, keyed by the hash of its inputs and of the numeric
    code (:func:`results_path`): a sweep or a simulation run once by a chapter, a claim
    or a frame set is loaded, not recomputed, by every later process. Each call returns
    a fresh copy (callers may change what they get). Exceptions are not kept.
    ``func.cached(*args, **kwargs)`` says whether an entry exists, computing nothing (the
    report asks it before its claims run, to compute missing heavy results in parallel).
    ``BRAKELAB_CACHE=off`` or ``BRAKELAB_RESULTS=off`` (results only; the benchmarks
    time the computation) computes every call.
    """

    sig = inspect.signature(func)

    def entry(*args, **kwargs) -> Path | None:
        try:   # one key however the arguments are passed (positional, keyword, default)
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
            try:
                with path.open("rb") as f:
                    out = pickle.load(f)
                RESULT_STATS["hit"] += 1
                return out
            except Exception:  # noqa: BLE001 - a corrupt or stale entry: compute again
                pass
        RESULT_STATS["miss"] += 1
        out = func(*args, **kwargs)
        if path is not None:
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".tmp{os.getpid()}")
                with tmp.open("wb") as f:
                    pickle.dump(out, f, protocol=pickle.HIGHEST_PROTOCOL)
                tmp.replace(path)
            except (OSError, pickle.PicklingError, TypeError, AttributeError):
                pass
        return out

    wrapper.uncached = func
    wrapper.cached = cached
    return wrapper
