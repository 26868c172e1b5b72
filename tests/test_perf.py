"""The benchmark machinery is correct (no timing is asserted here): the peers solve the
same equations as brakelab, and run.py's tables and targets read the figures right."""

import os
import sys
from pathlib import Path

import numpy as np
import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
sys.path.insert(0, str(BENCH))
_RESULTS_BEFORE = os.environ.get("BRAKELAB_RESULTS")

import growth  # noqa: E402
import peers_car  # noqa: E402
import peers_drum  # noqa: E402
import run  # noqa: E402


def test_importing_the_benchmarks_leaves_the_caches_as_they_were():
    # growth.py switched BRAKELAB_RESULTS off at import: imported here, it turned the
    # results and claim caches off for the whole test session (every claim fixture
    # recomputed on a warm cache); the benchmark scripts switch it off when run
    assert os.environ.get("BRAKELAB_RESULTS") == _RESULTS_BEFORE


def test_car_peers_solve_the_same_equations():
    """Hand-written numpy and PyDy (lambdify) agree with brakelab's generated functions:
    right-hand sides to round-off, trajectories within peers_car.AGREE (see there)."""
    diff = peers_car.check(peers_car.versions(with_cython=False))
    assert set(diff) == {"brakelab", "hand-written numpy", "pydy lambdify", "pydy System.integrate"}
    assert diff["hand-written numpy"] < 1e-9  # same solver, same steps: round-off
    assert all(v < peers_car.AGREE for v in diff.values())


def test_car_peer_check_catches_a_wrong_equation(monkeypatch):
    p = peers_car.params()
    wrong = peers_car.hand_rhs({**p, "C_T": p["C_T"] * 1.01})  # 1 % stiffer links
    vs = {"brakelab": (peers_car.brakelab_rhs(p), 8), "hand-written numpy": (wrong, 8)}
    with pytest.raises(AssertionError, match="differs"):
        peers_car.check(vs)


def test_car_hand_written_braking_agrees_with_both_paths():
    """The hand-written hybrid braking (benchmarks/peers_car.py) stops the car where
    brakelab's compiled and scipy paths do, within peers_car.AGREE_BRAKING (see there)."""
    out = peers_car.check_braking()
    assert set(out) == {"compiled", "scipy"}
    assert all(v < peers_car.AGREE_BRAKING for v in out.values())


def test_car_braking_check_catches_a_wrong_force(monkeypatch):
    real = peers_car.hand_braking
    # a braking force 0.1 % too strong moves the stop by about 1e-3
    monkeypatch.setattr(
        peers_car,
        "hand_braking",
        lambda p, rtol=peers_car.RTOL: real({**p, "F_T": p["F_T"] * 1.001}, rtol),
    )
    with pytest.raises(AssertionError):
        peers_car.check_braking()


def test_drum_hand_written_agrees_with_brakelab():
    d = peers_drum.check(peers_drum.drum_case("table3"))
    assert all(v < peers_drum.AGREE for k, v in d.items() if k != "nfev_hand")


@pytest.mark.slow
def test_mbs_kane_peer_agrees_with_brakelab():
    """The PyDy-like multibody peer (Kane's equations, RK45) gives brakelab's metrics."""
    d = peers_drum.check_mbs()
    assert all(v < peers_drum.MBS_AGREE for k, v in d.items() if k != "nfev_peer")
    assert d["nfev_peer"] > 1000  # it integrated the braking, not a stub


def test_peer_table_and_targets():
    res = {
        "bench_peers::test_x[brakelab]": {"median": 2e-3, "group": "peers: x"},
        "bench_peers::test_x[hand]": {"median": 5e-3, "group": "peers: x"},
        "bench_widgets::test_move[drum]": {"median": 0.2, "group": None},
        "bench_widgets::test_move[disc]": {"median": 0.05, "group": None},
        "bench_peers::test_drum_solve_brakelab": {"median": 0.01, "group": "peers: d"},
        "bench_peers::test_drum_solve_hand_rk45": {"median": 0.2, "group": "peers: d"},
        "bench_startup::test_startup_brakelab": {"median": 1.0, "group": "peers: s"},
        "bench_startup::test_startup_imports": {"median": 0.5, "group": "peers: s"},
    }
    text = "\n".join(run.peer_table(res))
    assert "2.50 x brakelab" in text and "1.00 x brakelab" in text
    t = run.target_lines(res)
    assert any(x.strip().startswith("MISSED") and "[drum]" in x for x in t)  # 200 > 100 ms
    assert any(x.strip().startswith("met") and "[disc]" in x for x in t)  # 50 <= 100 ms
    assert any(x.strip().startswith("met") and "10x" in x for x in t)  # 20x
    assert any(x.strip().startswith("MISSED") and "1.5x" in x for x in t)  # 2.0x
    rows = "\n".join(run.target_table(res))
    assert "**missed**" in rows and "| met |" in rows


def test_browser_figures_read_back(tmp_path):
    import json

    f = tmp_path / "b.json"
    f.write_text(
        json.dumps(
            {
                "panels": {
                    "A.ipynb::widget0": {
                        "latency": 0.08,
                        "split": {"solve": 0.02, "draw": 0.01},
                        "stages": {
                            "to_kernel": 0.003,
                            "kernel": 0.047,
                            "from_kernel": 0.004,
                            "widget": 0.002,
                            "decode": 0.024,
                        },
                    }
                }
            }
        )
    )
    res = run.browser_figures(f)
    assert res["browser::A.ipynb::widget0"]["median"] == 0.08
    row = [r for r in run.panel_table(res) if r.startswith("| A.ipynb::widget0")][0]
    cells = [c.strip() for c in row.strip("|").split("|")]
    # latency, solve, redraw (not reported: -), draw, encode (-), then the five stages
    assert cells[1:] == [
        "80.000 ms",
        "20.000 ms",
        "-",
        "10.000 ms",
        "-",
        "3.000 ms",
        "47.000 ms",
        "4.000 ms",
        "2.000 ms",
        "24.000 ms",
    ]


def test_growth_exponent():
    x = np.array([1.0, 2, 4, 8])
    assert growth._slope(x, 3 * x**0.5) == pytest.approx(0.5, rel=1e-12)
