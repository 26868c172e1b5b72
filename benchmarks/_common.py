"""Shared helpers of the benchmarks (not a benchmark file itself).

Everything here calls the models' public functions (or, for one right-hand-side
evaluation, the generated functions the solvers call); nothing is re-implemented.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

#: Fig. 9 of paper B: the gaps the paper plots [mm], and a finer sweep (0.05 mm steps)
FIG9_PAPER_GAPS_MM = (0.6, 0.75, 1.0, 1.3)
FIG9_FINE_GAPS_MM = tuple(np.round(np.arange(0.6, 1.3001, 0.05), 3))
#: end time of the Fig. 9 runs [s] (as the report's claim uses)
FIG9_T_END = 0.35


def median_time(fn, repeat: int = 5, warmup: bool = False) -> float:
    """Median wall time of ``fn()`` over ``repeat`` calls [s] (one unmeasured call first
    with ``warmup``)."""
    import time

    if warmup:
        fn()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def car_params(system: str) -> dict:
    """Paper A's GAZ-3110 parameters for ``standard`` or ``differential`` (SI)."""
    from brakelab.numeric import car as C

    keys = C.STANDARD_KEYS if system == "standard" else C.DIFFERENTIAL_KEYS
    p = C.parameters()
    return {k: p[k] for k in keys}


def fig9_sweep(gaps_mm) -> list[float]:
    """K_d (max over the levers) of the drum brake in load descent, one run per gap."""
    from brakelab.numeric import drum_brake as D

    return [
        D.simulate(D.case("fig9", gap=g * 1e-3), t_end=FIG9_T_END).metrics["Kd_max"]
        for g in gaps_mm
    ]


def show(fig) -> int:
    """Render ``fig`` as the notebook's ``display(fig)`` does (IPython's inline backend:
    PNG at the figure's dpi with ``bbox_inches="tight"``); returns the PNG size [bytes]."""
    import io

    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    return buf.tell()


def car_widget_solve(values=None):
    """The solving half of paper A's slider: standard and differential simulations."""
    from brakelab.widgets import car as W

    return W.update(values or {})


def car_widget_plot(std, dif):
    """The drawing half of paper A's slider: the 2 x 2 figure, rendered."""
    from brakelab.plots import car as P

    return show(P.compare(std, dif))


_CAR_FIGURE = None


def car_widget_update(values=None):
    """What paper A's slider does (brakelab.widgets.car.explorer's redraw): both
    simulations, then the panel's 2 x 2 figure (made once, redrawn) rendered to PNG."""
    global _CAR_FIGURE
    from brakelab.widgets.car import compare_figure

    if _CAR_FIGURE is None:
        _CAR_FIGURE = compare_figure()
    std, dif = car_widget_solve(values)
    _CAR_FIGURE.png(std, dif)
    return std, dif


def drum_widget_plot(r):
    from brakelab.plots import drum_brake as P

    return show(P.friction_forces(r, title="Friction forces and braking torque"))


_DRUM_FIGURE = None


def drum_widget_update(**values):
    """What the drum-brake slider does (brakelab.widgets.brakes.drum_widget's show): one
    simulation, then the widget's figure (made once, curves updated) rendered to PNG."""
    global _DRUM_FIGURE
    from brakelab.widgets.brakes import drum_figure, drum_update

    if _DRUM_FIGURE is None:
        _DRUM_FIGURE = drum_figure()
    r = drum_update(**values)
    _DRUM_FIGURE.png(r)
    return r


# --- the slider panels: one move split into solve, draw and encode ------------------------
#: the panels that send their figure as tiles, one per axes (brakelab.widgets.panel.
#: FigureView with grid=...): their encode is that of the tiles a move changed
TILED = {"closed_form": (2, 2)}


def panels() -> dict:
    """For each slider panel: ``(solve(k), kept_figure())`` where ``solve(k)`` is the
    solving half of one move for the k-th of two neighbouring slider positions (one
    slider step apart, as a student moves) and returns the arguments of the kept
    figure's draw; the figure is the panel's own (brakelab.widgets.*); how it is sent
    is in :data:`TILED`."""
    from brakelab.widgets import brakes as WB
    from brakelab.widgets import car as WC
    from brakelab.widgets import closed_form as WF

    d = WF.paper_defaults()
    start = {k: s.value for k, s in WF.sliders(d).items()}
    return {
        "paper_A": (lambda k: WC.update({"v0": (50 + k) / 3.6}), WC.compare_figure),
        "drum": (lambda k: (WB.drum_update(gap_mm=0.5 + 0.05 * k),), WB.drum_figure),
        "disc": (lambda k: (WB.disc_update(gap_mm=0.5 + 0.05 * k),), WB.disc_figure),
        "closed_form": (
            lambda k: ({**start, "J": start["J"] + 0.005 * k},),
            lambda: WF.overview_figure(d),
        ),
    }
