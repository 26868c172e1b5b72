"""Every paper-B dynamic claim of the report (as tests/test_car_claims.py is for paper A):
its status and basis as recorded, and the evidence behind it, recomputed here from the
data and the models so that a wrong number, reading or null model fails a test."""

import math

import pytest

from brakelab.numeric import drum_brake as DR
from brakelab.report import expected, judge
from brakelab.report.build import evaluate
from brakelab.report.targets import paper_value, targets

DYNAMIC = [
    t
    for t in targets()
    if t.startswith("B.")
    and (
        ".model3d" in t
        or t.startswith(
            ("B.fig7", "B.fig8", "B.fig9", "B.fig10", "B.fig11", "B.fig12", "B.fig14", "B.fig15")
        )
    )
]
#: the readings' choice values, indexed from data/targets.toml [judge.readings.values]
TWO_LEVER, MBS, LUMPED, REBUILT = judge.choice_values()["model"]
PRINTED_K, SI_K = judge.choice_values()["contact_stiffness"]
FIRST_CONTACT, RELEASE = judge.choice_values()["t_B_start"]
#: the SIME 45K's claims (the others are the TKT-300's)
DISC = ("B.table5.", "B.fig14", "B.fig12.Kd_case2", "B.fig12.Kd_case4")
#: B.fig12 compares the two brakes: its readings name a model per brake (drum, disc)
PAIRED = ("B.fig12",)


@pytest.fixture(scope="module")
def rows():
    return {r["id"]: r for r in evaluate(DYNAMIC + ["B.table1"])}


@pytest.mark.slow
def test_every_dynamic_claim_as_recorded(rows):
    rec = expected.read()
    for tid in DYNAMIC + ["B.table1"]:
        r = rows[tid]
        assert (r["status"], r["basis"]) == (rec[tid]["status"], rec[tid]["basis"]), tid
        assert r["diagnosis"] != "contract", (tid, r["note"])


@pytest.mark.slow
def test_table1_pressure_is_table4s_3d_torque(rows):
    # 1.555 kgf/cm^2 over the shoe's 256.56 cm^2 against T_B/(mu D_d) with 492.88 N m and
    # mu = 0.42: the pressure is printed to 4 digits (+-0.03 %)
    r = rows["B.table1"]
    assert r["status"] == "pass" and r["basis"] == "derived"
    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.report.claims.paper_B_closed_form import table1

    d = table1()["TKT-300"]
    n_eq4 = cf.drum_normal_force(
        paper_value("B.table4.T_B.model3d"), input_set("table4")["mu"], d["diameter"]
    )
    assert r["reproduced"][1] == pytest.approx(d["pad_pressure"] * d["contact_area"])
    assert r["reproduced"][1] == pytest.approx(n_eq4, rel=3e-4)
    # with Table 1's own torque setting it would not agree within the printed digits
    n_set = cf.drum_normal_force(d["braking_torque"], input_set("table4")["mu"], d["diameter"])
    assert abs(r["reproduced"][1] / n_set - 1) > 3e-3


@pytest.mark.slow
def test_braking_times_are_derived_and_their_null_model_passes_too(rows):
    for tid, case in (("B.table4.t_B.model3d", "table4"), ("B.table5.t_B.model3d", None)):
        r = rows[tid]
        assert r["basis"] == "derived" and r["status"] == "pass", tid
        n = r["null"]
        assert n is not None and n["passes"] is True, tid  # why it is not a prediction
        # identity E2: the simulated stop within 3 % of Eq. (3) with the same torque
        assert abs(r["reproduced"] / n["value"] - 1) < 0.03, tid
        if case is not None:
            p = DR.case(case)
            # Eq. (3) with T_R = 0: J omega / T_B, T_B the simulated steady torque
            T = rows["B.table4.T_B.model3d"]["reproduced"]
            assert n["value"] == pytest.approx(p["J"] * p["omega"] / T, rel=1e-9)
    assert rows["B.fig7"]["basis"] == "derived"
    assert rows["B.fig7"]["same_evidence"] == "B.table4.t_B.model3d"


