"""The multibody SIME 45K's ablation: from the lumped disc model to paper B's elements
(:mod:`brakelab.numeric.disc_brake_mbs`).
"""

from __future__ import annotations

from brakelab.numeric.disc_brake_mbs import BASE_VARIANT, case, lumped_values
from brakelab.reproduction.disc_mbs_runs import run

# --- ablation: from the lumped model to the paper's elements ---------------------------
#: the steps, each adding elements to the one before (None: [mbs]'s n_c)
ABLATION_STEPS = (
    ("lumped model", None),
    ("+ pillars, bushings", dict(BASE_VARIANT, bushings="on")),
    ("+ lever-cam", dict(BASE_VARIANT, bushings="on", levercam="on")),
    ("+ distributed pads", dict(BASE_VARIANT, bushings="on", levercam="on", n_c=None)),
    ("+ armature", dict(BASE_VARIANT, bushings="on", levercam="on", n_c=None, release="armature")),
    ("+ stop", dict(bushings="on", levercam="on", n_c=None, release="armature", stop="stick")),
)


def ablation(kd_cases=("table5", "fig12_case4"), tb_case: str = "table5", **values):
    """K_d - 1 of Fig. 12's cases 2 and 4, first contact and t_B as the elements are
    added one at a time.

    Row 0 is the lumped model's structure and inertia (the base variant with
    :func:`lumped_values`: the lumped model itself, to the test's tolerance); every
    later row uses ``data/sime45k.toml`` [brake] + [mbs] (with ``values`` on top), so a
    change between rows 1-5 is the element's and row 0 -> 1 also moves the lumped
    pillar's mass onto the bodies. ``K_d`` is the braking torque's (Fig. 12): case 2's
    from the ``tb_case`` run to the stop (the same inputs), case 4's from its run to the
    stop. Returns rows ``dict(step, Kd={case: K_d}, t_contact, t_B, energy_residual)``.
    """
    rows = []
    n_c = case(tb_case)["n_c"]
    for name, var in ABLATION_STEPS:
        if var is None:
            v = dict(BASE_VARIANT, **lumped_values(case(tb_case)))
        else:
            v = {k: (n_c if (k == "n_c" and x is None) else x) for k, x in var.items()}
        runs = {c: run(c, **v, **values) for c in kd_cases}
        r = runs[tb_case] if tb_case in runs else run(tb_case, **v, **values)
        rows.append(
            dict(
                step=name,
                Kd={c: x.metrics["Kd_torque"] for c, x in runs.items()},
                t_contact=r.metrics["t_contact"],
                t_B=r.metrics["braking_time"],
                energy_residual=max(abs(x.metrics["energy_residual"]) for x in runs.values()),
            )
        )
    return rows
