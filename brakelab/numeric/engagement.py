"""The braking impulse of a STEP-released spring brake, numerically (any lever, any contact).

Generated from :mod:`brakelab.symbolic.engagement` (identities E1, E2 there):

- :func:`Sigma`, :func:`X`: the STEP of the balancing force integrated once (the
  normal-force impulse per static normal force, [s]) and twice (the free flight of a
  lever before contact, [s**2]);
- :func:`stop_time`: the stop instant from the release, from J, omega, the steady
  torque, the reaction torque and the rise time alone (E2);
- :func:`contact_for_braking_time`: the first-contact instant a braking time counted
  from that contact requires, under either reading of when the reaction torque starts;
- :func:`effective_mass_for_contact`: the lever inertia reduced to the shoe that a
  first contact at ``t_c`` requires (free flight under the rising spring force);
- :func:`stop_increase`, :func:`eps_for_increase`: what E2 says of a slower force rise
  (magnet against thruster).

Units SI throughout: s, kg*m**2, 1/s, N*m, N, m, kg.
"""

from __future__ import annotations

import functools

import numpy as np
from scipy.optimize import brentq

from brakelab.cache import results
from brakelab.codegen import numeric_function
from brakelab.errors import NoStopError, ParameterError
from brakelab.numeric.solver_functions import step

#: what is generated: name -> (expression field of Engagement, summary, unit of the result)
_OF_T = {
    "Sigma_rise": ("Sigma_rise", "int_0^t STEP(tau, 0, 0, t_r, 1) dtau for 0 <= t <= t_r", "[s]"),
    "Sigma_full": ("Sigma_full", "int_0^t STEP(tau, 0, 0, t_r, 1) dtau for t >= t_r", "[s]"),
    "X_rise": ("X_rise", "double integral of the STEP for 0 <= t <= t_r", "[s**2]"),
    "X_full": ("X_full", "double integral of the STEP for t >= t_r", "[s**2]"),
}


@functools.cache
def _generated() -> dict:
    # the derivation imported here, not at the top: importing this module (every drum
    # model does) must not import sympy in a warm process (ARCHITECTURE, codegen)
    from brakelab.symbolic import engagement as S

    e = S.derive()
    out = {
        name: numeric_function(getattr(e, field), (S.t, S.t_r), name, summary, unit)
        for name, (field, summary, unit) in _OF_T.items()
    }
    out["t_stop_full"] = numeric_function(
        e.t_stop_full,
        (S.J, S.omega, S.T_s, S.T_R, S.t_r, S.t_R0, S.eps, S.t_c, S.kappa),
        "t_stop_full",
        "stop instant from the release when the drum stops after the rise, (E2)",
        "[s]",
    )
    return out


def _check_r(r):
    if not np.isfinite(r) or r <= 0:
        raise ParameterError("rise_time", r, "s", "> 0 s (the STEP of the balancing force)")


def _branches(name: str, t, r: float):
    """The generated ``name_rise`` for 0 <= t < r, ``name_full`` after; t < 0 as 0."""
    _check_r(r)
    G = _generated()
    tt = np.clip(np.asarray(t, float), 0.0, None)
    out = np.where(tt < r, G[f"{name}_rise"](np.minimum(tt, r), r), G[f"{name}_full"](tt, r))
    return out if out.ndim else float(out)


def Sigma(t, r: float):
    """int_0^t STEP(tau, 0, 0, r, 1) dtau [s]: normal-force impulse / static normal force."""
    return _branches("Sigma", t, r)


def X(t, r: float):
    """int_0^t Sigma dtau [s**2]: free travel of a lever per (static normal force / mass)."""
    return _branches("X", t, r)


def _check_eps(eps, kappa):
    if not (0 <= eps < 1):
        raise ParameterError("eps", eps, "", "0 <= eps < 1 (relative relaxation of the spring)")
    if not (0 <= kappa <= 1):
        raise ParameterError("kappa", kappa, "", "0 <= kappa <= 1")


def braking_impulse(
    t, T_s: float, r: float, eps: float = 0.0, t_c: float = 0.0, kappa: float = 0.2
):
    """int_0^t T_B dt [N*m*s] by (E1), for t >= t_c (the first contact)."""
    _check_eps(eps, kappa)
    tt = np.asarray(t, float)
    return T_s * (Sigma(tt, r) - eps * (tt - (1 - kappa) * t_c)) / (1 - eps)


