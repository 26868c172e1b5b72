"""Figures of the disc-brake simulations (paper B, Figs. 12-14). No solving here."""

from __future__ import annotations

import math

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def force_curves(run):
    """Friction force of each pad [N], braking torque [N m], shaft-force magnitude [N]."""
    return (run.F_f[0], run.F_f[1], run.T_B, np.hypot(*run.shaft))


def forces(run, title="SIME 45K: pad friction forces, torque, shaft force"):
    """The disc brake against time: :func:`force_curves` in one panel, the legend beside
    the axes (never on the curves)."""
    fig, ax = plt.subplots(figsize=(8.2, 3.8), layout="constrained")
    for y, lab in zip(
        force_curves(run),
        (
            "friction force, pad a [N]",
            "friction force, pad b [N]",
            "braking torque [N·m]",
            "force on the shaft [N]",
        ),
        strict=True,
    ):
        ax.plot(run.t, y, lw=1.0, label=lab)
    ax.set_xlabel("time t from the release [s]")
    ax.set_ylabel("force [N], torque [N·m]")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


#: Fig. 14 styles: each arrangement its own colour, line style and width, so that curves
#: lying on each other (1 under 3, 2 under 2*) stay visible
ARR_STYLE = {
    "1": dict(color="tab:red", ls="-", lw=2.6, alpha=0.55),
    "3": dict(color="k", ls="--", lw=1.1),
    "2": dict(color="tab:blue", ls="-", lw=2.6, alpha=0.55),
    "2*": dict(color="tab:green", ls=":", lw=1.6),
}


def fig14(runs: dict, paper_F: dict, arr: dict):
    """Fig. 14: shaft-force magnitude [N] per arrangement (``runs`` keyed by arrangement),
    the paper's peak of each as a marker at the right; labels at the curves' ends are offset
    so coinciding curves are named."""
    fig, ax = plt.subplots(figsize=(7.6, 4.0), layout="constrained")
    t_end = max(r.t[-1] for r in runs.values())
    for k, (name, r) in enumerate(runs.items()):
        n_c, ang = arr[name]
        lab = f"{name}: {n_c} caliper{'s' if n_c > 1 else ''} at {math.degrees(ang):.0f}°"
        F = np.hypot(*r.shaft)
        ax.plot(r.t, F, label=lab, **ARR_STYLE.get(name, {}))
        ax.plot(
            [1.02 * t_end + 0.03 * t_end * k],
            [paper_F[name]],
            "D",
            color="k",
            mfc=ARR_STYLE.get(name, {}).get("color", "w"),
            ms=7,
            ls="none",
            label=f"paper, {name}: {paper_F[name]:g} N",
            clip_on=False,
        )
    top = max(max(float(np.hypot(*r.shaft).max()) for r in runs.values()), *paper_F.values())
    ax.set_ylim(-0.04 * top, 1.15 * top)
    for group, level in coinciding(runs):
        ax.annotate(
            " = ".join(group) + ": the curves lie on each other",
            (0.45 * t_end, level),
            xytext=(0, 8 if level > 0 else 10),
            textcoords="offset points",
            fontsize=8,
            ha="center",
            va="bottom",
            bbox=dict(fc="white", ec="0.6", pad=1.5),
        )
    ax.set_xlim(0, 1.15 * t_end)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("force on the shaft $|F|$ [N]")
    ax.set_title(
        "Fig. 14: dynamic force on the shaft (markers at the right: the paper's peaks)", fontsize=10
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="center right")
    return fig


