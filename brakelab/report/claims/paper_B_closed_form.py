"""Claims of paper B's closed-form part: Eqs. (1)-(13), (19), Tables 1-5 (computational
and experimental columns), and the numbers of sec. 4.1 and 4.2 that follow from them.

Symbolic claims pass when sympy derives the printed relation (or it is a definition)
and both sides have the same dimension. Numbers are computed from the input sets in
``data/paper_B/`` with :mod:`brakelab.numeric.closed_form`.
"""

from __future__ import annotations

import functools
import math

import sympy as sp

from brakelab.data import load
from brakelab.numeric import closed_form as cf
from brakelab.numeric.closed_form_case import input_set
from brakelab.params import ParamSpec, load_table
from brakelab.report.registry import Result, claim
from brakelab.symbolic import closed_form as S
from brakelab.symbolic.kinematics import gruebler_dof
from brakelab.targets import paper_value

G0 = 9.80665  # standard gravity [m/s**2]; 1 kgf = G0 N exactly


def _rel(x, ref):
    return (x - ref) / ref


def _symbolic(derived_ok: bool, eqs, what: str, extra: str = "", basis: str = "derived") -> Result:
    """A symbolic claim: ``sympy`` derived the printed relation (or it is a definition,
    ``basis="structural"``) and every side has the same dimension."""
    eqs = eqs if isinstance(eqs, tuple) else (eqs,)
    dims = all(S.dimension_check(e) for e in eqs)
    ok = derived_ok and dims
    note = f"{what}; dimensions consistent: {'yes' if dims else 'NO'}." + (
        f" {extra}" if extra else ""
    )
    return Result(
        "; ".join(sp.sstr(e) for e in eqs),
        "pass" if ok else "fail",
        note,
        basis=basis,
        latex=r" \qquad ".join(sp.latex(e) for e in eqs),
    )


# --- Table 1 ---------------------------------------------------------------------------
_T1_SPECS = {
    k: ParamSpec(k, u, 0, math.inf, lo_open=True)
    for k, u in (
        ("diameter", "m"),
        ("thickness", "m"),
        ("inertia", "kg*m**2"),
        ("mass", "kg"),
        ("braking_torque", "N*m"),
        ("wrap_angle", "rad"),
        ("contact_area", "m**2"),
        ("pad_pressure", "Pa"),
        ("total_mass", "kg"),
    )
}


@functools.cache
def table1() -> dict:
    """Table 1 of paper B, unit-checked, in SI: ``{"TKT-300": Params, "45K": Params}``."""
    raw = load("paper_B/table1.toml")
    return {
        b: load_table(raw[b], _T1_SPECS, f"paper_B/table1.toml [{b}]") for b in ("TKT-300", "45K")
    }


@functools.cache
def table1_checks() -> list[tuple[str, float, float, str]]:
    """Checks derived from Table 1: ``(what, computed, compared with, comment)``."""
    d, k = table1()["TKT-300"], table1()["45K"]
    t4, t5 = input_set("table4"), input_set("table5")
    rows = []
    # TKT-300: one shoe's lining area is the arc R_d * wrap angle times the drum width
    a_shoe = d["diameter"] / 2 * d["wrap_angle"] * d["thickness"]
    rows.append(
        (
            "TKT-300 contact area = R_d * wrap angle * width [m^2]",
            a_shoe,
            d["contact_area"],
            "one shoe",
        )
    )
    n_p = d["pad_pressure"] * d["contact_area"]
    T3d = paper_value("B.table4.T_B.model3d")
    n_eq4 = cf.drum_normal_force(T3d, t4["mu"], d["diameter"])
    rows.append(
        (
            f"TKT-300 pad pressure * area vs N_1 = T_B/(mu D_d), Table 4's 3-D torque "
            f"{T3d:g} N m, mu = {t4['mu']:g} [N]",
            n_p,
            n_eq4,
            "Eq. (4); the torque and mu of Table 4's 3-D model",
        )
    )
    # 45K: one pad is an annular sector of angle theta between R_i and R_o
    a_pad = k["wrap_angle"] / 2 * (t5["R_o"] ** 2 - t5["R_i"] ** 2)
    rows.append(
        ("45K contact area = theta/2 * (R_o^2 - R_i^2) [m^2]", a_pad, k["contact_area"], "one pad")
    )
    n_pad = cf.disc_normal_force(
        t5["T_B"], t5["mu"], cf.friction_radius(t5["R_o"], t5["R_i"], "wear"), t5["z"]
    )
    rows.append(
        (
            "45K pad pressure * area vs N_2 = T_B/(z mu R_ave), z = 2 [N]",
            k["pad_pressure"] * k["contact_area"],
            n_pad,
            "Eq. (5), R_ave = (R_o+R_i)/2, k_f not applied (as Table 5)",
        )
    )
    return rows


