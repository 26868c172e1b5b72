"""Pages of the book that are made, not written: chapters, report, notation, and the
precomputed frames of the static sliders.

:func:`prepare` is called by ``book/conf.py`` before Sphinx reads the sources; this
module is also a Sphinx extension (``extensions = [..., "brakelab.book"]``) giving the
``frames`` directive::

    ```{frames} B-closed-*
    ```

which places every frame set whose name matches the pattern (see
:mod:`brakelab.frames`): the figure and its sliders, working without a kernel.
"""

from __future__ import annotations

import importlib
import json
import os
import pkgutil
import re
import shutil
from pathlib import Path


def notation_markdown() -> str:
    """The notation page: symbol, code name, unit and meaning, for both papers."""
    from brakelab import symbolic
    from brakelab.symbolic.notation import entries

    for m in pkgutil.iter_modules(symbolic.__path__):
        importlib.import_module(f"{symbolic.__name__}.{m.name}")
    lines = [
        "# Notation",
        "",
        "Every symbol of the symbolic layer: how the paper writes it, its name in "
        "brakelab's code (function arguments, parameter files, `--set NAME=VALUE`), "
        "its SI unit and its meaning. Generated from the symbol registry "
        "(`brakelab.symbolic.notation`).",
        "",
    ]
    for paper, title in (
        ("A", "Paper A — differential braking device"),
        ("B", "Paper B — crane drum and disc brakes"),
    ):
        es = [e for e in entries() if e.paper in (paper, "both")]
        if not es:
            continue
        lines += [f"## {title}", "", "| symbol | code name | unit | meaning |", "|---|---|---|---|"]
        for e in es:
            unit = "–" if e.unit in ("1", "") else f"`{e.unit}`"
            lines.append(
                f"| ${e.latex}$ | `{e.name}` | {unit} | {e.description.replace('|', '/')} |"
            )
        lines.append("")
    return "\n".join(lines) + "\n"


#: a stylesheet from a CDN in an HTML output (matplotlib's JS animations link Font Awesome 4);
#: the book is offline and its theme bundles Font Awesome, so the link is dropped
_REMOTE_CSS = re.compile(r"""<link\b[^>]*\bhref=["'](?:https?:)?//[^"']*["'][^>]*>""", re.I)
#: a test marker line in a code cell (``# NBVAL_IGNORE_OUTPUT``, ``# NBVAL_SKIP``, ...): it
#: is for nbval, not for a reader
_MARKER = re.compile(r"^[ \t]*#[ \t]*NBVAL_[A-Z_]*[^\n]*(\n|$)", re.M)
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
#: the tag myst-nb reads to show a cell's output without its code
REMOVE_INPUT = "remove-input"


def _source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _png_aspect(b64) -> float | None:
    """Width / height of a base64 PNG (from its header), None if it is not one."""
    import base64
    import struct

    head = base64.b64decode("".join(b64)[:48] if isinstance(b64, list) else b64[:48])
    if head[:8] != b"\x89PNG\r\n\x1a\n" or len(head) < 24:
        return None
    w, h = struct.unpack(">II", head[16:24])
    return w / h if h else None


def _static_image(cell) -> float | None:
    """The aspect of the picture a code cell stores (no widget among its outputs), or None."""
    outs = cell.get("outputs", [])
    if any(WIDGET_VIEW in o.get("data", {}) for o in outs):
        return None
    for o in outs:
        png = o.get("data", {}).get("image/png")
        if png:
            return _png_aspect(png)
    return None


def _heading_between(cells, i: int, j: int) -> bool:
    """Is there a Markdown heading among the cells strictly between ``i`` and ``j``?"""
    lo, hi = sorted((i, j))
    return any(
        c.get("cell_type") == "markdown" and re.search(r"^#{1,6} ", _source(c), flags=re.M)
        for c in cells[lo + 1 : hi]
    )


def _drop_widget_twins(cells) -> int:
    """Drop a slider panel's stored output where a neighbouring cell shows its view.

    A panel's display data carry its figure at the sliders' start values as ``image/png``
    (``brakelab.widgets.panel.Panel``), which a page without a kernel shows. Where the
    nearest code cell before or after the panel stores a static picture of the same shape
    (aspect within 5 %: the same figure at the paper's values, drawn for a reader without
    a kernel), the page would show that figure twice in a row; the panel's copy is
    dropped, the static one kept. A picture under another heading is another section's
    figure, not the panel's twin (the drum chapter's energy audit, of about the panel's
    shape, ends the section before *Try it*). Returns how many panels' outputs were
    dropped.
    """
    code = [i for i, c in enumerate(cells) if c.get("cell_type") == "code"]
    n = 0
    for k, i in enumerate(code):
        outs = cells[i].get("outputs", [])
        panel = [o for o in outs if WIDGET_VIEW in o.get("data", {})]
        if not panel:
            continue
        aspect = next(
            (_png_aspect(o["data"]["image/png"]) for o in panel if o["data"].get("image/png")), None
        )
        if aspect is None:
            continue
        near = [code[j] for j in (k - 1, k + 1) if 0 <= j < len(code)]
        near = [j for j in near if not _heading_between(cells, i, j)]
        if any((a := _static_image(cells[j])) and abs(a / aspect - 1) < 0.05 for j in near):
            cells[i]["outputs"] = [o for o in outs if o not in panel]
            n += 1
    return n


