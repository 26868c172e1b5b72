"""The reproduction targets: every ID, its quantity, the paper's value and tolerance.

Read from ``data/targets.toml``. Kinds of paper value:

- ``number``: a float in ``unit``; compared with the reproduced value by relative
  error against ``tolerance``;
- ``range``: ``[lo, hi]`` in ``unit``; the reproduced value must lie inside;
- ``symbolic``, ``curve``, ``qualitative``, ``table``, ``figure``, ``drawing`` (a
  scheme drawn again from the models' geometry): decided by the
  claim function's own stated criterion.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from brakelab.data import load
from brakelab.errors import DataFileError

KINDS = ("number", "range", "symbolic", "curve", "qualitative", "table", "figure",
         "drawing")


@dataclass(frozen=True)
class Target:
    id: str
    quantity: str
    paper: object
    unit: str
    kind: str
    tolerance: float | None
    source: str


@functools.cache
def targets() -> dict[str, Target]:
    """All targets by ID, in the order of the targets file."""
    raw = load("targets.toml")
    out: dict[str, Target] = {}
    for i, t in enumerate(raw.get("target", [])):
        try:
            tid = t["id"]
            kind = t["kind"]
            if kind not in KINDS:
                raise DataFileError(f"targets.toml entry {tid}: unknown kind {kind!r}")
            if tid in out:
                raise DataFileError(f"targets.toml: ID {tid} appears twice")
            out[tid] = Target(tid, t["quantity"], t.get("paper", kind), t.get("unit", ""),
                              kind, t.get("tolerance"), t["source"])
        except KeyError as e:
            raise DataFileError(f"targets.toml entry {i}: missing key {e}") from None
    return out


def paper_value(tid: str):
    """The paper's value for ``tid`` (a float for kind ``number``)."""
    return targets()[tid].paper
