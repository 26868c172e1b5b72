"""The TKT-300 drum-brake equations written by hand, solved the straightforward way.

The hand-written version types the model of :mod:`brakelab.symbolic.drum_brake`
(Lagrange's equations of phi, theta_1, theta_2 with a constant diagonal mass
matrix, Eq. (17) contact, the STEP release of Eq. (14), regularised Coulomb
friction) as one Python/numpy function and integrates it with
``solve_ivp(method="RK45")`` at the same tolerances, maximum step and stop event as
:func:`brakelab.numeric.drum_brake.simulate`, which uses the generated, fused RHS compiled
together with the same Dormand-Prince method (:mod:`brakelab.numeric.compiled`, the
default) or with its exact Jacobian and LSODA (``method="LSODA"``). The parameters
(lever properties, the spring preload F_s0 for the torque setting) come from the
brakelab functions that compute them, so only the equations of motion and the solver
differ.

    .venv/bin/python benchmarks/peers_drum.py      # check, then print the ratio

:func:`check` compares braking time, K_d and the steady torque with brakelab's.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

#: agreement of the hand-written run with brakelab's: braking time, K_d of each lever,
#: steady torque, relative. Both integrate the same equations with the same method
#: (Dormand-Prince 5(4)) at rtol 1e-6, but the metrics are maxima and instants read off
#: the output points: the hand-written run's are its steps, brakelab's add three points
#: inside each step, so brakelab finds a peak a step straddles (at Table 4 lever 2's K_d
#: comes out 5e-3 higher). 1e-2 is the criterion of issue 14 for the compiled path (K_d
#: and t_B within 1 %); brakelab's own convergence test changes these metrics by < 1e-3
#: at tenfold tighter tolerances.
AGREE = 1e-2


def drum_case(name="table4", **changes):
    from brakelab.numeric import drum_brake as D

    return D.case(name, **changes)


def hand_rhs(p):
    """Right-hand side of the 8 states phi, theta_1, theta_2, omega, Omega_1, Omega_2, W_f, W_R.

    Angles [rad], speeds [rad/s], work [J]; returns their time derivatives.
    """
    from brakelab.numeric import drum_brake as D

    st = D.static_state(p)
    lev = D.lever_properties(p)
    J, I1, I2 = p["J"], lev["I_1"], lev["I_2"]
    gm1, gm2 = lev["m_1"] * p["g"] * lev["h_1c"], lev["m_2"] * p["g"] * lev["h_2c"]
    H, h_s, d_f, k_s, F_s0 = p["H"], p["h_s"], p["d_f"], p["k_s"], st["F_s0"]
    lam, R_d, mu, T_R = p["gap"], p["R_d"], p["mu"], p["T_R"]
    e_r, o_v, phi_e, phi_o, v_eps = p["runout"], p["ovality"], p["phi_e"], p["phi_o"], p["v_eps"]
    k, n, d_max, p_max = p["k"], p["n"], p["d_max"], p["p_max"]
    t_r = D.rise(p)
    psi = (math.pi, 0.0)  # shoe directions: lever 1 left, lever 2 right
    # vertical direction of the friction force on each shoe, times the sense of rotation
    # s_w (+1 / -1) where the model has one (brakelab.numeric.drum_brake.sense)
    s_w = D.sense(p) if hasattr(D, "sense") else 1.0
    sigma = (-s_w, s_w)

    def step01(x, x1):
        """ADAMS STEP(x, 0, 0, x1, 1)."""
        if x <= 0:
            return 0.0
        if x >= x1:
            return 1.0
        z = x / x1
        return z * z * (3 - 2 * z)

    def contact(pen, rate):
        """Eq. (17): k p^n + STEP(p, 0, 0, p_max, d_max) dp/dt, only pushing."""
        if pen <= 0:
            return 0.0
        f = k * pen**n + d_max * step01(pen, p_max) * rate
        return f if f > 0 else 0.0

    def rhs(t, y):
        phi, th1, th2, w, W1, W2 = y[:6]
        reg = w * R_d / math.sqrt((w * R_d) ** 2 + v_eps**2)
        s = H * (math.sin(th1) + math.sin(th2))  # spring shortening
        Fs = F_s0 - k_s * s  # spring force
        Fb = F_s0 * (1.0 - step01(t, t_r))  # balancing force, Eq. (14)
        N, Ff, lev_m = [], [], []
        for i, (th, W) in enumerate(((th1, W1), (th2, W2))):
            a = phi + phi_e - psi[i]
            b = psi[i] - phi - phi_o
            pen = (
                d_f * (math.cos(th) - 1)
                + h_s * math.sin(th)
                - lam
                + e_r * math.cos(a)
                + o_v * math.cos(b) ** 2
            )
            dpen_dth = -d_f * math.sin(th) + h_s * math.cos(th)
            dpen_dphi = -e_r * math.sin(a) + 2 * o_v * math.cos(b) * math.sin(b)
            Ni = contact(pen, dpen_dphi * w + dpen_dth * W)
            Fi = mu * Ni * reg
            dpin_up = -d_f * math.cos(th) - h_s * math.sin(th)
            # lever moment: gravity, spring, balancing force, normal force, friction
            M = (
                (gm1 if i == 0 else gm2) * math.sin(th)
                + Fs * H * math.cos(th)
                - Fb * H * math.cos(th)
                - Ni * dpen_dth
                + sigma[i] * Fi * dpin_up
            )
            N.append(Ni)
            Ff.append(Fi)
            lev_m.append(M)
        T_B = R_d * (Ff[0] + Ff[1])
        return np.array(
            [w, W1, W2, -(T_B + T_R) / J, lev_m[0] / I1, lev_m[1] / I2, T_B * w, -T_R * w]
        )

    return rhs, st


def simulate_hand(p, method="RK45", rtol=1e-6):
    """Integrate the hand-written RHS like brakelab's simulate (same atol, max_step, event)."""
    rhs, st = hand_rhs(p)
    net = p["T_set"] + p["T_R"]
    from brakelab.numeric import drum_brake as D

    T = 4 * (p["J"] * p["omega"] / net) + 2 * D.rise(p) + 0.2
    y0 = np.array([0.0, 0.0, 0.0, p["omega"], 0.0, 0.0, 0.0, 0.0])
    ang = 1e-9 / p["h_s"]
    atol = np.array([1e-7, ang, ang, 1e-6, 1e-5, 1e-5, 1e-3, 1e-3])
    w_stop = p["v_eps"] / p["R_d"]

    def stop(t, y):
        return y[3] - w_stop

    stop.terminal, stop.direction = True, -1
    sol = solve_ivp(
        rhs, (0.0, T), y0, method=method, rtol=rtol, atol=atol, events=stop, max_step=0.01
    )
    return sol, st, rhs


