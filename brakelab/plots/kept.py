"""A figure kept by a slider panel: made once, its data updated on every move.

Making a matplotlib figure and laying it out costs more than the simulations behind a
slider; :class:`KeptFigure` pays that once. The layout of the first draw is kept, the
figure has its own Agg canvas at the panel's resolution (no re-layout, no second canvas
per frame as ``savefig`` makes). Each frame draws only what changed:

- each axes' background (frame, ticks, labels, titles; everything but its curves,
  filled areas, patches and legend) is drawn alone once, as a layer of pixels; the
  kept background is the layers composed in drawing order. A frame whose axes keep
  their limits, scales and texts draws only the curves over it (blitting) and puts
  the legends' kept pixels over them;
- an axes whose limits or texts changed has its layer drawn anew and the background
  composed again where the old or the new layer lies (a 2 x 2 panel whose one axes
  rescales costs about a quarter of a full draw); its axis labels and title stay
  where the first draw put them, so matplotlib does not measure every tick label
  again to place them (the layout is kept anyway);
- the frame is encoded as a PNG by :func:`png_bytes` (no filter, zlib level 1: a
  2 x 2 panel in under 10 ms, several times faster than ``savefig``).

:attr:`KeptFigure.timings` holds the split of the last frame: ``redraw`` (new data
into the artists), ``draw`` (Agg) and ``encode`` (PNG), in seconds;
:attr:`KeptFigure.mode` says how it was drawn (``"blit"``, ``"axes"``, ``"full"``).
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Callable

#: zlib level of the panels' PNGs: 1 is several times faster than the default 6 for
#: about the same size on plots (large white areas), which the local kernel-to-browser
#: link carries in well under 1 ms
PNG_LEVEL = 1


def png_bytes(rgb, level: int = PNG_LEVEL) -> bytes:
    """PNG bytes of an ``(h, w, 3)`` uint8 RGB array: 8-bit truecolour, filter type 0
    on every row, one zlib stream at ``level``.

    Plots are mostly flat colour: without PNG's per-row filters (which Pillow tries
    row by row) zlib alone compresses them as well, in about half the time.

    >>> import io, numpy as np
    >>> from PIL import Image
    >>> a = np.random.default_rng(0).integers(0, 255, (5, 7, 3), dtype=np.uint8)
    >>> bool((np.asarray(Image.open(io.BytesIO(png_bytes(a)))) == a).all())
    True
    """
    import struct

    import numpy as np

    h, w, _ = rgb.shape
    raw = np.empty((h, 1 + 3 * w), np.uint8)  # each row: filter byte 0, then RGB
    raw[:, 0] = 0
    raw[:, 1:].reshape(h, w, 3)[...] = rgb  # one pass, whatever rgb's strides

    def chunk(kind: bytes, body: bytes) -> bytes:
        return (
            struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
        )

    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
        + chunk(b"IDAT", zlib.compress(raw.data, level))
        + chunk(b"IEND", b"")
    )


class KeptFigure:
    """``make(*data) -> Figure`` draws the first figure; ``redraw(fig, *data)`` the others.

    Examples
    --------
    >>> import numpy as np, matplotlib.pyplot as plt
    >>> def make(x, y):
    ...     fig, ax = plt.subplots()
    ...     ax.plot(x, y)
    ...     return fig
    >>> k = KeptFigure(make, lambda fig, x, y: set_curves(fig.axes[0], x, [y]))
    >>> x = np.linspace(0, 1, 5)
    >>> k.png(x, x).startswith(b"\\x89PNG") and k.png(x, 0.9 * x).startswith(b"\\x89PNG")
    True
    >>> sorted(k.timings), k.mode
    (['draw', 'encode', 'redraw'], 'blit')
    """

    def __init__(self, make: Callable, redraw: Callable, dpi: int = 90):
        self.make, self.redraw, self.dpi = make, redraw, dpi
        self.fig = None
        self._png: bytes | None = None  # the last frame's PNG, once encoded
        self._tiles: dict = {}  # box -> its pixels as last encoded
        self.timings: dict[str, float] = {}
        self.mode: str | None = None
        self._bg = None

    @property
    def blitted(self) -> bool:
        """True if the last frame drew only the curves over the kept background."""
        return self.mode == "blit"

    def draw(self, *data) -> None:
        """Put ``data`` into the figure (the first call makes it) and render it with Agg.

        If the redraw left every axes' limits, artists and texts as they were at the
        last draw, only the curves are drawn onto the kept background (blitting) and
        the legends' kept pixels put over them; if it changed some axes but not all,
        the layers of those are drawn anew; otherwise every layer. Either way a
        legend covers the curves under it (as an opaque box).
        """
        t0 = time.perf_counter()
        self._png = None
        if self.fig is None:
            import matplotlib.pyplot as plt
            from matplotlib.backends.backend_agg import FigureCanvasAgg

            self.fig = self.make(*data)
            plt.close(self.fig)  # not managed by pyplot
            FigureCanvasAgg(self.fig)  # its own canvas, kept across frames
            self.fig.set_dpi(self.dpi)
            self.fig.canvas.draw()
            self.fig.set_layout_engine(None)  # keep the layout of the first draw
            self._bg = None
        else:
            self.redraw(self.fig, *data)
        t1 = time.perf_counter()
        state = self._state()
        if self._bg is None or state[0] != self._bg_state[0]:
            self._full_draw()
        else:
            dirty = [
                i
                for i, (a, b) in enumerate(zip(state[1], self._bg_state[1], strict=True))
                if a != b
            ]
            if not dirty:
                self._compose()
                self.mode = "blit"
            elif len(dirty) == len(self.fig.axes):
                self._full_draw()
            else:
                self._axes_draw(dirty)
        self.timings = {"redraw": t1 - t0, "draw": time.perf_counter() - t1}

    # -- what the kept pixels depend on ---------------------------------------------
    def _state(self):
        """(the figure's own texts and layout, [per axes: limits, scales, artists,
        texts]): what the kept background depends on."""
        from matplotlib.text import Text

        fig = self.fig

        def texts(ax):
            out = [t.get_text() for t in ax.get_children() if isinstance(t, Text)]
            leg = ax.get_legend()
            return tuple(out + ([t.get_text() for t in leg.get_texts()] if leg else []))

        whole = (
            len(fig.axes),
            tuple(fig.bbox.bounds),
            tuple((id(t), t.get_text()) for t in fig.texts),
            tuple(map(id, fig.legends)),
        )
        axes = [
            (
                ax.get_xlim(),
                ax.get_ylim(),
                ax.get_xscale(),
                ax.get_yscale(),
                tuple(ax.get_position().bounds),
                tuple(map(id, ax.get_children())),
                texts(ax),
            )
            for ax in fig.axes
        ]
        return whole, axes

    def _dynamic(self, ax) -> list:
        """The artists of ``ax`` drawn every frame (in z-order): those marked animated
        (matplotlib's mark for blitting; a plot that knows what moves says so, the
        rest of its curves are background), else every curve, filled area and patch;
        everything else is background."""
        arts = [*ax.lines, *ax.collections, *ax.patches]
        moving = [a for a in arts if a.get_animated()]
        return sorted(moving or arts, key=lambda a: a.get_zorder())

    # -- pixels ------------------------------------------------------------------------
    def _buffer(self):
        """The canvas' RGBA pixels as a writable ``(h, w, 4)`` array (row 0 at the top)."""
        import numpy as np

        return np.asarray(self.fig.canvas.buffer_rgba())

    def _face(self):
        """The figure's background colour as one RGBA pixel (uint8)."""
        import numpy as np
        from matplotlib.colors import to_rgba

        return np.round(255 * np.asarray(to_rgba(self.fig.get_facecolor()))).astype(np.uint8)

    def _box(self, bbox):
        """Row and column slices of the pixels inside ``bbox`` (display units: pixels
        from the bottom left), clipped to the figure."""
        import math

        h, w = self._buffer().shape[:2]
        x0, x1 = max(0, math.floor(bbox.x0)), min(w, math.ceil(bbox.x1))
        r0, r1 = max(0, h - math.ceil(bbox.y1)), min(h, h - math.floor(bbox.y0))
        return slice(r0, max(r0, r1)), slice(x0, max(x0, x1))

    def _hidden(self):
        """Hide every axes' dynamic artists and legend; return them (to show again)."""
        arts = [a for ax in self.fig.axes for a in self._dynamic(ax) if a.get_visible()]
        arts += [
            ax.get_legend()
            for ax in self.fig.axes
            if ax.get_legend() is not None and ax.get_legend().get_visible()
        ]
        for a in arts:
            a.set_visible(False)
        return arts

    def _layer(self, key, artists, face):
        """Draw ``artists`` alone on a blank canvas; keep the drawing as the layer
        ``key`` (the pixels it covers and their colours); return its old and new cover."""
        import numpy as np

        buf = self._buffer()
        buf[...] = face
        renderer = self.fig.canvas.get_renderer()
        for a in artists:
            a.draw(renderer)
        mask = buf.view(np.uint32)[..., 0] != face.view(np.uint32)[0]
        old = self._layers.get(key, (None,))[0]
        self._layers[key] = (mask, buf.copy())
        return old, mask

    def _figure_artists(self) -> list:
        """The figure's own artists (suptitle, texts, figure legends), in z-order."""
        fig = self.fig
        arts = [
            a
            for a in fig.get_children()
            if a is not fig.patch and a not in fig.axes and a.get_visible()
        ]
        return sorted(arts, key=lambda a: a.get_zorder())

    def _render(self, axes, full: bool) -> None:
        """Draw the background of ``axes`` (all but their :meth:`_dynamic` artists and
        legends), each as a layer of its own (and the figure's own artists as the top
        one if ``full``); compose the kept background anew where the layers changed,
        from every layer in drawing order; keep the legends' pixels; then put the
        curves on top."""
        import numpy as np

        face = self._face()
        shown = self._hidden()
        if full:
            self._layers, self._legends = {}, {}
            self._bg = np.empty_like(self._buffer())
        changed = None
        for ax in axes:
            old, new = self._layer(id(ax), [ax], face)
            _freeze_layout(ax)
            cover = new if old is None else (old | new)
            changed = cover if changed is None else (changed | cover)
        if full:
            self._layer("figure", self._figure_artists(), face)
            changed = np.ones(self._bg.shape[:2], bool)
        for a in shown:
            a.set_visible(True)
        if changed is not None and changed.any():
            rows, cols = np.nonzero(changed.any(axis=1))[0], np.nonzero(changed.any(axis=0))[0]
            box = slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1)
            bg = self._bg[box]
            bg[...] = face
            for key in [id(ax) for ax in self.fig.axes] + ["figure"]:
                if key in self._layers:
                    mask, px = self._layers[key]
                    m = mask[box]
                    bg[m] = px[box][m]
        self._bg_state = self._state()
        self._keep_legends(axes)
        self._compose()

    def _keep_legends(self, axes) -> None:
        """Draw the legends of ``axes`` onto the kept background and keep their pixels
        (a legend's text is the slow part of a frame: drawn only with its axes)."""
        renderer = self.fig.canvas.get_renderer()
        buf = self._buffer()
        buf[...] = self._bg
        for ax in axes:
            leg = ax.get_legend()
            self._legends.pop(id(ax), None)
            if leg is None or not leg.get_visible():
                continue
            ax.draw_artist(leg)
            box = self._box(leg.get_window_extent(renderer))
            self._legends[id(ax)] = (box, buf[box].copy())

    def _full_draw(self) -> None:
        """Every axes drawn anew (see :meth:`_render`)."""
        self._render(self.fig.axes, full=True)
        self.mode = "full"

    def _axes_draw(self, dirty) -> None:
        """The axes in ``dirty`` (indices) drawn anew, the others' pixels as kept."""
        self._render([self.fig.axes[i] for i in dirty], full=False)
        self.mode = "axes"

    def _compose(self) -> None:
        """The kept background, the dynamic artists, the kept legends over them."""
        buf = self._buffer()
        buf[...] = self._bg
        for ax in self.fig.axes:
            for a in self._dynamic(ax):
                ax.draw_artist(a)
        for box, px in self._legends.values():
            buf[box] = px

    @property
    def last(self) -> bytes | None:
        """The last drawn frame as PNG bytes (encoded when first asked; None before the
        first draw)."""
        if self._png is None and self.fig is not None and self._bg is not None:
            self._png = png_bytes(self._buffer()[..., :3])
        return self._png

    def encode(self) -> bytes:
        """The last drawn frame as PNG bytes (:func:`png_bytes`)."""
        t0 = time.perf_counter()
        self._png = png_bytes(self._buffer()[..., :3])
        self.timings["encode"] = time.perf_counter() - t0
        return self._png

    def tile_boxes(self, rows: int, cols: int) -> list:
        """The figure cut into ``rows x cols`` tiles (row and column slices of its pixels,
        row by row) along the middle of the gaps between the axes of a ``rows x cols``
        grid: each tile holds one axes, so a move that changes one axes changes one tile.
        """
        import numpy as np

        axs = grid_axes(self.fig, rows, cols)
        h, w = self._buffer().shape[:2]
        pos = np.array([[ax.get_position().extents for ax in row] for row in axs])
        xs = (
            [0]
            + [
                round(w * (pos[:, j, 2].max() + pos[:, j + 1, 0].min()) / 2)
                for j in range(cols - 1)
            ]
            + [w]
        )
        ys = (
            [h]
            + [
                round(h * (pos[i, :, 1].min() + pos[i + 1, :, 3].max()) / 2)
                for i in range(rows - 1)
            ]
            + [0]
        )
        return [
            (slice(h - ys[i], h - ys[i + 1]), slice(xs[j], xs[j + 1]))
            for i in range(rows)
            for j in range(cols)
        ]

    def encode_tiles(self, boxes):
        """Yield ``(k, png)`` for each tile ``k`` (:meth:`tile_boxes`) of the last drawn
        frame whose pixels differ from those it had when last encoded, as PNG bytes:
        one by one, so the caller sends each while the next is encoded.
        ``timings["encode"]`` adds up their encoding."""
        import numpy as np

        self.timings["encode"] = 0.0
        buf = self._buffer()
        whole = buf.view(np.uint32)[..., 0]  # one word a pixel: a quick comparison
        for k, box in enumerate(boxes):
            t0 = time.perf_counter()
            key = (box[0].start, box[0].stop, box[1].start, box[1].stop)
            old = self._tiles.get(key)
            if old is not None and np.array_equal(old, whole[box]):
                self.timings["encode"] += time.perf_counter() - t0
                continue
            self._tiles[key] = whole[box].copy()
            png = png_bytes(buf[box][..., :3])
            self.timings["encode"] += time.perf_counter() - t0
            yield k, png

    def png(self, *data) -> bytes:
        """Draw ``data`` (the first call makes the figure) and return the PNG bytes."""
        self.draw(*data)
        return self.encode()


