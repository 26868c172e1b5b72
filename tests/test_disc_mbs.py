"""The SIME 45K with paper B's multibody elements (brakelab.numeric.disc_brake_mbs)."""

import math

import numpy as np
import pytest
import sympy as sp

from brakelab.errors import ParameterError
from brakelab.numeric import disc_brake as D1
from brakelab.numeric import disc_brake_mbs as M
from brakelab.reproduction import disc_mbs_runs as DR
from brakelab.symbolic import disc_brake_mbs as S
from brakelab.symbolic import solver_functions as SF


@pytest.fixture(scope="module")
def run_c4():
    return DR.run("fig12_case4")


def test_degrees_of_freedom():
    m = S.derive(True, 6, True, True)
    assert [s.name for s in m.q] == ["phi", "theta", "x_P", "psi", "x_a", "x_b"]
    assert len(S.derive(False, 1, False, False).q) == 2  # the lumped model's


def test_contact_points_split_the_paper_force_and_area():
    """Uniform penetration: n_c points with k / n_c give Eq. (17)'s k p**n; the points'
    mean radius is the annulus' area-weighted mean radius (equal-area cells)."""
    outs, _, args, nq = S.fused(True, 6, True, True)
    N_a = outs[nq + 2]
    sub = {a: 0 for a in args}
    sub.update(
        {
            S.omega: 1,
            S.R_o: sp.Rational(155, 1000),
            S.R_i: sp.Rational(115, 1000),
            S.x_a: sp.Rational(4, 10000),
            S.lam: sp.Rational(3, 10000),
            SF.k: 10**9,
            SF.n: sp.Rational(3, 2),
            SF.d_max: 1,
            SF.p_max: sp.Rational(1, 10000),
        }
    )
    assert float(N_a.subs(sub)) == pytest.approx(1e9 * 1e-4**1.5, rel=1e-12)
    Ro, Ri = 0.155, 0.115
    r = [float(x.subs({S.R_o: Ro, S.R_i: Ri})) for x, _ in S.contact_points(6)]
    assert np.mean(r) == pytest.approx(2 / 3 * (Ro**3 - Ri**3) / (Ro**2 - Ri**2), rel=1e-12)


# full run only: it re-derives the whole multibody model in sympy and evaluates it
# symbolically (evalf), minutes of CPU; the generated code it checks is what every other test runs
@pytest.mark.full
def test_generated_vs_evalf():
    p = M.case("fig12_case4", lateral=1e-4, runout=1e-4, arrangement="1")
    var = M.variant(p)
    G = M._generated(var)
    outs, _, args, nq = S.fused(*var)
    z, g_r, _ = M.layout(p)
    st = M.static_state(p)
    vals = M._values(p, st["F_s0"], False, g_r, z)
    y = [0.3, *st["q_static"].tolist(), 50.0, 0.01, 1e-3, -0.02, 2e-3, -1e-3]
    num = G["rhs"](0.05, *y, *vals, *M._contact(p))
    sub = dict(zip(args, [0.05, *y, *vals, *M._contact(p)], strict=True))
    ref = [float(e.evalf(subs=sub)) for e in outs[: nq + 2]]
    # round-off only: the lever-cam's acceleration here is the difference of pin forces
    # of ~1e5 N over an inertia of ~3e-4 kg m**2, which cancel to ~1e-9
    np.testing.assert_allclose(num[: nq + 2], ref, rtol=1e-9, atol=1e-6)


def test_base_variant_is_the_lumped_model():
    """The lumped structure (no pins, rigid lever-cam, one point, STEP, regularized stop)
    with the lumped inertia gives back disc_brake's metrics."""
    for name in ("table5", "fig12_case4"):
        p = M.case(name)
        a = M.simulate(M.case(name, **M.BASE_VARIANT, **M.lumped_values(p))).metrics
        o = D1.simulate(D1.case(name), method="LSODA").metrics
        for k in ("braking_time", "T_B_steady", "Kd_torque", "t_contact", "F_N_steady"):
            # the same equations; the other bodies' 1e-4 kg and the sampled first contact
            # (the solvers' steps) leave < 0.5 %
            assert a[k] == pytest.approx(o[k], rel=5e-3), (name, k)


def test_energy_audit_and_stop(run_c4):
    m = run_c4.metrics
    assert abs(m["energy_residual"]) < 1e-4  # the charter's 1 %, with a wide margin
    assert run_c4.stopped and m["held"]
    nq = len(run_c4.names) // 2
    assert abs(run_c4.y[nq, -1]) < 1e-9  # the disc's speed is zero at the stop