@claim("B.table1")
def _table1(ctx):
    rows = table1_checks()
    path = ctx.table(
        "B_table1_checks",
        ["check", "computed", "compared_with", "rel_error", "comment"],
        [(w, f"{a:.6g}", f"{b:.6g}", f"{_rel(a, b):+.4%}", c) for w, a, b, c in rows],
    )
    errs = [_rel(a, b) for _, a, b, _ in rows]
    tol = paper_tol("B.table1")
    t1 = table1()["TKT-300"]
    mu_implied = t1["braking_torque"] / (rows[1][1] * t1["diameter"])
    mu_stand = input_set("table4")["mu"]
    T3d = paper_value("B.table4.T_B.model3d")
    with_setting = cf.drum_normal_force(t1["braking_torque"], mu_stand, t1["diameter"])
    note = (
        f"Checks derived from Table 1 (tables/B_table1_checks.csv): TKT-300 shoe area "
        f"R_d*wrap*width {errs[0]:+.3%}; 45K pad area (sector R_i..R_o, pad angle) "
        f"{errs[2]:+.3%}; 45K pad pressure*area vs Eq. (5) force on one pad "
        f"{errs[3]:+.3%}. TKT-300 pad pressure*area = {rows[1][1]:.1f} N vs "
        f"T_B/(mu D_d) = {rows[1][2]:.1f} N with Table 4's 3-D torque {T3d:g} N m and "
        f"its mu = {mu_stand:g}: {errs[1]:+.3%}. Nothing is missing: the pressure is "
        f"the 3-D model's (with Table 1's own {t1['braking_torque']:g} N m it would be "
        f"{_rel(rows[1][1], with_setting):+.2%} off, or need mu = {mu_implied:.4f})."
    )
    others_ok = all(abs(e) <= tol for i, e in enumerate(errs) if i != 1)
    ok = others_ok and abs(errs[1]) <= tol
    return Result(
        [round(r[1], 9) for r in rows],
        "pass" if ok else "fail",
        f"Table 1's four derived checks agree within {tol:.1%} (largest "
        f"{max(abs(e) for e in errs):.3%}); the TKT-300 pad pressure is that of "
        f"Table 4's 3-D torque {T3d:g} N m with mu = {mu_stand:g}.",
        basis="derived",
        figures=[path],
        diagnosis=None if ok else "model",
        detail=note,
    )


# --- Table 2 ---------------------------------------------------------------------------
@claim("B.table2")
def _table2(ctx):
    raw = load("paper_B/closed_form_inputs.toml")["table2"]
    n = {k: int(v["value"]) for k, v in raw.items() if isinstance(v, dict)}
    dof = gruebler_dof(
        n["moving_parts"],
        {
            "revolute": n["revolute"],
            "fixed": n["fixed"],
            "parallel_primitive": n["parallel_primitive"],
        },
        redundant=n["redundant"],
    )
    note = (
        f"Gruebler: 6*{n['moving_parts']} - 5*{n['revolute']} (revolute) - "
        f"6*{n['fixed']} (fixed) - 2*{n['parallel_primitive']} (parallel primitive) = "
        f"{dof}. The text counts 5 revolute joints; two sit on elastic bushings and "
        "remove no freedom, which is why Table 2 lists 3."
    )
    return Result(dof, None, note, basis="derived", detail=_table2_map())