def _freeze_layout(ax) -> None:
    """Fix where ``ax``'s axis labels and title sit (where the last draw put them):
    matplotlib otherwise measures every tick label of the axes again at each draw to
    place them, which costs more than drawing them (the layout is kept anyway)."""
    for axis in (ax.xaxis, ax.yaxis):
        lab = axis.label
        if lab.get_text() and getattr(axis, "_autolabelpos", False):
            x, y = ax.transAxes.inverted().transform(
                lab.get_transform().transform(lab.get_position())
            )
            axis.set_label_coords(x, y)
    if getattr(ax, "_autotitlepos", None):
        ax._autotitlepos = False  # the titles stay where the last draw put them


#: the axes limits stay while the new data span at least this fraction of them (and lie
#: inside): the frame holds still under a slider, the curves still fill most of it
KEEP_LIMITS = 0.6


def set_curves(ax, x, ys, keep: float = KEEP_LIMITS) -> None:
    """Give the first ``len(ys)`` lines of ``ax`` the data ``(x, y)`` and rescale.

    The limits that autoscaling gives are taken only if the data leave the present
    ones or fill less than ``keep`` of them (``keep=0``: always rescale); see
    :func:`hold_limits`. Steady limits let :class:`KeptFigure` redraw only the curves.
    """
    old = (ax.get_xlim(), ax.get_ylim())
    for line, y in zip(ax.lines, ys, strict=False):
        line.set_data(x, y)
    ax.relim()
    ax.autoscale_view()
    new = (ax.get_xlim(), ax.get_ylim())
    for (lo, hi), (nlo, nhi), setter in zip(old, new, (ax.set_xlim, ax.set_ylim), strict=True):
        setter(*hold_limits((lo, hi), (nlo, nhi), keep))


