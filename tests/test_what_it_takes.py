"""The one what-it-takes search (brakelab.reproduction.what_it_takes.crossing) on
functions whose root is known."""

import math

import pytest

from brakelab.reproduction.what_it_takes import crossing


def test_a_value_linear_in_ln_x_is_found_by_the_first_step():
    # value = ln x is a straight line in the searched variable ln x: regula falsi's first
    # secant is the root itself (to rounding)
    r = crossing(math.log, math.log(3.0), 0.01, 100.0, n_grid=5, steps=1)
    assert r["needed"] == pytest.approx(3.0, rel=1e-12)
    lo, hi = r["bracket"]
    assert lo <= 3.0 * (1 + 1e-12) and hi >= 3.0 * (1 - 1e-12)


@pytest.mark.parametrize("illinois", [False, True])
def test_a_convex_value_converges_to_its_root(illinois):
    # x**2 = 2 on [0.1, 10]: exponential in ln x, so plain regula falsi keeps one end
    # and converges slowly (linearly); 40 steps are enough for both (Illinois: superlinearly)
    r = crossing(lambda x: x * x, 2.0, 0.1, 10.0, n_grid=5, steps=40, illinois=illinois)
    assert r["needed"] == pytest.approx(math.sqrt(2.0), rel=1e-6)


def test_illinois_beats_plain_regula_falsi_on_a_convex_value():
    plain = crossing(lambda x: x * x, 2.0, 0.1, 10.0, n_grid=5, steps=4)
    ill = crossing(lambda x: x * x, 2.0, 0.1, 10.0, n_grid=5, steps=4, illinois=True)
    err = [abs(r["needed"] - math.sqrt(2.0)) for r in (plain, ill)]
    assert err[1] < err[0] / 10


def test_the_scan_and_a_decreasing_value():
    calls = []

    def value(x):
        calls.append(x)
        return 1.0 / x

    r = crossing(value, 0.25, 1.0, 16.0, n_grid=5, steps=3, illinois=True)
    assert r["needed"] == pytest.approx(4.0, rel=1e-9)  # on a grid point: exact
    assert r["xs"].tolist() == pytest.approx([1.0, 2.0, 4.0, 8.0, 16.0])
    assert r["ys"] == pytest.approx([1.0, 0.5, 0.25, 0.125, 0.0625])
    assert len(calls) == 5 + 3  # the scan, then the steps


def test_no_crossing_in_the_range():
    r = crossing(lambda x: x, 1e3, 1.0, 10.0, n_grid=4, steps=2)
    assert r["needed"] is None and r["bracket"] is None and len(r["ys"]) == 4