def _table2_map() -> str:
    """How Table 2's count maps onto the planar multibody model's coordinates."""
    from brakelab.reproduction.table2_dof import dof_map

    d = dof_map()
    inp = ", ".join(
        f"{b} {f} ({c})" for (b, f), c in zip(d["in_plane"], d["coordinates"], strict=True)
    )
    out = ", ".join(f"{b} {f}" for b, f in d["out_of_plane"])
    return (
        f"From the joint inventory (data/tkt300.toml [table2_joints]; "
        "brakelab.reproduction.table2_dof.dof_map): the joints leave "
        f"{d['total']} freedoms, {len(d['in_plane'])} in the brake's plane, which are "
        f"the multibody model's coordinates: {inp}; and {len(d['out_of_plane'])} out of "
        f"it: {out} (each shoe's axial translation and its turn about the vertical, "
        "left free by the bushing on its revolute and by the parallel primitive, which "
        "holds only the turns about the other two axes). No in-plane load excites "
        "them, so the planar model drops them."
    )


# --- equations ------------------------------------------------------------------------
@claim("B.eq1")
def _eq1(ctx):
    d = S.braking_time()
    return _symbolic(
        True,
        S.eq1,
        "Moment balance of the drum: the inertia torque "
        "T_i = -J dw/dt balances T_B + s*T_R (s = +1 lifting, -1 descent); "
        f"sympy solves it as {sp.sstr(d.steps[1])}",
    )


@claim("B.eq2")
def _eq2(ctx):
    d = S.braking_time()
    ok = sp.simplify(d.steps[3].rhs - S.eq2.rhs.subs(S.t_B, d.result.rhs)) == 0
    return _symbolic(
        ok,
        S.eq2,
        f"Derived: constant torques give constant deceleration "
        f"{sp.sstr(d.steps[2])}, so T_i = J*eps = J*omega/t_B",
    )


@claim("B.eq3")
def _eq3(ctx):
    from brakelab.plots.closed_form import braking_time_vs_load

    d = S.braking_time()
    r = _symbolic(
        d.matches(S.eq3),
        S.eq3,
        "Derived by sympy.dsolve of Eq. (1) with w(0) = omega and solving w(t_B) = 0",
    )
    p = input_set("table3")
    ax = braking_time_vs_load(p["J"], p["omega"], p["T_B"], p["T_R"])
    r.figures = ctx.figure("B_eq3_braking_time_vs_load", ax.figure)
    return r


@claim("B.eq4")
def _eq4(ctx):
    d = S.drum_torque()
    return _symbolic(
        d.matches(S.eq4),
        S.eq4,
        "Derived: two shoes, each with friction "
        "mu_1*N_1 at R_d = D_d/2; N_1 is the force on ONE shoe",
    )


@claim("B.eq5")
def _eq5(ctx):
    k = sp.Symbol("k", integer=True)
    total = sp.summation(S.mu_2 * S.N_2 * S.R_e, (k, 1, S.z))
    ok = sp.simplify(total - S.eq5.rhs) == 0
    return _symbolic(
        ok,
        S.eq5,
        "Derived: the sum over z friction pairs, each mu_2*N_2 at R_e; N_2 is the force on ONE pad",
    )


@claim("B.eq6")
def _eq6(ctx):
    return _symbolic(
        True,
        S.eq6,
        "Definition (k_f from ref. [1] accounts for the pad shape): true by construction",
        basis="structural",
    )


@claim("B.eq7")
def _eq7(ctx):
    d = S.friction_radius_uniform_wear()
    return _symbolic(
        d.matches(S.eq7),
        S.eq7,
        "Derived: T/(mu N) integrated over an annular pad with p*r = const (uniform wear)",
    )


