"""What paper B's TKT-300 claims read of the multibody model: its value keyed by claim
ID (:func:`drum_claims`) and the report's heavy evidence (:func:`evidence`, kept on disk
by :func:`brakelab.cache.results`; :data:`brakelab.report.prewarm.HEAVY` names it).
"""

from __future__ import annotations

import numpy as np

from brakelab.cache import results
from brakelab.numeric.drum_brake_mbs import (
    case,
)
from brakelab.reproduction.drum_mbs_ablation import ABLATION_STEPS, ablation
from brakelab.reproduction.drum_mbs_identify import (
    IDENTIFIED,
    _residuals,
    claim_values,
    identifiability,
    identification_jacobian,
    identification_targets,
)
from brakelab.reproduction.drum_mbs_runs import fig9_curve, fig15_increase, run, surface_kd
from brakelab.reproduction.drum_mbs_what_it_takes import what_it_takes
from brakelab.reproduction.fig15_piston import fig15_piston


def drum_claims(**kw) -> dict:
    """This model's value for each TKT-300 dynamic claim of paper B (claim ID -> value).

    Fig. 15 three ways: ``B.fig15.braking_time_increase`` with the thruster's force
    released by a STEP over t_piston, from the first contact (predicted);
    ``B.fig15.piston_increase_release`` with the piston law, from the release (fitted:
    ``sigma_T`` comes from it); ``B.fig15.lower_dynamics``: (magnet, piston thruster)
    K_d of the shoes (predicted).

    K_d of Figs. 8, 9 per shoe's friction force (the paper's definition); Figs. 10-12 on
    the braking torque, as the two-lever model's claims; t_B from the first contact to
    the stop; T_B the steady torque; F_N = T_B / (mu D_d).
    """
    r4 = run("table4", **kw)
    r3 = run("table3", **kw)
    f9 = fig9_curve(**kw)
    out = {
        "B.fig8.Kd_magnet_lever": run("table4", 0.35, **kw).metrics["Kd"]["lever1"],
        "B.fig8.Kd_other_lever": run("table4", 0.35, **kw).metrics["Kd"]["lever2"],
        "B.fig9.Kd_at_1.25mm": f9["Kd_1p25"],
        "B.fig9.ratio_1.25_0.75": f9["ratio_1p25_0p75"],
        "B.fig9.monotonic": bool(np.all(np.diff(list(f9["Kd"].values())) > 0)),
        "B.fig10.Kd_runout": surface_kd("fig10", "runout", **kw),
        "B.fig11.Kd_oval": surface_kd("fig11", "ovality", **kw),
        "B.fig12.Kd_case1": run("fig12_case1", 0.35, **kw).metrics["Kd_torque"],
        "B.fig12.Kd_case3": run("fig12_case3", 0.35, **kw).metrics["Kd_torque"],
        "B.fig15.braking_time_increase": fig15_increase(**kw),
        "B.fig15.piston_increase_release": fig15_piston(**kw)["increase_release"],
        "B.fig15.lower_dynamics": fig15_piston(**kw)["Kd"],
        "B.table3.t_B.model3d": r3.metrics["braking_time"],
        "B.table3.T_B.model3d": r3.metrics["T_B_steady"],
        "B.table3.F_N.model3d": r3.metrics["N_mean_steady"],
        "B.table4.t_B.model3d": r4.metrics["braking_time"],
        "B.table4.T_B.model3d": r4.metrics["T_B_steady"],
    }
    return out


#: the gaps of Fig. 9's scored property (``B.fig9.monotonic``: the paper's gaps 0.6, 0.75,
#: 1.0, 1.3 mm and 0.3 mm below them, for the slope under 0.6 mm) [m]
FIG9_SCAN_GAPS = (0.3e-3, 0.6e-3, 0.75e-3, 1.0e-3, 1.3e-3)


def _ablation_is_this_model() -> bool:
    """Whether the ablation's last step runs this model with its own values (its K_d at a
    gap is then this model's, and is reused by :func:`fig9_scan`)."""
    last = dict(ABLATION_STEPS[-1][1])
    n_c = case("fig9")["n_c"]
    last = {k: (n_c if (k == "n_c" and v is None) else v) for k, v in last.items()}
    return case("fig9", **last).values == case("fig9").values


