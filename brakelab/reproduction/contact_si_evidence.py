"""Paper B's multibody claims under the other reading of its contact stiffness: the
printed ``k = 1.1e5 N/mm`` with ``n = 1.5`` read as ``1.1e8 N/m**1.5`` (SI, p in m),
the reading ``data/tkt300.toml`` ``[alternatives.contact_si]`` names.

The reading matrix of issue 19 (``readings[i].choices``) has for each paper-B dynamic
claim the model x contact-stiffness cells; the models with the paper's elements
(:mod:`brakelab.numeric.drum_brake_mbs`, :mod:`brakelab.numeric.disc_brake_mbs`) under
this reading are the heavy ones, kept on disk here (:func:`drum_evidence`,
:func:`disc_evidence`, :func:`brakelab.cache.results`; named in
:data:`brakelab.report.prewarm.HEAVY`). The printed reading's values are in
:mod:`brakelab.reproduction.drum_mbs_evidence` and
:mod:`brakelab.reproduction.disc_mbs_evidence`; each function here computes the same
claims the same way, with the reading's values on top.

The TKT-300 under this reading runs on the reading's own lever values (the table names
``k``, ``m_L``, ``h_M``), as the two-lever model's SI reading does, so the two models'
cells of one reading share one parameter set; the SIME 45K takes the reading's ``k``
only (its other data come from the drawing, none identified). Which reading is primary
is the report's one criterion (``data/targets.toml`` [judge.readings]); the values here
play no part in it. The plausibility of each drum set is
:func:`brakelab.numeric.plausibility.drum_checks` (:func:`drum_plausibility`).
"""

from __future__ import annotations

from brakelab.cache import results
from brakelab.numeric import drum_brake as D2
from brakelab.numeric import plausibility as P
from brakelab.reproduction import drum_mbs_runs as MR
from brakelab.reproduction.disc_mbs_evidence import disc_claims
from brakelab.reproduction.drum_mbs_evidence import fig9_scan
from brakelab.reproduction.fig15_piston import fig15_piston

#: the name of the reading's table in data/tkt300.toml [alternatives]
READING = "contact_si"


def drum_values() -> dict:
    """The TKT-300's values under this reading (SI): ``k``, ``m_L``, ``h_M``."""
    return D2.alternative(READING)


def disc_values() -> dict:
    """The SIME 45K's values under this reading (SI): the same ``k`` (the paper gives one
    contact for all its models; sime45k.toml [brake] reads it as tkt300.toml does)."""
    return {"k": drum_values()["k"]}


def drum_plausibility(**values) -> dict:
    """``{"passes": bool, "fails": [names of the checks that fail], "checks": {name:
    (value, lo, hi, unit)}}`` of the plausibility criterion (data/plausibility.toml) for
    the TKT-300's Table 4 case with ``values``."""
    c = P.drum_checks(D2.case("table4", **values))
    return {
        "passes": all(x.passes for x in c.values()),
        "fails": [k for k, x in c.items() if not x.passes],
        "checks": {k: (x.value, x.lo, x.hi, x.unit) for k, x in c.items()},
    }


@results  # heavy: 19 multibody runs (the contact under this reading is 32 x softer)
def drum_evidence() -> dict:
    """The multibody TKT-300's values under this reading, keyed by claim ID (as
    ``drum_mbs_evidence.evidence()['claims']``: K_d per shoe of Figs. 8, 9 at 1.25 mm;
    the braking torque's K_d of Figs. 10-12, worst of :data:`MR.PHASES` for 10 and 11;
    t_B from the first contact, T_B and F_N for Tables 3, 4); ``t_contact`` of Table 4
    [s]; ``fig9_scan``: K_d against the gap (``drum_mbs_evidence.fig9_scan``);
    ``fig15_piston``: Fig. 15 with the piston law (``fig15_piston.fig15_piston``, the
    stored ``sigma_T``)."""
    kw = drum_values()
    r4 = MR.run("table4", 0.35, **kw)
    t4 = MR.run("table4", **kw)
    r3 = MR.run("table3", **kw)
    claims = {
        "B.fig8.Kd_magnet_lever": r4.metrics["Kd"]["lever1"],
        "B.fig8.Kd_other_lever": r4.metrics["Kd"]["lever2"],
        "B.fig9.Kd_at_1.25mm": MR.run("fig9", 0.35, gap=1.25e-3, **kw).metrics["Kd_max"],
        "B.fig10.Kd_runout": MR.surface_kd("fig10", "runout", **kw),
        "B.fig11.Kd_oval": MR.surface_kd("fig11", "ovality", **kw),
        "B.fig12.Kd_case1": MR.run("fig12_case1", 0.35, **kw).metrics["Kd_torque"],
        "B.fig12.Kd_case3": MR.run("fig12_case3", 0.35, **kw).metrics["Kd_torque"],
        "B.table3.t_B.model3d": r3.metrics["braking_time"],
        "B.table3.T_B.model3d": r3.metrics["T_B_steady"],
        "B.table3.F_N.model3d": r3.metrics["N_mean_steady"],
        "B.table4.t_B.model3d": t4.metrics["braking_time"],
        "B.table4.T_B.model3d": t4.metrics["T_B_steady"],
    }
    f15 = fig15_piston(**kw)
    return dict(
        claims=claims,
        t_contact=t4.metrics["t_contact"],
        fig9_scan=fig9_scan(**kw),
        fig15_piston={k: (list(v) if isinstance(v, tuple) else v) for k, v in f15.items()},
    )


@results  # heavy: 2 Radau runs and Fig. 14's 6 positioned runs
def disc_evidence() -> dict:
    """The multibody SIME 45K's values under this reading, keyed by claim ID (as
    ``disc_mbs_evidence.evidence()['claims']``)."""
    claims, r5, _, _ = disc_claims(**disc_values())
    return dict(claims=claims, t_contact=r5.metrics["t_contact"])