def run_metrics(p, sol):
    """brakelab's own metrics applied to the hand-written trajectory (same definitions)."""
    from brakelab.numeric import drum_brake as D

    st = D.static_state(p)
    G = D._generated()  # only for the output forces of a given state
    vals = D._sym_values(p, st["F_s0"])
    t, y = sol.t, sol.y
    z = np.zeros_like(t)
    a = (*y[:6], z, z, z, *vals)
    pen = np.asarray(G["pen"](*a), float).reshape(2, -1)
    prt = np.asarray(G["rate"](*a), float).reshape(2, -1)
    with np.errstate(invalid="ignore"):
        N = np.vstack(
            [
                np.asarray(
                    G["contact"](pen[i], prt[i], p["k"], p["n"], p["d_max"], p["p_max"])[0], float
                ).ravel()
                for i in range(2)
            ]
        )
    w = y[3]
    reg = w * p["R_d"] / np.sqrt((w * p["R_d"]) ** 2 + p["v_eps"] ** 2)
    F_f = p["mu"] * N * reg
    T_B = p["R_d"] * F_f.sum(axis=0)
    run = D.DrumRun(t, y, N, F_f, T_B, pen, p, st, stopped=bool(sol.t_events[0].size))
    return D.metrics(run)


KEYS = ("braking_time", "Kd_max", "T_B_steady")


