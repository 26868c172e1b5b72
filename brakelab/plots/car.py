"""Figures of paper A (Figs. 4-6) from :func:`brakelab.numeric.car.simulate` results.

Each function takes a :class:`~brakelab.simulate.SimResult` and returns a matplotlib
Figure; nothing is solved here.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np


def _ax(ax, title, ylabel):
    if ax is None:
        fig, ax = plt.subplots(figsize=(6.4, 3.6), layout="constrained")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return ax.figure, ax


def speed(res, title="speed of the braking drum", ax=None):
    """Fig. 4a / 6a: speed of the braked wheel (drum) ``v2`` and of the car ``v1`` [m/s]."""
    fig, ax = _ax(ax, title, "v [m/s]")
    c = res.columns
    ax.plot(c["t"], c["v2"], lw=1.0, label="v2, braking drum (pump 2)")
    ax.plot(c["t"], c["v1"], lw=1.0, ls="--", label="v1, car")
    if res.metrics.get("braking_time"):
        ax.axvline(res.metrics["braking_time"], color="0.5", lw=0.8, ls=":")
    ax.legend(fontsize=8)
    return fig


def link_forces(res, title="efforts in the elastic links", ax=None):
    """Fig. 4b / 6b: link forces ``F_C12 = C_T (X1 - X2)``, ``F_C13`` [N]."""
    fig, ax = _ax(ax, title, "F [N]")
    c = res.columns
    ax.plot(c["t"], c["F_C12"], lw=1.0, label="F_C12")
    ax.plot(c["t"], c["F_C13"], lw=1.0, ls="--", label="F_C13")
    if res.metrics.get("decay_time"):
        ax.axvline(res.metrics["decay_time"], color="0.5", lw=0.8, ls=":", label="decay time (5 %)")
    ax.legend(fontsize=8)
    return fig


def braking_forces(res, title="braking efforts", ax=None):
    """Fig. 5a: braking forces on the pumps ``F_T2``, ``F_T3`` [N]."""
    fig, ax = _ax(ax, title, "F_T [N]")
    c = res.columns
    ax.plot(c["t"], c["F_T2"], lw=1.0, label="F_T2")
    ax.plot(c["t"], c["F_T3"], lw=1.0, ls="--", label="F_T3")
    ax.legend(fontsize=8)
    return fig


def acceleration(res, title="acceleration of the braking drum", ax=None):
    """Fig. 5b: acceleration of the braked wheel ``a2`` and of the car ``a1`` [m/s^2]."""
    fig, ax = _ax(ax, title, "a [m/s²]")
    c = res.columns
    ax.plot(c["t"], c["a2"], lw=1.0, label="a2, braking drum")
    ax.plot(c["t"], c["a1"], lw=1.0, ls="--", label="a1, car")
    ax.legend(fontsize=8)
    return fig


def compare(std, diff, t_max=None, axs=None):
    """Standard vs differential brake side by side: speeds and link forces (2 x 2).

    With ``axs`` (a 2 x 2 array of Axes, e.g. of a figure kept by a widget) the panels
    are cleared and drawn again there instead of in a new figure.
    """
    if axs is None:
        fig, axs = plt.subplots(2, 2, figsize=(10, 6), layout="constrained", sharex="col")
    else:
        fig = axs[0, 0].figure
        for a in axs.flat:
            a.cla()
    speed(std, "standard: speed", axs[0, 0])
    link_forces(std, "standard: link forces", axs[1, 0])
    speed(diff, "differential: speed", axs[0, 1])
    link_forces(diff, "differential: link forces", axs[1, 1])
    for a in axs.flat:
        a.label_outer()  # time axis labelled once per column
    if t_max:
        for a in axs.flat:
            a.set_xlim(0, t_max)
    return fig


# --- paper A's figures with its printed numbers overlaid (values passed by the caller) ------
PAPER = dict(color="k", mfc="white", ms=9, mew=1.4, ls="none", zorder=9)


def fig4a(res, paper_tb):
    """Fig. 4a: speeds of the differential brake; paper: the stop after ``paper_tb`` [s]."""
    fig = speed(res, "Fig. 4a: differential brake, speed of the braking drum")
    ax = fig.axes[0]
    ax.plot([paper_tb], [0.0], "v", **PAPER, label=f"paper: stop after {paper_tb:g} s")
    ax.legend(fontsize=8)
    return fig


def fig4b(res, paper_decay):
    """Fig. 4b: link forces of the differential brake; paper: loads die out by ``paper_decay``."""
    fig = link_forces(res, "Fig. 4b: differential brake, efforts in the elastic links")
    ax = fig.axes[0]
    ax.axvline(
        paper_decay,
        color="k",
        lw=1.2,
        ls="--",
        label=f"paper: dynamic loads gone after {paper_decay:g} s",
    )
    ax.set_xlim(0, 4 * paper_decay)
    ax.legend(fontsize=8)
    return fig


def _first_peak(t, y, t_max):
    sel = t < t_max
    i = int(np.argmax(y[sel]))
    return float(t[sel][i]), float(y[sel][i])


def fig6a(res, paper_amp, t_max=1.5):
    """Fig. 6a: speeds of the standard brake; paper: the speed amplitude ``paper_amp``
    [m/s], drawn as a bar of +-amplitude about the car's speed at the first swing."""
    fig = speed(res, "Fig. 6a: standard brake, speed of the braking drum")
    ax = fig.axes[0]
    c = res.columns
    sel = (c["t"] > 0.02) & (c["t"] < 0.5)
    tp = float(c["t"][sel][int(np.argmax(np.abs(c["v2"] - c["v1"])[sel]))])
    v1 = float(np.interp(tp, c["t"], c["v1"]))
    ax.errorbar(
        [tp],
        [v1],
        yerr=[[paper_amp], [paper_amp]],
        color="k",
        lw=1.6,
        capsize=5,
        label=f"paper: amplitude {paper_amp:g} m/s",
    )
    ax.set_xlim(0, t_max)
    ax.legend(fontsize=8)
    return fig


def fig6b(res, paper_amp, paper_period, t_max=1.5):
    """Fig. 6b: link forces of the standard brake; paper: force amplitude ``paper_amp`` [N]
    about the mean and period ``paper_period`` [s], as a bar and a span from the first peak."""
    fig = link_forces(res, "Fig. 6b: standard brake, efforts in the elastic links")
    ax = fig.axes[0]
    c = res.columns
    sel = c["t"] < t_max
    mean = float(np.mean(c["F_C12"][sel]))
    tp, _ = _first_peak(c["t"], c["F_C12"], 0.3)
    ax.errorbar(
        [tp],
        [mean],
        yerr=[[paper_amp], [paper_amp]],
        color="k",
        lw=1.6,
        capsize=5,
        label=f"paper: amplitude {paper_amp:g} N",
    )
    top = float(np.max(c["F_C12"][sel]))
    y = 1.08 * top
    ax.annotate(
        "", (tp + paper_period, y), (tp, y), arrowprops=dict(arrowstyle="<->", color="k", lw=1.2)
    )
    ax.plot([], [], color="k", lw=1.2, label=f"paper: period {paper_period:g} s (arrow)")
    ax.set_xlim(0, t_max)
    ax.set_ylim(-0.08 * top, 1.2 * top)
    ax.legend(fontsize=8, loc="lower right")
    return fig
