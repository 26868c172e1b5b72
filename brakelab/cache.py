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


def derivation(func):
    """Cache ``func``'s result in memory and on disk (see module docstring)."""
    memo: dict = {}

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        key = (args, tuple(sorted(kwargs.items())))
        if key in memo:
            return memo[key]
        path = cache_path(func, *args, **kwargs)
        if path is not None:
            if path.is_file():
                try:
                    with path.open("rb") as f:
                        memo[key] = pickle.load(f)
                    return memo[key]
                except Exception:  # a corrupt or stale entry: derive again
                    pass
        result = func(*args, **kwargs)
        memo[key] = result
        if path is not None:
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".tmp{os.getpid()}")
                with tmp.open("wb") as f:
                    pickle.dump(result, f, protocol=pickle.HIGHEST_PROTOCOL)
                tmp.replace(path)
            except (OSError, pickle.PicklingError, TypeError, AttributeError):
                pass
        return result

    wrapper.cache_clear = memo.clear
    REGISTRY.append(wrapper)
    return wrapper
