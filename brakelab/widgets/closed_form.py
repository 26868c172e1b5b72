"""Sliders on paper B's closed-form relations: J, omega, mu, T_B, T_R, R_o, R_i.

``explorer()`` returns an ipywidgets box; moving a slider redraws the four panels of
:func:`brakelab.plots.closed_form.overview`. A value the relations cannot take (no
stop while lowering, R_i >= R_o) is shown as one line instead of a figure.
"""

from __future__ import annotations

import ipywidgets as w

from brakelab.errors import BrakelabError
from brakelab.plots import closed_form as plots
from brakelab.widgets.panel import Panel, timing_note


def paper_defaults() -> dict:
    """Slider start values: Table 3 inputs, the 45K radii of Table 5, Table 1 inertias."""
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.report.claims.paper_B_closed_form import table1

    t3, t5, t1 = input_set("table3"), input_set("table5"), table1()
    return dict(J=t3["J"], omega=t3["omega"], T_B=t3["T_B"], T_R=t3["T_R"], mu=t3["mu"],
                R_o=t5["R_o"], R_i=t5["R_i"], R_d=t3["R_d"], k_f=t5["k_f"],
                J_drum=t1["TKT-300"]["inertia"], J_disc=t1["45K"]["inertia"])


def sliders(d: dict) -> dict:
    """The sliders, in the units a student reads (mm for radii)."""
    f = dict(continuous_update=False, style={"description_width": "9em"},
             layout=w.Layout(width="28em"))
    return {
        "J": w.FloatSlider(d["J"], min=0.3, max=15.0, step=0.005,
                           description="J [kg·m²]", **f),
        "omega": w.FloatSlider(d["omega"], min=10, max=160, step=0.1,
                               description="ω [1/s]", **f),
        "T_B": w.FloatSlider(d["T_B"], min=100, max=1000, step=1,
                             description="T_B [N·m]", **f),
        "T_R": w.FloatSlider(d["T_R"], min=0, max=800, step=0.1,
                             description="T_R [N·m]", **f),
        "mu": w.FloatSlider(d["mu"], min=0.25, max=0.6, step=0.01,
                            description="μ [-]", **f),
        "R_o": w.FloatSlider(d["R_o"] * 1e3, min=80, max=200, step=1,
                             description="R_o [mm]", **f),
        "R_i": w.FloatSlider(d["R_i"] * 1e3, min=40, max=190, step=1,
                             description="R_i [mm]", **f),
    }


def render(values: dict, fixed: dict, axs=None):
    """The overview figure for slider ``values`` (radii in mm) and ``fixed`` values."""
    return plots.overview(values["J"], values["omega"], values["T_B"], values["T_R"],
                          values["mu"], values["R_o"] * 1e-3, values["R_i"] * 1e-3,
                          fixed["R_d"], fixed["J_drum"], fixed["J_disc"], fixed["k_f"],
                          axs=axs)


def overview_figure(fixed: dict):
    """The explorer's kept figure: :func:`render` made once; a move re-plots into a
    scratch copy that is never drawn and moves its data over
    (:func:`brakelab.plots.kept.transplant`), so only the curves are drawn again."""
    from brakelab.plots.kept import KeptFigure, grid_axes, transplant

    scratch = {}

    def redraw(fig, v):
        if "fig" not in scratch:
            import matplotlib.pyplot as plt

            scratch["fig"] = render(v, fixed)
            plt.close(scratch["fig"])
        s = scratch["fig"]
        render(v, fixed, axs=grid_axes(s, 2, 2))
        if not transplant(s, fig):          # another set of artists: draw it in place
            render(v, fixed, axs=grid_axes(fig, 2, 2))

    return KeptFigure(lambda v: render(v, fixed), redraw, dpi=80)


def explorer(defaults: dict | None = None) -> w.Widget:
    """The closed-form explorer: sliders on the left, four panels on the right."""
    d = paper_defaults() if defaults is None else defaults
    s = sliders(d)
    img = w.Image(format="png")
    msg = w.HTML()
    drawn = overview_figure(d)

    def update(_=None):
        vals = {k: v.value for k, v in s.items()}
        try:
            if vals["R_i"] >= vals["R_o"]:
                raise BrakelabError(f"R_i = {vals['R_i']:g} mm must be below R_o = "
                                    f"{vals['R_o']:g} mm")
            img.value = drawn.png(vals)   # the relations are evaluated inside the redraw
        except BrakelabError as e:
            msg.value = f"<b>Not possible:</b> {e}"
            return
        note = f"<small>{timing_note(0.0, drawn)}</small>"
        if vals["T_R"] >= vals["T_B"]:
            note = ("<b>Lowering:</b> T_R ≥ T_B, the brake cannot hold the load "
                    "(no stop).<br>" + note)
        msg.value = note

    for sl in s.values():
        sl.observe(update, names="value")
    update()
    return Panel([w.HBox([w.VBox([*s.values(), msg]), img])], drawn)
