"""Paper B's schemes and construction figures, drawn again from brakelab's geometry:
Fig. 2 (annular pad: R_o, R_i, R_d, pad angle), Fig. 3 (TKT-300, parts 1-9), Fig. 4
(SIME 45K, parts 1-8), Fig. 5 (parallel primitives of the shoes), Fig. 6 (simulation
elements: spring element, balancing forces, force element, contact).

Inputs are parameter sets in SI units (``brakelab.numeric.drum_brake.case(...)``,
``brakelab.numeric.disc_brake.case(...)``); every length the set gives is drawn to it
(in mm). Part numbers follow the captions of paper B's Figs. 3-6. Nothing is solved here.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.patches import Arc, Circle, Polygon, Rectangle, Wedge

from brakelab.plots import drafting as d

#: paper B's part lists (captions of Figs. 3 and 4)
TKT300_PARTS = {
    1: "lever",
    2: "centrally pivoted external shoe",
    3: "rod with nuts (braking torque)",
    4: "auxiliary spring",
    5: "operating spring",
    6: "armature",
    7: "coil",
    8: "screw for gap regulation",
    9: "brake drum (not a brake element)",
}
SIME45K_PARTS = {
    1: "pad",
    2: "base",
    3: "lever of the lever-cam mechanism",
    4: "bolts for gap regulation",
    5: "moving pillar",
    6: "electromagnet",
    7: "fixed pillar",
    8: "brake disc (not a brake element)",
}


def pad_annulus(R_o, R_i, R_disc, pad_angle, k_f=1.0, R_d_drum=None):
    """Fig. 2: the contact area of an annular pad on the disc [radii in m, angle in rad].

    The pad covers R_i <= r <= R_o over theta_1..theta_2 (theta_2 - theta_1 = pad angle);
    dashed: the average friction radius of uniform wear, Eq. (7), and R_e = k_f R_ave (Eq. 6).
    """
    Ro, Ri, Rd = 1e3 * R_o, 1e3 * R_i, 1e3 * R_disc
    fig, ax = d.sheet(
        7.6,
        6.4,
        "Paper B, Fig. 2 — contact area of a caliper disc brake with an annular pad",
        "drawn to scale from data/sime45k.toml (R_o, R_i, D_disc) and "
        "data/paper_B/table1.toml (pad angle)",
    )
    c = (0.0, 0.0)
    ax.add_patch(Circle(c, Rd, fc=d.FILL, ec=d.INK, lw=d.BODY))
    ax.add_patch(Circle(c, 0.18 * Rd, fc="white", ec=d.INK, lw=d.THIN))
    d.cross(ax, c, 0.3 * Rd)
    a = math.degrees(pad_angle)
    th1, th2 = 90 - a / 2, 90 + a / 2
    ax.add_patch(
        Wedge(
            c, Ro, th1, th2, width=Ro - Ri, fc="#d6604d", ec=d.INK, lw=d.BODY, alpha=0.85, zorder=3
        )
    )
    d.note(ax, (0, 0.5 * (Ro + Ri)), "pad", fs=d.FS, zorder=6, color="white")
    R_ave = 0.5 * (Ro + Ri)
    ax.add_patch(
        Arc(
            c,
            2 * R_ave,
            2 * R_ave,
            theta1=th1 - 18,
            theta2=th2 + 18,
            lw=d.THIN,
            ls="--",
            color=d.MOVE,
            zorder=5,
        )
    )
    end = (R_ave * math.cos(math.radians(th1 - 18)), R_ave * math.sin(math.radians(th1 - 18)))
    ax.plot([end[0], Rd + 8], [end[1], 0.62 * Rd], color=d.MOVE, lw=d.THIN)
    d.sym(
        ax,
        (Rd + 10, 0.62 * Rd),
        f"$R_{{ave}}$ = {R_ave:g} mm (Eq. 7)\n$R_e = k_f R_{{ave}}$ = {k_f * R_ave:.4g} mm",
        name="R_ave",
        color=d.MOVE,
        fs=d.FS - 2,
        ha="left",
    )
    # radii: R_o and R_i along the pad edges, R_d of the disc on the other side
    d.radius(ax, c, Ro, th2, f"$R_o$ = {Ro:g} mm", "R_o", text_frac=0.62)
    d.radius(ax, c, Ri, th1, f"$R_i$ = {Ri:g} mm", "R_i", text_frac=0.5)
    d.radius(ax, c, Rd, -40, f"$R_d$ = {Rd:g} mm", "R_d", text_frac=0.5)
    # angles from the horizontal
    centre = "0.3"
    d.centreline(ax, (-1.1 * Rd, 0), (1.1 * Rd, 0), color=centre)
    for th, nm, r in ((th1, "theta_1", 0.42 * Ri), (th2, "theta_2", 0.30 * Ri)):
        ax.add_patch(Arc(c, 2 * r, 2 * r, theta1=0, theta2=th, lw=d.THIN, color="0.25"))
        q = (r * math.cos(math.radians(th)), r * math.sin(math.radians(th)))
        ax.plot(*q, "o", ms=2.5, color="0.25")
        lab = "\\theta_1" if nm == "theta_1" else "\\theta_2"
        m = math.radians(th / 2 + 8 if nm == "theta_1" else th + 14)
        k = 1.18 if nm == "theta_1" else 1.35
        d.sym(ax, (k * r * math.cos(m), k * r * math.sin(m)), f"${lab}$", name=nm, fs=d.FS)
    ax.add_patch(Arc(c, 2.15 * Ro, 2.15 * Ro, theta1=th1, theta2=th2, lw=d.THIN, color="0.25"))
    d.sym(ax, (0, 1.13 * Ro), f"$\\theta_2 - \\theta_1$ = {a:g}°", name="pad angle", fs=d.FS - 1)
    if R_d_drum is not None:
        d.note(
            ax,
            (0, -1.17 * Rd),
            f"Eq. (13) compares with the drum's $R_d$ = {1e3 * R_d_drum:g} mm (TKT-300)",
            fs=d.FS - 2,
        )
    ax.set_xlim(-1.2 * Rd, 1.75 * Rd)
    ax.set_ylim(-1.25 * Rd, 1.25 * Rd)
    return fig


# --- TKT-300 in front view -----------------------------------------------------------------
def _tkt300_geometry(p):
    R, hs, H = 1e3 * p["R_d"], 1e3 * p["h_s"], 1e3 * p["H"]
    xp = R + 30.0  # lever line: 30 mm outside the drum (lining, shoe, bracket)
    return dict(
        R=R,
        hs=hs,
        H=H,
        xp=xp,
        gap=1e3 * p["gap"],
        wrap=math.degrees(p["wrap"]),
        width=1e3 * p["width"],
    )


def _tkt300(ax, p, hide=(), gap_scale=1.0):
    """Draw the TKT-300 (front view, drum axis at the origin); return its key points."""
    g = _tkt300_geometry(p)
    R, hs, H, xp, wrap = g["R"], g["hs"], g["H"], g["xp"], g["wrap"]
    lam = g["gap"] * gap_scale
    # base and pivots
    if "base" not in hide:
        ax.add_patch(
            Rectangle((-xp - 50, -hs - 28), 2 * xp + 100, 16, fc=d.FILL2, ec=d.INK, lw=d.BODY)
        )
        for s in (-1, 1):
            ax.add_patch(
                Polygon(
                    [(s * xp - 16, -hs - 12), (s * xp + 16, -hs - 12), (s * xp, -hs + 6)],
                    closed=True,
                    fc=d.FILL2,
                    ec=d.INK,
                    lw=d.THIN,
                )
            )
    # drum
    ax.add_patch(Circle((0, 0), R, fc=d.FILL, ec=d.INK, lw=d.BODY, zorder=1))
    ax.add_patch(Circle((0, 0), 0.25 * R, fc="white", ec=d.INK, lw=d.THIN, zorder=1))
    d.cross(ax, (0, 0), 0.35 * R)
    pts = {"drum": (0.0, 0.0)}
    for s, k in ((-1, 1), (1, 2)):
        piv, top, pin = (s * xp, -hs), (s * xp, -hs + H), (s * xp, 0.0)
        pts[f"pivot{k}"], pts[f"top{k}"], pts[f"pin{k}"] = piv, top, pin
        # shoe: lining (dark) and shoe body, at the gap from the drum
        a0 = (180.0 if s < 0 else 0.0) - wrap / 2
        ax.add_patch(
            Wedge(
                (0, 0),
                R + lam + 8,
                a0,
                a0 + wrap,
                width=8,
                fc="0.35",
                ec=d.INK,
                lw=d.THIN,
                zorder=3,
            )
        )
        ax.add_patch(
            Wedge(
                (0, 0),
                R + lam + 20,
                a0,
                a0 + wrap,
                width=12,
                fc=d.FILL2,
                ec=d.INK,
                lw=d.BODY,
                zorder=3,
            )
        )
        ax.plot([s * (R + lam + 20), s * xp], [0, 0], color=d.INK, lw=3, zorder=3)
        pts[f"shoe{k}"] = (
            s * (R + lam + 14) * math.cos(math.radians(wrap / 4)),
            (R + lam + 14) * math.sin(math.radians(wrap / 4)),
        )
        # lever
        ax.plot(
            [piv[0], top[0]], [piv[1], top[1]], color=d.INK, lw=7, solid_capstyle="round", zorder=2
        )
        ax.plot(
            [piv[0], top[0]], [piv[1], top[1]], color="0.75", lw=5, solid_capstyle="round", zorder=2
        )
        pts[f"lever{k}"] = (s * xp, -hs + 0.72 * H)
        d.pivot(ax, piv, r=5, grounded=False)
        ax.add_patch(Circle(pin, 5, fc="white", ec=d.INK, lw=d.THIN, zorder=5))
        # gap-regulation screw: on the lever, bearing on a stop of the base
        if "screw" not in hide:
            ys = -hs + 0.35 * hs
            ax.plot([s * xp, s * (xp + 34)], [ys, ys], color=d.INK, lw=2.0, zorder=4)
            ax.add_patch(
                Rectangle(
                    (s * (xp + 34) - (6 if s > 0 else 0) - (0 if s > 0 else 0), ys - 4),
                    6 * s,
                    8,
                    fc="0.5",
                    ec=d.INK,
                    lw=d.THIN,
                )
            )
            ax.plot([s * (xp + 40), s * (xp + 40)], [ys - 6, -hs - 12], color=d.INK, lw=d.BODY)
            pts[f"screw{k}"] = (s * (xp + 20), ys)
    # rod (3) between the lever tops, operating spring (5) at lever 2, nuts
    yt = -hs + H
    if "rod" not in hide:
        ax.plot([-xp - 20, xp + 70], [yt, yt], color=d.INK, lw=2.2, zorder=3)
        for x in (xp + 8, xp + 66):
            ax.add_patch(Rectangle((x - 3, yt - 7), 6, 14, fc="0.4", ec=d.INK, lw=d.THIN, zorder=4))
        pts["rod"] = (0.3 * xp, yt)
    if "spring" not in hide:
        d.spring(
            ax, (xp + 11, yt), (xp + 63, yt), n=5, w=9, lw=1.6, zorder=5
        ) if False else d.spring(ax, (xp + 11, yt), (xp + 63, yt), n=5, w=9, lw=1.6)
        pts["spring"] = (xp + 37, yt + 9)
        # auxiliary spring (4): pushes the levers apart, between lever 1 and a collar
        d.spring(ax, (-xp + 6, yt - 30), (-xp + 60, yt - 30), n=4, w=6)
        ax.plot([-xp + 60, -xp + 60], [yt - 40, yt - 20], color=d.INK, lw=2)
        ax.plot([-xp + 60, -xp + 60], [yt - 20, yt], color=d.INK, lw=d.THIN)
        pts["aux"] = (-xp + 33, yt - 36)
    if "magnet" not in hide:
        # MO-300B on lever 1: coil (7) outside the lever top, armature (6) hinged above it
        cx0 = -xp - 130
        ax.add_patch(
            Rectangle((cx0, yt - 95), 110, 80, fc="#b9c9d9", ec=d.INK, lw=d.BODY, zorder=3)
        )
        for y in np.linspace(yt - 85, yt - 25, 6):
            ax.plot([cx0 + 12, cx0 + 98], [y, y], color="#5a7896", lw=d.THIN, zorder=4)
        pts["coil"] = (cx0 + 55, yt - 55)
        ax.add_patch(
            Polygon(
                [(cx0 - 5, yt - 10), (cx0 + 115, yt - 2), (cx0 + 115, yt + 10), (cx0 - 5, yt + 2)],
                closed=True,
                fc="#7f9bb5",
                ec=d.INK,
                lw=d.BODY,
                zorder=4,
            )
        )
        ax.add_patch(Circle((cx0 - 5, yt - 4), 4, fc="white", ec=d.INK, lw=d.THIN, zorder=5))
        pts["armature"] = (cx0 + 40, yt + 2)
    return g, pts


def tkt300_construction(p):
    """Fig. 3: the TKT-300 drum brake with its parts numbered as in paper B."""
    fig, ax = d.sheet(
        7.6,
        7.0,
        "Paper B, Fig. 3 — TKT-300 drum brake (front view)",
        "brakelab drawing to data/tkt300.toml: R_d, h_s (pin above pivot), "
        "H (rod above pivot), wrap angle; gap drawn x10",
    )
    g, q = _tkt300(ax, p, gap_scale=10.0)
    R, hs, H, xp = g["R"], g["hs"], g["H"], g["xp"]
    yt = -hs + H
    spots = {
        1: (q["lever2"], (xp + 70, -hs + 0.82 * H)),
        2: (q["shoe2"], (xp + 75, 0.75 * R)),
        3: (q["rod"], (0.3 * xp, yt + 45)),
        4: (q["aux"], (-xp + 60, yt - 75)),
        5: (q["spring"], (xp + 37, yt + 45)),
        6: (q["armature"], (-xp - 60, yt + 50)),
        7: (q["coil"], (-xp - 150, yt - 130)),
        8: (q["screw1"], (-xp - 70, -hs + 0.1 * hs)),
        9: ((0.5 * R, -0.55 * R), (0.45 * R, -1.2 * R)),
    }
    for n, (target, at) in spots.items():
        d.balloon(ax, n, target, at)
    d.radius(ax, (0, 0), R, 125, f"$R_d$ = {R:g} mm", "R_d", text_frac=0.55)
    d.dimension(ax, (xp, -hs), (xp, 0), f"$h_s$ = {g['hs']:g}", "h_s", offset=-40)
    d.dimension(ax, (xp, -hs), (xp, yt), f"$H$ = {H:g}", "H", offset=-100)
    ax.add_patch(
        Arc(
            (0, 0),
            2 * (R + 50),
            2 * (R + 50),
            theta1=180 - g["wrap"] / 2,
            theta2=180 + g["wrap"] / 2,
            lw=d.THIN,
            color="0.25",
        )
    )
    d.sym(ax, (-R - 58, -0.5 * R), f"wrap {g['wrap']:g}°", name="wrap", fs=d.FS - 2, ha="right")
    legend = "\n".join(f"{n}  {t}" for n, t in TKT300_PARTS.items())
    d.note(ax, (xp + 120, -hs - 40), legend, ha="left", va="bottom", fs=d.FS - 2)
    d.note(ax, (-xp, yt + 95), "lever 1 carries the\nMO-300B electromagnet", fs=d.FS - 2)
    ax.set_xlim(-xp - 190, xp + 330)
    ax.set_ylim(-hs - 60, yt + 120)
    return fig


def parallel_primitives(p):
    """Fig. 5: the two parallel primitives of the TKT-300 model. Plane01 (through the shoe's
    axis 1, its plane of symmetry) stays parallel to Plane02 (through the lever axes 3, 4):
    each shoe translates with its pin, without turning."""
    fig, ax = d.sheet(
        7.6,
        5.8,
        "Paper B, Fig. 5 — parallel primitives of the TKT-300 model",
        "rod, springs and electromagnet hidden, as in the paper; geometry from "
        "data/tkt300.toml; lever rotations and gap drawn x10",
    )
    g, q = _tkt300(ax, p, hide=("rod", "spring", "magnet", "screw"), gap_scale=10.0)
    hs, H, xp = g["hs"], g["H"], g["xp"]
    L = xp + 90
    for y, nm, tag in ((0.0, "Plane01", "Plane01"), (-hs, "Plane02", "Plane02")):
        d.centreline(ax, (-L, y), (L, y), color=d.MOVE, lw=1.2)
        d.sym(ax, (L + 6, y), nm, name=tag, color=d.MOVE, ha="left", fs=d.FS)
    for s in (-1, 1):
        x = s * (xp + 60)
        for y in (0.0, -hs):
            ax.plot([x - 4, x + 4], [y - 9, y + 9], color=d.MOVE, lw=1.0)
            ax.plot([x + 4, x + 12], [y - 9, y + 9], color=d.MOVE, lw=1.0)
    for n, xy in ((1, q["pin2"]), (2, q["drum"]), (3, q["pivot1"]), (4, q["pivot2"])):
        ax.add_patch(Circle(xy, 7, fc="white", ec=d.MOVE, lw=1.2, zorder=8))
        ax.plot(*xy, "o", ms=2.5, color=d.MOVE, zorder=9)
        off = {1: (24, 26), 2: (-26, 30), 3: (-30, -30), 4: (30, -30)}[n]
        t = ax.text(
            xy[0] + off[0],
            xy[1] + off[1],
            f"{n}",
            fontsize=d.FS,
            ha="center",
            va="center",
            color=d.MOVE,
            zorder=9,
            bbox=dict(boxstyle="circle,pad=0.25", fc="white", ec=d.MOVE),
        )
        t.set_gid(f"part:{n}")
    ax.plot(*q["pin1"], "o", ms=2.5, color=d.MOVE)
    for s, k, a1 in ((-1, "1", 66.0), (1, "2", 114.0)):
        d.moment(
            ax,
            (s * xp, -hs),
            150,
            90.0,
            a1,
            f"$\\theta_{k}$",
            name=f"theta_{k}",
            color=d.MOVE,
            fs=d.FS,
        )
    legend = (
        "1  axis of rotation of the shoe (pin on the lever)\n"
        "2  axis of rotation of the drum\n"
        "3, 4  axes of rotation of the levers\n"
        "Plane01 (symmetry plane of the shoe, through axis 1) ∥ Plane02 (through 3 and 4)"
    )
    d.note(ax, (-L, -hs - 45), legend, ha="left", va="top", fs=d.FS - 2)
    ax.set_xlim(-L - 10, L + 70)
    ax.set_ylim(-hs - 150, -hs + H + 20)
    return fig


def simulation_elements(p):
    """Fig. 6: the force elements of the TKT-300 model: 1 the spring element (k_s, F_s) between
    the lever tops, 2 the balancing forces F = F_s/2 released by the STEP of Eq. (14), 3 the
    force element T_R on the drum; and the contact of Eq. (17) at each shoe (F_n, gap lambda,
    friction mu F_n)."""
    fig, ax = d.sheet(
        7.6,
        6.6,
        "Paper B, Fig. 6 — simulation elements of the TKT-300 model",
        f"geometry from data/tkt300.toml (k_s = {p['k_s'] / 1e3:g} N/mm, "
        f"rise of the balancing force {p['rise_time']:g} s); gap drawn x10",
    )
    g, q = _tkt300(ax, p, hide=("rod", "spring", "magnet", "screw"), gap_scale=10.0)
    R, hs, H, xp, lam = g["R"], g["hs"], g["H"], g["xp"], g["gap"]
    yt = -hs + H
    # 1 spring element between the lever tops
    d.spring(ax, (-xp, yt), (xp, yt), n=10, w=10, lw=1.4, gid="spring_element")
    d.sym(ax, (0, yt + 22), "$k_s$, $F_s = k_s f$", name="k_s", fs=d.FS)
    t = ax.text(
        -xp - 30,
        yt + 30,
        "1",
        fontsize=d.FS,
        ha="center",
        va="center",
        bbox=dict(boxstyle="circle,pad=0.25", fc="white", ec=d.INK),
    )
    t.set_gid("part:1")
    ax.plot([-xp - 24, -0.6 * xp], [yt + 24, yt + 4], color=d.INK, lw=d.THIN)
    # 2 balancing forces, outward at the lever tops
    for s in (-1, 1):
        d.force(ax, (s * xp, yt - 24), (s * (xp + 70), yt - 24), None)
    d.sym(ax, (xp + 40, yt - 40), "$F = F_s/2$", name="F", color=d.FORCE, fs=d.FS)
    d.sym(ax, (-xp - 40, yt - 40), "$F = F_s/2$", name="F#2", color=d.FORCE, fs=d.FS)
    d.sym(
        ax,
        (0, yt - 55),
        "$F(t) = \\mathrm{STEP}(t, F_s/2, t_1, 0, t_2)$  (Eq. 14)",
        name="STEP",
        fs=d.FS - 1,
        color=d.FORCE,
    )
    t = ax.text(
        xp + 95,
        yt - 10,
        "2",
        fontsize=d.FS,
        ha="center",
        va="center",
        bbox=dict(boxstyle="circle,pad=0.25", fc="white", ec=d.INK),
    )
    t.set_gid("part:2")
    # 3 force element: the load torque on the drum, and the drum speed
    d.moment(ax, (0, 0), 0.55 * R, 200, 330, "$\\pm T_R$", name="T_R", text_at=(0, -0.72 * R))
    d.moment(
        ax, (0, 0), 0.4 * R, 30, 150, "$\\omega$", name="omega", color=d.MOVE, text_at=(0, 0.5 * R)
    )
    t = ax.text(
        0.55 * R,
        -0.72 * R,
        "3",
        fontsize=d.FS,
        ha="center",
        va="center",
        bbox=dict(boxstyle="circle,pad=0.25", fc="white", ec=d.INK),
    )
    t.set_gid("part:3")
    # contact at each shoe: normal force, friction, gap
    for s in (-1, 1):
        d.force(ax, (s * R, 0), (s * (R - 60), 0), None, lw=1.4)
    d.sym(ax, (R - 40, 12), "$F_n$", name="F_n", color=d.FORCE)
    d.sym(ax, (-R + 40, 12), "$F_n$", name="F_n#2", color=d.FORCE)
    d.force(ax, (R - 6, 0), (R - 6, -55), None, lw=1.2)
    d.sym(ax, (R - 16, -62), "$\\mu F_n$", name="mu F_n", color=d.FORCE, fs=d.FS - 1, ha="right")
    d.force(ax, (-R + 6, 0), (-R + 6, 55), None, lw=1.2)
    d.sym(ax, (-R + 16, 62), "$\\mu F_n$", name="mu F_n#2", color=d.FORCE, fs=d.FS - 1, ha="left")
    a = math.radians(-22.0)
    d.dimension(
        ax,
        (R * math.cos(a), R * math.sin(a)),
        ((R + 10 * lam) * math.cos(a), (R + 10 * lam) * math.sin(a)),
        "",
        "lambda",
        ext=False,
    )
    d.sym(
        ax,
        ((R + 10 * lam + 22) * math.cos(a), (R + 10 * lam + 22) * math.sin(a) - 6),
        f"$\\lambda$ = {lam:g} mm",
        name="lambda",
        fs=d.FS - 1,
        ha="left",
    )
    d.sym(
        ax,
        (R + 62, 0.75 * R),
        "contact, Eq. (17):\n$F_n = k p^n + \\mathrm{STEP}(p, 0, 0, p_{max}, d_{max})\\,\\dot p$",
        name="F_n = k p^n",
        fs=d.FS - 2,
        ha="left",
    )
    ax.set_xlim(-xp - 110, xp + 300)
    ax.set_ylim(-hs - 40, yt + 50)
    return fig


# --- SIME 45K in side view (the disc edge-on) ------------------------------------------------
def sime45k_construction(p, T_disc=0.015):
    """Fig. 4: the SIME 45K caliper, seen along the disc's plane (disc edge-on), parts
    numbered as in paper B. Pad line at R_ave; pillar pivots h_p below it; spring and
    armature H_p above the pivots (data/sime45k.toml); disc thickness from Table 1."""
    Ro, Ri, hp, Hp = (1e3 * p[k] for k in ("R_o", "R_i", "h_p", "H_p"))
    Rdisc, lam, T = 0.5e3 * p["D_disc"], 1e3 * p["gap"], 1e3 * T_disc
    fig, ax = d.sheet(
        7.4,
        7.2,
        "Paper B, Fig. 4 — SIME 45K caliper disc brake (side view, disc edge-on)",
        "brakelab drawing to data/sime45k.toml (R_o, R_i, h_p, H_p, D_disc) and "
        "Table 1 (disc 15 mm); gap drawn x20",
    )
    y_pad = 0.5 * (Ro + Ri)
    y_piv = y_pad - hp
    xpil = T / 2 + 20 * lam + 14 + 30
    # disc (8), broken below the caliper
    brk = y_piv + 40
    ax.add_patch(
        Polygon(
            [(-T / 2, brk), (-T / 2, Rdisc), (T / 2, Rdisc), (T / 2, brk + 6), (0, brk - 4)],
            closed=True,
            fc=d.FILL,
            ec=d.INK,
            lw=d.BODY,
        )
    )
    d.centreline(ax, (0, brk - 20), (0, Rdisc + 20))
    d.note(ax, (0, brk - 28), "disc broken off;\nits axis lies below", fs=d.FS - 3, va="top")
    # base (2)
    ax.add_patch(
        Rectangle((-xpil - 50, y_piv - 30), 2 * xpil + 100, 18, fc=d.FILL2, ec=d.INK, lw=d.BODY)
    )
    d.ground(ax, -xpil - 50, xpil + 50, y_piv - 30)
    pts = {}
    for s, k in ((-1, "fixed"), (1, "moving")):
        x = s * xpil
        ax.add_patch(
            Polygon(
                [(x - 14, y_piv - 12), (x + 14, y_piv - 12), (x, y_piv + 4)],
                closed=True,
                fc=d.FILL2,
                ec=d.INK,
                lw=d.THIN,
            )
        )
        ax.plot([x, x], [y_piv, y_piv + Hp + 25], color=d.INK, lw=9, solid_capstyle="round")
        ax.plot([x, x], [y_piv, y_piv + Hp + 25], color="0.75", lw=7, solid_capstyle="round")
        d.pivot(ax, (x, y_piv), r=5, grounded=False)
        pts[k] = (x, y_pad + 0.45 * (Hp - hp))
        # pad (1) with its holder, and the gap bolt (4) through the pillar
        xf = s * (T / 2 + 20 * lam)
        ax.add_patch(
            Rectangle((xf, Ri), s * 8, Ro - Ri, fc="#d6604d", ec=d.INK, lw=d.BODY, zorder=3)
        )
        ax.add_patch(
            Rectangle(
                (xf + s * 8, Ri - 8),
                s * 14,
                Ro - Ri + 16,
                fc=d.FILL2,
                ec=d.INK,
                lw=d.BODY,
                zorder=3,
            )
        )
        ax.plot([xf + s * 22, x + s * 22], [y_pad, y_pad], color=d.INK, lw=3, zorder=4)
        ax.add_patch(
            Rectangle(
                (x + s * 22 - (0 if s > 0 else 10), y_pad - 8),
                10,
                16,
                fc="0.45",
                ec=d.INK,
                lw=d.THIN,
                zorder=4,
            )
        )
        pts[f"pad_{k}"] = (xf + s * 4, Ri + 0.3 * (Ro - Ri))
        pts[f"bolt_{k}"] = (x + s * 27, y_pad)
    yH = y_piv + Hp
    # electromagnet (6) on the fixed pillar, armature on the moving one, spring between
    ax.add_patch(
        Rectangle((-xpil - 8, yH - 32), 70, 64, fc="#b9c9d9", ec=d.INK, lw=d.BODY, zorder=4)
    )
    for y in np.linspace(yH - 24, yH + 24, 5):
        ax.plot([-xpil, -xpil + 54], [y, y], color="#5a7896", lw=d.THIN, zorder=5)
    ax.add_patch(
        Rectangle((xpil - 14, yH - 30), 8, 60, fc="#7f9bb5", ec=d.INK, lw=d.BODY, zorder=4)
    )
    d.spring(ax, (-xpil + 62, yH), (xpil - 14, yH), n=5, w=8, lw=1.5)
    pts["magnet"] = (-xpil + 27, yH + 20)
    # lever-cam (3): horizontal lever from the moving pillar over the disc to the fixed side
    yl = yH - 70
    ax.plot([-xpil, xpil], [yl, yl], color=d.INK, lw=3.5, zorder=3)
    ax.add_patch(Circle((-xpil, yl), 9, fc="white", ec=d.INK, lw=d.BODY, zorder=5))
    ax.add_patch(Circle((-xpil + 3, yl), 3, fc=d.INK, zorder=6))
    ax.add_patch(Circle((xpil, yl), 4, fc="white", ec=d.INK, lw=d.THIN, zorder=5))
    pts["lever"] = (0.45 * xpil, yl)
    spots = {
        1: (pts["pad_moving"], (xpil + 75, Ri - 25)),
        2: ((xpil + 30, y_piv - 21), (xpil + 90, y_piv - 45)),
        3: (pts["lever"], (0.45 * xpil, yl + 45)),
        4: (pts["bolt_moving"], (xpil + 80, y_pad + 25)),
        5: ((xpil, y_piv + 0.3 * hp), (xpil + 75, y_piv + 0.3 * hp)),
        6: (pts["magnet"], (-xpil - 70, yH + 55)),
        7: ((-xpil, y_piv + 0.3 * hp), (-xpil - 75, y_piv + 0.3 * hp)),
        8: ((0, Rdisc - 10), (-28, Rdisc + 28)),
    }
    for n, (target, at) in spots.items():
        d.balloon(ax, n, target, at)
    d.dimension(ax, (T / 2, Ri), (T / 2, Ro), "", "R_o-R_i", offset=0, ext=False)
    d.dimension(ax, (xpil, y_piv), (xpil, y_pad), f"$h_p$ = {hp:g}", "h_p", offset=-120)
    d.dimension(ax, (xpil, y_piv), (xpil, yH), f"$H_p$ = {Hp:g}", "H_p", offset=-190)
    d.sym(
        ax,
        (xpil + 60, Ro + 50),
        f"pad: $R_i$ = {Ri:g} to $R_o$ = {Ro:g} mm",
        name="R_o",
        fs=d.FS - 2,
        ha="left",
    )
    legend = "\n".join(f"{n}  {t}" for n, t in SIME45K_PARTS.items())
    d.note(ax, (-xpil - 50, y_piv - 62), legend, ha="left", va="top", fs=d.FS - 2)
    ax.set_xlim(-xpil - 120, xpil + 230)
    ax.set_ylim(y_piv - 190, max(Rdisc, yH) + 80)
    return fig
