"""Fig. 15 on the multibody TKT-300: the TKTG-300M's thruster as a piston law, what
the paper's braking-time increase asks of it (``sigma_T``), and the identification of
``sigma_T`` from that increase.
"""

from __future__ import annotations

from brakelab.numeric.drum_brake_mbs import case
from brakelab.reproduction.drum_mbs_runs import run
from brakelab.targets import paper_value


def fig15_piston_share(increase: float | None = None) -> dict:
    """What Fig. 15's increase asks of a piston law for the TKTG-300M (an estimate).

    The law: the TGM-50's piston descends at constant speed over ``t_piston`` and the
    levers follow it until the shoes touch, at the share ``sigma`` of its stroke; the
    piston then leaves the levers and the spring's force reaches the shoes at once.
    The thruster brake then stops ``J omega / (T_s + T_R)`` after ``sigma t_piston``
    (Eq. (3) from the contact, the load acting from the release: (E2) with the drum
    decelerated by T_R before it). Counted from the first contact its braking time
    is shorter than the magnet brake's (whose force still rises after contact), so the
    paper's increase can only be read from the release: ``sigma`` is where the
    thruster's stop instant is ``1 + increase / 100`` times this model's magnet brake's.
    ``increase`` [%]: default paper B's (``B.fig15.braking_time_increase``). Returns
    ``sigma``, both stop instants and the braking times from the contact.
    """
    if increase is None:
        increase = paper_value("B.fig15.braking_time_increase")
    a = run("fig15")
    q = case("fig15", actuator="thruster")
    T_s, TR = a.static["T_static"], q["T_R"]
    t_mag = a.metrics["t_stop"]
    t_thr = (1 + increase / 100.0) * t_mag
    # J w = T_R t_s + T_s (t_s - t_c): the drum decelerated by T_R from the release
    t_c = (T_s * t_thr + TR * t_thr - q["J"] * q["omega"]) / T_s
    return dict(
        sigma=t_c / q["t_piston"],
        t_contact_thruster=t_c,
        t_stop_magnet=t_mag,
        t_stop_thruster=t_thr,
        t_B_magnet=a.metrics["braking_time"],
        t_B_thruster=t_thr - t_c,
    )


def fig15_piston(sigma_T: float | None = None, **kw) -> dict:
    """Fig. 15 with the piston law (``release="piston"``) against the magnet brake.

    Returns the stop instants from the release, the braking times from the first
    contact, their increases [%] and the shoes' K_d of both brakes (Fig. 15 inputs).
    """
    extra = {} if sigma_T is None else {"sigma_T": float(sigma_T)}
    a = run("fig15", **kw)
    b = run("fig15", actuator="thruster", release="piston", **extra, **kw)
    ma, mb = a.metrics, b.metrics
    return dict(
        t_stop=(ma["t_stop"], mb["t_stop"]),
        t_B=(ma["braking_time"], mb["braking_time"]),
        increase_release=100 * (mb["t_stop"] / ma["t_stop"] - 1),
        increase_contact=100 * (mb["braking_time"] / ma["braking_time"] - 1),
        Kd=(ma["Kd_max"], mb["Kd_max"]),
        t_contact=(ma["t_contact"], mb["t_contact"]),
    )


def identify_sigma_T(increase: float | None = None) -> dict:
    """The piston's share ``sigma_T`` that gives Fig. 15's braking-time increase, read from
    the release (the only reading the law can meet, :func:`fig15_piston_share`), by the
    secant method on the dynamic simulations, started from that estimate."""
    from scipy.optimize import brentq

    if increase is None:
        increase = paper_value("B.fig15.braking_time_increase")
    s0 = fig15_piston_share(increase)["sigma"]

    def f(s):
        return fig15_piston(s)["increase_release"] - increase

    lo, hi = 0.8 * s0, min(1.0, 1.25 * s0)
    sig = brentq(f, lo, hi, xtol=1e-4)
    return dict(sigma_T=float(sig), estimate=float(s0), **fig15_piston(sig))