def fig9_scan(known=None, **kw) -> dict:
    """K_d (larger shoe) at each gap of :data:`FIG9_SCAN_GAPS` [m] (Fig. 9 inputs, 0.35 s
    runs, ``kw`` on top): ``{gap: K_d}``. ``known``: K_d already computed for this model
    with the same ``kw`` (``{gap: K_d}``, e.g. the ablation's last row), taken as they
    are; the other gaps are run."""
    known = known or {}
    return {
        float(g): (
            known[float(g)]
            if float(g) in known
            else run("fig9", 0.35, gap=float(g), **kw).metrics["Kd_max"]
        )
        for g in FIG9_SCAN_GAPS
    }


#: the missed claims :func:`evidence` asks :func:`what_it_takes` about, with the inputs
#: (Figs. 10, 11 left out: their 3-phase scans cost most and the two-lever model's surface
#: bound covers them; the rise time, outside its stated range for both, left out)
EVIDENCE_MISSED = (
    ("B.fig9.Kd_at_1.25mm", ("k",)),
    ("B.fig12.Kd_case1", ("k", "m_a")),
    ("B.fig12.Kd_case3", ("k", "m_a")),
    ("B.table3.t_B.model3d", ("m_a",)),
)


@results  # the report's heavy runs: kept on disk by the inputs' and the code's hash
def evidence(missed=EVIDENCE_MISSED) -> dict:
    """What the report quotes of this model, in plain numbers (picklable).

    ``claims``: the K_d, t_B, T_B and F_N values of :func:`drum_claims` (Figs. 8-12,
    Tables 3, 4; not Fig. 15's); ``ablation``: :func:`ablation` (gaps in m);
    ``fig9_scan``: :func:`fig9_scan` (the ablation's last row reused where it is this
    model);
    ``identification``: the declared claims' targets (target, lo, hi) and this model's
    values at the stored ``m_L``, ``h_M``, ``m_a`` with their :data:`IDENTIFIED` bounds;
    ``what_it_takes``: :func:`what_it_takes` of each ``(claim, inputs)`` of ``missed``
    (rows without the scans); ``identification`` also holds the sensitivity of the
    claims' relative errors to the logarithms of the identified values at the stored ones
    (``jacobian``, its ``singular_values`` and ``directions``, the ``gradient`` of half
    the squared error); ``fig15_piston``: :func:`fig15_piston` (the thruster's piston law
    with the stored ``sigma_T``).
    """
    p = case("table4")
    stored = {k: float(p[k]) for k in IDENTIFIED}
    tg = identification_targets()
    jac = identification_jacobian(stored)
    res = _residuals(stored, tg)
    ident = dict(
        targets={k: list(v) for k, v in tg.items()},
        values=claim_values(),
        params={
            k: (float(p[k]), float(IDENTIFIED[k][0]), float(IDENTIFIED[k][1])) for k in IDENTIFIED
        },
        residuals=res.tolist(),
        # d (1/2 |r|**2) / d ln value: positive where the claims ask for a smaller value
        gradient=dict(zip(IDENTIFIED, (jac.T @ res).tolist(), strict=True)),
        **identifiability(jac),
    )
    wit = [
        {k: v for k, v in r.items() if k != "scan"}
        for cid, ins in missed
        for r in what_it_takes(claims=(cid,), inputs=ins)
    ]
    r4 = run("table4", 0.35)
    r3, t4 = run("table3"), run("table4")
    ab = ablation()
    claims = {
        "B.fig8.Kd_magnet_lever": r4.metrics["Kd"]["lever1"],
        "B.fig8.Kd_other_lever": r4.metrics["Kd"]["lever2"],
        "B.fig9.Kd_at_1.25mm": run("fig9", 0.35, gap=1.25e-3).metrics["Kd_max"],
        "B.fig10.Kd_runout": surface_kd("fig10", "runout"),
        "B.fig11.Kd_oval": surface_kd("fig11", "ovality"),
        "B.fig12.Kd_case1": run("fig12_case1", 0.35).metrics["Kd_torque"],
        "B.fig12.Kd_case3": run("fig12_case3", 0.35).metrics["Kd_torque"],
        "B.table3.t_B.model3d": r3.metrics["braking_time"],
        "B.table3.T_B.model3d": r3.metrics["T_B_steady"],
        "B.table3.F_N.model3d": r3.metrics["N_mean_steady"],
        "B.table4.t_B.model3d": t4.metrics["braking_time"],
        "B.table4.T_B.model3d": t4.metrics["T_B_steady"],
    }
    f15 = fig15_piston()
    scan = fig9_scan(known=ab[-1]["Kd"] if _ablation_is_this_model() else None)
    return dict(
        claims=claims,
        ablation=ab,
        identification=ident,
        what_it_takes=wit,
        fig9_scan=scan,
        fig15_piston={k: (list(v) if isinstance(v, tuple) else v) for k, v in f15.items()},
    )
