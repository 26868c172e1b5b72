"""Shared fixtures and the two runs of the suite.

Plain ``pytest`` is the loop a developer runs in minutes: the unit tests and the
doctests. ``pytest --full`` (the README's test command, which ``.ci/run`` calls) runs the
whole suite: also the notebooks under nbval, the tests marked ``full`` (each says why it
is not in the loop: it builds the book, reproduces every claim, or takes minutes), the
tests that read the whole reproduction (fixture ``reproduction``) or the built book
(fixture ``book``), and the browser tests (``tests/browser/``, marker ``browser``).
Without ``--full`` those are deselected (listed as such in the summary), never skipped;
with it, a missing prerequisite (nbval, Chromium, Sphinx) is a failure.

The fixtures: a private derivation cache, no matplotlib figure left open, one
reproduction run shared by the tests that need the whole report (left in
``build/reproduction``, its caches in the session's cache, for ``.ci/run``'s
``reproduce --check``), and one build of the static book shared by the book tests and
the browser tests."""

import json
import os
import shutil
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


#: fixtures that make a test part of the full run only (the whole reproduction, the book)
FULL_FIXTURES = frozenset({"reproduction", "book"})


def pytest_addoption(parser):
    parser.addoption(
        "--full",
        action="store_true",
        help="the whole suite (the README's test command): also the notebooks "
        "under nbval, the book, the whole reproduction, the browser tests "
        "and the tests marked full",
    )


def pytest_configure(config):
    # tests never write into the user's cache; a session-local one keeps them fast
    os.environ.setdefault("BRAKELAB_CACHE", str(config.rootpath / ".cache" / "test-derivations"))
    # nor into the user's Jupyter data: the trust database brakelab lab signs into
    # (brakelab.classroom.trust), the notary's secret, runtime files
    os.environ.setdefault("JUPYTER_DATA_DIR", str(config.rootpath / ".cache" / "jupyter-data"))
    if config.getoption("--full"):
        if not config.pluginmanager.hasplugin("nbval"):
            raise pytest.UsageError(
                "--full runs the notebooks under nbval, which is not "
                "installed: pip install -e '.[test]'"
            )
        config.option.nbval = True


def full_only(item) -> bool:
    """Is ``item`` part of the full run only? (marked ``full`` or ``browser``, under
    ``tests/browser/``, or using a fixture of :data:`FULL_FIXTURES`)"""
    return bool(
        item.get_closest_marker("full")
        or item.get_closest_marker("browser")
        or "tests/browser/" in str(item.path).replace(os.sep, "/")
        or FULL_FIXTURES & set(getattr(item, "fixturenames", ()))
    )


def pytest_collection_modifyitems(config, items):
    if config.getoption("--full"):
        return
    drop = [it for it in items if full_only(it)]
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = [it for it in items if not full_only(it)]


def pytest_report_header(config):
    if config.getoption("--full"):
        return "brakelab: the whole suite (--full)"
    return (
        "brakelab: unit tests and doctests; the notebooks, the book, the whole "
        "reproduction and the browser tests run with --full"
    )


@pytest.fixture(scope="session")
def reproduction(request):
    """``brakelab reproduce --out build/reproduction --json`` run once, in the session's
    cache: (exit code, JSON, DIR, stderr). What it leaves (the report, and its caches
    under ``$BRAKELAB_CACHE``) is what ``.ci/run``'s ``reproduce --check`` reads again."""
    out = request.config.rootpath / "build" / "reproduction"
    if out.exists():
        shutil.rmtree(out)  # no file left from an earlier run passes for this one's
    p = subprocess.run(
        [sys.executable, "-m", "brakelab.cli", "reproduce", "--out", str(out), "--json"],
        capture_output=True,
        text=True,
        timeout=1800,
    )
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
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "sphinx",
            "-W",
            "--keep-going",
            "-b",
            "html",
            "-d",
            str(out / "doctrees"),
            str(root / "book"),
            str(out / "html"),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=1800,
    )
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return out / "html"
