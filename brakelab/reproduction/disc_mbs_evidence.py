"""What paper B's SIME 45K claims read of the multibody model: its values keyed by
claim ID and the report's heavy evidence (:func:`evidence`, kept on disk by
:func:`brakelab.cache.results`; :data:`brakelab.report.prewarm.HEAVY` names it).
"""

from __future__ import annotations

from brakelab.cache import results
from brakelab.numeric import disc_brake as D1
from brakelab.numeric.disc_brake_mbs import case, shaft_force
from brakelab.reproduction.disc_mbs_ablation import ablation
from brakelab.reproduction.disc_mbs_runs import run
from brakelab.reproduction.disc_mbs_what_it_takes import MISSED, what_it_takes


# --- the disc claims under this model --------------------------------------------------
def disc_claims(**kw) -> tuple:
    """``(claims, table5 run, fig12_case4 run, {arrangement: shaft_force()})`` with ``kw``
    on the cases: this model's value for each SIME 45K dynamic claim of paper B (claim ID
    -> value; Fig. 14's peaks over 0.2 s)."""
    r5 = run("table5", **kw)
    r4 = run("fig12_case4", **kw)
    m5 = r5.metrics
    arr = {
        a: shaft_force(case("table5", arrangement=a, **kw), t_end=0.2) for a in D1.arrangements()
    }
    claims = {
        "B.fig12.Kd_case2": m5["Kd_torque"],
        "B.fig12.Kd_case4": r4.metrics["Kd_torque"],
        "B.table5.t_B.model3d": m5["braking_time"],
        "B.table5.F_N.model3d": m5["F_N_steady"],
        "B.table5.F_B.model3d": m5["F_B_steady"],
        "B.fig14.F_case1": arr["1"]["peak"],
        "B.fig14.F_case2": arr["2"]["peak"],
        "B.fig14.F_case2star": arr["2*"]["peak"],
        "B.fig14.F_case3": arr["3"]["peak"],
    }
    return claims, r5, r4, arr


@results  # heavy: Table 5, Fig. 12 case 4, Fig. 14's arrangements and the ablation
def runs_evidence() -> dict:
    """:func:`evidence` but for ``what_it_takes``: the runs of the claims and of the
    ablation (they share the full model's runs), a part of its own so that it and
    :func:`what_it_takes_rows` of each missed claim can be computed side by side
    (:data:`brakelab.report.prewarm.HEAVY`)."""
    claims, r5, r4, arr = disc_claims()
    m5 = r5.metrics
    res = [abs(m5["energy_residual"]), abs(r4.metrics["energy_residual"])]
    res += [a["energy_residual"] for a in arr.values()]
    return dict(
        claims=claims,
        ablation=ablation(),
        audit=dict(energy_residual=max(res)),
        first_contact=m5["t_contact_pad"],
        t_contact=m5["t_contact"],
        t_stop=m5["t_stop"],
        held=m5["held"],
    )


@results  # heavy: a crossing's scan and refinement per input (13 compiled runs)
def what_it_takes_rows(claim: str) -> list:
    """:func:`what_it_takes` of the missed claim ``claim`` alone (rows without the scans):
    each claim's rows are computed on their own (its base run, its scans), so these are
    the rows of that claim in ``what_it_takes()``."""
    return [{k: v for k, v in r.items() if k != "scan"} for r in what_it_takes(claims=(claim,))]


@results  # the report's heavy runs: kept on disk by the inputs' and the code's hash
def evidence() -> dict:
    """What the report quotes of this model, in plain numbers (picklable).

    ``claims``: Fig. 12 cases 2 and 4 (K_d of the braking torque), Table 5 (t_B from the
    first contact, F_N and F_B per pad), Fig. 14 (peak shaft force per arrangement);
    ``audit``: the largest energy residual of those runs (the convergence under tenfold
    tighter tolerances is tested, tests/test_disc_mbs.py); ``ablation``: :func:`ablation`;
    ``what_it_takes``: :func:`what_it_takes` (rows without the scans);
    ``first_contact``: Table 5's first contact per pad [s]. Made of its parts
    (:func:`runs_evidence`, :func:`what_it_takes_rows` of each claim of :data:`MISSED`),
    each kept on disk.
    """
    d = runs_evidence()
    wit = [r for cid, _, _ in MISSED for r in what_it_takes_rows(cid)]
    return dict(
        claims=d["claims"],
        ablation=d["ablation"],
        what_it_takes=wit,
        **{k: d[k] for k in ("audit", "first_contact", "t_contact", "t_stop", "held")},
    )
