"""Figs. 10 and 11 on the two-lever TKT-300: an upper bound on K_d from run-out and
ovality of the drum (:func:`surface_bound`), with the closing speed it rests on.
"""

from __future__ import annotations

import numpy as np

from brakelab.cache import results
from brakelab.errors import ParameterError, SolverError
from brakelab.numeric.drum_brake import lever_properties, simulate, static_state


# --- run-out / ovality: an upper bound on K_d --------------------------------------
@results  # a sweep: kept on disk by its inputs' hash (brakelab.cache.results)
def closing_speed(p, gaps) -> np.ndarray:
    """Speed [m/s] of the magnet lever's shoe at its first contact, round drum, per gap [m]."""
    out = []
    for g in gaps:
        r = simulate(p.replace(gap=float(g), runout=0.0, ovality=0.0), t_end=0.08)
        i = np.flatnonzero(r.N[0] > 0)
        if not i.size:
            raise SolverError(f"no contact of lever 1 within 0.08 s at gap {g:g} m")
        out.append(float(r.y[4, i[0]] * p["h_s"]))
    return np.asarray(out)


@results  # a sweep: kept on disk by its inputs' hash (brakelab.cache.results)
def surface_bound(p, kind: str) -> dict:
    """Upper bound on the dynamic coefficient caused by radial run-out or ovality.

    A shoe that stays in contact with a drum whose surface moves radially by
    ``a cos(n omega t)`` (run-out: ``a = e_r``, ``n = 1``; ovality: ``a = o_v / 2``
    about the mean radius, ``n = 2``) has its normal force changed by at most

    - inertia of everything that follows the surface, ``m_eff a (n omega)**2``, with
      ``m_eff`` the larger of the whole brake (``m_total``, paper B Table 1) and the
      heavier lever's inertia reduced to its shoe, ``I / h_s**2`` (a lever ratio can make
      that exceed the physical mass), amplified by
      ``1 / (1 - m_eff (n omega)**2 / k_c)`` near the contact resonance (``k_c`` the
      contact stiffness dF/dp of Eq. (17) at the static load);
    - the contact damping at full value, ``d_max a n omega`` (Eq. (17));
    - the operating spring, ``k_s (H / h_s)**2 2 a`` (both shoes pushed out);
    - the drum's own unbalance on the displaced axis, ``m_drum e_r omega**2``
      (carried by the drum hinge; added in full to stay on the safe side).

    The contact along the whole wrap arc averages the surface displacement (factor
    ``sin(n beta/2)/(n beta/2)`` < 1); the bound uses the centre line (factor 1).
    If the inertia force stays below the static normal force the shoe never lifts
    off, so there is no re-impact. The first impact meets the surface at most ``a``
    further away and approaching at ``a n omega``; its closing speed is at most
    ``v(lambda + a) + a n omega`` (``v`` from :func:`closing_speed`), which a round
    drum reaches at the gap ``gap_equivalent``; K_d of that round-drum impact
    (``Kd_impact``, magnet lever, the larger of the two) bounds the first peak.
    """
    if kind not in ("runout", "ovality"):
        raise ParameterError("kind", kind, "", "one of runout, ovality")
    n = 1 if kind == "runout" else 2
    a = p["runout"] if kind == "runout" else p["ovality"] / 2
    W = n * p["omega"]
    st = static_state(p)
    N = float(np.mean(st["N_static"]))
    k_c = p["n"] * p["k"] * (N / p["k"]) ** ((p["n"] - 1) / p["n"])
    lev = lever_properties(p)
    m_red = max(lev["I_1"], lev["I_2"]) / p["h_s"] ** 2  # lever inertia reduced to the shoe
    m_eff = max(p["m_total"], m_red)
    ratio = m_eff * W**2 / k_c
    amp = 1 / (1 - ratio) if ratio < 1 else float("inf")
    terms = dict(
        inertia=m_eff * a * W**2 * amp,
        damping=p["d_max"] * a * W,
        spring=p["k_s"] * (p["H"] / p["h_s"]) ** 2 * 2 * a,
        drum_unbalance=p["m_drum"] * p["runout"] * p["omega"] ** 2,
    )
    dN = sum(terms.values())
    common = dict(
        kind=kind,
        amplitude=a,
        frequency=W,
        N_static=N,
        k_c=k_c,
        m_eff=m_eff,
        m_reduced=m_red,
        resonance=float(np.sqrt(k_c / m_eff)),
        amplification=amp,
        terms=terms,
        dN=dN,
    )
    if not np.isfinite(dN) or terms["inertia"] >= N:
        # at or near the contact resonance: no steady bound, the shoe may lift off
        return dict(common, Kd_steady=float("inf"), lift_off=True, Kd_bound=float("inf"))
    gaps = np.linspace(0.5, 5.0, 19) * p["gap"]
    v = closing_speed(p, gaps)
    v_star = float(np.interp(p["gap"] + a, gaps, v)) + a * W
    if v_star > v[-1]:
        raise SolverError(f"closing speed {v_star:g} m/s beyond the gap grid")
    g_star = float(np.interp(v_star, v, gaps))
    r = simulate(p.replace(gap=g_star, runout=0.0, ovality=0.0), t_end=0.35)
    kd_imp = r.metrics["Kd_max"]
    arc = n * p["wrap"] / 2
    return dict(
        common,
        Kd_steady=1 + dN / N,
        lift_off=m_eff * a * W**2 * amp >= N,
        arc_factor=float(np.sin(arc) / arc),
        v_star=v_star,
        gap_equivalent=g_star,
        Kd_impact=kd_imp,
        Kd_impact_torque=r.metrics["Kd_torque"],
        Kd_bound=max(kd_imp, 1 + dN / N),
    )
