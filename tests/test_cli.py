"""The command line: exit status, one-line errors, JSON output."""

import json
import subprocess
import sys

import pytest

from brakelab.cli import main


def run(*args):
    p = subprocess.run(
        [sys.executable, "-m", "brakelab.cli", *args], capture_output=True, text=True, timeout=300
    )
    return p.returncode, p.stdout, p.stderr


def test_closed_form_json(capsys):
    assert main(["closed-form", "--case", "table3", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["parameters"]["J"] == pytest.approx(1.245)
    assert doc["results"]["t_B_lifting [s]"] < doc["results"]["t_B_lowering [s]"]


@pytest.mark.parametrize(
    "args, pattern",
    [
        (["--set", "J=0"], "parameter J = 0"),
        (["--set", "J=-2"], "parameter J = -2"),
        (["--set", "mu=0"], "parameter mu = 0"),
        (["--set", "mu=1.01"], "parameter mu = 1.01"),
        (["--case", "table5", "--set", "R_i=0.16"], "parameter R_i = 0.16 m"),
        (["--set", "R_d=150 kg"], "wrong dimension"),
        (["--set", "T_B=100"], "cannot hold the load"),
        (["--set", "nonsense=1"], "unknown parameter 'nonsense'"),
    ],
)
def test_bad_input_exit_2_one_line(capsys, args, pattern):
    assert main(["closed-form", *args]) == 2
    err = capsys.readouterr().err
    assert pattern in err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_parameter_file_errors(tmp_path, capsys):
    f = tmp_path / "p.toml"
    f.write_text("[parameters]\nR_d = 150\n")
    assert main(["closed-form", "--params", str(f)]) == 2
    assert "R_d = 150 (no unit)" in capsys.readouterr().err
    f.write_text("[parameters]\nbogus = '1 m'\n")
    assert main(["closed-form", "--params", str(f)]) == 2
    assert "unknown parameter 'bogus'" in capsys.readouterr().err
    f.write_text("[parameters\n")
    assert main(["closed-form", "--params", str(f)]) == 2
    assert "not valid TOML" in capsys.readouterr().err
    f.write_text('[parameters]\nR_d = "140 mm"\nmu = 0.4\n')
    assert main(["closed-form", "--params", str(f), "--json"]) == 0


def test_argparse_errors_exit_2():
    code, out, err = run("closed-form", "--case", "table9")
    assert code == 2 and "invalid choice" in err and err.count("\n") == 1


def test_reproduce_jobs_reaches_the_report(tmp_path, monkeypatch):
    import os

    from brakelab import cli
    from brakelab.report import build

    seen = []

    def fake_report(out, only=None, log=None, progress=None, jobs=1):
        seen.append(jobs)
        return {"claims": [], "summary": build.summary([])}

    monkeypatch.setattr(build, "write_report", fake_report)
    assert main(["reproduce", "--out", str(tmp_path), "--jobs", "3"]) == 0
    assert main(["reproduce", "--out", str(tmp_path), "--jobs=1"]) == 0
    assert main(["reproduce", "--out", str(tmp_path)]) == 0
    assert seen == [3, 1, min(2, os.cpu_count() or 1)] and cli.default_jobs() == seen[-1]
    assert (
        "--jobs N"
        in cli.build_parser()._subparsers._group_actions[0].choices["reproduce"].format_help()
    )
