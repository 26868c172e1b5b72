"""Paper B, dynamic (multibody) results: Eqs. (17)-(18), Figs. 1, 7-15, Tables 3-5 (3-D model).

The brakes are brakelab's planar models (:mod:`brakelab.numeric.drum_brake`,
:mod:`brakelab.numeric.disc_brake`) with ONE parameter set each (``data/tkt300.toml``,
``data/sime45k.toml``). Two TKT-300 values were identified from the two K_d of
Fig. 8 (``h_M``, ``m_L``): those claims are ``fitted``. A dynamic result the model's
construction fixes is ``structural``, a steady force set by the torque setting is
``derived``; the rest is ``predicted``. A value out of the model's reach is ``fail`` with
its ``diagnosis``. Simulations shared by several claims are cached per run.

The TKT-300 claims also show, as a non-primary reading, the value of the model with the
paper's elements (:mod:`brakelab.numeric.drum_brake_mbs`: bushings, lining contact,
armature, stop), whose heavy runs are kept on disk (``drum_brake_mbs.evidence``); the
SIME 45K claims likewise the value of :mod:`brakelab.numeric.disc_brake_mbs` (pillar,
lever-cam and pads on steel pins, distributed pads, armature, stop;
``disc_brake_mbs.evidence``).
"""

from __future__ import annotations

import functools

import numpy as np

from brakelab.numeric import disc_brake as DB
from brakelab.numeric import disc_brake_mbs as MD
from brakelab.numeric import drum_brake as DR
from brakelab.numeric import drum_brake_mbs as MB
from brakelab.numeric.closed_form import braking_time
from brakelab.report.registry import Result, claim
from brakelab.report.targets import paper_value
from brakelab.symbolic import solver_functions as SF

FITTED = (
    "identified: h_M, m_L of data/tkt300.toml come from this value and its sibling "
    "(brakelab.numeric.drum_brake.identify_fig8)"
)


def _drum(name, t_end=None, **kw):
    return _drum_cached(name, t_end, tuple(sorted(kw.items())))


@functools.cache
def _drum_cached(name, t_end, kw):
    return DR.simulate(DR.case(name, **dict(kw)), t_end=t_end)


@functools.cache
def _disc_cached(name, kw):
    return DB.simulate(DB.case(name, **dict(kw)))


def _disc(name, **kw):
    return _disc_cached(name, tuple(sorted(kw.items())))


def _closed_tb(p, T_B):
    mode = "lifting" if p["T_R"] >= 0 else "lowering"
    return braking_time(p["J"], p["omega"], T_B, abs(p["T_R"]), mode)


def _lost(r):
    """Delay of the stop against Eq. (3), from the first contact on [s] (impulse balance):
    int_tc^t_stop (1 - T_B/T_ss) dt * T_ss / (T_ss + T_R)."""
    m = r.metrics
    sel = (r.t >= m["t_contact"]) & (r.t <= m["t_stop"])
    return float(
        np.trapezoid(1 - r.T_B[sel] / m["T_B_steady"], r.t[sel])
        * m["T_B_steady"]
        / (m["T_B_steady"] + r.params["T_R"])
    )


TB_DEF = (
    "t_B is counted, for every case, from the first lining contact (onset of the braking "
    "torque, Fig. 1) to the stop; the release comes {:.4f} s earlier. "
)


#: how the primary t_B reading is chosen (stated before any comparison with the paper)
TB_CRITERION = (
    "from the first contact: paper B's t_B is that of Eq. (3), the time the braking torque "
    "acts (Fig. 1 starts it at the torque's onset)"
)
#: which of the two TKT-300 models is primary (stated before any comparison with the paper)
MODEL_CRITERION = (
    "primary: the model whose undeclared lever data are identified within physical bounds "
    "from the declared identification claims (the two-lever model, from Fig. 8); the "
    "multibody model's identification ends at its bounds"
)
MBS_READING = "with the paper's elements (drum-brake-mbs)"
#: the two readings of the printed contact stiffness (data/targets.toml [judge.readings])
PRINTED_K = "1.1e5 N/mm^1.5 (printed, p in mm)"
SI_K = "1.1e8 N/m^1.5 (SI)"


@functools.cache
def _mbs():
    """The multibody model's numbers (brakelab.numeric.drum_brake_mbs.evidence, on disk)."""
    return MB.evidence()


def _mbs_reading(cid):
    return dict(name=MBS_READING, value=_mbs()["claims"][cid])


def _kd_readings(value, cid, si=None):
    """A TKT-300 K_d claim's readings: the two-lever model with the printed k, with the SI
    reading of k (``si``, its own lever values, data/tkt300.toml [alternatives]) where
    computed, and the model with the paper's elements (printed k)."""
    out = [dict(name="two-lever model (drum-brake)", value=value,
                choices=_choice("two-lever"))]
    if si is not None:
        out.append(dict(name="two-lever model, k in SI (its own lever values)", value=si,
                        choices=_choice("two-lever", k=SI_K)))
    out.append(dict(name=MBS_READING, value=_mbs()["claims"][cid],
                    choices=_choice("with the paper's elements")))
    return out


def _ablation_text():
    """One sentence: the paper's elements added one at a time do not close the gaps."""
    a = _mbs()["ablation"]
    g = max(a[0]["Kd"])
    return (
        "The paper's elements (elastic shoe bushings, 5-point lining contact, armature, "
        "Coulomb stop; brakelab.numeric.drum_brake_mbs) added one at a time move K_d at "
        f"{1e3 * g:g} mm (Fig. 9 inputs) from {a[0]['Kd'][g]:.3f} to {a[-1]['Kd'][g]:.3f} and "
        f"Table 3's t_B from {a[0]['t_B']:.4f} to {a[-1]['t_B']:.4f} s: they do not close "
        "the gap, the lever data matter far more."
    )


def _ablation_rows():
    a = _mbs()["ablation"]
    gaps = sorted(a[0]["Kd"])
    return gaps, [[r["step"], *(f"{r['Kd'][x]:.4f}" for x in gaps), f"{r['t_contact']:.5f}",
                   f"{r['t_B']:.5f}", f"{r['energy_residual']:.1e}"] for r in a]


def _ablation_detail():
    gaps, rows = _ablation_rows()
    head = "/".join(f"{1e3 * x:g}" for x in gaps)
    return (
        f"Ablation (K_d at {head} mm, Fig. 9 inputs; first contact and t_B, Table 3 inputs; "
        "same parameters in every row): "
        + "; ".join(f"{r[0]}: {'/'.join(r[1:1 + len(gaps)])}, {r[-3]} s, {r[-2]} s"
                    for r in rows)
        + ". "
    )


def _e(x):
    """A number like 7.2e8 or 27 (two significant digits, no '+' or leading zeros)."""
    if 1e-2 <= abs(x) < 1e3:
        return f"{x:.2g}"
    m, e = f"{x:.1e}".split("e")
    return f"{m}e{int(e)}"


def _wit(cid, inp):
    return next(r for r in _mbs()["what_it_takes"] if r["claim"] == cid and r["input"] == inp)


def _wit_text(cid):
    """What each unknown input of the multibody model must be to reach the paper's value."""
    out = []
    for r in (x for x in _mbs()["what_it_takes"] if x["claim"] == cid):
        lo, hi = r["plausible_range"]
        if r["needed"] is None:
            out.append(f"no {r['input']} in {r['range'][0]:g}-{r['range'][1]:g} reaches it")
        else:
            out.append(f"{r['input']} = {_e(r['needed'])} ("
                       + ("plausible" if r["plausible"] else "implausible")
                       + f", range {_e(lo)}-{_e(hi)})")
    return ("With the paper's elements (brakelab.numeric.drum_brake_mbs.what_it_takes, "
            f"model {_mbs()['claims'][cid]:.4g}) the paper's value needs: " + "; ".join(out)
            + ". ")


def _identifiability_text():
    """Which parameter combinations the declared claims fix, and where they pull."""
    i = _mbs()["identification"]
    names = list(i["params"])
    sv = i["singular_values"]
    weak = i["directions"][-1]
    comb = " ".join(f"{c:+.2f} ln {n}" for c, n in zip(weak, names, strict=True)
                    if abs(c) > 0.05)
    rows = dict(zip(i["targets"], i["jacobian"], strict=True))
    contact = max(abs(x) for k, r in rows.items() if "contact" in k for x in r)
    down = [n for n, g in i["gradient"].items() if g > 0]
    return (
        "Identifiability (d relative error / d ln value at the stored values, central "
        f"differences of 3 %): singular values {', '.join(f'{x:.3g}' for x in sv)}, so "
        f"the claims fix two combinations and barely the third ({comb}, condition number "
        f"{sv[0] / sv[-1]:.0f}); the first-contact claims hardly depend on any of the three "
        f"(|d error / d ln value| <= {contact:.2g}: they are set by the release and the gap, "
        "not by the masses, hence diagnosis model for them); the squared error falls as "
        f"{', '.join(down)} fall, so the optimum lies below the lower bounds: the overshoot "
        "claims ask for levers, magnet and armature lighter or lower than the physical "
        "bounds allow (not plausible, diagnosis bounded). "
    )


