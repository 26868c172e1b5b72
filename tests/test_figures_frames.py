"""'Move the curves' (brakelab.frames): axes that fit each frame, legends that name what
moves, and a word where curves coincide."""

from types import SimpleNamespace

import numpy as np
import pytest

from brakelab.plots.brake_common import torque_and_kd


def _run(scale=1.0):
    t = np.linspace(0, 1, 50)
    return SimpleNamespace(t=t, T_B=scale * np.minimum(10 * t, 1.0) * 400)


def _frame(curves, ref):
    return torque_and_kd(
        _run(),
        ref,
        [0.3, 0.6, 0.9],
        curves,
        0.3,
        1.1,
        label="this frame",
        ref_label="start",
        title="t",
        kd_title="k",
        kd_label="K_d",
        t_max=1.0,
        T_top=400,
        kd_top=2.0,
        same_note="why",
    )


def _texts(ax):
    return [t.get_text() for t in ax.texts]


def test_coinciding_curves_are_said_to_coincide():
    fig = _frame({"a": [1.10, 1.30, 1.60], "b": [1.105, 1.30, 1.601]}, _run(0.9))
    assert any("lie on each other" in s and "why" in s for s in _texts(fig.axes[1]))


def test_distinct_curves_get_no_such_note():
    fig = _frame({"a": [1.10, 1.30, 1.60], "b": [1.10, 1.40, 1.60]}, _run(0.9))
    assert not any("lie on each other" in s for s in _texts(fig.axes[1]))


def test_reference_left_out_at_the_start_frame():
    with_ref = _frame({"a": [1.1, 1.3, 1.6]}, _run(0.9))
    without = _frame({"a": [1.1, 1.3, 1.6]}, None)
    assert len(with_ref.axes[0].lines) == 2 and len(without.axes[0].lines) == 1
    assert [t.get_text() for t in without.axes[0].get_legend().get_texts()] == ["this frame"]


def test_paper_a_axes_fit_each_speed():
    from brakelab import frames

    slow, fast = frames._a_car(36), frames._a_car(120)
    # speed axis: 10 % above the initial speed of this frame (36 km/h = 10 m/s)
    assert slow.axes[0].get_ylim()[1] == pytest.approx(36 / 3.6 * 1.1)
    # time axis ends with this frame's slower stop, so the slow frame's is shorter
    assert slow.axes[0].get_xlim()[1] < 0.8 * fast.axes[0].get_xlim()[1]
    assert "36 km/h" in slow._suptitle.get_text()
