"""Paper B, the SIME 45K: Table 5, Figs. 13-14, its insensitivity to run-out (3-D model).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import disc_brake as DB
from brakelab.numeric import engagement as E
from brakelab.plots import disc_brake as P
from brakelab.report.paper_B_shared import (
    DISC_MBS_READING,
    FIRST_CONTACT,
    LUMPED,
    OTHER_ARR,
    PHASES,
    REBUILT,
    RELEASE,
    SI_K,
    TEXT_ARR,
    _audit,
    _closed_tb,
    _disc,
    _disc_cells,
    _disc_choice,
    _disc_readings,
    _disc_si,
    _dmbs,
    _dmbs_si,
    _drum,
)
from brakelab.report.prose import fill
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value

#: Fig. 14's criterion: two calipers unload the shaft, their peak below this share of one
#: caliper's
UNLOADED = 0.1


# --- SIME 45K ----------------------------------------------------------------------
def _table5_contact(r):
    """The first contact Table 5's 3-D braking time asks for, by identity E2."""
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
        "t_B": m["braking_time"],
        "t_stop": m["t_stop"],
        "t_B_eq3": t_eq3,
        "delay_pct": 100 * (m["braking_time"] / t_eq3 - 1),
        "t_B_mbs": mbs["claims"]["B.table5.t_B.model3d"],
        "t_contact_mbs": mbs["t_contact"],
        "F_N": m["F_N_steady"],
        "F_B": m["F_B_steady"],
        "F_N_mbs": mbs["claims"]["B.table5.F_N.model3d"],
        "F_B_mbs": mbs["claims"]["B.table5.F_B.model3d"],
        "T_set": r.params["T_set"],
        "R_e": DB.R_e(r.params),
    }


@claim("B.table5.t_B.model3d", "B.table5.F_N.model3d", "B.table5.F_B.model3d")
def table5(ctx):
    r = _disc("table5")
    n = table5_numbers(r, _dmbs())
    si = _disc("table5", **_disc_si()).metrics  # the SI reading of k

    def text(key, **more):
        return fill("paper_B_disc", key, **more)

    eq3 = {
        "name": "Eq. (3) with the simulated torque (no engagement dynamics)",
        "value": n["t_B_eq3"],
    }
    return {
        "B.table5.t_B.model3d": Result(
            None,
            None,
            text("B.table5.t_B.model3d.note", delay_pct=n["delay_pct"], t_B_eq3=n["t_B_eq3"]),
            "derived",
            readings=[
                dict(
                    name="lumped, from first contact",
                    value=n["t_B"],
                    choices=_disc_choice(LUMPED, t_B_start=FIRST_CONTACT),
                ),
                dict(
                    name="lumped, from release",
                    value=n["t_stop"],
                    choices=_disc_choice(LUMPED, t_B_start=RELEASE),
                ),
                dict(
                    name="lumped, k in SI, from first contact",
                    value=si["braking_time"],
                    choices=_disc_choice(LUMPED, SI_K, t_B_start=FIRST_CONTACT),
                ),
                dict(
                    name=DISC_MBS_READING + ", from first contact",
                    value=n["t_B_mbs"],
                    choices=_disc_choice(REBUILT, t_B_start=FIRST_CONTACT),
                ),
                dict(
                    name=DISC_MBS_READING + ", k in SI, from first contact",
                    value=_dmbs_si()["claims"]["B.table5.t_B.model3d"],
                    choices=_disc_choice(REBUILT, SI_K, t_B_start=FIRST_CONTACT),
                ),
            ],
            null=eq3,
            detail=text(
                "B.table5.t_B.model3d.detail",
                t_B_eq3=n["t_B_eq3"],
                t_contact_mbs=n["t_contact_mbs"],
                contact=_table5_contact(r),
                audit=_audit(r) + ".",
            ),
        ),
        "B.table5.F_N.model3d": Result(
            n["F_N"],
            None,
            text("B.table5.F_N.model3d.note", T_set=n["T_set"], R_e=n["R_e"]),
            "derived",
            readings=_disc_readings(n["F_N"], "B.table5.F_N.model3d", si["F_N_steady"]),
            detail=text("B.table5.F_N.model3d.detail"),
        ),
        "B.table5.F_B.model3d": Result(
            n["F_B"],
            None,
            text("B.table5.F_B.model3d.note"),
            "derived",
            readings=_disc_readings(n["F_B"], "B.table5.F_B.model3d", si["F_B_steady"]),
        ),
    }


def _fig14_readings(F, F_si, arr) -> list[dict]:
    """Fig. 14's direction under each model x k: the peak shaft force of every
    arrangement ({arrangement: N}; ``F``, ``F_si``: the lumped model's with the printed k
    and its SI reading; the rebuilt SIME 45K's from its evidences, by the Fig. 14 claims'
    IDs), passing when two calipers load the shaft with < :data:`UNLOADED` of one
    caliper's."""
    ids = {
        "1": "B.fig14.F_case1",
        "2": "B.fig14.F_case2",
        "2*": "B.fig14.F_case2star",
        "3": "B.fig14.F_case3",
    }
    forces = (F, F_si, *({a: e["claims"][ids[a]] for a in arr} for e in (_dmbs(), _dmbs_si())))
    return _disc_cells(
        [{a: round(f[a], 1) for a in arr} for f in forces],
        extra=[
            dict(passes=bool(f["2"] < UNLOADED * f["1"] and f["2*"] < UNLOADED * f["3"]))
            for f in forces
        ],
    )