def test_pads_touch_together(run_c4):
    # the lever-cam's cam arm makes pad b travel as pad a: "simultaneously contacting"
    ta, tb = run_c4.metrics["t_contact_pad"]
    assert abs(ta - tb) < 1e-3


@pytest.mark.slow
def test_convergence_tenfold_tolerances():
    c = M.convergence(M.case("fig12_case4"))
    assert c["max_rel_change"] < 0.01  # the charter's 1 %


# full run only: a second symbolic formulation (KanesMethod) derived and integrated
# through the impact, tens of seconds; the quick loop keeps the Lagrange model's own tests
@pytest.mark.full
@pytest.mark.slow
def test_kane_and_lagrange_agree_through_the_impact():
    p = M.case("fig12_case4", lateral=0.1e-3, runout=0.1e-3, arrangement="1")
    r = M.formulations_agree(p, t_end=0.03)
    assert r["t_contact"] is not None and r["t_contact"] < 0.025  # the impact is in the run
    assert r["N_peak"] > 1000.0  # the pads are pressed, not just touched
    assert r["rhs_rel"] < 1e-10  # the two right-hand sides: round-off
    assert r["max_rel"] < 1e-6  # the 1e-6 on the states


# full run only: the model re-derived and run at more contact points (tens of seconds)
@pytest.mark.full
@pytest.mark.slow
def test_more_contact_points_change_little():
    a = DR.run("fig12_case4", 0.2).metrics
    b = DR.run("fig12_case4", 0.2, n_c=12.0).metrics
    for k in ("Kd_torque", "t_contact", "F_N_steady"):
        assert b[k] == pytest.approx(a[k], rel=1e-3), k  # [mbs] n_c's source: < 0.1 %


def test_pin_stiffness_is_the_steel_pins():
    p = M.case("table5")
    d, L, E, G, kap = p["d_p"], p["L_p"], p["E_st"], p["G_st"], p["kappa_s"]
    bend = L**3 / (48 * E * math.pi * d**4 / 64)
    shear = L / (4 * kap * G * math.pi * d**2 / 4)
    assert M.pin_stiffness(p) == pytest.approx(1 / (bend + shear), rel=1e-12)


def test_bad_inputs_one_line():
    with pytest.raises(ParameterError) as e:
        M.simulate(M.case("table5", n_c=2.5))
    assert "n_c" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(ParameterError):
        M.simulate(M.case("table5", levercam="maybe"))
    with pytest.raises(ParameterError):
        M.case("table5", nonsense=1.0)


def test_cli_model_and_bad_input(capsys):
    import json

    from brakelab.cli import main

    args = [
        "simulate",
        "disc-brake-mbs",
        "--set",
        "J=0.987",
        "--set",
        "T_R=213.2",
        "--set",
        "mu=0.33",
        "--set",
        "T_set=373.14",
    ]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["metrics"]["held"] is True and out["metrics"]["braking_time"] > 0
    assert main([*args, "--set", "n_c=2.5"]) == 2
    assert main([*args, "--set", "release=magnet"]) == 2
    assert main([*args, "--set", "d_p=-1mm"]) == 2


def test_two_opposed_calipers_nearly_cancel():
    # gravity along the pillars differs (+-g sin 17 deg): the only asymmetry left
    f2 = M.shaft_force(M.case("table5", arrangement="2"), t_end=0.2)
    f3 = M.shaft_force(M.case("table5", arrangement="3"), t_end=0.2)
    assert f2["peak"] < 1e-3 * f3["peak"]
    assert f3["peak"] > 2 * DR.run("table5", 0.2).static["F_static"].mean()


# --- the compiled path (brakelab.numeric.compiled) --------------------------------------
#: agreement of the compiled run with scipy's Radau run, both at rtol 1e-6. K_d
#: (absolute): the overshoot of these runs is tiny (K_d - 1 ~ 1e-4) and read off the
#: output points; against a run at 1000x tighter tolerances (where both paths agree to
#: 1e-7) the compiled run is within 5e-6 and Radau within 4e-6 (Fig. 12 case 4), so they
#: differ by < 1e-5; 3e-5 leaves room for other inputs and is < 1e-3 of the smallest
#: effect a Fig. 12 claim scores (paper B's K_d - 1 = 0.05, case 2). t_contact
#: (relative): Radau's sparse output points put the first contact up to ~6e-4 late;
#: 2e-3. The other metrics (stop, steady forces) are integrals or instants of the
#: smooth sliding phase: 1e-4 relative. The shaft force's peak: as K_d, relative.
AGREE_KD = 3e-5
AGREE_TC = 2e-3
AGREE = 1e-4
_KEYS = ("braking_time", "t_stop", "T_B_steady", "F_N_steady", "F_B_steady")


