"""The two runs of the suite (tests/conftest.py): plain ``pytest`` collects no notebook and
no browser test, and runs no test that needs the whole reproduction or the book;
``pytest --full`` collects them all."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: where the full-run-only tests are: the notebooks, the browser tests, the book's tests
PLACES = ["notebooks", "tests/browser", "tests/test_book.py"]


def _collected(*opts) -> list[str]:
    p = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", *opts, *PLACES],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=600,
    )
    assert p.returncode in (0, 5), p.stdout[-2000:] + p.stderr[-2000:]  # 5: none selected
    return [x for x in p.stdout.splitlines() if "::" in x]


def test_plain_run_collects_no_notebook_browser_or_book_build_test():
    # the book's own unit tests (frames, the build-time notebook changes) stay; the tests
    # that read the built book go
    assert _collected() == [
        "tests/test_book.py::test_frame_set_writes_frames_manifest_and_html",
        "tests/test_book.py::test_book_notebook_hides_figure_code_markers_and_a_panels_twin",
        "tests/test_book.py::test_a_picture_under_another_heading_is_not_a_panels_twin",
    ]


# full run only: a second pytest process collecting the notebooks under nbval (~20 s under
# load); the loop keeps its own half above, and the full run is the one this test is about
@pytest.mark.full
def test_full_run_collects_them():
    items = _collected("--full")
    assert any(x.startswith("notebooks/") and ".ipynb::Cell" in x for x in items)
    assert any(x.startswith("tests/browser/") for x in items)
    assert any(x.startswith("tests/test_book.py::") for x in items)