def _identification_detail():
    i = _mbs()["identification"]
    miss = "; ".join(f"{k}: {i['values'][k]:.4g} against {v[0]:.4g} "
                     f"({100 * (i['values'][k] / v[0] - 1):+.0f} %)"
                     for k, v in i["targets"].items())
    at = ", ".join(f"{k} {v:g} in [{lo:g}, {hi:g}]" for k, (v, lo, hi) in i["params"].items())
    return (
        " The multibody model with the paper's elements identifies m_L, h_M, m_a together "
        "from the declared claims (brakelab.numeric.drum_brake_mbs.identify, least squares "
        "within physical bounds: "
        + "; ".join(f"{k} {why}" for k, (_lo, _hi, why) in MB.IDENTIFIED.items())
        + f"); the fitted values sit at the lower bound of all three ({at}), where the "
        f"model gives {miss}: no physical lever, magnet or armature of that model meets the "
        "declared claims, so it is not the primary reading. " + _identifiability_text()
        + _ablation_text()
    )


def _tb_readings(m) -> list[dict]:
    """t_B counted from the first contact (primary) and from the release."""
    return [
        dict(name="from first contact", value=m["braking_time"], primary=True),
        dict(name="from release", value=m["t_stop"]),
    ]


def _choice(model, start=None, k=PRINTED_K):
    out = {"model": model, "contact_stiffness": k}
    if start is not None:
        out["t_B_start"] = start
    return out


def _tb_matrix(m, cid):
    """A TKT-300 braking time's readings: two-lever from the first contact and from the
    release, the model with the paper's elements from the first contact (its evidence)."""
    return [
        dict(name="two-lever, from first contact", value=m["braking_time"],
             choices=_choice("two-lever", "first contact")),
        dict(name="two-lever, from release", value=m["t_stop"],
             choices=_choice("two-lever", "release")),
        dict(name=MBS_READING + ", from first contact", value=_mbs()["claims"][cid],
             choices=_choice("with the paper's elements", "first contact")),
    ]


@functools.cache
def _convergence(name):
    c = DR.convergence(DR.case(name))
    worst = 100 * c["max_rel_change"]
    return f"tenfold tighter tolerances change the metrics by at most {worst:.2f} %"


def _audit(*runs):
    r = max(abs(x.metrics["energy_residual"]) for x in runs)
    return f"energy residual max {r:.1e}"


#: which SIME 45K model is primary (stated before any comparison with the paper)
DISC_CRITERION = (
    "primary: the lumped model (disc-brake), on which every SIME 45K claim is scored; the "
    "multibody model with the paper's elements takes its added data from the drawing's "
    "proportions (none identified) and is shown beside it"
)
DISC_MBS_READING = "with the paper's elements (disc-brake-mbs)"


@functools.cache
def _dmbs():
    """The SIME 45K multibody model's numbers (disc_brake_mbs.evidence, on disk)."""
    return MD.evidence()


def _disc_readings(value, cid, name="lumped model (disc-brake)"):
    return [dict(name=name, value=value, choices={"model": "lumped"}),
            dict(name=DISC_MBS_READING, value=_dmbs()["claims"][cid],
                 choices={"model": "rebuilt SIME 45K"})]


def _disc_ablation_rows():
    a = _dmbs()["ablation"]
    cases = list(a[0]["Kd"])
    # 4 decimals: an overshoot below 1e-4 is at the integration's tolerance (it moves
    # from run to run with the generated code's rounding)
    return cases, [[r["step"], *(f"{r['Kd'][c] - 1:.4f}" for c in cases),
                    f"{r['t_contact']:.5f}", f"{r['t_B']:.5f}", f"{r['energy_residual']:.1e}"]
                   for r in a]


def _disc_ablation_detail():
    _, rows = _disc_ablation_rows()
    return (
        "Ablation of the SIME 45K (brakelab.numeric.disc_brake_mbs.ablation; K_d - 1 of "
        "Fig. 12 cases 2/4, first contact and t_B of Table 5): "
        + "; ".join(f"{r[0]}: {r[1]}/{r[2]}, {r[3]} s, {r[4]} s" for r in rows)
        + ". The pads still touch together and the force rises with the spring's 0.1 s "
        "release: the paper's elements leave the overshoot near zero. "
    )


def _disc_wit_text(cid):
    out = []
    for r in (x for x in _dmbs()["what_it_takes"] if x["claim"] == cid):
        lo, hi = r["plausible_range"]
        if r["needed"] is None:
            out.append(f"no {r['input']} in {r['range'][0]:g}-{r['range'][1]:g} reaches it")
        else:
            b0, b1 = r["bracket"]
            out.append(f"{r['input']} = {_e(r['needed'])} (between {_e(b0)} and {_e(b1)}; "
                       + ("plausible" if r["plausible"] else "implausible")
                       + f", range {_e(lo)}-{_e(hi)})")
    return ("With the paper's elements (brakelab.numeric.disc_brake_mbs.what_it_takes, "
            f"model {_dmbs()['claims'][cid]:.4f}) the paper's overshoot needs: "
            + "; ".join(out) + ". ")


# --- solver functions --------------------------------------------------------------
@claim("B.eq17")
def eq17(ctx):
    ok = SF.impact_equals_eq17()
    return Result(
        "F_n = k p^n + STEP(p, 0, 0, p_max, d_max) dp/dt, clipped at 0",
        "pass" if ok else "fail",
        "ADAMS IMPACT(x, xdot, x1, k, e, cmax, d) of the gap x = -p equals Eq. (17) "
        f"on every branch (sympy, 4 probes incl. p < p_max and p > p_max): {ok}; "
        "the max(0, ...) of IMPACT keeps the contact from pulling.",
        "derived",
    )


@claim("B.eq18")
def eq18(ctx):
    diff, left = SF.eq18_misprint()
    return Result(
        f"printed minus correct middle branch = {diff}",
        "erratum",
        "Eq. (18) prints y1 + (x2 - x1) z^2 (3 - 2z); the STEP definition (ADAMS) "
        "has (y2 - y1). The difference factors with (x1 - x2 - y1 + y2): zero "
        f"only if x2 - x1 = y2 - y1; the printed left limit at a = x2 is {left}, "
        "not y2, so the printed function jumps at x2. brakelab uses (y2 - y1).",
        "derived",
        quotes=[
            "Eq. (18), middle branch: 'y1 + (x2 - x1) z^2 (3 - 2z), x1 < a < x2', z = (a - x1)/"
            "(x2 - x1)",
            "Eq. (18), last branch: 'y2, a >= x2', and 'The STEP function is a cubic "
            "interpolation of the Heaviside's step function' (sec. 3.3)",
        ],
    )


# --- TKT-300 --------------------------------------------------------------------
@claim("B.fig1")
def fig1(ctx):
    from brakelab.plots import drum_brake as P

    r = _drum("table4")
    m = r.metrics
    tb, T = m["braking_time"], m["T_B_steady"]
    t95 = float(r.t[np.argmax(r.T_B >= 0.95 * T)])
    off = np.flatnonzero((np.abs(r.T_B / T - 1) > 0.05) & (r.t < 0.98 * tb))  # not the stop
    t_settle = float(r.t[off[-1]]) if off.size else 0.0
    ok = t95 < 0.1 * tb and t_settle < 0.25 * tb
    figs = ctx.figure("B_fig1", P.classic_vs_model(r, T))
    return Result(
        f"T_B at 95 % after {t95:.3f} s, within 5 % after {t_settle:.3f} s (t_B = {tb:.3f} s)",
        "pass" if ok else "fail",
        "criterion (Fig. 1: 'increases very rapidly at first and then settles to a "
        "practically constant value'): 95 % of the steady torque within the first "
        "10 % of the braking time and within 5 % of it after the first 25 % "
        "(Table 4 inputs). Structural: the spring force's STEP rise over 0.1 s (an input) "
        "is short against the braking time; the classic model passes it too.",
        "structural",
        figs,
    )


