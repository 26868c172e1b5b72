"""Paper A's solvers: linear vibration theory, closed form, tolerances, energy audit."""

import math

import numpy as np
import pytest

from brakelab.errors import ParameterError
from brakelab.numeric import car as C


@pytest.fixture(scope="module")
def p_std():
    return dict(C.parameters(C.STANDARD_KEYS))


@pytest.fixture(scope="module")
def p_dif():
    return dict(C.parameters(C.DIFFERENTIAL_KEYS))


def test_parameter_file_traced():
    p = C.parameters()
    assert set(p) == set(C.SPECS)
    for k in p:
        assert p.sources[k].strip(), f"{k} has no source"


def test_period_and_amplitudes_against_linear_theory(p_std):
    # F_B = k_B v1^2 is the only nonlinearity; drop it for an exact comparison
    p = {**p_std, "k_B": 0.0}
    lt = C.linear_theory(p)
    m = C.simulate(p, t_end=1.0).metrics
    # the solver runs at rtol 1e-8: 1e-5 relative leaves room for event location
    assert m["period"] == pytest.approx(lt["period"], rel=1e-5)
    assert m["force_amplitude"] == pytest.approx(lt["force_amplitude"], rel=1e-5)
    assert m["speed_amplitude"] == pytest.approx(lt["speed_amplitude"], rel=1e-5)


def test_small_oscillation_period_is_an_eigenvalue_of_M_inv_K(p_std):
    p = {**p_std, "k_B": 0.0, "F_T": 1.0, "F_CT": 0.0}  # a small step
    M = np.diag([p["m1"], p["m2"], p["m3"]])
    K = p["C_T"] * np.array([[2, -1, -1], [-1, 1, 0], [-1, 0, 1]])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    # the in-phase mode is the highest one; omega^2 = C_T (m1 + 2 m2)/(m1 m2)
    assert w2[2] == pytest.approx(
        p["C_T"] * (p["m1"] + 2 * p["m2"]) / (p["m1"] * p["m2"]), rel=1e-12
    )
    # the displacements are ~5e-5 m: tighten the (rtol-scaled) absolute tolerance
    m = C.simulate(p, t_end=1.0, rtol=1e-11).metrics
    assert m["period"] == pytest.approx(2 * math.pi / math.sqrt(w2[2]), rel=1e-5)


def test_standard_mean_deceleration_against_closed_form(p_std):
    p = {**p_std, "k_B": 0.0}
    lt = C.linear_theory(p)
    n = 10  # after whole periods the elastic motion is back in phase
    r = C.simulate(p, t_end=n * lt["period"])
    a_sim = (p["v0"] - r.columns["v1"][-1]) / r.columns["t"][-1]
    a_cf = 2 * (p["F_T"] + p["F_CT"]) / (p["m1"] + p["m2"] + p["m3"])
    assert a_sim == pytest.approx(a_cf, rel=1e-6)  # tolerance: solver, rtol 1e-8


@pytest.mark.parametrize("which", ["std", "compressible", "steady"])
def test_results_unchanged_when_tolerance_tightened(which, p_std, p_dif):
    p = p_std if which == "std" else {**p_dif, "reading": which}
    a = C.simulate(p, rtol=1e-8).metrics
    b = C.simulate(p, rtol=1e-9).metrics
    for k in (
        "braking_time",
        "braking_distance",
        "period",
        "force_amplitude",
        "speed_amplitude",
        "decay_time",
    ):
        if a[k] is None:
            assert b[k] is None
            continue
        assert b[k] == pytest.approx(a[k], rel=5e-3), k  # the 0.5 % of the brief


@pytest.mark.parametrize("case", ["std", "compressible", "steady", "asym"])
def test_energy_audit(case, p_std, p_dif):
    if case == "std":
        p = p_std
    elif case == "asym":
        p = {**p_dif, "m3": 1.25 * p_dif["m2"]}
    else:
        p = {**p_dif, "reading": case}
    r = C.simulate(p)
    # T + Pi lost = work of resistances and brakes; 0.5 % of E_kin(0) is the requirement,
    # the integration (rtol 1e-8) does far better
    assert abs(r.metrics["energy_residual"]) < 1e-6
    c = r.columns
    E0 = c["E"][0]
    lost = E0 - c["E"] - c["W_R"] - c["W_T"]
    assert np.max(np.abs(lost)) / E0 < 1e-5


def test_energy_audit_detects_a_missing_force(p_std):
    # the audit can fail: drop the braking work and the residual is large
    r = C.simulate(p_std)
    c = r.columns
    assert (c["E"][0] - c["E"][-1] - c["W_R"][-1]) / c["E"][0] > 0.5


def test_stop_event_and_sticking(p_std):
    r = C.simulate(p_std)
    m = r.metrics
    assert r.columns["v1"][-1] == 0.0
    assert m["braking_distance"] == pytest.approx(r.columns["X1"][-1])
    # the drums oscillate about the car's speed: they stop (and are held) before the car
    assert r.info["stick_events"] and min(e[0] for e in r.info["stick_events"]) < m["braking_time"]


def test_differential_forces_equal_with_unequal_wheels(p_dif):
    r = C.simulate({**p_dif, "m3": 1.25 * p_dif["m2"]})
    c = r.columns
    moving = c["t"] < min([e[0] for e in r.info["stick_events"]] or [c["t"][-1]])
    assert np.max(np.abs(c["v2"] - c["v3"])[moving]) > 0.1
    assert np.max(np.abs(c["F_T2"] - c["F_T3"])[moving]) <= 1e-9 * np.max(c["F_T2"])


def test_compressible_and_steady_readings_agree(p_dif):
    # beta V/(C_DR + C_U) is ~0.1 ms: the pressure state follows the steady balance
    a = C.simulate({**p_dif, "reading": "compressible"}).metrics
    b = C.simulate({**p_dif, "reading": "steady"}).metrics
    assert a["braking_time"] == pytest.approx(b["braking_time"], rel=1e-3)
    assert a["decay_time"] == pytest.approx(b["decay_time"], rel=1e-2)


def test_bad_value_is_a_parameter_error(p_std):
    with pytest.raises(ParameterError, match="C_T"):
        C.simulate({**p_std, "C_T": -1.0})


def test_generated_rhs_against_hand_written_numpy(p_std):
    g = C.generated("standard")
    p = p_std
    y = np.array([0.3, 0.25, 0.27, 9.0, 8.0, 8.5, 1.0, 2.0])
    d = np.array(g["rhs"](*y, 1.0, 1.0, 0.0, 0.0, *[p[k] for k in g["params"]]), float)
    m1, m2, m3, CT = p["m1"], p["m2"], p["m3"], p["C_T"]
    FB = p["k_B"] * y[3] ** 2
    F = p["F_T"] + p["F_CT"]
    ref = [
        y[3],
        y[4],
        y[5],
        (-CT * (y[0] - y[1]) - CT * (y[0] - y[2]) - FB) / m1,
        (CT * (y[0] - y[1]) - F) / m2,
        (CT * (y[0] - y[2]) - F) / m3,
        FB * y[3] + p["F_CT"] * (y[4] + y[5]),
        p["F_T"] * (y[4] + y[5]),
    ]
    np.testing.assert_allclose(d, ref, rtol=1e-13)
