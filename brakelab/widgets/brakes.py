"""Sliders for the drum and disc brake models (paper B, sec. 4.2 ranges).

What the sliders move and where they start is data: the ``[panel]`` table of
``data/tkt300.toml`` and ``data/sime45k.toml`` (the case, each slider's range, step,
unit and label), read by :func:`brakelab.numeric.panels.sliders`; each slider starts at
the panel case's value (Fig. 12 case 3 for the drum: J 1.245 kg·m², T_R 213.2 N·m, gap
0.3 mm; Table 5 for the disc). The model is a :class:`brakelab.numeric.panels.PanelModel`
object (:data:`~brakelab.numeric.panels.TWO_LEVER`, the teaching model, or
:data:`~brakelab.numeric.panels.MULTIBODY`, the TKT-300 with paper B's elements), and a
move runs the model floor's scenario :func:`brakelab.numeric.panels.drum_run` /
:func:`~brakelab.numeric.panels.disc_run`, which the book's frames call too. A slider's
value goes to SI through :meth:`brakelab.numeric.panels.Slider.si`
(:func:`brakelab.units.to_unit`). Each move is one simulation on the compiled path.

The panel prints the braking numbers a student reads (t_B, K_d of each shoe and of the
torque); the split of a move's time (solve, redraw, draw, encode) is kept out of sight
in the panel's message for the browser benchmark
(:func:`brakelab.widgets.panel.hidden_timing`).
"""

from __future__ import annotations

import time

from brakelab.errors import BrakelabError
from brakelab.numeric import panels
from brakelab.numeric.panels import DISC, DRUM_MODELS, TWO_LEVER, drum_model  # noqa: F401
from brakelab.widgets.panel import Panel, hidden_timing

#: the slider values a drum update takes, in the sliders' units (data/tkt300.toml [panel])
#: a panel's axes keep their limits while its curves fill this share of them
HOLD = 0.35

_DRUM_ARGS = {
    "gap_mm": "gap",
    "rise_time": "rise_time",
    "mu": "mu",
    "runout_mm": "runout",
    "ovality_mm": "ovality",
    "J": "J",
    "T_R": "T_R",
}
_DISC_ARGS = {"gap_mm": "gap", "mu": "mu", "runout_mm": "runout", "J": "J", "T_R": "T_R"}


def _si(model, args: dict, given: dict) -> dict:
    """The given slider values (``gap_mm=0.5``...) as the model's SI inputs."""
    s = panels.sliders(model)
    return {args[k]: s[args[k]].si(v) for k, v in given.items() if v is not None}


def drum_update(
    gap_mm=None,
    rise_time=None,
    mu=None,
    runout_mm=None,
    ovality_mm=None,
    J=None,
    T_R=None,
    actuator="magnet",
    t_end=None,
    model=TWO_LEVER,
):
    """One drum panel move without the display: the run of the panel's scenario
    (:func:`brakelab.numeric.panels.drum_run`) with the slider values given, in the
    sliders' units (mm for the gap, run-out and ovality; ``None``: the panel case's
    value). ``model``: a :class:`~brakelab.numeric.panels.PanelModel` or its label
    (``"two-lever"``, ``"multibody"``)."""
    m = drum_model(model)
    si = _si(
        m,
        _DRUM_ARGS,
        dict(
            gap_mm=gap_mm,
            rise_time=rise_time,
            mu=mu,
            runout_mm=runout_mm,
            ovality_mm=ovality_mm,
            J=J,
            T_R=T_R,
        ),
    )
    return panels.drum_run(m, t_end=t_end, actuator=actuator, **si)


def drum_figure(title="TKT-300: friction forces and braking torque"):
    """The drum panel's kept figure (:func:`brakelab.plots.drum_brake.panel_figure`): the
    axes follow the run, so the peak the panel reports is on the chart."""
    from brakelab.plots import drum_brake as P
    from brakelab.plots.kept import KeptFigure, hold_limits, set_curves, thin

    def redraw(fig, r):
        t, (f1, f2, tb) = thin(r.t, r.F_f[0], r.F_f[1], r.T_B)
        a, b = fig.axes
        tops = {
            a: max(f1.max(), f2.max(), r.static["F_static"][0]),
            b: max(tb.max(), r.static["T_static"]),
        }
        olds = {ax: ax.get_ylim() for ax in (a, b)}
        set_curves(a, t, (f1, f2), keep=HOLD)
        a.lines[2].set_ydata([r.static["F_static"][0]] * 2)
        set_curves(b, t, (tb,), keep=HOLD)
        b.lines[1].set_ydata([r.static["T_static"]] * 2)
        for ax, top in tops.items():  # from 0 to the peak the panel reports, held
            ax.set_ylim(0, hold_limits((0, olds[ax][1]), (0, 1.05 * top), HOLD)[1])

    return KeptFigure(lambda r: P.panel_figure(r, title=title), redraw)


#: the width of a drum or disc slider's label [em]: the longest, "load torque T_R (+
#: lifting) [N·m]", is 16.1 em in DejaVu Sans (tests/test_panels.py measures every label)
LABEL_EM = 17.5
#: the width of the slider's track and readout beside the label [em]
TRACK_EM = 12


