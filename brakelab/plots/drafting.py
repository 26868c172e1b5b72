"""Drawing primitives for the schemes and construction figures (engineering-drawing style).

Coordinates are millimetres on an equal-aspect sheet. Every mark a reader (or a claim)
must find carries a ``gid``:

- ``"sym:NAME"`` on a symbol label (``NAME`` as the equations write it, e.g. ``m_1``),
- ``"part:N"`` on the balloon of part ``N`` of a construction figure,
- ``"dim:NAME"`` on a dimension line, drawn at the length of the parameter ``NAME``,

so :func:`tags` and :func:`dimension_length` can check a drawing without looking at it.
Nothing here solves anything; the geometry comes from the callers (parameter files).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Polygon, Rectangle

INK = "k"  # outlines
THIN = 0.7  # hidden/centre/dimension lines
BODY = 1.4  # visible outlines
FILL = "0.90"  # bodies
FILL2 = "0.78"  # a second body touching the first
FORCE = "#b2182b"  # forces and moments
MOVE = "#2166ac"  # coordinates, motions
FS = 9  # label size


def sheet(w_in, h_in, title, note=""):
    """A figure with one equal-aspect axes, no frame; ``title`` above, ``note`` below."""
    fig, ax = plt.subplots(figsize=(w_in, h_in), layout="constrained")
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(title, fontsize=11, loc="left")
    if note:
        fig.text(0.01, 0.005, note, fontsize=7, color="0.35", ha="left", va="bottom")
    return fig, ax


def sym(ax, xy, text, name=None, color=INK, ha="center", va="center", fs=FS, **kw):
    """A symbol label (math text), tagged ``sym:name`` (default: ``text`` without ``$``)."""
    t = ax.text(*xy, text, color=color, ha=ha, va=va, fontsize=fs, **kw)
    t.set_gid("sym:" + (name or text.strip("$")))
    return t


def note(ax, xy, text, ha="center", va="center", fs=FS - 1, **kw):
    """Plain explanatory text (no tag)."""
    kw.setdefault("color", "0.15")
    return ax.text(*xy, text, ha=ha, va=va, fontsize=fs, **kw)


def balloon(ax, n, target, at, r=9.0):
    """Part number ``n`` in a circle at ``at`` with a leader ending in a dot on ``target``."""
    at, target = np.asarray(at, float), np.asarray(target, float)
    d = target - at
    u = d / (np.hypot(*d) or 1.0)
    ax.plot(*zip(at + r * u, target, strict=True), color=INK, lw=THIN, zorder=6)
    ax.plot(*target, "o", ms=2.5, color=INK, zorder=6)
    ax.add_patch(Circle(at, r, fc="white", ec=INK, lw=THIN, zorder=7))
    t = ax.text(*at, str(n), ha="center", va="center", fontsize=FS, zorder=8)
    t.set_gid(f"part:{n}")
    return t


def centreline(ax, p0, p1, **kw):
    """A long-dash-dot centre line."""
    ax.plot(
        *zip(p0, p1, strict=True),
        color=kw.pop("color", "0.35"),
        lw=kw.pop("lw", THIN),
        ls=(0, (12, 3, 2, 3)),
        **kw,
    )


def cross(ax, c, size=8.0):
    """The centre mark of a circle."""
    centreline(ax, (c[0] - size, c[1]), (c[0] + size, c[1]))
    centreline(ax, (c[0], c[1] - size), (c[0], c[1] + size))


def ground(ax, x0, x1, y, below=True, n=None):
    """A fixed base: a line with hatching on the ``below`` side."""
    ax.plot([x0, x1], [y, y], color=INK, lw=BODY)
    n = n or max(3, int(abs(x1 - x0) / 8))
    s = -1 if below else 1
    for x in np.linspace(x0, x1, n + 1)[:-1]:
        ax.plot([x + 6, x], [y, y + s * 6], color=INK, lw=THIN)


def pivot(ax, c, r=4.0, grounded=True):
    """A revolute joint (open circle); with ``grounded`` a small fixed support under it."""
    if grounded:
        tri = Polygon(
            [(c[0], c[1]), (c[0] - 2.2 * r, c[1] - 3 * r), (c[0] + 2.2 * r, c[1] - 3 * r)],
            closed=True,
            fc="white",
            ec=INK,
            lw=THIN,
            zorder=3,
        )
        ax.add_patch(tri)
        ground(ax, c[0] - 3 * r, c[0] + 3 * r, c[1] - 3 * r, n=4)
    ax.add_patch(Circle(c, r, fc="white", ec=INK, lw=THIN, zorder=5))


def spring(ax, p0, p1, n=6, w=6.0, lw=THIN * 1.4, color=INK, gid=None):
    """A zig-zag spring from ``p0`` to ``p1`` (straight ends of 15 % each)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    L = np.hypot(*d)
    u, v = d / L, np.array([-d[1], d[0]]) / L
    s = np.concatenate([[0.0, 0.15], np.linspace(0.15, 0.85, 2 * n + 1)[1:-1], [0.85, 1.0]])
    off = np.zeros_like(s)
    off[2:-2] = w * np.array([(-1) ** k for k in range(len(s) - 4)])
    pts = p0 + np.outer(s * L, u) + np.outer(off, v)
    (line,) = ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw)
    if gid:
        line.set_gid(gid)
    return line