@claim(
    "B.fig13",
    "B.fig14",
    "B.fig14.F_case1",
    "B.fig14.F_case3",
    "B.fig14.F_case2",
    "B.fig14.F_case2star",
)
def fig13_14(ctx):
    arr = DB.arrangements()
    runs = {a: _disc("table5", arrangement=a) for a in arr}
    f13 = ctx.figure("B_fig13", P.arrangements_sketch(arr))
    f14 = ctx.figure("B_fig14", P.fig14(runs, P.paper_shaft_forces(paper_value), arr))
    F = {a: r.metrics["shaft_force_peak"] for a, r in runs.items()}
    gv = DB.gravity_asymmetry(DB.case("table5"))
    ang = {a: v[1] for a, v in arr.items()}
    obs = {a: gv["weight"] * np.sin(ang[a]) for a in ("2", "2*")}
    deg = {a: float(np.degrees(x)) for a, x in ang.items()}
    mass = DB.case("table5")["m_total"]

    def text(key, **more):
        return fill("paper_B_disc", key, **more)

    one = text("B.fig14.one")
    FB2 = 2 * runs["3"].metrics["F_B_steady"]
    w1 = 2 * gv["weight"] * np.sin(ang["1"])
    p1 = paper_value("B.fig14.F_case1")
    one1 = (
        one
        + " "
        + text(
            "B.fig14.F_case1.observation",
            paper=p1,
            miss_pct=100 * abs((FB2 - w1) / p1 - 1),
            a1=deg["1"],
            less_weight=FB2 - w1,
            mass=mass,
        )
    )
    two = text(
        "B.fig14.two.detail",
        axial=gv["axial_gravity"],
        theta_mrad=1e3 * gv["theta_c"],
        M_gravity=gv["M_gravity"],
        M_spring=gv["M_spring"],
        ratio=gv["ratio"],
        gravity=gv["shaft_force"],
        paper_2=paper_value("B.fig14.F_case2"),
        paper_2s=paper_value("B.fig14.F_case2star"),
        mass=mass,
        w2=obs["2"],
        w2s=obs["2*"],
        a2=deg["2"],
        a2s=deg["2*"],
    )
    ok14 = F["2"] < UNLOADED * F["1"] and F["2*"] < UNLOADED * F["3"]
    # readings of Fig. 13 (no free parameter): one caliper at 17 deg or at 0 deg; two
    # calipers diametrically opposite or mirrored about the vertical (at a and pi - a)
    r2 = {a: runs[a] for a in ("2", "2*")}
    mirrored = {a: DB.shaft_force_layout(r2[a], (ang[a], np.pi - ang[a])) for a in r2}
    # the SI reading of k (lumped model), each arrangement
    F_si = {
        a: _disc("table5", arrangement=a, **_disc_si()).metrics["shaft_force_peak"] for a in arr
    }

    def readings(tid, a, other):
        """Model x contact stiffness in the text's arrangement, and the lumped model in
        the other arrangement (``other``: its value)."""
        return _disc_readings(F[a], tid, F_si[a], arrangement=TEXT_ARR) + [
            dict(
                name="lumped model, the other arrangement",
                value=other,
                choices=_disc_choice(LUMPED, arrangement=OTHER_ARR),
            )
        ]

    # one caliper: the shaft carries both pads' friction forces, at least 2 F_B = T_set/R_e
    FB_static = 2 * runs["3"].static["F_static"]

    # derived: the peak is 2 F_B set by the torque setting (the caliper has no overshoot)
    def one_claim(tid):
        paper = paper_value(tid)
        below = paper < FB_static * (1 - 1e-6)
        short = text(
            "B.fig14.one.note",
            floor=FB_static,
            below=text("B.fig14.one.below", paper=paper, F1=F["1"]) if below else ".",
        )
        return Result(
            F["1"] if tid.endswith("case1") else F["3"],
            "fail" if below else None,
            short,
            "derived",
            diagnosis="bounded",
            readings=readings(tid, "1", F["3"])
            if tid.endswith("case1")
            else readings(tid, "3", F["1"]),
            detail=(
                one1
                if tid.endswith("case1")
                else one
                + " "
                + text(
                    "B.fig14.F_case3.tension",
                    paper=paper,
                    share=paper / (2 * paper_value("B.table5.F_B.model3d")),
                    kd_case2=paper_value("B.fig12.Kd_case2"),
                )
            ),
        )

    def two_claim(a, tid):
        return Result(
            F[a],
            None,
            text("B.fig14.two.note", F=F[a], gravity=gv["shaft_force"], mirrored=mirrored[a]),
            "structural",
            diagnosis="bounded",
            readings=readings(tid, a, mirrored[a]),
            detail=two,
        )

    return {
        "B.fig13": Result(
            "arrangements drawn as read from the text",
            "pass",
            text("B.fig13.note", a1=deg["1"], a2=deg["2"], a2s=deg["2*"]),
            "input",
            f13,
        ),
        "B.fig14": Result(
            None,
            "pass" if ok14 else "fail",
            text("B.fig14.note", share_pct=100 * UNLOADED, audit=_audit(*runs.values())),
            "structural",
            f14,
            readings=_fig14_readings(F, F_si, arr),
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