def _slider(s: panels.Slider, W):
    """An ipywidgets slider for a panel slider: whole label with its unit, the start
    value on the grid, a readout that shows it (1.245, not 1.2)."""
    return W.FloatSlider(
        value=s.start,
        min=s.lo,
        max=s.hi,
        step=s.step,
        description=s.description,
        readout_format=".4g",
        continuous_update=False,
        style={"description_width": f"{LABEL_EM}em"},
        layout=W.Layout(width=f"{LABEL_EM + TRACK_EM}em"),
    )


def _column_layout(W):
    return W.Layout(flex_flow="row wrap", width="100%")


def _image(W):
    return W.Image(format="png", layout=W.Layout(max_width="100%", height="auto"))


def _kd_text(m) -> str:
    shoes = ", ".join(
        f"{k.replace('lever', 'shoe ').replace('_', ' ')} {v:.3f}" for k, v in m["Kd"].items()
    )
    return f"K<sub>d</sub>: {shoes}; of the torque {m['Kd_torque']:.3f}"


def _t_b(m) -> str:
    tb = m["braking_time"]
    return "no stop in the run" if tb is None else f"t<sub>B</sub> = {tb:.4g} s"


def drum_widget():
    """Interactive TKT-300/TKTG-300M: the friction forces, T_B(t) and the metrics."""
    import ipywidgets as W

    specs = panels.sliders(TWO_LEVER)
    back = {v: k for k, v in _DRUM_ARGS.items()}
    s = {back[name]: _slider(sp, W) for name, sp in specs.items()}
    s["actuator"] = W.ToggleButtons(
        options=[("magnet (TKT-300)", "magnet"), ("thruster (TKTG-300M)", "thruster")],
        description="actuator",
        style={"description_width": "6em"},
    )
    s["model"] = W.ToggleButtons(
        options=[(m.label, m) for m in DRUM_MODELS],
        value=TWO_LEVER,
        description="model",
        style={"description_width": "6em"},
    )
    img = _image(W)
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
        msg.value = (
            f"{_t_b(m)} (first contact to the stop); {_kd_text(m)}; energy "
            f"residual {m['energy_residual']:.1e}{hidden_timing(solve, drawn)}"
        )

    for w in s.values():
        w.observe(show, names="value")
    show()
    ws = list(s.values())
    return Panel(
        [
            W.Box([W.VBox(ws[:4]), W.VBox(ws[4:7])], layout=_column_layout(W)),
            W.Box(ws[7:], layout=_column_layout(W)),
            img,
            msg,
        ],
        drawn,
    )


def disc_update(
    gap_mm=None, mu=None, runout_mm=None, J=None, T_R=None, arrangement="3", t_end=None
):
    """One disc panel move without the display: the run of
    :func:`brakelab.numeric.panels.disc_run` with the slider values given, in the
    sliders' units (``None``: the panel case's value, Table 5)."""
    si = _si(DISC, _DISC_ARGS, dict(gap_mm=gap_mm, mu=mu, runout_mm=runout_mm, J=J, T_R=T_R))
    return panels.disc_run(t_end=t_end, arrangement=arrangement, **si)


def disc_figure():
    """The disc panel's kept figure: pad friction forces, braking torque, shaft force."""
    from brakelab.plots import disc_brake as P
    from brakelab.plots.kept import KeptFigure, hold_limits, set_curves, thin

    def redraw(fig, r):
        t, ys = thin(r.t, *P.force_curves(r))
        ax = fig.axes[0]
        old = ax.get_ylim()
        set_curves(ax, t, ys, keep=HOLD)
        top = max(y.max() for y in ys)  # from 0 to the peak, held
        ax.set_ylim(0, hold_limits((0, old[1]), (0, 1.05 * top), HOLD)[1])

    return KeptFigure(P.forces, redraw)


def disc_widget():
    """Interactive SIME 45K: gap, mu, run-out, inertia, T_R and the Fig. 13 arrangement."""
    import ipywidgets as W

    from brakelab.numeric import disc_brake as DB

    specs = panels.sliders(DISC)
    back = {v: k for k, v in _DISC_ARGS.items()}
    s = {back[name]: _slider(sp, W) for name, sp in specs.items()}
    s["arrangement"] = W.ToggleButtons(
        options=list(DB.arrangements()),
        value=DISC.case()["arrangement"],
        description="Fig. 13",
        style={"description_width": "6em"},
    )
    img = _image(W)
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
        msg.value = (
            f"{_t_b(m)}; {_kd_text(m)}; peak force on the shaft "
            f"{m['shaft_force_peak']:.0f} N{hidden_timing(solve, drawn)}"
        )

    for w in s.values():
        w.observe(show, names="value")
    show()
    ws = list(s.values())
    return Panel(
        [W.Box([W.VBox(ws[:3]), W.VBox(ws[3:5])], layout=_column_layout(W)), ws[5], img, msg], drawn
    )