def check(p=None) -> dict:
    """Relative differences of the hand-written RK45 run from brakelab's simulate."""
    from brakelab.numeric import drum_brake as D

    p = p or drum_case()
    ref = D.simulate(p).metrics
    sol, _, _ = simulate_hand(p)
    assert sol.status >= 0, sol.message
    m = run_metrics(p, sol)
    out = {k: abs(m[k] - ref[k]) / abs(ref[k]) for k in KEYS}
    out.update(
        {
            f"Kd_{lv}": abs(m["Kd"][lv] - ref["Kd"][lv]) / ref["Kd"][lv]
            for lv in ("lever1", "lever2")
        }
    )
    bad = {k: v for k, v in out.items() if not v < AGREE}
    assert not bad, f"hand-written drum brake differs from brakelab: {bad}"
    out["nfev_hand"] = sol.nfev
    return out


# --- the multibody TKT-300 (brakelab.numeric.drum_brake_mbs): a PyDy-like peer ----------
#: agreement of the Kane/RK45 peer with brakelab's compiled run: the same mechanism
#: formulated independently (KanesMethod; the two agree to 1e-10 on the right-hand side,
#: tests/test_drum_mbs.py), the same Dormand-Prince 5(4) method at the same tolerances,
#: metrics read off different output points (brakelab adds 3 points inside each step):
#: the charter's 1 %, as for the two-lever peer
MBS_AGREE = 1e-2
MBS_KEYS = ("braking_time", "t_contact", "T_B_steady")


def mbs_kane_rhs(p):
    """The multibody TKT-300 the way PyDy's ``System`` runs a KanesMethod model with its
    lambdify generator: the mass matrix and forcing of Kane's equations
    (:mod:`brakelab.symbolic.drum_brake_kane`) evaluated by numpy and solved at every
    call; Eq. (17) at each contact point and the STEP release (Eq. 14) between.

    Returns ``(rhs, y0, extra)``: the right-hand side over ``(q, u)`` (no work state),
    the released state brakelab starts from, and what :func:`mbs_outputs` needs.
    """
    from brakelab.numeric import drum_brake as D
    from brakelab.numeric import drum_brake_mbs as M

    var = M.variant(p)
    G = M._generated(var)
    Kg = M._kane_generated(var)
    st = M.static_state(p)
    vals = M._values(p, st["F_s0"], p["stop"] == "stick", G["params"])
    y0 = M._initial_state(p, st["F_s0"], G, vals)
    n_c, kk, nn, dm, pm = var[1], p["k"], p["n"], p["d_max"], p["p_max"]
    t_r, F_s0 = D.rise(p), st["F_s0"]
    zeros = np.zeros(Kg["n_c"])
    nq = Kg["n"]

    def step01(x, x1):
        if x <= 0:
            return 0.0
        if x >= x1:
            return 1.0
        z = x / x1
        return z * z * (3 - 2 * z)

    def rhs(t, y):
        a = (*y, *zeros, 0.0, *vals)
        pen = np.asarray(Kg["pen"](*a), float).ravel()
        rate = np.asarray(Kg["rate"](*a), float).ravel()
        with np.errstate(invalid="ignore"):
            F = np.asarray(Kg["contact"](pen, rate, kk / n_c, nn, dm / n_c, pm), float).ravel()
        a = (*y, *F, F_s0 * (1.0 - step01(t, t_r)), *vals)
        Mm = np.asarray(Kg["mass"](*a), float)
        f = np.asarray(Kg["forcing"](*a), float).ravel()
        return np.concatenate([y[nq:], np.linalg.solve(Mm, f)])

    return rhs, y0, dict(G=G, vals=vals, st=st, nq=nq)