def arrangements_sketch(arr: dict, R=0.1575):
    """Fig. 13, readable: the disc (rotating with omega), each caliper's pads, the friction
    force the pads put on the disc (red arrows) and their resultant on the shaft (black)."""
    n = len(arr)
    fig, axs = plt.subplots(1, n, figsize=(2.9 * n, 3.6), layout="constrained")
    th = np.linspace(0, 2 * np.pi, 200)
    for ax, (name, (n_c, ang)) in zip(np.atleast_1d(axs), arr.items(), strict=True):
        ax.fill(R * np.cos(th), R * np.sin(th), color="0.92", ec="k", lw=1)
        ax.plot(0, 0, "k+", ms=10)
        ax.annotate(
            "",
            xy=(0.45 * R * np.cos(2.2), 0.45 * R * np.sin(2.2)),
            xytext=(0.45 * R * np.cos(0.9), 0.45 * R * np.sin(0.9)),
            arrowprops=dict(arrowstyle="->", color="tab:blue", connectionstyle="arc3,rad=0.45"),
        )
        ax.text(0, 0.2 * R, "ω", color="tab:blue", ha="center", fontsize=11)
        fx = fy = 0.0
        for k in range(n_c):
            a = ang + k * math.pi
            x, y = 0.86 * R * math.cos(a), 0.86 * R * math.sin(a)
            ax.add_patch(
                plt.Rectangle(
                    (x - 0.022, y - 0.022),
                    0.044,
                    0.044,
                    angle=math.degrees(a),
                    rotation_point="center",
                    color="#d6604d",
                    ec="k",
                )
            )
            tx, ty = -math.sin(a), math.cos(a)  # friction on the disc: against omega
            ax.annotate(
                "",
                xy=(x - 0.09 * tx, y - 0.09 * ty),
                xytext=(x, y),
                arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.6),
            )
            fx, fy = fx - tx, fy - ty
        if math.hypot(fx, fy) > 1e-9:
            ax.annotate(
                "",
                xy=(0.08 * fx, 0.08 * fy),
                xytext=(0, 0),
                arrowprops=dict(arrowstyle="-|>", color="k", lw=2.2),
            )
            shaft = "shaft loaded: $2F_B$"
        else:
            shaft = "friction forces cancel:\nno load on the shaft"
        ax.set_title(
            f"arrangement {name}\n{n_c} caliper{'s' if n_c > 1 else ''} at "
            f"{math.degrees(ang):.0f}° to the horizon",
            fontsize=10,
        )
        ax.text(0, -1.25 * R, shaft, ha="center", va="top", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-1.25 * R, 1.25 * R)
        ax.set_ylim(-1.6 * R, 1.2 * R)
        ax.axis("off")
    fig.suptitle(
        "red: friction force of the pads on the disc (against ω); black: their "
        "resultant on the shaft",
        fontsize=9,
    )
    return fig


def coinciding(runs: dict, rel=0.01):
    """Groups of arrangements whose shaft-force curves agree within ``rel`` of the largest
    peak at every instant (compared on the first run's time grid), with their mean level
    over the middle of the braking [N]."""
    names = list(runs)
    t = runs[names[0]].t
    F = {n: np.interp(t, runs[n].t, np.hypot(*runs[n].shaft)) for n in names}
    top = max(float(f.max()) for f in F.values()) or 1.0
    groups, used = [], set()
    for i, a in enumerate(names):
        if a in used:
            continue
        g = [a] + [
            b
            for b in names[i + 1 :]
            if b not in used and float(np.max(np.abs(F[a] - F[b]))) <= rel * top
        ]
        if len(g) > 1:
            used.update(g)
            sel = (t > 0.25 * t[-1]) & (t < 0.75 * t[-1])
            groups.append((g, float(np.mean(F[a][sel]))))
    return groups


#: the report's target of each arrangement's peak shaft force (Fig. 14)
FIG14_IDS = {
    "1": "B.fig14.F_case1",
    "2": "B.fig14.F_case2",
    "2*": "B.fig14.F_case2star",
    "3": "B.fig14.F_case3",
}


def paper_shaft_forces(value) -> dict:
    """``{arrangement: paper's peak [N]}``, ``value`` reading a target (``paper_value``)."""
    return {a: value(t) for a, t in FIG14_IDS.items()}