def force(ax, tail, head, text=None, name=None, color=FORCE, lw=1.6, offset=(0, 0), **kw):
    """A force arrow from ``tail`` to ``head`` with its symbol near the tail."""
    ax.add_patch(
        FancyArrowPatch(
            tail,
            head,
            arrowstyle="-|>",
            mutation_scale=12,
            color=color,
            lw=lw,
            zorder=9,
            shrinkA=0,
            shrinkB=0,
        )
    )
    if text:
        xy = (tail[0] + offset[0], tail[1] + offset[1])
        return sym(ax, xy, text, name=name, color=color, **kw)
    return None


def moment(ax, c, r, a0, a1, text=None, name=None, color=FORCE, text_at=None, **kw):
    """A curved arrow about ``c`` from angle ``a0`` to ``a1`` [deg] (a torque or a rotation)."""
    ax.add_patch(
        Arc(c, 2 * r, 2 * r, theta1=min(a0, a1), theta2=max(a0, a1), color=color, lw=1.4, zorder=9)
    )
    a = math.radians(a1)
    da = math.radians(4.0) * (1 if a1 > a0 else -1)
    p = np.array([c[0] + r * math.cos(a), c[1] + r * math.sin(a)])
    q = np.array([c[0] + r * math.cos(a - da), c[1] + r * math.sin(a - da)])
    ax.add_patch(
        FancyArrowPatch(
            q,
            p,
            arrowstyle="-|>",
            mutation_scale=12,
            color=color,
            lw=1.4,
            zorder=9,
            shrinkA=0,
            shrinkB=0,
        )
    )
    if text:
        am = math.radians(0.5 * (a0 + a1))
        xy = text_at or (c[0] + 1.25 * r * math.cos(am), c[1] + 1.25 * r * math.sin(am))
        return sym(ax, xy, text, name=name, color=color, **kw)
    return None


