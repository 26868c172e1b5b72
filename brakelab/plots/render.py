"""A figure's file bytes, kept on disk by the figure's content.

Rendering (text layout, Agg, SVG) is what a report or a chapter spends most of its
time on once the numbers are cached. :func:`savefig_bytes` returns what
``fig.savefig(buffer, format=..., **kw)`` writes, and keeps it under
``$BRAKELAB_CACHE/figures`` keyed by a hash of

- the figure itself: its pickle (every artist, its data, text and properties; what
  does not reach the picture left out: the transforms' links to their parents, which
  pickle as memory addresses, and pyplot's number of the figure),
- the ``savefig`` arguments,
- matplotlib's version and ``rcParams`` (read at draw time),
- the source of :mod:`brakelab.plots` (functions a figure refers to by name, such as
  tick formatters, pickle by name only).

The same figure gives the same bytes, so a kept file is the file ``savefig`` would
write. A figure that cannot be pickled is rendered every time. ``BRAKELAB_CACHE=off``
or ``BRAKELAB_RESULTS=off`` renders every time.
"""

from __future__ import annotations

import copyreg
import functools
import hashlib
import io
import os
import pickle
from pathlib import Path

from brakelab.cachedir import cache_dir

#: counts in this process: {"hit": n, "miss": n, "unkeyed": n}
STATS = {"hit": 0, "miss": 0, "unkeyed": 0}


def _dir() -> Path | None:
    d = cache_dir()
    if d is None or os.environ.get("BRAKELAB_RESULTS") == "off":
        return None
    return d / "figures"


@functools.cache
def _plots_hash() -> str:
    from brakelab import fingerprint

    p = fingerprint.package()
    return p.code_hash(m for m in p.files if m == __package__ or m.startswith(__package__ + "."))


#: state that does not reach the picture: a transform's links to its parents (a dict
#: keyed by ``id()``, different in every process; the parents are pickled where they
#: are used), pyplot's number of the figure and whether pyplot manages it
_IGNORED = {"TransformNode": ("_parents",), "Figure": ("_number", "_restore_to_pylab")}


class _Fingerprint(pickle.Pickler):
    """A pickler for hashing only: the state of :data:`_IGNORED` is left out."""

    def reducer_override(self, obj):
        from matplotlib.figure import Figure
        from matplotlib.transforms import TransformNode

        for cls, drop in ((TransformNode, _IGNORED["TransformNode"]), (Figure, _IGNORED["Figure"])):
            if isinstance(obj, cls) and type(obj).__reduce_ex__ is object.__reduce_ex__:
                state = {k: v for k, v in obj.__getstate__().items() if k not in drop}
                return copyreg.__newobj__, (type(obj),), state
        return NotImplemented


def figure_key(fig, specs) -> str | None:
    """The hash of ``fig`` rendered as ``specs`` (``[(format, savefig arguments), ...]``),
    or None if the figure cannot be pickled. Taken before any of them is drawn (drawing
    changes the figure's state: its layout)."""
    import matplotlib

    h = hashlib.sha256()
    buf = io.BytesIO()
    try:
        _Fingerprint(buf, protocol=pickle.HIGHEST_PROTOCOL).dump(fig)
    except Exception:  # noqa: BLE001 - an unpicklable artist: no key, render it
        return None
    h.update(buf.getvalue())
    h.update(
        repr([(fmt, sorted((k, repr(v)) for k, v in kw.items())) for fmt, kw in specs]).encode()
    )
    h.update(matplotlib.__version__.encode())
    h.update(
        repr(
            sorted(
                (k, repr(v))
                for k, v in matplotlib.rcParams.items()
                if not k.startswith("backend") and k != "interactive"
            )
        ).encode()
    )
    h.update(_plots_hash().encode())
    return h.hexdigest()[:32]


#: how a whole file of a format ends (a truncated kept figure is drawn again)
_ENDS = {"png": b"IEND\xaeB`\x82", "svg": b"</svg>\n", "pdf": b"%%EOF\n"}


def _whole(data: bytes, fmt: str) -> bool:
    end = _ENDS.get(fmt)
    return bool(data) and (end is None or data.rstrip(b"\r\n").endswith(end.rstrip(b"\n")))


def render(fig, specs) -> list[bytes]:
    """What ``fig.savefig(buf, format=fmt, **kw)`` writes for each ``(fmt, kw)`` of
    ``specs``, in turn, from the cache if this figure was rendered so before (see the
    module docstring)."""
    specs = [(fmt, dict(kw)) for fmt, kw in specs]
    d = _dir()
    key = figure_key(fig, specs) if d is not None else None
    paths = [d / f"{key}.{n}.{fmt}" for n, (fmt, _) in enumerate(specs)] if key else None
    if paths is not None and all(p.is_file() for p in paths):
        try:
            out = [p.read_bytes() for p in paths]
            if all(_whole(data, fmt) for data, (fmt, _) in zip(out, specs, strict=True)):
                STATS["hit"] += 1
                return out
        except OSError:
            pass
    out = []
    for fmt, kw in specs:
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, **kw)
        out.append(buf.getvalue())
    if paths is None:
        STATS["unkeyed"] += 1
        return out
    STATS["miss"] += 1
    try:
        from brakelab.jsonio import atomic_write_bytes

        d.mkdir(parents=True, exist_ok=True)
        for p, data in zip(paths, out, strict=True):
            atomic_write_bytes(p, data)
    except Exception:  # noqa: BLE001 - a cache that cannot be written only costs time
        pass
    return out


def savefig_bytes(fig, fmt: str, **kw) -> bytes:
    """:func:`render` of one format."""
    return render(fig, [(fmt, kw)])[0]
