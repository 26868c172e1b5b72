"""A figure both brake models share: the engagement torque and K_d against the gap.

Used by the static book's frame sets (:mod:`brakelab.frames`); no solving here.
"""

from __future__ import annotations

import matplotlib.pyplot as plt


def torque_and_kd(
    run,
    ref,
    gaps,
    kd_curves,
    gap,
    kd,
    *,
    label,
    ref_label,
    title,
    kd_title,
    kd_label,
    t_max,
    T_top,
    kd_top,
    same_note="",
):
    """Left: braking torque [N m] against time for ``run`` and a dashed reference ``ref``
    (left out when ``ref`` is None, e.g. when the frame *is* the reference).
    Right: K_d against the gap [mm], one curve per entry of ``kd_curves``
    (``{legend: [K_d at each of gaps]}``), the shown run ringed at (``gap``, ``kd``).
    When the curves agree within 1 % at every gap, the panel says so (``same_note`` adds
    why): curves lying on each other are the lesson, not a drawing fault.
    Axis limits are given so that every frame of a set shares them."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8), layout="constrained")
    a.plot(run.t, run.T_B, color="tab:red", lw=1.0, label=label)
    if ref is not None:
        a.plot(ref.t, ref.T_B, color="0.6", lw=0.8, ls="--", label=ref_label)
    a.set(
        xlabel="t [s]", ylabel="braking torque $T_B$ [N·m]", ylim=(0, 1.05 * T_top), xlim=(0, t_max)
    )
    a.set_title(title, fontsize=9)
    a.legend(fontsize=8, loc="lower right")
    curves = list(kd_curves.values())
    styles = ["-", "--", "-.", ":"]
    for k, (lab, ys) in enumerate(kd_curves.items()):
        b.plot(gaps, ys, "o", ls=styles[k % 4], lw=2.2 - 0.4 * k, ms=5 - k, label=lab)
    b.plot([gap], [kd], "o", ms=11, mfc="none", color="tab:red")
    b.set(xlabel="gap [mm]", ylabel=kd_label, ylim=(1.0, 1.05 * kd_top))
    b.set_title(kd_title, fontsize=9)
    b.legend(fontsize=8, loc="upper left")
    cols = [[c[i] for c in curves] for i in range(len(gaps))]
    if len(curves) > 1 and all(max(x) - min(x) <= 0.01 * max(x) for x in cols):
        b.text(
            0.97,
            0.05,
            f"the {len(curves)} curves lie on each other (within 1 %)"
            + (f":\n{same_note}" if same_note else ""),
            transform=b.transAxes,
            ha="right",
            va="bottom",
            fontsize=8,
            bbox=dict(fc="lightyellow", ec="0.6"),
        )
    return fig