def book_notebook(nb: dict) -> dict:
    """Make a stored notebook (parsed JSON) a page that reads clean; in place.

    - test markers (``# NBVAL_...`` lines) are taken out of every code cell;
    - a figure's cell (tagged ``figure:ID``, :func:`brakelab.plots.show.figure`) shows
      its picture and caption, not its code (tag ``remove-input``): the caption is
      written once, under the picture;
    - a slider panel's stored picture is dropped where the cell beside it shows the same
      figure (:func:`_drop_widget_twins`);
    - remote stylesheets are dropped from HTML outputs (:data:`_REMOTE_CSS`).

    Returns the counts of what was changed.
    """
    done = {"markers": 0, "figures": 0, "panels": 0, "links": 0}
    cells = nb.get("cells", [])
    for cell in cells:
        if cell.get("cell_type") != "code":
            continue
        src, k = _MARKER.subn("", _source(cell))
        if k:
            cell["source"] = src
            done["markers"] += k
        tags = cell.setdefault("metadata", {}).setdefault("tags", [])
        if any(t.startswith("figure:") for t in tags) and REMOVE_INPUT not in tags:
            tags.append(REMOVE_INPUT)
            done["figures"] += 1
        for out in cell.get("outputs", []):
            html = out.get("data", {}).get("text/html")
            if html is None:
                continue
            joined = "".join(html) if isinstance(html, list) else html
            cleaned, k = _REMOTE_CSS.subn("", joined)
            if k:
                out["data"]["text/html"] = cleaned
                done["links"] += k
    done["panels"] = _drop_widget_twins(cells)
    return done


def copy_chapter(src: Path, dest: Path) -> dict:
    """Copy a notebook for the book, made to read clean (:func:`book_notebook`).

    Returns the counts of what was changed (the repository's notebook is not changed).
    """
    nb = json.loads(Path(src).read_text(encoding="utf-8"))
    done = book_notebook(nb)
    Path(dest).write_text(json.dumps(nb, indent=1, ensure_ascii=False), encoding="utf-8")
    return done


def prepare(out: Path, notebooks: Path) -> None:
    """Fill ``out`` with the chapters (:func:`copy_chapter`), the reproduction report (its
    page written in the book's style from ``report.json``) and the notation page."""
    from brakelab.report.build import write_markdown, write_report

    out = Path(out)
    if out.exists():
        shutil.rmtree(out)
    (out / "chapters").mkdir(parents=True)
    for nb in sorted(Path(notebooks).glob("*.ipynb")):
        copy_chapter(nb, out / "chapters" / nb.name)
    ready = os.environ.get("BRAKELAB_REPORT_DIR")
    if ready and (Path(ready) / "report.json").is_file():
        shutil.copytree(ready, out / "reproduction")  # a report made moments ago
    else:
        write_report(out / "reproduction")
    # the book's page of the report: its notes' formulas typeset (report.md is for editors)
    rows = json.loads((out / "reproduction" / "report.json").read_text(encoding="utf-8"))
    write_markdown(
        rows["claims"],
        out / "reproduction" / "report.md",
        tensions=rows.get("summary", {}).get("tensions"),
        style="book",
    )
    (out / "notation.md").write_text(notation_markdown(), encoding="utf-8")
    write_frame_sets(out / "static" / "frames")


def write_frame_sets(out: Path, log=print) -> list[dict]:
    """Draw every registered frame set into ``out`` (cached; see :mod:`brakelab.frames`)."""
    from brakelab import frames

    return frames.write_all(Path(out), log=lambda m: log(f"brakelab.book: {m}"))


def _frames_directive():
    import fnmatch
    import json

    from docutils import nodes
    from sphinx.util.docutils import SphinxDirective

    from brakelab import frames

    class Frames(SphinxDirective):
        """``{frames} PATTERN``: the precomputed frame sets whose name matches PATTERN."""

        required_arguments = 1
        has_content = False

        def run(self):
            pattern = self.arguments[0]
            root = Path(self.env.srcdir) / "_generated" / "static" / "frames"
            found = []
            for m in sorted(root.glob("*/manifest.json")):
                man = json.loads(m.read_text(encoding="utf-8"))
                if fnmatch.fnmatchcase(man["name"], pattern):
                    self.env.note_dependency(str(m))
                    found.append(man)
            if not found:
                return [
                    nodes.paragraph(
                        text="(No precomputed figure for this chapter yet: "
                        "its code is still being written.)"
                    )
                ]
            up = "../" * self.env.docname.count("/")
            html = "\n".join(
                frames.html(man, f"{up}_static/frames/{man['name']}/") for man in found
            )
            return [nodes.raw("", html, format="html")]

    return Frames


def setup(app):
    """Sphinx extension: the ``frames`` directive."""
    app.add_directive("frames", _frames_directive())
    return {"parallel_read_safe": True, "parallel_write_safe": True}
