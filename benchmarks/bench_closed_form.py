"""Benchmarks of paper B's closed-form layer.

    .venv/bin/python -m pytest benchmarks/bench_closed_form.py --benchmark-only

Not part of the test run (``benchmarks/`` is outside ``testpaths``).
"""

import matplotlib
import numpy as np

matplotlib.use("Agg")

from brakelab.numeric import closed_form as cf  # noqa: E402
from brakelab.symbolic import closed_form as S  # noqa: E402
from brakelab.widgets.closed_form import overview_figure, paper_defaults  # noqa: E402


def test_braking_time_scalar(benchmark):
    benchmark(cf.braking_time, 1.245, 73.3, 373.14, 213.2, "lowering")


def test_braking_time_vector_1e5(benchmark):
    J = np.linspace(0.5, 15, 100_000)
    benchmark(cf.braking_time, J, 73.3, 373.14, 213.2, "lowering")


def test_derivations_cold(benchmark, tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", "off")

    def cold():
        for f in (
            S.braking_time,
            S.friction_radius_uniform_pressure,
            S.time_disc_vs_drum,
            S.normal_force_ratio,
        ):
            f.cache_clear()
            f()

    benchmark.pedantic(cold, rounds=3, iterations=1)


def test_widget_update(benchmark):
    """What a slider move costs: the kept figure redrawn and rendered to PNG."""
    d = paper_defaults()
    vals = {**d, "R_o": d["R_o"] * 1e3, "R_i": d["R_i"] * 1e3}
    fig = overview_figure(d)
    fig.png(vals)
    benchmark(fig.png, vals)
