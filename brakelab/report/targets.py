"""The report's reading of the targets: a number is scored on the effect it is about.

The targets themselves (every ID, its quantity, the paper's value and tolerance) are
read by :mod:`brakelab.targets` (the data layer) and re-exported here. A ``number`` is
scored on the effect it is about (``score``, :data:`SCORES`): the value itself, or for a
dynamic coefficient its overshoot ``K_d - 1``; an increase or a residual force is
already the effect. :func:`scored` maps a value to its scored quantity.
"""

from __future__ import annotations

from brakelab.targets import KINDS, SCORES, Target, paper_value, targets

__all__ = ["KINDS", "SCORES", "Target", "paper_value", "scored", "targets"]


def scored(score: str, x):
    """The quantity a number is scored on: ``x - 1`` for an overshoot, else ``x``."""
    if x is None:
        return None
    return float(x) - 1.0 if score == "overshoot" else float(x)