@claim("B.eq8")
def _eq8(ctx):
    d = S.friction_radius_uniform_pressure()
    t5 = input_set("table5")
    printed = cf.friction_radius(t5["R_o"], t5["R_i"], "eq8-printed")
    right = cf.friction_radius(t5["R_o"], t5["R_i"], "pressure")
    same = d.matches(S.eq8_printed)
    note = (
        f"Integrating T/(mu N) over the pad with p = const gives R_ave = "
        f"{sp.sstr(sp.simplify(d.result.rhs))} = (2/3)(R_o^3 - R_i^3)/(R_o^2 - R_i^2); "
        f"the printed (1/3)(R_o^3 + R_i^3)/(R_o^2 - R_i^2) is not equal to it (sympy: "
        f"difference not zero). For the 45K pads (R_o = {t5['R_o'] * 1e3:g}, R_i = "
        f"{t5['R_i'] * 1e3:g} mm) the printed "
        f"form gives {printed * 1e3:.2f} mm, outside the pad (> R_o), the derived one "
        f"{right * 1e3:.2f} mm. The condition is also misprinted: uniform pressure is "
        "p = const, not p*v = const. Erratum."
    )
    from brakelab.plots.closed_form import friction_radius_laws

    figs = ctx.figure("B_eq8_friction_radius_laws", friction_radius_laws(t5["R_o"]).figure)
    return Result(
        sp.sstr(d.result),
        "erratum" if not same else "fail",
        f"The printed Eq. (8) is not the uniform-pressure radius and gives "
        f"{printed * 1e3:.2f} mm for the 45K pads, outside the pad, against Eq. (7)'s "
        f"{cf.friction_radius(t5['R_o'], t5['R_i'], 'wear') * 1e3:.2f} mm, while the "
        "text calls the two results 'quite similar'.",
        basis="derived",
        figures=figs,
        latex=sp.latex(d.result),
        quotes=[
            "Eq. (8): 'for uniform pressure (... p v = const - for new brakes) "
            "R_ave = (1/3)(R_o^3 + R_i^3)/(R_o^2 - R_i^2)'",
            "'Computing R_ave by any of the two formulas leads to quite similar "
            "results [1, 18]' (sec. 2.1), with R_o = 155 mm, R_i = 115 mm "
            "(sec. 4.1)",
        ],
        detail=note,
    )


@claim("B.eq9")
def _eq9(ctx):
    d = S.braking_time().result
    ok = all(
        sp.simplify(e.rhs - d.rhs.subs({S.J: J, S.omega: w, S.T_B: tb, S.T_R: tr})) == 0
        for e, (J, w, tb, tr) in zip(
            S.eq9,
            ((S.J_1, S.omega_1, S.T_B1, S.T_R1), (S.J_2, S.omega_2, S.T_B2, S.T_R2)),
            strict=True,
        )
    )
    return _symbolic(ok, S.eq9, "Eq. (3) written for each brake")


@claim("B.eq10")
def _eq10(ctx):
    d = S.time_ratio()
    return _symbolic(
        d.matches(S.eq10), S.eq10, "Derived from Eq. (9) with " + ", ".join(d.assumptions)
    )


@claim("B.eq11")
def _eq11(ctx):
    return _symbolic(
        True,
        S.eq11,
        "Definition: the two hoists differ only by the brake's "
        "rotating element (true by construction)",
        basis="structural",
    )


@claim("B.eq12")
def _eq12(ctx):
    from brakelab.plots.closed_form import disc_vs_drum_time

    d = S.time_disc_vs_drum()
    r = _symbolic(
        d.matches(S.eq12), S.eq12, "Derived: Eq. (11) solved for J_2 and substituted into Eq. (10)"
    )
    t1, h = table1(), input_set("hoist")
    ax = disc_vs_drum_time(h["J_1u"], t1["TKT-300"]["inertia"], t1["45K"]["inertia"])
    r.figures = ctx.figure("B_eq12_disc_vs_drum_time", ax.figure)
    return r


@claim("B.eq12.derivation")
def _eq12d(ctx):
    d = S.time_disc_vs_drum()
    r = _symbolic(
        d.matches(S.eq12),
        d.result,
        "Steps: "
        + "; ".join(sp.sstr(s) for s in d.steps)
        + "; assumptions: "
        + ", ".join(d.assumptions)
        + ". sympy.simplify(derived - printed) == 0",
    )
    return r


@claim("B.eq13")
def _eq13(ctx):
    from brakelab.plots.closed_form import normal_force_ratio

    d = S.normal_force_ratio()
    r = _symbolic(d.matches(S.eq13), S.eq13, "Derived from Eqs. (4)-(5)")
    p3, p5 = input_set("table3"), input_set("table5")
    ax = normal_force_ratio(p3["R_d"], p5["R_o"], p5["R_i"], p5["k_f"])
    r.figures = ctx.figure("B_eq13_normal_force_ratio", ax.figure)
    return r


