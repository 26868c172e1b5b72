"""The TKT-300 planar model: derivation, energy audit, convergence, closed form, errors."""

import numpy as np
import pytest
import sympy as sp

from brakelab.errors import NoStopError, ParameterError
from brakelab.numeric import drum_brake as D
from brakelab.numeric.closed_form import braking_time
from brakelab.reproduction import drum_identify as DI
from brakelab.reproduction import drum_surface as DS
from brakelab.symbolic import drum_brake as S


@pytest.fixture(scope="module")
def run_t4():
    return D.simulate(D.case("table4"))


@pytest.fixture(scope="module")
def run_t3():
    return D.simulate(D.case("table3"))


def test_derivation_static_forces_without_friction_offset():
    n1, n2 = S.static_normal_forces(0)
    # d_f = 0: both shoes get F_s0 H / h_s (lever moment balance)
    assert sp.simplify(n1.subs(S.d_f, 0) - S.F_s0 * S.H / S.h_s) == 0
    assert sp.simplify(n2.subs(S.d_f, 0) - S.F_s0 * S.H / S.h_s) == 0


def test_static_state_is_the_dynamics_equilibrium():
    """The preload is set for the levers the dynamics has: gravity on. At the static
    angle, with the static normal forces and the balancing force gone, both levers'
    accelerations vanish with g = 9.81 m/s**2 (the levers' weight moments included); the
    static state without gravity (as before) leaves lever 1 an acceleration of the size
    of its weight moment m_1 g h_1c theta_c / I_1, which this would catch."""
    p = D.case("table4")
    st = D.static_state(p)
    G = D._generated()
    vals = D._sym_values(p, st["F_s0"])
    th = st["theta_c"]
    acc = np.asarray(
        G["acc"](0.0, th, th, p["omega"], 0.0, 0.0, *st["N_static"], 0.0, *vals), float
    ).ravel()
    lev = D.lever_properties(p)
    weight = lev["m_1"] * p["g"] * lev["h_1c"] * np.sin(th) / lev["I_1"]  # [rad/s**2]
    assert weight > 1e-3
    # 1e-6 of the weight moment: the fixed point on the contact angle converges to
    # rounding (4 iterations); reg(v) = 1 - 4e-9 at omega R_d = 11 m/s, v_eps = 1 mm/s
    assert abs(acc[1]) < 1e-6 * weight and abs(acc[2]) < 1e-6 * weight, acc


def test_normal_forces_do_their_work_on_the_drum_too():
    # the power of the normal forces through the generalized forces equals -N dp/dt of
    # each contact; p depends on phi through run-out and ovality, so without its share in
    # the drum's equation (-N dp/dphi) the balance would leave -N (dp/dphi) omega over
    m = S.derive()
    only_n = {S.mu: 0, S.F_b: 0, S.T_R: 0}
    power = sum(Q.subs(only_n) * u for Q, u in zip(m.generalized_forces, S.U, strict=True))
    power += sum(N * r for N, r in zip((S.N_1, S.N_2), m.penetration_rate, strict=True))
    assert sp.simplify(sp.expand(power)) == 0
    # and the drum's term is there: zero on a round, centred drum only
    dphi = m.generalized_forces[0].subs(only_n)
    assert dphi != 0 and sp.simplify(dphi.subs({S.e_r: 0, S.o_v: 0})) == 0


def test_generated_vs_evalf():
    m = S.derive()
    G = D._generated()
    p = D.case("fig10")
    vals = D._sym_values(p, 1800.0)
    y = [0.3, 3e-3, 2e-3, 50.0, 0.01, -0.02]
    num = np.asarray(G["acc"](*y, 3000.0, 2500.0, 100.0, *vals), float).ravel()
    sub = dict(
        zip(
            list(S.Q) + list(S.U) + [S.N_1, S.N_2, S.F_b] + list(S.PARAMS),
            y + [3000.0, 2500.0, 100.0] + vals,
            strict=False,
        )
    )
    ref = [float(a.evalf(subs=sub)) for a in m.acc]
    np.testing.assert_allclose(num, ref, rtol=1e-10)  # two paths, round-off only


def test_energy_audit_and_closed_form_long_braking(run_t4):
    m = run_t4.metrics
    assert abs(m["energy_residual"]) < 1e-3  # the charter's 1 %, with margin
    p = run_t4.params
    tb_cf = braking_time(p["J"], p["omega"], m["T_B_steady"], 0.0)
    # long braking against the 0.1 s rise: Eq. (3) with the simulated torque within the
    # issue's 3 % (t_B from first contact; the delay is the rest of the force rise,
    # ~0.035 s of 1.67 s)
    assert m["braking_time"] == pytest.approx(tb_cf, rel=0.03)
    assert m["braking_time"] > tb_cf  # the force rise after contact only loses impulse
    assert m["T_B_steady"] == pytest.approx(490.33, rel=0.01)  # the torque setting (input)


