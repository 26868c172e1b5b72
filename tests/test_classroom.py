"""Classroom set-up: the student workspace, ``brakelab lab --dry-run``, ``check-params``."""

import json
import subprocess
import sys
from pathlib import Path

from brakelab import classroom
from brakelab.cli import main

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def test_workspace_copies_keeps_and_resets(tmp_path):
    ws = tmp_path / "ws"
    done = classroom.prepare_workspace(ws)
    assert sorted(done["copied"]) == sorted(p.name for p in NOTEBOOKS)
    nb = ws / NOTEBOOKS[0].name
    nb.write_text("a student's work")
    again = classroom.prepare_workspace(ws)
    assert nb.read_text() == "a student's work" and not again["copied"]
    reset = classroom.prepare_workspace(ws, reset=True)
    assert reset["restored"] == [nb.name]
    assert nb.read_bytes() == NOTEBOOKS[0].read_bytes()
    backup = Path(reset["backup"]) / nb.name
    assert backup.read_text() == "a student's work"
    for p in NOTEBOOKS:
        assert (ROOT / "notebooks" / p.name).read_bytes() == p.read_bytes()


def test_workspace_copies_are_trusted_and_a_students_file_is_not_signed(tmp_path, monkeypatch):
    """JupyterLab runs a notebook's stored HTML/JavaScript (the drum chapter's animation)
    only if the notebook is trusted: the workspace's pristine copies are signed into the
    Jupyter trust database; a student's changed file is not."""
    import nbformat
    from nbformat.sign import NotebookNotary

    monkeypatch.setenv("JUPYTER_DATA_DIR", str(tmp_path / "jupyter"))
    ws = tmp_path / "ws"
    student = ws / NOTEBOOKS[0].name
    student.parent.mkdir()
    nb = nbformat.read(str(NOTEBOOKS[0]), as_version=4)
    nb.cells[0].source += "\n\nMy notes."
    nbformat.write(nb, str(student))
    done = classroom.prepare_workspace(ws)
    assert done["kept"] == [student.name]
    for p in NOTEBOOKS[1:]:
        assert classroom.is_trusted(ws / p.name), p.name
    assert not classroom.is_trusted(student)
    # the check is the one JupyterLab makes: its own notary, its own database
    assert NotebookNotary().check_signature(nbformat.read(str(ws / NOTEBOOKS[1].name), 4))
    assert (tmp_path / "jupyter" / "nbsignatures.db").is_file()
    classroom.prepare_workspace(ws, reset=True)  # the pristine copy back, trusted
    assert classroom.is_trusted(student)


def test_lab_dry_run_changes_nothing(tmp_path, capsys):
    ws = tmp_path / "class"
    assert main(["lab", "--dir", str(ws), "--port", "8899", "--no-browser", "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert "would run:" in out and "-m jupyterlab" in out
    assert "--ServerApp.ip=127.0.0.1" in out and "--ServerApp.port=8899" in out
    assert "--no-browser" in out and str(ws.resolve()) in out
    assert f"the {len(NOTEBOOKS)} chapters of {ROOT / 'notebooks'}" in out
    assert not ws.exists()
    main(["lab", "--dir", str(ws), "--reset", "--dry-run"])
    assert "reset" in capsys.readouterr().out


def test_check_params_ok_and_errors(tmp_path, capsys):
    ok = tmp_path / "mine.toml"
    ok.write_text('[parameters]\nJ = "2 kg*m**2"\nmu = 0.4\nR_o = "150 mm"\n')
    assert main(["check-params", str(ok)]) == 0
    assert "ok for closed-form" in capsys.readouterr().out
    bad = tmp_path / "bad.toml"
    bad.write_text("[parameters]\nmu = 1.5\n")
    assert main(["check-params", str(bad), "--model", "closed-form"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "mu = 1.5" in err and "0 < mu <= 1" in err
    nounit = tmp_path / "nounit.toml"
    nounit.write_text("[parameters]\nR_o = 150\n")
    assert main(["check-params", str(nounit)]) == 2
    assert "R_o" in capsys.readouterr().err
    assert main(["check-params", str(ok), "--model", "no-such"]) == 2
    assert "unknown model" in capsys.readouterr().err
    # the same message as the CLI that uses the file
    p = subprocess.run(
        [sys.executable, "-m", "brakelab.cli", "closed-form", "--params", str(bad)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and "mu = 1.5" in p.stderr and "0 < mu <= 1" in p.stderr


def test_check_file_from_a_notebook(tmp_path, capsys):
    f = tmp_path / "p.toml"
    f.write_text('[parameters]\nomega = "73.3 1/s"\n')
    assert classroom.check_file(f) is True
    assert capsys.readouterr().out.startswith("p.toml: ok for ")
    f.write_text('[parameters]\nomega = "73.3 m"\n')
    assert classroom.check_file(f, "closed-form") is False
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and "error" in out and "omega" in out


# --- JupyterLab without its news pop-up; the workspace out of git ---------------------------
ANNOUNCEMENTS = "@jupyterlab/apputils-extension:announcements"
NOTIFICATION = "@jupyterlab/apputils-extension:notification"


def test_lab_runs_with_brakelab_settings(tmp_path):
    cmd = classroom.lab_command(tmp_path, open_browser=False)
    assert f"--LabApp.app_settings_dir={classroom.LAB_SETTINGS}" in cmd
    assert "--LabApp.news_url=None" in cmd
    page = json.loads((classroom.LAB_SETTINGS / "page_config.json").read_text())
    assert ANNOUNCEMENTS in page["disabledExtensions"]


def test_lab_settings_fit_the_installed_jupyterlab():
    """The plugin disabled and the settings overridden exist in this JupyterLab: a rename
    in a new JupyterLab fails here instead of bringing the pop-up back silently."""
    import jupyterlab

    lab = Path(jupyterlab.__file__).parent
    schema = json.loads(
        (lab / "schemas" / "@jupyterlab" / "apputils-extension" / "notification.json").read_text()
    )
    overrides = json.loads((classroom.LAB_SETTINGS / "overrides.json").read_text())
    for key, value in overrides[NOTIFICATION].items():
        prop = schema["properties"][key]
        allowed = [c["const"] for c in prop.get("oneOf", [])] or [True, False]
        assert value in allowed, (key, value, allowed)
    assert overrides[NOTIFICATION]["fetchNews"] == "false"  # "Never"
    assert overrides[NOTIFICATION]["checkForUpdates"] is False
    # the announcements plugin (the one that asks about news) is part of the built app
    built = "".join(p.read_text(errors="ignore") for p in (lab / "static").glob("*.js"))
    assert f'"{ANNOUNCEMENTS}"' in built


def test_workspace_is_ignored_by_git():
    import fnmatch

    patterns = [
        ln.strip()
        for ln in (ROOT / ".gitignore").read_text().splitlines()
        if ln.strip() and not ln.startswith("#")
    ]
    ws = classroom.DEFAULT_WORKSPACE
    assert any(fnmatch.fnmatch(f"{ws}/", p) or p.rstrip("/") == ws for p in patterns)
