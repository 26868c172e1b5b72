"""``brakelab simulate car-standard|car-differential``: CSV, JSON, bad input."""

import csv
import json
import math

import pytest

from brakelab.cli import main
from brakelab.numeric import car as C

HEADER = "t,X1,X2,X3,v1,v2,v3,F_C12,F_C13,F_T2,F_T3"


@pytest.mark.parametrize("model", ["car-standard", "car-differential"])
def test_csv_header_and_json(model, tmp_path, capsys):
    out = tmp_path / "x.csv"
    assert main(["simulate", model, "--csv", str(out), "--json", "--t-end", "1.5"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["model"] == model
    assert set(doc["metrics"]) == {
        "braking_time",
        "braking_distance",
        "period",
        "force_amplitude",
        "speed_amplitude",
        "decay_time",
        "energy_residual",
    }
    assert doc["metrics"]["braking_time"] is None  # not stopped within 1.5 s
    first = out.read_text().splitlines()[0]
    assert first.startswith(HEADER + ",") or first == HEADER
    rows = list(csv.reader(out.open()))
    assert float(rows[1][0]) == 0.0 and float(rows[-1][0]) == pytest.approx(1.5)


def test_cli_gives_linear_theory_period_and_amplitude(capsys):
    sets = ["m1=800", "m2=30", "m3=30", "C_T=25000", "F_T=500", "k_B=0", "F_CT=0", "v0=20"]
    args = ["simulate", "car-standard", "--json", "--t-end", "1"]
    for s in sets:
        args += ["--set", s]
    assert main(args) == 0
    m = json.loads(capsys.readouterr().out)["metrics"]
    p = dict(C.parameters(C.STANDARD_KEYS))
    p.update(m1=800.0, m2=30.0, m3=30.0, C_T=25000.0, F_T=500.0, k_B=0.0, F_CT=0.0, v0=20.0)
    lt = C.linear_theory(p)
    # rtol 1e-8 in the solver; events located to ~1e-9 s
    assert m["period"] == pytest.approx(lt["period"], rel=1e-5)
    assert m["force_amplitude"] == pytest.approx(lt["force_amplitude"], rel=1e-4)
    assert m["speed_amplitude"] == pytest.approx(lt["speed_amplitude"], rel=1e-4)
    assert abs(m["energy_residual"]) < 5e-3


def test_symmetric_cli_matches_closed_form_frequency(capsys):
    args = [
        "simulate",
        "car-standard",
        "--json",
        "--t-end",
        "1",
        "--set",
        "m1=800",
        "--set",
        "m2=30",
        "--set",
        "m3=30",
        "--set",
        "C_T=25000",
        "--set",
        "k_B=0",
    ]
    assert main(args) == 0
    m = json.loads(capsys.readouterr().out)["metrics"]
    w = math.sqrt(25000 * (800 + 60) / (800 * 30))
    assert m["period"] == pytest.approx(2 * math.pi / w, rel=1e-5)


@pytest.mark.parametrize(
    "args, name",
    [
        (["simulate", "car-standard", "--set", "C_T=-5"], "C_T"),
        (["simulate", "car-standard", "--set", "m1=heavy"], "m1"),
        (["simulate", "car-standard", "--set", "v0=36 kg"], "v0"),
        (["simulate", "car-differential", "--set", "eta=1.5"], "eta"),
        (["simulate", "car-differential", "--set", "reading=wet"], "reading"),
        (["simulate", "car-standard", "--set", "C_DR=1e-9"], "C_DR"),
        (["simulate", "car-standard", "--t-end", "-1"], "t-end"),
    ],
)
def test_bad_input_exit_2_one_line(args, name, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1
    assert name in err and "Traceback" not in err


def test_units_on_the_command_line(capsys):
    assert (
        main(["simulate", "car-standard", "--json", "--t-end", "0.5", "--set", "v0=36 km/h"]) == 0
    )
    assert json.loads(capsys.readouterr().out)["parameters"]["v0"] == pytest.approx(10.0)


def test_params_file(tmp_path, capsys):
    f = tmp_path / "p.toml"
    f.write_text(
        '[parameters]\nm1 = "800 kg"\nC_T = { value = 25, unit = "kN/m", source = "test" }\n'
    )
    assert main(["simulate", "car-standard", "--params", str(f), "--t-end", "0.5", "--json"]) == 0
    par = json.loads(capsys.readouterr().out)["parameters"]
    assert par["m1"] == 800.0 and par["C_T"] == 25000.0
    f.write_text('[parameters]\nm1 = "800 m"\n')
    assert main(["simulate", "car-standard", "--params", str(f)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "m1" in err


def test_differential_masses_follow_eq3(capsys):
    p = C.parameters()
    assert (
        main(
            [
                "simulate",
                "car-differential",
                "--t-end",
                "1",
                "--json",
                "--set",
                f"J_r={4 * p['J_r']}",
            ]
        )
        == 0
    )
    m = json.loads(capsys.readouterr().out)["metrics"]
    q = {**dict(p), "m2": 4 * p["m2"], "m3": 4 * p["m3"]}
    ref = C.simulate({k: q[k] for k in C.DIFFERENTIAL_KEYS}, t_end=1.0).metrics
    assert m["period"] == pytest.approx(ref["period"], rel=1e-4)
    # an explicit mass wins over Eq. (3)
    assert (
        main(
            [
                "simulate",
                "car-differential",
                "--t-end",
                "1",
                "--json",
                "--set",
                f"J_r={4 * p['J_r']}",
                "--set",
                f"m2={p['m2']}",
                "--set",
                f"m3={p['m3']}",
            ]
        )
        == 0
    )
    m2 = json.loads(capsys.readouterr().out)["metrics"]
    ref2 = C.simulate({k: p[k] for k in C.DIFFERENTIAL_KEYS}, t_end=1.0).metrics
    assert m2["period"] == pytest.approx(ref2["period"], rel=1e-4)
