"""Paper B, Fig. 15: the TKTG-300M's thruster against the magnet brake (engagement times).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import drum_brake as DR
from brakelab.numeric import drum_brake_mbs as MB
from brakelab.numeric import engagement as E
from brakelab.plots import drum_brake as P
from brakelab.report.paper_B_shared import (
    FIRST_CONTACT,
    MBS,
    MBS_PISTON_LAW,
    PISTON_LAW,
    PRINTED_K,
    RELEASE,
    SI_K,
    STEP_LAW,
    TWO_LEVER,
    _audit,
    _closed_tb,
    _drum,
    _mbs,
    _mbs_si,
    _plausible,
)
from brakelab.report.prose import fill
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value


def _fig15_release(a, b):
    """What identity E2 says of the Fig. 15 increase counted from the release."""
    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    eps = a.static["eps"]
    target = paper_value("B.fig15.braking_time_increase")
    need = E.eps_for_increase(*args, target, t_c=tc)
    ratio = (need / (1 - need)) / (eps / (1 - eps))  # eps/(1 - eps) ~ (H/h_s)**2
    return fill(
        "paper_B_fig15",
        "release_identity",
        rigid=E.stop_increase(*args),
        model=E.stop_increase(*args, eps, tc),
        eps=eps,
        paper=target,
        need=need,
        travel=np.sqrt(ratio),
    )


def _piston_text():
    """The TKTG-300M's piston law in the multibody model, with its basis."""
    f = _mbs()["fig15_piston"]
    sigma = MB.case("fig15")["sigma_T"]
    return fill(
        "paper_B_fig15",
        "piston_law",
        t_piston=MB.case("fig15")["t_piston"],
        sigma=sigma,
        increase_release=f["increase_release"],
        increase_contact=f["increase_contact"],
        paper=paper_value("B.fig15.braking_time_increase"),
        kd_thruster=f["Kd"][1],
        kd_magnet=f["Kd"][0],
    )


def _eps_needed(a, b):
    """The spring relaxation at which identity E2 gives the paper's Fig. 15 increase."""
    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    need = E.eps_for_increase(*args, paper_value("B.fig15.braking_time_increase"), t_c=tc)
    return float("nan") if need is None else need


def _step_share(t, t2):
    """The share of a STEP from 0 at t = 0 to 1 at ``t2`` reached at ``t`` (Eq. (18),
    with the corrected middle branch)."""
    z = min(max(t / t2, 0.0), 1.0)
    return z * z * (3 - 2 * z)


def _fig15_reading(name, value, model, start, law, k=PRINTED_K) -> dict:
    """A Fig. 15 reading with its choices (data/targets.toml [judge.readings.values]):
    the drum model, the contact stiffness's reading (its SI one on its own lever values,
    data/tkt300.toml [alternatives.contact_si], judged by the plausibility criterion),
    where t_B starts, and the thruster's law."""
    return dict(
        name=name + (", k in SI (its own lever values)" if k == SI_K else ""),
        value=value,
        plausible=_plausible(k == SI_K),
        choices={"model": model, "contact_stiffness": k, "t_B_start": start, "thruster_law": law},
    )


def _direction_readings(two_lever, mbs, fmt, holds, n, n_si) -> list[dict]:
    """A Fig. 15 direction under each model x k: the two-lever model's (magnet, thruster)
    pair ``two_lever(numbers)`` of :func:`fig15_numbers` ``n`` (printed k) and ``n_si``
    (SI), the multibody model's ``mbs(fig15_piston)`` of its evidences (the piston law:
    the one thruster law its evidences run), written by ``fmt`` (one format, or the
    two-lever's and the multibody's), passing where ``holds(magnet, thruster)``."""
    f2, fm = (fmt, fmt) if isinstance(fmt, str) else fmt
    cells = (
        (TWO_LEVER, STEP_LAW, PRINTED_K, two_lever(n), f2),
        (TWO_LEVER, STEP_LAW, SI_K, two_lever(n_si), f2),
        (MBS, MBS_PISTON_LAW, PRINTED_K, mbs(_mbs()["fig15_piston"]), fm),
        (MBS, MBS_PISTON_LAW, SI_K, mbs(_mbs_si()["fig15_piston"]), fm),
    )
    return [
        _fig15_reading(f"{model}, {law}", f.format(*pair), model, FIRST_CONTACT, law, k)
        | {"passes": bool(holds(*pair))}
        for model, law, k, pair, f in cells
    ]


