"""Benchmark of the whole ``brakelab reproduce`` (every claim, figure and table).

    .venv/bin/python benchmarks/run.py -k bench_reproduce

Each round is a fresh process (``python -m brakelab.cli reproduce``) writing to a
temporary folder: *cold* with an empty cache folder (every derivation, simulation and
figure runs), *warm* with the cache folder the cold run filled (every claim's result
and files loaded: :mod:`brakelab.report.claim_cache`). Both run with ``reproduce``'s
default ``--jobs`` (``min(2, cores)``: on the 2-core machine the cold run computes the
drum and disc multibody evidence in two worker processes while the other claims run,
:mod:`brakelab.report.prewarm`; the warm run starts no process); *cold, one process* is
the cold run with ``--jobs 1``. Its peer in the same run,
*floor*, is the process that only imports what the report imports (every claim module,
so numpy, scipy, sympy, matplotlib, pint) and exits: what a warm run cannot go below.
The exit status is not checked (1 means a claim fails, which is a result, not an
error); a crash (status > 1) fails. Every run must write the same ``report.json`` (the
parallel cold run, the one-process cold run and the warm run are the same command: a
path that answered differently would not be measuring it).
"""

import json
import os
import subprocess
import sys

import pytest


def _env(cache):
    # the benchmarks' process switches the results cache off (conftest.py); a warm
    # reproduce is the one a user runs, with it on
    env = {**os.environ, "BRAKELAB_CACHE": str(cache), "MPLBACKEND": "Agg"}
    env.pop("BRAKELAB_RESULTS", None)
    return env


def _reproduce(out, cache, *extra):
    env = _env(cache)
    p = subprocess.run(
        [sys.executable, "-m", "brakelab.cli", "reproduce", "--out", str(out), *extra],
        env=env,
        capture_output=True,
        text=True,
    )
    assert p.returncode in (0, 1), p.stderr[-2000:]
    return p


#: the first report.json written in this run (every later one must equal it)
_REPORT: list = []


def _same_report(out):
    doc = json.loads((out / "report.json").read_text())
    if not _REPORT:
        _REPORT.append(doc)
    assert doc == _REPORT[0], f"{out}: another report than the first run's"


@pytest.fixture(scope="module")
def filled_cache(tmp_path_factory):
    d = tmp_path_factory.mktemp("cache")
    out = tmp_path_factory.mktemp("out")
    _reproduce(out, d)
    _same_report(out)
    return d


def test_reproduce_cold(benchmark, tmp_path):
    n = iter(range(100))

    def cold():
        k = next(n)
        _reproduce(tmp_path / f"out{k}", tmp_path / f"cache{k}")

    benchmark.pedantic(cold, rounds=1, iterations=1)
    _same_report(tmp_path / "out0")


def test_reproduce_cold_one_process(benchmark, tmp_path):
    """The cold run with ``--jobs 1``: every claim and heavy result in one process, one
    after another (what the default's workers save)."""
    n = iter(range(100))

    def cold():
        k = next(n)
        _reproduce(tmp_path / f"out{k}", tmp_path / f"cache{k}", "--jobs", "1")

    benchmark.pedantic(cold, rounds=1, iterations=1)
    _same_report(tmp_path / "out0")


def test_reproduce_warm(benchmark, tmp_path, filled_cache):
    n = iter(range(100))

    def warm():
        _reproduce(tmp_path / f"out{next(n)}", filled_cache)

    benchmark.pedantic(warm, rounds=2, iterations=1)
    _same_report(tmp_path / "out1")


_FLOOR = (
    "from brakelab.report.registry import registered; registered(); import brakelab.report.build"
)


def test_reproduce_warm_floor(benchmark, filled_cache):
    env = _env(filled_cache)

    def floor():
        subprocess.run([sys.executable, "-c", _FLOOR], env=env, check=True)

    benchmark.pedantic(floor, rounds=3, iterations=1)
