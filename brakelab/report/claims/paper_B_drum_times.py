"""Paper B, the TKT-300's braking times and torques of Table 3 (3-D model).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import drum_brake as DR
from brakelab.numeric import engagement as E
from brakelab.report.paper_B_shared import (
    TB_DEF,
    _ablation_text,
    _audit,
    _closed_tb,
    _convergence,
    _drum,
    _energy_audit_text,
    _kd_readings,
    _lost,
    _tb_matrix,
    _wit_text,
)
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value


def _table3_note(r, tb_cf, mean_sim, paper_tb, paper_T, need):
    """Table 3's 3-D braking time against Table 4's, by the braking-impulse identity."""
    m, p = r.metrics, r.params
    T, tb = m["T_B_steady"], m["braking_time"]
    p4 = DR.case("table4")
    half = 0.5 * 10.0**-2  # Table 4 prints t_B = 1.66 s (two decimals)
    c3 = DR.required_contact(p, paper_T, paper_tb, 0.5e-3)
    c4 = DR.required_contact(
        p4, paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d"), half
    )
    grid3, grid4 = DR.first_contacts(p), DR.first_contacts(p4)
    ratio = grid3 / grid4
    st, st4 = r.static, DR.static_state(p4)
    e2 = max(
        abs(
            x.metrics["t_stop"]
            / E.stop_time(
                p["J"],
                p["omega"],
                x.static["T_static"],
                p["T_R"],
                DR.rise(p),
                eps=x.static["eps"],
                t_c=x.metrics["t_contact"],
            )
            - 1
        )
        for x in (_drum("table3", m_L=a, h_M=b) for a in (1.0, 8.0) for b in (0.05, 0.5))
    )
    lo4, hi4 = min(c4["release"]), max(c4["release"])
    # the smallest rise of Table 4's torque (0.1 % steps, up to 1 %) at which the first
    # contacts the two printed braking times need (each +- half its last digit) overlap
    T4, t4 = paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d")
    for up in 1 + 1e-3 * np.arange(11):
        c4u = DR.required_contact(p4, up * T4, t4, half)
        lo4u, hi4u = min(c4u["release"]), max(c4u["release"])
        if lo4u <= max(c3["release"]):
            break
    budget = (p["m_total"] - p["m_M"] - p["m_drum"]) * (p["L_L"] / p["h_s"]) ** 2
    whole = p["m_total"] * (p["L_L"] / p["h_s"]) ** 2
    m_need = E.effective_mass_for_contact(
        paper_value("B.table3.F_N.model3d"), p["gap"], DR.rise(p), c3["contact"][1], st["eps"]
    )
    return (
        TB_DEF.format(m["t_contact"])
        + f"brakelab: {tb:.4f} s, {tb - tb_cf:+.4f} s against Eq. (3) with the simulated "
        f"torque ({tb_cf:.4f} s): the impulse lost while the spring force still rises after "
        f"contact ({_lost(r):.4f} s) less the load's deceleration of the drum before contact "
        f"({p['T_R'] * m['t_contact'] / (T + p['T_R']):.4f} s). The paper's {paper_tb} s "
        f"needs a torque averaging {need:.1f} N m over the braking, above its steady "
        f"{paper_T} N m. Why this model's levers cannot give that together with Table 4: "
        "each lever starts and ends at rest, so the normal-force impulse is the spring's, released "
        "by the STEP of Eq. (14): int T_B dt = T_s Sigma(t) (identity E1, "
        "brakelab.numeric.engagement, any lever mass or contact law; the impact overshoot "
        "only returns the momentum the lever gathered in flight), and J w = int (T_B + T_R) "
        "dt fixes the stop instant from the release with no lever datum (E2; this model "
        f"with m_L 1 or 8 kg and h_M 0.05 or 0.5 m stops within {100 * e2:.1f} % of it). "
        "A braking time counted from the first contact then fixes that contact: "
        f"with the paper's own 3-D torques and the {DR.rise(p):g} s rise, Table 3 "
        f"({paper_tb} s) needs "
        f"t_c = {c3['release'][1]:.4f} s, Table 4 ({paper_value('B.table4.t_B.model3d')} s "
        f"+- {half:g}) needs {lo4:.4f}-{hi4:.4f} s. Before the "
        "contact the levers fly on the spring alone (same brake, gap and rise; J, T_R, mu "
        f"do not enter), and Table 3's spring preload is the lower ({st['F_s0']:.0f} N "
        f"against {st4['F_s0']:.0f} N): over the lever grid m_L 1-8 kg x h_M 0.05-0.5 m this "
        f"model's first contact is {ratio.min():.3f}-{ratio.max():.3f} times Table 4's, "
        "later, not earlier. So with this flight and the printed torques the two 3-D braking "
        "times would not fit together if the load torque acts from the release (the hoist's "
        "motor and brake switch off together; Eq. (1)). If it acted only from the first "
        "contact the two come close "
        f"(Table 3 needs t_c = {c3['contact'][1]:.4f} s, Table 4 {min(c4['contact']):.4f}-"
        f"{max(c4['contact']):.4f} s), but the first lever then must not close a "
        f"{1e3 * p['gap']:g} mm gap before that: it needs an inertia reduced to its shoe of "
        f"at least {m_need:.0f} kg (free flight under the rising spring force, spring "
        f"relaxation eps = {st['eps']:.3f} at its largest), against {budget:.0f} kg for "
        "the lever without the magnet if all the brake's mass left after magnet and drum "
        f"(Table 1) sat at its top (drawing lever ratio L_L/h_s = {p['L_L'] / p['h_s']:.2f}), "
        f"{whole:.0f} kg for the whole {p['m_total']:g} kg brake. Not an erratum: Table 4's "
        f"time moves {1e3 * 0.01 * t4:.1f} ms per 1 % of torque (Eq. (3)); Table 3 needs "
        f"{min(c3['release']):.4f}-{max(c3['release']):.4f} s (+- half its last digit), and "
        f"with its torque {100 * (up - 1):.1f} % above the printed {T4:g} N m (a 3-D "
        f"torque the paper prints 0.52 % off its input) Table 4 needs {lo4u:.4f}-{hi4u:.4f} "
        f"s, which {'overlaps' if lo4u <= max(c3['release']) else 'still misses'} it; and the "
        "paper never says where t_B starts. "
        + _audit(r) + "; " + _convergence("table3")
    )


def table3_numbers(r) -> dict:
    """Table 3 (3-D)'s numbers, as data, from the two-lever run ``r`` (``_drum("table3")``):
    times [s], torques [N*m], the normal force [N]; ``contact_needed``: the first contact
    (from the release) that identity E2 asks for the paper's t_B with its torque."""
    m, p = r.metrics, r.params
    tb, T = m["braking_time"], m["T_B_steady"]
    paper_tb = paper_value("B.table3.t_B.model3d")
    paper_T = paper_value("B.table3.T_B.model3d")
    sel = (r.t >= m["t_contact"]) & (r.t <= m["t_stop"])
    return {
        "t_B": tb, "T_B": T, "t_B_eq3": _closed_tb(p, T), "t_contact": m["t_contact"],
        "t_stop": m["t_stop"], "T_set": p["T_set"], "paper_t_B": paper_tb,
        "paper_T_B": paper_T, "F_N": T / (p["mu"] * 2 * p["R_d"]),
        "T_needed": (p["J"] * p["omega"] - p["T_R"] * paper_tb) / paper_tb,
        "T_mean": float(np.trapezoid(r.T_B[sel], r.t[sel]) / tb),
        "contact_needed": E.contact_for_braking_time(
            p["J"], p["omega"], paper_T, p["T_R"], DR.rise(p), paper_tb, "release",
            eps=r.static["eps"]),
    }


