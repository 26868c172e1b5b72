"""The box every slider panel returns: live with a kernel, a picture without one.

A notebook stores a widget's output as a reference to a widget model; opened without a
kernel (or untrusted), JupyterLab and the static book cannot draw it and fall back to
its ``text/plain`` (``HBox(children=(VBox(children=(FloatSlider(...``). :class:`Panel`
adds the figure it shows as ``image/png`` to its display data, so every viewer that
cannot run the widget shows the panel's last figure instead, and a sentence as text.

:func:`timing_note` formats the split of one slider move (solve, redraw, draw,
encode, in ms); the panels print it under the figure and the browser benchmark reads
it there (``tests/browser/test_browser_lab.py``).
"""

from __future__ import annotations

import base64

import ipywidgets as W

#: what a viewer without a kernel shows as text under (or instead of) the figure
STATIC_TEXT = ("brakelab slider panel: the figure at the sliders' start values; run the "
               "notebook with a kernel to move the sliders")


class Panel(W.VBox):
    """A VBox whose display data carry ``image/png`` of its kept figure (see module)."""

    def __init__(self, children, kept, **kw):
        super().__init__(children, **kw)
        self._kept = kept

    def _repr_mimebundle_(self, **kwargs):
        data = super()._repr_mimebundle_(**kwargs)
        if data is None:
            return None
        png = getattr(self._kept, "last", None)
        if png:
            data["image/png"] = base64.b64encode(png).decode("ascii")
        data["text/plain"] = STATIC_TEXT
        return data


def timing_note(solve: float, kept) -> str:
    """``(solve 12 ms, redraw 3 ms, draw 25 ms, encode 4 ms)`` for one slider move [s in]."""
    t = getattr(kept, "timings", {})
    parts = [f"solve {1000 * solve:.0f} ms"]
    parts += [f"{k} {1000 * t[k]:.0f} ms" for k in ("redraw", "draw", "encode") if k in t]
    return "(" + ", ".join(parts) + ")"
