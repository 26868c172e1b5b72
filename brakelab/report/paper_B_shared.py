"""Paper B's dynamic claims, what they share: the runs of the planar models cached per
report, the multibody models' evidence (:mod:`brakelab.reproduction`), the readings,
criteria and sentences several claim modules of :mod:`brakelab.report.claims` use
(``paper_B_drum``, ``paper_B_drum_times``, ``paper_B_fig12``, ``paper_B_fig15``,
``paper_B_disc``). Outside ``claims/``, so that an edit here runs all of them again
(:mod:`brakelab.report.claim_cache`).

Paper B, dynamic (multibody) results: Eqs. (17)-(18), Figs. 1, 7-15, Tables 3-5 (3-D model).

The brakes are brakelab's planar models (:mod:`brakelab.numeric.drum_brake`,
:mod:`brakelab.numeric.disc_brake`) with ONE parameter set each (``data/tkt300.toml``,
``data/sime45k.toml``). Two TKT-300 values were identified from the two K_d of
Fig. 8 (``h_M``, ``m_L``): those claims are ``fitted``. A dynamic result the model's
construction fixes is ``structural``, a steady force set by the torque setting is
``derived``; the rest is ``predicted``. A value out of the model's reach is ``fail`` with
its ``diagnosis``. Simulations shared by several claims are cached per run.

The TKT-300 claims also show, as a non-primary reading, the value of the model with the
paper's elements (:mod:`brakelab.numeric.drum_brake_mbs`: bushings, lining contact,
armature, stop), whose heavy runs are kept on disk
(``brakelab.reproduction.drum_mbs_evidence.evidence``); the
SIME 45K claims likewise the value of :mod:`brakelab.numeric.disc_brake_mbs` (pillar,
lever-cam and pads on steel pins, distributed pads, armature, stop;
``brakelab.reproduction.disc_mbs_evidence.evidence``).
"""

from __future__ import annotations

import functools

import numpy as np

from brakelab.numeric import disc_brake as DB
from brakelab.numeric import drum_brake as DR
from brakelab.numeric import drum_brake_mbs as MB
from brakelab.numeric.closed_form import braking_time
from brakelab.report import judge
from brakelab.report.prose import fill
from brakelab.reproduction import contact_si_evidence as SE
from brakelab.reproduction import disc_mbs_evidence as DE
from brakelab.reproduction import drum_energy_audit as EA
from brakelab.reproduction import drum_mbs_evidence as ME
from brakelab.reproduction import drum_mbs_identify as MI

