"""Tolerance studies: the same seed gives the same numbers serially, on local cores, on Dask."""

import numpy as np
import pytest

from brakelab.errors import ParameterError
from brakelab.studies import Tolerance, classic_drum_brake, run_study, sample

BASE = {"N_1": 4000.0, "R_d": 0.15, "J": 1.245, "omega": 73.3, "T_R": 100.0, "mode": "lowering"}
TOL = [
    Tolerance("mu", 0.4, 0.05, lo=0.01, hi=1.0),  # wide: should dominate
    Tolerance("R_d", 0.15, 0.0005, lo=0.1),  # +-0.5 mm on the radius
    Tolerance("N_1", 4000.0, 40.0, dist="normal", lo=0.0),
]


def test_sampling_is_seeded_and_bounded():
    a, b = sample(TOL, 500, seed=7), sample(TOL, 500, seed=7)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, sample(TOL, 500, seed=8))
    assert np.all(np.abs(a[:, 0] - 0.4) <= 0.05)


def test_serial_equals_local_cores_and_chunking():
    s = run_study(classic_drum_brake, TOL, 64, seed=3, base=BASE, executor="serial", progress=False)
    p = run_study(
        classic_drum_brake, TOL, 64, seed=3, base=BASE, executor="local", chunk=5, progress=False
    )
    for k in s.outputs:
        assert np.array_equal(s.outputs[k], p.outputs[k])  # bit for bit


def test_sensitivity_finds_the_dominant_input():
    r = run_study(
        classic_drum_brake, TOL, 400, seed=11, base=BASE, executor="serial", progress=False
    )
    assert r.most_influential() == {"T_B": "mu", "t_B": "mu"}
    rho = r.sensitivity()
    assert rho["T_B"]["mu"] > 0.9 and rho["t_B"]["mu"] < -0.9  # more friction, shorter stop
    # cross-check one sample against the closed form directly
    mu, rd, n1 = r.inputs[0]
    assert r.outputs["T_B"][0] == pytest.approx(mu * n1 * 2 * rd, rel=1e-12)


@pytest.mark.slow
def test_dask_local_cluster_same_result():
    from distributed import Client, LocalCluster

    s = run_study(classic_drum_brake, TOL, 40, seed=5, base=BASE, executor="serial", progress=False)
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
        d = run_study(
            classic_drum_brake, TOL, 40, seed=5, base=BASE, executor=client, chunk=3, progress=False
        )
    for k in s.outputs:
        assert np.array_equal(s.outputs[k], d.outputs[k])


def test_bad_tolerance():
    with pytest.raises(ParameterError, match="dist"):
        Tolerance("mu", 0.4, 0.1, dist="triangular")
    with pytest.raises(ParameterError, match="half_width"):
        Tolerance("mu", 0.4, -0.1)