@claim(
    "B.fig7",
    "B.fig8",
    "B.fig8.Kd_magnet_lever",
    "B.fig8.Kd_other_lever",
    "B.table4.t_B.model3d",
    "B.table4.T_B.model3d",
)
def fig7_8(ctx):
    from brakelab.plots import drum_brake as P

    r = _drum("table4")
    m = r.metrics
    tb, T = m["braking_time"], m["T_B_steady"]
    tb_cf = _closed_tb(r.params, T)
    f7 = ctx.figure(
        "B_fig7",
        P.fig7(r, paper_value("B.table4.t_B.model3d"), paper_value("B.table4.T_B.model3d")),
    )
    f8 = ctx.figure("B_fig8", P.friction_forces(r, t_max=0.4))
    ok7 = abs(tb / paper_value("B.table4.t_B.model3d") - 1) < 0.1
    delay = tb - tb_cf
    return {
        "B.fig7": Result(
            f"t_B = {tb:.3f} s, T_B = {T:.1f} N m",
            "pass" if ok7 else "fail",
            "criterion: curve rises over the gap and the force rise, then constant; "
            "t_B within 10 % of the paper's (the evidence of B.table4.t_B.model3d, derived "
            "as it is). " + _audit(r),
            "derived",
            f7,
        ),
        "B.fig8": Result(
            f"K_d = {m['Kd']['lever1']:.2f} / {m['Kd']['lever2']:.2f}",
            "pass" if m["Kd"]["lever1"] > m["Kd"]["lever2"] else "fail",
            "criterion: the lever with the electromagnet has the larger dynamic "
            "coefficient (shoes contact at different times: "
            f"first contact at {m['t_contact']:.3f} s).",
            "fitted",
            f8,
        ),
        "B.fig8.Kd_magnet_lever": Result(
            m["Kd"]["lever1"],
            None,
            "Max friction force / static friction force, lever 1, with the lever values "
            "identified from Fig. 8.",
            "fitted",
            diagnosis="model",
            readings=_kd_readings(m["Kd"]["lever1"], "B.fig8.Kd_magnet_lever"),
            detail=FITTED + "." + _identification_detail(),
        ),
        "B.fig8.Kd_other_lever": Result(
            m["Kd"]["lever2"],
            None,
            "Max friction force / static friction force, lever 2, with the lever values "
            "identified from Fig. 8: no lever pair fits both overshoots. With the paper's "
            "elements (bushings included) the identification ends at its physical bounds "
            f"with the overshoot {_mbs()['identification']['values'][MB.CLAIMS[1][0]]:.3f} "
            f"against the paper's {paper_value('B.fig8.Kd_other_lever') - 1:.2f}: no physical "
            "lever meets it.",
            "fitted",
            diagnosis="bounded",
            readings=_kd_readings(m["Kd"]["lever2"], "B.fig8.Kd_other_lever"),
            detail=FITTED + " (the grid search minimises the larger relative deviation of "
            "the two K_d; data/tkt300.toml: only m_L <= 2 kg fits both, an effective lever "
            "mass, since without the shoe bushings only part of the lever takes part in "
            "the impact)." + _identification_detail(),
        ),
        "B.table4.t_B.model3d": Result(
            None,
            None,
            f"Simulated braking time from the first contact, {100 * (tb / tb_cf - 1):.2f} % "
            f"longer than Eq. (3) with the simulated torque ({tb_cf:.4f} s). Not a "
            "prediction: Eq. (3) with the same torque, a brake without engagement dynamics, "
            "passes too, and identity E2 fixes the rest within 3 %; the braking time follows "
            "from the torque setting (derived).",
            "derived",
            readings=_tb_matrix(m, "B.table4.t_B.model3d"),
            null={"name": "Eq. (3) with the simulated torque (no engagement dynamics)",
                  "value": tb_cf},
            detail=TB_DEF.format(m["t_contact"])
            + f"Eq. (3) with the simulated steady torque gives {tb_cf:.4f} s, the "
            f"simulation {100 * (tb / tb_cf - 1):.2f} % more (3 % rule: "
            f"{'met' if abs(tb / tb_cf - 1) < 0.03 else 'NOT met'}): the delay {delay:.4f} s "
            f"is the impulse lost while the spring force still rises after contact, "
            f"int (1 - T_B/T_ss) dt = {_lost(r):.4f} s. "
            + _audit(r)
            + "; "
            + _convergence("table4"),
        ),
        "B.table4.T_B.model3d": Result(
            T,
            None,
            "mean simulated torque in the second half of full force; the "
            "spring preload is set from the brake's torque setting "
            "(490.33 N m, an input), the value is the simulated one.",
            "input",
        ),
    }


def _table3_note(r, tb_cf, mean_sim, paper_tb, paper_T, need):
    """Table 3's 3-D braking time against Table 4's, by the braking-impulse identity."""
    from brakelab.numeric import engagement as E

    m, p = r.metrics, r.params
    T, tb = m["T_B_steady"], m["braking_time"]
    p4 = DR.case("table4")
    half = 0.5 * 10.0**-2  # Table 4 prints t_B = 1.66 s (two decimals)
    c3 = DR.required_contact(p, paper_T, paper_tb, 0.5e-3)
    c4 = DR.required_contact(
        p4, paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d"), half
    )
    grid3, grid4 = DR.first_contacts(p), DR.first_contacts(p4)
    ratio = grid3 / grid4
    st, st4 = r.static, DR.static_state(p4)
    e2 = max(
        abs(
            x.metrics["t_stop"]
            / E.stop_time(
                p["J"],
                p["omega"],
                x.static["T_static"],
                p["T_R"],
                DR.rise(p),
                eps=x.static["eps"],
                t_c=x.metrics["t_contact"],
            )
            - 1
        )
        for x in (_drum("table3", m_L=a, h_M=b) for a in (1.0, 8.0) for b in (0.05, 0.5))
    )
    lo4, hi4 = min(c4["release"]), max(c4["release"])
    # the smallest rise of Table 4's torque (0.1 % steps, up to 1 %) at which the first
    # contacts the two printed braking times need (each +- half its last digit) overlap
    T4, t4 = paper_value("B.table4.T_B.model3d"), paper_value("B.table4.t_B.model3d")
    for up in 1 + 1e-3 * np.arange(11):
        c4u = DR.required_contact(p4, up * T4, t4, half)
        lo4u, hi4u = min(c4u["release"]), max(c4u["release"])
        if lo4u <= max(c3["release"]):
            break
    budget = (p["m_total"] - p["m_M"] - p["m_drum"]) * (p["L_L"] / p["h_s"]) ** 2
    whole = p["m_total"] * (p["L_L"] / p["h_s"]) ** 2
    m_need = E.effective_mass_for_contact(
        paper_value("B.table3.F_N.model3d"), p["gap"], DR.rise(p), c3["contact"][1], st["eps"]
    )
    return (
        TB_DEF.format(m["t_contact"])
        + f"brakelab: {tb:.4f} s, {tb - tb_cf:+.4f} s against Eq. (3) with the simulated "
        f"torque ({tb_cf:.4f} s): the impulse lost while the spring force still rises after "
        f"contact ({_lost(r):.4f} s) less the load's deceleration of the drum before contact "
        f"({p['T_R'] * m['t_contact'] / (T + p['T_R']):.4f} s). The paper's {paper_tb} s "
        f"needs a torque averaging {need:.1f} N m over the braking, above its steady "
        f"{paper_T} N m. Why this model's levers cannot give that together with Table 4: "
        "each lever starts and ends at rest, so the normal-force impulse is the spring's, released "
        "by the STEP of Eq. (14): int T_B dt = T_s Sigma(t) (identity E1, "
        "brakelab.numeric.engagement, any lever mass or contact law; the impact overshoot "
        "only returns the momentum the lever gathered in flight), and J w = int (T_B + T_R) "
        "dt fixes the stop instant from the release with no lever datum (E2; this model "
        f"with m_L 1 or 8 kg and h_M 0.05 or 0.5 m stops within {100 * e2:.1f} % of it). "
        "A braking time counted from the first contact then fixes that contact: "
        f"with the paper's own 3-D torques and the {DR.rise(p):g} s rise, Table 3 "
        f"({paper_tb} s) needs "
        f"t_c = {c3['release'][1]:.4f} s, Table 4 ({paper_value('B.table4.t_B.model3d')} s "
        f"+- {half:g}) needs {lo4:.4f}-{hi4:.4f} s. Before the "
        "contact the levers fly on the spring alone (same brake, gap and rise; J, T_R, mu "
        f"do not enter), and Table 3's spring preload is the lower ({st['F_s0']:.0f} N "
        f"against {st4['F_s0']:.0f} N): over the lever grid m_L 1-8 kg x h_M 0.05-0.5 m this "
        f"model's first contact is {ratio.min():.3f}-{ratio.max():.3f} times Table 4's, "
        "later, not earlier. So with this flight and the printed torques the two 3-D braking "
        "times would not fit together if the load torque acts from the release (the hoist's "
        "motor and brake switch off together; Eq. (1)). If it acted only from the first "
        "contact the two come close "
        f"(Table 3 needs t_c = {c3['contact'][1]:.4f} s, Table 4 {min(c4['contact']):.4f}-"
        f"{max(c4['contact']):.4f} s), but the first lever then must not close a "
        f"{1e3 * p['gap']:g} mm gap before that: it needs an inertia reduced to its shoe of "
        f"at least {m_need:.0f} kg (free flight under the rising spring force, spring "
        f"relaxation eps = {st['eps']:.3f} at its largest), against {budget:.0f} kg for "
        "the lever without the magnet if all the brake's mass left after magnet and drum "
        f"(Table 1) sat at its top (drawing lever ratio L_L/h_s = {p['L_L'] / p['h_s']:.2f}), "
        f"{whole:.0f} kg for the whole {p['m_total']:g} kg brake. Not an erratum: Table 4's "
        f"time moves {1e3 * 0.01 * t4:.1f} ms per 1 % of torque (Eq. (3)); Table 3 needs "
        f"{min(c3['release']):.4f}-{max(c3['release']):.4f} s (+- half its last digit), and "
        f"with its torque {100 * (up - 1):.1f} % above the printed {T4:g} N m (a 3-D "
        f"torque the paper prints 0.52 % off its input) Table 4 needs {lo4u:.4f}-{hi4u:.4f} "
        f"s, which {'overlaps' if lo4u <= max(c3['release']) else 'still misses'} it; and the "
        "paper never says where t_B starts. "
        + _audit(r) + "; " + _convergence("table3")
    )


