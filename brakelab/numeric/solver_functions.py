"""ADAMS solver functions (STEP, STEP5, IMPACT, BISTOP) as numpy functions.

Generated from :mod:`brakelab.symbolic.solver_functions` by
:func:`brakelab.codegen.numeric_function`; the definitions are those of the MSC
Adams solver reference, paper B Eqs. (14), (17) and (18) (corrected).
The generated functions broadcast over numpy arrays.
"""

from __future__ import annotations

import numpy as np

from brakelab.codegen import generated, numeric_function


@generated  # kept on disk as source: a warm process neither derives nor imports sympy
def _generated():
    import sympy as sp

    from brakelab.symbolic import solver_functions as S

    xa, xb, ha, hb, xf, xf2 = S.x0, S.x1, S.h0, S.h1, S.x1, S.x2
    kk, e, cmax, d = S.k, S.n, S.d_max, S.p_max
    cf = S.contact_force()
    return dict(
        step=numeric_function(
            S.step(S.x, xa, ha, xb, hb),
            [S.x, xa, ha, xb, hb],
            "STEP",
            "ADAMS STEP(x, x0, h0, x1, h1), cubic, paper B Eq. (18) corrected.",
        ),
        step5=numeric_function(
            S.step5(S.x, xa, ha, xb, hb),
            [S.x, xa, ha, xb, hb],
            "STEP5",
            "ADAMS STEP5(x, x0, h0, x1, h1), quintic.",
        ),
        impact=numeric_function(
            S.impact(S.x, S.xdot, xf, kk, e, cmax, d),
            [S.x, S.xdot, xf, kk, e, cmax, d],
            "IMPACT",
            "ADAMS IMPACT(x, xdot, x1, k, e, cmax, d).",
        ),
        bistop=numeric_function(
            S.bistop(S.x, S.xdot, xf, xf2, kk, e, cmax, d),
            [S.x, S.xdot, xf, xf2, kk, e, cmax, d],
            "BISTOP",
            "ADAMS BISTOP(x, xdot, x1, x2, k, e, cmax, d).",
        ),
        contact=numeric_function(
            cf,
            [S.p, S.pdot, S.k, S.n, S.d_max, S.p_max],
            "contact_force_eq17",
            "Contact force of paper B Eq. (17), never negative.",
            "F_n [N]",
        ),
        contact_dp=numeric_function(
            sp.diff(cf, S.p),
            [S.p, S.pdot, S.k, S.n, S.d_max, S.p_max],
            "dFn_dp",
            "dF_n/dp of Eq. (17).",
            "[N/m]",
        ),
        contact_dv=numeric_function(
            sp.diff(cf, S.pdot),
            [S.p, S.pdot, S.k, S.n, S.d_max, S.p_max],
            "dFn_dpdot",
            "dF_n/d(dp/dt) of Eq. (17).",
            "[N*s/m]",
        ),
    )


def _f(name, *args):
    args = [np.asarray(a, dtype=float) for a in args]  # numpy powers: nan, not complex
    with np.errstate(invalid="ignore", divide="ignore"):
        r = _generated()[name](*args)
    r = np.asarray(r, dtype=float)
    return r.item() if r.ndim == 0 else r


def step(x, x0, h0, x1, h1):
    """ADAMS ``STEP(x, x0, h0, x1, h1)``: h0 -> h1, cubic between x0 and x1 [-].

    >>> step(0.5, 0.0, 0.0, 1.0, 2.0)
    1.0
    """
    return _f("step", x, x0, h0, x1, h1)


def step5(x, x0, h0, x1, h1):
    """ADAMS ``STEP5``: as :func:`step` with a quintic (C2) transition."""
    return _f("step5", x, x0, h0, x1, h1)


def impact(x, xdot, x1, k, e, cmax, d):
    """ADAMS ``IMPACT(x, xdot, x1, k, e, cmax, d)`` [force unit of k].

    Zero for ``x >= x1``; else ``max(0, k (x1-x)**e - STEP(x, x1-d, cmax, x1, 0) xdot)``.
    """
    return _f("impact", x, xdot, x1, k, e, cmax, d)


def bistop(x, xdot, x1, x2, k, e, cmax, d):
    """ADAMS ``BISTOP``: free for ``x1 <= x <= x2``, an impact beyond either end."""
    return _f("bistop", x, xdot, x1, x2, k, e, cmax, d)


def contact_force(p, pdot, k, n, d_max, p_max):
    """Eq. (17): ``F_n = k p**n + STEP(p, 0, 0, p_max, d_max) dp/dt`` for p > 0, >= 0 [N].

    Parameters
    ----------
    p : float or array
        Penetration [m].
    pdot : float or array
        Penetration velocity [m/s].
    k : float
        Stiffness coefficient [N/m**n].
    n : float
        Exponent [-].
    d_max : float
        Maximum damping [N*s/m].
    p_max : float
        Penetration of full damping [m].
    """
    return _f("contact", p, pdot, k, n, d_max, p_max)


def contact_force_derivatives(p, pdot, k, n, d_max, p_max):
    """(dF_n/dp [N/m], dF_n/dpdot [N*s/m]) of :func:`contact_force`."""
    return (
        _f("contact_dp", p, pdot, k, n, d_max, p_max),
        _f("contact_dv", p, pdot, k, n, d_max, p_max),
    )