@claim("B.table3.t_B.model3d", "B.table3.T_B.model3d", "B.table3.F_N.model3d")
def table3(ctx):
    from brakelab.report.prose import fill

    r = _drum("table3")
    n = table3_numbers(r)
    m = r.metrics
    si = _drum("table3", **DR.alternative())     # the SI reading of k
    si_n = table3_numbers(si)

    def text(key, **more):
        return fill("paper_B_drum", key, **more)

    return {
        "B.table3.t_B.model3d": Result(
            n["t_B"],
            None,
            text("B.table3.t_B.model3d.note", t_contact=n["t_contact"], t_stop=n["t_stop"],
                 contact_needed=n["contact_needed"]),
            "predicted",
            diagnosis="underdetermined",
            readings=_tb_matrix(m, "B.table3.t_B.model3d", si.metrics),
            detail=_table3_note(r, n["t_B_eq3"], n["T_mean"], n["paper_t_B"], n["paper_T_B"],
                                n["T_needed"]) + ". "
            + _wit_text("B.table3.t_B.model3d") + _ablation_text() + " "
            + _energy_audit_text("with the paper's elements"),
        ),
        "B.table3.T_B.model3d": Result(
            n["T_B"], None, text("B.table3.T_B.model3d.note", T_set=n["T_set"]), "input",
            readings=_kd_readings(n["T_B"], "B.table3.T_B.model3d", si_n["T_B"]),
        ),
        "B.table3.F_N.model3d": Result(
            n["F_N"], None, text("B.table3.F_N.model3d.note"), "derived",
            readings=_kd_readings(n["F_N"], "B.table3.F_N.model3d", si_n["F_N"]),
        ),
    }
