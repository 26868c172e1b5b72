"""A plain install carries the chapters: the wheel holds the notebooks, and ``brakelab
lab`` prepares a workspace from an installed wheel as it does from a clone.

Offline: the wheel is built without build isolation (hatchling from the test
environment) and installed with ``--no-index --no-deps`` into a fresh venv that sees the
test environment's packages through a ``.pth`` line (its editable brakelab is not on
that path: a ``.pth`` line adds a folder without running the ``.pth`` files in it)."""

import json
import os
import site
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _run(cmd, **kw):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
    assert p.returncode == 0, f"{cmd}: exit {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}"
    return p.stdout


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    dist = tmp_path_factory.mktemp("dist")
    _run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "--no-index",
            "-q",
            "-w",
            dist,
            ROOT,
        ]
    )
    (whl,) = dist.glob("brakelab-*.whl")
    return whl


@pytest.mark.slow
def test_wheel_holds_the_chapters_data_and_lab_settings(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for nb in NOTEBOOKS:
        assert f"brakelab/_notebooks/{nb.name}" in names, nb.name
        assert zipfile.ZipFile(wheel).read(f"brakelab/_notebooks/{nb.name}") == nb.read_bytes()
    assert "brakelab/_data/targets.toml" in names
    assert "brakelab/lab_settings/page_config.json" in names


@pytest.mark.slow
def test_lab_prepares_a_trusted_workspace_from_an_installed_wheel(wheel, tmp_path):
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", venv])
    py = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    purelib = Path(
        _run(
            [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], cwd=tmp_path
        ).strip()
    )
    deps = [
        p for p in site.getsitepackages() + [sysconfig.get_paths()["purelib"]] if Path(p).is_dir()
    ]
    (purelib / "test_deps.pth").write_text("\n".join(dict.fromkeys(deps)) + "\n")
    _run(
        [
            sys.executable,
            "-m",
            "pip",
            "--python",
            py,
            "install",
            "-q",
            "--no-index",
            "--no-deps",
            wheel,
        ]
    )
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["JUPYTER_DATA_DIR"] = str(tmp_path / "jupyter")
    ws = tmp_path / "class"
    brakelab = venv / ("Scripts/brakelab.exe" if os.name == "nt" else "bin/brakelab")
    dry = _run([brakelab, "lab", "--dir", ws, "--dry-run"], cwd=tmp_path, env=env)
    packaged = purelib / "brakelab" / "_notebooks"
    assert f"the {len(NOTEBOOKS)} chapters of {packaged}" in dry, dry
    assert not ws.exists()
    script = (
        "import json, brakelab, brakelab.classroom as c; "
        f"d = c.prepare_workspace({str(ws)!r}); "
        f"print(json.dumps([brakelab.__file__, d['copied'], "
        f"[c.is_trusted(c.Path({str(ws)!r}) / n) for n in d['copied']]]))"
    )
    where, copied, trusted = json.loads(_run([py, "-c", script], cwd=tmp_path, env=env))
    assert Path(where).is_relative_to(purelib), where  # the wheel's brakelab, not the clone's
    assert sorted(copied) == [nb.name for nb in NOTEBOOKS]
    for nb in NOTEBOOKS:
        assert (ws / nb.name).read_bytes() == nb.read_bytes(), nb.name
    assert all(trusted) and len(trusted) == len(NOTEBOOKS)
