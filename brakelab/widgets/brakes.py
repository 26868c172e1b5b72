"""Sliders for the drum and disc brake models (paper B, sec. 4.2 ranges).

gap 0.3-1.3 mm, spring-force rise time 0.1-0.4 s, mu 0.33-0.5, run-out and ovality
0-0.5 mm, inertia J, T_R lifting/lowering, magnet vs thruster, and the model: the
two-lever model for teaching (:mod:`brakelab.numeric.drum_brake`) or the multibody
TKT-300 with paper B's elements (:mod:`brakelab.numeric.drum_brake_mbs`). Each slider
move runs one simulation on the compiled path (a few tens of ms for either model).
"""

from __future__ import annotations

import time

from brakelab.errors import BrakelabError
from brakelab.numeric import disc_brake as DB

#: the drum widget's models: name -> the numeric module (both have ``case`` and
#: ``simulate``, and runs with ``t``, ``T_B``, ``F_f``, ``N``, the lever angles in ``y``)
DRUM_MODELS = {"two-lever": "drum_brake", "multibody": "drum_brake_mbs"}


def drum_model(model: str = "two-lever"):
    """The numeric module of the drum widget's ``model`` (see :data:`DRUM_MODELS`)."""
    import importlib

    if model not in DRUM_MODELS:
        from brakelab.errors import ParameterError

        raise ParameterError("model", model, "", " or ".join(DRUM_MODELS))
    return importlib.import_module(f"brakelab.numeric.{DRUM_MODELS[model]}")


def drum_update(
    gap_mm=0.3,
    rise_time=0.1,
    mu=0.33,
    runout_mm=0.0,
    ovality_mm=0.0,
    J=1.245,
    T_R=213.2,
    actuator="magnet",
    t_end=None,
    model="two-lever",
):
    """One widget update without the display: simulate and return the run [SI inside].

    ``model``: ``"two-lever"`` or ``"multibody"`` (:data:`DRUM_MODELS`); the multibody
    thruster brake is released by the STEP over the piston's descent, as paper B models
    it (the armature belongs to the magnet)."""
    mod = drum_model(model)
    extra = {}
    if model == "multibody" and actuator != "magnet":
        extra["release"] = "step"
    p = mod.case(
        "fig12_case3",
        gap=gap_mm * 1e-3,
        rise_time=rise_time,
        mu=mu,
        runout=runout_mm * 1e-3,
        ovality=ovality_mm * 1e-3,
        J=J,
        T_R=T_R,
        actuator=actuator,
        **extra,
    )
    return mod.simulate(p, t_end=t_end)


def drum_figure(title="Friction forces and braking torque"):
    """The drum widget's kept figure: Fig. 8's friction forces and braking torque."""
    from brakelab.plots import drum_brake as P
    from brakelab.plots.kept import KeptFigure, set_curves, thin

    def redraw(fig, r):
        t, ys = thin(r.t, r.F_f[0], r.T_B, r.F_f[1])
        set_curves(fig.axes[0], t, ys)

    return KeptFigure(lambda r: P.friction_forces(r, title=title), redraw)