def stop_time(
    J: float,
    omega: float,
    T_s: float,
    T_R: float,
    r: float,
    t_R0: float = 0.0,
    eps: float = 0.0,
    t_c: float = 0.0,
    kappa: float = 0.2,
) -> float:
    """Stop instant [s] from the release, by (E2).

    J w = T_R (t_s - t_R0) + T_s [Sigma(t_s) - eps (t_s - (1 - kappa) t_c)] / (1 - eps),
    ``T_R`` signed as in paper B (+ lifting), acting from ``t_R0`` (0: from the release);
    ``eps`` the spring's relaxation at contact and ``t_c`` the first contact (they enter
    only through the small product ``eps t_c``). No lever mass, contact law or gap
    enters otherwise.
    """
    _check_r(r)
    _check_eps(eps, kappa)
    for name, v, unit in (("J", J, "kg*m**2"), ("omega", omega, "1/s"), ("T_s", T_s, "N*m")):
        if not np.isfinite(v) or v <= 0:
            raise ParameterError(name, v, unit, f"> 0 {unit}")
    if T_s + T_R <= 0:
        raise NoStopError(
            f"parameter T_R = {T_R:g} N*m is not allowed with T_s = {T_s:g} N*m: "
            "the brake cannot stop the load (T_s + T_R must be > 0)"
        )
    ts = float(_generated()["t_stop_full"](J, omega, T_s, T_R, r, t_R0, eps, t_c, kappa))
    if ts >= r and ts >= t_R0 and ts >= t_c:
        return ts

    def f(x):
        return T_R * max(x - t_R0, 0.0) + braking_impulse(x, T_s, r, eps, t_c, kappa) - J * omega

    if f(t_c) >= 0:  # the (E1) impulse would already exceed J omega: degenerate, stop at contact
        return float(t_c)
    hi = max(r, t_c, t_R0)
    while f(hi) <= 0:
        hi *= 2
    return float(brentq(f, t_c, hi, xtol=1e-12))


def contact_for_braking_time(
    J, omega, T_s, T_R, r, t_B, reading: str = "release", eps: float = 0.0, kappa: float = 0.2
):
    """The first-contact instant t_c [s] that a braking time ``t_B`` counted from it requires.

    Solves t_c = t_s(t_c) - t_B with :func:`stop_time`; ``reading="release"``: the
    reaction torque acts from the release; ``reading="contact"``: from the first contact
    only (``t_R0 = t_c``). None if no t_c >= 0 gives ``t_B`` (the braking would be
    shorter than ``t_B`` even with the contact at the release).
    """
    if reading not in ("release", "contact"):
        raise ParameterError("reading", reading, "", "one of release, contact")

    def g(c):
        t0 = c if reading == "contact" else 0.0
        return stop_time(J, omega, T_s, T_R, r, t_R0=t0, eps=eps, t_c=c, kappa=kappa) - t_B - c

    if g(0.0) < 0:
        return None
    hi = max(r, t_B)
    while g(hi) > 0:
        hi *= 2
    return float(brentq(g, 0.0, hi, xtol=1e-12))


@results  # a root search over integrations (~1 s): kept on disk by its inputs' hash
def effective_mass_for_contact(
    N_s: float, gap: float, r: float, t_c: float, eps: float = 0.0
) -> float:
    """Least lever inertia reduced to the shoe [kg] that keeps ``gap`` open until ``t_c``.

    Released, the first lever to close is driven (reduced to its shoe) by
    (F_s0 S - k_s Delta x) H / h_s. The spring's travel Delta x is at most
    Delta x_c (u + 1) / 2, with u = x / gap this lever's share and the other lever
    taken as already closed (the most relaxation possible before the first contact),
    so the drive is at least N_s (S - eps (1 + u) / 2) / (1 - eps). Integrating
    m_eff u'' = N_s (S - eps (1 + u) / 2) / ((1 - eps) gap) from rest, a lever lighter
    than the returned value reaches u = 1 before ``t_c``. With ``eps = 0`` this is
    N_s X(t_c) / gap.
    """
    if gap <= 0:
        raise ParameterError("gap", gap, "m", "> 0 m")
    _check_eps(eps, 0.0)
    if eps == 0:
        return float(N_s * X(t_c, r) / gap)
    from scipy.integrate import solve_ivp

    def reach(m):
        c = N_s / ((1 - eps) * gap * m)

        def f(t, y):
            s = step(t, 0.0, 0.0, r, 1.0)
            return [y[1], c * max(s - eps * (1 + y[0]) / 2, 0.0)]

        sol = solve_ivp(f, (0.0, t_c), [0.0, 0.0], rtol=1e-9, atol=1e-12)
        return sol.y[0, -1] - 1.0

    hi = N_s * X(t_c, r) / gap  # the drive without relaxation: at most this mass
    lo = 1e-3 * hi
    if reach(lo) <= 0:  # the relaxed spring cannot close the gap by t_c at all
        return 0.0
    return float(brentq(reach, lo, hi, xtol=1e-9 * hi))


def stop_increase(J, omega, T_s, T_R, r1, r2, eps=0.0, t_c=(0.0, 0.0)) -> float:
    """Increase [%] of the stop instant from the release when the rise time goes from
    ``r1`` to ``r2`` [s] (e.g. magnet against thruster), by (E2); ``t_c`` the two first
    contacts (they enter only through ``eps t_c``)."""
    a = stop_time(J, omega, T_s, T_R, r1, eps=eps, t_c=t_c[0])
    b = stop_time(J, omega, T_s, T_R, r2, eps=eps, t_c=t_c[1])
    return 100.0 * (b / a - 1.0)


def eps_for_increase(J, omega, T_s, T_R, r1, r2, increase, t_c=(0.0, 0.0)):
    """The spring relaxation eps at which :func:`stop_increase` reaches ``increase`` [%];
    None if no eps in [0, 0.9] does."""

    def f(e):
        return stop_increase(J, omega, T_s, T_R, r1, r2, e, t_c) - increase

    if f(0.0) * f(0.9) > 0:
        return None
    return float(brentq(f, 0.0, 0.9, xtol=1e-9))