@pytest.mark.slow
def test_the_reading_matrix_and_its_one_criterion(rows):
    crit = judge.reading_criterion()
    for tid in (
        "B.table3.t_B.model3d",
        "B.table4.t_B.model3d",
        "B.fig8.Kd_magnet_lever",
        "B.fig9.Kd_at_1.25mm",
        "B.fig10.Kd_runout",
        "B.fig11.Kd_oval",
        "B.fig12.Kd_case1",
        "B.fig12.Kd_case3",
    ):
        r = rows[tid]
        assert r["criterion"] == crit, tid
        prim = [x for x in r["readings"] if x["primary"]]
        assert len(prim) == 1 and judge.is_primary(prim[0]["choices"]), tid
        assert prim[0]["value"] == r["reproduced"], tid
        assert prim[0]["choices"]["model"] == TWO_LEVER, tid
    # the SI reading of k is shown where it moves the value most: Fig. 9 at 1.25 mm
    r = rows["B.fig9.Kd_at_1.25mm"]
    v = {
        x["choices"]["contact_stiffness"]: x["value"]
        for x in r["readings"]
        if x["choices"]["model"] == TWO_LEVER
    }
    assert set(v) == set(judge.choice_values()["contact_stiffness"])
    si = DR.simulate(DR.case("fig9", gap=1.25e-3, **DR.alternative()), t_end=0.35)
    assert v[SI_K] == pytest.approx(si.metrics["Kd_max"], rel=1e-9)
    assert v[SI_K] != pytest.approx(v[PRINTED_K])


@pytest.mark.slow
def test_every_dynamic_claims_matrix_has_model_x_contact_stiffness(rows):
    """Every paper-B dynamic claim (Figs. 7-12, 14, 15, Tables 3-5 3-D) lists all four
    model x k cells of its brake (Fig. 12: drum model x disc model x k), each naming its
    choices, the TKT-300's with the plausibility of its set; the primary by the one
    criterion whatever the values; where an SI evidence holds the claim, its multibody SI
    cell is that value."""
    from brakelab.reproduction import contact_si_evidence as SE

    ks = (PRINTED_K, SI_K)
    drum, disc = SE.drum_evidence()["claims"], SE.disc_evidence()["claims"]
    checked = []
    for tid in DYNAMIC:
        r = rows[tid]
        if tid in PAIRED:
            cells = {
                (tuple(x["choices"]["model"]), x["choices"]["contact_stiffness"])
                for x in r["readings"]
            }
            assert cells == {
                ((d, c), k) for d in (TWO_LEVER, MBS) for c in (LUMPED, REBUILT) for k in ks
            }, tid
            prim = [x for x in r["readings"] if x["primary"]]
            assert [(x["choices"]["model"], x["choices"]["contact_stiffness"]) for x in prim] == [
                ([TWO_LEVER, LUMPED], PRINTED_K)
            ], tid
            assert prim[0]["value"] == r["reproduced"] and r["criterion"], tid
            checked.append(tid)
            continue
        models = (LUMPED, REBUILT) if tid.startswith(DISC) else (TWO_LEVER, MBS)
        assert r["readings"] and all("choices" in x for x in r["readings"]), tid
        assert r["criterion"] == judge.reading_criterion(), tid
        cells = {(x["choices"]["model"], x["choices"]["contact_stiffness"]) for x in r["readings"]}
        assert cells >= {(m, k) for m in models for k in ks}, tid
        prim = [x for x in r["readings"] if x["primary"]]
        assert len(prim) == 1 and prim[0]["choices"]["model"] == models[0], tid
        assert prim[0]["choices"]["contact_stiffness"] == PRINTED_K, tid
        assert prim[0]["value"] == r["reproduced"], tid
        if models[0] == TWO_LEVER:  # one drum set per reading of k, judged alike
            assert all(
                x["plausible"] is (x["choices"]["contact_stiffness"] == PRINTED_K)
                for x in r["readings"]
            ), tid
        ev = disc if models[0] == LUMPED else drum
        if tid in ev:
            mbs_si = [
                x
                for x in r["readings"]
                if x["choices"]["model"] == models[1] and x["choices"]["contact_stiffness"] == SI_K
            ]
            assert [x["value"] for x in mbs_si] == [ev[tid]], tid
        checked.append(tid)
    assert len(checked) == len(DYNAMIC) >= 30
    # the drum's SI set fails the plausibility criterion (its static penetration), the
    # printed one passes: the column the matrix shows
    r = rows["B.fig9.Kd_at_1.25mm"]
    pl = {x["choices"]["contact_stiffness"]: x["plausible"] for x in r["readings"]}
    assert pl == {PRINTED_K: True, SI_K: False}
    assert "static penetration 1.08 mm" in r["detail"]