FITTED = (
    "identified: h_M, m_L of data/tkt300.toml ([brake], one set for both drum models) "
    "come from this value and its sibling, their overshoots K_d - 1 fitted inside the "
    "plausibility criterion's bounds (data/plausibility.toml) by the multibody "
    "identification (brakelab.reproduction.drum_mbs_identify.identify)"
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


#: which of the two TKT-300 models is primary (stated before any comparison with the paper)
MODEL_CRITERION = (
    "primary: the model whose undeclared lever data are identified within physical bounds "
    "from the declared identification claims (the two-lever model, from Fig. 8); the "
    "multibody model's identification ends at its bounds"
)
#: the readings' choice values, said once in data/targets.toml [judge.readings.values]
#: and indexed here (a list of another length there fails at import): the models (the
#: TKT-300's two, the SIME 45K's two), the two readings of the printed contact stiffness,
#: where t_B starts, Fig. 13's two arrangements, Fig. 15's three thruster laws
TWO_LEVER, MBS, LUMPED, REBUILT = judge.choice_values()["model"]
PRINTED_K, SI_K = judge.choice_values()["contact_stiffness"]
FIRST_CONTACT, RELEASE = judge.choice_values()["t_B_start"]
TEXT_ARR, OTHER_ARR = judge.choice_values()["arrangement"]
STEP_LAW, PISTON_LAW, MBS_PISTON_LAW = judge.choice_values()["thruster_law"]
MBS_READING = MBS + " (drum-brake-mbs)"


@functools.cache
def _text(key: str, **values) -> str:
    """Template ``key`` of data/prose/paper_B_shared.md with ``values``."""
    return fill("paper_B_shared", key, **values)


def _mbs():
    """The multibody model's numbers (brakelab.reproduction.drum_mbs_evidence.evidence, on disk)."""
    return ME.evidence()


def _mbs_reading(cid):
    return dict(name=MBS_READING, value=_mbs()["claims"][cid])


@functools.cache
def _mbs_si():
    """The multibody TKT-300 under the SI reading of k
    (brakelab.reproduction.contact_si_evidence.drum_evidence, on disk)."""
    return SE.drum_evidence()


@functools.cache
def _plausible(si: bool) -> bool:
    """Whether the drum set of a reading of k passes the plausibility criterion
    (data/plausibility.toml; the same for both drum models: one set per reading)."""
    return SE.drum_plausibility(**(SE.drum_values() if si else {}))["passes"]


def _si_text(cid, si) -> str:
    """The SI reading of k in words, for a TKT-300 claim: both models' values under it
    (``si``: the two-lever one), their errors on the scored quantity, and why the reading
    is not primary (its parameter set fails the plausibility criterion)."""
    from brakelab.report.targets import targets

    t = targets()[cid]
    pl = SE.drum_plausibility(**SE.drum_values())
    v = SE.drum_values()
    pen, _, hi, _ = pl["checks"]["static_contact"]

    def err(x):
        e = judge.rel(t, x)
        return "" if e is None else f" ({100 * e:+.1f} %)"

    mbs = _mbs_si()["claims"][cid]
    why = (
        _text("si.passes")
        if pl["passes"]
        else _text("si.fails", fails=", ".join(pl["fails"]), pen_mm=1e3 * pen, gap_mm=1e3 * hi)
    )
    return (
        _text(
            "si",
            k=_e(v["k"]),
            m_L=v["m_L"],
            h_M=v["h_M"],
            mbs=f"{mbs:.4g}{err(mbs)}",
            two_lever=f"{si:.4g}{err(si)}",
            why=why,
        )
        + " "
    )


def _cells(values, label="", more=None):
    """The four model x contact-stiffness readings of a TKT-300 claim: ``values`` the
    claim's value under (two-lever, printed k), (two-lever, SI k), (the paper's elements,
    printed k), (the paper's elements, SI k), each SI cell on the reading's own lever
    values (data/tkt300.toml [alternatives.contact_si]; one set for both models, judged by
    the plausibility criterion); ``label`` ends each reading's name; ``more``: four dicts
    of further fields (a claim that states its own criterion: ``passes``, its
    ``rel_error``; a ``name`` of its own)."""
    rows = (
        ("two-lever model (drum-brake)", TWO_LEVER, PRINTED_K),
        ("two-lever model, k in SI (its own lever values)", TWO_LEVER, SI_K),
        (MBS_READING, MBS, PRINTED_K),
        (MBS_READING + ", k in SI (its own lever values)", MBS, SI_K),
    )
    more = more or [{}] * len(rows)
    return [
        {
            **dict(
                name=name + label,
                value=v,
                choices=_choice(model, k=k),
                plausible=_plausible(k == SI_K),
            ),
            **extra,
        }
        for (name, model, k), v, extra in zip(rows, values, more, strict=True)
    ]


def _kd_readings(value, cid, si):
    """A TKT-300 claim's readings, model x contact stiffness, where both multibody
    evidences hold its value under ``cid`` (a K_d; a T_B or F_N of Tables 3, 4): the
    two-lever model (``value``) and the model with the paper's elements, each with the
    printed k and with its SI reading (``si``: the two-lever value; data/tkt300.toml
    [alternatives.contact_si], its own lever values, for both models)."""
    return _cells((value, si, _mbs()["claims"][cid], _mbs_si()["claims"][cid]))


def _ablation_text():
    """One sentence: the paper's elements added one at a time do not close the gaps."""
    a = _mbs()["ablation"]
    g = max(a[0]["Kd"])
    return _text(
        "ablation",
        n_c=MB.case("table3")["n_c"],
        gap_mm=1e3 * g,
        kd_first=a[0]["Kd"][g],
        kd_last=a[-1]["Kd"][g],
        tb_first=a[0]["t_B"],
        tb_last=a[-1]["t_B"],
    )


def _ablation_rows():
    a = _mbs()["ablation"]
    gaps = sorted(a[0]["Kd"])
    return gaps, [
        [
            r["step"],
            *(f"{r['Kd'][x]:.4f}" for x in gaps),
            f"{r['t_contact']:.5f}",
            f"{r['t_B']:.5f}",
            f"{r['energy_residual']:.1e}",
        ]
        for r in a
    ]


def _ablation_detail():
    gaps, rows = _ablation_rows()
    return _text(
        "ablation.detail",
        gaps="/".join(f"{1e3 * x:g}" for x in gaps),
        rows="; ".join(
            f"{r[0]}: {'/'.join(r[1 : 1 + len(gaps)])}, {r[-3]} s, {r[-2]} s" for r in rows
        ),
        audit=_mbs_audit_text(
            max(abs(r["energy_residual"]) for r in _mbs()["ablation"]), "TKT-300"
        ),
    )  # the audit's sentence ends with its space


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
            out.append(
                _text("what_it_takes.none", input=r["input"], lo=r["range"][0], hi=r["range"][1])
            )
        else:
            out.append(
                _text(
                    "what_it_takes.needed",
                    input=r["input"],
                    needed=_e(r["needed"]),
                    judged="plausible" if r["plausible"] else "implausible",
                    lo=_e(lo),
                    hi=_e(hi),
                )
            )
    return _text("what_it_takes", model=_mbs()["claims"][cid], needs="; ".join(out)) + " "


def _identifiability_text():
    """Which parameter combinations the declared claims fix, and where they pull."""
    i = _mbs()["identification"]
    names = list(i["params"])
    sv = i["singular_values"]
    weak = i["directions"][-1]
    comb = " ".join(f"{c:+.2f} ln {n}" for c, n in zip(weak, names, strict=True) if abs(c) > 0.05)
    rows = dict(zip(i["targets"], i["jacobian"], strict=True))
    contact = max(abs(x) for k, r in rows.items() if "contact" in k for x in r)
    down = [n for n, g in i["gradient"].items() if g > 0]
    return (
        _text(
            "identifiability",
            step_pct=100 * MI.JACOBIAN_STEP,
            singular_values=", ".join(f"{x:.3g}" for x in sv),
            weakest=comb,
            condition=sv[0] / sv[-1],
            contact=contact,
            falling=", ".join(down),
        )
        + " "
    )


def _identification_detail():
    i = _mbs()["identification"]
    miss = "; ".join(
        f"{k}: {i['values'][k]:.4g} against {v[0]:.4g} ({100 * (i['values'][k] / v[0] - 1):+.0f} %)"
        for k, v in i["targets"].items()
    )
    at = ", ".join(f"{k} {v:g} in [{lo:g}, {hi:g}]" for k, (v, lo, hi) in i["params"].items())
    return (
        " "
        + _text(
            "identification",
            names=", ".join(MI.IDENTIFIED),
            bounds="; ".join(f"{k} {why}" for k, (_lo, _hi, why) in MI.IDENTIFIED.items()),
            at=at,
            miss=miss,
        )
        + " "
        + _identifiability_text()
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


def _tb_matrix(m, cid, si_m):
    """A TKT-300 braking time's readings: two-lever from the first contact and from the
    release, the model with the paper's elements from the first contact (its evidence);
    each model with the printed k and with its SI reading (``si_m``: the two-lever run's
    metrics under [alternatives.contact_si]), from the first contact."""
    return [
        dict(
            name="two-lever, from first contact",
            value=m["braking_time"],
            choices=_choice(TWO_LEVER, FIRST_CONTACT),
            plausible=_plausible(False),
        ),
        dict(
            name="two-lever, from release",
            value=m["t_stop"],
            choices=_choice(TWO_LEVER, RELEASE),
            plausible=_plausible(False),
        ),
        dict(
            name="two-lever, k in SI, from first contact",
            value=si_m["braking_time"],
            choices=_choice(TWO_LEVER, FIRST_CONTACT, k=SI_K),
            plausible=_plausible(True),
        ),
        dict(
            name=MBS_READING + ", from first contact",
            value=_mbs()["claims"][cid],
            choices=_choice(MBS, FIRST_CONTACT),
            plausible=_plausible(False),
        ),
        dict(
            name=MBS_READING + ", k in SI, from first contact",
            value=_mbs_si()["claims"][cid],
            choices=_choice(MBS, FIRST_CONTACT, k=SI_K),
            plausible=_plausible(True),
        ),
    ]


@functools.cache
def _convergence(name):
    c = DR.convergence(DR.case(name))
    worst = 100 * c["max_rel_change"]
    return f"tenfold tighter tolerances change the metrics by at most {worst:.2f} %"


def _audit(*runs):
    """What the planar runs' own energy residual checks, with its value: the rotor's
    kinetic energy against the work of the friction and load torques on it (drum or disc
    alone; :func:`brakelab.numeric.drum_brake.metrics`): the integration of the rotor's
    equation, not the levers', pads' or contacts' forces, so no K_d rests on it."""
    r = max(abs(x.metrics["energy_residual"]) for x in runs)
    disc = [isinstance(x, DB.DiscRun) for x in runs]
    rotor = "disc" if all(disc) else "drum" if not any(disc) else "drum and disc"
    return (
        f"{rotor}-only energy balance residual max {r:.1e} (it checks the integration "
        f"of the rotor's equation, not the forces on the levers or pads)"
    )


def _mbs_audit_text(residual: float, brake: str) -> str:
    """What a multibody model's own energy residual checks: its power is built from the
    same expressions as its generalized forces, so the integrator, not the physics."""
    return _text("mbs_audit", brake=brake, residual=residual) + " "


@functools.cache
def _energy_audits():
    return EA.audits()


def _energy_audit_text(model: str) -> str:
    """The energy audit written apart from the equations (brakelab.numeric.energy_audit)
    for the drum model ``model`` (:data:`TWO_LEVER` or :data:`MBS`): what it
    checks, what not, its residuals."""
    rows = [r for r in _energy_audits() if r["model"] == model]
    runs = ", ".join(f"{r['case']} over {r['t_end']:g} s {r['residual']:.0e}" for r in rows)
    return (
        f"Energy audit of the {model} model written apart from its equations "
        "(brakelab.reproduction.drum_energy_audit: every body's energy from its own "
        "kinematics, every force's power as force . velocity, along the model's "
        f"trajectory; residual {runs}): it checks that the equations of motion carry "
        "the forces the bodies' energies imply (an injected spring-moment sign slip or a "
        "missing contact force raises it above 1e-6, tests/test_energy_audit.py); it "
        "compares nothing with the paper, so it validates no K_d or t_B of paper B. "
    )


#: which SIME 45K model is primary (stated before any comparison with the paper)
DISC_CRITERION = (
    "primary: the lumped model (disc-brake), on which every SIME 45K claim is scored; the "
    "multibody model with the paper's elements takes its added data from the drawing's "
    "proportions (none identified) and is shown beside it"
)
DISC_MBS_READING = "with the paper's elements (disc-brake-mbs)"


@functools.cache
def _dmbs():
    """The SIME 45K multibody model's numbers
    (brakelab.reproduction.disc_mbs_evidence.evidence, on disk)."""
    return DE.evidence()


@functools.cache
def _dmbs_si():
    """The SIME 45K multibody model under the SI reading of k
    (brakelab.reproduction.contact_si_evidence.disc_evidence, on disk)."""
    return SE.disc_evidence()


def _disc_choice(model, k=PRINTED_K, **more):
    return {"model": model, "contact_stiffness": k, **more}


def _disc_cells(values, name="lumped model (disc-brake)", extra=None, **more):
    """A SIME 45K claim's four model x contact-stiffness readings: ``values`` under
    (lumped, printed k), (lumped, SI k), (rebuilt SIME 45K, printed k), (rebuilt, SI k);
    ``extra``: four dicts of further fields (``passes`` of a claim with its own
    criterion); ``more``: further choices, the same for all four."""
    cells = (
        (name, LUMPED, PRINTED_K),
        (name + ", k in SI", LUMPED, SI_K),
        (DISC_MBS_READING, REBUILT, PRINTED_K),
        (DISC_MBS_READING + ", k in SI", REBUILT, SI_K),
    )
    extra = extra or [{}] * len(cells)
    return [
        {**dict(name=n, value=v, choices=_disc_choice(m, k, **more)), **x}
        for (n, m, k), v, x in zip(cells, values, extra, strict=True)
    ]


def _disc_readings(value, cid, si, name="lumped model (disc-brake)", **more):
    """A SIME 45K claim's readings, model x contact stiffness: the lumped model
    (``value``; ``si``: its value under the SI reading of k) and the rebuilt SIME 45K,
    each with the printed k and its SI reading; ``more``: further choices, the same for
    all four."""
    return _disc_cells((value, si, _dmbs()["claims"][cid], _dmbs_si()["claims"][cid]), name, **more)


def _disc_si():
    """The SIME 45K's values under the SI reading of k (data/tkt300.toml
    [alternatives.contact_si]'s k; no lever values to re-identify)."""
    return SE.disc_values()


def _disc_ablation_rows():
    a = _dmbs()["ablation"]
    cases = list(a[0]["Kd"])
    # 4 decimals: an overshoot below 1e-4 is at the integration's tolerance (it moves
    # from run to run with the generated code's rounding)
    return cases, [
        [
            r["step"],
            *(f"{r['Kd'][c] - 1:.4f}" for c in cases),
            f"{r['t_contact']:.5f}",
            f"{r['t_B']:.5f}",
            f"{r['energy_residual']:.1e}",
        ]
        for r in a
    ]


def _disc_ablation_detail():
    _, rows = _disc_ablation_rows()
    return (
        "Ablation of the SIME 45K (brakelab.reproduction.disc_mbs_ablation.ablation; K_d - 1 of "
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
            out.append(
                f"{r['input']} = {_e(r['needed'])} (between {_e(b0)} and {_e(b1)}; "
                + ("plausible" if r["plausible"] else "implausible")
                + f", range {_e(lo)}-{_e(hi)})"
            )
    return (
        "With the paper's elements "
        "(brakelab.reproduction.disc_mbs_what_it_takes.what_it_takes, "
        f"model {_dmbs()['claims'][cid]:.4f}) the paper's overshoot needs: " + "; ".join(out) + ". "
    )


PHASES = np.linspace(0, 2 * np.pi, 12, endpoint=False)
