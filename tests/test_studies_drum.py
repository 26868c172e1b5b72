"""The TKT-300 tolerance study: tolerances with units and sources, the same numbers
serially, on the local cores and on a Dask LocalCluster (loopback), and the CLI."""

import json

import numpy as np
import pytest

from brakelab.cli import main
from brakelab.errors import DataFileError, ParameterError
from brakelab.numeric import drum_brake as D
from brakelab.studies import drum_tolerance_study, load_tolerances, tkt300_model

N = 6  # small: each sample is one drum-brake simulation (~0.05-0.3 s)


def test_tolerance_file_loads_with_units_and_sources():
    ts = load_tolerances()
    names = [t.name for t in ts.tolerances]
    assert names == ["gap", "mu", "runout", "ovality", "rise_time"]
    tol = {t.name: t for t in ts.tolerances}
    assert tol["gap"].nominal == pytest.approx(0.75e-3, rel=1e-12)  # mm -> m
    assert tol["gap"].half_width == pytest.approx(0.25e-3, rel=1e-12)
    assert tol["runout"].lo == 0.0 and tol["rise_time"].lo == D.SPECS["rise_time"].lo
    assert all(t.source for t in ts.tolerances)
    assert ts.case in D.case_names()


@pytest.mark.parametrize(
    "text, err, match",
    [
        (
            '[tolerances.gap]\nnominal = 0.75\nhalf_width = "0.1 mm"\nsource = "x"\n',
            ParameterError,
            "needs its unit",
        ),
        (
            '[tolerances.gap]\nnominal = "0.75 kg"\nhalf_width = "0.1 mm"\nsource = "x"\n',
            ParameterError,
            "wrong dimension",
        ),
        (
            '[tolerances.gap]\nnominal = "0.75 mm"\nhalf_width = "-0.1 mm"\nsource = "x"\n',
            ParameterError,
            "half_width",
        ),
        ('[tolerances.gap]\nnominal = "0.75 mm"\nhalf_width = "0.1 mm"\n', DataFileError, "source"),
        (
            '[tolerances.colour]\nnominal = 1\nhalf_width = 0.1\nsource = "x"\n',
            DataFileError,
            "not a numeric parameter",
        ),
        (
            '[tolerances.gap]\nnominal = "9 mm"\nhalf_width = "0.1 mm"\nsource = "x"\n',
            ParameterError,
            "gap",
        ),
    ],
)
def test_bad_tolerance_file_one_line(tmp_path, text, err, match):
    f = tmp_path / "t.toml"
    f.write_text(text)
    with pytest.raises(err, match=match) as e:
        load_tolerances(f)
    assert "\n" not in str(e.value)


def test_cli_bad_input_is_one_line(tmp_path, capsys):
    f = tmp_path / "t.toml"
    f.write_text('[tolerances.gap]\nnominal = 0.75\nhalf_width = "0.1 mm"\nsource = "x"\n')
    assert main(["study", "drum-tolerance", "--tolerances", str(f), "--n", "2"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("brakelab: error:") and "\n" not in err
    assert main(["study", "drum-tolerance", "--n", "0"]) == 2


def test_model_matches_a_direct_simulation():
    # the study model is the drum brake's simulate, nothing else; with mu = the set mu
    # the torque setting is the case's
    p = {"case": "table3", "gap": 0.9e-3, "runout": 0.1e-3, "mu": 0.33, "mu_set": 0.33}
    m = D.simulate(D.case("table3", gap=0.9e-3, runout=0.1e-3)).metrics
    out = tkt300_model(p)
    assert out["Kd_max"] == m["Kd_max"] and out["braking_time"] == m["braking_time"]
    # a lining with 10 % more friction on the same spring: 10 % more static torque
    # (the preload solves a linear equation: round-off only)
    hi = tkt300_model({**p, "mu": 0.363})
    assert hi["T_B_static"] / out["T_B_static"] == pytest.approx(1.1, rel=1e-9)
    assert out["T_B_static"] == pytest.approx(D.case("table3")["T_set"], rel=1e-9)


@pytest.fixture(scope="module")
def serial():
    return drum_tolerance_study(N, seed=4, executor="serial", progress=False)


def test_serial_equals_local_cores_bit_for_bit(serial):
    s = serial[0]
    p = drum_tolerance_study(N, seed=4, executor="local", chunk=2, progress=False)[0]
    assert np.array_equal(s.inputs, p.inputs)
    for k in s.outputs:
        assert np.array_equal(s.outputs[k], p.outputs[k], equal_nan=True), k


@pytest.mark.slow
def test_dask_local_cluster_same_result_and_cli(serial, capsys):
    from distributed import Client, LocalCluster

    s = serial[0]
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        with Client(cluster) as client:
            d = drum_tolerance_study(N, seed=4, executor=client, chunk=2, progress=False)[0]
        for k in s.outputs:
            assert np.array_equal(s.outputs[k], d.outputs[k], equal_nan=True), k
        # the CLI on the same cluster, by its address
        assert (
            main(
                [
                    "study",
                    "drum-tolerance",
                    "--n",
                    str(N),
                    "--seed",
                    "4",
                    "--scheduler",
                    cluster.scheduler_address,
                    "--json",
                ]
            )
            == 0
        )
    doc = json.loads(capsys.readouterr().out)
    assert doc["executor"].startswith("dask tcp://127.0.0.1")
    assert doc["summary"]["Kd_max"]["mean"] == float(np.mean(s.outputs["Kd_max"]))


def test_study_result_is_meaningful(serial):
    r, ts, nominal = serial
    assert r.inputs.shape == (N, 5)
    for t, col in zip(ts.tolerances, r.inputs.T, strict=True):  # inside the tolerances
        assert np.all(np.abs(col - t.nominal) <= t.half_width * (1 + 1e-12))
    assert np.all(r.outputs["Kd_max"] >= 1.0)  # a dynamic peak above the static force
    assert np.all(np.isfinite(r.outputs["braking_time"]))
    most = r.most_influential()
    assert most["T_B_static"] == "mu"  # the torque follows mu on a fixed spring
    assert set(most) >= {"Kd_max", "braking_time"}


def test_cli_writes_outputs(tmp_path, capsys):
    out = tmp_path / "study"
    assert (
        main(
            [
                "study",
                "drum-tolerance",
                "--n",
                "4",
                "--seed",
                "2",
                "--executor",
                "serial",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "Kd_max" in text and "most influential" in text
    doc = json.loads((out / "study.json").read_text())
    assert doc["n"] == 4 and len(doc["outputs"]["Kd_max"]) == 4
    assert (out / "study.png").stat().st_size > 1000 and (out / "study.svg").is_file()
    rows = np.loadtxt(out / "samples.csv", delimiter=",", skiprows=1)
    assert rows.shape == (4, 5 + 6)
