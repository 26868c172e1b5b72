"""Paper A's schemes, drawn again: Fig. 1 (hydro-kinematic scheme), Fig. 2 (the
differential brake gear) and Fig. 3 (the calculation scheme of Eq. 4).

Each function takes the GAZ-3110 parameter set (:func:`brakelab.numeric.car.parameters`,
SI units) and returns a Figure; sizes that the parameter set gives are drawn to it
(drum radius R_T, roller radius R_r, the masses), labels use the symbols of Eqs. (1)-(6).
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.patches import Arc, Circle, Ellipse, Polygon, Rectangle, Wedge

from brakelab.plots import drafting as d


def _pump(ax, c, r, name, label):
    """ISO 1219 pump symbol: a circle with a filled triangle at the outlet (up)."""
    ax.add_patch(Circle(c, r, fc="white", ec=d.INK, lw=d.BODY, zorder=4))
    ax.add_patch(
        Polygon(
            [
                (c[0] - 0.45 * r, c[1] + 0.55 * r),
                (c[0] + 0.45 * r, c[1] + 0.55 * r),
                (c[0], c[1] + 0.98 * r),
            ],
            closed=True,
            fc=d.INK,
            zorder=5,
        )
    )
    d.note(ax, (c[0], c[1] - 0.15 * r), label, fs=d.FS - 1, zorder=6)
    return name


def _line(ax, pts, **kw):
    xs, ys = zip(*pts, strict=True)
    ax.plot(xs, ys, color=kw.pop("color", d.INK), lw=kw.pop("lw", d.BODY), **kw)


def _node(ax, p):
    ax.plot(*p, "o", ms=4, color=d.INK, zorder=6)


def _tank(ax, x, y, w=22):
    """Open reservoir symbol (tank at atmospheric pressure)."""
    _line(ax, [(x - w / 2, y + 7), (x - w / 2, y), (x + w / 2, y), (x + w / 2, y + 7)])


def hydro_kinematic(p):
    """Fig. 1: one wheel's brake drive. Rollers on the brake shoes drive two pumps through
    gears (ratio i); the pumps' pressure lines join (the hydraulic differential), so one
    pressure P, set by the pedal's throttle C_DR, loads both pumps."""
    fig, ax = d.sheet(
        9.6,
        5.8,
        "Paper A, Fig. 1 — hydro-kinematic scheme of the brake drive (one wheel)",
        "brakelab drawing after paper A sec. 2; the drum (R_T) and rollers (R_r) "
        "to one scale from data/gaz3110.toml; hydraulic symbols after ISO 1219",
    )
    R_T, R_r = 1e3 * p["R_T"], 1e3 * p["R_r"]
    s = 0.36  # the drum at 0.36 of its size
    cx, cy, Rd = 52.0, 95.0, s * R_T
    ax.add_patch(Circle((cx, cy), Rd, fc="none", ec=d.INK, lw=2.2))
    ax.add_patch(Circle((cx, cy), Rd - 3, fc="none", ec=d.INK, lw=d.THIN))
    d.cross(ax, (cx, cy))
    d.sym(ax, (cx, cy - Rd - 16), f"brake drum, $R_T$ = {R_T:g} mm", name="R_T")
    for a0 in (115.0, -65.0):
        ax.add_patch(
            Arc(
                (cx, cy), 2 * (Rd - 6), 2 * (Rd - 6), theta1=a0, theta2=a0 + 130, lw=5, color="0.55"
            )
        )
    d.note(ax, (cx - 4, cy + 12), "clamping pads\n(regular brake,\nminimum force)", fs=d.FS - 2)
    pumps = [(150.0, 135.0), (150.0, 55.0)]
    rollers = []
    for a, pc in zip((28.0, -28.0), pumps, strict=True):
        rc = (
            cx + (Rd - 3 - s * R_r) * math.cos(math.radians(a)),
            cy + (Rd - 3 - s * R_r) * math.sin(math.radians(a)),
        )
        ax.add_patch(Circle(rc, s * R_r, fc=d.FILL2, ec=d.INK, lw=d.BODY, zorder=4))
        rollers.append(rc)
        g = (112.0, pc[1])
        _line(
            ax,
            [rc, (rc[0] + 0.6 * (g[0] - rc[0]), pc[1]), (g[0] - 5, pc[1])],
            lw=d.THIN,
            ls="--",
            color="0.3",
        )
        ax.add_patch(Circle(g, 5, fc="white", ec=d.INK, lw=d.THIN, zorder=4))
        ax.add_patch(Circle((g[0] + 11, g[1]), 6, fc="white", ec=d.INK, lw=d.THIN, zorder=4))
        _line(ax, [(g[0] + 17, g[1]), (pc[0] - 12, pc[1])], lw=d.BODY)
    d.sym(ax, (cx + 6, cy + 32), f"roller, $R_r$ = {R_r:g} mm", name="R_r", fs=d.FS - 2)
    d.sym(ax, (118, pumps[0][1] + 12), "gears, $i$", name="i", fs=d.FS - 1)
    _pump(ax, pumps[0], 12, "omega_1", "")
    _pump(ax, pumps[1], 12, "omega_2", "")
    d.sym(ax, (124, pumps[0][1] - 14), "pump 1: $q$, $\\omega_1$", name="omega_1", fs=d.FS - 1)
    d.sym(ax, (124, pumps[1][1] - 14), "pump 2: $q$, $\\omega_2$", name="omega_2", fs=d.FS - 1)
    d.sym(ax, (pumps[1][0] - 30, pumps[1][1] - 20), "", name="q")
    # pressure lines in parallel: one pressure P for both pumps
    xP = 190.0
    for pc in pumps:
        _line(ax, [(pc[0], pc[1] + 12), (pc[0], pc[1] + 20), (xP, pc[1] + 20)])
        _node(ax, (xP, pc[1] + 20))
    _line(ax, [(xP, 60), (xP, pumps[0][1] + 20), (xP, 165)])
    d.sym(ax, (xP + 6, 124), "$P$", name="P", fs=d.FS + 3, ha="left")
    d.sym(
        ax,
        (xP + 6, 108),
        "one pressure for both\npumps: lines in parallel\n"
        "= hydraulic differential;\nliquid elasticity $\\beta V$",
        name="beta V",
        fs=d.FS - 2,
        ha="left",
        va="top",
    )
    # accumulator (pre-pressure P_0)
    _line(ax, [(xP, 165), (xP - 14, 165)])
    ax.add_patch(Ellipse((xP - 22, 168), 15, 20, fc="white", ec=d.INK, lw=d.BODY, zorder=4))
    _line(ax, [(xP - 29, 168), (xP - 15, 168)], lw=d.THIN, zorder=5)
    d.sym(ax, (xP - 34, 168), "accumulator, $P_0$", name="P_0", fs=d.FS - 1, ha="right")
    # throttle C_DR, set by the pedal, to the tank
    tx, ty = 238.0, 160.0
    _line(ax, [(xP, ty), (tx - 8, ty)])
    _node(ax, (xP, ty))
    ax.add_patch(Arc((tx, ty + 9), 16, 16, theta1=230, theta2=310, lw=d.BODY))
    ax.add_patch(Arc((tx, ty - 9), 16, 16, theta1=50, theta2=130, lw=d.BODY))
    d.force(ax, (tx - 9, ty - 9), (tx + 9, ty + 9), color=d.INK, lw=1.0)
    _line(ax, [(tx - 8, ty), (tx + 8, ty)], lw=d.BODY)
    _line(ax, [(tx + 8, ty), (268, ty), (268, 18)])
    d.sym(ax, (tx, ty + 18), "adjustable throttle $C_{DR}$", name="C_{DR}", fs=d.FS - 1)
    _line(ax, [(tx, ty - 12), (tx, 138)], lw=d.THIN, ls="--", color="0.3")
    _line(ax, [(222, 124), (tx, 138), (tx + 6, 134)], lw=2.0)
    ax.add_patch(Circle((tx, 138), 2.0, fc="white", ec=d.INK, zorder=5))
    d.note(ax, (218, 120), "brake pedal", fs=d.FS - 1, ha="left", va="top")
    d.block(ax, (246, 124), 14, 8, fc="white", lw=d.THIN)
    _line(ax, [(tx + 6, 134), (246, 130)], lw=d.THIN, ls="--", color="0.3")
    d.note(ax, (253, 121), "stop-light\nswitch", fs=d.FS - 2, va="top")
    # ABS branch: solenoid valve, then the relief valve, to the tank
    vy = 60.0
    _line(ax, [(xP, vy), (205, vy)])
    d.block(ax, (205, vy - 8), 16, 16, fc="white")
    _line(ax, [(208, vy - 5), (218, vy + 5)], lw=d.THIN)
    ax.add_patch(Rectangle((205, vy - 14), 16, 6, fc="0.4", ec=d.INK, lw=d.THIN))
    d.note(ax, (213, vy + 11), "solenoid\nvalve", fs=d.FS - 2, va="bottom")
    _line(ax, [(221, vy), (232, vy)])
    d.block(ax, (232, vy - 8), 16, 16, fc="white")
    d.force(ax, (235, vy - 6), (245, vy + 6), color=d.INK, lw=1.0)
    d.spring(ax, (240, vy - 8), (240, vy - 20), n=3, w=3)
    d.note(ax, (240, vy + 11), "relief\nvalve", fs=d.FS - 2, va="bottom")
    _line(ax, [(248, vy), (268, vy)])
    _node(ax, (268, vy))
    # ABS control, from the wheel speed sensor (signal lines dashed)
    d.block(ax, (196, 22), 34, 13, fc="white", lw=d.THIN)
    d.note(ax, (213, 28.5), "ABS control", fs=d.FS - 2)
    sx, sy = cx + Rd * 0.72, cy - Rd * 0.72 - 4
    ax.add_patch(Rectangle((sx - 4, sy - 3), 8, 6, fc="0.4", ec=d.INK, zorder=5))
    d.note(ax, (sx + 2, sy - 9), "wheel speed sensor", fs=d.FS - 2)
    sig = dict(lw=d.THIN, ls=(0, (4, 2)), color="0.3")
    _line(ax, [(sx, sy - 3), (sx, 28.5), (196, 28.5)], **sig)
    _line(ax, [(213, 35), (213, vy - 14)], **sig)
    # tank; suction to both pumps; leakage C_U
    _tank(ax, 268, 10)
    d.note(ax, (268, 6), "tank", fs=d.FS - 1, va="top")
    _line(ax, [(150, 43), (150, 14), (257, 14)], lw=d.THIN)
    _line(ax, [(150, 123), (150, 119), (166, 119), (166, 14)], lw=d.THIN)
    _node(ax, (166, 14))
    d.note(ax, (156, 8), "suction", fs=d.FS - 2)
    leak = dict(lw=d.THIN, ls=(0, (2, 2)))
    _line(ax, [(162, 55), (176, 55), (176, 18), (257, 18)], **leak)
    _line(ax, [(162, 135), (176, 135), (176, 55)], **leak)
    d.sym(ax, (178, 42), "leakage $C_U$", name="C_U", fs=d.FS - 2, ha="left")
    ax.set_xlim(0, 282)
    ax.set_ylim(-2, 192)
    return fig