def _cell(r, model, k=PRINTED_K, **more):
    """The one reading of row ``r`` with these choices."""
    out = [
        x
        for x in r["readings"]
        if x["choices"]["model"] == model
        and x["choices"]["contact_stiffness"] == k
        and all(x["choices"][a] == b for a, b in more.items())
    ]
    assert len(out) == 1, (r["id"], model, k, more)
    return out[0]


@pytest.mark.slow
def test_table3_4_torques_and_normal_force_read_the_evidences(rows):
    """T_B of Tables 3, 4 and Table 3's F_N under each model x k: the two-lever SI cell
    is the model run with [alternatives.contact_si], the multibody cells are the evidences'
    runs, and every F_N cell is that cell's T_B over mu D_d (Eq. 4)."""
    from brakelab.reproduction import contact_si_evidence as SE
    from brakelab.reproduction import drum_mbs_evidence as ME

    mbs, mbs_si = ME.evidence()["claims"], SE.drum_evidence()["claims"]
    for case, tid in (("table3", "B.table3.T_B.model3d"), ("table4", "B.table4.T_B.model3d")):
        r = rows[tid]
        si = DR.simulate(DR.case(case, **DR.alternative()))
        assert _cell(r, TWO_LEVER, SI_K)["value"] == pytest.approx(
            si.metrics["T_B_steady"], rel=1e-9
        ), tid
        assert _cell(r, MBS)["value"] == mbs[tid] and _cell(r, MBS, SI_K)["value"] == mbs_si[tid]
        # the cells differ (four runs, not one value copied), all within the 10 % tolerance
        # of an input-set torque (the spring preload comes from the torque setting)
        assert len({x["value"] for x in r["readings"]}) == 4, tid
        assert all(abs(x["rel_error"]) < 0.1 for x in r["readings"]), tid
    p = DR.case("table3")
    t, f = rows["B.table3.T_B.model3d"], rows["B.table3.F_N.model3d"]
    for m in (TWO_LEVER, MBS):
        for k in (PRINTED_K, SI_K):
            assert _cell(f, m, k)["value"] == pytest.approx(
                _cell(t, m, k)["value"] / (p["mu"] * 2 * p["R_d"]), rel=1e-9
            ), (m, k)


@pytest.mark.slow
def test_fig7_reads_table4s_braking_times(rows):
    """Fig. 7's cells are Table 4's t_B (the same evidence) with their T_B, judged by the
    claim's own criterion: t_B within 10 % of the paper's Table 4 t_B."""
    f7, t4 = rows["B.fig7"], rows["B.table4.t_B.model3d"]
    paper = paper_value("B.table4.t_B.model3d")
    for m in (TWO_LEVER, MBS):
        for k in (PRINTED_K, SI_K):
            x = _cell(f7, m, k)
            tb = _cell(t4, m, k, t_B_start=FIRST_CONTACT)["value"]
            assert x["value"].startswith(f"t_B = {tb:.3f} s, T_B = "), (m, k)
            assert x["rel_error"] == pytest.approx(tb / paper - 1, rel=1e-12)
            assert x["passes"] is (abs(tb / paper - 1) < 0.1)


