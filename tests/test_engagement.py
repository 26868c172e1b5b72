"""The braking-impulse identity of a STEP-released spring brake (brakelab.*.engagement).

The identity (E1, E2) claims the stop instant does not depend on the levers or the
contact. These tests hold it against the full planar TKT-300 model over lever masses
far apart, and check each helper against its definition.
"""

import numpy as np
import pytest
import sympy as sp

from brakelab.errors import NoStopError, ParameterError
from brakelab.numeric import drum_brake as D
from brakelab.numeric import engagement as E
from brakelab.numeric import solver_functions as SFn
from brakelab.symbolic import engagement as S

R = 0.1  # rise time [s] of the probes below


def test_symbolic_integrals_are_the_step_integrated():
    e = S.derive()
    assert sp.simplify(sp.diff(e.Sigma_rise, S.t) - e.S.args[1][0]) == 0
    assert sp.simplify(sp.diff(e.X_rise, S.t) - e.Sigma_rise) == 0
    assert sp.simplify(sp.diff(e.X_full, S.t) - e.Sigma_full) == 0
    assert sp.simplify(e.lost - S.t_r / 2) == 0  # a symmetric step loses half its length
    assert S.check_continuity()


def test_sigma_matches_quadrature_of_the_numeric_step():
    t = np.linspace(0, 2.5 * R, 2001)
    step = np.array([SFn.step(x, 0.0, 0.0, R, 1.0) for x in t])
    quad = np.concatenate([[0.0], np.cumsum(0.5 * (step[1:] + step[:-1]) * np.diff(t))])
    # trapezoid error of a smooth integrand on 2000 panels: far below 1e-6 s
    assert np.max(np.abs(E.Sigma(t, R) - quad)) < 1e-6
    quad2 = np.concatenate([[0.0], np.cumsum(0.5 * (quad[1:] + quad[:-1]) * np.diff(t))])
    assert np.max(np.abs(E.X(t, R) - quad2)) < 1e-7
    assert E.Sigma(R, R) == pytest.approx(R / 2)


def test_stop_time_solves_e2_on_both_branches():
    # long braking (stop after the rise: closed form) and short (stop inside it: root)
    for J, T_R in ((11.166, 0.0), (0.3, 213.2)):
        for eps in (0.0, 0.08):
            ts = E.stop_time(J, 73.3, 490.0, T_R, R, eps=eps, t_c=0.02)
            lhs = T_R * ts + E.braking_impulse(ts, 490.0, R, eps, 0.02)
            assert lhs == pytest.approx(J * 73.3, rel=1e-9)
    assert E.stop_time(0.3, 73.3, 490.0, 213.2, R) < R  # the second probe is the short one


def test_stop_time_rejects_what_cannot_stop():
    with pytest.raises(NoStopError, match="T_R = -500"):
        E.stop_time(1.0, 70.0, 400.0, -500.0, R)
    with pytest.raises(ParameterError, match="rise_time"):
        E.stop_time(1.0, 70.0, 400.0, 0.0, 0.0)
    with pytest.raises(ParameterError, match="eps"):
        E.stop_time(1.0, 70.0, 400.0, 0.0, R, eps=1.0)


LEVERS = [(1.0, 0.05), (8.0, 0.5)]  # m_L [kg], h_M [m]: the lightest and heaviest levers


@pytest.mark.parametrize(
    "name,actuator", [("table4", "magnet"), ("table3", "magnet"), ("fig15", "thruster")]
)
@pytest.mark.parametrize("m_L,h_M", LEVERS)
def test_e2_predicts_the_simulated_stop_for_any_lever(name, actuator, m_L, h_M):
    p = D.case(name, m_L=m_L, h_M=h_M, actuator=actuator)
    r = D.simulate(p)
    m, st = r.metrics, r.static
    ts = E.stop_time(
        p["J"], p["omega"], st["T_static"], p["T_R"], D.rise(p), eps=st["eps"], t_c=m["t_contact"]
    )
    # 1.5 %: E2 neglects the lever momentum left at the stop and takes the spring's
    # pre-contact relaxation as t**4 (kappa = 1/5); measured at most 1.1 %
    assert m["t_stop"] == pytest.approx(ts, rel=0.015)


