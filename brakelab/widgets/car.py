"""Sliders for paper A: standard vs differential brake side by side.

:func:`explorer` returns an ipywidgets box: initial speed ``v0`` [km/h], accumulator
pressure ``P_0`` [MPa], throttle coefficient ``C_DR``, link stiffness ``C_T``,
masses ``m1``, ``m2`` (= ``m3``), ``m3`` separately, and the standard brake's ``F_T``.
A slider move runs :func:`update` (both simulations, the steady reading of Eq. 6,
``rtol = 1e-5``; the compressible reading gives the same curves to 0.1 %; the compiled
solver path of :mod:`brakelab.numeric.car_compiled`, a few ms for both) and redraws
:func:`brakelab.plots.car.compare`.
"""

from __future__ import annotations

import time

from brakelab.numeric import car as C
from brakelab.plots import car as plots

#: slider name -> (label, unit shown, factor to SI, min, max, step)
SLIDERS = {
    "v0": ("v0", "km/h", 1 / 3.6, 5.0, 120.0, 1.0),
    "P_0": ("P_0", "MPa", 1e6, 0.0, 0.5, 0.005),
    "C_DR": ("C_DR", "1e-9 m³/(s·Pa)", 1e-9, 0.5, 20.0, 0.05),
    "C_T": ("C_T", "kN/m", 1e3, 2.0, 200.0, 0.5),
    "m1": ("m1", "kg", 1.0, 200.0, 2000.0, 5.0),
    "m2": ("m2", "kg", 1.0, 2.0, 200.0, 0.5),
    "m3": ("m3", "kg", 1.0, 2.0, 200.0, 0.5),
    "F_T": ("F_T (standard)", "N", 1.0, 50.0, 3000.0, 5.0),
}


def update(values: dict, base=None, rtol=1e-5):
    """Run both brakes for slider ``values`` (SI); return ``(standard, differential)``.

    ``values`` maps parameter names to SI values; the rest come from ``base``
    (default: the GAZ-3110 set of ``data/gaz3110.toml``).
    """
    p = dict(base or C.parameters())
    p.update(values)
    p["reading"] = "steady"
    std = C.simulate(
        {k: p[k] for k in C.STANDARD_KEYS}, rtol=rtol, extrema=True, decay=False, samples=800
    )
    dif = C.simulate(
        {k: p[k] for k in C.DIFFERENTIAL_KEYS}, rtol=rtol, extrema=False, decay=True, samples=800
    )
    return std, dif


def summary(std, dif) -> str:
    """One line per brake with its key numbers (fixed formatting)."""

    def f(x, fmt):
        return "-" if x is None else format(x, fmt)

    s, d = std.metrics, dif.metrics
    return (
        f"standard:     stop {f(s['braking_time'], '.2f')} s, {f(s['braking_distance'], '.1f')}"
        f" m, period {f(s['period'], '.3f')} s, link-force amplitude "
        f"{f(s['force_amplitude'], '.0f')} N, speed amplitude {f(s['speed_amplitude'], '.2f')}"
        f" m/s\ndifferential: stop {f(d['braking_time'], '.2f')} s, "
        f"{f(d['braking_distance'], '.1f')} m, oscillation decays in "
        f"{f(d['decay_time'], '.2f')} s"
    )


def _redraw(fig, std, dif) -> None:
    """New data into the kept 2 x 2 figure of :func:`brakelab.plots.car.compare`: the
    curves thinned to what the panel resolves, the braking- and decay-time markers
    moved; drawn anew only if a marker appears or disappears."""
    from brakelab.plots.kept import grid_axes, set_curves, set_marker, thin

    axs = grid_axes(fig, 2, 2)
    same = True
    for col, r in enumerate((std, dif)):
        c = r.columns
        t, (v2, v1, f12, f13) = thin(c["t"], c["v2"], c["v1"], c["F_C12"], c["F_C13"])
        for ax, ys, marker in (
            (axs[0, col], (v2, v1), r.metrics.get("braking_time")),
            (axs[1, col], (f12, f13), r.metrics.get("decay_time")),
        ):
            set_curves(ax, t, ys)
            has = len(ax.lines) > 2
            same &= set_marker(ax, 2, marker) if marker else not has
    if not same:
        plots.compare(std, dif, axs=axs)


def compare_figure():
    """The panel's kept 2 x 2 figure (:func:`brakelab.plots.car.compare`)."""
    from brakelab.plots.kept import KeptFigure

    return KeptFigure(plots.compare, _redraw, dpi=80)


def make_sliders(p: dict) -> dict:
    """The panel's sliders (:data:`SLIDERS`) at the values of ``p`` (SI)."""
    import ipywidgets as W

    return {
        k: W.FloatSlider(
            value=round(p[k] / fac, 6),
            min=lo,
            max=hi,
            step=step,
            description=f"{label} [{unit}]",
            continuous_update=False,
            style={"description_width": "150px"},
            layout=W.Layout(width="420px"),
            readout_format=".4g",
        )
        for k, (label, unit, fac, lo, hi, step) in SLIDERS.items()
    }


def explorer(base=None):
    """The slider panel (needs ipywidgets and a running kernel)."""
    import ipywidgets as W

    from brakelab.errors import BrakelabError
    from brakelab.widgets.panel import Panel, hidden_timing

    p = dict(base or C.parameters())
    C.warm_compiled()  # the solver's machine code loaded now, not at the first move
    sliders = make_sliders(p)
    couple = W.Checkbox(value=True, description="m3 = m2 (equal wheels)")
    img = W.Image(format="png", layout=W.Layout(max_width="100%", height="auto"))
    info = W.HTML()
    drawn = compare_figure()

    def redraw(*_):
        vals = {k: s.value * SLIDERS[k][2] for k, s in sliders.items()}
        if couple.value:
            vals["m3"] = vals["m2"]
        t0 = time.perf_counter()
        try:
            std, dif = update(vals, p)
        except BrakelabError as e:  # a bad combination: say so in one line, keep the panel
            info.value = f"<b>cannot simulate:</b> {e}"
            return
        solve = time.perf_counter() - t0
        img.value = drawn.png(std, dif)
        info.value = (
            "<pre style='white-space: pre-wrap'>"
            + summary(std, dif)
            + "</pre>"
            + hidden_timing(solve, drawn)
        )

    for s in sliders.values():
        s.observe(redraw, names="value")
    couple.observe(redraw, names="value")
    redraw()
    return Panel(
        [
            W.Box(
                [W.VBox(list(sliders.values())[:4]), W.VBox([*list(sliders.values())[4:], couple])],
                layout=W.Layout(flex_flow="row wrap", width="100%"),
            ),
            info,
            img,
        ],
        drawn,
    )