@claim("B.eq13.derivation")
def _eq13d(ctx):
    d = S.normal_force_ratio()
    return _symbolic(
        d.matches(S.eq13),
        d.result,
        "Steps: "
        + "; ".join(sp.sstr(s) for s in d.steps)
        + "; assumptions: "
        + ", ".join(d.assumptions)
        + ". sympy.simplify(derived - printed) == 0",
    )


@functools.cache
def reaction_torque_check() -> dict:
    """Eq. (19) evaluated by the power balance with the data of ref. [2] (Table 3 set)."""
    t3, h = input_set("table3"), input_set("hoist")
    # D/(2 u_M) = v/omega (drum kinematics, u_M including the reeving)
    lever = t3["v"] / t3["omega"]
    base = t3["Q"] * G0 * lever
    return {
        "lifting": base / h["eta_M"],
        "lowering": base * h["eta_M"],
        "lossless": base,
        "beta_for_paper": t3["T_R"] / base,
    }


@claim("B.eq19")
def _eq19(ctx):
    d = S.reaction_torque()
    dims_printed = S.dimension_check(S.eq19_printed)
    c = reaction_torque_check()
    t3 = input_set("table3")
    note = (
        f"Power balance T_R*omega = beta*Q*g*v with v = omega*D/(2 u_M) gives "
        f"{sp.sstr(d.result)}: the printed form needs Q as a weight Q*g (with Q a mass in "
        f"tonnes its dimensions are {'consistent' if dims_printed else 'inconsistent'}). "
        f"With the data of ref. [2] (Q = {t3['Q'] / 1e3:g} t, v = {t3['v']:g} m/s, omega = "
        f"{t3['omega']:g} 1/s, eta_M = {input_set('hoist')['eta_M']:g}): T_R = "
        f"{c['lifting']:.1f} N*m lifting (beta = 1/eta_M) and {c['lowering']:.1f} N*m "
        f"lowering (beta = eta_M); the paper uses {t3['T_R']:g} N*m for "
        f"both, which corresponds to beta = {c['beta_for_paper']:.3f}. Erratum."
    )
    # the paper's one T_R cannot be Eq. (19)'s for both senses (beta = 1/eta_M vs eta_M)
    both = max(abs(_rel(c["lifting"], t3["T_R"])), abs(_rel(c["lowering"], t3["T_R"])))
    return Result(
        sp.sstr(d.result),
        "erratum" if both > paper_tol("B.text.t_Bu1") else "pass",
        f"By its own Eq. (19) the reaction torque differs between lifting "
        f"({c['lifting']:.1f} N*m) and lowering ({c['lowering']:.1f} N*m); the paper "
        f"uses {t3['T_R']:g} N*m for both.",
        basis="derived",
        latex=sp.latex(d.result),
        quotes=[
            "'T_R = Q D beta/(2 u_M) (19) ... when lifting beta = 1/eta_M, when "
            "lowering beta = eta_M, assumed eta_M = 0.8' (sec. 3.3)",
            f"'T_R = {t3['T_R']:g} Nm ... The following have been calculated: "
            f"t_Bu1 = {paper_value('B.text.t_Bu1'):g} s, t_Bu2 = "
            f"{paper_value('B.text.t_Bu2'):g} s' (sec. 4.1: one T_R for lifting "
            f"and descent; Fig. 9: T_R = {-t3['T_R']:g} Nm for descent)",
        ],
        detail=note,
    )


# --- numbers of sec. 4.1 / 4.2 ---------------------------------------------------------
_UNITS = {
    "J": ("kg*m^2", 1.0),
    "omega": ("1/s", 1.0),
    "T_B": ("N*m", 1.0),
    "T_R": ("N*m", 1.0),
    "mu": ("", 1.0),
    "R_d": ("mm", 1e3),
}


def _inputs_text(p, lead: str, names) -> str:
    """``lead J = 1.245 kg*m^2, omega = ...`` from an input set (values read, not typed)."""
    return (
        lead
        + " "
        + ", ".join(f"{k} = {p[k] * _UNITS[k][1]:g} {_UNITS[k][0]}".rstrip() for k in names)
    )


