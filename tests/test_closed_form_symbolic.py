"""Paper B's closed-form relations: derived by sympy, checked against the printed forms."""

import sympy as sp

from brakelab.symbolic import closed_form as S


def test_eq3_derived_from_eq1_by_integration():
    d = S.braking_time()
    assert d.matches(S.eq3)
    # and not a tautology: a wrong printed sign is told apart
    wrong = sp.Eq(S.t_B, S.J * S.omega / (S.T_B - S.s * S.T_R))
    assert not d.matches(wrong)


def test_eq2_is_constant_deceleration():
    d = S.braking_time()
    eps = d.steps[2].rhs
    assert sp.simplify(eps - (S.T_B + S.s * S.T_R) / S.J) == 0
    assert sp.simplify(eps * d.result.rhs - S.omega) == 0  # eps * t_B = omega


def test_eq4_two_shoes():
    assert S.drum_torque().matches(S.eq4)


def test_uniform_wear_radius_is_eq7():
    assert S.friction_radius_uniform_wear().matches(S.eq7)


def test_uniform_pressure_radius_is_not_the_printed_eq8():
    d = S.friction_radius_uniform_pressure()
    correct = sp.Eq(S.R_ave, sp.Rational(2, 3) * (S.R_o**3 - S.R_i**3) / (S.R_o**2 - S.R_i**2))
    assert d.matches(correct)
    assert not d.matches(S.eq8_printed)


def test_uniform_pressure_radius_lies_on_the_pad():
    # for any R_i < R_o the derived radius is inside the pad; the printed one is not always
    d = S.friction_radius_uniform_pressure().result.rhs
    f = sp.lambdify([S.R_o, S.R_i], d)
    g = sp.lambdify([S.R_o, S.R_i], S.R_ave_eq8_printed)
    for ro, ri in [(0.155, 0.115), (1.0, 0.1), (1.0, 0.99)]:
        assert ri < f(ro, ri) < ro
    assert g(0.155, 0.115) > 0.155


def test_eq10_eq12_eq13_derived():
    assert S.time_ratio().matches(S.eq10)
    assert S.time_disc_vs_drum().matches(S.eq12)
    assert S.normal_force_ratio().matches(S.eq13)
    # Eq. (13) depends on z = 2: with z left free it would not hold
    n2 = sp.solve(sp.Eq(S.mu_1 * S.N_1 * 2 * S.R_d, S.z * S.mu_1 * S.N_2 * S.R_e), S.N_2)[0]
    assert sp.simplify(n2 - S.eq13.rhs) != 0


def test_dimension_check_catches_wrong_dimensions():
    for e in (S.eq1, S.eq3, S.eq4, S.eq5, S.eq7, S.eq12, S.eq13):
        assert S.dimension_check(e)
    assert not S.dimension_check(S.eq19_printed)  # Q a mass: not a torque
    assert S.dimension_check(S.reaction_torque().result)  # Q g: a torque
    assert not S.dimension_check(sp.Eq(S.T_B, S.J * S.omega))


def test_reaction_torque_power_balance():
    d = S.reaction_torque().result.rhs
    # T_R omega = beta Q g v with v = omega D / (2 u_M)
    v = S.omega * S.D / (2 * S.u_M)
    assert sp.simplify(d * S.omega - S.beta * S.Q * S.g * v) == 0


def test_cached_derivation_equals_fresh(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    S.braking_time.cache_clear()
    a = S.braking_time()
    S.braking_time.cache_clear()
    b = S.braking_time()  # read back from the disk cache
    assert list(tmp_path.glob("*.pkl"))
    assert sp.simplify(a.result.rhs - b.result.rhs) == 0