@claim("B.table3.t_B.model3d", "B.table3.T_B.model3d", "B.table3.F_N.model3d")
def table3(ctx):
    r = _drum("table3")
    m = r.metrics
    p = r.params
    tb, T = m["braking_time"], m["T_B_steady"]
    tb_cf = _closed_tb(p, T)
    paper_tb = paper_value("B.table3.t_B.model3d")
    paper_T = paper_value("B.table3.T_B.model3d")
    need = (p["J"] * p["omega"] - p["T_R"] * paper_tb) / paper_tb
    sel = (r.t >= m["t_contact"]) & (r.t <= m["t_stop"])
    mean_sim = float(np.trapezoid(r.T_B[sel], r.t[sel]) / tb)
    from brakelab.numeric import engagement as E

    c3 = E.contact_for_braking_time(p["J"], p["omega"], paper_T, p["T_R"], DR.rise(p), paper_tb,
                                    "release", eps=r.static["eps"])
    return {
        "B.table3.t_B.model3d": Result(
            tb,
            None,
            f"Simulated braking time from the first contact at {m['t_contact']:.3f} s "
            f"({m['t_stop']:.4f} s from the release); the datum the paper does not give is "
            "where its t_B starts: counted from the first contact, identity E2 asks for that "
            f"contact {c3:.3f} s after the release, earlier than Table 4's at the same gap "
            "(a tension of the paper, checked in the report).",
            "predicted",
            diagnosis="underdetermined",
            readings=_tb_matrix(m, "B.table3.t_B.model3d"),
            detail=_table3_note(r, tb_cf, mean_sim, paper_tb, paper_T, need) + ". "
            + _wit_text("B.table3.t_B.model3d") + _ablation_text(),
        ),
        "B.table3.T_B.model3d": Result(
            T,
            None,
            "Mean simulated torque at full force; the spring preload is set from the torque "
            "setting 373.14 N m (an input).",
            "input",
        ),
        "B.table3.F_N.model3d": Result(
            T / (p["mu"] * 2 * p["R_d"]),
            None,
            "Simulated steady normal force on one shoe, T_B/(mu D_d): Eq. (4) with the "
            "simulated torque, set by the preload solved from the torque setting.",
            "derived",
        ),
    }


def _kd9_arm(sense):
    """K_d at 1.25 mm (Fig. 9 inputs) with the friction arm d_f = 0.05 m, either sense."""
    return _drum("fig9", t_end=0.35, gap=1.25e-3, d_f=0.05, lift_sense=sense).metrics["Kd_max"]


@functools.cache
def _joint_fit():
    j = DR.joint_fit_fig8_fig9()
    a, b, e = j["best"]
    ms = sorted({r[0] for r in j["table"]})
    hs = sorted({r[1] for r in j["table"]})
    return (
        f"over m_L {ms[0]:g}-{ms[-1]:g} kg x h_M {hs[0]:g}-{hs[-1]:g} m "
        f"({len(j['table'])} pairs) the best pair (m_L {a:g} kg, h_M {b:g} m) still misses one "
        f"of the three K_d by {100 * e:.1f} %: the model's K_d rises more steeply with the "
        "gap whatever the levers."
    )


@claim("B.fig9", "B.fig9.Kd_at_1.25mm", "B.fig9.monotonic")
def fig9(ctx):
    from brakelab.plots import drum_brake as P

    gaps = [0.3, 0.45, 0.6, 0.75, 0.9, 1.0, 1.15, 1.25, 1.3]
    kd = [_drum("fig9", t_end=0.35, gap=g * 1e-3).metrics["Kd_max"] for g in gaps]
    k = dict(zip(gaps, kd, strict=False))
    paper_gaps = [0.6, 0.75, 1.0, 1.3]
    mono = all(k[a] < k[b] for a, b in zip(paper_gaps, paper_gaps[1:], strict=False))
    rapid = (k[1.3] - k[0.6]) / 0.7 > (k[0.6] - k[0.3]) / 0.3
    figs = ctx.figure(
        "B_fig9", P.fig9(gaps, kd, 1.25, paper_value("B.fig9.Kd_at_1.25mm"), paper_gaps)
    )
    ctx.table("B_fig9", ["gap_mm", "Kd"], [[g, f"{x:.4f}"] for g, x in zip(gaps, kd, strict=False)])
    ab_gaps, ab_rows = _ablation_rows()
    ab = ctx.table("drum_ablation", ["step", *(f"Kd_{1e3 * x:g}mm" for x in ab_gaps),
                                     "t_contact_s", "t_B_s", "energy_residual"], ab_rows)
    w = _wit("B.fig9.Kd_at_1.25mm", "k")
    si = _drum("fig9", t_end=0.35, gap=1.25e-3, **DR.alternative()).metrics["Kd_max"]
    three_k = (
        f"The paper prints k; only its unit is ambiguous. With its SI reading the two-lever "
        f"model gives {si:.3f}; with the paper's elements this value needs k = "
        f"{_e(w['needed'])} N/m^1.5, Fig. 12 case 1 "
        f"{_e(_wit('B.fig12.Kd_case1', 'k')['needed'])} and case 3 "
        f"{_e(_wit('B.fig12.Kd_case3', 'k')['needed'])}: three claims of one brake need "
        "three different k, so no reading of the printed k reaches them together (a "
        "finding: bounded, not underdetermined). "
    )
    return {
        "B.fig9": Result(
            [round(x, 3) for x in kd],
            "pass" if mono else "fail",
            f"K_d of the magnet lever at gaps {gaps} mm (descent, T_R = -213.2 N m; "
            "J, mu, torque not stated: those of the ref. [2] hoist). Criterion: "
            "rises at the paper's gaps 0.6 < 0.75 < 1.0 < 1.3 mm.",
            "predicted",
            figs,
            null={"name": "a closing without impact (K_d = 1 at every gap: no rise)",
                  "value": 1.0, "passes": False},
        ),
        "B.fig9.Kd_at_1.25mm": Result(
            k[1.25],
            None,
            "K_d (magnet lever) at 1.25 mm, the middle of the paper's 1.2-1.3 mm; the "
            "overshoot rises more steeply with the gap for any lever values, and the paper's "
            "elements do not change that. With them the paper's value needs the contact "
            f"stiffness k = {_e(w['needed'])} N/m^1.5 (the two readings of its printed unit: "
            f"{_e(w['plausible_range'][0])} and {_e(w['plausible_range'][1])}).",
            "predicted",
            diagnosis="bounded",
            figures=[ab],
            readings=_kd_readings(k[1.25], "B.fig9.Kd_at_1.25mm", si=si),
            detail=three_k + _ablation_detail() + _ablation_text() + " "
            + _wit_text("B.fig9.Kd_at_1.25mm") + "Two-lever model: the "
            "model's K_d grows with the magnet lever's closing speed at contact, "
            f"K_d(1.25)/K_d(0.75) = {k[1.25] / k[0.75]:.2f} against the paper's "
            f"{paper_value('B.fig9.Kd_at_1.25mm') / paper_value('B.fig8.Kd_magnet_lever'):.2f} "
            "(its Fig. 9 value over its Fig. 8 value at 0.75 mm). Tested and rejected as "
            "the cause: the friction force's moment on the levers (arm d_f = 0.05 m, pivot "
            "outside the lining, energising the magnet lever: "
            f"{_kd9_arm(-1.0):.3f}"
            ", de-energising: "
            f"{_kd9_arm(1.0):.3f}"
            "); the lever masses are fixed by Fig. 8, and no other pair fits Fig. 8 and "
            "Fig. 9 together: " + _joint_fit() + " The paper's flatter rise stays "
            "unexplained by any stated input.",
        ),
        "B.fig9.monotonic": Result(
            f"slope above 0.6 mm {(k[1.3] - k[0.6]) / 0.7:.2f}/mm, below "
            f"{(k[0.6] - k[0.3]) / 0.3:.2f}/mm",
            "pass" if (mono and rapid) else "fail",
            "criterion: K_d increases over the paper's gaps and its mean slope "
            "from 0.6 to 1.3 mm exceeds that from 0.3 to 0.6 mm (the evidence of B.fig9).",
            "predicted",
            null={"name": "a closing without impact (K_d = 1 at every gap: no rise)",
                  "value": 1.0, "passes": False},
        ),
    }