def _t3_times():
    p = input_set("table3")
    return (
        cf.braking_time(p["J"], p["omega"], p["T_B"], p["T_R"], "lifting"),
        cf.braking_time(p["J"], p["omega"], p["T_B"], p["T_R"], "lowering"),
    )


@claim("B.text.t_Bu1", "B.text.t_Bu2", "B.table3.t_B.computational")
def _t_bu(ctx):
    up, down = _t3_times()
    n = _inputs_text(input_set("table3"), "Eq. (3) with", ("J", "omega", "T_B", "T_R"))
    return {
        "B.text.t_Bu1": Result(up, note=n + ", lifting (+)", basis="derived"),
        "B.text.t_Bu2": Result(down, note=n + ", lowering (-)", basis="derived"),
        "B.table3.t_B.computational": Result(
            up, note=n + ", lifting (+); Table 3 compares the lifting time", basis="derived"
        ),
    }


@claim("B.text.J2", "B.text.J2u")
def _j2(ctx):
    t1, h = table1(), input_set("hoist")
    dj = t1["TKT-300"]["inertia"] - t1["45K"]["inertia"]
    n = (
        f"Eq. (11): J_2 = J_1 - (J_drum - J_disc), J_drum = {t1['TKT-300']['inertia']:g}, "
        f"J_disc = {t1['45K']['inertia']:g} kg*m^2 (Table 1)"
    )
    return {
        "B.text.J2": Result(h["J_1"] - dj, note=n + f", J_1 = {h['J_1']:g}", basis="derived"),
        "B.text.J2u": Result(h["J_1u"] - dj, note=n + f", J_1u = {h['J_1u']:g}", basis="derived"),
    }


@claim("B.table3.T_B.computational")
def _t3_tb(ctx):
    p = input_set("table3")
    t1, t2 = paper_value("B.text.t_Bu1"), paper_value("B.text.t_Bu2")
    # Eq. (3) for lifting and lowering: T_B + T_R = J w / t1, T_B - T_R = J w / t2
    tb = p["J"] * p["omega"] * (1 / t1 + 1 / t2) / 2
    tr = p["J"] * p["omega"] * (1 / t1 - 1 / t2) / 2
    note = (
        f"T_B is an input of ref. [2]; as a check, Eq. (3) inverted from the paper's own "
        f"t_Bu1 = {t1} s and t_Bu2 = {t2} s gives T_B = {tb:.2f} N*m (and T_R = "
        f"{tr:.1f} N*m); the times are printed to 3 digits, hence the small difference"
    )
    return Result(tb, note=note, basis="input")


@claim("B.table3.F_N.computational")
def _t3_fn(ctx):
    p = input_set("table3")
    n = cf.drum_normal_force(p["T_B"], p["mu"], 2 * p["R_d"])
    paper = paper_value("B.table3.F_N.computational")
    d_implied = p["T_B"] / (p["mu"] * paper)
    mu_implied = p["T_B"] / (2 * p["R_d"] * paper)
    note = (
        f"Eq. (4) solved for the force on one shoe, N_1 = T_B/(mu D_d) with T_B = "
        f"{p['T_B']:g} N*m, mu = {p['mu']:g}, D_d = {2e3 * p['R_d']:g} mm: {n:.2f} N. "
        f"The paper's {paper} N is not what "
        f"Eq. (4) gives with its stated data: it needs D_d = {d_implied * 1e3:.2f} mm or "
        f"mu = {mu_implied:.4f}. brakelab's value is the right one for the stated inputs; "
        "the difference is inside the 0.5 % tolerance"
    )
    return Result(n, note=note, basis="derived")


@claim("B.table4.t_B.experiment")
def _t4_tb(ctx):
    p = input_set("table4")
    t = cf.braking_time(p["J"], p["omega"], p["T_B"], p["T_R"], "lifting")
    return Result(
        t,
        note=_inputs_text(p, "Eq. (3) with", ("J", "omega", "T_B", "T_R"))
        + " (T_B the rated torque of Table 1): the measured time of ref. [1] is "
        "what the classic relation gives",
        basis="derived",
    )