def fig15_numbers(a, b) -> dict:
    """Fig. 15's numbers, as data, from the magnet run ``a`` and the thruster run ``b``
    (``_drum("fig15", actuator=...)``): times [s], increases [%], peak shoe friction [N],
    the spring relaxation ``eps`` [-] and the one identity E2 asks for (``eps_needed``)."""
    ta, tb = a.metrics["braking_time"], b.metrics["braking_time"]
    t_eq3 = _closed_tb(a.params, a.params["T_set"])
    t_p = b.params["t_piston"]
    return {
        "t_B_magnet": ta,
        "t_B_thruster": tb,
        "increase": 100 * (tb / ta - 1),
        "increase_release": 100 * (b.metrics["t_stop"] / a.metrics["t_stop"] - 1),
        "increase_piston": 100 * (t_eq3 / ta - 1),
        "t_B_eq3": t_eq3,
        "F_peak_magnet": float(a.F_f[0].max()),
        "F_peak_thruster": float(b.F_f[0].max()),
        "t_stop_thruster": b.metrics["t_stop"],
        "t_piston": t_p,
        "share": _step_share(b.metrics["t_stop"], t_p),
        "eps": a.static["eps"],
        "eps_needed": _eps_needed(a, b),
        "paper_increase": paper_value("B.fig15.braking_time_increase"),
    }


@claim("B.fig15", "B.fig15.braking_time_increase", "B.fig15.lower_dynamics")
def fig15(ctx):
    a = _drum("fig15", actuator="magnet")
    b = _drum("fig15", actuator="thruster")
    n = fig15_numbers(a, b)
    # the SI reading of k (its own lever values), both actuators
    alt = DR.alternative()
    n_si = fig15_numbers(
        _drum("fig15", actuator="magnet", **alt), _drum("fig15", actuator="thruster", **alt)
    )

    def text(key, **more):
        return fill("paper_B_fig15", key, **more)

    figs = ctx.figure("B_fig15", P.fig15(a, b, n["paper_increase"]))
    return {
        "B.fig15": Result(
            None,
            "pass" if n["t_B_thruster"] > n["t_B_magnet"] else "fail",
            text("B.fig15.note", audit=_audit(a, b)),
            "derived",
            figs,
            readings=_direction_readings(
                lambda m: (m["t_B_magnet"], m["t_B_thruster"]),
                lambda f: f["t_B"],
                "t_B {:.3f} s vs {:.3f} s",
                lambda mag, thr: thr > mag,
                n,
                n_si,
            ),
        ),
        "B.fig15.braking_time_increase": Result(
            n["increase"],
            None,
            text(
                "B.fig15.braking_time_increase.note",
                t_piston=n["t_piston"],
                paper_increase=n["paper_increase"],
                eps_needed=n["eps_needed"],
                eps=n["eps"],
            ),
            "predicted",
            diagnosis="underdetermined",
            readings=[
                r
                for k, m, pist in (
                    (PRINTED_K, n, _mbs()["fig15_piston"]),
                    (SI_K, n_si, _mbs_si()["fig15_piston"]),
                )
                for r in (
                    _fig15_reading(
                        "from first contact, STEP release",
                        m["increase"],
                        TWO_LEVER,
                        FIRST_CONTACT,
                        STEP_LAW,
                        k,
                    ),
                    _fig15_reading(
                        "from release, STEP release",
                        m["increase_release"],
                        TWO_LEVER,
                        RELEASE,
                        STEP_LAW,
                        k,
                    ),
                    _fig15_reading(
                        "from first contact, piston at constant speed",
                        m["increase_piston"],
                        TWO_LEVER,
                        FIRST_CONTACT,
                        PISTON_LAW,
                        k,
                    ),
                    _fig15_reading(
                        "from release, multibody piston law (sigma_T fitted to this claim)",
                        pist["increase_release"],
                        MBS,
                        RELEASE,
                        MBS_PISTON_LAW,
                        k,
                    ),
                    _fig15_reading(
                        "from first contact, multibody piston law (same sigma_T)",
                        pist["increase_contact"],
                        MBS,
                        FIRST_CONTACT,
                        MBS_PISTON_LAW,
                        k,
                    ),
                )
            ],
            detail=text(
                "B.fig15.braking_time_increase.detail",
                t_stop_thruster=n["t_stop_thruster"],
                t_B_eq3=n["t_B_eq3"],
                release=_fig15_release(a, b),
                piston=_piston_text(),
            ),
        ),
        "B.fig15.lower_dynamics": Result(
            None,
            "pass" if n["F_peak_thruster"] < n["F_peak_magnet"] else "fail",
            text(
                "B.fig15.lower_dynamics.note",
                t_piston=n["t_piston"],
                t_stop_thruster=n["t_stop_thruster"],
                share=n["share"],
            ),
            "structural",
            # the multibody cells: the shoes' K_d (the same static force in both brakes)
            readings=_direction_readings(
                lambda m: (m["F_peak_magnet"], m["F_peak_thruster"]),
                lambda f: f["Kd"],
                ("peak shoe friction {1:.0f} N vs {0:.0f} N", "shoe K_d {1:.3f} vs {0:.3f}"),
                lambda mag, thr: thr < mag,
                n,
                n_si,
            ),
        ),
    }