def test_fig9_property_can_fail():
    """Fig. 9's scored property on scans built to pass and to fail: a rise steeper above
    0.6 mm passes, a linear rise is not rapid, a dip is not monotonic."""
    from brakelab.report.claims import paper_B_drum as PD

    gaps = (0.3, *PD.PAPER_GAPS)
    steep = PD.fig9_property({g: 1 + (g if g <= 0.6 else 0.6 + 3 * (g - 0.6)) for g in gaps})
    line = PD.fig9_property({g: 1 + 2 * g for g in gaps})
    dip = PD.fig9_property(dict(zip(gaps, (1.1, 1.5, 1.4, 2.0, 3.0), strict=True)))
    assert steep["rises"] and steep["rapid"]
    assert steep["above"] == pytest.approx(3.0) and steep["below"] == pytest.approx(1.0)
    assert line["rises"] and not line["rapid"]  # equal slopes are not 'rapid'
    assert not dip["rises"]
    assert steep["text"] == "slope above 0.6 mm 3.00/mm, below 1.00/mm"


@pytest.mark.slow
def test_fig9_monotonic_reads_the_gap_scan_under_each_model_and_k(rows):
    """B.fig9.monotonic under each model x k: the multibody scans are the evidences',
    each reading passes by the property of its own scan; the ablation's last step is the
    multibody model itself, so its K_d are reused, and a scan point is that model's run."""
    from brakelab.numeric import drum_brake_mbs as M
    from brakelab.report.claims import paper_B_drum as PD
    from brakelab.reproduction import contact_si_evidence as SE
    from brakelab.reproduction import drum_mbs_evidence as ME

    assert ME._ablation_is_this_model()
    ev, ev_si = ME.evidence(), SE.drum_evidence()
    assert set(ev["fig9_scan"]) == set(ME.FIG9_SCAN_GAPS) == set(ev_si["fig9_scan"])
    for g, v in ev["ablation"][-1]["Kd"].items():
        if g in ev["fig9_scan"]:
            assert ev["fig9_scan"][g] == v
    run = M.simulate(M.case("fig9", gap=1.0e-3, **SE.drum_values()), t_end=0.35)
    assert ev_si["fig9_scan"][1.0e-3] == pytest.approx(run.metrics["Kd_max"], rel=1e-9)
    r = rows["B.fig9.monotonic"]
    f9 = rows["B.fig9"]
    for m, k, scan in ((MBS, PRINTED_K, ev["fig9_scan"]), (MBS, SI_K, ev_si["fig9_scan"])):
        p = PD.fig9_property(PD._mm(scan))
        x = _cell(r, m, k)
        assert x["value"] == p["text"] and x["passes"] is (p["rises"] and p["rapid"]), (m, k)
        assert _cell(f9, m, k)["passes"] is p["rises"], (m, k)
        # Fig. 9's cell: K_d by gap, the multibody model's at the property's gaps
        assert _cell(f9, m, k)["value"] == {
            f"{1e3 * g:g} mm": round(v, 3) for g, v in scan.items()
        }, (m, k)
    prim = _cell(r, TWO_LEVER)
    assert prim["primary"] and prim["value"] == r["reproduced"]
    # a fail's diagnosis follows the other readings: `model` only if one of them has the
    # rapid rise (the primary lacks what that one has), else `bounded` (no reading has it)
    if r["status"] == "fail":
        others = [x["passes"] for x in r["readings"] if not x["primary"]]
        assert r["diagnosis"] == ("model" if any(others) else "bounded")
    assert (r["status"] == "pass") is prim["passes"]
    # the note says what the multibody scans give (it once said they did not exist)
    assert "run at 1.25 mm only" not in r["note"]


@pytest.mark.slow
def test_fig15_reads_the_si_contact_stiffness_too(rows):
    """Fig. 15's increase: the SI cells are the two-lever model under [alternatives.
    contact_si] (both actuators) and the multibody piston law's SI evidence; the primary
    stays the two-lever model, printed k, t_B from the first contact, STEP law."""
    from brakelab.report.claims import paper_B_fig15 as PF
    from brakelab.reproduction import contact_si_evidence as SE

    r = rows["B.fig15.braking_time_increase"]
    alt = DR.alternative()
    a, b = (DR.simulate(DR.case("fig15", actuator=x, **alt)) for x in ("magnet", "thruster"))
    inc = 100 * (b.metrics["braking_time"] / a.metrics["braking_time"] - 1)
    step, _, mbs_law = judge.choice_values()["thruster_law"]
    x = _cell(r, TWO_LEVER, SI_K, t_B_start=FIRST_CONTACT, thruster_law=step)
    assert x["value"] == pytest.approx(inc, rel=1e-9) and x["plausible"] is False
    f = SE.drum_evidence()["fig15_piston"]
    for start, key in ((RELEASE, "increase_release"), (FIRST_CONTACT, "increase_contact")):
        x = _cell(r, MBS, SI_K, t_B_start=start, thruster_law=mbs_law)
        assert x["value"] == f[key], start
    prim = [x for x in r["readings"] if x["primary"]]
    assert prim == [_cell(r, TWO_LEVER, PRINTED_K, t_B_start=FIRST_CONTACT, thruster_law=step)]
    assert len(r["readings"]) == 10  # five readings of each k
    assert PF.fig15_numbers(a, b)["increase"] == pytest.approx(inc, rel=1e-12)


