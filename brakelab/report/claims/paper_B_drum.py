"""Paper B, the TKT-300's dynamic coefficients: Figs. 1, 7-11 and Table 4 (3-D model).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import functools

import numpy as np

from brakelab.numeric import drum_brake as DR
from brakelab.numeric import drum_brake_mbs as MB
from brakelab.plots import drum_brake as P
from brakelab.report.paper_B_shared import (
    FITTED,
    PHASES,
    TB_DEF,
    TWO_LEVER,
    _ablation_detail,
    _ablation_rows,
    _ablation_text,
    _audit,
    _cells,
    _closed_tb,
    _convergence,
    _drum,
    _e,
    _energy_audit_text,
    _identification_detail,
    _kd_readings,
    _lost,
    _mbs,
    _mbs_si,
    _si_text,
    _tb_matrix,
    _wit,
    _wit_text,
)
from brakelab.report.prose import fill
from brakelab.report.registry import Result, claim
from brakelab.report.targets import targets
from brakelab.reproduction import drum_identify as DI
from brakelab.reproduction import drum_mbs_identify as MI
from brakelab.reproduction import drum_mbs_runs as MR
from brakelab.reproduction import drum_surface as DS
from brakelab.targets import paper_value


# --- TKT-300 --------------------------------------------------------------------
@claim("B.fig1")
def fig1(ctx):
    r = _drum("table4")
    m = r.metrics
    tb, T = m["braking_time"], m["T_B_steady"]
    t95 = float(r.t[np.argmax(r.T_B >= 0.95 * T)])
    off = np.flatnonzero((np.abs(r.T_B / T - 1) > 0.05) & (r.t < 0.98 * tb))  # not the stop
    t_settle = float(r.t[off[-1]]) if off.size else 0.0
    ok = t95 < 0.1 * tb and t_settle < 0.25 * tb
    figs = ctx.figure("B_fig1", P.classic_vs_model(r, T))
    return Result(
        f"T_B at 95 % after {t95:.3f} s, within 5 % after {t_settle:.3f} s (t_B = {tb:.3f} s)",
        "pass" if ok else "fail",
        "criterion (Fig. 1: 'increases very rapidly at first and then settles to a "
        "practically constant value'): 95 % of the steady torque within the first "
        "10 % of the braking time and within 5 % of it after the first 25 % "
        "(Table 4 inputs). Structural: the spring force's STEP rise over 0.1 s (an input) "
        "is short against the braking time; the classic model passes it too.",
        "structural",
        figs,
    )


def table4_numbers(r, si, mbs) -> dict:
    """Figs. 7-8 and Table 4 (3-D)'s numbers, as data: from the two-lever run ``r``
    (``_drum("table4")``), its metrics ``si`` under the SI reading of k and the multibody
    evidence ``mbs`` (``drum_mbs_evidence.evidence()``). Times [s], torques [N*m],
    lengths [m], masses [kg]."""
    m, p = r.metrics, r.params
    tb, T = m["braking_time"], m["T_B_steady"]
    tb_cf = _closed_tb(p, T)
    return {
        "t_B": tb,
        "T_B": T,
        "t_B_eq3": tb_cf,
        "delay": tb - tb_cf,
        "delay_pct": 100 * (tb / tb_cf - 1),
        "rule": abs(tb / tb_cf - 1) < 0.03,
        "t_contact": m["t_contact"],
        "Kd_1": m["Kd"]["lever1"],
        "Kd_2": m["Kd"]["lever2"],
        "Kd_1_si": si["Kd"]["lever1"],
        "Kd_2_si": si["Kd"]["lever2"],
        "m_L": p["m_L"],
        "h_M": p["h_M"],
        "T_set": p["T_set"],
        "overshoot_1": m["Kd"]["lever1"] - 1,
        "paper_overshoot_1": paper_value("B.fig8.Kd_magnet_lever") - 1,
        "paper_overshoot_2": paper_value("B.fig8.Kd_other_lever") - 1,
        "mbs_overshoot_2": mbs["identification"]["values"][MI.CLAIMS[1][0]],
    }


@claim(
    "B.fig7",
    "B.fig8",
    "B.fig8.Kd_magnet_lever",
    "B.fig8.Kd_other_lever",
    "B.table4.t_B.model3d",
    "B.table4.T_B.model3d",
)
def fig7_8(ctx):
    r = _drum("table4")
    si = _drum("table4", **DR.alternative()).metrics  # the SI reading of k
    n = table4_numbers(r, si, _mbs())

    def text(key, **more):
        return fill("paper_B_drum", key, **more)

    f7 = ctx.figure(
        "B_fig7",
        P.fig7(r, paper_value("B.table4.t_B.model3d"), paper_value("B.table4.T_B.model3d")),
    )
    f8 = ctx.figure("B_fig8", P.friction_forces(r, t_max=0.4))
    cid = "B.table4.t_B.model3d"
    # Fig. 7's readings: t_B and T_B of each model x k (the runs of Table 4's readings),
    # judged by the claim's criterion, t_B within 10 % of the paper's
    tb_T = (
        (n["t_B"], n["T_B"]),
        (si["braking_time"], si["T_B_steady"]),
        *((e["claims"][cid], e["claims"]["B.table4.T_B.model3d"]) for e in (_mbs(), _mbs_si())),
    )
    err7 = [tb / paper_value(cid) - 1 for tb, _ in tb_T]
    kd8 = (
        (n["Kd_1"], n["Kd_2"]),
        (n["Kd_1_si"], n["Kd_2_si"]),
        *(
            (e["claims"]["B.fig8.Kd_magnet_lever"], e["claims"]["B.fig8.Kd_other_lever"])
            for e in (_mbs(), _mbs_si())
        ),
    )
    return {
        "B.fig7": Result(
            None,
            "pass" if abs(err7[0]) < 0.1 else "fail",
            text("B.fig7.note", audit=_audit(r)),
            "derived",
            f7,
            readings=_cells(
                [f"t_B = {tb:.3f} s, T_B = {T:.1f} N m" for tb, T in tb_T],
                more=[dict(rel_error=e, passes=abs(e) < 0.1) for e in err7],
            ),
        ),
        "B.fig8": Result(
            None,
            "pass" if n["Kd_1"] > n["Kd_2"] else "fail",
            text("B.fig8.note", t_contact=n["t_contact"]),
            "fitted",
            f8,
            # the two levers' K_d of each model x k (the Fig. 8 K_d claims' cells)
            readings=_cells(
                [f"K_d = {a:.2f} / {b:.2f}" for a, b in kd8],
                more=[dict(passes=a > b) for a, b in kd8],
            ),
        ),
        "B.fig8.Kd_magnet_lever": Result(
            n["Kd_1"],
            None,
            text(
                "B.fig8.Kd_magnet_lever.note",
                m_L=n["m_L"],
                h_M=n["h_M"],
                overshoot_1=n["overshoot_1"],
                paper_overshoot_1=n["paper_overshoot_1"],
            ),
            "fitted",
            diagnosis="bounded",
            readings=_kd_readings(n["Kd_1"], "B.fig8.Kd_magnet_lever", n["Kd_1_si"]),
            detail=text(
                "B.fig8.Kd_magnet_lever.detail",
                fitted=FITTED,
                si=_si_text("B.fig8.Kd_magnet_lever", n["Kd_1_si"]),
                identification=_identification_detail().lstrip(),
            ),
        ),
        "B.fig8.Kd_other_lever": Result(
            n["Kd_2"],
            None,
            text(
                "B.fig8.Kd_other_lever.note",
                mbs_overshoot_2=n["mbs_overshoot_2"],
                paper_overshoot_2=n["paper_overshoot_2"],
            ),
            "fitted",
            diagnosis="bounded",
            readings=_kd_readings(n["Kd_2"], "B.fig8.Kd_other_lever", n["Kd_2_si"]),
            detail=text(
                "B.fig8.Kd_other_lever.detail",
                fitted=FITTED,
                h_M_effective=DR.alternative("fig8_effective")["h_M"],
                si=_si_text("B.fig8.Kd_other_lever", n["Kd_2_si"]),
                identification=_identification_detail().lstrip(),
            ),
        ),
        "B.table4.t_B.model3d": Result(
            None,
            None,
            text("B.table4.t_B.model3d.note", delay_pct=n["delay_pct"], t_B_eq3=n["t_B_eq3"]),
            "derived",
            readings=_tb_matrix(r.metrics, "B.table4.t_B.model3d", si),
            null={
                "name": "Eq. (3) with the simulated torque (no engagement dynamics)",
                "value": n["t_B_eq3"],
            },
            detail=text(
                "B.table4.t_B.model3d.detail",
                t_B_def=TB_DEF.format(n["t_contact"]),
                t_B_eq3=n["t_B_eq3"],
                delay_pct=n["delay_pct"],
                rule="met" if n["rule"] else "NOT met",
                delay=n["delay"],
                lost=_lost(r),
                audit=_audit(r),
                convergence=_convergence("table4"),
                energy_audit=_energy_audit_text(TWO_LEVER),
            ),
        ),
        "B.table4.T_B.model3d": Result(
            n["T_B"],
            None,
            text("B.table4.T_B.model3d.note", T_set=n["T_set"]),
            "input",
            readings=_kd_readings(n["T_B"], "B.table4.T_B.model3d", si["T_B_steady"]),
        ),
    }


#: the friction force's arm about the lever pivot tested at Fig. 9's 1.25 mm [m]
D_F_TEST = 0.05


def _kd9_arm(sense):
    """K_d at 1.25 mm (Fig. 9 inputs) with the friction arm :data:`D_F_TEST`, either sense."""
    return _drum("fig9", t_end=0.35, gap=1.25e-3, d_f=D_F_TEST, lift_sense=sense).metrics["Kd_max"]


@functools.cache
def _joint_fit():
    j = DI.joint_fit_fig8_fig9()
    a, b, e = j["best"]
    ms = sorted({r[0] for r in j["table"]})
    hs = sorted({r[1] for r in j["table"]})
    return fill(
        "paper_B_drum",
        "B.fig9.joint_fit",
        m_lo=ms[0],
        m_hi=ms[-1],
        h_lo=hs[0],
        h_hi=hs[-1],
        pairs=len(j["table"]),
        m_best=a,
        h_best=b,
        miss_pct=100 * e,
    )


#: Fig. 9's gaps [mm]: the paper's (its property is scored on them) and the scan's
PAPER_GAPS = (0.6, 0.75, 1.0, 1.3)
FIG9_GAPS = (0.3, 0.45, 0.6, 0.75, 0.9, 1.0, 1.15, 1.25, 1.3)


def fig9_property(k: dict) -> dict:
    """Fig. 9's scored property of a K_d scan ``k`` ({gap [mm]: K_d}, with 0.3 mm and the
    paper's gaps): ``rises`` over the paper's gaps, the mean slopes [1/mm] from 0.6 to
    1.3 mm (``above``) and from 0.3 to 0.6 mm (``below``), ``rapid`` (above > below), and
    ``text``, the slopes in words."""
    g = PAPER_GAPS
    rises = all(k[a] < k[b] for a, b in zip(g, g[1:], strict=False))
    lo_gap = min(k)
    above = (k[g[-1]] - k[g[0]]) / (g[-1] - g[0])
    below = (k[g[0]] - k[lo_gap]) / (g[0] - lo_gap)
    return dict(
        rises=rises,
        rapid=above > below,
        above=above,
        below=below,
        text=f"slope above {g[0]:g} mm {above:.2f}/mm, below {below:.2f}/mm",
    )


def _fig9_others(props) -> str:
    """What the non-primary readings of the model x k matrix say of Fig. 9's property
    (``props``: :func:`fig9_property` of the four scans, in :func:`_cells`' order)."""
    names = (
        "",
        "the two-lever model under the SI reading of k",
        "the model with the paper's elements (shoe bushings, contact over the wrap)",
        "that model under the SI reading of k",
    )
    ok = [i for i in (1, 2, 3) if props[i]["rises"] and props[i]["rapid"]]
    each = "; ".join(f"{names[i]}: {props[i]['text']}" for i in (1, 2, 3))
    if not ok:
        return fill("paper_B_drum", "B.fig9.monotonic.others_none", each=each)
    return fill(
        "paper_B_drum",
        "B.fig9.monotonic.others_some",
        g_mid=PAPER_GAPS[0],
        each=each,
        which=" and ".join(names[i] for i in ok) + (" rises" if len(ok) == 1 else " rise"),
    )


def _mm(scan: dict) -> dict:
    """A scan keyed by the gap in m as {gap [mm]: K_d}."""
    return {round(1e3 * g, 6): v for g, v in scan.items()}


@claim("B.fig9", "B.fig9.Kd_at_1.25mm", "B.fig9.monotonic")
def fig9(ctx):
    gaps = list(FIG9_GAPS)
    kd = [_drum("fig9", t_end=0.35, gap=g * 1e-3).metrics["Kd_max"] for g in gaps]
    k = dict(zip(gaps, kd, strict=False))
    paper_gaps = list(PAPER_GAPS)
    alt = DR.alternative()
    # the scan under each model x k: the two-lever model's over the same gaps, the
    # multibody model's over the property's (its evidences, K_d of the larger shoe)
    scans = (
        k,
        {g: _drum("fig9", t_end=0.35, gap=g * 1e-3, **alt).metrics["Kd_max"] for g in gaps},
        _mm(_mbs()["fig9_scan"]),
        _mm(_mbs_si()["fig9_scan"]),
    )
    props = [fig9_property(x) for x in scans]
    mono, rapid = props[0]["rises"], props[0]["rapid"]
    figs = ctx.figure(
        "B_fig9", P.fig9(gaps, kd, 1.25, paper_value("B.fig9.Kd_at_1.25mm"), paper_gaps)
    )
    ctx.table("B_fig9", ["gap_mm", "Kd"], [[g, f"{x:.4f}"] for g, x in zip(gaps, kd, strict=False)])
    ab_gaps, ab_rows = _ablation_rows()
    ab = ctx.table(
        "drum_ablation",
        [
            "step",
            *(f"Kd_{1e3 * x:g}mm" for x in ab_gaps),
            "t_contact_s",
            "t_B_s",
            "energy_residual",
        ],
        ab_rows,
    )
    w = _wit("B.fig9.Kd_at_1.25mm", "k")
    si = scans[1][1.25]
    three_k = fill(
        "paper_B_drum",
        "B.fig9.Kd_at_1.25mm.three_k",
        si=si,
        k_needed=_e(w["needed"]),
        k_case1=_e(_wit("B.fig12.Kd_case1", "k")["needed"]),
        k_case3=_e(_wit("B.fig12.Kd_case3", "k")["needed"]),
    )
    cid = "B.fig9.Kd_at_1.25mm"
    gap_fig8 = round(1e3 * DR.case("table4")["gap"], 6)  # Fig. 8's gap [mm]
    g = PAPER_GAPS
    return {
        "B.fig9": Result(
            None,
            "pass" if mono else "fail",
            fill(
                "paper_B_drum",
                "B.fig9.note",
                gaps=gaps,
                T_R=DR.case("fig9")["T_R"],
                paper_gaps=" < ".join(f"{x:g}" for x in g),
            ),
            "predicted",
            figs,
            # each reading's K_d by gap: the multibody scans run at the property's gaps
            readings=_cells(
                [{f"{g:g} mm": round(v, 3) for g, v in x.items()} for x in scans],
                more=[dict(passes=p["rises"]) for p in props],
            ),
            null={
                "name": "a closing without impact (K_d = 1 at every gap: no rise)",
                "value": 1.0,
                "passes": False,
            },
        ),
        "B.fig9.Kd_at_1.25mm": Result(
            k[1.25],
            None,
            fill(
                "paper_B_drum",
                "B.fig9.Kd_at_1.25mm.note",
                gap=1.25,
                paper_range=_kd9_range(),
                k_needed=_e(w["needed"]),
                k_lo=_e(w["plausible_range"][0]),
                k_hi=_e(w["plausible_range"][1]),
            ),
            "predicted",
            diagnosis="bounded",
            figures=[ab],
            readings=_kd_readings(k[1.25], cid, si=si),
            detail=fill(
                "paper_B_drum",
                "B.fig9.Kd_at_1.25mm.detail",
                three_k=three_k,
                si_text=_si_text(cid, si),
                ablation_detail=_ablation_detail(),
                ablation=_ablation_text(),
                what_it_takes=_wit_text(cid),
                gap=1.25,
                gap_fig8=gap_fig8,
                ratio=k[1.25] / k[gap_fig8],
                paper_ratio=paper_value(cid) / paper_value("B.fig8.Kd_magnet_lever"),
                d_f=D_F_TEST,
                kd_energising=_kd9_arm(-1.0),
                kd_deenergising=_kd9_arm(1.0),
                joint_fit=_joint_fit(),
            ),
        ),
        "B.fig9.monotonic": Result(
            None,
            "pass" if (mono and rapid) else "fail",
            fill(
                "paper_B_drum",
                "B.fig9.monotonic.note",
                g_lo=min(gaps),
                g_mid=g[0],
                g_hi=g[-1],
                why=""
                if (mono and rapid)
                else " "
                + fill(
                    "paper_B_drum",
                    "B.fig9.monotonic.why",
                    g_mid=g[0],
                    slopes=props[0]["text"],
                    others=_fig9_others(props),
                ),
            ),
            "predicted",
            # no reading of the matrix with the rapid rise: no model of the stated class
            # reaches the shape (bounded); one that has it: the primary lacks its elements
            diagnosis=None
            if (mono and rapid)
            else ("model" if any(p["rises"] and p["rapid"] for p in props[1:]) else "bounded"),
            readings=_cells(
                [p["text"] for p in props],
                more=[dict(passes=p["rises"] and p["rapid"]) for p in props],
            ),
            null={
                "name": "a closing without impact (K_d = 1 at every gap: no rise)",
                "value": 1.0,
                "passes": False,
            },
        ),
    }


@functools.cache
def _surface_bound(name, kind, alt=False):
    return DS.surface_bound(DR.case(name, **(DR.alternative() if alt else {})), kind)


def _mbs_surface(cid):
    return fill(
        "paper_B_drum",
        "B.fig10_11.mbs_surface",
        kd=_mbs()["claims"][cid],
        phases_mbs=len(MR.PHASES),
        paper=paper_value(cid),
        n_c=MB.case("fig10")["n_c"],
    )


def _kd9_range() -> str:
    """The gaps at which paper B reads Fig. 9's K_d (its target's quantity, data)."""
    return targets()["B.fig9.Kd_at_1.25mm"].quantity.rsplit("gap of ", 1)[1]


@claim("B.fig10", "B.fig10.Kd_runout", "B.fig11", "B.fig11.Kd_oval")
def fig10_11(ctx):
    r0 = _drum("fig12_case3")
    # the paper gives no phase of the run-out / major axis at the release: take the
    # worst of 12 phases (30 deg apart)
    re_all = [_drum("fig10", phi_e=float(a)) for a in PHASES]
    ro_all = [_drum("fig11", phi_o=float(a)) for a in PHASES]
    re = max(re_all, key=lambda x: x.metrics["Kd_torque"])
    ro = max(ro_all, key=lambda x: x.metrics["Kd_torque"])
    f10 = ctx.figure("B_fig10", P.fig10(r0, re, paper_value("B.fig10.Kd_runout")))
    f11 = ctx.figure("B_fig11", P.fig11(r0, ro, paper_value("B.fig11.Kd_oval")))
    k0, ke, ko = (x.metrics["Kd_torque"] for x in (r0, re, ro))
    rng_e = [x.metrics["Kd_torque"] for x in re_all]
    rng_o = [x.metrics["Kd_torque"] for x in ro_all]
    be, be2 = _surface_bound("fig10", "runout"), _surface_bound("fig10", "runout", True)
    bo, bo2 = _surface_bound("fig11", "ovality"), _surface_bound("fig11", "ovality", True)
    kd9 = paper_value("B.fig9.Kd_at_1.25mm")

    k_si = _e(DR.alternative()["k"])

    def other(b2):
        if np.isfinite(b2["Kd_bound"]):
            return fill(
                "paper_B_drum", "B.fig10_11.other.bound", k_si=k_si, bound_si=b2["Kd_bound"]
            )
        return fill(
            "paper_B_drum",
            "B.fig10_11.other.resonance",
            k_si=k_si,
            f_res=b2["resonance"] / (2 * np.pi),
            f_exc=b2["frequency"] / (2 * np.pi),
            inertia=b2["terms"]["inertia"],
            phases=len(PHASES),
            worst_si=b2["model_worst"],
        )

    alt = DR.alternative()
    for b2, name, ph in ((be2, "fig10", "phi_e"), (bo2, "fig11", "phi_o")):
        if "model_worst" not in b2:
            b2["model_worst"] = max(
                _drum(name, **alt, **{ph: float(a)}).metrics["Kd_torque"] for a in PHASES
            )

    def short(b, b2, paper, k_model):
        tail = (
            fill("paper_B_drum", "B.fig10_11.short.si_bound", bound_si=b2["Kd_bound"])
            if np.isfinite(b2["Kd_bound"])
            else fill("paper_B_drum", "B.fig10_11.short.si_none", worst_si=b2["model_worst"])
        )
        return fill(
            "paper_B_drum",
            "B.fig10_11.short",
            phases=len(PHASES),
            k_model=k_model,
            bound=b["Kd_bound"],
            paper=paper,
            tail=tail,
        )

    def readings(k_model, b2, cid):
        return _kd_readings(k_model, cid, si=b2["model_worst"])

    def why(b, paper):
        t = b["terms"]
        return fill(
            "paper_B_drum",
            "B.fig10_11.why",
            amplitude_mm=1e3 * b["amplitude"],
            frequency=b["frequency"],
            m_eff=b["m_eff"],
            m_reduced=b["m_reduced"],
            amplification=b["amplification"],
            inertia=t["inertia"],
            damping=t["damping"],
            spring=t["spring"],
            drum_unbalance=t["drum_unbalance"],
            dN=b["dN"],
            N_static=b["N_static"],
            Kd_steady=b["Kd_steady"],
            arc_factor=b["arc_factor"],
            lift_off=b["lift_off"],
            v_star=b["v_star"],
            gap_equivalent_mm=1e3 * b["gap_equivalent"],
            Kd_impact=b["Kd_impact"],
            Kd_impact_torque=b["Kd_impact_torque"],
            kd9=kd9,
            kd9_range=_kd9_range(),
            bound=b["Kd_bound"],
            paper=paper,
        )

    def bounded(cid, k_model, b, b2, rng):
        """The Fig. 10 / Fig. 11 K_d claim: a fail by the bound of ``b``, the SI reading ``b2``."""
        paper = paper_value(cid)
        return Result(
            k_model,
            None,
            short(b, b2, paper, k_model),
            "predicted",
            diagnosis="bounded",
            readings=readings(k_model, b2, cid),
            detail=fill(
                "paper_B_drum",
                "B.fig10_11.detail",
                why=why(b, paper),
                other=other(b2),
                si_text=_si_text(cid, b2["model_worst"]),
                note=fill(
                    "paper_B_drum", "B.fig10_11.note", phases=len(PHASES), lo=min(rng), hi=max(rng)
                ),
                mbs_surface=_mbs_surface(cid),
            ),
        )

    # the directions under each model x k: the round drum (Fig. 12 case 3's inputs) and
    # the worst phase of the run-out / ovality (the K_d claims' cells)
    round_si = _drum("fig12_case3", **alt).metrics["Kd_torque"]

    def raised(cid, k_model, b2):
        pairs = (
            (k0, k_model),
            (round_si, b2["model_worst"]),
            *((e["claims"]["B.fig12.Kd_case3"], e["claims"][cid]) for e in (_mbs(), _mbs_si())),
        )
        return _cells(
            [f"K_d {a:.3f} -> {b:.3f}" for a, b in pairs],
            more=[dict(passes=b > a) for a, b in pairs],
        )

    return {
        "B.fig10": Result(
            None,
            "pass" if ke > k0 else "fail",
            "criterion: run-out raises the peak friction moment. " + _audit(r0, re) + ".",
            "predicted",
            f10,
            readings=raised("B.fig10.Kd_runout", ke, be2),
            null={
                "name": "a drum whose run-out the shoes do not feel (K_d of the round drum)",
                "value": round(k0, 4),
                "passes": False,
            },
        ),
        "B.fig10.Kd_runout": bounded("B.fig10.Kd_runout", ke, be, be2, rng_e),
        "B.fig11": Result(
            None,
            "pass" if ko > k0 else "fail",
            "criterion: ovality raises the peak friction moment. " + _audit(ro) + ".",
            "predicted",
            f11,
            readings=raised("B.fig11.Kd_oval", ko, bo2),
            null={
                "name": "a drum whose ovality the shoes do not feel (K_d of the round drum)",
                "value": round(k0, 4),
                "passes": False,
            },
        ),
        "B.fig11.Kd_oval": bounded("B.fig11.Kd_oval", ko, bo, bo2, rng_o),
    }
