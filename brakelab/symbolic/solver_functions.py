r"""The ADAMS / SolidWorks Motion solver functions paper B uses, as sympy expressions.

Paper B builds its balancing forces with ``STEP`` (Eq. (14)) and its shoe/pad
contact with the impact function (Eq. (17)), whose damping ramp is a ``STEP``
(Eq. (18)). The definitions follow the MSC Adams solver reference:

``STEP(x, x0, h0, x1, h1)``
    ``h0`` for ``x <= x0``; ``h0 + (h1 - h0) z**2 (3 - 2 z)`` with
    ``z = (x - x0)/(x1 - x0)`` for ``x0 < x < x1``; ``h1`` for ``x >= x1``.
    C1 in ``x``.
``STEP5``
    the same with ``z**3 (10 - 15 z + 6 z**2)``; C2.
``IMPACT(x, xdot, x1, k, e, cmax, d)``
    ``max(0, k (x1 - x)**e - STEP(x, x1 - d, cmax, x1, 0) xdot)`` for ``x < x1``,
    ``0`` for ``x >= x1``. With the penetration ``p = x1 - x`` this is Eq. (17):
    ``F_n = k p**n + STEP(p, 0, 0, p_max, d_max) dp/dt`` (``n = e``,
    ``p_max = d``, ``d_max = cmax``), clipped at zero so a contact never pulls.
``BISTOP(x, xdot, x1, x2, k, e, cmax, d)``
    two-sided: an IMPACT below ``x1`` and a mirrored one above ``x2``.

Paper B's contact force, Eq. (17), with the damping ramp of Eq. (18):

.. math::

   F_n = k p^n + \mathrm{STEP}(p, 0, 0, p_{max}, d_{max}) \frac{dp}{dt}, \qquad
   \mathrm{STEP}(x, x_0, h_0, x_1, h_1) = h_0 + (h_1 - h_0) z^2 (3 - 2 z), \quad
   z = \frac{x - x_0}{x_1 - x_0}

Eq. (18) as printed, :data:`step_eq18_printed`, has ``(x2 - x1)`` where the
height difference ``(y2 - y1)`` belongs; :func:`eq18_misprint` shows the two
differ and that the printed form is not even continuous at ``x2``.
"""

from __future__ import annotations

import sympy as sp

from brakelab.symbolic.notation import symbol

# --- symbols -------------------------------------------------------------------------
x = symbol("x", "1", "argument of a solver function (a time, a distance)")
x0 = symbol("x_0", "1", "STEP: start of the transition")
x1 = symbol("x_1", "1", "STEP: end of the transition / IMPACT: free length")
x2 = symbol("x_2", "1", "STEP (Eq. 18 notation): end of the transition / BISTOP: upper free length")
h0 = symbol("h_0", "1", "STEP: value before the transition")
h1 = symbol("h_1", "1", "STEP: value after the transition")
y1 = symbol("y_1", "1", "Eq. (18): value before the transition")
y2 = symbol("y_2", "1", "Eq. (18): value after the transition")
a = symbol("a", "1", "Eq. (18): the argument")
xdot = symbol("xdot", "1", "IMPACT: time derivative of x", latex=r"\dot{x}")

p = symbol("p_n", "m", "contact penetration (paper: p)", latex="p")
pdot = symbol("pdot_n", "m/s", "penetration velocity dp/dt", latex=r"\dot{p}")
k = symbol("k", "N/m**1.5", "contact stiffness coefficient", positive=True)
n = symbol("n", "1", "contact force exponent", positive=True)
d_max = symbol("d_max", "N*s/m", "maximum contact damping", positive=True)
p_max = symbol("p_max", "m", "penetration at which d_max is reached", positive=True)
F_n = symbol("F_n", "N", "contact (normal) force")


def step(xx, xa, ha, xb, hb):
    """ADAMS ``STEP(x, x0, h0, x1, h1)``: cubic (C1) smooth step, as a Piecewise."""
    z = (xx - xa) / (xb - xa)
    return sp.Piecewise((ha, xx <= xa), (ha + (hb - ha) * z**2 * (3 - 2 * z), xx < xb), (hb, True))