@pytest.mark.slow
def test_the_si_readings_are_the_models_under_the_si_table():
    """The SI cells are the models run with data/tkt300.toml [alternatives.contact_si]:
    the evidence's Fig. 12 case 1 is the multibody model's K_d of the braking torque
    with those values, and the disc's takes that table's k only."""
    from brakelab.numeric import disc_brake_mbs as MD
    from brakelab.numeric import drum_brake_mbs as M
    from brakelab.reproduction import contact_si_evidence as SE

    v = SE.drum_values()
    assert set(v) == {"k", "m_L", "h_M"} and v["k"] == DR.alternative()["k"]
    r = M.simulate(M.case("fig12_case1", **v), t_end=0.35)
    assert SE.drum_evidence()["claims"]["B.fig12.Kd_case1"] == pytest.approx(
        r.metrics["Kd_torque"], rel=1e-9
    )
    assert SE.disc_values() == {"k": v["k"]}
    d = MD.simulate(MD.case("fig12_case4", k=v["k"]))
    assert SE.disc_evidence()["claims"]["B.fig12.Kd_case4"] == pytest.approx(
        d.metrics["Kd_torque"], rel=1e-9
    )


@pytest.mark.slow
def test_energy_audits_say_what_they_check(rows):
    """No K_d claim quotes an energy residual as validation: the planar residual names
    the rotor alone, the multibody one the integrator, the audit written apart says it
    compares nothing with the paper (and is below the audit's pass level, 1e-8)."""
    from brakelab.reproduction import drum_energy_audit as EA

    for tid in ("B.fig10", "B.fig11", "B.fig12"):
        assert "-only energy balance" in rows[tid]["note"], tid
        assert "not the forces on the levers or pads" in rows[tid]["note"], tid
    assert "checks the integrator only" in rows["B.fig9.Kd_at_1.25mm"]["detail"]
    assert "checks the integrator only" in rows["B.fig12.Kd_case2"]["detail"]
    a = EA.audits()
    assert {x["model"] for x in a} == {TWO_LEVER, MBS}
    assert all(x["residual"] < 1e-8 for x in a), a
    for tid in ("B.table4.t_B.model3d", "B.table3.t_B.model3d"):
        assert "validates no K_d or t_B" in rows[tid]["detail"], tid


@pytest.mark.slow
def test_k_claims_are_a_finding_not_a_missing_datum(rows):
    for tid in ("B.fig9.Kd_at_1.25mm", "B.fig12.Kd_case1", "B.fig12.Kd_case3"):
        r = rows[tid]
        assert r["status"] == "fail" and r["diagnosis"] == "bounded", tid
    assert "three different k" in rows["B.fig9.Kd_at_1.25mm"]["detail"]


@pytest.mark.slow
def test_directions_name_a_null_model_that_fails(rows):
    for tid in ("B.fig9", "B.fig9.monotonic", "B.fig10", "B.fig11", "B.fig12"):
        r = rows[tid]
        if r["basis"] == "predicted" and r["status"] == "pass":
            assert r["null"]["passes"] is False, tid
    # Fig. 10's null: the round drum's K_d, which the run-out raises
    assert rows["B.fig10"]["null"]["value"] < float(rows["B.fig10"]["reproduced"].split()[-1])


