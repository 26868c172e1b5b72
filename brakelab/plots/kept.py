"""A figure kept by a slider panel: made once, its data updated on every move.

Making a matplotlib figure and laying it out costs more than the simulations behind a
slider; :class:`KeptFigure` pays that once. The layout of the first draw is kept, the
figure has its own Agg canvas at the panel's resolution (no re-layout, no second canvas
per frame as ``savefig`` makes), and the frame is encoded as a PNG with fast
compression (:func:`png_rgb`: rows Up-filtered in numpy, zlib level 1; a 2 x 2 panel in
a few ms instead of about 100 ms for ``savefig``'s default) for an ``ipywidgets.Image``.
:attr:`KeptFigure.timings` holds the split of the last frame: ``redraw`` (new data into
the artists), ``draw`` (Agg) and ``encode`` (PNG), in seconds.
"""

from __future__ import annotations

import time
from collections.abc import Callable

#: zlib level of the panels' PNGs: 1 is 5-20x faster than the default 6 and the file
#: about 1.3x larger, which the local kernel-to-browser link carries in well under 1 ms
PNG_LEVEL = 1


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
    >>> k.png(x, x).startswith(b"\\x89PNG") and k.png(x, 2 * x).startswith(b"\\x89PNG")
    True
    >>> sorted(k.timings)
    ['draw', 'encode', 'redraw']
    """

    def __init__(self, make: Callable, redraw: Callable, dpi: int = 90):
        self.make, self.redraw, self.dpi = make, redraw, dpi
        self.fig = None
        self.last: bytes | None = None
        self.timings: dict[str, float] = {}

    def draw(self, *data) -> None:
        """Put ``data`` into the figure (the first call makes it) and render it with Agg.

        If the redraw left every axes' limits and artists as they were at the last full
        draw, only the curves are drawn onto the kept background of that draw
        (blitting) and the legends' kept pixels put over them; otherwise the whole
        figure is drawn and background and legends kept anew. Either way a legend covers
        the curves under it (as an opaque box).
        """
        t0 = time.perf_counter()
        if self.fig is None:
            import matplotlib.pyplot as plt
            from matplotlib.backends.backend_agg import FigureCanvasAgg

            self.fig = self.make(*data)
            plt.close(self.fig)                # not managed by pyplot
            FigureCanvasAgg(self.fig)          # its own canvas, kept across frames
            self.fig.set_dpi(self.dpi)
            self.fig.canvas.draw()
            self.fig.set_layout_engine(None)   # keep the layout of the first draw
            self._bg = None
        else:
            self.redraw(self.fig, *data)
        t1 = time.perf_counter()
        if self._bg is not None and self._state() == self._bg_state:
            self._draw_curves(restore=True)
            blit = True
        else:
            self._full_draw()
            blit = False
        self.timings = {"redraw": t1 - t0, "draw": time.perf_counter() - t1}
        self.blitted = blit

    def _state(self):
        """What the background depends on: each axes' limits, its artists, its texts."""
        from matplotlib.text import Text

        def texts(ax):
            out = [t.get_text() for t in ax.get_children() if isinstance(t, Text)]
            leg = ax.get_legend()
            return tuple(out + ([t.get_text() for t in leg.get_texts()] if leg else []))

        return [(ax.get_xlim(), ax.get_ylim(), tuple(map(id, ax.get_children())), texts(ax))
                for ax in self.fig.axes]

    def _dynamic(self, ax) -> list:
        """The artists of ``ax`` drawn every frame (in z-order): curves, filled areas,
        patches; everything else is background."""
        arts = [*ax.lines, *ax.collections, *ax.patches]
        return sorted(arts, key=lambda a: a.get_zorder())

    def _full_draw(self) -> None:
        """Draw the background (all but the :meth:`_dynamic` artists and the legends),
        keep it and each legend's pixels drawn on it, then put the curves on top."""
        dyn = [a for ax in self.fig.axes for a in self._dynamic(ax) if a.get_visible()]
        legends = [ax.get_legend() for ax in self.fig.axes if ax.get_legend()]
        for a in dyn + legends:
            a.set_visible(False)
        canvas = self.fig.canvas
        canvas.draw()
        self._bg = canvas.copy_from_bbox(self.fig.bbox)
        self._bg_state = self._state()
        for a in dyn + legends:
            a.set_visible(True)
        renderer = canvas.get_renderer()
        self._legends = []
        for leg in legends:   # a legend's text is the slow part of a frame: drawn once
            leg.axes.draw_artist(leg)
            self._legends.append(canvas.copy_from_bbox(leg.get_window_extent(renderer)))
        self._draw_curves(restore=True)

    def _draw_curves(self, restore: bool) -> None:
        """The kept background, the dynamic artists, the kept legends over them."""
        canvas = self.fig.canvas
        if restore:
            canvas.restore_region(self._bg)
        for ax in self.fig.axes:
            for a in self._dynamic(ax):
                ax.draw_artist(a)
        for region in self._legends:
            canvas.restore_region(region)

    def encode(self) -> bytes:
        """The last drawn frame as PNG bytes (RGB, :func:`png_rgb`)."""
        import numpy as np

        t0 = time.perf_counter()
        rgba = np.asarray(self.fig.canvas.buffer_rgba())
        self.last = png_rgb(rgba[..., :3])
        self.timings["encode"] = time.perf_counter() - t0
        return self.last

    def png(self, *data) -> bytes:
        """Draw ``data`` (the first call makes the figure) and return the PNG bytes."""
        self.draw(*data)
        return self.encode()


