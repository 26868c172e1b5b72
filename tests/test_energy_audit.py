"""The energy audit written apart from the models' equations (brakelab.numeric.energy_audit):
the unmodified drum models pass it, a wrong force injected into their equations of motion
fails it."""

import math

import numpy as np
import pytest

from brakelab.numeric import drum_brake as D
from brakelab.numeric import drum_brake_mbs as M
from brakelab.numeric import energy_audit as A

#: the unmodified models: the audit's work state is integrated at rtol 1e-8 beside the
#: model's (LSODA), so |E - E(0) - W| is the integration error of energies of the order
#: of the drum's 1/2 J omega**2 at that tolerance, relative to that scale: below 1e-8
#: (observed 4e-12 on Table 4, 9e-12 on Fig. 10, 4e-12 / 2e-11 on the multibody drum)
PASS = 1e-8
#: a wrong force does work of the order of the levers' energies (the spring's released
#: energy F_s0**2 / (2 k_s), ~40 J, against 3e3-3e4 J of the drum): the injected faults
#: below leave residuals of 1e-4 or more, four decades above PASS
FAIL = 1e-6


def _spring_slip(p, F_s0):
    """The spring's moment on lever 1 with its sign slipped (-2 x the right one)."""

    def dq(t, y, n):
        c = p["H"] * (math.sin(y[1]) + math.sin(y[2]))
        out = np.zeros(n)
        out[1] = -2 * (F_s0 - p["k_s"] * c) * p["H"] * math.cos(y[1])
        return out

    return dq


def _no_drum_normal_moment(audit_obj, n):
    """The normal forces' moment on an out-of-round drum left out (-N dp/dphi in the
    drum's equation; the fault commit a0d8a10 fixed in the two-lever model)."""
    p = audit_obj.p

    def dq(t, y):
        out = np.zeros(n)
        for N, psi, _ in audit_obj.normal_forces(t, y):
            out[0] += N * A.surface(y[0], 1.0, psi, p)[1]  # + N dp/dphi cancels it
        return out

    return dq


@pytest.fixture(scope="module")
def t4():
    p = D.case("table4")
    return p, D.static_state(p)["F_s0"]


def test_two_lever_passes(t4):
    p, _ = t4
    r = A.audit_two_lever(p, t_end=0.1)
    assert r["residual"] < PASS, r["residual"]
    # the audit covers the levers' closing: the spring did work on them
    assert r["t"][-1] == pytest.approx(0.1)


def test_two_lever_catches_a_spring_sign_slip(t4):
    p, F_s0 = t4
    r = A.audit_two_lever(p, t_end=0.1, inject=lambda t, y: _spring_slip(p, F_s0)(t, y, 3))
    assert r["residual"] > FAIL, r["residual"]


def test_two_lever_catches_a_missing_contact_moment(t4):
    p, F_s0 = t4
    _, _, forces = D._rhs_factory(p, F_s0)

    def dq(t, y):  # lever 1's normal-force moment cancelled
        N = forces(t, np.append(y, [0.0, 0.0]))[0][0]
        th = y[1]
        return np.array([0.0, N[0] * (p["h_s"] * math.cos(th) - p["d_f"] * math.sin(th)), 0.0])

    r = A.audit_two_lever(p, t_end=0.1, inject=dq)
    assert r["residual"] > FAIL, r["residual"]


def test_two_lever_out_of_round_drum_and_its_missing_moment():
    p = D.case("fig10")
    ok = A.audit_two_lever(p, t_end=0.1)
    assert ok["residual"] < PASS, ok["residual"]
    st = D.static_state(p)
    aud = A.TwoLever(p, st["F_s0"], D.rise(p), D.sense(p))
    bad = A.audit_two_lever(p, t_end=0.1, inject=_no_drum_normal_moment(aud, 3))
    assert bad["residual"] > FAIL, bad["residual"]


@pytest.fixture(scope="module")
def t3m():
    p = M.case("table3")
    return p, M.static_state(p)["F_s0"]


def test_multibody_passes_and_catches_a_spring_sign_slip(t3m):
    # through the release, the closing and the first impacts (first contact 0.017 s)
    p, F_s0 = t3m
    ok = A.audit_multibody(p, t_end=0.03, rtol=1e-7)
    assert ok["residual"] < PASS, ok["residual"]
    bad = A.audit_multibody(
        p, t_end=0.03, rtol=1e-7, inject=lambda t, y: _spring_slip(p, F_s0)(t, y, 7)
    )
    assert bad["residual"] > FAIL, bad["residual"]


def test_multibody_catches_a_missing_contact_force_on_a_shoe(t3m):
    p, F_s0 = t3m
    aud = A.Multibody(p, F_s0, D.rise(p), D.sense(p), M.bushing_stiffness(p))

    def dq(t, y):  # shoe 1's contact forces left out of its inward equation
        out = np.zeros(7)
        for N, psi, i in aud.normal_forces(t, y):
            if i == 0:
                out[3] += N * math.cos(psi - math.pi)  # -N dp/dx_1 cancelled
        return out

    bad = A.audit_multibody(p, t_end=0.03, rtol=1e-7, inject=dq)
    assert bad["residual"] > FAIL, bad["residual"]


def test_multibody_out_of_round_drum_and_its_missing_moment():
    p = M.case("fig10", **M.BASE_VARIANT)
    st = M.static_state(p)
    aud = A.Multibody(p, st["F_s0"], D.rise(p), D.sense(p), M.bushing_stiffness(p))
    ok = A.audit_multibody(p, t_end=0.1, rtol=1e-7)
    assert ok["residual"] < PASS, ok["residual"]
    bad = A.audit_multibody(p, t_end=0.1, rtol=1e-7, inject=_no_drum_normal_moment(aud, 3))
    assert bad["residual"] > FAIL, bad["residual"]