def drum_widget():
    """Interactive TKT-300/TKTG-300M: T_B(t), the friction forces and the metrics."""
    import ipywidgets as W

    from brakelab.widgets.panel import Panel, timing_note

    s = dict(
        gap_mm=W.FloatSlider(value=0.3, min=0.3, max=1.3, step=0.05, description="gap [mm]"),
        rise_time=W.FloatSlider(value=0.1, min=0.1, max=0.4, step=0.05, description="rise [s]"),
        mu=W.FloatSlider(value=0.33, min=0.33, max=0.5, step=0.01, description="mu"),
        runout_mm=W.FloatSlider(value=0.0, min=0, max=0.5, step=0.05, description="run-out [mm]"),
        ovality_mm=W.FloatSlider(value=0.0, min=0, max=0.5, step=0.05, description="ovality [mm]"),
        J=W.FloatSlider(value=1.245, min=0.5, max=12, step=0.1, description="J [kg m2]"),
        T_R=W.FloatSlider(value=213.2, min=-300, max=300, step=10, description="T_R [N m]"),
        actuator=W.ToggleButtons(options=["magnet", "thruster"], description="actuator"),
        model=W.ToggleButtons(options=list(DRUM_MODELS), description="model"),
    )
    img = W.Image(format="png")
    msg = W.HTML()
    drawn = drum_figure()

    def show(_=None):
        t0 = time.perf_counter()
        try:
            r = drum_update(**{k: w.value for k, w in s.items()})
        except BrakelabError as e:  # a bad combination (e.g. cannot stop): one line
            msg.value = f"<b>Not possible:</b> {e}"
            return
        solve = time.perf_counter() - t0
        img.value = drawn.png(r)
        m = r.metrics
        kd = ", ".join(f"{k} {v:.3f}" for k, v in m["Kd"].items())
        msg.value = (f"t_B = {m['braking_time']:.4g} s, K_d: {kd}, energy residual "
                     f"{m['energy_residual']:.1e}  {timing_note(solve, drawn)}")

    for w in s.values():
        w.observe(show, names="value")
    show()
    return Panel([W.HBox([W.VBox(list(s.values())[:4]), W.VBox(list(s.values())[4:])]),
                  img, msg], drawn)


def disc_update(gap_mm=0.3, mu=0.42, runout_mm=0.0, J=10.9, T_R=0.0, arrangement="3"):
    """One disc-brake widget update without the display: simulate and return the run."""
    p = DB.case(
        "table5",
        gap=gap_mm * 1e-3,
        mu=mu,
        runout=runout_mm * 1e-3,
        J=J,
        T_R=T_R,
        arrangement=arrangement,
    )
    return DB.simulate(p)


def disc_figure():
    """The disc widget's kept figure: pad friction forces, braking torque, shaft force."""
    from brakelab.plots import disc_brake as P
    from brakelab.plots.kept import KeptFigure, set_curves, thin

    def redraw(fig, r):
        t, ys = thin(r.t, *P.force_curves(r))
        set_curves(fig.axes[0], t, ys)

    return KeptFigure(P.forces, redraw)


def disc_widget():
    """Interactive SIME 45K: gap, mu, run-out, inertia, T_R and the Fig. 13 arrangement."""
    import ipywidgets as W

    from brakelab.widgets.panel import Panel, timing_note

    s = dict(
        gap_mm=W.FloatSlider(value=0.3, min=0.3, max=1.3, step=0.05, description="gap [mm]"),
        mu=W.FloatSlider(value=0.42, min=0.33, max=0.5, step=0.01, description="mu"),
        runout_mm=W.FloatSlider(value=0.0, min=0, max=0.5, step=0.05, description="run-out [mm]"),
        J=W.FloatSlider(value=10.9, min=0.5, max=12, step=0.1, description="J [kg m2]"),
        T_R=W.FloatSlider(value=0.0, min=-300, max=300, step=10, description="T_R [N m]"),
        arrangement=W.ToggleButtons(options=list(DB.arrangements()), value="3",
                                    description="Fig. 13"),
    )
    img = W.Image(format="png")
    msg = W.HTML()
    drawn = disc_figure()

    def show(_=None):
        t0 = time.perf_counter()
        try:
            r = disc_update(**{k: w.value for k, w in s.items()})
        except BrakelabError as e:
            msg.value = f"<b>Not possible:</b> {e}"
            return
        solve = time.perf_counter() - t0
        img.value = drawn.png(r)
        m = r.metrics
        kd = ", ".join(f"{k} {v:.3f}" for k, v in m["Kd"].items())
        msg.value = (f"t_B = {m['braking_time']:.4g} s, K_d: {kd}, shaft force peak "
                     f"{m['shaft_force_peak']:.0f} N  {timing_note(solve, drawn)}")

    for w in s.values():
        w.observe(show, names="value")
    show()
    return Panel([W.HBox([W.VBox(list(s.values())[:3]), W.VBox(list(s.values())[3:])]),
                  img, msg], drawn)
