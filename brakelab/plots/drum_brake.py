"""Figures of the drum-brake simulations (paper B, Figs. 1, 7-12, 15). No solving here."""

from __future__ import annotations

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _ax(ax, title, ylabel):
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def braking_torque(runs, labels, title="Braking torque", t_max=None, ax=None):
    """T_B(t) of one or more runs (Figs. 7, 10-12)."""
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    for r, lab in zip(runs, labels, strict=False):
        ax.plot(r.t, r.T_B, lw=1.0, label=lab)
    if t_max:
        ax.set_xlim(0, t_max)
    _ax(ax, title, "torque $T_B$ [N·m]")
    ax.legend(fontsize=8)
    return fig or ax.figure


#: the inputs that make a run Fig. 8's (the stand experiment, ``case("table4")``)
FIG8_INPUTS = ("J", "omega", "T_R", "gap", "mu", "T_set")


def fig8_paper(run) -> tuple[float, float] | None:
    """Paper B's K_d of Fig. 8 (lever with the electromagnet, the other lever) when ``run``
    has Fig. 8's inputs (:data:`FIG8_INPUTS` of ``case("table4")``), else None: the
    paper's values belong to those inputs only (a slider panel moved away draws none)."""
    from brakelab.numeric.drum_brake import case
    from brakelab.targets import paper_value

    ref, p = case("table4"), run.params
    if any(
        k not in p or not np.isclose(float(p[k]), float(ref[k]), rtol=1e-9, atol=1e-12)
        for k in FIG8_INPUTS
    ):
        return None
    return paper_value("B.fig8.Kd_magnet_lever"), paper_value("B.fig8.Kd_other_lever")


def friction_forces(run, title="Friction forces and braking torque (Fig. 8)", t_max=None):
    """Fig. 8: friction force at each lever [N] and the braking torque [N·m].

    At Fig. 8's inputs (:func:`fig8_paper`) the paper's dynamic coefficients are drawn
    too: each lever's peak friction force the paper implies, K_d times the static
    friction force mu N_static of that lever (dashed, in the lever's colour)."""
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    (l1,) = ax.plot(run.t, run.F_f[0], lw=1.0, label="1: friction force, lever with the magnet [N]")
    ax.plot(run.t, run.T_B, lw=1.0, label="2: braking torque [N·m]")
    (l3,) = ax.plot(run.t, run.F_f[1], lw=1.0, label="3: friction force, other lever [N]")
    paper = fig8_paper(run)
    if paper is not None:
        F_static = np.asarray(run.static["F_static"], dtype=float)
        for kd, F, line, which in (
            (paper[0], F_static[0], l1, "1"),
            (paper[1], F_static[1], l3, "3"),
        ):
            ax.axhline(
                kd * F,
                color=line.get_color(),
                lw=1.0,
                ls="--",
                label=f"paper, {which}: peak $K_d$ = {kd:g} × static friction force",
            )
    if t_max:
        ax.set_xlim(0, t_max)
    _ax(ax, title, "force [N], torque [N·m]")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


def panel_figure(run, title="TKT-300: friction forces and braking torque"):
    """The drum panel: each shoe's friction force [N] over its static value (the dotted
    line: K_d is the peak over it) above, the braking torque [N·m] below; legends
    beside the axes, never on the curves."""
    # not sharex: a panel moves each axes' limits itself, and shared axes would make every
    # move redo the other's autoscaling
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.4, 4.3), layout="constrained")
    a.plot(run.t, run.F_f[0], lw=1.0, color="tab:blue", label="shoe 1 (lever with\nthe magnet)")
    a.plot(run.t, run.F_f[1], lw=1.0, color="tab:orange", label="shoe 2 (other lever)")
    a.axhline(
        run.static["F_static"][0],
        color="0.4",
        ls=":",
        lw=1.0,
        label="static friction force\n(K_d = peak / this)",
    )
    a.set_ylabel("friction force F [N]")
    a.set_title(title, fontsize=10)
    b.plot(run.t, run.T_B, lw=1.0, color="tab:green", label="braking torque")
    b.axhline(run.static["T_static"], color="0.4", ls=":", lw=1.0, label="static torque")
    b.set_ylabel("torque $T_B$ [N·m]")
    b.set_xlabel("time t from the release [s]")
    a.tick_params(labelbottom=False)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