#: when the data leave the limits, the new limits leave this much room (a fraction of
#: the span) on the side they left by: the next move the same way fits without a redraw
HEADROOM = 0.5


def hold_limits(old, new, keep: float = KEEP_LIMITS):
    """The limits to show: ``old`` while they contain ``new`` (what autoscaling asks
    for) and ``new`` spans at least ``keep`` of them; else ``new``, widened by
    :data:`HEADROOM` on each side where it goes beyond ``old``.

    >>> hold_limits((0, 10), (1, 9))          # fits and fills 80 %: kept
    (0, 10)
    >>> hold_limits((0, 10), (0, 12))         # leaves at the top: room made above
    (0, 18.0)
    >>> hold_limits((0, 10), (4, 6))          # fills 20 %: rescaled
    (4, 6)
    """
    (lo, hi), (nlo, nhi) = old, new
    tol = 0.02 * (hi - lo)  # autoscaling's margins move a little with the data
    lo_ok, hi_ok = nlo >= lo - tol, nhi <= hi + tol
    if lo_ok and hi_ok and (nhi - nlo) >= keep * (hi - lo):
        return lo, hi
    span = nhi - nlo
    return (nlo if lo_ok else nlo - HEADROOM * span), (nhi if hi_ok else nhi + HEADROOM * span)


