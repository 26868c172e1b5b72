"""Benchmark of the TKT-300 tolerance study (brakelab.studies): the same 16 samples
serially, on a local process pool and on a Dask LocalCluster (2 workers, loopback).

    .venv/bin/python benchmarks/run.py -k bench_studies

The pool and the cluster are started once, outside what is timed, and warmed (the
workers generate the drum model's functions once); the figures are the study itself.
"""

import numpy as np
import pytest

from brakelab.studies import drum_tolerance_study

N = 16


@pytest.fixture(scope="module")
def reference():
    return drum_tolerance_study(N, seed=1, executor="serial", progress=False)[0]


def _same(a, b):
    for k in a.outputs:
        assert np.array_equal(a.outputs[k], b.outputs[k], equal_nan=True)


def test_study_serial(benchmark, reference):
    benchmark.group = "study: TKT-300, 16 samples"
    r = benchmark.pedantic(
        drum_tolerance_study,
        (N,),
        {"seed": 1, "executor": "serial", "progress": False},
        rounds=2,
        iterations=1,
    )[0]
    _same(reference, r)


def test_study_local_pool(benchmark, reference):
    from concurrent.futures import ProcessPoolExecutor

    benchmark.group = "study: TKT-300, 16 samples"
    with ProcessPoolExecutor(2) as ex:
        drum_tolerance_study(2, seed=1, executor=ex, progress=False)  # warm the workers
        r = benchmark.pedantic(
            drum_tolerance_study,
            (N,),
            {"seed": 1, "executor": ex, "progress": False},
            rounds=2,
            iterations=1,
        )[0]
    _same(reference, r)


def test_study_dask_local_cluster(benchmark, reference):
    from distributed import Client, LocalCluster

    benchmark.group = "study: TKT-300, 16 samples"
    with (
        LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        Client(cluster) as client,
    ):
        drum_tolerance_study(2, seed=1, executor=client, progress=False)
        r = benchmark.pedantic(
            drum_tolerance_study,
            (N,),
            {"seed": 1, "executor": client, "progress": False},
            rounds=2,
            iterations=1,
        )[0]
    _same(reference, r)
