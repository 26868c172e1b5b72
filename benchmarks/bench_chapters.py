"""Run All of every chapter (``notebooks/*.ipynb``) in a fresh kernel, as JupyterLab's
"Run All" does, headless (nbclient): cold (empty cache folder) and warm (the cache the
cold run filled: generated code, compiled solvers, heavy results).

    .venv/bin/python benchmarks/run.py -k bench_chapters      # ~5-10 min on 2 cores

The notebooks are read from the repository and executed in a temporary folder; nothing
is written back. The target (issue 14): Run All <= 10 s per chapter, warm.
"""

import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


def _run_all(nb_path, cache, cwd):
    old = os.environ.get("BRAKELAB_CACHE"), os.environ.get("BRAKELAB_RESULTS")
    os.environ["BRAKELAB_CACHE"] = str(cache)       # the kernel inherits the environment
    os.environ.pop("BRAKELAB_RESULTS", None)
    try:
        nb = nbformat.read(nb_path, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(cwd)}}).execute()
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


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_run_all_cold_then_warm(benchmark, nb, cache, tmp_path):
    """The benchmark's figure is the warm Run All; the cold one fills the cache (its time
    is in ``extra_info``)."""
    import time

    benchmark.group = "chapters: Run All (warm)"
    t0 = time.perf_counter()
    _run_all(nb, cache, tmp_path)
    benchmark.extra_info["cold_s"] = time.perf_counter() - t0
    benchmark.pedantic(_run_all, (nb, cache, tmp_path), rounds=1, iterations=1)