def test_short_braking_is_longer_than_eq3(run_t3):
    m = run_t3.metrics
    tb_cf = braking_time(1.245, 73.3, m["T_B_steady"], 213.2, "lifting")
    assert m["braking_time"] > tb_cf  # the gap and the force rise delay it
    assert m["braking_time"] - tb_cf < 0.1  # at most the force rise (t_B from contact)
    assert m["t_stop"] == pytest.approx(m["braking_time"] + m["t_contact"], abs=1e-12)
    assert abs(m["energy_residual"]) < 1e-3


def test_magnet_lever_more_dynamic(run_t4):
    kd = run_t4.metrics["Kd"]
    assert kd["lever1"] > kd["lever2"] >= 0.99


@pytest.mark.slow
def test_convergence_tenfold_tolerances():
    c = D.convergence(D.case("fig12_case3"))
    assert c["max_rel_change"] < 0.01  # the charter's 1 %


def test_friction_regularisation_does_not_matter():
    a = D.simulate(D.case("fig12_case3")).metrics
    b = D.simulate(D.case("fig12_case3", v_eps=1e-4)).metrics
    for k in ("braking_time", "T_B_steady", "Kd_max"):
        assert b[k] == pytest.approx(a[k], rel=0.01), k


def test_kd_rises_with_gap():
    kd = [
        D.simulate(D.case("fig9", gap=g), t_end=0.35).metrics["Kd_max"]
        for g in (0.6e-3, 1.0e-3, 1.3e-3)
    ]
    assert kd[0] < kd[1] < kd[2]


def test_no_pulling_contact(run_t4):
    assert np.all(run_t4.N >= 0)


def test_bad_parameters_one_line():
    with pytest.raises(ParameterError) as e:
        D.simulate(D.case("table4", gap=0.75))  # 0.75 m: a gap given in mm by mistake
    assert "gap" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(NoStopError):
        D.simulate(D.case("fig9", T_R=-400.0))
    with pytest.raises(ParameterError) as e:
        D.simulate(D.case("table4", lift_sense=0.5))
    assert "lift_sense" in str(e.value) and "\n" not in str(e.value)


