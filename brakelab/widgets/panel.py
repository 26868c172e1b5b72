"""The box every slider panel returns: live with a kernel, a picture without one; the
view that sends a kept figure's frames to the browser.

A notebook stores a widget's output as a reference to a widget model; opened without a
kernel (or untrusted), JupyterLab and the static book cannot draw it and fall back to
its ``text/plain`` (``HBox(children=(VBox(children=(FloatSlider(...``). :class:`Panel`
adds the figure it shows as ``image/png`` to its display data, so every viewer that
cannot run the widget shows the panel's last figure instead, and a sentence as text.

:func:`timing_note` formats the split of one slider move (solve, redraw, draw,
encode, in ms); :func:`hidden_timing` wraps it in an element a reader does not see
(class :data:`TIMING_CLASS`, ``hidden``): the panels put it in their message, where the
browser benchmark reads it (``tests/browser/test_browser_lab.py``); the student reads
the braking numbers only. :class:`FigureView` shows a kept
figure as one image or as tiles of which a move sends only those that changed.
"""

from __future__ import annotations

import base64

import ipywidgets as W

#: what a viewer without a kernel shows as text under (or instead of) the figure
STATIC_TEXT = (
    "brakelab slider panel: the figure at the sliders' start values; run the "
    "notebook with a kernel to move the sliders"
)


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


class FigureView:
    """The widget that shows a kept figure (:class:`brakelab.plots.kept.KeptFigure`).

    By default one ``ipywidgets.Image`` gets the whole frame each move. With
    ``grid=(rows, cols)`` (a figure of that many axes) the frame is cut into one tile per
    axes (:meth:`~brakelab.plots.kept.KeptFigure.tile_boxes`), shown as images side by
    side in a grid at their pixel size, and a move sends only the tiles whose pixels
    changed: a slider that moves one panel of four encodes, sends and decodes a quarter
    of the figure. Call :meth:`show` with the figure's data; :attr:`widget` is what the
    panel lays out.
    """

    def __init__(self, kept, grid: tuple[int, int] | None = None):
        self.kept, self.grid = kept, grid
        self.images: list = []
        self.boxes: list | None = None
        self.widget = W.Image(format="png") if grid is None else W.GridBox([])

    def show(self, *data) -> None:
        """Draw ``data`` into the kept figure and send what changed to the browser."""
        self.kept.draw(*data)
        if self.grid is None:
            self.widget.value = self.kept.encode()
            return
        if self.boxes is None:
            self._make_tiles()
        for k, png in self.kept.encode_tiles(self.boxes):
            self.images[k].value = png  # on its way while the next is encoded

    def _make_tiles(self) -> None:
        self.boxes = self.kept.tile_boxes(*self.grid)
        rows, cols = self.grid
        heights = [
            self.boxes[i * cols][0].stop - self.boxes[i * cols][0].start for i in range(rows)
        ]
        widths = [b[1].stop - b[1].start for b in self.boxes[:cols]]
        self.images = [
            W.Image(
                format="png",
                layout=W.Layout(
                    width=f"{b[1].stop - b[1].start}px",
                    height=f"{b[0].stop - b[0].start}px",
                    margin="0",
                    padding="0",
                    object_fit="fill",
                ),
            )
            for b in self.boxes
        ]
        self.widget.children = self.images
        self.widget.layout = W.Layout(
            grid_template_columns=" ".join(f"{x}px" for x in widths),
            grid_template_rows=" ".join(f"{y}px" for y in heights),
            grid_gap="0px",
            width=f"{sum(widths)}px",
            height=f"{sum(heights)}px",
            margin="0",
            padding="0",
        )


def timing_note(solve: float, kept) -> str:
    """``(solve 12 ms, redraw 3 ms, draw 25 ms, encode 4 ms)`` for one slider move [s in]."""
    t = getattr(kept, "timings", {})
    parts = [f"solve {1000 * solve:.0f} ms"]
    parts += [f"{k} {1000 * t[k]:.0f} ms" for k in ("redraw", "draw", "encode") if k in t]
    return "(" + ", ".join(parts) + ")"


#: the HTML class of the hidden element that holds a move's timings
TIMING_CLASS = "brakelab-timing"


def hidden_timing(solve: float, kept) -> str:
    """:func:`timing_note` in a hidden element (for the benchmark, not the reader)."""
    return f'<span class="{TIMING_CLASS}" hidden>{timing_note(solve, kept)}</span>'
