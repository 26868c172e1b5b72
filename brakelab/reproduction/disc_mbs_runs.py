"""The multibody SIME 45K in paper B's cases, memoised per process."""

from __future__ import annotations

import functools

from brakelab.numeric.disc_brake_mbs import DiscMBSRun, case, simulate


@functools.lru_cache(maxsize=64)
def _run(name: str, t_end, kw: tuple) -> DiscMBSRun:
    return simulate(case(name, **dict(kw)), t_end=t_end)


def run(name: str, t_end=None, **kw) -> DiscMBSRun:
    """:func:`simulate` of case ``name`` with ``kw`` on top, memoised per process (a change
    equal to the case's own value is dropped from the key)."""
    p = case(name)
    kw = {k: v for k, v in kw.items() if k not in p.values or p[k] != v}
    return _run(name, t_end, tuple(sorted(kw.items())))
