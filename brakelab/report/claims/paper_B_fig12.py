"""Paper B, Fig. 12: the dynamic coefficients of the drum and the disc brake compared.

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import disc_brake_mbs as MD
from brakelab.numeric import drum_brake as DR
from brakelab.plots import drum_brake as P
from brakelab.report.paper_B_shared import (
    LUMPED,
    MBS,
    PRINTED_K,
    REBUILT,
    SI_K,
    TWO_LEVER,
    _ablation_text,
    _audit,
    _disc,
    _disc_ablation_detail,
    _disc_ablation_rows,
    _disc_readings,
    _disc_si,
    _disc_wit_text,
    _dmbs,
    _dmbs_si,
    _drum,
    _e,
    _kd_readings,
    _mbs,
    _mbs_audit_text,
    _mbs_si,
    _plausible,
    _si_text,
    _wit,
    _wit_text,
)
from brakelab.report.prose import fill
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value

#: the friction force's arms about the lever pivots tested for Fig. 12's cases 1/3 [m]
#: (up to half the drum diameter)
ARMS = (0.05, 0.10, 0.15)


def _pair_readings(k, si_kd, si_disc) -> list[dict]:
    """Fig. 12's direction under each drum model x disc model x contact stiffness (one k
    for both brakes, as the paper gives one contact): the four cases' K_d (``k``: the
    primary models' with the printed k; ``si_kd``, ``si_disc``: the planar models' under
    the SI reading, by claim ID; the multibody models' from their evidences), passing when
    the disc brake is below the drum brake for both input sets; ``plausible``: the drum's
    set (the disc's data are the drawing's, not judged)."""
    ids = ("B.fig12.Kd_case1", "B.fig12.Kd_case2", "B.fig12.Kd_case3", "B.fig12.Kd_case4")
    drum = {
        (TWO_LEVER, PRINTED_K): (k[0], k[2]),
        (TWO_LEVER, SI_K): (si_kd[ids[0]], si_kd[ids[2]]),
        (MBS, PRINTED_K): (_mbs()["claims"][ids[0]], _mbs()["claims"][ids[2]]),
        (MBS, SI_K): (_mbs_si()["claims"][ids[0]], _mbs_si()["claims"][ids[2]]),
    }
    disc = {
        (LUMPED, PRINTED_K): (k[1], k[3]),
        (LUMPED, SI_K): (si_disc[ids[1]], si_disc[ids[3]]),
        (REBUILT, PRINTED_K): (_dmbs()["claims"][ids[1]], _dmbs()["claims"][ids[3]]),
        (REBUILT, SI_K): (_dmbs_si()["claims"][ids[1]], _dmbs_si()["claims"][ids[3]]),
    }
    out = []
    for kk in (PRINTED_K, SI_K):
        for dm in (TWO_LEVER, MBS):
            for cm in (LUMPED, REBUILT):
                (a, c), (b, d) = drum[dm, kk], disc[cm, kk]
                out.append(
                    dict(
                        name=f"{dm} drum, {cm} disc" + (", k in SI" if kk == SI_K else ""),
                        value=[round(x, 3) for x in (a, b, c, d)],
                        choices={"model": [dm, cm], "contact_stiffness": kk},
                        plausible=_plausible(kk == SI_K),
                        passes=bool(b < a and d < c),
                    )
                )
    return out


@claim("B.fig12", "B.fig12.Kd_case1", "B.fig12.Kd_case2", "B.fig12.Kd_case3", "B.fig12.Kd_case4")
def fig12(ctx):
    c1, c3 = _drum("fig12_case1"), _drum("fig12_case3")
    c2, c4 = _disc("table5"), _disc("fig12_case4")
    figs = ctx.figure(
        "B_fig12",
        P.fig12(
            {1: c1, 2: c2, 3: c3, 4: c4},
            {k: paper_value(f"B.fig12.Kd_case{k}") for k in (1, 2, 3, 4)},
        ),
    )
    k = [x.metrics["Kd_torque"] for x in (c1, c2, c3, c4)]
    ok = k[1] < k[0] and k[3] < k[2]
    n = fill("paper_B_fig12", "B.fig12.quantity")
    p1 = c1.params
    swap = _drum("fig12_case3", J=p1["J"], mu=p1["mu"], T_R=p1["T_R"], T_set=p1["T_set"]).metrics[
        "Kd_torque"
    ]
    # the friction force's moment on the levers (the only way mu and the sense of rotation
    # enter K_d): arms up to half the drum diameter, each case in either sense
    arms = ARMS
    env = []
    for a in arms:
        k3 = [_drum("fig12_case3", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        k1 = [_drum("fig12_case1", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        env.append(max(x / y for x in k3 for y in k1))
    ratio_max = max(env)
    paper_ratio = paper_value("B.fig12.Kd_case3") / paper_value("B.fig12.Kd_case1")
    N1, N3 = (float(np.mean(x.static["N_static"])) for x in (c1, c3))
    d3 = fill(
        "paper_B_fig12",
        "B.fig12.drum.cases",
        paper_3=paper_value("B.fig12.Kd_case3"),
        paper_1=paper_value("B.fig12.Kd_case1"),
        paper_ratio=paper_ratio,
        N3=N3,
        N1=N1,
        dN_pct=100 * (N3 / N1 - 1),
        swap=swap,
        kd3=k[2],
        arms=", ".join(f"{a:g}" for a in arms),
        ratio_max=ratio_max,
    )

    def drum(cid):
        w = _wit(cid, "k")
        return fill(
            "paper_B_fig12",
            "B.fig12.drum.note",
            kd_mbs=_mbs()["claims"][cid],
            k_needed=_e(w["needed"]),
            k_lo=_e(w["plausible_range"][0]),
            k_hi=_e(w["plausible_range"][1]),
        )

    def drum_diag(cid):
        # the paper prints k (only its unit is ambiguous) and Fig. 9 and the two cases
        # need three different k: a finding, not a missing datum
        return "bounded"

    si_kd = {
        cid: _drum(case, **DR.alternative()).metrics["Kd_torque"]
        for cid, case in (("B.fig12.Kd_case1", "fig12_case1"), ("B.fig12.Kd_case3", "fig12_case3"))
    }

    k1, k3 = (_wit(f"B.fig12.Kd_case{c}", "k")["needed"] for c in (1, 3))
    one_k = fill("paper_B_fig12", "B.fig12.drum.one_k", k1=_e(k1), k3=_e(k3))

    def drum_detail(cid):
        return fill(
            "paper_B_fig12",
            "B.fig12.drum.detail",
            quantity=n,
            cases=d3,
            what_it_takes=_wit_text(cid),
            one_k=one_k,
            si_text=_si_text(cid, si_kd[cid]),
            ablation=_ablation_text(),
        )

    def drum_result(cid, value):
        return Result(
            value,
            None,
            drum(cid),
            "predicted",
            diagnosis=drum_diag(cid),
            readings=_kd_readings(value, cid, si=si_kd[cid]),
            detail=drum_detail(cid),
        )

    disc_tab = ctx.table(
        "disc_ablation",
        ["step", "Kd_minus_1_case2", "Kd_minus_1_case4", "t_contact_s", "t_B_s", "energy_residual"],
        _disc_ablation_rows()[1],
    )

    def disc_wits(cid):
        return [r for r in _dmbs()["what_it_takes"] if r["claim"] == cid]

    def disc_note(cid):
        def u(name):
            return f" {MD.SPECS[name].unit}" if MD.SPECS[name].unit else ""

        needs = " or ".join(
            f"{r['input']} = {_e(r['needed'])}{u(r['input'])} "
            f"(plausible {_e(r['plausible_range'][0])}-"
            f"{_e(r['plausible_range'][1])}{u(r['input'])})"
            for r in disc_wits(cid)
            if r["needed"] is not None
        )
        return fill(
            "paper_B_fig12",
            "B.fig12.disc.note",
            kd_mbs=_dmbs()["claims"][cid],
            needs=" " + fill("paper_B_fig12", "B.fig12.disc.needs", needs=needs) if needs else "",
        )

    def disc_diag(cid):
        # bounded unless some unknown input reaches the paper's value within its
        # plausible range (then the paper's missing datum is what decides it)
        return "underdetermined" if any(r["plausible"] for r in disc_wits(cid)) else "bounded"

    si_disc = {
        cid: _disc(case, **_disc_si()).metrics["Kd_torque"]
        for cid, case in (("B.fig12.Kd_case2", "table5"), ("B.fig12.Kd_case4", "fig12_case4"))
    }

    def disc_result(cid, value):
        return Result(
            value,
            None,
            disc_note(cid),
            "predicted",
            diagnosis=disc_diag(cid),
            figures=[disc_tab],
            readings=_disc_readings(value, cid, si_disc[cid]),
            detail=fill(
                "paper_B_fig12",
                "B.fig12.disc.detail",
                quantity=n,
                ablation=_disc_ablation_detail(),
                what_it_takes=_disc_wit_text(cid),
                audit=_mbs_audit_text(
                    max(
                        [_dmbs()["audit"]["energy_residual"]]
                        + [abs(r["energy_residual"]) for r in _dmbs()["ablation"]]
                    ),
                    "SIME 45K",
                ),
            ),
        )

    return {
        "B.fig12": Result(
            None,
            "pass" if ok else "fail",
            fill("paper_B_fig12", "B.fig12.note", audit=_audit(c1, c2, c3, c4)),
            "predicted",
            figs,
            readings=_pair_readings(k, si_kd, si_disc),
            null={
                "name": "closings without impact (K_d = 1 in both brakes: not below)",
                "value": [1.0, 1.0, 1.0, 1.0],
                "passes": False,
            },
        ),
        "B.fig12.Kd_case1": drum_result("B.fig12.Kd_case1", k[0]),
        "B.fig12.Kd_case2": disc_result("B.fig12.Kd_case2", k[1]),
        "B.fig12.Kd_case3": drum_result("B.fig12.Kd_case3", k[2]),
        "B.fig12.Kd_case4": disc_result("B.fig12.Kd_case4", k[3]),
    }