def kd_vs_gap(gaps_mm, kd, paper_points=None, title="K_d vs gap, load descent (Fig. 9)"):
    """Fig. 9: dynamic coefficient against the gap."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    ax.plot(gaps_mm, kd, "o-", label="brakelab (lever with the electromagnet)")
    if paper_points:
        ax.plot(*paper_points, "s", mfc="none", label="paper B (text)")
    ax.set_xlabel("gap lambda [mm]")
    ax.set_ylabel("K_d [-]")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def classic_vs_model(run, T_B_const, title="Fig. 1: classic assumption vs 3-D model"):
    """Fig. 1: the classic step to a constant torque against the simulated T_B(t)."""
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    tb = run.metrics["braking_time"] or run.t[-1]
    ax.plot(
        [0, 0, tb], [0, T_B_const, T_B_const], "k--", lw=1, label="classic: T_B constant from t = 0"
    )
    ax.plot(run.t, run.T_B, lw=1, label="model: gap, force rise, impact")
    _ax(ax, title, "torque $T_B$ [N·m]")
    ax.legend(fontsize=8)
    return fig


def shoe_force(runs, labels, title="Friction force on a single shoe (Fig. 15)"):
    """Fig. 15: friction force on the shoe of lever 1."""
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    for r, lab in zip(runs, labels, strict=False):
        ax.plot(r.t, r.F_f[0], lw=1, label=lab)
    _ax(ax, title, "F [N]")
    ax.legend(fontsize=8)
    return fig


def energy_audit(run):
    """Kinetic energy + work of T_R vs friction work over time."""
    p = run.params
    fig, ax = plt.subplots(figsize=(6, 3.4), layout="constrained")
    E0 = 0.5 * p["J"] * p["omega"] ** 2
    ax.plot(
        run.t, E0 - 0.5 * p["J"] * run.y[3] ** 2 + run.y[7], label="1/2 J w0^2 - 1/2 J w^2 + W_R"
    )
    ax.plot(run.t, run.y[6], "--", label="friction work W_f")
    _ax(ax, f"Energy audit, residual {run.metrics['energy_residual']:.1e}", "[J]")
    ax.legend(fontsize=8)
    return fig


__all__ = [
    "fig7",
    "fig9",
    "fig10",
    "fig11",
    "fig12",
    "fig15",
    "braking_torque",
    "friction_forces",
    "kd_vs_gap",
    "classic_vs_model",
    "shoe_force",
    "energy_audit",
    "np",
]


# --- paper B's figures with the paper's printed values overlaid ----------------------------
# The paper prints numbers, not curves: each value is drawn as a black marker where the
# figure would show it (a peak at K_d times the static torque, a braking time on the time
# axis); the caller passes the values (the report's targets), nothing is typed here.
PAPER = dict(color="k", mfc="white", ms=9, mew=1.4, ls="none", zorder=9)


def fig7(run, paper_tb, paper_T):
    """Fig. 7: braking torque of the Table 4 run; paper: t_B [s] and T_B [N m] of Table 4."""
    m = run.metrics
    fig = braking_torque(
        [run],
        ["brakelab: TKT-300, $J_1$, $\\mu$ = 0.42, gap 0.75 mm"],
        "Fig. 7: braking torque, TKT-300",
    )
    ax = fig.axes[0]
    t_end = m["t_contact"] + paper_tb
    ax.plot(
        [0.5 * (m["t_contact"] + t_end)],
        [paper_T],
        "s",
        **PAPER,
        label=f"paper: $T_B$ = {paper_T:g} N·m (Table 4)",
    )
    ax.plot(
        [t_end],
        [0.0],
        "v",
        **PAPER,
        label=f"paper: stop at $t_B$ = {paper_tb:g} s after the first contact",
    )
    ax.set_ylabel("$T_B$ [N·m]")
    ax.legend(fontsize=8, loc="lower center")
    return fig


def fig9(gaps_mm, kd, paper_gap, paper_kd, paper_gaps=None):
    """Fig. 9: K_d against the gap; paper: K_d = 2 at 1.2-1.3 mm (ringed), its gaps ticked."""
    fig = kd_vs_gap(gaps_mm, kd, title="Fig. 9: $K_d$ against the gap, load descent")
    ax = fig.axes[0]
    ax.plot(
        [paper_gap],
        [paper_kd],
        "s",
        **PAPER,
        label=f"paper: $K_d$ = {paper_kd:g} at 1.2–1.3 mm (text)",
    )
    ax.errorbar([paper_gap], [paper_kd], xerr=[[0.05], [0.05]], color="k", lw=1.2, capsize=4)
    for g in paper_gaps or []:
        ax.axvline(g, color="0.7", lw=0.7, ls=":")
    ax.set_xlabel("gap $\\lambda$ [mm]")
    ax.set_ylabel("$K_d$ [-]")
    ax.legend(fontsize=8, loc="upper left")
    return fig


def _peak(ax, run, kd, label, static):
    """A paper marker at K_d x the static torque, at brakelab's peak time."""
    i = int(np.argmax(run.T_B))
    ax.plot([run.t[i]], [kd * static], "D", **PAPER, label=label)


