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

import sympy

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

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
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
