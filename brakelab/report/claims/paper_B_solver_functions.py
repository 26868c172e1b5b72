"""Paper B, Eqs. (17) and (18): the contact law and the solver functions.

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

from brakelab.report.registry import Result, claim
from brakelab.symbolic import solver_functions as SF


# --- solver functions --------------------------------------------------------------
@claim("B.eq17")
def eq17(ctx):
    ok = SF.impact_equals_eq17()
    return Result(
        "F_n = k p^n + STEP(p, 0, 0, p_max, d_max) dp/dt, clipped at 0",
        "pass" if ok else "fail",
        "ADAMS IMPACT(x, xdot, x1, k, e, cmax, d) of the gap x = -p equals Eq. (17) "
        f"on every branch (sympy, 4 probes incl. p < p_max and p > p_max): {ok}; "
        "the max(0, ...) of IMPACT keeps the contact from pulling.",
        "derived",
    )


@claim("B.eq18")
def eq18(ctx):
    diff, left = SF.eq18_misprint()
    return Result(
        f"printed minus correct middle branch = {diff}",
        "erratum",
        "Eq. (18) prints y1 + (x2 - x1) z^2 (3 - 2z); the STEP definition (ADAMS) "
        "has (y2 - y1). The difference factors with (x1 - x2 - y1 + y2): zero "
        f"only if x2 - x1 = y2 - y1; the printed left limit at a = x2 is {left}, "
        "not y2, so the printed function jumps at x2. brakelab uses (y2 - y1).",
        "derived",
        quotes=[
            "Eq. (18), middle branch: 'y1 + (x2 - x1) z^2 (3 - 2z), x1 < a < x2', z = (a - x1)/"
            "(x2 - x1)",
            "Eq. (18), last branch: 'y2, a >= x2', and 'The STEP function is a cubic "
            "interpolation of the Heaviside's step function' (sec. 3.3)",
        ],
    )
