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
    _ablation_text,
    _audit,
    _disc,
    _disc_ablation_detail,
    _disc_ablation_rows,
    _disc_readings,
    _disc_si,
    _disc_wit_text,
    _dmbs,
    _drum,
    _e,
    _kd_readings,
    _mbs,
    _mbs_audit_text,
    _si_text,
    _wit,
    _wit_text,
)
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value


@claim("B.fig12", "B.fig12.Kd_case1", "B.fig12.Kd_case2", "B.fig12.Kd_case3", "B.fig12.Kd_case4")
def fig12(ctx):
    c1, c3 = _drum("fig12_case1"), _drum("fig12_case3")
    c2, c4 = _disc("table5"), _disc("fig12_case4")
    figs = ctx.figure(
        "B_fig12",
        P.fig12({1: c1, 2: c2, 3: c3, 4: c4},
                {k: paper_value(f"B.fig12.Kd_case{k}") for k in (1, 2, 3, 4)}),
    )
    k = [x.metrics["Kd_torque"] for x in (c1, c2, c3, c4)]
    ok = k[1] < k[0] and k[3] < k[2]
    n = "K_d of the braking torque (the figure's quantity): max T_B / static T_B."
    p1 = c1.params
    swap = _drum("fig12_case3", J=p1["J"], mu=p1["mu"], T_R=p1["T_R"], T_set=p1["T_set"]).metrics[
        "Kd_torque"
    ]
    # the friction force's moment on the levers (the only way mu and the sense of rotation
    # enter K_d): arms up to half the drum diameter, each case in either sense
    arms = (0.05, 0.10, 0.15)
    env = []
    for a in arms:
        k3 = [_drum("fig12_case3", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        k1 = [_drum("fig12_case1", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        env.append(max(x / y for x in k3 for y in k1))
    ratio_max = max(env)
    paper_ratio = paper_value("B.fig12.Kd_case3") / paper_value("B.fig12.Kd_case1")
    N1, N3 = (float(np.mean(x.static["N_static"])) for x in (c1, c3))
    d3 = (
        f"The paper's case 3 ({paper_value('B.fig12.Kd_case3')}) and case 1 "
        f"({paper_value('B.fig12.Kd_case1')}) are the same brake and gap; their ratio is "
        f"{paper_ratio:.3f}. In brakelab's rigid planar model K_d is a ratio of friction "
        "forces, mu N_max / mu N_static, so mu cancels; J and T_R act on the drum only and "
        "change the drum speed, which Coulomb friction (constant mu, Eq. 4) does not feel while "
        f"the linings slide; the torque settings give static shoe forces {N3:.0f} N vs "
        f"{N1:.0f} N ({100 * (N3 / N1 - 1):+.1f} %). Case 3 with case 1's J, mu, T_R, T_set "
        f"gives {swap:.3f} against {k[2]:.3f}. The only path for mu and the sense of rotation "
        "is the friction force's moment on the levers (self-energising shoes): with arms "
        f"d_f = {', '.join(f'{a:g}' for a in arms)} m (up to half the drum diameter) and each "
        f"case in either sense, the ratio stays <= {ratio_max:.3f}. The small-J cases are "
        "higher in both brakes (cases 3/1 and 4/2 of the paper): systematic, not a misprint, "
        "and a property the rigid model lacks."
    )
    def drum(cid):
        w = _wit(cid, "k")
        return (
            "K_d of the braking torque (the figure's quantity), max T_B / static T_B; the "
            "two-lever overshoot does not depend on J, T_R or mu, and the paper's elements "
            f"give {_mbs()['claims'][cid]:.3f}. With them the paper's value needs the contact "
            f"stiffness k = {_e(w['needed'])} N/m^1.5 (the two readings of its printed unit: "
            f"{_e(w['plausible_range'][0])} and {_e(w['plausible_range'][1])})."
        )

    def drum_diag(cid):
        # the paper prints k (only its unit is ambiguous) and Fig. 9 and the two cases
        # need three different k: a finding, not a missing datum
        return "bounded"

    si_kd = {cid: _drum(case, **DR.alternative()).metrics["Kd_torque"]
             for cid, case in (("B.fig12.Kd_case1", "fig12_case1"),
                               ("B.fig12.Kd_case3", "fig12_case3"))}

    k1, k3 = (_wit(f"B.fig12.Kd_case{c}", "k")["needed"] for c in (1, 3))
    one_k = (
        f"The two cases need different contact stiffnesses (case 1 {_e(k1)}, case 3 "
        f"{_e(k3)} N/m^1.5), and Fig. 9 a third: with the paper's elements no single k "
        "gives them (the paper prints k; only its unit is ambiguous: a finding). "
    )

    def drum_detail(cid):
        return (n + " " + d3 + " " + _wit_text(cid) + one_k + _si_text(cid, si_kd[cid])
                + _ablation_text())

    def drum_result(cid, value):
        return Result(value, None, drum(cid), "predicted", diagnosis=drum_diag(cid),
                      readings=_kd_readings(value, cid, si=si_kd[cid]),
                      detail=drum_detail(cid))
    disc = (
        "K_d of the braking torque, max T_B / static T_B; the pads touch together and the "
        "caliper brakes without overshoot, also with the paper's elements (pillar, lever-cam "
        "and pads on steel pins, distributed pads, armature, stop: {:.4f})."
    )
    disc_tab = ctx.table("disc_ablation", ["step", "Kd_minus_1_case2", "Kd_minus_1_case4",
                                           "t_contact_s", "t_B_s", "energy_residual"],
                         _disc_ablation_rows()[1])

    def disc_wits(cid):
        return [r for r in _dmbs()["what_it_takes"] if r["claim"] == cid]

    def disc_note(cid):
        def u(name):
            return f" {MD.SPECS[name].unit}" if MD.SPECS[name].unit else ""
        needs = " or ".join(f"{r['input']} = {_e(r['needed'])}{u(r['input'])} "
                            f"(plausible {_e(r['plausible_range'][0])}-"
                            f"{_e(r['plausible_range'][1])}{u(r['input'])})"
                            for r in disc_wits(cid) if r["needed"] is not None)
        return disc.format(_dmbs()["claims"][cid]) + (
            f" The paper's overshoot would need {needs}." if needs else "")

    def disc_diag(cid):
        # bounded unless some unknown input reaches the paper's value within its
        # plausible range (then the paper's missing datum is what decides it)
        return ("underdetermined" if any(r["plausible"] for r in disc_wits(cid))
                else "bounded")

    si_disc = {cid: _disc(case, **_disc_si()).metrics["Kd_torque"]
               for cid, case in (("B.fig12.Kd_case2", "table5"),
                                 ("B.fig12.Kd_case4", "fig12_case4"))}

    def disc_result(cid, value):
        return Result(value, None, disc_note(cid), "predicted",
                      diagnosis=disc_diag(cid), figures=[disc_tab],
                      readings=_disc_readings(value, cid, si_disc[cid]),
                      detail=n + " " + _disc_ablation_detail() + _disc_wit_text(cid)
                      + _mbs_audit_text(max([_dmbs()["audit"]["energy_residual"]]
                                            + [abs(r["energy_residual"])
                                               for r in _dmbs()["ablation"]]), "SIME 45K"))
    return {
        "B.fig12": Result(
            [round(x, 3) for x in k],
            "pass" if ok else "fail",
            "criterion: the disc brake's K_d is below the drum brake's for both "
            "input sets (cases 2 < 1, 4 < 3). " + _audit(c1, c2, c3, c4) + ".",
            "predicted",
            figs,
            null={"name": "closings without impact (K_d = 1 in both brakes: not below)",
                  "value": [1.0, 1.0, 1.0, 1.0], "passes": False},
        ),
        "B.fig12.Kd_case1": drum_result("B.fig12.Kd_case1", k[0]),
        "B.fig12.Kd_case2": disc_result("B.fig12.Kd_case2", k[1]),
        "B.fig12.Kd_case3": drum_result("B.fig12.Kd_case3", k[2]),
        "B.fig12.Kd_case4": disc_result("B.fig12.Kd_case4", k[3]),
    }
