"""The slider panels' kept figures draw what a fresh figure draws, hold the right numbers,
and change when a slider moves (their speed is measured in benchmarks/, not here)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

from brakelab.numeric import closed_form as cf  # noqa: E402
from brakelab.plots.kept import KeptFigure, png_bytes  # noqa: E402
from brakelab.widgets import closed_form as WF  # noqa: E402


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def _two_axes(state):
    """A 1 x 2 figure: each axes one curve with a legend, its limits given by ``state``
    (a fixed layout, no axis labels: a figure made afresh is laid out as the kept one)."""
    fig, axs = plt.subplots(1, 2, figsize=(6, 3))
    for ax, (k, lim) in zip(axs, state, strict=True):
        x = np.linspace(0, 1, 50)
        ax.plot(x, k * np.sin(6 * x), label=f"curve {ax.get_subplotspec().colspan.start}")
        ax.set_ylim(-lim, lim)
        ax.set_title("a title")
        ax.legend(loc="upper right")
    return fig


def _redraw(fig, state):
    for ax, (k, lim) in zip(fig.axes, state, strict=True):
        x = np.linspace(0, 1, 50)
        ax.lines[0].set_data(x, k * np.sin(6 * x))
        if ax.get_ylim() != (-lim, lim):
            ax.set_ylim(-lim, lim)


@pytest.mark.parametrize(
    "moves, mode",
    [
        ([((1.0, 2.0), (0.5, 2.0)), ((0.8, 2.0), (0.4, 2.0))], "blit"),  # curves only
        ([((1.0, 2.0), (0.5, 2.0)), ((1.0, 2.0), (3.0, 5.0))], "axes"),  # one axes rescales
        ([((1.0, 2.0), (0.5, 2.0)), ((3.0, 4.0), (3.0, 5.0))], "full"),  # both rescale
    ],
)
def test_kept_frame_is_the_fresh_figure(moves, mode):
    # whatever a move redraws (curves only, one axes, all), the frame is pixel for pixel
    # the one a figure made afresh at that state shows: nothing of the old frame stays
    kept = KeptFigure(_two_axes, _redraw, dpi=60)
    for state in moves:
        png = kept.png(state)
    assert kept.mode == mode
    fresh = KeptFigure(_two_axes, _redraw, dpi=60).png(moves[-1])
    assert np.array_equal(_pixels(png), _pixels(fresh))


def test_png_bytes_round_trip_of_a_figure():
    fig = _two_axes([(1.0, 2.0), (0.5, 1.0)])
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[..., :3]
    assert np.array_equal(_pixels(png_bytes(rgb)), rgb)
    plt.close(fig)


@pytest.fixture(scope="module")
def closed_form_panel():
    d = WF.paper_defaults()
    start = {k: s.value for k, s in WF.sliders(d).items()}
    kept = WF.overview_figure(d)
    kept.png(start)
    return d, start, kept


def test_closed_form_panel_holds_the_relations(closed_form_panel):
    # after a move the artists carry Eqs. (3), (4), (5), (7), (12), (13) at the new values
    d, start, kept = closed_form_panel
    v = {**start, "J": 2.5, "T_B": 500.0, "T_R": 150.0, "mu": 0.4, "R_o": 170.0, "R_i": 120.0}
    before = kept.last
    kept.png(v)
    assert kept.last != before
    a = kept.overview.a
    J, om, T_B, T_R = v["J"], v["omega"], v["T_B"], v["T_R"]
    tr, up = a["up"].get_data()
    np.testing.assert_allclose(up, J * om / (T_B + np.asarray(tr)), rtol=1e-12)
    tr, down = a["down"].get_data()
    ok = np.asarray(tr) < T_B
    np.testing.assert_allclose(
        np.asarray(down)[ok], J * om / (T_B - np.asarray(tr)[ok]), rtol=1e-12
    )
    assert np.isnan(np.asarray(down)[~ok]).all()  # no stop while lowering past T_B
    assert a["p_up"].get_data()[1][0] == pytest.approx(J * om / (T_B + T_R), rel=1e-12)
    assert a["p_down"].get_data()[1][0] == pytest.approx(J * om / (T_B - T_R), rel=1e-12)
    assert a["nostop"].get_x() == T_B
    ratio = a["p_ratio"].get_data()[1][0]
    assert ratio == pytest.approx(1 - (d["J_drum"] - d["J_disc"]) / J, rel=1e-12)
    R_o, R_i = v["R_o"] * 1e-3, v["R_i"] * 1e-3
    r_wear = (R_o + R_i) / 2 * d["k_f"]  # Eq. (7), uniform wear
    x, y = a["p_laws"][0].get_data()
    assert x[0] == pytest.approx(1e3 * r_wear, rel=1e-12)
    assert y[0] == pytest.approx(d["R_d"] / r_wear, rel=1e-12)  # Eq. (13)
    m, n1 = a["n1"].get_data()
    np.testing.assert_allclose(n1, 1e-3 * T_B / (np.asarray(m) * 2 * d["R_d"]), rtol=1e-12)
    _, n2 = a["n2"].get_data()
    np.testing.assert_allclose(n2, 1e-3 * T_B / (2 * np.asarray(m) * r_wear), rtol=1e-12)
    assert list(a["mu"].get_xdata()) == [0.4, 0.4]
    # the force axis holds all of both curves
    lo, hi = a["forces"].get_ylim()
    assert lo <= 0 and hi >= max(np.max(n1), np.max(n2))


def test_closed_form_panel_no_lowering_point_past_T_B(closed_form_panel):
    _, start, kept = closed_form_panel
    kept.png({**start, "T_R": 600.0, "T_B": 400.0})
    a = kept.overview.a
    assert len(a["p_down"].get_data()[0]) == 0 and len(a["p_up"].get_data()[0]) == 1
    assert a["p_up"].get_data()[1][0] == pytest.approx(
        cf.braking_time(start["J"], start["omega"], 400.0, 600.0, "lifting"), rel=1e-12
    )


def test_closed_form_axes_span_the_sliders():
    # Eq. (3)'s axes hold every braking time the sliders can give, Eq. (12)'s every J
    ov = WF.overview_figure(WF.paper_defaults()).overview
    (x0, x1), (t0, t1) = ov.time_limits()
    r = WF.RANGES
    assert (x0, x1) == r["T_R"][:2]
    assert t0 <= r["J"][0] * r["omega"][0] / (r["T_B"][1] + r["T_R"][1])
    assert t1 >= r["J"][1] * r["omega"][1] / r["T_B"][0]


def test_explorer_sends_the_panels_a_move_changed():
    import base64

    box = WF.explorer()
    grid = box.children[0].children[1]
    *sliders, msg = box.children[0].children[0].children
    tiles = list(grid.children)
    assert len(tiles) == 4
    first = [bytes(t.value) for t in tiles]
    sliders[0].value = sliders[0].value + 1.0  # J: Eqs. (3) and (12) move
    now = [bytes(t.value) for t in tiles]
    assert [a != b for a, b in zip(first, now, strict=True)] == [True, True, False, False]
    # the tiles side by side are the frame a viewer without a kernel shows
    whole = _pixels(base64.b64decode(box._repr_mimebundle_()["image/png"]))
    rows = [
        np.concatenate([_pixels(now[2 * r]), _pixels(now[2 * r + 1])], axis=1) for r in range(2)
    ]
    assert np.array_equal(np.concatenate(rows, axis=0), whole)
    sliders[-1].value = sliders[-2].value + 5  # R_i above R_o: one line, no figure
    assert "Not possible" in msg.value


def test_tiles_cover_the_figure_once():
    kept = KeptFigure(lambda: plt.subplots(2, 3, figsize=(6, 4))[0], lambda fig: None, dpi=50)
    kept.draw()
    h, w = kept.fig.canvas.get_width_height()[::-1]
    seen = np.zeros((h, w), int)
    for box in kept.tile_boxes(2, 3):
        seen[box] += 1
    assert (seen == 1).all()


@pytest.mark.parametrize("which", ["drum", "disc"])
def test_brake_panels_move(which):
    from brakelab.widgets import brakes as WB

    box = getattr(WB, f"{which}_widget")()
    img = next(c for c in box.children if c.__class__.__name__ == "Image")
    gap = box.children[0].children[0].children[0]
    first = img.value
    gap.value = gap.value + 2 * gap.step
    assert bytes(img.value) != bytes(first) and bytes(img.value).startswith(b"\x89PNG")
