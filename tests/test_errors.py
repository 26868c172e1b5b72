"""Issue 13: every bad input answered (exit 2, one line), nothing hangs, nothing
half-written. Each example the issue lists is a regression test here.

Most calls run in-process (``brakelab.cli.main``): the generated functions are built
once per test session. A hang guard: the cases that used to hang carry
``pytest.mark.timeout(60)``: the budgets of :mod:`brakelab.numeric.budget` answer them
within ~20 s on one laptop core; 60 s leaves room for a loaded CI machine.
"""

import json
import math
import re
import subprocess
import sys
import threading

import pytest

from brakelab import cache, jsonio
from brakelab.cli import main
from brakelab.errors import EXIT_BAD_INPUT, EXIT_BUG, OutputPathError, ResultError
from brakelab.simulate import check_metrics


def rejected(capsys, args, pattern):
    """``brakelab ARGS`` exits 2 with one line on stderr matching ``pattern``."""
    code = main([str(a) for a in args])
    err = capsys.readouterr().err
    assert code == EXIT_BAD_INPUT, err
    assert err.count("\n") == 1 and err.startswith("brakelab: error: "), err
    assert "Traceback" not in err
    assert re.search(pattern, err), err
    return err


# --- paths and streams -----------------------------------------------------------------
def test_csv_paths_refused_before_the_run(tmp_path, capsys):
    rejected(
        capsys,
        ["simulate", "car-standard", "--csv", tmp_path / "missing" / "x.csv"],
        r"--csv .*missing does not exist",
    )
    rejected(capsys, ["simulate", "car-standard", "--csv", tmp_path], r"is a directory")
    rejected(
        capsys,
        ["simulate", "car-standard", "--csv", f"{tmp_path}/x.csv/"],
        r"ends with '/', a folder",
    )
    (tmp_path / "afile").write_text("x")
    rejected(
        capsys,
        ["simulate", "car-standard", "--csv", tmp_path / "afile" / "x.csv"],
        r"afile is a file, not a folder",
    )
    # never replaced by a regular file (os.replace onto /dev/null would, as root)
    rejected(
        capsys,
        ["simulate", "car-standard", "--csv", "/dev/null"],
        r"--csv /dev/null: exists and is not a regular file",
    )
    with pytest.raises(OutputPathError, match="not a regular file"):
        jsonio.atomic_write_text("/dev/null", "x")
    # a place nobody can write in, also as root (a read-only chmod would not stop root)
    rejected(
        capsys,
        ["simulate", "car-standard", "--csv", "/proc/brakelab-x.csv"],
        r"--csv /proc/brakelab-x.csv: cannot write in /proc",
    )