def dimension(ax, p0, p1, text, name, offset=0.0, text_side=1.0, fs=FS - 1, ext=True):
    """A dimension line between ``p0`` and ``p1`` (moved ``offset`` normal to it), arrows at
    both ends, extension lines, the value ``text``; tagged ``dim:name`` (its drawn length is
    the distance ``p0``-``p1``)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    L = np.hypot(*d)
    n = np.array([-d[1], d[0]]) / L
    a, b = p0 + offset * n, p1 + offset * n
    if ext and offset:
        for p, q in ((p0, a), (p1, b)):
            ax.plot(
                *zip(p + 0.1 * (q - p), q + 2.5 * np.sign(offset) * n, strict=True),
                color="0.3",
                lw=THIN * 0.8,
            )
    (line,) = ax.plot(*zip(a, b, strict=True), color="0.25", lw=THIN)
    line.set_gid("dim:" + name)
    for s, e in ((a, b), (b, a)):
        ax.add_patch(
            FancyArrowPatch(
                e + 0.001 * (s - e),
                s,
                arrowstyle="-|>",
                mutation_scale=8,
                color="0.25",
                lw=THIN,
                shrinkA=0,
                shrinkB=0,
            )
        )
    mid = 0.5 * (a + b) + text_side * 5.0 * n
    ang = math.degrees(math.atan2(d[1], d[0]))
    if ang > 90 or ang < -90:
        ang += 180
    t = ax.text(
        *mid,
        text,
        ha="center",
        va="center",
        rotation=ang,
        fontsize=fs,
        rotation_mode="anchor",
        color="0.1",
        bbox=dict(fc="white", ec="none", pad=0.6),
    )
    t.set_gid("dimtext:" + name)
    return line


def radius(ax, c, r, angle_deg, text, name, fs=FS - 1, text_frac=0.55):
    """A radius dimension from the centre ``c`` to the circle of radius ``r`` at ``angle``."""
    a = math.radians(angle_deg)
    e = np.array([c[0] + r * math.cos(a), c[1] + r * math.sin(a)])
    (line,) = ax.plot([c[0], e[0]], [c[1], e[1]], color="0.25", lw=THIN, zorder=7)
    line.set_gid("dim:" + name)
    ax.add_patch(
        FancyArrowPatch(
            np.asarray(c, float) + 0.9 * (e - c),
            e,
            arrowstyle="-|>",
            mutation_scale=8,
            color="0.25",
            lw=THIN,
            shrinkA=0,
            shrinkB=0,
            zorder=7,
        )
    )
    m = np.asarray(c, float) + text_frac * (e - c)
    rot = angle_deg if -90 <= angle_deg <= 90 else angle_deg - 180
    t = ax.text(
        *m,
        text,
        ha="center",
        va="bottom",
        rotation=rot,
        rotation_mode="anchor",
        fontsize=fs,
        color="0.1",
        bbox=dict(fc="white", ec="none", pad=0.4),
    )
    t.set_gid("dimtext:" + name)
    return line


def block(ax, xy, w, h, text=None, name=None, fc=FILL, lw=BODY, fs=FS, **kw):
    """A rectangular body with its lower-left corner at ``xy`` and a label in the middle."""
    ax.add_patch(Rectangle(xy, w, h, fc=fc, ec=INK, lw=lw, zorder=kw.pop("zorder", 2)))
    if text:
        return sym(ax, (xy[0] + w / 2, xy[1] + h / 2), text, name=name, fs=fs, zorder=4)
    return None


def tags(fig) -> set[str]:
    """Every ``gid`` set on an artist of ``fig`` (labels, parts, dimensions)."""
    out = set()
    for art in fig.findobj():
        g = art.get_gid() if hasattr(art, "get_gid") else None
        if g:
            out.add(g)
    return out


def dimension_length(fig, name) -> float:
    """Drawn length [sheet units] of the dimension line tagged ``dim:name`` (NaN if none)."""
    for art in fig.findobj():
        if getattr(art, "get_gid", lambda: None)() == "dim:" + name and hasattr(art, "get_xydata"):
            xy = np.asarray(art.get_xydata())
            return float(np.hypot(*(xy[-1] - xy[0])))
    return float("nan")


def texts(fig) -> list[str]:
    """Every text shown on ``fig``."""
    from matplotlib.text import Text

    return [t.get_text() for t in fig.findobj(Text) if t.get_text()]
