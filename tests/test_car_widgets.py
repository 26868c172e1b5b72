"""Paper A's slider panel: builds, answers a move quickly, and says why it cannot."""

import time

import pytest

from brakelab.widgets import car as W


def test_update_answers_well_under_a_second():
    base, _ = W.update({})  # generated functions built once
    t0 = time.perf_counter()
    std, dif = W.update({"C_T": 30000.0, "v0": 15.0, "P_0": 0.15e6})
    dt = time.perf_counter() - t0
    # ~0.07 s measured (benchmarks/bench_car.py); 1 s leaves room for 2 shared cores
    assert dt < 1.0
    # the slider took effect: a stiffer link (C_T above the stored value) shortens the period
    assert std.metrics["period"] < base.metrics["period"] and dif.metrics["braking_time"] > 0


def test_update_matches_the_report_settings():
    # the widget's steady reading at rtol 1e-5 gives the report's numbers to 0.5 %
    from brakelab.numeric import car as C

    _, dif = W.update({})
    ref = C.simulate(dict(C.parameters(C.DIFFERENTIAL_KEYS))).metrics
    for k in ("braking_time", "braking_distance", "decay_time"):
        assert dif.metrics[k] == pytest.approx(ref[k], rel=5e-3)


def test_explorer_builds():
    box = W.explorer()
    assert box.children


def test_summary_fixed_format():
    std, dif = W.update({})
    s = W.summary(std, dif)
    assert "standard:" in s and "differential:" in s
    assert f"{dif.metrics['braking_time']:.2f} s" in s
