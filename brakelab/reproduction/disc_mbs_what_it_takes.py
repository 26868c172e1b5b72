"""What each missed SIME 45K claim would take of the multibody model: the value of an
unknown input that reaches the paper's overshoot, and whether it is plausible.
"""

from __future__ import annotations

from brakelab.numeric.disc_brake_mbs import case, simulate
from brakelab.reproduction.what_it_takes import crossing
from brakelab.targets import paper_value

# --- what it takes ---------------------------------------------------------------------
#: unknown inputs to try: name -> (lo, hi, plausible lo, hi, why)
LEVERS = {
    "m_a": (0.1, 30.0, 0.2, 2.0, "armature mass [kg] (drawing: 0.6 kg anchor plate)"),
    "k": (
        1e7,
        1e11,
        1.1e8,
        3.5e9,
        "contact stiffness [N/m**1.5]: paper B's 1.1e5 N/mm "
        "read in SI (1.1e8) or in the solver's mm units (3.48e9, brakelab's)",
    ),
    "rise_time": (
        0.005,
        0.4,
        0.1,
        0.4,
        "rise of the spring force [s]: paper B 'about 0.1 s', its studies 0.1-0.4 s (sec. 4.2)",
    ),
}

#: the solver of the scans' runs: ``None`` is the compiled path where it is available
#: (:func:`brakelab.numeric.disc_brake_mbs.simulate`), else Radau. The scans are many short
#: runs of one variant, so its compilation (~5 s, once per cache folder) is repaid: a
#: 0.15-0.55 s run takes ~0.05 s against ~1-2.5 s with Radau. It is also the closer
#: reading of the peak: Radau reads K_d off its own steps, up to 2.4e-3 (relative, on
#: K_d - 1) from a run at 1000x tighter tolerances, the compiled path within 3e-5
#: (``tests/test_disc_mbs.py``).
SCAN_METHOD = None

#: the disc claims still missed and the inputs tried for each
MISSED = (
    ("B.fig12.Kd_case2", "table5", ("m_a", "rise_time")),
    ("B.fig12.Kd_case4", "fig12_case4", ("m_a", "rise_time")),
)


def what_it_takes(claims=None, n_grid: int = 3) -> list:
    """For each missed claim of :data:`MISSED` and each input: the value that reaches the
    paper's overshoot K_d - 1, and whether it is plausible (inside :data:`LEVERS`'
    plausible range). The input is scanned on a log grid of ``n_grid`` points over its
    range (each run over the rise and the impact); a crossing is refined by three
    regula-falsi steps on the log in Illinois' variant
    (:func:`brakelab.reproduction.what_it_takes.crossing`); ``bracket`` holds it.
    Returns rows ``dict(claim, paper, model, input, needed, plausible, range, note)``.
    """
    rows = []
    for cid, name, inputs in MISSED:
        if claims is not None and cid not in claims:
            continue
        target = paper_value(cid) - 1.0

        def fn(name=name, **kw):  # the peak comes within the rise and the impact
            t_end = 0.15 + kw.get("rise_time", 0.0)
            r = simulate(case(name, **kw), t_end=t_end, method=SCAN_METHOD)
            return r.metrics["Kd_torque"] - 1.0

        base = fn()
        for inp in inputs:
            lo, hi, plo, phi_, why = LEVERS[inp]
            r = crossing(
                lambda x, inp=inp, fn=fn: fn(**{inp: x}),
                target,
                lo,
                hi,
                n_grid,
                steps=3,
                illinois=True,
            )
            xs, ys, needed, bracket = r["xs"], r["ys"], r["needed"], r["bracket"]
            rows.append(
                dict(
                    claim=cid,
                    paper=target + 1.0,
                    model=base + 1.0,
                    input=inp,
                    needed=needed,
                    bracket=bracket,
                    plausible=None if needed is None else bool(plo <= needed <= phi_),
                    range=(lo, hi),
                    plausible_range=(plo, phi_),
                    scan=list(zip(xs.tolist(), [float(y) + 1 for y in ys], strict=True)),
                    note=why,
                )
            )
    return rows
