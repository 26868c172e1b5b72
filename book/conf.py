"""Sphinx configuration of the brakelab book (offline: no theme, script or font fetched).

Before the build, this file gathers the pages that are made, not written:
the notebooks (copied from ../notebooks with their stored outputs), the
reproduction report (``brakelab.report.build.write_report``), the notation page
(from the symbol registry) and the precomputed frames of the static sliders
(``brakelab.frames``, placed by the ``frames`` directive of ``brakelab.book``).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from brakelab.book import prepare  # noqa: E402

prepare(HERE / "_generated", ROOT / "notebooks")

project = "brakelab"
author = "the brakelab engineers"
copyright = "2026, the brakelab engineers"
release = "0.1.0"

extensions = ["myst_nb", "sphinx-mathjax-offline", "brakelab.book"]
exclude_patterns = ["_build", "**.ipynb_checkpoints", "README.md"]
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"

# notebooks are shown with the outputs stored in them (nbval keeps those current)
nb_execution_mode = "off"
nb_ipywidgets_js = {}  # no widget manager from a CDN
# with no widget manager a stored widget view renders as nothing: the slider panels carry
# their figure as image/png beside the view, and the static page shows that instead
nb_mime_priority_overrides = [("html", "application/vnd.jupyter.widget-view+json", None)]
nb_output_stderr = "remove"
# a figure's caption is a Markdown output (brakelab.plots.show.figure) with $...$ math:
# rendered as MyST (with the extensions below), not CommonMark, so its formulas are typeset
nb_render_markdown_format = "myst"
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
suppress_warnings = ["mystnb.unknown_mime_type"]

html_theme = "sphinx_book_theme"
html_title = "brakelab"
html_static_path = ["_static", "_generated/static"]  # + the precomputed frames
html_js_files = ["frames.js", "file_search.js"]
html_css_files = ["frames.css", "book.css"]
html_theme_options = {
    "use_download_button": False,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "show_toc_level": 2,
}
# the theme's start-up script reads this; left empty it logs "Got invalid theme mode" as a
# console error on every page
html_context = {"default_mode": "light"}
html_last_updated_fmt = None
