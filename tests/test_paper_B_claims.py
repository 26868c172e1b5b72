"""Every paper-B dynamic claim of the report (as tests/test_car_claims.py is for paper A):
its status and basis as recorded, and the evidence behind it, recomputed here from the
data and the models so that a wrong number, reading or null model fails a test."""

import math

import pytest

from brakelab.numeric import drum_brake as DR
from brakelab.report import expected, judge
from brakelab.report.build import evaluate
from brakelab.report.targets import paper_value, targets

DYNAMIC = [t for t in targets() if t.startswith("B.") and (
    ".model3d" in t or t.startswith(("B.fig7", "B.fig8", "B.fig9", "B.fig10", "B.fig11",
                                     "B.fig12", "B.fig14", "B.fig15")))]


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
    n_eq4 = cf.drum_normal_force(paper_value("B.table4.T_B.model3d"), input_set("table4")["mu"],
                                 d["diameter"])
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
        assert n is not None and n["passes"] is True, tid   # why it is not a prediction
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
    for tid in ("B.table3.t_B.model3d", "B.table4.t_B.model3d", "B.fig8.Kd_magnet_lever",
                "B.fig9.Kd_at_1.25mm", "B.fig10.Kd_runout", "B.fig11.Kd_oval",
                "B.fig12.Kd_case1", "B.fig12.Kd_case3"):
        r = rows[tid]
        assert r["criterion"] == crit, tid
        prim = [x for x in r["readings"] if x["primary"]]
        assert len(prim) == 1 and judge.is_primary(prim[0]["choices"]), tid
        assert prim[0]["value"] == r["reproduced"], tid
        assert prim[0]["choices"]["model"] == "two-lever", tid
    # the SI reading of k is shown where it moves the value most: Fig. 9 at 1.25 mm
    r = rows["B.fig9.Kd_at_1.25mm"]
    v = {x["choices"]["contact_stiffness"]: x["value"] for x in r["readings"]
         if x["choices"]["model"] == "two-lever"}
    assert set(v) == set(judge.choice_values()["contact_stiffness"])
    si = DR.simulate(DR.case("fig9", gap=1.25e-3, **DR.alternative()), t_end=0.35)
    assert v["1.1e8 N/m^1.5 (SI)"] == pytest.approx(si.metrics["Kd_max"], rel=1e-9)
    assert v["1.1e8 N/m^1.5 (SI)"] != pytest.approx(v["1.1e5 N/mm^1.5 (printed, p in mm)"])


@pytest.mark.slow
def test_every_dynamic_claims_matrix_has_model_x_contact_stiffness(rows):
    """Each paper-B K_d, t_B, Table 5 and Fig. 14 claim lists all four model x k cells, the
    model with the paper's elements under the SI reading from its own evidence, the
    primary by the one criterion whatever the values."""
    from brakelab.reproduction import contact_si_evidence as SE

    ks = judge.choice_values()["contact_stiffness"]
    si_k = ks[1]
    drum, disc = SE.drum_evidence()["claims"], SE.disc_evidence()["claims"]
    for tid, ev, models in (
            *((t, drum, ("two-lever", "with the paper's elements")) for t in drum),
            *((t, disc, ("lumped", "rebuilt SIME 45K")) for t in disc)):
        r = rows[tid]
        cells = {(x["choices"]["model"], x["choices"]["contact_stiffness"])
                 for x in r["readings"]}
        assert cells >= {(m, k) for m in models for k in ks}, tid
        mbs_si = [x for x in r["readings"] if x["choices"]["model"] == models[1]
                  and x["choices"]["contact_stiffness"] == si_k]
        assert [x["value"] for x in mbs_si] == [ev[tid]], tid
        assert not mbs_si[0]["primary"], tid
        prim = [x for x in r["readings"] if x["primary"]]
        assert len(prim) == 1 and prim[0]["choices"]["model"] == models[0], tid
        assert prim[0]["choices"]["contact_stiffness"] == ks[0], tid
    # the drum's SI set fails the plausibility criterion (its static penetration), the
    # printed one passes: the column the matrix shows
    r = rows["B.fig9.Kd_at_1.25mm"]
    pl = {x["choices"]["contact_stiffness"]: x["plausible"] for x in r["readings"]}
    assert pl == {ks[0]: True, si_k: False}
    assert "static penetration 1.08 mm" in r["detail"]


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
        r.metrics["Kd_torque"], rel=1e-9)
    assert SE.disc_values() == {"k": v["k"]}
    d = MD.simulate(MD.case("fig12_case4", k=v["k"]))
    assert SE.disc_evidence()["claims"]["B.fig12.Kd_case4"] == pytest.approx(
        d.metrics["Kd_torque"], rel=1e-9)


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
    assert {x["model"] for x in a} == {"two-lever", "with the paper's elements"}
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
    assert starts == {"first contact", "release"}
    assert "where its t_B starts" in r["note"]


@pytest.mark.slow
def test_fig14_one_caliper_below_its_bound_fails_by_a_stated_rule(rows):
    r = rows["B.fig14.F_case1"]
    # 2 F_B = T_set / R_e: the floor of one caliper's shaft force at any angle
    assert r["status"] == "fail" and r["rule"] == judge.rules()["overrides"]["below_bound"]
    assert paper_value("B.fig14.F_case1") < r["reproduced"]
    assert abs(r["rel_error"]) < targets()["B.fig14.F_case1"].tolerance   # inside it
    assert rows["B.fig14.F_case2"]["reproduced"] < 1.0     # a pure couple: ~0 N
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
        metrics={"braking_time": 1.7, "t_stop": 1.75, "T_B_steady": 490.0,
                 "F_N_steady": 4300.0, "F_B_steady": 1806.0},
        params={"J": 10.0, "omega": 70.0, "T_R": 0.0, "T_set": 490.33, "R_o": 0.155,
                "R_i": 0.115})
    mbs = {"claims": {"B.table5.t_B.model3d": 1.8, "B.table5.F_N.model3d": 4400.0,
                      "B.table5.F_B.model3d": 1848.0}, "t_contact": 0.1}
    n = PB.table5_numbers(r, mbs)
    assert n["t_B_eq3"] == pytest.approx(10.0 * 70.0 / 490.0)
    assert n["delay_pct"] == pytest.approx(100 * (1.7 / (700 / 490) - 1))
    assert n["R_e"] == pytest.approx(0.135)
    assert n["t_B_mbs"] == 1.8 and n["T_set"] == 490.33
    note = prose.fill("paper_B_disc", "B.table5.F_N.model3d.note", T_set=n["T_set"],
                      R_e=n["R_e"])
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
        metrics={"braking_time": 1.72, "T_B_steady": 480.0, "t_contact": 0.017,
                 "Kd": {"lever1": 2.5, "lever2": 1.1}},
        params={"J": 11.0, "omega": 73.0, "T_R": 0.0, "m_L": 2.0, "h_M": 0.24,
                "T_set": 490.33})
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
    note = prose.fill("paper_B_drum", "B.fig8.Kd_magnet_lever.note", m_L=n["m_L"],
                      h_M=n["h_M"], overshoot_1=n["overshoot_1"],
                      paper_overshoot_1=n["paper_overshoot_1"])
    assert "m_L = 2 kg, h_M = 0.24 m" in note and "overshoot is 1.50" in note
    with pytest.raises(ValueError, match="fields missing"):
        prose.fill("paper_B_drum", "B.fig8.note")
