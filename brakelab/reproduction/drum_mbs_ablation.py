"""The multibody TKT-300's ablation: from the two-lever model to paper B's elements,
one element at a time (:mod:`brakelab.numeric.drum_brake_mbs`).
"""

from __future__ import annotations

from brakelab.numeric.drum_brake_mbs import (
    BASE_VARIANT,
    case,
    simulate,
)

# --- ablation: from the two-lever model to the paper's elements ------------------------
#: the steps, each adding one element to the one before
ABLATION_STEPS = (
    ("two-lever model", dict(BASE_VARIANT)),
    ("+ bushings", dict(BASE_VARIANT, bushings="on")),
    ("+ lining contact", dict(BASE_VARIANT, bushings="on", n_c=None)),
    ("+ armature", dict(BASE_VARIANT, bushings="on", n_c=None, release="armature")),
    ("+ stop", dict(bushings="on", n_c=None, release="armature", stop="stick")),
)

#: gaps of the ablation table [m]
ABLATION_GAPS = (0.3e-3, 0.75e-3, 1.25e-3)


def ablation(gaps=ABLATION_GAPS, kd_case: str = "fig9", tb_case: str = "table3", **values):
    """K_d at each gap, first contact and t_B as the paper's elements are added one by one.

    Every step uses the same parameters (``data/tkt300.toml`` [brake] + [mbs], with
    ``values`` on top, e.g. the two-lever model's m_L and h_M), so a change between
    rows is the element's. ``K_d`` is the larger shoe's, from the ``kd_case`` inputs
    (default Fig. 9's: lowering, J_1u, mu 0.33) run for 0.35 s at each gap [m]; the first
    contact [s] and t_B [s] (from first contact to the stop) from the ``tb_case``
    inputs (default Table 3's) run to the stop. ``n_c`` of a step that has the lining
    contact is [mbs]'s.

    Returns a list of rows ``dict(step, Kd={gap: K_d}, t_contact, t_B, energy_residual)``.
    """
    rows = []
    n_c = case(tb_case)["n_c"]
    for name, var in ABLATION_STEPS:
        v = {k: (n_c if (k == "n_c" and x is None) else x) for k, x in var.items()}
        kd = {}
        for gp in gaps:
            r = simulate(case(kd_case, gap=float(gp), **v, **values), t_end=0.35)
            kd[float(gp)] = r.metrics["Kd_max"]
        r = simulate(case(tb_case, **v, **values))
        rows.append(
            dict(
                step=name,
                Kd=kd,
                t_contact=r.metrics["t_contact"],
                t_B=r.metrics["braking_time"],
                energy_residual=r.metrics["energy_residual"],
            )
        )
    return rows