def png_rgb(rgb, level: int = PNG_LEVEL) -> bytes:
    """PNG bytes of an RGB image (``h x w x 3``, uint8): every row with PNG's *Up*
    filter (the byte difference to the row above, in numpy) and one zlib stream at
    ``level``. A plot's rows repeat the row above in most bytes, so this compresses as
    well as Pillow's encoder and costs about a third of its time (Pillow filters row by
    row). Lossless: decoded, the pixels are ``rgb``.

    >>> import io, numpy as np
    >>> from PIL import Image
    >>> rgb = np.random.default_rng(0).integers(0, 256, (5, 7, 3), dtype=np.uint8)
    >>> bool((np.asarray(Image.open(io.BytesIO(png_rgb(rgb)))) == rgb).all())
    True
    """
    import struct
    import zlib

    import numpy as np

    h, w, _ = rgb.shape
    rows = np.ascontiguousarray(rgb, dtype=np.uint8).reshape(h, 3 * w)
    raw = np.empty((h, 3 * w + 1), np.uint8)
    raw[:, 0] = 2                        # filter type 2, Up
    raw[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=raw[1:, 1:])   # modulo 256, as PNG asks

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n"
            + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), level)) + chunk(b"IEND", b""))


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
    for (lo, hi), (nlo, nhi), setter in zip(old, new, (ax.set_xlim, ax.set_ylim),
                                            strict=True):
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
    tol = 0.02 * (hi - lo)     # autoscaling's margins move a little with the data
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


def _hold(ax, lims) -> None:
    """Set ``ax``'s limits to ``lims`` ((x0, x1), (y0, y1)) as :func:`hold_limits` says."""
    for old, new, setter in zip((ax.get_xlim(), ax.get_ylim()), lims,
                                (ax.set_xlim, ax.set_ylim), strict=True):
        held = hold_limits(old, new)
        if tuple(held) != tuple(old):
            setter(*held)


def transplant(src, dst) -> bool:
    """Give the figure ``dst`` the data of ``src``, a figure drawn by the same plot
    function into axes of the same layout: the curves' data, the filled areas' paths,
    the patches' geometry, the texts (titles, labels, legend entries) and the limits
    (held as :func:`set_curves` holds them). Returns False (nothing changed) if the two
    do not have the same artists in the same order; the caller then draws anew.

    Re-plotting into a scratch figure that is never drawn costs little; drawing is what
    costs. With the data moved over, :class:`KeptFigure` blits the curves while axes and
    texts stay.
    """
    from matplotlib.collections import Collection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.text import Text

    pairs = []
    if len(src.axes) != len(dst.axes):
        return False
    for a, b in zip(src.axes, dst.axes, strict=True):
        ca, cb = a.get_children(), b.get_children()
        if [type(x) for x in ca] != [type(x) for x in cb]:
            return False
        pairs.append((a, b, ca, cb))
    for a, b, ca, cb in pairs:
        for x, y in zip(ca, cb, strict=True):
            if isinstance(x, Line2D):
                y.set_data(*x.get_data())
            elif isinstance(x, Collection):
                y.set_paths(x.get_paths())
            elif isinstance(x, Rectangle):
                y.set_bounds(x.get_x(), x.get_y(), x.get_width(), x.get_height())
            elif isinstance(x, Patch) and hasattr(x, "get_xy"):
                y.set_xy(x.get_xy())
            elif isinstance(x, Text) and x.get_text() != y.get_text():
                y.set_text(x.get_text())
        la, lb = a.get_legend(), b.get_legend()
        if la is not None and lb is not None:
            for x, y in zip(la.get_texts(), lb.get_texts(), strict=False):
                if x.get_text() != y.get_text():
                    y.set_text(x.get_text())
        _hold(b, (a.get_xlim(), a.get_ylim()))
    return True


def grid_axes(fig, rows: int, cols: int):
    """The axes of ``fig`` as a ``rows x cols`` array (in the order they were made)."""
    import numpy as np

    return np.array(fig.axes).reshape(rows, cols)
