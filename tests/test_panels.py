"""The drum and disc panels take their case from the data, and show what they report."""

from __future__ import annotations

import pytest

from brakelab.data import load
from brakelab.errors import DataFileError, ParameterError
from brakelab.numeric import drum_brake
from brakelab.numeric import panels as P


@pytest.mark.parametrize("model", [P.TWO_LEVER, P.MULTIBODY, P.DISC], ids=lambda m: m.label)
def test_sliders_start_at_the_panel_case_of_the_data_file(model):
    table = load(model.data)["panel"]
    case = model.module.case(table["case"])
    s = P.sliders(model)
    assert set(s) == set(table) - {"case"}
    for name, sl in s.items():
        # the start in the slider's unit is the case's SI value converted back
        assert sl.si(sl.start) == pytest.approx(case[name], rel=1e-12, abs=1e-15), name
        k = (sl.start - sl.lo) / sl.step
        assert abs(k - round(k)) < 1e-6, f"{name}: start off the slider's grid"


def test_drum_panel_starts_at_the_papers_values():
    """Fig. 12 case 3 of data/tkt300.toml: J 1.245 kg*m**2 and T_R 213.2 N*m, not the
    values a coarse step would snap them to (1.2, 210)."""
    case = drum_brake.case(load("tkt300.toml")["panel"]["case"])
    s = P.sliders(P.TWO_LEVER)
    assert (s["J"].start, s["T_R"].start) == (case["J"], case["T_R"])
    assert s["gap"].start == pytest.approx(1e3 * case["gap"])
    assert "[mm]" in s["gap"].description and "[kg·m²]" in s["J"].description


def test_a_start_off_the_grid_is_a_clear_data_error(monkeypatch):
    table = {**load("tkt300.toml")["panel"]}
    table["J"] = {**table["J"], "step": 0.1}  # 1.245 is not 0.5 + k 0.1
    monkeypatch.setattr(P, "_panel_table", lambda data: table)
    P.sliders.cache_clear()
    try:
        with pytest.raises(DataFileError, match=r"\[panel\] J: the start 1.245"):
            P.sliders(P.TWO_LEVER)
    finally:
        P.sliders.cache_clear()


def test_the_model_is_an_object_and_a_label_names_it():
    assert P.drum_model("multibody") is P.MULTIBODY
    assert P.drum_model(P.TWO_LEVER) is P.TWO_LEVER
    with pytest.raises(ParameterError, match="model"):
        P.drum_model("3-d")


def test_widget_update_and_the_scenario_are_one_run():
    """The widget's update with the slider values in their units (mm) is the model
    floor's scenario with SI inputs: the same run to the last bit."""
    from brakelab.widgets.brakes import drum_update

    a = drum_update(gap_mm=0.6, mu=0.4)
    b = P.drum_run(P.TWO_LEVER, gap=0.6e-3, mu=0.4)
    assert a.metrics["Kd"] == b.metrics["Kd"]
    assert a.params["gap"] == b.params["gap"] == pytest.approx(0.6e-3, rel=1e-15)


def test_drum_panel_axes_hold_the_peak_they_report():
    """After a move to a large gap on the multibody model (K_d about 3), every curve's
    peak lies inside its axes (it was drawn off the chart before)."""
    from brakelab.widgets.brakes import drum_figure, drum_update

    kept = drum_figure()
    kept.png(drum_update())
    r = drum_update(gap_mm=1.0, model="multibody")
    kept.png(r)
    force, torque = kept.fig.axes
    assert r.F_f.max() <= force.get_ylim()[1]
    assert r.T_B.max() <= torque.get_ylim()[1]
    assert r.metrics["Kd_max"] > 2  # the case is the one the issue saw off the chart


# --- every slider's label is whole -------------------------------------------------------
#: the widgets' font size in JupyterLab [px] (--jp-widgets-font-size); a label's width in
#: em is of that size
FONT_PX = 13
#: FreeType's advance widths and the browser's text shaping differ by a per cent or two;
#: 5 % more than measured must still fit
SLACK = 1.05


def _text_px(text: str) -> float:
    """The width [px] of ``text`` at :data:`FONT_PX` in DejaVu Sans (matplotlib's own copy:
    the sans-serif the tests' headless Chromium falls back to, and one of the widest)."""
    from pathlib import Path

    import matplotlib
    from matplotlib.ft2font import FT2Font

    font = FT2Font(str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"))
    font.set_size(FONT_PX, 72)  # 72 dpi: the size is in pixels
    font.set_text(text, 0.0)
    return font.get_width_height()[0] / 64


def _css_px(width: str) -> float:
    """``"17.5em"`` or ``"150px"`` in px."""
    if width.endswith("em"):
        return float(width[:-2]) * FONT_PX
    assert width.endswith("px"), width
    return float(width[:-2])


def _panel_sliders(name):
    import ipywidgets as W

    from brakelab.numeric import car
    from brakelab.widgets import brakes, closed_form
    from brakelab.widgets import car as WC

    if name in ("drum", "disc"):
        model = P.TWO_LEVER if name == "drum" else P.DISC
        return [brakes._slider(s, W) for s in P.sliders(model).values()]
    if name == "car":
        return list(WC.make_sliders(car.parameters()).values())
    return list(closed_form.sliders(closed_form.paper_defaults()).values())


def test_the_label_rule_catches_the_cut_label():
    """The disc panel's load-torque label at the old 15 em was cut ("load torque T_R (+
    lifting) [N·m]" is 16 em): the rule below would have failed on it."""
    assert SLACK * _text_px(P.sliders(P.DISC)["T_R"].description) > _css_px("15em")


@pytest.mark.parametrize("name", ["drum", "disc", "car", "closed_form"])
def test_every_slider_label_is_whole(name):
    """Each slider's label (its description, with the unit) fits the width the panel gives
    it, so none is cut with an ellipsis (the browser test measures the same in the page)."""
    sliders = _panel_sliders(name)
    assert sliders
    for s in sliders:
        need, have = SLACK * _text_px(s.description), _css_px(s.style.description_width)
        assert need <= have, (
            f"{name}: label {s.description!r} needs {need:.0f} px, "
            f"has {have:.0f} px ({s.style.description_width})"
        )