def simulate_mbs_kane(p, t_end=None, rtol=1e-6):
    """Integrate the PyDy-like peer with ``solve_ivp(RK45)`` at brakelab's tolerances,
    maximum step and stop event (the drum speed through zero)."""
    from brakelab.numeric import drum_brake as D

    rhs, y0, ex = mbs_kane_rhs(p)
    nq = ex["nq"]
    net = p["T_set"] + p["T_R"]
    T = t_end if t_end is not None else 4 * (p["J"] * p["omega"] / net) + 2 * D.rise(p) + 0.2
    ang = 1e-9 / p["h_s"]
    atol = np.array([1e-7, ang, ang] + [1e-9] * (nq - 3) + [1e-6, 1e-5, 1e-5] + [1e-5] * (nq - 3))

    def stop(t, y):
        return y[nq]

    stop.terminal, stop.direction = True, -1
    sol = solve_ivp(
        rhs, (0.0, T), y0, method="RK45", rtol=rtol, atol=atol, events=stop, max_step=0.01
    )
    return sol, ex


def mbs_metrics(p, sol, ex) -> dict:
    """brakelab's braking metrics (brake_common.engagement_metrics) of the peer's
    trajectory; the shoe forces at its states from the Lagrange model's outputs."""
    from brakelab.numeric import drum_brake as D
    from brakelab.numeric.brake_common import engagement_metrics

    G, nq = ex["G"], ex["nq"]
    cp = (p["k"], p["n"], p["d_max"], p["p_max"], D.rise(p))
    yo = sol.y.copy()
    yo[nq] = np.where(yo[nq] == 0.0, 1e-150, yo[nq])
    with np.errstate(invalid="ignore"):
        o = np.array(
            [
                G["rhs"](t, *y, *ex["vals"], *cp)
                for t, y in zip(sol.t.tolist(), yo.T.tolist(), strict=True)
            ]
        )
    N = o[:, nq + 4 : nq + 6].T
    F_f = p["mu"] * N
    return engagement_metrics(
        sol.t,
        N,
        p["R_d"] * F_f.sum(axis=0),
        F_f,
        ex["st"]["F_static"],
        bool(sol.t_events[0].size),
        D.rise(p),
    )


def check_mbs(p=None, t_end=None) -> dict:
    """Relative differences of the Kane/RK45 peer from brakelab's multibody run."""
    from brakelab.numeric import drum_brake_mbs as M

    p = p or M.case("table3")
    ref = M.simulate(p, t_end=t_end).metrics
    sol, ex = simulate_mbs_kane(p, t_end)
    assert sol.status >= 0, sol.message
    m = mbs_metrics(p, sol, ex)
    out = {k: abs(m[k] - ref[k]) / abs(ref[k]) for k in MBS_KEYS if ref[k]}
    out.update(
        {
            f"Kd_{lv}": abs(m["Kd"][lv] - ref["Kd"][lv]) / ref["Kd"][lv]
            for lv in ("lever1", "lever2")
        }
    )
    bad = {k: v for k, v in out.items() if not v < MBS_AGREE}
    assert not bad, f"the Kane/RK45 multibody peer differs from brakelab: {bad}"
    out["nfev_peer"] = sol.nfev
    return out


# --- the located peaks, one scalar call at a time ----------------------------------------
def scalar_peak(interp, fun, samples) -> float:
    """The largest value of ``fun(t, y)`` on the interpolant ``interp``
    (:class:`brakelab.numeric.brake_common.Interpolant`) near the largest of ``samples``,
    the straightforward way: scipy's bounded Brent search (xatol 1e-10) in each interval
    beside that sample, one scalar call of ``fun`` per point (brakelab's search until the
    batched one of :func:`brakelab.numeric.brake_common.located_metrics`)."""
    from scipy.optimize import minimize_scalar

    k = int(np.argmax(samples))
    best = float(samples[k])
    for j in (k - 1, k):
        if 0 <= j < len(interp.t) - 1 and interp.t[j + 1] > interp.t[j]:
            r = minimize_scalar(
                lambda th, j=j: -fun(*interp.at(j, th)),
                bounds=(0.0, 1.0),
                method="bounded",
                options=dict(xatol=1e-10),
            )
            best = max(best, -float(r.fun))
    return best


