"""Paper B, the TKT-300's braking times and torques of Table 3 (3-D model).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import drum_brake as DR
from brakelab.numeric import engagement as E
from brakelab.report.paper_B_shared import (
    MBS,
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

#: the lever grid over which Table 3's first contact is compared with Table 4's (m_L [kg],
#: h_M [m]); its corners test identity E2
GRID_M_L = (1.0, 2.0, 5.0, 8.0)
GRID_H_M = (0.05, 0.10, 0.30, 0.50)


def _table3_fields(r, tb_cf, paper_tb, paper_T, need) -> dict:
    """Table 3's 3-D braking time against Table 4's, by the braking-impulse identity: the
    fields of its detail (data/prose/paper_B_drum.md)."""
    m, p = r.metrics, r.params
    T, tb = m["T_B_steady"], m["braking_time"]
    p4 = DR.case("table4")
    half = 0.5 * 10.0**-2  # Table 4 prints t_B = 1.66 s (two decimals)
    c3 = DR.required_contact(p, paper_T, paper_tb, 0.5e-3)
    c4 = DR.required_contact(
        p4, paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d"), half
    )
    grid3 = DR.first_contacts(p, GRID_M_L, GRID_H_M)
    grid4 = DR.first_contacts(p4, GRID_M_L, GRID_H_M)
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
        for x in (
            _drum("table3", m_L=a, h_M=b)
            for a in (min(GRID_M_L), max(GRID_M_L))
            for b in (min(GRID_H_M), max(GRID_H_M))
        )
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
    return dict(
        t_B_def=TB_DEF.format(m["t_contact"]),
        t_B=tb,
        delta=tb - tb_cf,
        t_B_eq3=tb_cf,
        lost=_lost(r),
        pre=p["T_R"] * m["t_contact"] / (T + p["T_R"]),
        paper_tb=paper_tb,
        need=need,
        paper_T=paper_T,
        m_lo=min(GRID_M_L),
        m_hi=max(GRID_M_L),
        h_lo=min(GRID_H_M),
        h_hi=max(GRID_H_M),
        e2_pct=100 * e2,
        rise=DR.rise(p),
        c3_release=c3["release"][1],
        paper_tb4=t4,
        half=half,
        lo4=lo4,
        hi4=hi4,
        F_s0_3=st["F_s0"],
        F_s0_4=st4["F_s0"],
        ratio_lo=ratio.min(),
        ratio_hi=ratio.max(),
        c3_contact=c3["contact"][1],
        lo4c=min(c4["contact"]),
        hi4c=max(c4["contact"]),
        gap_mm=1e3 * p["gap"],
        m_need=m_need,
        eps=st["eps"],
        budget=budget,
        lever_ratio=p["L_L"] / p["h_s"],
        whole=whole,
        m_total=p["m_total"],
        ms_per_pct=1e3 * 0.01 * t4,
        lo3=min(c3["release"]),
        hi3=max(c3["release"]),
        up_pct=100 * (up - 1),
        T4=T4,
        printed_off_pct=100 * (T4 / p4["T_set"] - 1),
        lo4u=lo4u,
        hi4u=hi4u,
        overlap="overlaps" if lo4u <= max(c3["release"]) else "still misses",
        audit=_audit(r),
        convergence=_convergence("table3"),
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
        "t_B": tb,
        "T_B": T,
        "t_B_eq3": _closed_tb(p, T),
        "t_contact": m["t_contact"],
        "t_stop": m["t_stop"],
        "T_set": p["T_set"],
        "paper_t_B": paper_tb,
        "paper_T_B": paper_T,
        "F_N": T / (p["mu"] * 2 * p["R_d"]),
        "T_needed": (p["J"] * p["omega"] - p["T_R"] * paper_tb) / paper_tb,
        "T_mean": float(np.trapezoid(r.T_B[sel], r.t[sel]) / tb),
        "contact_needed": E.contact_for_braking_time(
            p["J"],
            p["omega"],
            paper_T,
            p["T_R"],
            DR.rise(p),
            paper_tb,
            "release",
            eps=r.static["eps"],
        ),
    }


@claim("B.table3.t_B.model3d", "B.table3.T_B.model3d", "B.table3.F_N.model3d")
def table3(ctx):
    from brakelab.report.prose import fill

    r = _drum("table3")
    n = table3_numbers(r)
    m = r.metrics
    si = _drum("table3", **DR.alternative())  # the SI reading of k
    si_n = table3_numbers(si)

    def text(key, **more):
        return fill("paper_B_drum", key, **more)

    return {
        "B.table3.t_B.model3d": Result(
            n["t_B"],
            None,
            text(
                "B.table3.t_B.model3d.note",
                t_contact=n["t_contact"],
                t_stop=n["t_stop"],
                contact_needed=n["contact_needed"],
            ),
            "predicted",
            diagnosis="underdetermined",
            readings=_tb_matrix(m, "B.table3.t_B.model3d", si.metrics),
            detail=text(
                "B.table3.t_B.model3d.detail",
                **_table3_fields(r, n["t_B_eq3"], n["paper_t_B"], n["paper_T_B"], n["T_needed"]),
                what_it_takes=_wit_text("B.table3.t_B.model3d"),
                ablation=_ablation_text(),
                energy_audit=_energy_audit_text(MBS),
            ),
        ),
        "B.table3.T_B.model3d": Result(
            n["T_B"],
            None,
            text("B.table3.T_B.model3d.note", T_set=n["T_set"]),
            "input",
            readings=_kd_readings(n["T_B"], "B.table3.T_B.model3d", si_n["T_B"]),
        ),
        "B.table3.F_N.model3d": Result(
            n["F_N"],
            None,
            text("B.table3.F_N.model3d.note"),
            "derived",
            readings=_kd_readings(n["F_N"], "B.table3.F_N.model3d", si_n["F_N"]),
        ),
    }
