"""One slider move of every panel, split as the panel reports it: solve (the model),
draw (new data into the kept figure and Agg; the curves blitted onto the kept background
while the axes hold still), encode (PNG for the ``ipywidgets.Image``), and the whole move.

    .venv/bin/python benchmarks/run.py -k bench_widgets

Each round alternates between two neighbouring slider positions (one slider step
apart), so every round solves and draws something new. The transfer to the browser
and its paint are measured by tests/browser/test_browser_lab.py (benchmarks/run.py
shows both).
"""

import itertools

import pytest
from _common import panels

PANELS = panels()


@pytest.fixture(scope="module", params=list(PANELS))
def panel(request):
    solve, make = PANELS[request.param]
    kept = make()
    args = [solve(0), solve(1)]
    kept.png(*args[0])
    kept.png(*args[1])
    return request.param, solve, kept, args


def test_solve(benchmark, panel):
    name, solve, _, _ = panel
    benchmark.group = f"panel {name}"
    k = itertools.count()
    benchmark(lambda: solve(next(k) % 2))


def test_draw(benchmark, panel):
    name, _, kept, args = panel
    benchmark.group = f"panel {name}"
    k = itertools.count()
    benchmark(lambda: kept.draw(*args[next(k) % 2]))


def test_encode(benchmark, panel):
    name, _, kept, _ = panel
    benchmark.group = f"panel {name}"
    assert benchmark(kept.encode).startswith(b"\x89PNG")


def test_move(benchmark, panel):
    """What the panel's observer does for one move: solve, draw, encode."""
    name, solve, kept, _ = panel
    benchmark.group = f"panel {name}"
    k = itertools.count()
    benchmark(lambda: kept.png(*solve(next(k) % 2)))