def differential_gear(p):
    """Fig. 2: the brake gear in front view, drawn to R_T and R_r of the parameter set.
    Each shoe carries n_p rollers pressed on the drum; the rollers' gear wheels are joined by
    a parasitic (idler) gear so both turn one way; the driving roller's shaft drives a pump."""
    R_T, R_r, n_p = 1e3 * p["R_T"], 1e3 * p["R_r"], int(p["n_p"])
    fig, ax = d.sheet(
        7.4,
        7.0,
        "Paper A, Fig. 2 — differential brake gear (front view, shield removed)",
        f"drawn to scale from data/gaz3110.toml: R_T = {R_T:g} mm, R_r = {R_r:g} mm, "
        f"n_p = {n_p} rollers per shoe",
    )
    c = np.array([0.0, 0.0])
    ax.add_patch(Circle(c, R_T + 10, fc=d.FILL, ec=d.INK, lw=d.BODY))
    ax.add_patch(Circle(c, R_T, fc="white", ec=d.INK, lw=d.BODY))
    d.cross(ax, c, 14)
    d.radius(ax, c, R_T, 72, f"$R_T$ = {R_T:g} mm", "R_T", text_frac=0.45)
    d.sym(ax, (0, -R_T - 22), "brake drum (rotates with the wheel)", name="drum", fs=d.FS - 1)
    # shoes: lining band inside the drum, left and right, 120 deg each
    for a0 in (120.0, -60.0):
        ax.add_patch(Wedge(c, R_T - 1, a0, a0 + 120, width=7, fc="0.45", ec=d.INK, lw=d.THIN))
        ax.add_patch(Wedge(c, R_T - 8, a0 + 3, a0 + 117, width=10, fc=d.FILL2, ec=d.INK, lw=d.BODY))
    # rollers in the shoes' holes: n_p per shoe, on the drum surface
    rr = R_T - R_r
    angles = {"left": (160.0, 200.0), "right": (20.0, -20.0)}
    for side, (a, b) in angles.items():
        pts = []
        for ang in (a, b)[:n_p]:
            q = c + rr * np.array([math.cos(math.radians(ang)), math.sin(math.radians(ang))])
            ax.add_patch(Circle(q, R_r, fc="white", ec=d.INK, lw=d.BODY, zorder=4))
            ax.add_patch(Circle(q, 0.62 * R_r, fc="none", ec=d.INK, lw=d.THIN, ls="--", zorder=4))
            ax.add_patch(Circle(q, 3, fc=d.INK, zorder=5))
            pts.append(q)
        # idler gear between the two roller gears (so both rollers turn one way)
        m = 0.5 * (pts[0] + pts[1])
        gap = np.hypot(*(pts[1] - pts[0])) - 2 * 0.62 * R_r
        u = -m / np.hypot(*m)
        ri = 0.5 * gap  # idler meshing with both roller gears
        half = 0.5 * np.hypot(*(pts[1] - pts[0]))
        ic = m + u * math.sqrt(max((0.62 * R_r + ri) ** 2 - half**2, 0.0))
        ax.add_patch(Circle(ic, ri, fc="none", ec=d.INK, lw=d.THIN, ls="--", zorder=4))
        ax.add_patch(Circle(ic, 2.5, fc=d.INK, zorder=5))
        if side == "left":
            d.balloon(ax, "a", pts[0], (-R_T + 5, R_T * 0.82))
            d.balloon(ax, "b", pts[1], (-R_T + 5, -R_T * 0.82))
            d.balloon(ax, "c", ic, (-28, 40))
            d.radius(ax, pts[1], R_r, 0, "", "R_r")
            d.sym(
                ax,
                (pts[1][0] + R_r + 10, pts[1][1] - 0.6 * R_r),
                f"$R_r$ = {R_r:g} mm",
                name="R_r",
                fs=d.FS - 1,
                ha="left",
            )
        else:
            d.balloon(ax, "d", pts[0], (R_T - 5, R_T * 0.82))
    # working cylinder at the top, springs top and bottom, anchor (basic racks) at the bottom
    d.block(ax, (-30, R_T - 42), 60, 14, fc="white")
    for x in (-1, 1):  # the pistons push the shoes' upper ends apart
        ax.plot([30 * x, 52 * x], [R_T - 35, R_T - 35], color=d.INK, lw=2.0)
    d.note(ax, (0, R_T - 35), "working cylinder", fs=d.FS - 3)
    d.spring(ax, (-40, R_T - 55), (40, R_T - 55), n=8, w=4)
    d.note(ax, (0, R_T - 64), "top spring", fs=d.FS - 2)
    d.spring(ax, (-40, -R_T + 45), (40, -R_T + 45), n=8, w=4)
    d.note(ax, (0, -R_T + 54), "lower spring", fs=d.FS - 2)
    d.block(ax, (-12, -R_T + 12), 24, 18, fc="0.6")
    d.note(ax, (0, -R_T + 36), "basic rack", fs=d.FS - 2)
    ax.plot([-40, 40], [-8, -8], color="0.4", lw=3, solid_capstyle="butt")
    d.note(ax, (0, -16), "spacer strap / tightening levers", fs=d.FS - 2)
    d.sym(ax, (-48, 22), "gear ratio $i$\n(roller : pump)", name="i", fs=d.FS - 1)
    legend = (
        "a  driving roller: its shaft drives the pump ($q$) through a clutch\n"
        "b  driven roller\n"
        "c  parasitic (idler) gear: both rollers turn one way\n"
        f"d  the other shoe's rollers ($n_p$ = {n_p} per shoe)"
    )
    t = ax.text(-R_T - 12, -R_T - 40, legend, fontsize=d.FS - 1, va="top", ha="left")
    t.set_gid("sym:n_p")
    d.sym(ax, (R_T + 8, -R_T - 4), "", name="q")
    ax.set_xlim(-R_T - 16, R_T + 16)
    ax.set_ylim(-R_T - 95, R_T + 16)
    return fig