#: the base variant (the lumped model's structure) has no pins: the compiled steps are
#: long (~0.1 ms) and the peak read off their interpolated points is ~9e-5 high against
#: a 1000x tighter run (Radau ~1e-5 low): 2e-4, still < 0.5 % of that effect
AGREE_KD_BASE = 2e-4


@pytest.mark.parametrize(
    "name,changes,t_end,kd_tol",
    [
        ("fig12_case4", {}, None, AGREE_KD),
        ("fig12_case4", {"arrangement": "1"}, 0.1, AGREE_KD),
        ("table5", M.BASE_VARIANT, None, AGREE_KD_BASE),
    ],
)
def test_compiled_matches_scipy(name, changes, t_end, kd_tol):
    p = M.case(name, **changes)
    a = M.simulate(p, t_end=t_end, method="compiled")
    b = M.simulate(p, t_end=t_end, method="Radau")
    assert a.info["method"] == "compiled" and b.info["method"] == "Radau"
    assert a.stopped == b.stopped == (t_end is None) and a.held == b.held
    ma, mb = a.metrics, b.metrics
    assert abs(ma["Kd_torque"] - mb["Kd_torque"]) < kd_tol
    for pad in ("pad_a", "pad_b"):
        assert abs(ma["Kd"][pad] - mb["Kd"][pad]) < kd_tol
    # the shaft force's peak comes with the torque's (relative: the same tolerance)
    assert abs(ma["shaft_force_peak"] / mb["shaft_force_peak"] - 1) < kd_tol
    assert abs(ma["t_contact"] / mb["t_contact"] - 1) < AGREE_TC
    rel = {k: abs(ma[k] / mb[k] - 1) for k in _KEYS if mb.get(k)}
    assert rel and max(rel.values()) < AGREE, rel
    assert abs(ma["energy_residual"]) < 1e-6  # the audit holds on the compiled path too


#: the what-it-takes scans' peak, K_d - 1 of a 0.15 s run of Fig. 12 case 4 with m_a =
#: 10 kg (an overshoot the size of the paper's, 0.17), against Radau at 1000x tighter
#: tolerances: measured 3.1e-5 (relative) on the compiled path, the scans' solver, and
#: 2.3e-3 with Radau at the default tolerances (it reads the peak off its own steps).
#: 3e-4: ten times the compiled path's error, an eighth of Radau's
AGREE_SCAN = 3e-4


@pytest.mark.full  # the reference Radau run at rtol 1e-9 takes ~10 s
def test_scans_read_the_peak_on_the_compiled_path():
    from brakelab.reproduction import disc_mbs_what_it_takes as W

    p = M.case("fig12_case4", m_a=10.0)
    ref = M.simulate(p, t_end=0.15, method="Radau", rtol=1e-9, atol_scale=1e-3)
    scan = M.simulate(p, t_end=0.15, method=W.SCAN_METHOD)
    assert scan.info["method"] == "compiled"
    k_ref = ref.metrics["Kd_torque"] - 1
    assert abs((scan.metrics["Kd_torque"] - 1) / k_ref - 1) < AGREE_SCAN


def test_compiled_default_where_available_and_off_switch(monkeypatch):
    p = M.case("fig12_case4")
    assert M.simulate(p, t_end=0.05, method=None).info["method"] == "compiled"
    assert M.simulate(p, t_end=0.05).info["method"] == "Radau"  # the report's default
    monkeypatch.setenv("BRAKELAB_COMPILED", "off")
    assert M.simulate(p, t_end=0.05, method=None).info["method"] == "Radau"


def test_compiled_path_keeps_the_run_time_budget(monkeypatch):
    # 600 evaluations (100 Dormand-Prince steps of ~26 us) cannot cover the braking
    from brakelab.errors import BudgetError

    monkeypatch.setattr(M, "MAX_RHS_COMPILED", 600)
    with pytest.raises(BudgetError, match="budget of 600 evaluations is spent"):
        M.simulate(M.case("fig12_case4"), method="compiled")
