"""Shared fixtures: a private derivation cache, no matplotlib figure left open, one
reproduction run shared by the tests that need the whole report, and one build of the
static book shared by the book tests and the browser tests."""

import json
import os
import subprocess
import sys
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")


@pytest.fixture(autouse=True)
def _close_figures():
    import matplotlib.pyplot as plt

    before = set(plt.get_fignums())
    yield
    for n in set(plt.get_fignums()) - before:
        plt.close(n)


def pytest_configure(config):
    # tests never write into the user's cache; a session-local one keeps them fast
    os.environ.setdefault("BRAKELAB_CACHE", str(config.rootpath / ".cache" / "test-derivations"))
    # nor into the user's Jupyter data: the trust database brakelab lab signs into
    # (brakelab.classroom.trust), the notary's secret, runtime files
    os.environ.setdefault("JUPYTER_DATA_DIR", str(config.rootpath / ".cache" / "jupyter-data"))


@pytest.fixture(scope="session")
def reproduction(tmp_path_factory):
    """``brakelab reproduce --out DIR --json`` run once: (exit code, JSON, DIR)."""
    out = tmp_path_factory.mktemp("reproduction")
    p = subprocess.run([sys.executable, "-m", "brakelab.cli", "reproduce", "--out", str(out),
                        "--json"], capture_output=True, text=True, timeout=1800)
    return p.returncode, json.loads(p.stdout), out, p.stderr


@pytest.fixture(scope="session")
def book(tmp_path_factory, request):
    """The static book built once (``sphinx-build -W``, offline): its ``html`` folder.

    ``BRAKELAB_BOOK_HTML=DIR`` tests an existing build instead (to iterate on the
    browser tests without rebuilding).
    """
    ready = os.environ.get("BRAKELAB_BOOK_HTML")
    if ready:
        return Path(ready)
    reproduction = request.getfixturevalue("reproduction")
    out = tmp_path_factory.mktemp("book")
    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, BRAKELAB_REPORT_DIR=str(reproduction[2]))
    p = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html",
                        "-d", str(out / "doctrees"), str(root / "book"), str(out / "html")],
                       capture_output=True, text=True, env=env, timeout=1800)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return out / "html"