@pytest.mark.slow
def test_table3_misses_where_t_B_starts(rows):
    r = rows["B.table3.t_B.model3d"]
    assert r["status"] == "fail" and r["diagnosis"] == "underdetermined"
    starts = {x["choices"]["t_B_start"] for x in r["readings"]}
    assert starts == {FIRST_CONTACT, RELEASE}
    assert "where its t_B starts" in r["note"]


@pytest.mark.slow
def test_fig14_one_caliper_below_its_bound_fails_by_a_stated_rule(rows):
    r = rows["B.fig14.F_case1"]
    # 2 F_B = T_set / R_e: the floor of one caliper's shaft force at any angle
    assert r["status"] == "fail" and r["rule"] == judge.rules()["overrides"]["below_bound"]
    assert paper_value("B.fig14.F_case1") < r["reproduced"]
    assert abs(r["rel_error"]) < targets()["B.fig14.F_case1"].tolerance  # inside it
    assert rows["B.fig14.F_case2"]["reproduced"] < 1.0  # a pure couple: ~0 N
    assert "fig14_case3_vs_fig12_case2" in rows["B.fig14.F_case3"]["detail"]


@pytest.mark.slow
def test_fig15_lower_dynamics_holds_by_construction(rows):
    r = rows["B.fig15.lower_dynamics"]
    assert r["basis"] == "structural" and r["status"] == "pass"
    share = float(r["note"].split("reached ")[1].split(" of")[0])
    assert 0 < share < 1 and math.isfinite(share)


def test_table5_numbers_are_data_and_its_prose_a_template():
    """The numbers function without a simulation: a run with known metrics gives Eq. (3)'s
    time J omega / T_B (T_R = 0), the delay, R_e = (R_o + R_i)/2; the template fills."""
    from types import SimpleNamespace

    from brakelab.report import prose
    from brakelab.report.claims import paper_B_disc as PB

    r = SimpleNamespace(
        metrics={
            "braking_time": 1.7,
            "t_stop": 1.75,
            "T_B_steady": 490.0,
            "F_N_steady": 4300.0,
            "F_B_steady": 1806.0,
        },
        params={"J": 10.0, "omega": 70.0, "T_R": 0.0, "T_set": 490.33, "R_o": 0.155, "R_i": 0.115},
    )
    mbs = {
        "claims": {
            "B.table5.t_B.model3d": 1.8,
            "B.table5.F_N.model3d": 4400.0,
            "B.table5.F_B.model3d": 1848.0,
        },
        "t_contact": 0.1,
    }
    n = PB.table5_numbers(r, mbs)
    assert n["t_B_eq3"] == pytest.approx(10.0 * 70.0 / 490.0)
    assert n["delay_pct"] == pytest.approx(100 * (1.7 / (700 / 490) - 1))
    assert n["R_e"] == pytest.approx(0.135)
    assert n["t_B_mbs"] == 1.8 and n["T_set"] == 490.33
    note = prose.fill("paper_B_disc", "B.table5.F_N.model3d.note", T_set=n["T_set"], R_e=n["R_e"])
    assert "490.33 N m" in note and "R_e = 0.135 m" in note