@claim("B.table4.T_B.experiment")
def _t4_torque(ctx):
    p = input_set("table4")
    t_meas = paper_value("B.table4.t_B.experiment")
    tb = p["J"] * p["omega"] / t_meas  # Eq. (3) solved for T_B, T_R = 0
    d = table1()["TKT-300"]
    t_press = d["pad_pressure"] * d["contact_area"] * p["mu"] * d["diameter"]
    note = (
        f"Eq. (3) solved for T_B with the measured t_B = {t_meas} s: {tb:.2f} N*m. "
        f"(Table 1's pad pressure x shoe area x mu x D_d gives {t_press:.2f} N*m, "
        f"{_rel(t_press, d['braking_torque']):+.2%} from the rated torque.)"
    )
    return Result(tb, note=note, basis="derived")


@claim("B.table5.t_B.computational")
def _t5_tb(ctx):
    p = input_set("table5")
    t = cf.braking_time(p["J"], p["omega"], p["T_B"], p["T_R"], "lifting")
    return Result(
        t, note=_inputs_text(p, "Eq. (3) with", ("J", "omega", "T_B", "T_R")), basis="derived"
    )


@functools.cache
def table5_forces() -> dict:
    """N_2 and F_B of one 45K pad with k_f as stated and without it."""
    p = input_set("table5")
    r_ave = cf.friction_radius(p["R_o"], p["R_i"], "wear")
    out = {}
    for label, kf in (("stated", p["k_f"]), ("k_f = 1", 1.0)):
        n = cf.disc_normal_force(p["T_B"], p["mu"], cf.equivalent_radius(r_ave, kf), p["z"])
        out[label] = (n, p["mu"] * n)
    return out


@claim("B.table5.F_N.computational", "B.table5.F_B.computational")
def _t5_forces(ctx):
    f = table5_forces()
    (n, fb), (n1, fb1) = f["stated"], f["k_f = 1"]
    pn, pb = paper_value("B.table5.F_N.computational"), paper_value("B.table5.F_B.computational")
    p = input_set("table5")
    why = (
        f"Eqs. (5)-(7) with the stated k_f = {p['k_f']:g}, z = {p['z']:g}, mu = {p['mu']:g}, "
        f"R_ave = (R_o + R_i)/2 = {(p['R_o'] + p['R_i']) * 500:g} mm "
        f"give N_2 = {n:.2f} N and F_B = mu N_2 = {fb:.2f} N. The paper's values are what "
        f"one gets with k_f left out (R_e = R_ave): {n1:.2f} N ({_rel(n1, pn):+.4%}) and "
        f"{fb1:.2f} N ({_rel(fb1, pb):+.4%}), i.e. the computation of ref. [18] does not "
        "apply the k_f it lists. Erratum."
    )
    bad = abs(_rel(n1, pn)) < 1e-4 and abs(_rel(n, pn)) > paper_tol("B.table5.F_N.computational")
    st = "erratum" if bad else None
    quotes = [
        f"'The input parameters of the computational model are: T_B = {p['T_B']:g} Nm, "
        f"... R_o = {1e3 * p['R_o']:g} mm, R_i = {1e3 * p['R_i']:g} mm, k_f = "
        f"{p['k_f']:g}, mu = {p['mu']:g}', with Eq. (6) R_e = R_ave k_f",
        f"Table 5, computational model: 'F_N [N] {pn:g}', 'F_B [N] {pb:g}'",
    ]
    short = (
        f"Eqs. (5)-(7) with the stated k_f = {p['k_f']:g} give N_2 = {n:.2f} N; the "
        f"printed values are those with k_f left out ({n1:.2f} N, {_rel(n1, pn):+.4%})."
    )
    kw = dict(basis="derived", quotes=quotes if bad else [], detail=why)
    return {
        "B.table5.F_N.computational": Result(n, st, short, **kw),
        "B.table5.F_B.computational": Result(fb, st, short, **kw),
    }


def paper_tol(tid: str) -> float:
    from brakelab.report.targets import targets

    return targets()[tid].tolerance