def torque_pair(r0, r1, labels, paper_kd, title, paper_label, t_max=0.25):
    """Figs. 10 and 11: friction moment without and with the surface defect; paper: the
    defect's K_d, drawn as its peak (K_d x brakelab's static torque)."""
    fig = braking_torque([r0, r1], labels, title, t_max=t_max)
    ax = fig.axes[0]
    ax.lines[0].set(color="0.45", lw=1.0)
    ax.lines[1].set(color="tab:red", lw=1.1)
    _peak(ax, r1, paper_kd, paper_label, r1.static["T_static"])
    ax.set_ylabel("friction moment $T_B$ [N·m]")
    ax.legend(fontsize=8, loc="lower right")
    return fig


CASE_STYLE = {
    1: dict(color="tab:red", ls="-"),
    2: dict(color="tab:blue", ls="-"),
    3: dict(color="tab:red", ls="--"),
    4: dict(color="tab:blue", ls="--"),
}


def fig12(runs, paper_kd, t_max=0.5):
    """Fig. 12: braking torque of cases 1-4 (``runs`` and ``paper_kd`` keyed 1..4); drum
    brake red, disc blue, J_1/J_2 solid, J_1u/J_2u dashed; paper: each K_d as a peak
    marker (K_d x the case's static torque)."""
    names = {
        1: "1 – TKT-300, $J_1$, $\\mu$ 0.42",
        2: "2 – SIME 45K, $J_2$, $\\mu$ 0.42",
        3: "3 – TKT-300, $J_{1u}$, $\\mu$ 0.33",
        4: "4 – SIME 45K, $J_{2u}$, $\\mu$ 0.33",
    }
    fig, ax = plt.subplots(figsize=(7.5, 4.0), layout="constrained")
    for k, r in runs.items():
        ax.plot(r.t, r.T_B, lw=1.1, label=names[k], **CASE_STYLE[k])
        i = int(np.argmax(r.T_B))
        ax.plot(
            [r.t[i]],
            [paper_kd[k] * r.static["T_static"]],
            "D",
            **{**PAPER, "mec": CASE_STYLE[k]["color"]},
            label=f"paper, case {k}: $K_d$ = {paper_kd[k]:g}",
        )
    ax.set_xlim(0, t_max)
    _ax(ax, "Fig. 12: braking torque, drum (red) and disc (blue) brake", "$T_B$ [N·m]")
    ax.legend(fontsize=7, ncol=2, loc="lower right")
    return fig


def fig15(a, b, paper_increase):
    """Fig. 15: friction force on one shoe, magnet (``a``) vs thruster (``b``); paper: the
    TKTG-300M's braking time +``paper_increase`` % over brakelab's TKT-300, marked on the
    time axis."""
    fig = shoe_force(
        [a, b],
        ["1 – TKT-300 (magnet, 0.1 s)", "2 – TKTG-300M (thruster, 0.37 s)"],
        "Fig. 15: friction force on a single shoe",
    )
    ax = fig.axes[0]
    ta = a.metrics["braking_time"]
    for r, ls in ((a, "-"), (b, "--")):
        ax.axvline(r.metrics["t_stop"], color="0.5", lw=0.8, ls=ls)
    t_paper = b.metrics["t_contact"] + (1 + paper_increase / 100) * ta
    ax.plot(
        [t_paper], [0.0], "v", **PAPER, label=f"paper: stop of 2 with $t_B$ +{paper_increase:g} %"
    )
    ax.set_ylabel("friction force $F$ [N]")
    ax.legend(fontsize=8, loc="upper right")
    return fig


def fig10(r0, re, paper_kd):
    """Fig. 10: friction moment without (``r0``) and with radial run-out 0.25 mm (``re``)."""
    return torque_pair(
        r0,
        re,
        ["1 – no radial run-out", "2 – radial run-out 0.25 mm"],
        paper_kd,
        "Fig. 10: friction moment, TKT-300, radial run-out",
        f"paper, 2: $K_d$ = {paper_kd:g}",
    )


def fig11(r0, ro, paper_kd):
    """Fig. 11: friction moment of a round (``r0``) and an oval drum, 0.25 mm (``ro``)."""
    return torque_pair(
        r0,
        ro,
        ["1 – round drum", "2 – ovality 0.25 mm"],
        paper_kd,
        "Fig. 11: friction moment, TKT-300, oval drum",
        f"paper, 2: $K_d$ = {paper_kd:g}",
    )