def test_table4_numbers_are_data_and_its_prose_a_template():
    """Figs. 7-8 and Table 4's numbers without a simulation: a run with known metrics
    gives Eq. (3)'s time J omega / T_B (T_R = 0), the delay and the 3 % rule; every
    template of the group fills from them (a missing or unused field is refused)."""
    from types import SimpleNamespace

    from brakelab.report import prose
    from brakelab.report.claims import paper_B_drum as PD
    from brakelab.reproduction import drum_mbs_identify as MI

    r = SimpleNamespace(
        metrics={
            "braking_time": 1.72,
            "T_B_steady": 480.0,
            "t_contact": 0.017,
            "Kd": {"lever1": 2.5, "lever2": 1.1},
        },
        params={"J": 11.0, "omega": 73.0, "T_R": 0.0, "m_L": 2.0, "h_M": 0.24, "T_set": 490.33},
    )
    si = {"Kd": {"lever1": 1.7, "lever2": 1.03}}
    mbs = {"identification": {"values": {MI.CLAIMS[1][0]: 0.19}}}
    n = PD.table4_numbers(r, si, mbs)
    assert n["t_B_eq3"] == pytest.approx(11.0 * 73.0 / 480.0)
    assert n["delay_pct"] == pytest.approx(100 * (1.72 / (803 / 480) - 1))
    assert n["rule"] is (abs(1.72 / (803 / 480) - 1) < 0.03)
    assert n["overshoot_1"] == pytest.approx(1.5) and n["Kd_2_si"] == 1.03
    assert n["paper_overshoot_1"] == pytest.approx(paper_value("B.fig8.Kd_magnet_lever") - 1)
    note = prose.fill("paper_B_drum", "B.table4.T_B.model3d.note", T_set=n["T_set"])
    assert "(490.33 N m, an input)" in note
    note = prose.fill(
        "paper_B_drum",
        "B.fig8.Kd_magnet_lever.note",
        m_L=n["m_L"],
        h_M=n["h_M"],
        overshoot_1=n["overshoot_1"],
        paper_overshoot_1=n["paper_overshoot_1"],
    )
    assert "m_L = 2 kg, h_M = 0.24 m" in note and "overshoot is 1.50" in note
    with pytest.raises(ValueError, match="fields missing"):
        prose.fill("paper_B_drum", "B.fig8.note")


@pytest.mark.slow
def test_directions_judge_each_reading_by_the_claims_own_criterion(rows):
    """A direction's readings (Figs. 8, 10-12, 14, 15) pass by the claim's criterion on
    that reading's own values, the primary's verdict is the claim's status, and the
    multibody cells are the evidences' values (the same as the K_d claims' cells)."""
    import re

    from brakelab.reproduction import drum_mbs_evidence as ME

    def nums(text):
        return [float(x) for x in re.findall(r"\d+(?:\.\d+)?", text.split("K_d")[-1])]

    rule = {
        "B.fig8": lambda a, b: a > b,
        "B.fig10": lambda a, b: b > a,
        "B.fig11": lambda a, b: b > a,
        "B.fig15": lambda mag, thr: thr > mag,
    }
    for tid, holds in rule.items():
        for x in rows[tid]["readings"]:
            assert x["passes"] is holds(*nums(x["value"])[-2:]), (tid, x["value"])
    for x in rows["B.fig15.lower_dynamics"]["readings"]:
        thr, mag = nums(x["value"])[-2:]  # written thruster first, as the claim
        assert x["passes"] is (thr < mag), x["value"]
    for x in rows["B.fig12"]["readings"]:
        c1, c2, c3, c4 = x["value"]  # rounded to 3 decimals; the disc's are ~1.000
        assert x["passes"] is (c2 < c1 and c4 < c3), x["value"]
    pair = {
        tuple(x["choices"]["model"]) + (x["choices"]["contact_stiffness"],): x["value"]
        for x in rows["B.fig12"]["readings"]
    }
    kd = {
        tid: _cell(rows[tid], m, k)["value"]
        for tid, m in (("B.fig12.Kd_case1", MBS), ("B.fig12.Kd_case4", REBUILT))
        for k in (SI_K,)
    }
    assert pair[MBS, REBUILT, SI_K][0] == round(kd["B.fig12.Kd_case1"], 3)
    assert pair[MBS, REBUILT, SI_K][3] == round(kd["B.fig12.Kd_case4"], 3)
    for x in rows["B.fig14"]["readings"]:
        f = x["value"]
        assert x["passes"] is (f["2"] < 0.1 * f["1"] and f["2*"] < 0.1 * f["3"]), f
    for tid in (*rule, "B.fig12", "B.fig14", "B.fig15.lower_dynamics"):
        prim = [x for x in rows[tid]["readings"] if x["primary"]]
        assert prim[0]["passes"] is (rows[tid]["status"] == "pass"), tid
    ev = ME.evidence()["claims"]
    x = _cell(rows["B.fig10"], MBS)
    assert x["value"] == f"K_d {ev['B.fig12.Kd_case3']:.3f} -> {ev['B.fig10.Kd_runout']:.3f}"
    assert x["value"].endswith(f"{_cell(rows['B.fig10.Kd_runout'], MBS)['value']:.3f}")
