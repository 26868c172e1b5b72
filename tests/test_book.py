"""The static book builds offline, fails on warnings, and references no remote resource.

The ``book`` fixture (one build per session) is in ``tests/conftest.py``; the browser
tests in ``tests/browser/`` open the same build."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REMOTE = re.compile(r"""<(script|link|img|iframe)[^>]+(src|href)=["'](https?:)?//""", re.I)


@pytest.mark.slow
def test_every_chapter_report_and_notation_built(book):
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        assert (book / "_generated" / "chapters" / f"{nb.stem}.html").is_file(), nb.stem
    assert (book / "_generated" / "reproduction" / "report.html").is_file()
    notation = (book / "_generated" / "notation.html").read_text()
    assert "T_B" in notation and "kg*m**2" in notation


@pytest.mark.slow
def test_no_remote_scripts_styles_or_images(book):
    for page in book.rglob("*.html"):
        hits = REMOTE.findall(page.read_text(encoding="utf-8"))
        assert not hits, f"{page.relative_to(book)} references a remote resource"


@pytest.mark.slow
def test_math_is_served_locally(book):
    page = (book / "_generated" / "chapters" / "B_closed_form.html").read_text()
    m = re.search(r'<script[^>]+src="([^"]*tex-chtml\.js)"', page)
    assert m, "MathJax is not loaded"
    assert (book / "_generated" / "chapters" / m.group(1)).resolve().is_file()
    assert "\\frac" in page or "\\(" in page or "$$" in page or "math notranslate" in page


@pytest.mark.slow
def test_images_exist(book):
    for page in book.rglob("*.html"):
        for src in re.findall(r'<img[^>]+src="([^"]+)"', page.read_text()):
            if src.startswith("data:"):
                continue
            assert (page.parent / src).resolve().is_file(), (page.name, src)


def test_frame_set_writes_frames_manifest_and_html(tmp_path, monkeypatch):
    import json

    import matplotlib.pyplot as plt

    from brakelab import frames

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path / "cache"))

    def fig(a, b):
        f, ax = plt.subplots(figsize=(2, 1.5))
        ax.plot([0, 1], [a, b])
        return f

    fs = frames.FrameSet(
        "T-test",
        "a test",
        fig,
        [frames.Slider("a", "a", [0, 1, 2]), frames.Slider("b", "b", [3, 4])],
    )
    m = frames.write_frames(fs, tmp_path / "out")
    files = sorted(p.name for p in (tmp_path / "out" / "T-test").glob("*.png"))
    assert files == sorted(frames.frame_file(i) for i, _ in fs.grid()) and len(files) == 6
    assert json.loads((tmp_path / "out" / "T-test" / "manifest.json").read_text()) == m
    again = frames.write_frames(fs, tmp_path / "out2")  # from the cache
    assert again == m
    html = frames.html(m, "_static/frames/T-test/")
    assert html.count('type="range"') == 2 and 'src="_static/frames/T-test/1-1.png"' in html


@pytest.mark.slow
def test_interactive_page_has_every_frame_set(book):
    from brakelab import frames

    page = (book / "interactive.html").read_text(encoding="utf-8")
    for name, fs in frames.registry().items():
        assert f'data-name="{name}"' in page, name
        assert (book / "_static" / "frames" / name / "manifest.json").is_file(), name
        assert len(list((book / "_static" / "frames" / name).glob("*.png"))) == fs.size


def _text(page: Path) -> str:
    """A page's rendered text: no scripts or styles, typeset math (MathJax's spans) out."""
    import html

    t = page.read_text(encoding="utf-8")
    t = re.sub(r"<(script|style)\b[^>]*>.*?</\1>", "", t, flags=re.S | re.I)
    t = re.sub(r'<(span|div) class="math[^"]*">.*?</\1>', "", t, flags=re.S)
    return html.unescape(re.sub(r"<[^>]+>", " ", t))


@pytest.mark.slow
def test_no_untypeset_math_nor_test_marker_on_any_page(book):
    """Every $...$ on a page is typeset (a caption rendered as CommonMark would show
    '$K_d$'), and no nbval marker (# NBVAL_IGNORE_OUTPUT) is left on any page."""
    pages = sorted(book.rglob("*.html"))
    assert len(pages) > 8
    for page in pages:
        text = _text(page)
        raw = re.findall(r"\$[^$\n]{1,120}\$", text)
        assert not raw, f"{page.relative_to(book)}: untypeset math {raw[:3]}"
        assert "NBVAL" not in text, f"{page.relative_to(book)}: a test marker is shown"


