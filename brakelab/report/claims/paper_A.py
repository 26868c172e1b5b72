"""Claims of paper A (differential braking device): Eqs. (1)-(6), Figs. 4-6, text numbers.

One parameter set (``data/gaz3110.toml``) serves every claim. Which reported numbers
were used to identify parameters (``basis="fitted"``) and which are predictions is
declared in :mod:`brakelab.reproduction.car_identify`.
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp

from brakelab.numeric import car as C
from brakelab.plots import car as plots
from brakelab.report.registry import Result, claim
from brakelab.reproduction import car_identify as ID
from brakelab.symbolic import car as S
from brakelab.targets import paper_value


@functools.cache
def runs():
    """The simulations behind the claims, at the stored parameters (on scipy's path,
    :data:`brakelab.reproduction.car_identify.METHOD`)."""
    p_std = dict(C.parameters(C.STANDARD_KEYS))
    p_dif = dict(C.parameters(C.DIFFERENTIAL_KEYS))
    std = C.simulate(p_std, method=ID.METHOD)
    dif = C.simulate(p_dif, method=ID.METHOD)
    # the differential brake with unequal wheels (m3 = 1.25 m2): one pressure, equal forces
    asym = C.simulate({**p_dif, "m3": 1.25 * p_dif["m2"]}, method=ID.METHOD)
    return {"p_std": p_std, "p_dif": p_dif, "std": std, "dif": dif, "asym": asym}


def _basis(tid):
    if tid in ID.FIT_STANDARD or tid in ID.FIT_DIFFERENTIAL:
        return "fitted"
    return "predicted"


def _sources(names):
    p = C.parameters()
    return "; ".join(f"{k}: {p.sources[k].split('(')[0].strip()}" for k in names)


# --- symbolic claims -----------------------------------------------------------------------
@claim("A.eq1", "A.eq2")
def energies(ctx):
    M, K = S.mass_stiffness()
    xs = sp.Matrix(S.COORDS)
    vs = xs.diff(S.t)
    T_back = sp.expand((vs.T * M * vs)[0] / 2)
    Pi_back = sp.expand((xs.T * K * xs)[0] / 2)
    ok1 = sp.simplify(T_back - S.T_eq1) == 0
    ok2 = sp.simplify(Pi_back - S.Pi_eq2) == 0
    return {
        "A.eq1": Result(
            sp.sstr(S.T_eq1),
            "pass" if ok1 else "fail",
            "T = m1/2 X1'^2 + m2/2 X2'^2 + m3/2 X3'^2; its Hessian is the mass matrix "
            f"M = {sp.sstr(M)}; v'Mv/2 gives T back (simplify == 0). The print lost "
            "the dots and the squares' placement.",
            "derived",
            latex=sp.latex(S.T_eq1),
        ),
        "A.eq2": Result(
            sp.sstr(S.Pi_eq2),
            "pass" if ok2 else "fail",
            "Pi = C_T/2 (X1 - X2)^2 + C_T/2 (X1 - X3)^2; Hessian K = "
            f"{sp.sstr(K)}; x'Kx/2 gives Pi back (simplify == 0). The print lost "
            "the minus signs in (X1 - X2), (X1 - X3) and the squares.",
            "derived",
            latex=sp.latex(S.Pi_eq2),
        ),
    }


@claim("A.eq3")
def eq3(ctx):
    d = S.reduced_pump_mass()
    ok = sp.simplify(d.result.rhs - S.m2_eq3_printed) == 0
    # the same kinetic energy with the kinematics behind Eq. (5)
    w_r5 = S.i * S.R_T * S.v / (S.R_r * S.R_K)
    m = sp.Symbol("m")
    (m2_5,) = sp.solve(sp.Eq(S.n_p * S.J_r * w_r5**2 / 2, m * S.v**2 / 2), m)
    ratio = sp.simplify(m2_5 / S.m2_eq3_printed)
    status = "erratum" if ok and ratio != 1 else ("pass" if ok else "fail")
    return Result(
        sp.sstr(d.result),
        status,
        "Eq. (3) is derived as printed, but with the pump speed that Eq. (5) implies "
        f"for the wheel speed the same kinetic energy gives Eq. (3) times "
        f"{sp.sstr(ratio)}: the two printed equations reduce the pump to different "
        "points (drum surface vs wheel).",
        "derived",
        latex=sp.latex(d.result),
        quotes=[
            "Eq. (3): m2 = m3 = J_r i^2 n_p / R_r^2, with 'm2, m3 - the mass of "
            "the first and second hydraulic pumps correspondently are specified "
            "to a wheel shaft' (sec. 3)",
            "Eq. (5): F_T = P q eta R_T i / (2 pi R_r R_K), 'the braking force on "
            "a car wheel' (sec. 3), whose power balance F_T v = eta P q w_p/(2 pi) "
            "needs the pump at w_p = i R_T v/(R_r R_K)",
        ],
        detail="Derived from the roller kinetic energy n_p J_r w_r^2/2 = m2 v^2/2 "
        "with w_r = i v/R_r: m2 = J_r i^2 n_p/R_r^2, as printed. Eq. (5) implies "
        "the pump turns at w_p = i R_T v/(R_r R_K) for the wheel speed v (A.eq5); "
        f"with that one coordinate the same energy gives m2 = {sp.sstr(m2_5)}. "
        "brakelab identifies m2 directly, so no number depends on the choice.",
    )


@claim("A.eq4")
def eq4(ctx):
    derived = S.lagrange_equations().result
    hand = S.eq4_hand(S.F_T2, S.F_T3)
    ok = all(
        sp.simplify((a.lhs - a.rhs) - (b.lhs - b.rhs)) == 0
        for a, b in zip(derived, hand, strict=True)
    )
    latex = r" \\ ".join(sp.latex(e) for e in derived)
    return Result(
        "; ".join(sp.sstr(e) for e in derived),
        "pass" if ok else "fail",
        "Lagrange's equations of the 2nd kind from T (Eq. 1), Pi (Eq. 2) and the "
        "virtual work dW = -F_B dX1 - (F_T2 + F_CT) dX2 - (F_T3 + F_CT) dX3 equal the "
        "printed Eq. (4) after restoring what the print lost. Restored: the "
        "second-derivative dots, the minus signs in (X1 - X2), (X1 - X3), the '=' signs "
        "and the minus "
        "signs of -F_B and -F_T - F_CT (forces oppose forward motion). F_CT is kept on "
        "the pump/wheel rows as printed (simplify(derived - printed) == 0 row by row).",
        "derived",
        latex=r"\begin{aligned}" + latex.replace("=", "&=") + r"\end{aligned}",
    )


@claim("A.eq5")
def eq5(ctx):
    d = S.braking_force()
    ok = sp.simplify(d.result.rhs - S.F_T_eq5_printed) == 0
    return Result(
        sp.sstr(d.result),
        "pass" if ok else "fail",
        "From the pump power balance F_T v = eta P q w_p/(2 pi) with w_p = i R_T v/"
        "(R_r R_K) (wheel at v/R_K, drum surface R_T v/R_K, roller over R_r, gearing "
        "i): F_T = P q eta i R_T/(2 pi R_r R_K), as printed (simplify == 0). Note: for "
        "a pump driven by the wheel, losses would divide by eta; only the product "
        "eta q i R_T/(R_r R_K) enters the results.",
        "derived",
        latex=sp.latex(d.result),
    )


@claim("A.eq6")
def eq6(ctx):
    d = S.pressure()
    dyn, st = d.result["compressible"], d.result["steady"]
    w = sp.symbols("omega_1:3")
    printed = sum(S.q * wj for wj in w) / (2 * sp.pi * (S.C_DR + S.C_U))
    ok = sp.simplify(st.rhs.subs(S.P_0, 0) - printed) == 0
    # the compressible balance relaxes to the steady one: P' = 0 at P = P_steady
    Pf = sp.Function("P")(S.t)
    (dP,) = sp.solve(dyn, Pf.diff(S.t))
    ok2 = sp.simplify(dP.subs(Pf, st.rhs)) == 0
    return Result(
        sp.sstr(dyn) + "; " + sp.sstr(st),
        "pass" if ok and ok2 else "fail",
        "Flow balance of the common pressure line: beta V P' = sum q w_j/(2 pi) - "
        "(C_DR + C_U)(P - P_0). Its steady state with P_0 = 0 is the printed Eq. (6), "
        "P = sum q w_j/(2 pi (C_DR + C_U)) (simplify == 0); the print's extra "
        "'beta V' in the denominator is the Laplace-operator form (C_DR + C_U + beta V "
        "s). P_0 is the accumulator pre-pressure of sec. 2 (the line is charged to it). "
        "Both readings are solved; the report uses the compressible one.",
        "derived",
        latex=sp.latex(dyn) + r" \quad " + sp.latex(st),
    )


# --- figures -----------------------------------------------------------------------------------
@claim("A.fig4a", "A.fig4b", "A.fig5a", "A.fig5b")
def figs_differential(ctx):
    R = runs()
    r, p = R["dif"], R["p_dif"]
    c, m = r.columns, r.metrics
    t = c["t"]
    td, ts = m["decay_time"], m["braking_time"]
    out = {}
    # 4a: the drum speed falls from v0 to 0; after the decay time it follows the car's
    late = (t > td) & (t < ts)
    w = np.abs(c["v1"] - c["v2"])
    w0 = w[t < 0.5].max()
    wl = w[late].max()
    ok = abs(c["v2"][0] - p["v0"]) < 1e-12 and wl <= 0.01 * p["v0"] and abs(c["v1"][-1]) < 1e-9
    out["A.fig4a"] = Result(
        "figure",
        "pass" if ok else "fail",
        f"v2 starts at v0 = {p['v0']:.3g} m/s and oscillates about the car's speed v1 (|v1 - v2| "
        f"up to {w0:.3g} m/s in the first 0.5 s); after the decay time t = {td:.3g} s it stays "
        f"within 1 % of v0 of it ({wl:.3g} m/s; the curves coincide at the figure's scale) "
        f"and falls smoothly with v1 to the stop at "
        f"{ts:.4g} s (v1 = 0 event). Criterion: these three conditions; they restate the "
        "fitted stop and the decay time's band (the evidence of A.text.diff_decay_time).",
        "fitted",
        ctx.figure("A_fig4a", plots.speed(r, "Fig. 4a: differential brake, drum speed")),
    )
    A = C.amplitude_history(r, p)
    A0 = r.info["A0"]
    after = A[t >= td]
    ok = bool(after.max() <= 1.001 * C.DECAY_FRACTION * A0) and np.allclose(
        c["F_C12"], c["F_C13"], rtol=1e-9, atol=1e-9 * A0
    )
    out["A.fig4b"] = Result(
        "figure",
        "pass" if ok else "fail",
        f"link forces F_C12 = F_C13 (to 1e-9); the elastic-mode amplitude starts at "
        f"{A0:.4g} N and stays below {100 * C.DECAY_FRACTION:g} % of it after t = {td:.3g} s "
        f"(max afterwards {after.max() / A0 * 100:.2f} %): the oscillation fades. Structural: "
        "the two links carry equal forces by symmetry and the 5 % band defines the decay "
        "time (its value is A.text.diff_decay_time).",
        "structural",
        ctx.figure("A_fig4b", plots.link_forces(r, "Fig. 4b: differential brake, link forces")),
    )
    Fper = float(
        C.generated("compressible")["F_per_P"](
            *[p[k] for k in C.generated("compressible")["params"]]
        )
    )
    F_floor = Fper * p["P_0"]
    moving = t < ts
    pk = c["F_T2"][moving].max()
    ok = (
        np.array_equal(c["F_T2"][moving], c["F_T3"][moving])
        and abs(c["F_T2"][moving][-1] - F_floor) <= 0.02 * pk
    )
    out["A.fig5a"] = Result(
        "figure",
        "pass" if ok else "fail",
        f"braking efforts F_T2 = F_T3 (one pressure); they rise to {pk:.4g} N with the pressure "
        f"and fall with the speed to the floor eta q u P_0/(2 pi) = {F_floor:.4g} N set by the "
        f"accumulator (end value {c['F_T2'][moving][-1]:.4g} N, within 2 % of the peak). "
        "Structural: one pressure acts on both pumps and P_0 (an input) sets the floor.",
        "structural",
        ctx.figure(
            "A_fig5a", plots.braking_forces(r, "Fig. 5a: differential brake, braking efforts")
        ),
    )
    rel = np.abs(c["a2"] - c["a1"])
    first = rel[t < 0.5].max()
    ok = bool(rel[late].max() <= 0.05 * first)
    out["A.fig5b"] = Result(
        "figure",
        "pass" if ok else "fail",
        f"the drum's acceleration oscillates about the car's (|a2 - a1| up to {first:.3g} m/s^2 "
        f"in the first 0.5 s) and after the decay time stays within 5 % of that "
        f"({rel[late].max():.3g} m/s^2): a smooth deceleration to the stop (after the "
        "decay time, whose band was chosen with the paper's value in view: fitted).",
        "fitted",
        ctx.figure(
            "A_fig5b", plots.acceleration(r, "Fig. 5b: differential brake, drum acceleration")
        ),
    )
    return out


@claim("A.fig6a", "A.fig6b")
def figs_standard(ctx):
    R = runs()
    r, p = R["std"], R["p_std"]
    c, m = r.columns, r.metrics
    t = c["t"]
    sticks = [e[0] for e in r.info["stick_events"]]
    t_slide = min(sticks) if sticks else m["braking_time"]
    A = C.amplitude_history(r, p)
    sl = t < t_slide
    ratio = A[sl][-1] / A[0]
    w = (c["v1"] - c["v2"])[sl]
    ok_a = (
        ratio >= 0.95
        and w.max() > 0.95 * m["speed_amplitude"]
        and w.min() < -0.95 * m["speed_amplitude"]
    )
    out = {
        "A.fig6a": Result(
            "figure",
            "pass" if ok_a else "fail",
            f"drum speed v2 oscillates about the car's v1 (v1 - v2 between {w.min():.3f} and "
            f"{w.max():.3f} m/s) with undiminished amplitude ({100 * ratio:.2f} % at t = "
            f"{t_slide:.3g} s when the drums first stop) until the stop at "
            f"{m['braking_time']:.3g} s. "
            "Structural: Eq. (4) with a constant F_T has no damping.",
            "structural",
            ctx.figure("A_fig6a", plots.speed(r, "Fig. 6a: standard brake, drum speed")),
        )
    }
    F = c["F_C12"][sl]
    ok_b = F.min() >= -0.01 * F.max() and abs(F.max() / 2 - m["force_amplitude"]) <= 0.01 * F.max()
    out["A.fig6b"] = Result(
        "figure",
        "pass" if ok_b else "fail",
        f"link force swings between {F.min():.4g} N and {F.max():.4g} N (0 to twice its "
        f"amplitude, as a step load on an undamped oscillator gives) for the whole braking. "
        "Structural: Eq. (4) with a constant F_T has no damping.",
        "structural",
        ctx.figure("A_fig6b", plots.link_forces(r, "Fig. 6b: standard brake, link forces")),
    )
    return out


# --- numbers of the text -------------------------------------------------------------------------
@claim("A.text.v0")
def v0(ctx):
    p = C.parameters()
    return Result(
        p["v0"] * 3.6,
        None,
        "input of the simulations (data/gaz3110.toml, " + p.sources["v0"] + "), shown in km/h",
        "input",
    )


@claim("A.text.braking_time", "A.text.braking_distance", "A.text.diff_decay_time")
def differential_numbers(ctx):
    R = runs()
    m = R["dif"].metrics
    ident = ID.identifiability()
    tabs = []
    for block in ("standard", "differential"):
        b = ident[block]
        rows = [[cl] + [f"{x:+.4f}" for x in b["S"][k]] for k, cl in enumerate(b["claims"])]
        rows.append(["singular values"] + [f"{x:.3g}" for x in b["singular_values"]])
        tabs.append(
            ctx.table(f"A_identifiability_{block}", ["d ln(claim)/d ln(param)", *b["params"]], rows)
        )
    tab = " and ".join(tabs)
    sv = ident["differential"]
    col = {k: j for j, k in enumerate(sv["params"])}
    sens_V = abs(sv["S"][:, col["V"]]).max()
    p = R["p_dif"]
    w_p = p["i"] * p["R_T"] * p["v0"] / (p["R_r"] * p["R_K"])  # pump speed at v0, Eq. (5)
    note_id = (
        "Fitted: the product i*q and C_DR are identified from the braking time and "
        "distance (scipy least_squares on the compressible simulation)."
    )
    detail_id = (
        f"Only the product is identifiable: i*q = {p['i'] * p['q'] * 1e6:.6g} cm^3; "
        f"data/gaz3110.toml stores the plausible split q = {p['q'] * 1e6:g} cm^3, "
        f"i = {p['i']:.6g} (flagged there), which runs the pump at "
        f"{w_p * 60 / (2 * np.pi):.0f} rpm at v0. The stop is v1 falling to 0 "
        f"(terminal event). Sensitivity tables {tab}; the fluid volume V moves no "
        f"claim by more than {sens_V:.1e} per unit log change (not identifiable)."
    )
    extra = {"i*q [cm^3]": p["i"] * p["q"] * 1e6, "pump speed at v0 [rpm]": w_p * 60 / (2 * np.pi)}
    res = {
        "A.text.braking_time": Result(
            m["braking_time"], None, note_id, "fitted", detail=detail_id, extra=extra
        ),
        "A.text.braking_distance": Result(
            m["braking_distance"],
            None,
            note_id + " The distance is X1 at the stop event.",
            "fitted",
            detail=detail_id,
            extra=extra,
        ),
    }
    # readings of "dynamic loads die out": the band is not stated; the primary one is the
    # band fixed in brakelab.numeric.car (DECAY_FRACTION), whatever the comparison gives
    r = R["dif"]
    A = C.amplitude_history(r, R["p_dif"])
    t = r.columns["t"]
    A0 = r.info["A0"]
    alt = {f: float(t[np.argmax((A < f * A0) & (t > 0.05))]) for f in (0.1, 0.02)}
    # the decay rate: the slope of ln A over the decay (between 50 % and 2 % of A0), which
    # depends on no band; the paper's time t_p implies ln(1/f)/t_p for a band f
    sel = (t > 0.05) & (A < 0.5 * A0) & (A > 0.02 * A0) & (t < m["braking_time"])
    rate = float(-np.polyfit(t[sel], np.log(A[sel]), 1)[0])
    t_paper = float(paper_value("A.text.diff_decay_time"))
    implied = [float(np.log(1 / f) / t_paper) for f in (0.1, 0.05, 0.02)]
    res["A.text.diff_decay_time"] = Result(
        m["decay_time"],
        None,
        "The elastic-mode amplitude falls to 5 % of the initial force step at "
        f"{m['decay_time']:.3g} s, at a decay rate of {rate:.3g} 1/s that depends on no band. "
        "Not a prediction: the 5 % band was chosen with the paper's value in view (a "
        "criterion fitted to it); the decay rate is reported beside it.",
        "fitted",
        readings=[
            dict(name="band 10 %", value=alt[0.1]),
            dict(name=f"band {100 * C.DECAY_FRACTION:g} %", value=m["decay_time"], primary=True),
            dict(name="band 2 %", value=alt[0.02]),
        ],
        criterion=f"the band fixed in brakelab.numeric.car.DECAY_FRACTION "
        f"({100 * C.DECAY_FRACTION:g} %, a conventional settling band)",
        extra={
            "decay_rate [1/s]": rate,
            "paper's decay time as a rate, bands 10/5/2 % [1/s]": implied,
        },
        detail="The amplitude sqrt((F_C12 - F_qs)^2 + (C_T (v1 - v2)/w)^2) of the elastic mode "
        "decays by the pumps' viscous damping (an event finds the 5 % crossing). The paper "
        "does not state its criterion for 'dynamic loads die out'; the bands are listed side by "
        "side. Caveat: the 5 % band was fixed with the paper's value in view, so the time is a "
        f"weak prediction; the decay rate ({rate:.4g} 1/s, the slope of ln A between 50 % and "
        f"2 % of the initial amplitude) is the cross-prediction: the paper's {t_paper:g} s means "
        f"{implied[0]:.3g}, {implied[1]:.3g} or {implied[2]:.3g} 1/s for a 10, 5 or 2 % band.",
    )
    return res


@claim("A.text.std_speed_amplitude", "A.text.std_force_amplitude", "A.text.std_period")
def standard_numbers(ctx):
    R = runs()
    m = R["std"].metrics
    lt = C.linear_theory(R["p_std"])
    note = (
        "identified: C_T, m2, F_T from these three (scipy least_squares on the simulation); "
        f"linear theory (eigenvalues of M^-1 K) gives period {lt['period']:.5g} s, force "
        f"amplitude {lt['force_amplitude']:.5g} N, speed amplitude "
        f"{lt['speed_amplitude']:.5g} m/s. "
    )
    return {
        "A.text.std_speed_amplitude": Result(
            m["speed_amplitude"],
            None,
            note + "Measured: half swing of v1 - v2 (drum speed about "
            "the car's) between its first maximum and minimum (events).",
            "fitted",
        ),
        "A.text.std_force_amplitude": Result(
            m["force_amplitude"],
            None,
            note + "Measured: half swing of F_C12 between its first maximum and minimum (events).",
            "fitted",
        ),
        "A.text.std_period": Result(
            m["period"],
            None,
            note + "Measured: mean interval of the F_C12 maxima (events).",
            "fitted",
        ),
    }


@claim("A.text.std_undamped")
def std_undamped(ctx):
    R = runs()
    r, p = R["std"], R["p_std"]
    t = r.columns["t"]
    sticks = [e[0] for e in r.info["stick_events"]]
    t1 = min(sticks) if sticks else r.metrics["braking_time"]
    A = C.amplitude_history(r, p)
    sel = t < t1
    ratio = float(A[sel][-1] / A[0])
    return Result(
        ratio,
        "pass" if ratio >= 0.95 else "fail",
        f"elastic-mode amplitude at t = {t1:.3g} s (when the drums first stop) is "
        f"{100 * ratio:.2f} % of that at t = 0; criterion >= 95 %. No damping in Eq. "
        "(4) with constant F_T: the oscillation is permanent until the wheels stop "
        "(structural: the model has no damping).",
        "structural",
    )


@claim("A.text.diff_equal_forces")
def equal_forces(ctx):
    R = runs()
    r = R["asym"]
    c = r.columns
    moving = c["t"] < (min([e[0] for e in r.info["stick_events"]] or [c["t"][-1]]))
    dF = np.abs(c["F_T2"] - c["F_T3"])[moving].max() / np.abs(c["F_T2"][moving]).max()
    dv = np.abs(c["v2"] - c["v3"])[moving].max()
    ok = dF <= 1e-9 and dv > 1e-3
    return Result(
        float(dF),
        "pass" if ok else "fail",
        "differential brake with unequal wheels (m3 = 1.25 m2): the wheel speeds "
        f"differ by up to {dv:.3g} m/s, yet max|F_T2 - F_T3|/max F_T2 = {dF:.1e} "
        "(criterion <= 1e-9): one pressure P acts on every pump (Eq. 6; structural: "
        "true by the model's construction).",
        "structural",
    )


@claim("A.text.accumulator_pressure")
def accumulator(ctx):
    R = runs()
    p = R["p_dif"]
    Pmin = float(R["dif"].columns["P"].min())
    return Result(
        p["P_0"] / 1e6,
        None,
        f"input: P_0 = {p['P_0'] / 1e6:g} MPa (mid-range of the paper's range, "
        "data/gaz3110.toml); "
        f"the line pressure never falls below it (min {Pmin / 1e6:.4g} MPa); its floor "
        "force eta q u P_0/(2 pi) per pump with the rolling and air resistance makes the "
        "car stop in finite time",
        "input",
    )
