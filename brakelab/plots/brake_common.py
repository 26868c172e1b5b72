"""A figure both brake models share: the engagement torque and K_d against the gap.

Used by the static book's frame sets (:mod:`brakelab.frames`); no solving here.
"""

from __future__ import annotations

import matplotlib.pyplot as plt


def torque_and_kd(run, ref, gaps, kd_curves, gap, kd, *, label, ref_label, title,
                  kd_title, kd_label, t_max, T_top, kd_top):
    """Left: braking torque [N m] against time for ``run`` and a dashed reference ``ref``.
    Right: K_d against the gap [mm], one curve per entry of ``kd_curves``
    (``{legend: [K_d at each of gaps]}``), the shown run ringed at (``gap``, ``kd``).
    Axis limits are given so that every frame of a set shares them."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8), layout="constrained")
    a.plot(run.t, run.T_B, color="tab:red", lw=1.0, label=label)
    a.plot(ref.t, ref.T_B, color="0.6", lw=0.8, ls="--", label=ref_label)
    a.set(xlabel="t [s]", ylabel="braking torque $T_B$ [N·m]", ylim=(0, 1.05 * T_top),
          xlim=(0, t_max), title=title)
    a.legend(fontsize=8, loc="lower right")
    for lab, ys in kd_curves.items():
        b.plot(gaps, ys, "o-", lw=1.0, ms=3, label=lab)
    b.plot([gap], [kd], "o", ms=11, mfc="none", color="tab:red")
    b.set(xlabel="gap [mm]", ylabel=kd_label, ylim=(1.0, 1.05 * kd_top), title=kd_title)
    b.legend(fontsize=8, loc="upper left")
    return fig