@pytest.mark.slow
def test_figures_show_picture_and_caption_once_without_their_code(book):
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        page = (book / "_generated" / "chapters" / f"{nb.stem}.html").read_text(encoding="utf-8")
        cells = re.findall(
            r'<div class="cell tag_figure:([^ "]+)[^"]*"[^>]*>(.*?)\n</div>\n</div>',
            page,
            flags=re.S,
        )
        tagged = [
            t
            for c in __import__("json").loads(nb.read_text())["cells"]
            for t in c.get("metadata", {}).get("tags", [])
            if t.startswith("figure:")
        ]
        assert len(cells) == len(tagged), nb.stem
        for tid, body in cells:
            assert "cell_input" not in body, f"{nb.stem}: {tid} shows its code"
            assert body.count("<img") == 1, f"{nb.stem}: {tid}"
            paper, rest = tid.split(".", 1)
            title = f"Fig. {rest.removeprefix('fig')} (paper {paper}).</strong>"
            assert page.count(title) == 1, f"{nb.stem}: {tid}'s caption is not there once"


@pytest.mark.slow
def test_report_page_typesets_its_formulas_and_writes_units_plainly(book):
    page = book / "_generated" / "reproduction" / "report.html"
    text = " ".join(_text(page).split())
    assert "Matrix([" not in text and "kg*m**2" not in text and "<wbr>" not in text
    assert "kg·m²" in text
    assert page.read_text(encoding="utf-8").count('class="math notranslate nohighlight"') > 20


@pytest.mark.slow
def test_developer_pages_apart_and_a_bibliography(book):
    index = (book / "index.html").read_text(encoding="utf-8")
    caps = re.findall(
        r'<p aria-level="2" class="caption" role="heading">'
        r'<span class="caption-text">([^<]+)</span>',
        index,
    )
    assert caps and caps[-1].startswith("Appendix"), caps
    tail = index[index.index(caps[-1]) :]
    assert "performance.html" in tail and "performance.html" not in index[: index.index(caps[-1])]
    bib = " ".join(_text(book / "bibliography.html").split())
    assert "Procedia Engineering 206 (2017) 1570–1576" in bib
    assert "10.1016/j.proeng.2017.10.679" in bib and "ISO 1219" in bib
    search = (book / "_static" / "file_search.js").read_text(encoding="utf-8")
    assert "SHOW_SEARCH_SUMMARY = false" in search and "127.0.0.1" in search


def _png(w, h) -> str:
    import base64
    import struct

    head = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + struct.pack(">II", w, h)
    return base64.b64encode(head + b"\0" * 40).decode()


def _cell(outputs, tags=(), source="x"):
    return {
        "cell_type": "code",
        "source": source,
        "metadata": {"tags": list(tags)},
        "outputs": outputs,
        "execution_count": 1,
    }


def test_book_notebook_hides_figure_code_markers_and_a_panels_twin():
    from brakelab.book import WIDGET_VIEW, book_notebook

    panel = {
        "output_type": "execute_result",
        "data": {
            WIDGET_VIEW: {"model_id": "m"},
            "image/png": _png(800, 480),
            "text/plain": "panel",
        },
    }
    static = {"output_type": "display_data", "data": {"image/png": _png(1011, 611)}}
    other = {"output_type": "display_data", "data": {"image/png": _png(500, 500)}}
    nb = {
        "cells": [
            _cell([static], tags=["figure:A.fig6a"], source="# NBVAL_IGNORE_OUTPUT\nfigure(...)"),
            _cell([static], source="# NBVAL_IGNORE_OUTPUT\nplots.compare(std, dif);"),
            {"cell_type": "markdown", "source": "With a kernel, move the sliders.", "metadata": {}},
            _cell([panel], source="explorer()"),
            _cell([other], source="plots.other();"),
            _cell([dict(panel)], source="drum_widget()"),
        ]
    }
    done = book_notebook(nb)
    c = nb["cells"]
    assert done == {"markers": 2, "figures": 1, "panels": 1, "links": 0}
    assert "remove-input" in c[0]["metadata"]["tags"] and "NBVAL" not in c[1]["source"]
    assert c[3]["outputs"] == []  # its twin (same shape) is beside it
    assert c[5]["outputs"] and c[1]["outputs"]  # no twin: a square figure is another one


def test_a_picture_under_another_heading_is_not_a_panels_twin():
    """The panel keeps its picture when the figure of its shape beside it belongs to the
    section before (a heading between them): else the static page shows no panel at all."""
    from brakelab.book import WIDGET_VIEW, book_notebook

    panel = {
        "output_type": "execute_result",
        "data": {
            WIDGET_VIEW: {"model_id": "m"},
            "image/png": _png(1011, 587),
            "text/plain": "panel",
        },
    }
    audit = {"output_type": "display_data", "data": {"image/png": _png(1000, 574)}}
    nb = {
        "cells": [
            _cell([audit], source="P.energy_audit(r3);"),
            {"cell_type": "markdown", "source": "## Try it\nThe sliders...", "metadata": {}},
            _cell([panel], source="drum_widget()"),
        ]
    }
    assert book_notebook(nb)["panels"] == 0
    assert nb["cells"][2]["outputs"] == [panel]