def calculation_scheme(p):
    """Fig. 3: the three masses of Eq. (4), the two elastic links C_T and the forces.
    Block sides grow with the cube root of the masses of the parameter set."""
    m1, m2, m3 = p["m1"], p["m2"], p["m3"]
    fig, ax = d.sheet(
        9.0,
        4.2,
        "Paper A, Fig. 3 — calculation scheme of Eq. (4)",
        f"block sizes proportional to the cube root of m_1 = {m1:g} kg, "
        f"m_2 = m_3 = {m2:.4g} kg, C_T = {p['C_T']:.5g} N/m (data/gaz3110.toml)",
    )
    base = 40.0 / m2 ** (1 / 3)
    s1, s2, s3 = (base * m ** (1 / 3) for m in (m1, m2, m3))
    y0, x1 = 0.0, 40.0
    xs = x1 + s1 + 90  # both pump masses to the right of the car
    y2 = y0 + 0.5 * s1  # pump 1 on an upper track, pump 2 on the road
    d.ground(ax, -10, x1 + s1 + 20, y0)
    d.ground(ax, xs - 20, xs + s2 + 90, y0)
    d.ground(ax, xs - 20, xs + s2 + 90, y2)
    d.block(ax, (x1, y0 + 3), s1, s1, "$m_1$\ncar (per wheel row)", name="m_1")
    mid = []
    for s, nm, yy in ((s2, "m_2", y2), (s3, "m_3", y0)):
        d.block(ax, (xs, yy + 3), s, s, f"${nm}$", name=nm)
        for x in (xs + 0.25 * s, xs + 0.75 * s):
            ax.add_patch(Circle((x, yy + 1.5), 1.5, fc="white", ec=d.INK, lw=d.THIN))
        mid.append((xs, s, yy))
    for x in (x1 + 0.2 * s1, x1 + 0.8 * s1):
        ax.add_patch(Circle((x, y0 + 1.5), 1.5, fc="white", ec=d.INK, lw=d.THIN))
    # elastic links: both from m1 (Eq. 2: C_T (X1-X2)^2/2, C_T (X1-X3)^2/2)
    for k, (x, s, yy) in enumerate(mid):
        yc = yy + 3 + 0.5 * s
        d.spring(ax, (x1 + s1, yc), (x, yc), n=7, w=5)
        d.sym(ax, (x1 + s1 + 45, yc + 11), "$C_T$", name="C_T" if k == 0 else "C_T#2")
    (xa, sa, ya), (xb, sb, yb) = mid
    # coordinates
    for x, s, nm, yy in ((x1, s1, "X_1", y0), (xa, sa, "X_2", ya), (xb, sb, "X_3", yb)):
        top = yy + 3 + s + 8
        ax.plot([x + 0.15 * s, x + 0.15 * s], [top - 4, top + 4], color=d.MOVE, lw=d.THIN)
        d.force(ax, (x + 0.15 * s, top), (x + 0.15 * s + 30, top), color=d.MOVE, lw=1.0)
        d.sym(ax, (x + 0.15 * s + 36, top), f"${nm}$", name=nm, color=d.MOVE, ha="left")
    # forces of Eq. (4): resistances against the motion (+X to the right)
    d.force(
        ax,
        (x1, y0 + 3 + 0.5 * s1),
        (x1 - 36, y0 + 3 + 0.5 * s1),
        "$F_B$",
        name="F_B",
        offset=(-16, 8),
    )
    d.note(ax, (x1 - 22, y0 + 3 + 0.5 * s1 - 10), "air", fs=d.FS - 2)
    for x, s, k, yy in ((xa, sa, 2, ya), (xb, sb, 3, yb)):
        yT, yC = yy + 3 + 0.7 * s, yy + 3 + 0.3 * s
        d.force(
            ax, (x + s + 34, yT), (x + s, yT), "$F_T$", name=f"F_T#{k}", offset=(6, 0), ha="left"
        )
        d.force(
            ax,
            (x + s + 34, yC),
            (x + s, yC),
            "$F_{CT}$",
            name=f"F_CT#{k}",
            offset=(6, 0),
            ha="left",
        )
    d.note(
        ax,
        (xa + sa + 60, ya + 3 + sa + 10),
        "pump 1 with its rollers,\nreduced to the wheel (Eq. 3)",
        fs=d.FS - 2,
        ha="left",
    )
    d.note(ax, (xb + sb + 60, yb + 3 + sb + 10), "pump 2", fs=d.FS - 2, ha="left")
    d.force(ax, (x1, -20), (x1 + 40, -20), color=d.MOVE, lw=1.0)
    d.note(ax, (x1 + 46, -20), "travel (+X); resistances act against it", ha="left", fs=d.FS - 1)
    ax.set_xlim(-30, xs + sa + 175)
    ax.set_ylim(-30, y0 + s1 + 30)
    return fig