PHASES = np.linspace(0, 2 * np.pi, 12, endpoint=False)


@functools.cache
def _surface_bound(name, kind, alt=False):
    return DR.surface_bound(DR.case(name, **(DR.alternative() if alt else {})), kind)


def _mbs_surface(cid):
    v = _mbs()["claims"][cid]
    return (
        f"With the paper's elements (bushings, 5-point lining contact, armature; worst of "
        f"{len(MB.PHASES)} phases) the multibody model gives {v:.3f}, also below the paper's "
        f"{paper_value(cid)}: the elements do not lift the bound."
    )


@claim("B.fig10", "B.fig10.Kd_runout", "B.fig11", "B.fig11.Kd_oval")
def fig10_11(ctx):
    from brakelab.plots import drum_brake as P

    r0 = _drum("fig12_case3")
    # the paper gives no phase of the run-out / major axis at the release: take the
    # worst of 12 phases (30 deg apart)
    re_all = [_drum("fig10", phi_e=float(a)) for a in PHASES]
    ro_all = [_drum("fig11", phi_o=float(a)) for a in PHASES]
    re = max(re_all, key=lambda x: x.metrics["Kd_torque"])
    ro = max(ro_all, key=lambda x: x.metrics["Kd_torque"])
    f10 = ctx.figure("B_fig10", P.fig10(r0, re, paper_value("B.fig10.Kd_runout")))
    f11 = ctx.figure("B_fig11", P.fig11(r0, ro, paper_value("B.fig11.Kd_oval")))
    k0, ke, ko = (x.metrics["Kd_torque"] for x in (r0, re, ro))
    rng_e = [x.metrics["Kd_torque"] for x in re_all]
    rng_o = [x.metrics["Kd_torque"] for x in ro_all]
    be, be2 = _surface_bound("fig10", "runout"), _surface_bound("fig10", "runout", True)
    bo, bo2 = _surface_bound("fig11", "ovality"), _surface_bound("fig11", "ovality", True)
    kd9 = paper_value("B.fig9.Kd_at_1.25mm")

    def other(b2, paper):
        if np.isfinite(b2["Kd_bound"]):
            return (
                f" The other reading of k (data/tkt300.toml [alternatives.contact_si], 1.1e8 "
                f"N/m^1.5, its own lever values) gives the bound {b2['Kd_bound']:.3f}: the "
                "bound holds under both readings. "
            )
        return (
            " Under the other reading of k (data/tkt300.toml [alternatives.contact_si], "
            f"1.1e8 N/m^1.5) the magnet lever's contact resonance "
            f"{b2['resonance'] / (2 * np.pi):.1f} Hz lies near the excitation "
            f"{b2['frequency'] / (2 * np.pi):.1f} Hz: the inertia term "
            f"({b2['terms']['inertia']:.0f} N) reaches the static force and no steady bound "
            "exists, so the bound rests on the printed reading of k. The model under that "
            "reading, worst of the 12 phases, gives "
            f"{b2['model_worst']:.3f}, also far below. "
        )

    alt = DR.alternative()
    for b2, name, ph in ((be2, "fig10", "phi_e"), (bo2, "fig11", "phi_o")):
        if "model_worst" not in b2:
            b2["model_worst"] = max(
                _drum(name, **alt, **{ph: float(a)}).metrics["Kd_torque"] for a in PHASES
            )

    def short(b, b2, paper, k_model):
        both = np.isfinite(b2["Kd_bound"])
        return (
            f"Worst of 12 phases {k_model:.3f}; any shoe that stays in contact with the paper's "
            f"inputs has K_d <= {b['Kd_bound']:.3f} (brakelab.numeric.drum_brake.surface_bound), "
            f"below the paper's {paper}"
            + (f", also under the SI reading of k (<= {b2['Kd_bound']:.3f})." if both else
               f"; under the SI reading of k no steady bound exists and the model gives "
               f"{b2['model_worst']:.3f}.")
        )

    def readings(k_model, b2, cid):
        return _kd_readings(k_model, cid, si=b2["model_worst"])

    def why(b, paper):
        t = b["terms"]
        return (
            f"Upper bound from the paper's own inputs (brakelab.numeric.drum_brake."
            f"surface_bound), k as in [brake]: the surface moves by "
            f"{1e3 * b['amplitude']:.3f} mm at {b['frequency']:.1f} 1/s; a shoe that stays in "
            f"contact gains at most: inertia of m_eff = {b['m_eff']:.0f} kg (the larger of the "
            f"whole brake, Table 1, and the magnet lever reduced to its shoe, "
            f"{b['m_reduced']:.0f} kg) x a W^2 x contact-resonance factor "
            f"{b['amplification']:.3f} = "
            f"{t['inertia']:.0f} N, contact damping d_max a W = {t['damping']:.0f} N, spring "
            f"{t['spring']:.0f} N, drum unbalance {t['drum_unbalance']:.0f} N: "
            f"{b['dN']:.0f} N on {b['N_static']:.0f} N static, K_d <= {b['Kd_steady']:.3f} "
            f"(whole-arc contact would average the displacement by {b['arc_factor']:.2f}; "
            "the centre line is the larger). The inertia force stays below the static "
            f"normal force (lift-off: {b['lift_off']}), so there is no separation and no "
            "re-impact. The first impact closes at most at "
            f"v(gap + a) + a W = {b['v_star']:.4f} m/s, the speed a round drum reaches at a "
            f"gap of {1e3 * b['gap_equivalent']:.2f} mm, where the model's K_d is "
            f"{b['Kd_impact']:.3f} (magnet lever; friction moment {b['Kd_impact_torque']:.3f}) "
            f"and the paper's own Fig. 9 stays below {kd9} (reached only at 1.2-1.3 mm). "
            f"Bound: K_d <= {b['Kd_bound']:.3f} against the paper's {paper}."
        )

    note = (
        "K_d of the friction moment (the figure's quantity), max T_B / static T_B, the worst "
        "of 12 phases of the drum at the release (range {:.3f}-{:.3f}). "
    )

    def bounded(cid, k_model, b, b2, rng):
        """The Fig. 10 / Fig. 11 K_d claim: a fail by the bound of ``b``, the SI reading ``b2``."""
        paper = paper_value(cid)
        return Result(
            k_model,
            None,
            short(b, b2, paper, k_model),
            "predicted",
            diagnosis="bounded",
            readings=readings(k_model, b2, cid),
            detail=why(b, paper) + other(b2, paper) + "brakelab: "
            + note.format(min(rng), max(rng)) + _mbs_surface(cid),
        )

    return {
        "B.fig10": Result(
            f"K_d {k0:.3f} -> {ke:.3f}",
            "pass" if ke > k0 else "fail",
            "criterion: run-out raises the peak friction moment. " + _audit(r0, re),
            "predicted",
            f10,
            null={"name": "a drum whose run-out the shoes do not feel (K_d of the round "
                  "drum)", "value": round(k0, 4), "passes": False},
        ),
        "B.fig10.Kd_runout": bounded("B.fig10.Kd_runout", ke, be, be2, rng_e),
        "B.fig11": Result(
            f"K_d {k0:.3f} -> {ko:.3f}",
            "pass" if ko > k0 else "fail",
            "criterion: ovality raises the peak friction moment. " + _audit(ro),
            "predicted",
            f11,
            null={"name": "a drum whose ovality the shoes do not feel (K_d of the round "
                  "drum)", "value": round(k0, 4), "passes": False},
        ),
        "B.fig11.Kd_oval": bounded("B.fig11.Kd_oval", ko, bo, bo2, rng_o),
    }


