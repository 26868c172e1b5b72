"""Benchmarks of paper A's three-mass brake model.

    .venv/bin/python -m pytest benchmarks/bench_car.py --benchmark-only

Not part of the test run (``benchmarks/`` is outside ``testpaths``). Timed:
one full simulation of each model at the GAZ-3110 parameters (until the car stops,
rtol 1e-8 as the CLI and the report use), one slider update of the widget (both
brakes, the widget's settings; figure drawing timed separately), and the generated
right-hand side against a hand-written numpy one (same inputs, same result).

Peers, in the same run (``run.py`` prints each as a ratio to its group's brakelab
entry): the braking of the standard brake to the stop (the hybrid run with its
stick/slip switches, rtol 1e-8) by brakelab's compiled path, by its scipy path, and by
a hand-written numpy Eq. (4) with the same events under ``solve_ivp``
(``peers_car.hand_braking``, checked first against both); and the panel's solve (both
brakes at the panel's settings) by the compiled and the scipy paths.
"""

import sys
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from brakelab.numeric import car as C  # noqa: E402
from brakelab.plots import car as plots  # noqa: E402
from brakelab.widgets import car as W  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import peers_car as PC  # noqa: E402

P_STD = dict(C.parameters(C.STANDARD_KEYS))
P_DIF = dict(C.parameters(C.DIFFERENTIAL_KEYS))


def test_simulate_standard(benchmark):
    r = benchmark(C.simulate, P_STD)
    assert r.metrics["braking_time"] is not None


def test_simulate_differential_compressible(benchmark):
    r = benchmark(C.simulate, P_DIF)
    assert r.metrics["braking_time"] is not None


def test_simulate_differential_steady(benchmark):
    r = benchmark(C.simulate, {**P_DIF, "reading": "steady"})
    assert r.metrics["braking_time"] is not None


def test_widget_update(benchmark):
    W.update({})
    std, dif = benchmark(W.update, {"C_T": 25000.0, "v0": 12.0})
    assert dif.metrics["braking_time"] is not None


def test_widget_figure(benchmark):
    std, dif = W.update({})

    def draw():
        fig = plots.compare(std, dif)
        fig.canvas.draw()
        plt.close(fig)

    benchmark(draw)


def _hand_rhs(y, p):
    m1, m2, m3, CT, kB, FCT, FT = (p[k] for k in ("m1", "m2", "m3", "C_T", "k_B", "F_CT", "F_T"))
    X1, X2, X3, v1, v2, v3 = y[:6]
    FB = kB * v1 * v1
    return np.array(
        [
            v1,
            v2,
            v3,
            (-CT * (X1 - X2) - CT * (X1 - X3) - FB) / m1,
            (CT * (X1 - X2) - FT - FCT) / m2,
            (CT * (X1 - X3) - FT - FCT) / m3,
            FB * v1 + FCT * (v2 + v3),
            FT * (v2 + v3),
        ]
    )


Y = np.array([0.3, 0.25, 0.27, 9.0, 8.0, 8.5, 1.0, 2.0])


def test_rhs_generated(benchmark):
    g = C.generated("standard")
    pv = [P_STD[k] for k in g["params"]]
    f = g["rhs"]
    out = benchmark(lambda: np.array(f(*Y, 1.0, 1.0, 0.0, 0.0, *pv), dtype=float))
    np.testing.assert_allclose(out, _hand_rhs(Y, P_STD), rtol=1e-13)


def test_rhs_hand_written(benchmark):
    benchmark(_hand_rhs, Y, P_STD)


# --- peers: the braking to the stop, and the panel's solve ------------------------------------
BRAKING = "peers: paper A braking to the stop (standard, rtol 1e-8)"
PANEL = "peers: paper A panel solve (both brakes)"


@pytest.fixture(scope="module")
def braking_checked():
    """The hand-written braking agrees with both brakelab paths (and the kernel is warm)."""
    return PC.check_braking()


@pytest.mark.parametrize(
    "name", ["brakelab", "brakelab scipy path", "hand-written numpy + solve_ivp"]
)
def test_braking(benchmark, braking_checked, name):
    benchmark.group = BRAKING
    p = PC.params()
    if name == "hand-written numpy + solve_ivp":
        benchmark(PC.hand_braking, p)
        return
    method = "compiled" if name == "brakelab" else "scipy"
    r = benchmark(C.simulate.uncached, p, rtol=PC.RTOL, method=method, extrema=False, decay=False)
    assert r.info["method"] == ("compiled" if method == "compiled" else "RK45")


def _panel_solve(method):
    """What :func:`brakelab.widgets.car.update` solves, by one path."""
    p = dict(C.parameters())
    p["reading"] = "steady"
    C.simulate.uncached(
        {k: p[k] for k in C.STANDARD_KEYS},
        rtol=1e-5,
        extrema=True,
        decay=False,
        samples=800,
        method=method,
    )
    C.simulate.uncached(
        {k: p[k] for k in C.DIFFERENTIAL_KEYS},
        rtol=1e-5,
        extrema=False,
        decay=True,
        samples=800,
        method=method,
    )


@pytest.mark.parametrize("name", ["brakelab", "brakelab scipy path"])
def test_panel_solve(benchmark, braking_checked, name):
    benchmark.group = PANEL
    benchmark(_panel_solve, "compiled" if name == "brakelab" else "scipy")
