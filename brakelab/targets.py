"""The papers' reported values: every target ID, its quantity, the paper's value, its
unit, tolerance and source, read from ``data/targets.toml`` (the data layer: the models'
experiments in :mod:`brakelab.reproduction` read them here; the report judges them,
:mod:`brakelab.report.targets`).

Kinds of paper value:

- ``number``: a float in ``unit``; compared with the reproduced value by relative
  error against ``tolerance``;
- ``range``: ``[lo, hi]`` in ``unit``; the reproduced value must lie inside;
- ``symbolic``, ``curve``, ``qualitative``, ``table``, ``figure``, ``drawing``: decided by
  the claim function's own stated criterion.

A ``number`` says what it is scored on (``score``, :data:`SCORES`): the value itself, or
for a dynamic coefficient its overshoot ``K_d - 1``; an increase or a residual force is
already the effect.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from brakelab.data import load
from brakelab.errors import DataFileError

KINDS = ("number", "range", "symbolic", "curve", "qualitative", "table", "figure", "drawing")
#: what a number is scored on: ``value`` (the number), ``overshoot`` (``x - 1``, a dynamic
#: coefficient), ``increase`` (the number is an increase), ``residual`` (the number is what
#: is left when large forces cancel)
SCORES = ("value", "overshoot", "increase", "residual")


@dataclass(frozen=True)
class Target:
    id: str
    quantity: str
    paper: object
    unit: str
    kind: str
    tolerance: float | None
    source: str
    score: str = "value"
    #: the rule of ``[judge.overrides]`` by which the claim's own status may differ from
    #: its tolerance's verdict (None: the tolerance decides)
    override: str | None = None
    #: the ID of the claim whose evidence this one repeats (counted once, with it)
    same_evidence: str | None = None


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
            score = t.get("score", "value")
            if score not in SCORES:
                raise DataFileError(
                    f"targets.toml entry {tid}: unknown score {score!r}; "
                    f"allowed: {', '.join(SCORES)}"
                )
            out[tid] = Target(
                tid,
                t["quantity"],
                t.get("paper", kind),
                t.get("unit", ""),
                kind,
                t.get("tolerance"),
                t["source"],
                score,
                t.get("override"),
                t.get("same_evidence"),
            )
        except KeyError as e:
            raise DataFileError(f"targets.toml entry {i}: missing key {e}") from None
    for tid, t in out.items():
        if t.same_evidence is not None and t.same_evidence not in out:
            raise DataFileError(
                f"targets.toml entry {tid}: same_evidence {t.same_evidence!r} is no target ID"
            )
    return out


def paper_value(tid: str):
    """The paper's value for ``tid`` (a float for kind ``number``)."""
    return targets()[tid].paper