def test_out_and_dir_paths(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("x")
    rejected(capsys, ["reproduce", "--out", f, "--only", "B.eq"], r"--out .*is a file")
    rejected(
        capsys,
        ["reproduce", "--out", f / "sub", "--only", "B.eq"],
        r"afile is a file, not a folder",
    )
    rejected(capsys, ["lab", "--dir", f, "--dry-run"], r"--dir .*is a file, not a folder")
    rejected(capsys, ["study", "drum-tolerance", "--out", f, "--n", "3"], r"--out .*is a file")


def test_closed_pipe_is_quiet():
    """``brakelab models | head -n 1``: exit 0, nothing on stderr."""
    p = subprocess.run(
        f"'{sys.executable}' -m brakelab.cli models | head -n 1; exit ${{PIPESTATUS[0]}}",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0 and p.stderr == "", p.stderr
    assert p.stdout.count("\n") == 1


# --- files -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "data, pattern",
    [
        ("[parameters]\nmu = 0.3 # \xe9\n".encode("latin-1"), r"not UTF-8 text \(byte 24"),
        ("[parameters]\nmu = 0.3\n".encode("utf-16"), r"not UTF-8 text \(byte 0"),
        (bytes(range(256)), r"not UTF-8 text"),
        (b"x = " + b"[" * 3000 + b"]" * 3000, r"nested too deeply"),
        (b"[parameters]\nx = " + b"[" * 50 + b"]" * 50, r"nested too deeply"),
        (b"[parameters]\n" + b"a." * 60 + b"b = 1\n", r"nested too deeply"),
        (
            b"[parameters]\nJ = { value = 1" + b"0" * 500 + b', unit = "kg*m**2" }\n',
            r"J = 1000000.*\(501 chars\) kg\*m\*\*2 .* too large a number",
        ),
        (b"parameters = 5\n", r"'parameters' must be one table .* not int"),
        (b"[[parameters]]\nJ = 1\n", r"not an array of tables"),
        (b"", r"no parameters found"),
        (b"[parameters]\n", r"no parameters found"),
    ],
)
def test_parameter_files(tmp_path, capsys, data, pattern):
    f = tmp_path / "p.toml"
    f.write_bytes(data)
    rejected(capsys, ["check-params", f], pattern)


@pytest.mark.parametrize(
    "text", ["", "# only a comment\n", "[parameters]\n", "[parameters]\ndescription = 'mine'\n"]
)
def test_empty_parameter_file_refused_by_every_command(tmp_path, capsys, text):
    f = tmp_path / "p.toml"
    f.write_text(text)
    rejected(capsys, ["closed-form", "--params", f], r"no parameters found")
    rejected(capsys, ["simulate", "drum-brake", "--params", f], r"no parameters found")


def test_parameter_file_not_a_file(tmp_path, capsys):
    rejected(capsys, ["closed-form", "--params", ""], r"an empty path is not allowed")
    rejected(capsys, ["closed-form", "--params", tmp_path], r"is not a regular file")
    rejected(capsys, ["closed-form", "--params", "/dev/zero"], r"is not a regular file")
    rejected(capsys, ["closed-form", "--params", tmp_path / "nope.toml"], r"does not exist")
    big = tmp_path / "big.toml"
    big.write_bytes(b"# " + b"x" * 1_100_000 + b"\n")
    rejected(capsys, ["closed-form", "--params", big], r"larger than 1000 kB")


@pytest.mark.parametrize(
    "text, pattern",
    [
        (
            "[meta]\ncase = 'table3'\n[tolerances]\ngap = 5\n",
            r"\[tolerances.gap\]: must be a table .* not int 5",
        ),
        (
            "meta = 5\n[tolerances.gap]\nnominal = '0.75 mm'\nhalf_width = '0.1 mm'\n"
            "source = 'x'\n",
            r"'meta' must be a table",
        ),
        (
            "[tolerances.gap]\nnominal = '0.75 mm'\nhalf_width = '0.1 mm'\nlo = '1 mm'\n"
            "hi = '0.5 mm'\nsource = 'x'\n",
            r"gap.lo/hi = \[0.001, 0.0005\] m .*lo <= nominal",
        ),
        (
            "[tolerances.gap]\nnominal = '0.75 mm'\nhalf_width = '0.1 mm'\ndist = 3\n"
            "source = 'x'\n",
            r"gap.dist = 3 .*uniform or normal",
        ),
        (
            "[meta]\ncase = 5\n[tolerances.gap]\nnominal = '0.75 mm'\nhalf_width = '0.1 mm'\n"
            "source = 'x'\n",
            r"parameter case = 5",
        ),
        ("[tolerances]\n[other]\n", r"unknown section\(s\) \['other'\]"),
    ],
)
def test_tolerance_files(tmp_path, capsys, text, pattern):
    f = tmp_path / "t.toml"
    f.write_text(text)
    rejected(
        capsys,
        ["study", "drum-tolerance", "--tolerances", f, "--n", "3", "--executor", "serial"],
        pattern,
    )


def test_tolerance_file_not_utf8(tmp_path, capsys):
    f = tmp_path / "t.toml"
    f.write_bytes("[tolerances.gap]\n".encode("utf-16"))
    rejected(
        capsys,
        ["study", "drum-tolerance", "--tolerances", f, "--n", "3"],
        r"tolerance file .* is not UTF-8",
    )


# --- units -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "value, pattern",
    [
        ("J=1 )", r"parameter J = 1.0 \) .*unit '\)' cannot be read"),
        ("J=1 kg*(m", r"unit 'kg\*\(m' cannot be read"),
        ("J=1 1/0", r"unit '1/0' cannot be read"),
        ("J=1/0", r"parameter J"),
        ("J=1 2 kg*m**2", r"holds a number"),
        ("J=1 kg*m**2**9", r"powers must be small integers"),
        ("J=1 kg*m**400", r"powers must be small integers"),
        ("J=1 kg*m**2*rad", r"is an angle; this quantity has none"),
        ("mu=0.3 rad", r"parameter mu = 0.3 rad .*is an angle; this quantity has none"),
        ("mu=0.3 deg", r"is an angle"),
        ("J=1 furlong", r"unknown unit 'furlong'|wrong dimension"),
        ("J=1.2 kg*m**2;", r"the character ';' has no place in a unit"),  # pint skips it
        ("J=1.2 kg*m**2 # c", r"the character '#' has no place"),  # pint: a comment
        ("omega=10 Hz/rad", r"unit 'Hz/rad' mixes angle units"),
        ("omega=10 m", r"wrong dimension"),
    ],
)
def test_unit_strings(capsys, value, pattern):
    rejected(capsys, ["closed-form", "--set", value], pattern)


