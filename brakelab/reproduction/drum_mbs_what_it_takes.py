"""What each missed TKT-300 claim would take of the multibody model: the value of an
unknown input that reaches the paper's value, and whether it is plausible.
"""

from __future__ import annotations

from brakelab.reproduction.drum_mbs_runs import fig9_curve, fig15_increase, run, surface_kd
from brakelab.reproduction.what_it_takes import crossing
from brakelab.targets import paper_value

# --- what it takes -------------------------------------------------------------------
#: unknown (or ambiguously stated) inputs to try: name -> (lo, hi, plausible lo, hi, why)
LEVERS = {
    "k": (
        1e7,
        1e11,
        1.1e8,
        3.5e9,
        "contact stiffness [N/m**1.5]: paper B's 1.1e5 N/mm read "
        "in SI (1.1e8) or in the solver's mm units (3.48e9, brakelab's)",
    ),
    "m_a": (0.01, 100.0, 0.1, 10.0, "armature inertia reduced to the rod [kg] (IDENTIFIED)"),
    "m_L": (0.2, 50.0, 2.0, 6.85, "lever mass [kg] (IDENTIFIED)"),
    "rise_time": (0.01, 1.0, 0.05, 0.2, "rise of the spring force [s]: paper B 'about 0.1 s'"),
}

#: the claims still missed and the inputs tried for each: (ID, value function, inputs)
MISSED = (
    (
        "B.fig9.Kd_at_1.25mm",
        lambda **kw: fig9_curve(gaps=(1.25e-3,), **kw)["Kd_1p25"],
        ("k", "rise_time"),
    ),
    ("B.fig10.Kd_runout", lambda **kw: surface_kd("fig10", "runout", **kw), ("k", "m_L")),
    ("B.fig11.Kd_oval", lambda **kw: surface_kd("fig11", "ovality", **kw), ("k", "m_L")),
    (
        "B.fig12.Kd_case1",
        lambda **kw: run("fig12_case1", 0.35, **kw).metrics["Kd_torque"],
        ("k", "m_a"),
    ),
    (
        "B.fig12.Kd_case3",
        lambda **kw: run("fig12_case3", 0.35, **kw).metrics["Kd_torque"],
        ("k", "m_a"),
    ),
    ("B.fig15.braking_time_increase", lambda **kw: fig15_increase(**kw), ("rise_time", "k")),
    (
        "B.table3.t_B.model3d",
        lambda **kw: run("table3", **kw).metrics["braking_time"],
        ("m_a", "rise_time"),
    ),
)


def what_it_takes(
    claims=None, n_grid: int = 5, scored_on_overshoot: bool = True, inputs=None
) -> list:
    """For each missed claim and each input of :data:`MISSED`: the value that reaches the
    paper's, and whether it is plausible (inside :data:`LEVERS`' plausible range).

    The input is scanned on a log grid of ``n_grid`` points over its range; where the
    claim crosses the paper's value between two points the crossing is refined by two
    regula-falsi steps on the log (:func:`brakelab.reproduction.what_it_takes.crossing`).
    K_d claims are scored on the overshoot K_d - 1.
    Returns rows ``dict(claim, paper, model, input, needed, plausible, range, note)``;
    ``needed`` is None if no value in the range reaches the paper's. ``inputs``: only
    those of :data:`LEVERS` (default: every input :data:`MISSED` names for the claim).
    """
    rows = []
    for cid, fn, names in MISSED:
        if claims is not None and cid not in claims:
            continue
        tried = [x for x in names if inputs is None or x in inputs]
        target = paper_value(cid)
        off = 1.0 if (scored_on_overshoot and "Kd" in cid) else 0.0
        base = fn()
        for name in tried:
            lo, hi, plo, phi_, why = LEVERS[name]
            # two plain regula-falsi steps on ln(x) (the report's values were found so)
            r = crossing(
                lambda x, name=name, fn=fn: fn(**{name: x}), target, lo, hi, n_grid, steps=2
            )
            xs, ys, needed = r["xs"], r["ys"], r["needed"]
            plausible = None if needed is None else bool(plo <= needed <= phi_)
            rows.append(
                dict(
                    claim=cid,
                    paper=target,
                    model=base,
                    error=(base - off) / (target - off) - 1.0,
                    input=name,
                    needed=needed,
                    plausible=plausible,
                    range=(lo, hi),
                    plausible_range=(plo, phi_),
                    scan=list(zip(xs.tolist(), [float(y) for y in ys], strict=True)),
                    note=why,
                )
            )
    return rows
