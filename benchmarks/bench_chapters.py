"""Run All of every chapter (``notebooks/*.ipynb``) in a fresh kernel, as JupyterLab's
"Run All" does, headless (nbclient): cold (each chapter on an empty cache folder of its
own) and warm (the cache that chapter's cold run filled: generated code, compiled
solvers, heavy results).

    .venv/bin/python benchmarks/run.py -k bench_chapters      # ~5-10 min on 2 cores

The notebooks are read from the repository and executed in a temporary folder; nothing
is written back. The target (issue 14): Run All <= 10 s per chapter, warm. Its peer in
the same run, *floor*: Run All of a notebook of one cell that imports what the chapters
import (a fresh kernel, numpy, scipy, sympy, matplotlib, pint, the claim modules) and
does nothing else: what a warm chapter cannot go below.
"""

import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


def _run_all(nb_path, cache, cwd):
    old = os.environ.get("BRAKELAB_CACHE"), os.environ.get("BRAKELAB_RESULTS")
    os.environ["BRAKELAB_CACHE"] = str(cache)  # the kernel inherits the environment
    os.environ.pop("BRAKELAB_RESULTS", None)
    try:
        nb = nbformat.read(nb_path, as_version=4)
        NotebookClient(
            nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(cwd)}}
        ).execute()
    finally:
        for k, v in zip(("BRAKELAB_CACHE", "BRAKELAB_RESULTS"), old, strict=True):
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    return nb


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("cache")


#: {notebook stem: the cache folder its cold Run All filled} (test_run_all_cold)
_COLD: dict = {}


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_run_all_cold(benchmark, nb, tmp_path_factory, tmp_path):
    """The first Run All of the chapter on an empty cache of its own (a new user opening
    this chapter first); its peer is the warm Run All below (issue 23: within 2x)."""
    benchmark.group = "chapters: Run All (cold)"
    d = tmp_path_factory.mktemp(f"cold_{nb.stem}")
    _COLD[nb.stem] = d
    benchmark.pedantic(_run_all, (nb, d, tmp_path), rounds=1, iterations=1)


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_run_all_cold_then_warm(benchmark, nb, cache, tmp_path):
    """The benchmark's figure is the warm Run All, in the cache that chapter's cold Run
    All filled (``test_run_all_cold``; run alone, a cold Run All here first, its time in
    ``extra_info``)."""
    import time

    benchmark.group = "chapters: Run All (warm)"
    d = _COLD.get(nb.stem)
    if d is None:
        d = cache
        t0 = time.perf_counter()
        _run_all(nb, d, tmp_path)
        benchmark.extra_info["cold_s"] = time.perf_counter() - t0
    benchmark.pedantic(_run_all, (nb, d, tmp_path), rounds=1, iterations=1)


_FLOOR_CELL = (
    "import brakelab.numeric.drum_brake, brakelab.numeric.disc_brake, "
    "brakelab.numeric.car, brakelab.plots.drum_brake, brakelab.plots.show\n"
    "from brakelab.report.registry import registered\nregistered()"
)


def test_run_all_floor(benchmark, cache, tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(_FLOOR_CELL)]
    path = tmp_path / "floor.ipynb"
    nbformat.write(nb, path)
    _run_all(path, cache, tmp_path)
    benchmark.pedantic(_run_all, (path, cache, tmp_path), rounds=2, iterations=1)