@pytest.mark.parametrize(
    "value, si",
    [
        ("omega=10Hz", 20 * math.pi),  # a hertz is a cycle per second: 2 pi rad/s
        ("omega=0.01 kHz", 20 * math.pi),
        ("omega=600 rpm", 20 * math.pi),
        ("omega=62.83185307179586 1/s", 20 * math.pi),  # paper B's 1/s is rad/s
        ("omega=3600 deg/s", 20 * math.pi),
        ("mu=30 percent", 0.3),
    ],
)
def test_units_converted(capsys, value, si):
    assert main(["closed-form", "--set", value, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    name = value.split("=")[0]
    assert doc["parameters"][name] == pytest.approx(si, rel=1e-12)  # exact conversions


# --- tiny positive numbers ---------------------------------------------------------------
@pytest.mark.parametrize(
    "model, name",
    [
        ("car-standard", "m1"),
        ("car-standard", "m2"),
        ("car-standard", "m3"),
        ("car-differential", "R_T"),
        ("car-differential", "R_r"),
        ("car-differential", "R_K"),
        ("car-differential", "beta"),
        ("car-differential", "V"),
        ("car-differential", "i"),
        ("drum-brake", "omega"),
        ("disc-brake", "omega"),
    ],
)
def test_tiny_values_named_by_themselves(capsys, model, name):
    err = rejected(
        capsys,
        ["simulate", model, "--set", f"{name}=1e-300"],
        rf"parameter {name} = 1e-300 .*not below",
    )
    assert "Warning" not in err


def test_tiny_closed_form(capsys):
    rejected(capsys, ["closed-form", "--set", "omega=1e-300"], r"parameter omega = 1e-300")


def test_eq3_mass_names_the_input(capsys):
    """i small but above its floor: Eq. (3)'s m2 is out of range; the message names i."""
    rejected(
        capsys,
        ["simulate", "car-differential", "--set", "i=1e-5"],
        r"parameter i = 1e-05 is not allowed: .*Eq. \(3\) gives the pump mass m2",
    )


@pytest.mark.parametrize(
    "args, pattern",
    [
        (["--t-end", "-inf"], r"--t-end = -inf s is not allowed"),
        (["--t-end", "-1"], r"--t-end = -1 s is not allowed"),
        (["--t-end", "nan"], r"--t-end = nan s is not allowed"),
        (["--t-end", "abc"], r"--t-end = 'abc' s is not allowed: must be a number"),
    ],
)
def test_t_end_values_in_message(capsys, args, pattern):
    rejected(capsys, ["simulate", "drum-brake", *args], pattern)


# --- physically impossible -----------------------------------------------------------------
@pytest.mark.parametrize(
    "args, pattern",
    [
        (["simulate", "disc-brake", "--set", "R_o=0.3"], r"R_o = 0.3 m .*<= D_disc/2"),
        (["simulate", "disc-brake", "--set", "R_i=0.16"], r"R_i = 0.16 m .*< R_o = 0.155 m"),
        (["simulate", "drum-brake", "--set", "J_drum=20"], r"J_drum = 20 kg\*m\*\*2 .*<= J ="),
        (["closed-form", "--case", "table5", "--set", "z=1.5"], r"z = 1.5 .*whole number"),
        (["simulate", "car-differential", "--set", "n_p=2.5"], r"n_p = 2.5 .*whole number"),
        (["reproduce", "--only", "ZZZ"], r"--only = 'ZZZ' .*none starts with it"),
        (["reproduce", "--only", ""], r"--only = '' .*leave --only out"),
        (["reproduce", "--jobs", "0"], r"--jobs = 0 is not allowed: must be 1 <= --jobs"),
        (["reproduce", "--jobs", "-2"], r"--jobs = -2 is not allowed: must be 1 <= --jobs"),
        (["reproduce", "--jobs", "x"], r"--jobs = 'x' is not allowed: must be a whole number"),
        (["reproduce", "--jobs", "1.5"], r"--jobs = '1.5' .*whole number; must be 1 <= --jobs"),
        (["study", "drum-tolerance", "--scheduler", ""], r"--scheduler = '' .*address"),
        (["lab", "--port", "-1", "--dry-run"], r"--port = -1 is not allowed: must be 1 <="),
        (["lab", "--port", "70000", "--dry-run"], r"--port = 70000 .*<= 65535"),
        (["study", "drum-tolerance", "--seed", "-1"], r"--seed = -1 is not allowed: must be 0"),
        (["simulate", "disc-brake", "--set", "k=4e4"], r"parameter k = 40000 .*too soft"),
        (
            ["simulate", "disc-brake", "--set", "h_p=0.02", "--set", "k=1e6"],
            r"parameter k = 1e\+06 .*beyond the pad lever h_p = 0.02 m",
        ),
        (["simulate", "drum-brake", "--set", "omega=1e-5"], r"omega = 1e-05 .*> v_eps/R_d"),
        (
            ["simulate", "drum-brake", "--set", "d_f=0.2", "--set", "h_s=0.02", "--set", "H=3"],
            r"parameter d_f = 0.2 m .*does not press both shoes",
        ),
    ],
)
def test_impossible_inputs(capsys, args, pattern):
    rejected(capsys, args, pattern)


@pytest.mark.parametrize(
    "args, pattern",
    [
        (
            ["simulate", "disc-brake-mbs", "--set", "R_i=0.2", "--set", "R_o=0.1"],
            r"R_i = 0.2 m .*< R_o = 0.1 m",
        ),
        (
            ["simulate", "disc-brake-mbs", "--set", "R_o=0.3", "--set", "D_disc=0.4"],
            r"R_o = 0.3 m .*<= D_disc/2",
        ),
        (
            ["simulate", "drum-brake-mbs", "--set", "J_drum=5", "--set", "J=1"],
            r"J_drum = 5 kg\*m\*\*2 .*<= J = 1",
        ),
    ],
)
def test_multibody_models_check_the_physics(capsys, args, pattern):
    # the multibody models take the same physical checks as the models they extend
    rejected(capsys, args, pattern)


def test_check_params_uses_the_physics(tmp_path, capsys):
    f = tmp_path / "p.toml"
    f.write_text('[parameters]\nR_o = "0.1 m"\nR_i = "0.2 m"\n')
    rejected(capsys, ["check-params", f], r"R_i = 0.2 m .*< R_o = 0.1 m")
    from brakelab.classroom import check_file

    assert check_file(f) is False
    assert "R_i = 0.2 m" in capsys.readouterr().out
    f.write_text('[parameters]\nJ = "12 kg*m**2"\nJ_drum = "20 kg*m**2"\n')
    rejected(capsys, ["check-params", f, "--model", "drum-brake"], r"J_drum = 20")


# --- hangs ---------------------------------------------------------------------------------
@pytest.mark.timeout(60)
@pytest.mark.parametrize(
    "args, pattern",
    [
        (["--t-end", "1e-300"], r"--t-end = 1e-300 s .*0.001 <= --t-end <= 60 s"),
        (["--set", "T_R=-490.3"], r"the drum does not stop within 60 s: Eq. \(3\) predicts"),
        (["--set", "T_R=-490.33"], r"the brake cannot stop the load"),
        (["--set", "T_R=-489"], r"the drum does not stop within 60 s"),
        (["--set", "T_R=-490.3", "--t-end", "1e6"], r"--t-end = 1000000 s"),
        (
            ["--set", "J=1000", "--set", "omega=300", "--set", "T_set=1"],
            r"does not stop within 60 s: .*= 3e\+05 s",
        ),
        (["--set", "k_s=1e8", "--set", "T_set=1"], r"does not stop within 60 s"),
    ],
)
def test_former_drum_hangs(capsys, args, pattern):
    rejected(capsys, ["simulate", "drum-brake", *args], pattern)


@pytest.mark.timeout(60)
def test_former_car_hang(capsys):
    rejected(
        capsys,
        ["simulate", "car-standard", "--set", "m2=1e-9", "--set", "m3=1e-9", "--set", "C_T=1e9"],
        r"m2 = 1e-09 kg .*not below",
    )
    rejected(
        capsys,
        ["simulate", "car-standard", "--set", "m2=1e-3", "--set", "m3=1e-3", "--set", "C_T=1e9"],
        r"the link is too stiff for the masses",
    )


@pytest.mark.timeout(60)
def test_disc_lowering_with_t_end_ends(capsys):
    """A brake that cannot stop, with --t-end: runs the span and says it did not stop."""
    assert main(["simulate", "disc-brake", "--set", "T_R=-600", "--t-end", "0.5", "--json"]) == 0
    m = json.loads(capsys.readouterr().out)["metrics"]
    assert m["braking_time"] is None and m["Kd_max"] > 0


def test_rhs_budget_ends_a_run(monkeypatch, capsys):
    """The evaluation counter stops a run (here with a budget lowered to 500; the default
    drum run needs ~4.7e3)."""
    from brakelab.numeric import budget

    monkeypatch.setitem(budget.MAX_RHS, "drum-brake", 500)
    rejected(
        capsys,
        ["simulate", "drum-brake"],
        r"drum-brake: the solver's budget of 500 "
        r"evaluations is spent at t = .* the contact is too stiff",
    )


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_stiff_contact_spends_the_budget(capsys):
    rejected(
        capsys,
        ["simulate", "drum-brake", "--set", "k=1e13", "--set", "d_max=1e6"],
        r"budget of 250000 evaluations is spent .*the contact is too stiff",
    )


@pytest.mark.timeout(60)
def test_study_bounds(capsys):
    rejected(capsys, ["study", "drum-tolerance", "--n", "1000000"], r"--n = 1000000 .*<= 100000")
    rejected(capsys, ["study", "drum-tolerance", "--n", "1"], r"--n = 1 .*3 <= --n")
    rejected(capsys, ["study", "drum-tolerance", "--n", "2"], r"--n = 2 .*3 <= --n")


def test_study_estimate_refuses(monkeypatch, capsys):
    from brakelab import studies

    monkeypatch.setattr(studies, "STUDY_MAX_SECONDS", 1e-6)
    rejected(
        capsys,
        ["study", "drum-tolerance", "--n", "3", "--executor", "serial"],
        r"--n = 3 .*at most ~2.78e-10 h of work: 3 samples would take",
    )


def test_study_estimate_warns(monkeypatch, capsys):
    from brakelab import studies

    monkeypatch.setattr(studies, "STUDY_WARN_SECONDS", 0.0)
    assert main(["study", "drum-tolerance", "--n", "3", "--executor", "serial", "--json"]) == 0
    err = capsys.readouterr().err
    assert re.fullmatch(
        r"brakelab: study: 3 samples will take about .* min on 1 worker\(s\)\n", err
    ), err


def test_constant_output_does_not_crash(capsys):
    """n = 3 with an input that does not vary (half-width 0): no sensitivity, no crash."""
    import numpy as np

    from brakelab.studies import StudyResult, _most

    r = StudyResult(["gap"], np.full((3, 1), 1e-3), {"Kd_max": np.array([1.2, 1.2, 1.2])})
    sens, most = r.sensitivity(), r.most_influential()
    assert most["Kd_max"] is None and _most(sens, most, "Kd_max") == "none (no variation)"


# --- results checked -------------------------------------------------------------------------
@pytest.mark.parametrize(
    "metrics, pattern",
    [
        ({"energy_residual": float("nan")}, r"energy_residual = nan .*not a finite number"),
        ({"T_B_steady": -3.0}, r"T_B_steady = -3 .*cannot be negative"),
        ({"Kd": {"lever1": -0.4, "lever2": 1.1}}, r"Kd.lever1 = -0.4 .*ratio of forces > 0"),
        ({"Kd_max": 0.0}, r"no friction contact during the run"),
        ({"braking_time": float("inf")}, r"braking_time = inf"),
        ({"energy_residual": 0.2}, r"energy audit does not close"),
    ],
)
def test_metrics_checked(metrics, pattern):
    with pytest.raises(ResultError, match=pattern):
        check_metrics("drum-brake", metrics)


def test_metrics_none_means_does_not_apply():
    m = {"braking_time": None, "Kd_max": 1.3, "energy_residual": 1e-8}
    assert check_metrics("drum-brake", m) is m


def test_tiny_omega_disc_is_finite(capsys):
    assert main(["simulate", "disc-brake", "--set", "omega=0.01", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    m = doc["metrics"]
    assert math.isfinite(m["energy_residual"]) and m["Kd_max"] > 0
    # the disc stops before the spring force is full: no steady torque, and it says why
    assert (
        m["T_B_steady"] is None
        and "before the spring force was full" in doc["undefined"]["T_B_steady"]
    )


def test_drum_stopping_before_contact(capsys):
    rejected(
        capsys,
        ["simulate", "drum-brake", "--set", "omega=0.01"],
        r"no friction contact during the run",
    )


# --- exit codes -----------------------------------------------------------------------------
def test_exit_codes_documented(capsys):
    import brakelab.cli as cli

    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for code in (
        "0 the command ran to the end",
        "1 only 'reproduce --check'",
        "2 bad input",
        "3 an internal error",
    ):
        assert code in " ".join(out.split())
    doc = " ".join(cli.__doc__.split())
    assert "- 2: bad input" in doc and "- 3: an internal error" in doc


def test_a_bug_is_exit_3_one_line(monkeypatch, capsys):
    import brakelab.cli as cli

    def boom(a):
        raise TypeError("unsupported operand\nsecond line")

    monkeypatch.setattr(cli, "cmd_models", boom)
    assert main(["models"]) == EXIT_BUG
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error (a bug" in err and "--debug" in err
    assert "Traceback" not in err
    assert main(["--debug", "models"]) == EXIT_BUG
    err = capsys.readouterr().err
    assert "Traceback" in err and err.splitlines()[-1].startswith("brakelab: internal error")


def test_usage_error_exit_2(capsys):
    assert main(["simulate"]) == 2
    assert main(["no-such-command"]) == 2
    err = capsys.readouterr().err
    assert all(line.startswith("brakelab: error:") for line in err.splitlines())


# --- cache -------------------------------------------------------------------------------------
def test_cache_entry_with_the_wrong_object(tmp_path, monkeypatch):
    import pickle

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    calls = []

    def twice(x):
        calls.append(x)
        return {"y": 2 * x}

    twice.__module__ = __name__
    d = cache.derivation(twice)
    path = cache.cache_path(twice, 3)
    path.parent.mkdir(parents=True, exist_ok=True)
    for wrong in (
        5,
        ("brakelab-derivation-1", "other.func", "builtins.dict", {"y": 0}),
        ("brakelab-derivation-1", f"{__name__}.twice", "builtins.dict", [1]),
    ):
        path.write_bytes(pickle.dumps(wrong))
        d.cache_clear()
        assert d(3) == {"y": 6}  # derived again, not the wrong object
    assert len(calls) == 3
    d.cache_clear()
    assert d(3) == {"y": 6} and len(calls) == 3  # the rewritten entry is used
    assert cache.load_entry(path, twice) == ({"y": 6},)
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no temporary files


# --- half-written output --------------------------------------------------------------------
def test_atomic_write_never_half_written(tmp_path):
    """A reader polling the file while it is rewritten sees one whole version or the
    other, never an empty or partial file (a plain open(..., "w") fails this at once)."""
    f = tmp_path / "report.json"
    a, b = b"A" * 400_000, b"B" * 300_000
    jsonio.atomic_write_bytes(f, a)
    seen, stop = set(), threading.Event()

    def read():
        while not stop.is_set():
            data = f.read_bytes()
            seen.add((len(data), data[:1]))

    t = threading.Thread(target=read)
    t.start()
    for k in range(60):
        jsonio.atomic_write_bytes(f, a if k % 2 else b)
    stop.set()
    t.join()
    assert seen <= {(len(a), b"A"), (len(b), b"B")}
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_atomic_write_disk_full(tmp_path, monkeypatch):
    import errno
    import os

    f = tmp_path / "x.csv"
    jsonio.atomic_write_text(f, "old\n")

    def full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputPathError, match=r"cannot write .*x.csv: No space left"):
        jsonio.atomic_write_text(f, "new\n")
    assert f.read_text() == "old\n"  # the old file intact
    assert [p.name for p in tmp_path.iterdir()] == ["x.csv"]  # no temporary left


def test_csv_written_whole(tmp_path, capsys):
    f = tmp_path / "run.csv"
    assert main(["simulate", "car-standard", "--csv", f]) == 0
    lines = f.read_text().splitlines()
    assert lines[0].startswith("t,X1,") and len(lines) > 100
    assert [p.name for p in tmp_path.iterdir()] == ["run.csv"]


def test_csv_rows_capped(tmp_path):
    import numpy as np

    from brakelab.simulate import SimResult

    r = SimResult({"t": np.arange(1000.0), "x": np.arange(1000.0) ** 2}, {})
    r.write_csv(tmp_path / "c.csv", max_rows=10)
    rows = (tmp_path / "c.csv").read_text().splitlines()
    assert len(rows) == 11 and rows[1] == "0,0" and rows[-1] == "999,998001"