def bisection(interp, k, positive, halvings=50) -> float:
    """The instant in the interval before point ``k`` where ``positive(t, y)`` turns true:
    plain bisection on the interpolant, one scalar call a halving."""
    a, b = 0.0, 1.0
    for _ in range(halvings):
        m = 0.5 * (a + b)
        if positive(*interp.at(k - 1, m)):
            b = m
        else:
            a = m
    return interp.at(k - 1, b)[0]


def drum_located_inputs(run):
    """(interpolant, one(y) -> (N, F_f, T_B) of one state) of a two-lever drum run."""
    from brakelab.numeric import brake_common as BC
    from brakelab.numeric import drum_brake as D

    p, st = run.params, run.static
    vals = D._sym_values(p, st["F_s0"])
    rhs, _, _ = D._rhs_factory(p, st["F_s0"])

    def one(y):
        _, n, f, tb = D._outputs(p, vals, y[:, None])
        return n[:, 0], f[:, 0], float(tb[0])

    return BC.Interpolant(run.t, run.y, rhs), one


def scalar_located(run) -> dict:
    """The drum run's located peaks and first contacts by :func:`scalar_peak` and
    :func:`bisection` (scalar calls), as :func:`located_metrics` returns them."""
    interp, one = drum_located_inputs(run)
    F = [scalar_peak(interp, lambda t, y, i=i: float(one(y)[1][i]), run.F_f[i]) for i in range(2)]
    T = scalar_peak(interp, lambda t, y: one(y)[2], run.T_B)
    each = []
    for i in range(2):
        k = np.flatnonzero(run.N[i] > 0)
        each.append(
            None if not k.size else bisection(interp, int(k[0]), lambda t, y, i=i: one(y)[0][i] > 0)
        )
    touching = [v for v in each if v is not None]
    return dict(
        F_f_max=F,
        T_B_max=T,
        t_contact=min(touching) if touching else None,
        t_contact_shoe=tuple(each),
    )


def _time(fn, repeat=3) -> float:
    from _common import median_time

    return median_time(fn, repeat)


def main() -> int:
    from brakelab.numeric import drum_brake as D

    for name in ("table4", "table3"):
        p = drum_case(name)
        d = check(p)
        D.simulate(p)
        tb = _time(lambda p=p: D.simulate(p))
        ts = _time(lambda p=p: D.simulate(p, method="LSODA"))
        th = _time(lambda p=p: simulate_hand(p), repeat=1)
        print(
            f"TKT-300 {name}: brakelab compiled {tb * 1e3:.1f} ms, brakelab LSODA "
            f"{ts * 1e3:.1f} ms, hand-written RK45 {th * 1e3:.1f} ms ({d['nfev_hand']} RHS "
            f"calls): compiled {th / tb:.1f}x faster than the hand-written RK45; max rel "
            f"diff {max(v for k, v in d.items() if k != 'nfev_hand'):.1e}"
        )
    from brakelab.numeric import drum_brake_mbs as M

    p = M.case("table3")
    d = check_mbs(p)
    tb = _time(lambda: M.simulate(p))
    ts = _time(lambda: M.simulate(p, method="auto"), repeat=1)
    th = _time(lambda: simulate_mbs_kane(p), repeat=1)
    print(
        f"TKT-300 multibody, table3: brakelab compiled {tb * 1e3:.1f} ms, scipy "
        f"{ts * 1e3:.1f} ms, Kane + RK45 (PyDy-like) {th * 1e3:.1f} ms ({d['nfev_peer']} "
        f"RHS calls): compiled {th / tb:.1f}x faster; max rel diff "
        f"{max(v for k, v in d.items() if k != 'nfev_peer'):.1e}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