def step5(xx, xa, ha, xb, hb):
    """ADAMS ``STEP5``: quintic (C2) smooth step, as a Piecewise."""
    z = (xx - xa) / (xb - xa)
    return sp.Piecewise(
        (ha, xx <= xa), (ha + (hb - ha) * z**3 * (10 - 15 * z + 6 * z**2), xx < xb), (hb, True)
    )


def impact(xx, xd, xfree, kk, e, cmax, d):
    """ADAMS ``IMPACT(x, xdot, x1, k, e, cmax, d)`` as a Piecewise (never pulls)."""
    raw = kk * (xfree - xx) ** e - step(xx, xfree - d, cmax, xfree, 0) * xd
    return sp.Piecewise((0, xx >= xfree), (sp.Max(0, raw), True))


def bistop(xx, xd, xa, xb, kk, e, cmax, d):
    """ADAMS ``BISTOP``: free between ``xa`` and ``xb``, an impact on each side."""
    lower = kk * (xa - xx) ** e - step(xx, xa - d, cmax, xa, 0) * xd
    upper = -(kk * (xx - xb) ** e) - step(xx, xb, 0, xb + d, cmax) * xd
    return sp.Piecewise((sp.Max(0, lower), xx < xa), (0, xx <= xb), (sp.Min(0, upper), True))


#: Eq. (18) with the height difference written correctly, (y2 - y1)
step_eq18 = step(a, x1, y1, x2, y2)
#: Eq. (18) as printed: "(x2 - x1)" where "(y2 - y1)" belongs
_z18 = (a - x1) / (x2 - x1)
step_eq18_printed = sp.Piecewise(
    (y1, a <= x1), (y1 + (x2 - x1) * _z18**2 * (3 - 2 * _z18), a < x2), (y2, True)
)

#: Eq. (17): F_n = k p^n + STEP(p, 0, 0, p_max, d_max) dp/dt, valid while p > 0
contact_force_eq17 = k * p**n + step(p, 0, 0, p_max, d_max) * pdot


def contact_force():
    """Eq. (17) with the IMPACT semantics: zero without penetration, never negative.

    The same expression as ``IMPACT(x, xdot, 0, k, n, d_max, p_max)`` of the gap
    ``x = -p`` (``xdot = -pdot``): see :func:`impact_equals_eq17`.
    """
    f = contact_force_eq17
    return sp.Piecewise((0, p <= 0), (0, f <= 0), (f, True))


def impact_equals_eq17() -> bool:
    """True if IMPACT of the gap ``-p`` equals Eq. (17) on every branch (p > 0)."""
    imp = impact(-p, -pdot, 0, k, n, d_max, p_max)
    probes = [
        (sp.Rational(1, 20), sp.Rational(3, 10)),
        (sp.Rational(1, 2), -2),
        (sp.Rational(7, 5), 5),
        (sp.Rational(1, 5), -sp.Rational(1, 10)),
    ]
    vals = {k: 3, n: sp.Rational(3, 2), d_max: 2, p_max: 1}
    for pv, vv in probes:
        s = {**vals, p: pv, pdot: vv}
        mine = imp.subs(s)
        eq17 = sp.Max(0, contact_force_eq17.subs(s))
        if sp.simplify(mine - eq17) != 0:
            return False
    return True


def eq18_misprint():
    """Compare Eq. (18) as printed with the STEP definition.

    Returns ``(difference, printed_value_at_x2_minus)``: the difference of the
    middle branches (zero only if ``x2 - x1 = y2 - y1``) and the printed
    function's left limit at ``a = x2``, which is ``y1 + x2 - x1``, not ``y2``.
    """
    mid_printed = step_eq18_printed.args[1][0]
    mid_right = step_eq18.args[1][0]
    diff = sp.factor(sp.simplify(mid_printed - mid_right))
    left_limit = sp.simplify(mid_printed.subs(a, x2))
    return diff, left_limit
