"""The papers' schemes and construction figures (kind ``drawing``): paper A's Figs. 1-3,
paper B's Figs. 2-6, drawn again by :mod:`brakelab.plots.car_schemes` and
:mod:`brakelab.plots.brake_schemes` from the parameter files.

Each claim draws its figure into the report and checks it without looking at it
(:mod:`brakelab.plots.drafting` tags): every symbol of the equations and every part
number of the paper's caption is on the sheet, and every dimension line is drawn at the
length of its parameter in the data file. Basis ``input``: a drawing reproduces the
paper's description, it predicts nothing.
"""

from __future__ import annotations

import math

from brakelab.data import load
from brakelab.numeric import car as C
from brakelab.numeric import disc_brake as DB
from brakelab.numeric import drum_brake as DR
from brakelab.plots import brake_schemes as BS
from brakelab.plots import car_schemes as CS
from brakelab.plots import drafting as d
from brakelab.report.registry import Result, claim


def _judge(ctx, name, fig, syms=(), parts=(), dims=None, words=()):
    """Result for drawing ``fig``: ``syms`` (``"C_T*2"``: at least twice), ``parts`` and
    ``words`` (phrases of the paper's text) present, ``dims`` ``{name: length [mm]}``
    drawn to 1e-9 relative."""

    tags = d.tags(fig)
    shown = " ".join(" ".join(d.texts(fig)).lower().split())  # line breaks as spaces
    missing = []
    for s in syms:
        base, _, k = s.partition("*")
        n = sum(
            1
            for t in tags
            if t.split(":", 1)[0] in ("sym", "dimtext") and t.split(":", 1)[1].split("#")[0] == base
        )
        if n < int(k or 1):
            missing.append(f"symbol {base}" + (f" x{k}" if k else ""))
    missing += [f"part {p}" for p in parts if f"part:{p}" not in tags]
    missing += [f"'{w}'" for w in words if w.lower() not in shown]
    off = []
    for k, v in (dims or {}).items():
        got = d.dimension_length(fig, k)
        if not (math.isfinite(got) and abs(got - v) <= 1e-9 * max(abs(v), 1.0)):
            off.append(f"{k}: drawn {got:.6g} mm, data {v:.6g} mm")
    figs = ctx.figure(name, fig)
    ok = not missing and not off
    what = (
        f"{len(syms)} symbols, {len(parts)} part numbers, {len(words)} named components, "
        f"{len(dims or {})} dimensions"
    )
    criterion = (
        "every symbol of the equations, part number of the paper's caption and "
        "component named in its text is on the sheet, and every dimension line is "
        f"drawn at its parameter's length in the data file ({what})"
    )
    note = (
        "All present and to scale."
        if ok
        else (
            ("Missing: " + ", ".join(missing) + ". " if missing else "")
            + ("Off scale: " + "; ".join(off) + "." if off else "")
        )
    )
    return Result(
        what + (" checked" if ok else " - see note"),
        "pass" if ok else "fail",
        note,
        "input",
        figs,
        criterion=criterion,
        diagnosis=None if ok else "model",
    )


@claim("A.fig1")
def a_fig1(ctx):

    p = C.parameters()
    return _judge(
        ctx,
        "A_fig1",
        CS.hydro_kinematic(p),
        syms=("P", "q", "omega_1", "omega_2", "C_{DR}", "C_U", "P_0", "beta V", "i", "R_T", "R_r"),
        words=(
            "pump 1",
            "pump 2",
            "throttle",
            "accumulator",
            "tank",
            "relief valve",
            "solenoid",
            "ABS control",
            "wheel speed sensor",
            "stop-light",
            "brake pedal",
            "clamping pads",
            "hydraulic differential",
            f"R_T$ = {1e3 * p['R_T']:g} mm",
            f"R_r$ = {1e3 * p['R_r']:g} mm",
        ),
    )


@claim("A.fig2")
def a_fig2(ctx):

    p = C.parameters()
    return _judge(
        ctx,
        "A_fig2",
        CS.differential_gear(p),
        syms=("R_T", "R_r", "i", "n_p", "q"),
        parts=("a", "b", "c", "d"),
        dims={"R_T": 1e3 * p["R_T"], "R_r": 1e3 * p["R_r"]},
        words=(
            "driving roller",
            "driven roller",
            "parasitic",
            "working cylinder",
            "top spring",
            "lower spring",
            "brake drum",
        ),
    )


@claim("A.fig3")
def a_fig3(ctx):

    p = C.parameters()
    return _judge(
        ctx,
        "A_fig3",
        CS.calculation_scheme(p),
        syms=("m_1", "m_2", "m_3", "C_T*2", "X_1", "X_2", "X_3", "F_B", "F_T*2", "F_CT*2"),
        words=(f"m_1 = {p['m1']:g} kg", f"m_3 = {p['m3']:.4g} kg", f"C_T = {p['C_T']:.5g} N/m"),
    )


@claim("B.fig2")
def b_fig2(ctx):

    p = DB.case("table5")
    ang = load("paper_B/table1.toml")["45K"]["wrap_angle"]["value"]
    fig = BS.pad_annulus(
        p["R_o"], p["R_i"], p["D_disc"] / 2, math.radians(ang), R_d_drum=DR.case("table4")["R_d"]
    )
    return _judge(
        ctx,
        "B_fig2",
        fig,
        syms=("R_o", "R_i", "R_d", "theta_1", "theta_2", "R_ave"),
        dims={"R_o": 1e3 * p["R_o"], "R_i": 1e3 * p["R_i"], "R_d": 0.5e3 * p["D_disc"]},
        words=(f"= {ang:g}°", "pad"),
    )


@claim("B.fig3")
def b_fig3(ctx):

    p = DR.case("table4")
    return _judge(
        ctx,
        "B_fig3",
        BS.tkt300_construction(p),
        parts=tuple(BS.TKT300_PARTS),
        dims={"R_d": 1e3 * p["R_d"], "h_s": 1e3 * p["h_s"], "H": 1e3 * p["H"]},
        words=tuple(BS.TKT300_PARTS.values()),
    )


@claim("B.fig4")
def b_fig4(ctx):

    p = DB.case("table5")
    return _judge(
        ctx,
        "B_fig4",
        BS.sime45k_construction(p),
        parts=tuple(BS.SIME45K_PARTS),
        dims={"h_p": 1e3 * p["h_p"], "H_p": 1e3 * p["H_p"], "R_o-R_i": 1e3 * (p["R_o"] - p["R_i"])},
        words=tuple(BS.SIME45K_PARTS.values()),
    )


@claim("B.fig5")
def b_fig5(ctx):

    fig = BS.parallel_primitives(DR.case("table4"))
    return _judge(
        ctx,
        "B_fig5",
        fig,
        syms=("Plane01", "Plane02", "theta_1", "theta_2"),
        parts=(1, 2, 3, 4),
        words=(
            "axis of rotation of the shoe",
            "axis of rotation of the drum",
            "axes of rotation of the levers",
        ),
    )


@claim("B.fig6")
def b_fig6(ctx):

    p = DR.case("table4")
    return _judge(
        ctx,
        "B_fig6",
        BS.simulation_elements(p),
        syms=("k_s", "F*2", "STEP", "T_R", "omega", "F_n*2", "mu F_n*2", "lambda"),
        parts=(1, 2, 3),
        dims={"lambda": 10 * 1e3 * p["gap"]},
        words=("Eq. (17)", "Eq. 14"),
    )