def set_marker(ax, index: int, x) -> bool:
    """Move the vertical marker line ``ax.lines[index]`` (an ``axvline``) to ``x``.

    Returns False if there is no such line or ``x`` is None (the caller then draws the
    panel anew: a marker appears or disappears).
    """
    if x is None or index >= len(ax.lines):
        return False
    ax.lines[index].set_xdata([x, x])
    return True


def thin(x, *ys, n: int = 600):
    """At most about ``n`` points of the curves ``(x, y...)``: every k-th sample, each
    curve's extremes between them kept (a peak a slider moves stays visible).

    ``n`` = 600 is the width of a panel's axes in pixels at the widgets' resolution:
    more points than pixels are not seen.

    >>> import numpy as np
    >>> x = np.arange(10000.0); y = np.zeros(10000); y[5003] = 1.0
    >>> tx, (ty,) = thin(x, y, n=100)
    >>> bool(len(tx) < 400 and ty.max() == 1.0 and tx[0] == 0 and tx[-1] == 9999)
    True
    """
    import numpy as np

    x = np.asarray(x)
    if len(x) <= n:
        return x, [np.asarray(y) for y in ys]
    k = int(np.ceil(len(x) / n))
    keep = np.zeros(len(x), bool)
    keep[::k] = True
    keep[-1] = True
    m = (len(x) // k) * k
    for y in ys:
        y = np.asarray(y)
        blocks = y[:m].reshape(-1, k)
        base = np.arange(0, m, k)
        keep[base + blocks.argmax(axis=1)] = True
        keep[base + blocks.argmin(axis=1)] = True
    return x[keep], [np.asarray(y)[keep] for y in ys]


def grid_axes(fig, rows: int, cols: int):
    """The axes of ``fig`` as a ``rows x cols`` array (in the order they were made)."""
    import numpy as np

    return np.array(fig.axes).reshape(rows, cols)
