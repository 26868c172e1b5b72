"""What a missed claim would take: the value of one unknown input at which a model's
value of the claim reaches the paper's (:func:`crossing`), shared by the drum's and the
disc's multibody studies (:mod:`brakelab.reproduction.drum_mbs_what_it_takes`,
:mod:`brakelab.reproduction.disc_mbs_what_it_takes`).

The input is scanned on a logarithmic grid over its range; at the first pair of grid
points where the value crosses the target, the crossing is refined by regula falsi on
the logarithm of the input (``steps`` more runs), optionally in Illinois' variant (the
end kept twice in a row has its value halved, so that a convex or concave value
converges from both sides); the last secant through the bracket gives the input.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def crossing(
    value: Callable[[float], float],
    target: float,
    lo: float,
    hi: float,
    n_grid: int,
    steps: int,
    illinois: bool = False,
) -> dict:
    """Where ``value(x)`` reaches ``target`` for ``x`` in ``[lo, hi]`` (``lo > 0``).

    ``value`` is called at ``n_grid`` points spaced evenly in ``ln x`` (the scan) and
    ``steps`` times more within the first bracket of a sign change of
    ``value(x) - target``. Returns ``needed`` (None when the scan has no crossing),
    ``bracket`` (the last ``(x_lo, x_hi)`` around it, or None), ``xs`` and ``ys`` (the
    scan: the inputs and ``value`` there).

    A value linear in ``ln x`` is found by the first step:

    >>> r = crossing(np.log, np.log(3.0), 0.01, 100.0, n_grid=5, steps=1)
    >>> round(r["needed"], 9)
    3.0
    """
    xs = np.geomspace(lo, hi, n_grid)
    ys = [value(float(x)) for x in xs]
    for i in range(n_grid - 1):
        a, b = ys[i] - target, ys[i + 1] - target
        if not (a == 0 or a * b < 0):
            continue
        za, zb = np.log(xs[i]), np.log(xs[i + 1])
        side = 0
        for _ in range(steps):
            zc = za - a * (zb - za) / (b - a) if b != a else za
            c = value(float(np.exp(zc))) - target
            if a * c <= 0:
                zb, b = zc, c
                if illinois and side == -1:
                    a /= 2
                side = -1
            else:
                za, a = zc, c
                if illinois and side == 1:
                    b /= 2
                side = 1
        needed = float(np.exp(za - a * (zb - za) / (b - a))) if b != a else float(np.exp(za))
        return dict(
            needed=needed,
            bracket=(float(np.exp(min(za, zb))), float(np.exp(max(za, zb)))),
            xs=xs,
            ys=ys,
        )
    return dict(needed=None, bracket=None, xs=xs, ys=ys)
