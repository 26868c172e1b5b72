"""Paper B, secs. 3.3 and 4.1: the braking impulse of a spring brake released by a STEP.

The identity derived here holds for every lever mass, every contact law and every
gap, so it lets one test the paper's 3-D braking times without knowing its model.

Each lever (or caliper pillar) starts at rest and ends at rest, pressed on the
stopped drum. Integrate its moment balance about the pivot from the release
(``t = 0``) to ``t``:

    I Omega(t) = int_0^t M_spring dt - h_s int_0^t N dt   (+ gravity, friction arm)

The balancing force of Fig. 6 (pos. 2) is released by ``STEP(t, 0, F_s0, t_r, 0)``
(Eq. (14)), so the net spring moment is the static one times ``S(t) = STEP(t, 0, 0,
t_r, 1)``. With the lever at rest at the stop, ``I Omega = 0``, the normal-force
impulse is therefore the static normal force times ``Sigma(t) = int_0^t S dt``,
whatever happened in between (free flight, impact, bouncing): the impact overshoot
only hands back the momentum the lever gathered in flight. Summed over the shoes and
multiplied by ``mu R_d``:

    int_0^t T_B dt = T_s Sigma(t)                                        (E1)

with ``T_s`` the steady braking torque. One correction: the operating spring relaxes
by ``k_s Delta x`` while the levers close the gap, so at contact its net force is the
static one times ``(S - eps) / (1 - eps)``, ``eps = k_s Delta x_c / F_s0`` (a few per
cent; ``Delta x_c`` the spring's travel to the contact). Before the contact the lever
turns as ``t**4`` (early in the cubic STEP), so the relaxation's impulse there is
``eps F_s0 t_c / 5`` (``kappa = 1/5``). Then

    int_0^t T_B dt = T_s [Sigma(t) - eps (t - (1 - kappa) t_c)] / (1 - eps)   (E1)

and Eq. (1) integrated over the braking fixes the stop instant ``t_s`` (counted from
the release) without any lever mass or contact datum:

    J omega = T_R (t_s - t_R0) + T_s [Sigma(t_s) - eps (t_s - (1 - kappa) t_c)] / (1 - eps)
                                                                         (E2)

``t_R0 = 0`` when the load torque acts from the release (the hoist's motor and the
brake's magnet are switched off together; brakelab's model), ``t_R0 = t_c`` if it
were applied only from the first contact. The braking time counted from the first
contact is ``t_B = t_s - t_c``.

Before the contact a lever flies freely: the shoe travels
``x(t) = (N_s / m_eff) X(t)`` with ``X = int_0^t Sigma dt`` and ``m_eff`` the
lever's inertia reduced to the shoe, ``I / h_s**2`` (spring-stiffness change and
gravity neglected: both small, see :mod:`brakelab.numeric.engagement`). It closes
the gap ``lambda`` at ``t_c`` with ``lambda = (N_s / m_eff) X(t_c)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic import solver_functions as SF
from brakelab.symbolic.brake_symbols import (  # the brakes' shared symbols
    T_R,
    J,
    lam,  # noqa: F401 - read through this module by its users
    omega,
    t,
)
from brakelab.symbolic.notation import symbol

tau = symbol("tau", "s", "integration variable (time)", latex=r"\tau", nonnegative=True)
t_r = symbol(
    "t_r", "s", "rise time of the spring force (STEP of the balancing force)", positive=True
)
T_s = symbol("T_s", "N*m", "steady braking torque (spring force fully developed)", positive=True)
t_s = symbol("t_s", "s", "stop instant, counted from the release", positive=True)
t_c = symbol("t_c", "s", "first lining contact, counted from the release", nonnegative=True)
t_R0 = symbol("t_R0", "s", "instant from which the reaction torque acts", nonnegative=True)
N_s = symbol("N_s", "N", "static normal force on the shoe", positive=True)
m_eff = symbol("m_eff", "kg", "lever inertia reduced to the shoe, I / h_s**2", positive=True)
eps = symbol(
    "epsilon_s",
    "1",
    "relaxation of the operating spring at contact, k_s Delta x_c / F_s0",
    latex=r"\varepsilon_s",
    nonnegative=True,
)
kappa = symbol(
    "kappa",
    "1",
    "share of the pre-contact time the relaxed spring acts (1/5 for t**4)",
    latex=r"\kappa",
    nonnegative=True,
)


@dataclass(frozen=True)
class Engagement:
    S: sp.Expr  # STEP(t, 0, 0, t_r, 1), Eq. (14)
    Sigma_rise: sp.Expr  # int_0^t S dt, 0 <= t <= t_r
    Sigma_full: sp.Expr  # int_0^t S dt, t >= t_r
    X_rise: sp.Expr  # int_0^t Sigma dt, 0 <= t <= t_r
    X_full: sp.Expr  # int_0^t Sigma dt, t >= t_r
    t_stop_full: sp.Expr  # (E2) solved for t_s >= t_r, load torque from t_R0, relaxation eps
    lost: sp.Expr  # int_0^t_r (1 - S) dt: the impulse deficit of the rise, in T_s * s


@derivation
def derive() -> Engagement:
    """Integrate the STEP of the balancing force once and twice; solve (E2) for t_s >= t_r."""
    S = SF.step(t, 0, 0, t_r, 1)
    S_mid = S.args[1][0]  # the cubic branch, 0 < t < t_r
    Sigma_rise = sp.factor(sp.integrate(S_mid.subs(t, tau), (tau, 0, t)))
    Sigma_r = Sigma_rise.subs(t, t_r)
    Sigma_full = sp.expand(Sigma_r + (t - t_r))  # S = 1 after the rise
    X_rise = sp.factor(sp.integrate(Sigma_rise.subs(t, tau), (tau, 0, t)))
    X_full = sp.expand(X_rise.subs(t, t_r) + sp.integrate(Sigma_full.subs(t, tau), (tau, t_r, t)))
    impulse = T_s * (Sigma_full.subs(t, t_s) - eps * (t_s - (1 - kappa) * t_c)) / (1 - eps)
    (ts,) = sp.solve(sp.Eq(J * omega, T_R * (t_s - t_R0) + impulse), t_s)
    lost = sp.simplify(sp.integrate(1 - S_mid.subs(t, tau), (tau, 0, t_r)))
    return Engagement(S, Sigma_rise, Sigma_full, X_rise, X_full, sp.simplify(ts), lost)


def check_continuity() -> bool:
    """Sigma and X join with matching value and slope at t = t_r (so E1, E2 are smooth)."""
    e = derive()
    ok = sp.simplify(e.Sigma_rise.subs(t, t_r) - e.Sigma_full.subs(t, t_r)) == 0
    ok &= sp.simplify(sp.diff(e.Sigma_rise, t).subs(t, t_r) - 1) == 0
    ok &= sp.simplify(e.X_rise.subs(t, t_r) - e.X_full.subs(t, t_r)) == 0
    ok &= sp.simplify(sp.diff(e.X_rise - e.X_full, t).subs(t, t_r)) == 0
    return bool(ok)
