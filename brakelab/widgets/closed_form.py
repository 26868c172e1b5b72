"""Sliders on paper B's closed-form relations: J, omega, mu, T_B, T_R, R_o, R_i.

``explorer()`` returns an ipywidgets box; moving a slider redraws the four panels of
:func:`brakelab.plots.closed_form.overview`. A value the relations cannot take (no
stop while lowering, R_i >= R_o) is shown as one line instead of a figure.
"""

from __future__ import annotations

import ipywidgets as w

from brakelab.errors import BrakelabError
from brakelab.plots import closed_form as plots
from brakelab.widgets.panel import FigureView, Panel, hidden_timing


def paper_defaults() -> dict:
    """Slider start values: Table 3 inputs, the 45K radii of Table 5, Table 1 inertias."""
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.report.claims.paper_B_closed_form import table1

    t3, t5, t1 = input_set("table3"), input_set("table5"), table1()
    return dict(
        J=t3["J"],
        omega=t3["omega"],
        T_B=t3["T_B"],
        T_R=t3["T_R"],
        mu=t3["mu"],
        R_o=t5["R_o"],
        R_i=t5["R_i"],
        R_d=t3["R_d"],
        k_f=t5["k_f"],
        J_drum=t1["TKT-300"]["inertia"],
        J_disc=t1["45K"]["inertia"],
    )


#: slider name -> (min, max, step, label) in the units a student reads (mm for radii)
RANGES = {
    "J": (0.3, 15.0, 0.005, "J [kg·m²]"),
    "omega": (10, 160, 0.1, "ω [1/s]"),
    "T_B": (100, 1000, 1, "T_B [N·m]"),
    "T_R": (0, 800, 0.1, "T_R [N·m]"),
    "mu": (0.25, 0.6, 0.01, "μ [-]"),
    "R_o": (80, 200, 1, "R_o [mm]"),
    "R_i": (40, 190, 1, "R_i [mm]"),
}


def sliders(d: dict) -> dict:
    """The sliders, in the units a student reads (mm for radii)."""
    f = dict(
        continuous_update=False, style={"description_width": "9em"}, layout=w.Layout(width="28em")
    )
    start = {**d, "R_o": d["R_o"] * 1e3, "R_i": d["R_i"] * 1e3}
    return {
        k: w.FloatSlider(start[k], min=lo, max=hi, step=step, description=label, **f)
        for k, (lo, hi, step, label) in RANGES.items()
    }


def _si(values: dict) -> dict:
    """Slider values (radii in mm) in SI."""
    return {**values, "R_o": values["R_o"] * 1e-3, "R_i": values["R_i"] * 1e-3}


def _ranges() -> dict:
    """The sliders' ranges as :class:`brakelab.plots.closed_form.Overview` takes them [SI]."""
    out = {k: RANGES[k][:2] for k in ("J", "omega", "T_B", "T_R")}
    out["R"] = (RANGES["R_i"][0] * 1e-3, RANGES["R_o"][1] * 1e-3)
    return out


def render(values: dict, fixed: dict):
    """The overview figure for slider ``values`` (radii in mm) and ``fixed`` values."""
    v = _si(values)
    return plots.overview(
        v["J"],
        v["omega"],
        v["T_B"],
        v["T_R"],
        v["mu"],
        v["R_o"],
        v["R_i"],
        fixed["R_d"],
        fixed["J_drum"],
        fixed["J_disc"],
        fixed["k_f"],
        ranges=_ranges(),
    )


def overview_figure(fixed: dict):
    """The explorer's kept figure: :class:`brakelab.plots.closed_form.Overview` made
    once; a move puts the new numbers into its artists, so only the curves are drawn
    again (and an axes whose limits move)."""
    from brakelab.plots.kept import KeptFigure

    ov = plots.Overview({k: fixed[k] for k in ("R_d", "J_drum", "J_disc", "k_f")}, _ranges())
    kept = KeptFigure(lambda v: ov.figure(_si(v)), lambda fig, v: ov.update(_si(v)), dpi=80)
    kept.overview = ov
    return kept


def explorer(defaults: dict | None = None) -> w.Widget:
    """The closed-form explorer: sliders on the left, four panels on the right."""
    d = paper_defaults() if defaults is None else defaults
    s = sliders(d)
    msg = w.HTML()
    drawn = overview_figure(d)
    view = FigureView(drawn, grid=(2, 2))  # a move sends only the panels it changed

    def update(_=None):
        vals = {k: v.value for k, v in s.items()}
        try:
            if vals["R_i"] >= vals["R_o"]:
                raise BrakelabError(
                    f"R_i = {vals['R_i']:g} mm must be below R_o = {vals['R_o']:g} mm"
                )
            view.show(vals)  # the relations are evaluated inside the redraw
        except BrakelabError as e:
            msg.value = f"<b>Not possible:</b> {e}"
            return
        note = hidden_timing(0.0, drawn)  # for the browser benchmark, not shown
        if vals["T_R"] >= vals["T_B"]:
            note = "<b>Lowering:</b> T_R ≥ T_B, the brake cannot hold the load (no stop)." + note
        msg.value = note

    for sl in s.values():
        sl.observe(update, names="value")
    update()
    return Panel(
        [
            w.Box(
                [w.VBox([*s.values(), msg]), view.widget],
                layout=w.Layout(flex_flow="row wrap", width="100%"),
            )
        ],
        drawn,
    )
