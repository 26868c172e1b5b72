"""Generated numeric functions against the sympy expressions and hand values."""

import numpy as np
import pytest

from brakelab.errors import NoStopError, ParameterError
from brakelab.numeric import closed_form as cf
from brakelab.symbolic import closed_form as S


def test_generated_agrees_with_evalf():
    # two independent numeric paths: lambdify vs sympy's own evalf, to 1e-12
    f = cf.generated()["t_B"]
    vals = {S.J: 1.3, S.omega: 70.0, S.T_B: 400.0, S.T_R: 100.0, S.s: -1}
    ref = float(S.braking_time().result.rhs.subs(vals).evalf(30))
    assert f(1.3, 70.0, 400.0, 100.0, -1) == pytest.approx(ref, rel=1e-12)


def test_generated_docstring_states_argument_order_and_units():
    doc = cf.generated()["t_B"].__doc__
    assert "0. J [kg*m**2]" in doc and "4. s [1]" in doc


def test_braking_time_vectorised():
    J = np.linspace(1, 2, 5)
    t = cf.braking_time(J, 73.3, 400.0, 100.0, "lowering")
    assert t.shape == (5,)
    assert np.allclose(t, J * 73.3 / 300.0, rtol=1e-14)


def test_lifting_faster_than_lowering():
    up = cf.braking_time(1.0, 70.0, 400.0, 100.0, "lifting")
    down = cf.braking_time(1.0, 70.0, 400.0, 100.0, "lowering")
    assert up < down


def test_no_stop_is_an_error():
    with pytest.raises(NoStopError, match="cannot hold the load"):
        cf.braking_time(1.0, 70.0, 200.0, 250.0, "lowering")
    t = cf.braking_time(1.0, 70.0, np.array([200.0, 300.0]), 250.0, "lowering", stop_required=False)
    assert np.isinf(t[0]) and np.isfinite(t[1])


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(J=0.0, omega=70, T_B=400), "J"),
        (dict(J=-1, omega=70, T_B=400), "J"),
        (dict(J=1, omega=70, T_B=-5), "T_B"),
        (dict(J=1, omega=np.nan, T_B=5), "omega"),
    ],
)
def test_bad_inputs(kw, name):
    with pytest.raises(ParameterError, match=rf"parameter {name} ="):
        cf.braking_time(**kw)


def test_mu_range():
    with pytest.raises(ParameterError, match="mu"):
        cf.drum_normal_force(400.0, 1.2, 0.3)
    with pytest.raises(ParameterError, match="mu"):
        cf.drum_normal_force(400.0, 0.0, 0.3)
    assert cf.drum_normal_force(400.0, 1.0, 0.4) == pytest.approx(1000.0)


def test_radii_order():
    with pytest.raises(ParameterError, match="R_i .* must be < R_o"):
        cf.friction_radius(0.1, 0.1)


def test_friction_radii_hand_values():
    # uniform wear: the mean radius; uniform pressure: slightly larger (always, R_i < R_o)
    assert cf.friction_radius(0.2, 0.1, "wear") == pytest.approx(0.15)
    assert cf.friction_radius(0.2, 0.1, "pressure") == pytest.approx(2 / 3 * 0.007 / 0.03)
    ro, ri = 0.3, np.linspace(0.01, 0.29, 7)
    assert np.all(cf.friction_radius(ro, ri, "pressure") > cf.friction_radius(ro, ri, "wear"))


def test_eq12_against_eq3_directly():
    # Eq. (12) must give what Eq. (3) gives for the lighter hoist
    J1, Jd, Jc, w, tb = 11.166, 0.378, 0.12, 73.3, 490.33
    t1 = cf.braking_time(J1, w, tb)
    t2 = cf.braking_time(J1 - Jd + Jc, w, tb)
    assert cf.disc_braking_time_from_drum(t1, J1, Jd, Jc) == pytest.approx(t2, rel=1e-13)


def test_normal_force_ratio_consistent_with_eq4_eq5():
    T, mu, Rd, Re = 500.0, 0.4, 0.15, 0.135
    n1 = cf.drum_normal_force(T, mu, 2 * Rd)
    n2 = cf.disc_normal_force(T, mu, Re, 2)
    assert n2 / n1 == pytest.approx(cf.normal_force_ratio(Rd, Re), rel=1e-13)


def test_reaction_torque_lifting_exceeds_lowering():
    up = cf.reaction_torque(12500.0, 0.5, 20.0, 0.8, "lifting")
    down = cf.reaction_torque(12500.0, 0.5, 20.0, 0.8, "lowering")
    assert up / down == pytest.approx(1 / 0.8**2)
