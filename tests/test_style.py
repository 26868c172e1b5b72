"""One formatter and one linter over the whole tree: ``ruff format`` and ``ruff check``
with the settings of ``pyproject.toml`` ([tool.ruff]), the package, the tests, the
benchmarks, the tools, the book's configuration and the notebooks' code cells alike.

ruff's version is pinned in the ``test`` extra: a formatter's output may change between
its releases, and a check that moves with the installed version would fail a clean tree.
"""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _ruff(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ruff", *args, "."],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_every_file_is_formatted():
    p = _ruff("format", "--check")
    # exit 1 lists the files `ruff format` would change; 2 is ruff's own error
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]


def test_every_file_lints_clean():
    p = _ruff("check", "--output-format", "concise")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]