@claim("B.fig12", "B.fig12.Kd_case1", "B.fig12.Kd_case2", "B.fig12.Kd_case3", "B.fig12.Kd_case4")
def fig12(ctx):
    from brakelab.plots import drum_brake as P

    c1, c3 = _drum("fig12_case1"), _drum("fig12_case3")
    c2, c4 = _disc("table5"), _disc("fig12_case4")
    figs = ctx.figure(
        "B_fig12",
        P.fig12({1: c1, 2: c2, 3: c3, 4: c4},
                {k: paper_value(f"B.fig12.Kd_case{k}") for k in (1, 2, 3, 4)}),
    )
    k = [x.metrics["Kd_torque"] for x in (c1, c2, c3, c4)]
    ok = k[1] < k[0] and k[3] < k[2]
    n = "K_d of the braking torque (the figure's quantity): max T_B / static T_B."
    p1 = c1.params
    swap = _drum("fig12_case3", J=p1["J"], mu=p1["mu"], T_R=p1["T_R"], T_set=p1["T_set"]).metrics[
        "Kd_torque"
    ]
    # the friction force's moment on the levers (the only way mu and the sense of rotation
    # enter K_d): arms up to half the drum diameter, each case in either sense
    arms = (0.05, 0.10, 0.15)
    env = []
    for a in arms:
        k3 = [_drum("fig12_case3", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        k1 = [_drum("fig12_case1", d_f=a, lift_sense=s).metrics["Kd_torque"] for s in (1.0, -1.0)]
        env.append(max(x / y for x in k3 for y in k1))
    ratio_max = max(env)
    paper_ratio = paper_value("B.fig12.Kd_case3") / paper_value("B.fig12.Kd_case1")
    N1, N3 = (float(np.mean(x.static["N_static"])) for x in (c1, c3))
    d3 = (
        f"The paper's case 3 ({paper_value('B.fig12.Kd_case3')}) and case 1 "
        f"({paper_value('B.fig12.Kd_case1')}) are the same brake and gap; their ratio is "
        f"{paper_ratio:.3f}. In brakelab's rigid planar model K_d is a ratio of friction "
        "forces, mu N_max / mu N_static, so mu cancels; J and T_R act on the drum only and "
        "change the drum speed, which Coulomb friction (constant mu, Eq. 4) does not feel while "
        f"the linings slide; the torque settings give static shoe forces {N3:.0f} N vs "
        f"{N1:.0f} N ({100 * (N3 / N1 - 1):+.1f} %). Case 3 with case 1's J, mu, T_R, T_set "
        f"gives {swap:.3f} against {k[2]:.3f}. The only path for mu and the sense of rotation "
        "is the friction force's moment on the levers (self-energising shoes): with arms "
        f"d_f = {', '.join(f'{a:g}' for a in arms)} m (up to half the drum diameter) and each "
        f"case in either sense, the ratio stays <= {ratio_max:.3f}. The small-J cases are "
        "higher in both brakes (cases 3/1 and 4/2 of the paper): systematic, not a misprint, "
        "and a property the rigid model lacks."
    )
    def drum(cid):
        w = _wit(cid, "k")
        return (
            "K_d of the braking torque (the figure's quantity), max T_B / static T_B; the "
            "two-lever overshoot does not depend on J, T_R or mu, and the paper's elements "
            f"give {_mbs()['claims'][cid]:.3f}. With them the paper's value needs the contact "
            f"stiffness k = {_e(w['needed'])} N/m^1.5 (the two readings of its printed unit: "
            f"{_e(w['plausible_range'][0])} and {_e(w['plausible_range'][1])})."
        )

    def drum_diag(cid):
        # the paper prints k (only its unit is ambiguous) and Fig. 9 and the two cases
        # need three different k: a finding, not a missing datum
        return "bounded"

    si_kd = {cid: _drum(case, **DR.alternative()).metrics["Kd_torque"]
             for cid, case in (("B.fig12.Kd_case1", "fig12_case1"),
                               ("B.fig12.Kd_case3", "fig12_case3"))}

    k1, k3 = (_wit(f"B.fig12.Kd_case{c}", "k")["needed"] for c in (1, 3))
    one_k = (
        f"The two cases need different contact stiffnesses (case 1 {_e(k1)}, case 3 "
        f"{_e(k3)} N/m^1.5), and Fig. 9 a third: with the paper's elements no single k "
        "gives them (the paper prints k; only its unit is ambiguous: a finding). "
    )

    def drum_detail(cid):
        return n + " " + d3 + " " + _wit_text(cid) + one_k + _ablation_text()

    def drum_result(cid, value):
        return Result(value, None, drum(cid), "predicted", diagnosis=drum_diag(cid),
                      readings=_kd_readings(value, cid, si=si_kd[cid]),
                      detail=drum_detail(cid))
    disc = (
        "K_d of the braking torque, max T_B / static T_B; the pads touch together and the "
        "caliper brakes without overshoot, also with the paper's elements (pillar, lever-cam "
        "and pads on steel pins, distributed pads, armature, stop: {:.4f})."
    )
    disc_tab = ctx.table("disc_ablation", ["step", "Kd_minus_1_case2", "Kd_minus_1_case4",
                                           "t_contact_s", "t_B_s", "energy_residual"],
                         _disc_ablation_rows()[1])

    def disc_wits(cid):
        return [r for r in _dmbs()["what_it_takes"] if r["claim"] == cid]

    def disc_note(cid):
        def u(name):
            return f" {MD.SPECS[name].unit}" if MD.SPECS[name].unit else ""
        needs = " or ".join(f"{r['input']} = {_e(r['needed'])}{u(r['input'])} "
                            f"(plausible {_e(r['plausible_range'][0])}-"
                            f"{_e(r['plausible_range'][1])}{u(r['input'])})"
                            for r in disc_wits(cid) if r["needed"] is not None)
        return disc.format(_dmbs()["claims"][cid]) + (
            f" The paper's overshoot would need {needs}." if needs else "")

    def disc_diag(cid):
        # bounded unless some unknown input reaches the paper's value within its
        # plausible range (then the paper's missing datum is what decides it)
        return ("underdetermined" if any(r["plausible"] for r in disc_wits(cid))
                else "bounded")

    def disc_result(cid, value):
        return Result(value, None, disc_note(cid), "predicted",
                      diagnosis=disc_diag(cid), figures=[disc_tab],
                      readings=_disc_readings(value, cid),
                      detail=n + " " + _disc_ablation_detail() + _disc_wit_text(cid)
                      + f"Multibody energy residual max {_dmbs()['audit']['energy_residual']:.1e}.")
    return {
        "B.fig12": Result(
            [round(x, 3) for x in k],
            "pass" if ok else "fail",
            "criterion: the disc brake's K_d is below the drum brake's for both "
            "input sets (cases 2 < 1, 4 < 3). " + _audit(c1, c2, c3, c4),
            "predicted",
            figs,
            null={"name": "closings without impact (K_d = 1 in both brakes: not below)",
                  "value": [1.0, 1.0, 1.0, 1.0], "passes": False},
        ),
        "B.fig12.Kd_case1": drum_result("B.fig12.Kd_case1", k[0]),
        "B.fig12.Kd_case2": disc_result("B.fig12.Kd_case2", k[1]),
        "B.fig12.Kd_case3": drum_result("B.fig12.Kd_case3", k[2]),
        "B.fig12.Kd_case4": disc_result("B.fig12.Kd_case4", k[3]),
    }


def _fig15_release(a, b):
    """What identity E2 says of the Fig. 15 increase counted from the release."""
    from brakelab.numeric import engagement as E

    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    eps = a.static["eps"]
    target = paper_value("B.fig15.braking_time_increase")
    need = E.eps_for_increase(*args, target, t_c=tc)
    ratio = (need / (1 - need)) / (eps / (1 - eps))  # eps/(1 - eps) ~ (H/h_s)**2
    return (
        "By the braking-impulse identity (E2, brakelab.numeric.engagement) the increase "
        "counted from the release depends on no lever mass or contact datum, only on the "
        f"spring's relaxation eps over the closing stroke: {E.stop_increase(*args):.1f} % "
        f"for a spring that does not relax, {E.stop_increase(*args, eps, tc):.1f} % with "
        f"this model's eps = {eps:.3f} (k_s of paper B, the drawing's spring travel); "
        f"{target:g} % needs eps = {need:.2f}, a spring travel {np.sqrt(ratio):.1f} times "
        "the drawing's. Counted from the contact the thruster's later contact lowers it "
        "further."
    )


def _piston_text():
    """The TKTG-300M's piston law in the multibody model, with its basis."""
    f = _mbs()["fig15_piston"]
    sigma = MB.case("fig15")["sigma_T"]
    return (
        "The thruster as the multibody model's piston law (brakelab.numeric.drum_brake_mbs, "
        "release=piston: the TGM-50's piston descends at constant speed over its "
        f"{MB.case('fig15')['t_piston']:g} s and "
        "the levers follow it until the shoes touch, at the share sigma_T of its stroke): "
        f"with sigma_T = {sigma:g} the stop comes {f['increase_release']:.1f} % later than the "
        f"magnet brake's, counted from the release ({f['increase_contact']:+.1f} % from the "
        "first contact, where the piston brake is always the faster). That reading is "
        "fitted, not predicted: sigma_T was identified from this claim's "
        f"{paper_value('B.fig15.braking_time_increase'):g} % (identify_sigma_T), because "
        "the share of the stroke that closes the gap needs the "
        "thruster's stroke and the TKTG-300M's linkage ratio, which neither paper B nor a "
        "public drawing or specification in data/ gives. The same law's lower shoe K_d "
        f"({f['Kd'][1]:.3f} against the magnet brake's {f['Kd'][0]:.3f}) is its prediction "
        "for Fig. 15's lower dynamics."
    )


def _eps_needed(a, b):
    """The spring relaxation at which identity E2 gives the paper's Fig. 15 increase."""
    from brakelab.numeric import engagement as E

    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    need = E.eps_for_increase(*args, paper_value("B.fig15.braking_time_increase"), t_c=tc)
    return float("nan") if need is None else need


def _step_share(t, t2):
    """The share of a STEP from 0 at t = 0 to 1 at ``t2`` reached at ``t`` (Eq. (18),
    with the corrected middle branch)."""
    z = min(max(t / t2, 0.0), 1.0)
    return z * z * (3 - 2 * z)


@claim("B.fig15", "B.fig15.braking_time_increase", "B.fig15.lower_dynamics")
def fig15(ctx):
    from brakelab.plots import drum_brake as P

    a = _drum("fig15", actuator="magnet")
    b = _drum("fig15", actuator="thruster")
    ta, tb = a.metrics["braking_time"], b.metrics["braking_time"]
    inc = 100 * (tb / ta - 1)
    figs = ctx.figure("B_fig15", P.fig15(a, b, paper_value("B.fig15.braking_time_increase")))
    fa, fb = a.F_f[0].max(), b.F_f[0].max()
    inc_release = 100 * (b.metrics["t_stop"] / a.metrics["t_stop"] - 1)
    inc_piston = 100 * (_closed_tb(a.params, a.params["T_set"]) / ta - 1)
    need_eps = _eps_needed(a, b)
    return {
        "B.fig15": Result(
            f"t_B {ta:.3f} s vs {tb:.3f} s",
            "pass" if tb > ta else "fail",
            "criterion: the thruster brake stops later. Derived: by the braking-impulse "
            "identity E2 a slower force rise delays the stop of any STEP-released brake. "
            + _audit(a, b),
            "derived",
            figs,
        ),
        "B.fig15.braking_time_increase": Result(
            inc,
            None,
            f"Increase of t_B from the first contact, thruster (force released by a STEP over "
            f"0.37 s) against magnet; by identity E2 the paper's "
            f"{paper_value('B.fig15.braking_time_increase'):g} % needs a spring relaxation "
            f"over the closing stroke eps = {need_eps:.2f}, against the drawing's "
            f"{a.static['eps']:.3f}: the spring travel is not given.",
            "predicted",
            diagnosis="underdetermined",
            readings=[
                dict(name="from first contact, STEP release", value=inc, primary=True),
                dict(name="from release, STEP release", value=inc_release),
                dict(name="from first contact, piston at constant speed", value=inc_piston),
                dict(name="from release, multibody piston law (sigma_T fitted to this claim)",
                     value=_mbs()["fig15_piston"]["increase_release"]),
                dict(name="from first contact, multibody piston law (same sigma_T)",
                     value=_mbs()["fig15_piston"]["increase_contact"]),
            ],
            criterion=TB_CRITERION + "; the thruster as paper B models its balancing forces "
            "(a STEP function, Eq. (14), over the piston descent)",
            detail="100 (t_B,TKTG / t_B,TKT - 1), t_B from first contact to stop (as for every "
            "case); with J_u and lifting the drum stops "
            f"({b.metrics['t_stop']:.3f} s after the release) before the thruster's force is "
            "fully developed. A piston descending at a constant, oil-flow-limited speed would "
            "only delay the contact (the torque then builds within the contact compliance): "
            "from the contact on it brakes like the magnet brake without its force rise, "
            f"Eq. (3) {_closed_tb(a.params, a.params['T_set']):.4f} s; from the release it "
            "depends on the share of the stroke that closes the gap, which paper B does not "
            "give. " + _fig15_release(a, b) + " " + _piston_text(),
        ),
        "B.fig15.lower_dynamics": Result(
            f"peak shoe friction {fb:.0f} N vs {fa:.0f} N",
            "pass" if fb < fa else "fail",
            "criterion: peak friction force on a shoe lower with the thruster. By "
            "construction: the thruster's force is a STEP over 0.37 s and the drum stops "
            f"{b.metrics['t_stop']:.3f} s after the release, when it has reached "
            f"{_step_share(b.metrics['t_stop'], 0.37):.2f} of its full value, so its "
            "peak is lower whatever the dynamics (structural).",
            "structural",
        ),
    }


# --- SIME 45K ----------------------------------------------------------------------
def _table5_contact(r):
    """The first contact Table 5's 3-D braking time asks for, by identity E2."""
    from brakelab.numeric import engagement as E

    p, m = r.params, r.metrics
    paper_tb = paper_value("B.table5.t_B.model3d")
    # the 3-D torque: the model's static torque scaled by the paper's pad friction force
    T3d = (
        r.static["T_static"]
        * paper_value("B.table5.F_B.model3d")
        / float(np.mean(r.static["F_static"]))
    )
    c = [
        E.contact_for_braking_time(p["J"], p["omega"], T3d, p["T_R"], p["rise_time"], paper_tb + d)
        for d in (5e-3, 0.0, -5e-3)
    ]
    ts = E.stop_time(p["J"], p["omega"], r.static["T_static"], p["T_R"], p["rise_time"])
    return (
        f"By the braking-impulse identity E2 (brakelab.numeric.engagement; the caliper stops "
        f"{1e3 * abs(m['t_stop'] - ts):.1f} ms from it) the paper's {paper_tb} s with its 3-D "
        f"torque {T3d:.1f} N m needs the pads to touch {c[1]:.3f} s after the release "
        f"({c[0]:.3f}-{c[2]:.3f} s for +-0.005 s); the planar caliper's touch at "
        f"{m['t_contact']:.3f} s, hence its longer t_B. "
    )


def table5_numbers(r, mbs) -> dict:
    """Table 5 (3-D)'s numbers, as data: from the lumped run ``r`` (``_disc("table5")``)
    and the multibody evidence ``mbs`` (``disc_brake_mbs.evidence()``). Times [s], forces
    [N], the torque setting [N*m], R_e [m]."""
    m = r.metrics
    t_eq3 = _closed_tb(r.params, m["T_B_steady"])
    return {
        "t_B": m["braking_time"], "t_stop": m["t_stop"], "t_B_eq3": t_eq3,
        "delay_pct": 100 * (m["braking_time"] / t_eq3 - 1),
        "t_B_mbs": mbs["claims"]["B.table5.t_B.model3d"], "t_contact_mbs": mbs["t_contact"],
        "F_N": m["F_N_steady"], "F_B": m["F_B_steady"],
        "F_N_mbs": mbs["claims"]["B.table5.F_N.model3d"],
        "F_B_mbs": mbs["claims"]["B.table5.F_B.model3d"],
        "T_set": r.params["T_set"], "R_e": DB.R_e(r.params),
    }


@claim("B.table5.t_B.model3d", "B.table5.F_N.model3d", "B.table5.F_B.model3d")
def table5(ctx):
    from brakelab.report.prose import fill

    r = _disc("table5")
    n = table5_numbers(r, _dmbs())

    def text(key, **more):
        return fill("paper_B_disc", key, **more)

    eq3 = {"name": "Eq. (3) with the simulated torque (no engagement dynamics)",
           "value": n["t_B_eq3"]}
    return {
        "B.table5.t_B.model3d": Result(
            None, None,
            text("B.table5.t_B.model3d.note", delay_pct=n["delay_pct"], t_B_eq3=n["t_B_eq3"]),
            "derived",
            readings=[
                dict(name="lumped, from first contact", value=n["t_B"],
                     choices={"model": "lumped", "t_B_start": "first contact"}),
                dict(name="lumped, from release", value=n["t_stop"],
                     choices={"model": "lumped", "t_B_start": "release"}),
                dict(name=DISC_MBS_READING + ", from first contact", value=n["t_B_mbs"],
                     choices={"model": "rebuilt SIME 45K", "t_B_start": "first contact"}),
            ],
            null=eq3,
            detail=text("B.table5.t_B.model3d.detail", t_B_eq3=n["t_B_eq3"],
                        t_contact_mbs=n["t_contact_mbs"], contact=_table5_contact(r),
                        audit=_audit(r)),
        ),
        "B.table5.F_N.model3d": Result(
            n["F_N"], None,
            text("B.table5.F_N.model3d.note", T_set=n["T_set"], R_e=n["R_e"]), "derived",
            readings=_disc_readings(n["F_N"], "B.table5.F_N.model3d"),
            detail=text("B.table5.F_N.model3d.detail"),
        ),
        "B.table5.F_B.model3d": Result(
            n["F_B"], None, text("B.table5.F_B.model3d.note"), "derived",
            readings=_disc_readings(n["F_B"], "B.table5.F_B.model3d"),
        ),
    }


@claim(
    "B.fig13",
    "B.fig14",
    "B.fig14.F_case1",
    "B.fig14.F_case3",
    "B.fig14.F_case2",
    "B.fig14.F_case2star",
)
def fig13_14(ctx):
    from brakelab.plots import disc_brake as P

    arr = DB.arrangements()
    runs = {a: _disc("table5", arrangement=a) for a in arr}
    f13 = ctx.figure("B_fig13", P.arrangements_sketch(arr))
    f14 = ctx.figure("B_fig14", P.fig14(runs, P.paper_shaft_forces(paper_value), arr))
    F = {a: r.metrics["shaft_force_peak"] for a, r in runs.items()}
    gv = DB.gravity_asymmetry(DB.case("table5"))
    ang = {a: v[1] for a, v in arr.items()}
    obs = {a: gv["weight"] * np.sin(ang[a]) for a in ("2", "2*")}
    one = (
        "one caliper: its two pads' friction forces add on the shaft, 2 F_B "
        "independent of the caliper's position. "
    )
    FB2 = 2 * runs["3"].metrics["F_B_steady"]
    w1 = 2 * gv["weight"] * np.sin(ang["1"])
    one1 = one + (
        f"Observation (not used): the paper's {paper_value('B.fig14.F_case1'):g} N is within "
        f"{100 * abs((FB2 - w1) / paper_value('B.fig14.F_case1') - 1):.1f} % "
        f"of 2 F_B - 2 W sin(17 deg) = {FB2 - w1:.0f} N (W: the "
        "41 kg brake's weight), as cases 2/2* match W sin(angle): the paper's shaft force "
        "seems to carry a weight component of the calipers."
    )
    two = (
        "Two identical calipers opposite each other: their friction forces form a pure "
        "couple, the shaft force is zero. Tested: gravity on each caliper's moving parts in "
        "its own orientation. The pads close along the horizontal disc axis, gravity has "
        f"component {gv['axial_gravity']:g} along it and does no work on the closing, so "
        "both calipers close at the same instant at any angle; its moment about the pillar "
        f"pivot (pillar tilted by {1e3 * gv['theta_c']:.2f} mrad at contact) is "
        f"{gv['M_gravity']:.3f} N m against the spring's {gv['M_spring']:.0f} N m "
        f"(ratio {gv['ratio']:.1e}), a shaft force of {gv['shaft_force']:.2f} N at most. No "
        "stated effect gives 100-200 N. Observation: the paper's values agree with the "
        f"41 kg brake's weight component W sin(angle) = {obs['2']:.1f} N (17 deg) and "
        f"{obs['2*']:.1f} N (30 deg), a static load the text does not mention, not a "
        "braking dynamic. "
    )
    ok14 = F["2"] < 0.1 * F["1"] and F["2*"] < 0.1 * F["3"]
    # readings of Fig. 13 (no free parameter): one caliper at 17 deg or at 0 deg; two
    # calipers diametrically opposite or mirrored about the vertical (at a and pi - a)
    r2 = {a: runs[a] for a in ("2", "2*")}
    mirrored = {a: DB.shaft_force_layout(r2[a], (ang[a], np.pi - ang[a])) for a in r2}
    one_readings = [
        dict(name="one caliper at 17 deg", value=F["1"]),
        dict(name="one caliper at 0 deg", value=F["3"]),
    ]
    crit_one = (
        "the arrangement's number in the text (1: at the manufacturer's 17 deg; 3: the "
        "remaining one, horizontal); the planar caliper's shaft force does not see the angle"
    )
    crit_two = (
        "the text's purpose of case 2, 'for unloading of the shaft' with 'two or more friction "
        "pairs': the layout whose pairs cancel, diametrically opposite"
    )
    # one caliper: the shaft carries both pads' friction forces, at least 2 F_B = T_set/R_e
    FB_static = 2 * runs["3"].static["F_static"]
    # derived: the peak is 2 F_B set by the torque setting (the caliper has no overshoot)
    bound = (
        f"One caliper loads the shaft with its two pads' friction forces, never less than "
        f"2 F_B = T_set/R_e = {FB_static:.1f} N at any angle"
    )

    def one_claim(tid):
        paper = paper_value(tid)
        below = paper < FB_static * (1 - 1e-6)
        short = bound + (
            f"; the paper's {paper:g} N lies below that bound, and this model gives "
            f"arrangements 1 and 3 the same {F['1']:.1f} N." if below else "."
        )
        return Result(
            F["1"] if tid.endswith("case1") else F["3"],
            "fail" if below else None,
            short,
            "derived",
            diagnosis="bounded",
            readings=[dict(rd, primary=(rd["name"].endswith("17 deg") == tid.endswith("1")))
                      for rd in one_readings]
            + [dict(name=DISC_MBS_READING, value=_dmbs()["claims"][tid])],
            criterion=crit_one + "; " + DISC_CRITERION,
            detail=(one1 if tid.endswith("case1") else one + (
                "Tension (the report's tensions, fig14_case3_vs_fig12_case2): the paper's "
                f"{paper:g} N is {paper / (2 * paper_value('B.table5.F_B.model3d')):.4f} "
                "of 2 F_B of its Table 5, no overshoot, where Fig. 12 case 2 with the same "
                f"inputs prints K_d {paper_value('B.fig12.Kd_case2'):g}.")),
        )

    def two_claim(a, tid):
        return Result(
            F[a],
            None,
            f"Two identical calipers opposite each other form a pure couple: {F[a]:.2f} N, at "
            f"most {gv['shaft_force']:.2f} N from gravity on the moving parts; mirrored about "
            f"the vertical they would load the shaft with {mirrored[a]:.0f} N.",
            "structural",
            diagnosis="bounded",
            readings=[
                dict(name="two, diametrically opposite", value=F[a], primary=True),
                dict(name="two, mirrored about the vertical", value=mirrored[a]),
                dict(name=DISC_MBS_READING + ", two opposite (gravity along each pillar)",
                     value=_dmbs()["claims"][tid]),
            ],
            criterion=crit_two + "; " + DISC_CRITERION,
            detail=two,
        )

    return {
        "B.fig13": Result(
            "arrangements drawn as read from the text",
            "pass",
            "1: one caliper at 17 deg; 2: two opposed calipers at 17 deg; 2*: at "
            "30 deg; 3: one caliper horizontal (data/sime45k.toml [arrangements]).",
            "input",
            f13,
        ),
        "B.fig14": Result(
            {k: round(v, 1) for k, v in F.items()},
            "pass" if ok14 else "fail",
            "criterion: two calipers unload the shaft (peak < 10 % of one caliper's). "
            "Structural: two identical opposed calipers cancel in any symmetric rigid model. "
            + _audit(*runs.values()),
            "structural",
            f14,
        ),
        "B.fig14.F_case1": one_claim("B.fig14.F_case1"),
        "B.fig14.F_case3": one_claim("B.fig14.F_case3"),
        "B.fig14.F_case2": two_claim("2", "B.fig14.F_case2"),
        "B.fig14.F_case2star": two_claim("2*", "B.fig14.F_case2star"),
    }


@claim("B.text.disc_runout_insensitive")
def disc_runout(ctx):
    d0 = _disc("table5")
    d1 = max(
        (_disc("table5", runout=0.25e-3, phi_e=float(a)) for a in PHASES),
        key=lambda x: x.metrics["Kd_torque"],
    )
    r0 = _drum("fig12_case3")
    r1 = max((_drum("fig10", phi_e=float(a)) for a in PHASES), key=lambda x: x.metrics["Kd_torque"])
    dd = abs(d1.metrics["Kd_torque"] / d0.metrics["Kd_torque"] - 1)
    dr = abs(r1.metrics["Kd_torque"] / r0.metrics["Kd_torque"] - 1)
    ok = dd < 0.01 and dd < 0.2 * dr
    return Result(
        f"K_d change with 0.25 mm run-out: disc {100 * dd:.2f} %, drum {100 * dr:.1f} %",
        "pass" if ok else "fail",
        "criterion: the disc brake's K_d changes by < 1 % with 0.25 mm radial run-out "
        "and by less than a fifth of the drum brake's change. Structural: radial run-out "
        "moves the friction radius of a disc, not its pad forces.",
        "structural",
    )