def test_cli_json_and_csv(tmp_path, capsys):
    import json

    from brakelab.cli import main

    csv = tmp_path / "d.csv"
    assert (
        main(
            [
                "simulate",
                "drum-brake",
                "--set",
                "J=1.245",
                "--set",
                "T_R=213.2",
                "--set",
                "gap=0.3mm",
                "--csv",
                str(csv),
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert set(out["metrics"]) >= {
        "braking_time",
        "T_B_steady",
        "Kd",
        "Kd_max",
        "shaft_force_peak",
        "energy_residual",
    }
    assert csv.read_text().splitlines()[0].startswith("t,phi,omega,T_B,N_1,F_1,N_2,F_2")
    assert main(["simulate", "drum-brake", "--set", "gap=0.75"]) == 2
    assert main(["simulate", "drum-brake", "--set", "actuator=hydraulic"]) == 2


def test_lsoda_and_radau_agree():
    p = D.case("fig10")
    a = D.simulate(p).metrics
    b = D.simulate(p, method="Radau").metrics
    for k in ("braking_time", "T_B_steady", "Kd_max", "Kd_torque"):
        assert b[k] == pytest.approx(a[k], rel=0.01), k  # the charter's 1 %


def test_mechanism_drawing_and_animation(run_t3):
    import matplotlib.pyplot as plt

    from brakelab.plots import mechanism as M

    fig = M.draw(run_t3, int(np.argmax(run_t3.N[0] > 0)))
    assert fig.axes
    anim = M.animate(run_t3, frames=3, t_max=0.05)
    html = anim.to_jshtml()
    assert "<script" in html and "http" not in html.split("<script")[1][:200]
    plt.close("all")


def test_widget_update_is_fast():
    import time

    from brakelab.widgets.brakes import drum_update

    drum_update()  # generated functions built once
    t0 = time.perf_counter()
    r = drum_update(gap_mm=0.6, mu=0.4, runout_mm=0.1)
    dt = time.perf_counter() - t0
    assert r.stopped
    assert dt < 1.0  # "well under a second" (target 0.15 s; 2 shared cores: margin)


def test_params_file(tmp_path, capsys):
    from brakelab.cli import main

    f = tmp_path / "p.toml"
    f.write_text('[parameters]\nJ = "1.245 kg*m**2"\nT_R = "-213.2 N*m"\ngap = "1.0 mm"\n')
    assert main(["simulate", "drum-brake", "--params", str(f), "--t-end", "0.3", "--json"]) == 0


def test_friction_arm_energises_one_shoe_by_sense():
    n1, n2 = S.static_normal_forces(0)
    sub = {S.F_s0: 1000, S.H: 0.55, S.h_s: 0.24, S.mu: 0.4, S.R_d: 0.15, S.k_s: 0}
    a = {**sub, S.d_f: 0.05, S.s_w: 1}
    assert float(n1.subs(a)) > float(n2.subs(a))  # lever 1 energised
    b = {**a, S.s_w: -1}
    assert float(n1.subs(b)) < float(n2.subs(b))  # the other sense: lever 2
    c = {**a, S.d_f: 0}
    assert float(n1.subs(c)) == pytest.approx(float(n2.subs(c)), rel=1e-12)


def test_sense_irrelevant_without_friction_arm():
    a = D.simulate(D.case("fig12_case3"), t_end=0.3).metrics
    b = D.simulate(D.case("fig12_case3", lift_sense=-1.0), t_end=0.3).metrics
    # d_f = 0: only the friction's arm h_s sin(theta) of the tilted lever (theta ~ 2e-3)
    # is left to feel the sense: a 1e-4 effect
    assert b["Kd_torque"] == pytest.approx(a["Kd_torque"], rel=1e-3)


def test_lowering_reverses_the_sense():
    assert D.sense(D.case("fig9")) == -D.sense(D.case("fig12_case3"))


@pytest.mark.slow
@pytest.mark.parametrize("name,kind", [("fig10", "runout"), ("fig11", "ovality")])
def test_surface_bound_holds_for_the_model(name, kind):
    b = DS.surface_bound(D.case(name), kind)
    assert not b["lift_off"]
    assert b["gap_equivalent"] > D.case(name)["gap"]
    ph = "phi_e" if kind == "runout" else "phi_o"
    kd = max(D.simulate(D.case(name, **{ph: a})).metrics["Kd_torque"] for a in (0.0, 2.1, 4.2))
    # the bound is an upper bound: the model itself (any phase) must stay below it
    assert kd <= b["Kd_bound"]
    assert b["Kd_steady"] < 1.15  # a few per cent of the static force, not the paper's x2.5


def test_surface_bound_bad_kind():
    with pytest.raises(ParameterError):
        DS.surface_bound(D.case("fig10"), "wobble")


def test_alternative_contact_reading_and_resonance():
    alt = D.alternative()
    assert set(alt) == {"k", "m_L", "h_M"}
    assert alt["k"] < D.case("fig11")["k"]  # the SI reading is the softer contact
    b = DS.surface_bound(D.case("fig11", **alt), "ovality")
    # the magnet lever's contact resonance sits near 2 omega: no steady bound
    assert b["lift_off"] and b["Kd_bound"] == float("inf")
    assert abs(b["resonance"] / b["frequency"] - 1) < 0.2
    with pytest.raises(ParameterError):
        D.alternative("nope")


def test_kd_ignores_J_mu_TR_without_friction_arm():
    # Fig. 12 erratum: K_d = N_max / N_static does not see mu, and J, T_R act on the
    # drum only; with d_f = 0 only the 3 % preload difference is left (tolerance 2 %)
    a = D.simulate(D.case("fig12_case3"), t_end=0.35).metrics["Kd_torque"]
    p1 = D.case("fig12_case1")
    b = D.simulate(
        D.case("fig12_case3", J=p1["J"], mu=p1["mu"], T_R=p1["T_R"], T_set=p1["T_set"]),
        t_end=0.35,
    ).metrics["Kd_torque"]
    assert b == pytest.approx(a, rel=0.02)


def test_joint_fit_finds_a_pair_that_generates_its_targets():
    """Targets made by the model at one lever pair are fitted exactly at that pair."""
    m = D.simulate(D.case("table4", m_L=3.0, h_M=0.1), t_end=0.35).metrics["Kd"]
    k9 = D.simulate(D.case("fig9", gap=1.0e-3, m_L=3.0, h_M=0.1), t_end=0.35).metrics["Kd_max"]
    j = DI.joint_fit_fig8_fig9(
        (m["lever1"], m["lever2"], k9), gap_fig9=1.0e-3, m_L=(1.0, 3.0), h_M=(0.1,)
    )
    assert j["best"][:2] == (3.0, 0.1) and j["best"][2] < 1e-12
    assert len(j["table"]) == 2 and j["table"][0][-1] > 0.01