def test_the_spring_relaxation_term_matters():
    """Without eps the slow thruster engagement would be mispredicted: the term is needed."""
    p = D.case("fig15", actuator="thruster")
    r = D.simulate(p)
    ts0 = E.stop_time(p["J"], p["omega"], r.static["T_static"], p["T_R"], D.rise(p))
    assert abs(r.metrics["t_stop"] / ts0 - 1) > 0.02


def test_contact_for_braking_time_recovers_the_simulated_contact():
    p = D.case("table3")
    r = D.simulate(p)
    m = r.metrics
    tc = E.contact_for_braking_time(
        p["J"],
        p["omega"],
        r.static["T_static"],
        p["T_R"],
        D.rise(p),
        m["braking_time"],
        eps=r.static["eps"],
    )
    # 1.5 ms: E2's 0.3 % on the 0.19 s stop instant of this case
    assert tc == pytest.approx(m["t_contact"], abs=1.5e-3)
    # an impossible braking time (longer than the stop from the release) has no contact
    assert E.contact_for_braking_time(p["J"], p["omega"], 373.0, p["T_R"], 0.1, 0.5) is None


def test_effective_mass_bound_holds_for_the_model_levers():
    """A lever that first touches at t_c is at least as heavy as the bound says."""
    for m_L, h_M in LEVERS:
        p = D.case("table3", m_L=m_L, h_M=h_M)
        r = D.simulate(p, t_end=0.12)
        st = r.static
        lev = D.lever_properties(p)
        for i, key in ((0, "I_1"), (1, "I_2")):
            tc = r.t[np.flatnonzero(r.N[i] > 0)[0]]
            need = E.effective_mass_for_contact(
                st["N_static"][i], p["gap"], D.rise(p), tc, st["eps"]
            )
            assert lev[key] / p["h_s"] ** 2 >= need
    # without relaxation the bound is the plain free flight N X / gap
    assert E.effective_mass_for_contact(3000.0, 1e-3, R, 0.05) == pytest.approx(
        3000.0 * E.X(0.05, R) / 1e-3
    )
    with pytest.raises(ParameterError, match="gap"):
        E.effective_mass_for_contact(3000.0, -1e-3, R, 0.05)


def test_required_contact_reads_both_readings():
    p = D.case("table3")
    out = D.required_contact(p, 372.0, 0.16, 5e-4)
    lo, mid, hi = out["release"]
    assert lo < mid < hi  # a longer braking time needs an earlier contact
    assert out["contact"][1] > mid  # the load torque acting later asks for a later contact


def test_e2_predicts_the_disc_brake_stop():
    """The identity is not the drum model's: the caliper's pillars obey it too."""
    from brakelab.numeric import disc_brake as DB

    for gap in (0.3e-3, 1.3e-3):
        p = DB.case("table5", gap=gap)
        r = DB.simulate(p)
        ts = E.stop_time(p["J"], p["omega"], r.static["T_static"], p["T_R"], p["rise_time"])
        # 0.2 %: the caliper's spring barely relaxes over the gap (eps = 0 used); measured
        # 0.01 % at 0.3 mm
        assert r.metrics["t_stop"] == pytest.approx(ts, rel=2e-3)


def test_stop_increase_and_the_eps_it_needs_invert_each_other():
    args = (1.245, 73.3, 490.0, 213.2, 0.1, 0.37)
    base = E.stop_increase(*args)
    assert base > 0  # a slower force rise stops later
    assert E.stop_increase(*args, 0.1) > base  # a relaxing spring delays the slow one more
    e = E.eps_for_increase(*args, E.stop_increase(*args, 0.15))
    assert e == pytest.approx(0.15, abs=1e-6)
    assert E.eps_for_increase(*args, base - 10.0) is None  # below the rigid-spring value
