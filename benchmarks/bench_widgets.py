"""One slider move of every panel, split as the panel reports it: solve (the model),
draw (new data into the kept figure and Agg; the curves blitted onto the kept background
while the axes hold still), encode (PNG for the ``ipywidgets.Image``, or the tiles the
move changed for a tiled panel), and the whole move.

    .venv/bin/python benchmarks/run.py -k bench_widgets

Each round alternates between two neighbouring slider positions (one slider step
apart), so every round solves and draws something new. The transfer to the browser
and its paint are measured by tests/browser/test_browser_lab.py (benchmarks/run.py
shows both).
"""

import itertools

import pytest
from _common import TILED, panels

PANELS = panels()


def _sender(name, kept):
    """What the panel sends after a draw: the whole frame's PNG, or the changed tiles'."""
    if name not in TILED:
        return kept.encode
    boxes = kept.tile_boxes(*TILED[name])
    return lambda: list(kept.encode_tiles(boxes))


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
    """The encoding after one move's draw (the draw, in the untimed setup, alternates
    between the two positions, so a tiled panel has its changed tiles to encode)."""
    name, _, kept, args = panel
    benchmark.group = f"panel {name}"
    send, k = _sender(name, kept), itertools.count()
    out = benchmark.pedantic(
        send, setup=lambda: kept.draw(*args[next(k) % 2]), rounds=30, warmup_rounds=2
    )
    assert out and (
        out.startswith(b"\x89PNG")
        if isinstance(out, bytes)
        else all(png.startswith(b"\x89PNG") for _, png in out)
    )


def test_move(benchmark, panel):
    """What the panel's observer does for one move: solve, draw, encode (the tiles it
    changed, for a tiled panel)."""
    name, solve, kept, _ = panel
    benchmark.group = f"panel {name}"
    send, k = _sender(name, kept), itertools.count()

    def move():
        kept.draw(*solve(next(k) % 2))
        return send()

    benchmark(move)
