r"""Simulation of the TKT-300 / TKTG-300M drum brake (paper B, secs. 3.3, 4).

Paper B: "3-D computer research and comparative analysis of dynamic aspects of drum
brakes and caliper disc brakes" (crane hoisting mechanisms; SolidWorks Motion with the
ADAMS solver); the copy the project works from gives no authors, journal or DOI.

The equations of motion are derived in :mod:`brakelab.symbolic.drum_brake`
(Lagrange, minimal coordinates phi, theta_1, theta_2) and lambdified here with
:func:`brakelab.codegen.numeric_function`, together with their Jacobian; the
contact forces are paper B's Eq. (17) (IMPACT) from
:mod:`brakelab.symbolic.solver_functions`. :func:`simulate` integrates them by default
on the compiled path where numba is installed (:mod:`brakelab.numeric.compiled`: the
fused right-hand side and a Dormand-Prince 5(4) integrator compiled together), else
with scipy's LSODA and the analytic Jacobian (``method="LSODA"`` or ``"Radau"`` on
request; the tests check that the paths agree). The run ends when the drum stops
(omega below the regularisation speed; then static friction holds it if the braking
torque exceeds |T_R|).

Every simulation carries an energy balance of the drum alone (kinetic energy
1/2 J omega0**2 plus the work of T_R against the work of the shoes on the drum, two
extra quadrature states: the friction's, and on a drum out of round the normal forces'
share) and can be re-run with tolerances tightened tenfold (:func:`convergence`). The
balance of every body, written apart from the equations of motion so that it catches a
wrong force, is :mod:`brakelab.numeric.energy_audit`.

The metrics (:func:`metrics`) are paper B's: the braking time from the first contact
``t_c`` to the stop, and each shoe's dynamic coefficient, its largest friction force over
the static one,

.. math::

   t_B = t_\mathrm{stop} - t_c, \qquad
   K_{d,i} = \frac{\max_t F_{f,i}(t)}{\mu N_{i,\mathrm{static}}}, \qquad
   r_E = \frac{\tfrac12 J \omega_0^2 + W_R - W_f - \tfrac12 J \omega^2}
              {\tfrac12 J \omega_0^2 + |W_R|}.

The CLI's ``drum-brake`` (:data:`MODEL`) is an object of the model protocol
(:mod:`brakelab.numeric.protocol`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from brakelab import validate as V
from brakelab.cache import results
from brakelab.codegen import generated, numeric_function
from brakelab.data import load
from brakelab.errors import NoStopError, ParameterError, SolverError
from brakelab.numeric import compiled
from brakelab.numeric import engagement as E
from brakelab.numeric.brake_common import (
    RIGID_METRICS,
    CaseFile,
    Interpolant,
    contact_specs,
    engagement_metrics,
    located_metrics,
    operating_specs,
    run_columns,
    spec_table,
)
from brakelab.numeric.budget import MAX_RHS, RhsBudget, brake_span
from brakelab.numeric.protocol import Model
from brakelab.params import Params, ParamSpec, load_table

DATA = "tkt300.toml"

#: every parameter of the drum-brake model (SI units); ``--set`` accepts these
SPECS: dict[str, ParamSpec] = spec_table(
    operating_specs("drum", "lining"),
    [
        ParamSpec(
            "ovality", "m", 0, 0.002, description="ovality: semi-major minus semi-minor axis"
        ),
        ParamSpec(
            "rise_time",
            "s",
            0.005,
            2.0,
            description="time over which the spring force develops (magnet)",
        ),
        ParamSpec(
            "t_piston", "s", 0.005, 3.0, description="piston descending time of the thruster"
        ),
        ParamSpec(
            "actuator",
            "",
            choices=("magnet", "thruster"),
            description="magnet: TKT-300 (MO-300B on lever 1); thruster: TKTG-300M (TGM-50)",
        ),
        ParamSpec(
            "T_set", "N*m", 1, 5e3, description="torque setting of the brake (spring preload)"
        ),
        ParamSpec("R_d", "m", 0.05, 1.0, description="drum radius"),
        ParamSpec("width", "m", 0.01, 1.0, description="drum (lining) width"),
        ParamSpec("wrap", "rad", 0.1, 3.0, description="wrap angle of one shoe"),
        ParamSpec("J_drum", "kg*m**2", 0, 100, description="drum inertia (part of J)"),
        ParamSpec("m_M", "kg", 0, 500, description="mass of the electromagnet on lever 1"),
        ParamSpec(
            "h_M", "m", 0, 2, description="height of the magnet's centre of mass above the pivot"
        ),
        ParamSpec("I_M", "kg*m**2", 0, 50, description="magnet inertia about its centre of mass"),
        ParamSpec("m_L", "kg", 0.1, 200, description="mass of one lever"),
        ParamSpec("L_L", "m", 0.05, 3, description="lever length (pivot to rod)"),
        ParamSpec("m_sh", "kg", 0.1, 200, description="mass of one shoe with lining"),
        ParamSpec("h_s", "m", 0.02, 2, description="height of the shoe pins above the pivots"),
        ParamSpec("H", "m", 0.02, 3, description="height of the spring rod above the pivots"),
        ParamSpec(
            "d_f", "m", -0.2, 0.2, description="inward offset of the shoe pin from the pivot"
        ),
        ParamSpec("phi_o", "rad", -10, 10, description="angle of the oval's major axis at t = 0"),
        ParamSpec("m_drum", "kg", 0, 1e3, description="mass of the brake drum"),
        ParamSpec("m_total", "kg", 0, 1e4, description="total mass of the brake"),
        ParamSpec(
            "lift_sense",
            "1",
            -1,
            1,
            description="sense of rotation while lifting (and at T_R = 0): +1 energises "
            "the magnet lever's shoe, -1 the other; lowering turns the drum the other "
            "way",
        ),
    ],
    contact_specs(),
)

#: defaults for inputs a case may leave out
_CASE_DEFAULTS = dict(runout=0.0, ovality=0.0, actuator="magnet", phi_e=0.0, phi_o=0.0)


_CASES = CaseFile(DATA, SPECS, _CASE_DEFAULTS)


def brake_params() -> Params:
    """The brake's parameter set ``[brake]`` of ``data/tkt300.toml`` (SI)."""
    return _CASES.brake_params()


def case_names() -> list[str]:
    return _CASES.case_names()


def case(name: str, **changes) -> Params:
    """The parameters of one of paper B's cases (``table4``, ``fig10``, ...), SI."""
    return _CASES.case(name, **changes)


def alternative(name: str = "contact_si") -> dict:
    """Overrides of ``[alternatives.<name>]`` in ``data/tkt300.toml`` (SI values), e.g.
    ``case("fig11", **alternative())``: the other reading of paper B's contact stiffness."""
    raw = load(DATA).get("alternatives", {})
    if name not in raw:
        raise ParameterError("alternative", name, "", "one of " + ", ".join(raw))
    return dict(load_table(raw[name], SPECS, f"{DATA} [alternatives.{name}]").values)


# --- generated functions ----------------------------------------------------------
# built from the symbolic model on first use and kept on disk as source
# (brakelab.codegen.generated): a warm process neither derives nor imports sympy
@generated
def _generated():
    import sympy as sp

    from brakelab.symbolic import drum_brake as S
    from brakelab.symbolic import solver_functions as SF

    m = S.derive()
    y = list(S.Q) + list(S.U)
    args = y + [S.N_1, S.N_2, S.F_b] + list(S.PARAMS)
    Nv = sp.Matrix([S.N_1, S.N_2])
    acc = m.acc
    pen = sp.Matrix(m.penetration)
    rate = sp.Matrix(m.penetration_rate)
    out = dict(
        acc=numeric_function(
            acc,
            args,
            "drum_brake_acc",
            "Accelerations (phi'', theta_1'', theta_2'') of the drum brake.",
            "[rad/s**2] x 3",
        ),
        acc_jac=numeric_function(
            acc.jacobian(y),
            args,
            "drum_brake_acc_jac",
            "d(accelerations)/d(state) at fixed contact forces.",
            "3x6",
        ),
        acc_N=numeric_function(
            acc.jacobian(Nv), args, "drum_brake_acc_dN", "d(accelerations)/d(N_1, N_2).", "3x2"
        ),
        pen=numeric_function(
            pen,
            args,
            "drum_brake_penetration",
            "Penetrations p_1, p_2 of the linings into the drum.",
            "[m] x 2",
        ),
        rate=numeric_function(
            rate, args, "drum_brake_penetration_rate", "Penetration rates dp_i/dt.", "[m/s] x 2"
        ),
        pen_jac=numeric_function(pen.jacobian(y), args, "drum_brake_pen_jac", "dp/dy", "2x6"),
        rate_jac=numeric_function(rate.jacobian(y), args, "drum_brake_rate_jac", "dpdot/dy", "2x6"),
        friction=numeric_function(
            sp.Matrix(m.friction),
            args,
            "drum_brake_friction",
            "Friction forces on the shoes.",
            "[N] x 2",
        ),
        static=numeric_function(
            sp.Matrix(S.static_normal_forces(S.theta_1)),
            [S.theta_1] + list(S.PARAMS),
            "drum_brake_static_N",
            "Static normal forces (N_1, N_2) with both levers at theta_1.",
            "[N] x 2",
        ),
    )
    hs = SF
    cf = hs.contact_force()
    cargs = [hs.p, hs.pdot, hs.k, hs.n, hs.d_max, hs.p_max]
    out["contact"] = numeric_function(
        sp.Matrix([cf, sp.diff(cf, hs.p), sp.diff(cf, hs.pdot)]),
        cargs,
        "contact_eq17_with_derivatives",
        "Eq. (17) contact force and its derivatives.",
        "3",
    )
    bal = SF.step(S.t, SF.x0, SF.h0, SF.x1, SF.h1)
    out["step"] = numeric_function(bal, [S.t, SF.x0, SF.h0, SF.x1, SF.h1], "STEP", "STEP")
    return out


@generated
def _fused():
    """One scalar function for the right-hand side and one for its Jacobian.

    The expressions come from :func:`brakelab.symbolic.drum_brake.fused_rhs` (cached on
    disk); generated with ``modules="math"``: fast for the scalar calls of the integrator.
    """
    from brakelab.symbolic import drum_brake as S

    exprs, jac, args = S.fused_rhs()
    f = numeric_function(
        exprs,
        args,
        "drum_brake_rhs",
        "Accelerations and braking torque of the drum brake.",
        "4",
        modules="math",
    )
    jf = numeric_function(
        jac,
        args,
        "drum_brake_rhs_jac",
        "Jacobian d(accelerations)/d(state), row-major 3x6.",
        "18",
        modules="math",
    )
    return f, jf


def lever_properties(p) -> dict:
    """Mass, centre-of-mass height and inertia about the pivot of each lever assembly.

    Lever: slender rod of mass m_L, length L_L (I = m_L L_L**2 / 3); shoe: point mass
    m_sh at the pin height h_s; magnet (lever 1 only, actuator ``magnet``): m_M at h_M
    with its own I_M (parallel-axis theorem).
    """
    m_M = p["m_M"] if p["actuator"] == "magnet" else 0.0
    I_M = p["I_M"] if m_M > 0 else 0.0
    mL, L, ms, hs = p["m_L"], p["L_L"], p["m_sh"], p["h_s"]
    I0 = mL * L**2 / 3 + ms * hs**2
    m0 = mL + ms
    c0 = (mL * L / 2 + ms * hs) / m0
    m1 = m0 + m_M
    c1 = (m0 * c0 + m_M * p["h_M"]) / m1
    return dict(I_1=I0 + m_M * p["h_M"] ** 2 + I_M, I_2=I0, m_1=m1, m_2=m0, h_1c=c1, h_2c=c0)


def rise(p) -> float:
    """Time over which the balancing force is released [s]: magnet or thruster."""
    return p["rise_time"] if p["actuator"] == "magnet" else p["t_piston"]


def _sym_values(p, F_s0) -> list:
    lev = lever_properties(p)
    vals = dict(
        J=p["J"],
        I_1=lev["I_1"],
        I_2=lev["I_2"],
        m_1=lev["m_1"],
        m_2=lev["m_2"],
        h_1c=lev["h_1c"],
        h_2c=lev["h_2c"],
        g=p["g"],
        h_s=p["h_s"],
        H=p["H"],
        d_f=p["d_f"],
        k_s=p["k_s"],
        F_s0=F_s0,
        lam=p["gap"],
        R_d=p["R_d"],
        mu=p["mu"],
        T_R=p["T_R"],
        e_r=p["runout"],
        o_v=p["ovality"],
        phi_e=p["phi_e"],
        phi_o=p["phi_o"],
        v_eps=p["v_eps"],
        s_w=sense(p),
    )
    return [float(vals[name]) for name in _generated()["static"].args[1:]]  # S.PARAMS order


def sense(p) -> float:
    """Sense of rotation s_w of the symbolic model: ``lift_sense`` while lifting or at
    T_R = 0, its opposite while lowering (the hoist drum turns the other way)."""
    if abs(p["lift_sense"]) != 1:
        raise ParameterError("lift_sense", p["lift_sense"], "", "+1 or -1")
    s = float(p["lift_sense"])
    return s if p["T_R"] >= 0 else -s


def static_state(p) -> dict:
    """The spring preload F_s0 that gives the torque setting T_set, and the static forces.

    In equilibrium (levers at rest, omega > 0, balancing force gone) the lever
    moment balances give N_1, N_2 (linear in F_s0,
    :func:`brakelab.symbolic.drum_brake.static_normal_forces`);
    F_s0 is chosen so that mu R_d (N_1 + N_2) = T_set, Eq. (4) with the actual
    shoe forces, at the lever angle where each lining penetrates the drum by the
    static p = (N/k)**(1/n). ``eps`` is the spring's relaxation over the closing
    stroke relative to F_s0 (:mod:`brakelab.numeric.engagement`): with the balancing
    force at ``F_s0 (1 - S)`` the shoes carry ``N_static (S - eps) / (1 - eps)``.
    """
    G = _generated()["static"]
    th = p["gap"] / p["h_s"]
    Fs = 1.0
    target = p["T_set"] / (p["mu"] * p["R_d"])
    for _ in range(4):
        a = np.asarray(G(th, *_sym_values(p, 1.0)), float).ravel()
        b0 = np.asarray(G(th, *_sym_values(p, 0.0)), float).ravel()
        # N = F_s0 * (a - b0) + b0 (b0: the spring's k_s term at theta)
        Fs = (target - b0.sum()) / (a - b0).sum()
        N = Fs * (a - b0) + b0
        pst = (N.mean() / p["k"]) ** (1 / p["n"])
        th = (p["gap"] + pst) / p["h_s"]
    N = Fs * (a - b0) + b0
    return dict(
        F_s0=float(Fs),
        # the spring's relaxation at contact: N(S) = N_static (S - eps) / (1 - eps)
        eps=float(-b0.sum() / (Fs * (a - b0).sum())),
        N_static=N,
        F_static=p["mu"] * N,
        theta_c=th,
        T_static=float(p["mu"] * p["R_d"] * N.sum()),
    )


@dataclass
class DrumRun:
    """One simulation: time series (SI) and metrics."""

    t: np.ndarray
    y: np.ndarray  # phi, theta_1, theta_2, omega, Omega_1, Omega_2, W_f, W_R
    N: np.ndarray  # 2 x len(t)
    F_f: np.ndarray  # 2 x len(t)
    T_B: np.ndarray
    p_pen: np.ndarray  # 2 x len(t)
    params: Params
    static: dict
    metrics: dict = field(default_factory=dict)
    stopped: bool = False
    info: dict = field(default_factory=dict)


def _rhs_factory(p, F_s0):
    G = _generated()
    vals = _sym_values(p, F_s0)
    cp = (p["k"], p["n"], p["d_max"], p["p_max"])
    t_r = rise(p)
    step = G["step"]
    pen_f, rate_f = G["pen"], G["rate"]
    contact = G["contact"]
    TR = p["T_R"]

    def forces(t, y):
        a = (*y[:6], 0.0, 0.0, 0.0, *vals)
        pp = np.asarray(pen_f(*a), float).ravel()
        pr = np.asarray(rate_f(*a), float).ravel()
        with np.errstate(invalid="ignore"):
            c = np.asarray(contact(pp, pr, *cp), float).reshape(3, 2)
        Fb = F_s0 * (1.0 - float(step(t, 0.0, 0.0, t_r, 1.0)))  # Eq. (14): balancing force
        return c, Fb, pp, pr

    f_rhs, f_jac = _fused()
    extra = (*vals, *cp, t_r)

    def rhs(t, y):
        a0, a1, a2, TB = f_rhs(t, *y[:6], *extra)
        w = y[3]
        return np.array([y[3], y[4], y[5], a0, a1, a2, TB * w, -TR * w])

    Jm = np.zeros((8, 8))
    Jm[0, 3] = Jm[1, 4] = Jm[2, 5] = 1.0

    def jac(t, y):
        Jm[3:6, :6] = np.reshape(f_jac(t, *y[:6], *extra), (3, 6))
        return Jm.copy()

    return rhs, jac, forces


def simulate(
    p: Params,
    t_end: float | None = None,
    rtol: float = 1e-6,
    atol_scale: float = 1.0,
    n_out: int | None = None,
    method: str | None = None,
) -> DrumRun:
    """Simulate one braking of the drum brake with parameters ``p`` (see :data:`SPECS`).

    Parameters
    ----------
    p : Params
        Brake and case parameters, SI (e.g. :func:`case`).
    t_end : float, optional
        End time [s]; default: until the drum stops (at most 4 x the closed-form
        braking time plus the rise time).
    rtol, atol_scale : float
        Integrator tolerances (``atol_scale`` multiplies the per-state absolute
        tolerances); :func:`convergence` tightens both tenfold.
    method : str, optional
        ``"compiled"`` (default where numba is installed: the generated right-hand side
        and a Dormand-Prince 5(4) integrator compiled together,
        :mod:`brakelab.numeric.compiled`), or a scipy integrator: ``"LSODA"`` (the
        default without numba; switches to BDF when the contact makes the system stiff,
        analytic Jacobian) or ``"Radau"`` (implicit Runge-Kutta); the tests check that
        all give the same metrics.
    """
    for name in ("J", "omega", "mu", "T_R", "gap", "runout", "ovality", "T_set"):
        SPECS[name].check(p[name])
    if p["T_R"] < 0 and p["T_set"] <= -p["T_R"] and t_end is None:
        raise NoStopError(
            f"parameter T_set = {p['T_set']:g} N*m is not allowed while lowering "
            f"with T_R = {p['T_R']:g} N*m: the brake cannot stop the load "
            "(T_set must exceed |T_R|; or give --t-end)"
        )
    st = static_state(p)
    rhs, jac, _ = _rhs_factory(p, st["F_s0"])
    net = p["T_set"] + p["T_R"]
    t_guess = p["J"] * p["omega"] / net if net > 0 else 1.0
    T = brake_span(
        "drum",
        p["J"],
        p["omega"],
        p["T_set"],
        p["T_R"],
        rise(p),
        t_end,
        4 * t_guess + 2 * rise(p) + 0.2,
    )
    budget = RhsBudget(
        MAX_RHS["drum-brake"],
        "drum-brake",
        f"the contact is too stiff for this span (k = {p['k']:g} N/m**{p['n']:g}, "
        f"n = {p['n']:g}, k_s = {p['k_s']:g} N/m, d_max = {p['d_max']:g} "
        "N*s/m); soften it or shorten --t-end",
        T,
    )
    y0 = np.array([0.0, 0.0, 0.0, p["omega"], 0.0, 0.0, 0.0, 0.0])
    ang = 1e-9 / p["h_s"]
    atol = atol_scale * np.array([1e-7, ang, ang, 1e-6, 1e-5, 1e-5, 1e-3, 1e-3])

    w_stop = p["v_eps"] / p["R_d"]  # below the regularisation speed the linings stick
    if method is None:
        method = "compiled" if compiled.available() else "LSODA"
    if method == "compiled":
        t, y, stopped, info = _integrate_compiled(p, st["F_s0"], y0, T, rtol, atol, w_stop, budget)
    else:
        t, y, stopped, info = _integrate_scipy(
            budget.wrap(rhs), jac, y0, T, rtol, atol, w_stop, method
        )
    if n_out is not None and len(t) > n_out:
        keep = np.unique(np.linspace(0, len(t) - 1, n_out).astype(int))
        t, y = t[keep], y[:, keep]
    vals = _sym_values(p, st["F_s0"])
    pen, N, F_f, T_B = _outputs(p, vals, y)
    located = _located(p, t, y, N, F_f, T_B, rhs, vals)
    run = DrumRun(
        t,
        y,
        N,
        F_f,
        T_B,
        pen,
        p,
        st,
        stopped=stopped,
        info=info,
    )
    run.metrics = metrics(run, located)
    return run


def _outputs(p, vals, y):
    """The penetrations [m], normal and friction forces [N] of both shoes (2 x points) and
    the braking torque [N*m] at the states ``y`` (states x points)."""
    G = _generated()
    z = np.zeros_like(y[0])
    a = (*y[:6], z, z, z, *vals)
    pen = np.asarray(G["pen"](*a), float).reshape(2, -1)
    prt = np.asarray(G["rate"](*a), float).reshape(2, -1)
    with np.errstate(invalid="ignore"):  # both shoes in one call of Eq. (17)
        N = np.asarray(
            G["contact"](pen.ravel(), prt.ravel(), p["k"], p["n"], p["d_max"], p["p_max"])[0], float
        ).reshape(2, -1)
    w = y[3]
    reg = w * p["R_d"] / np.sqrt((w * p["R_d"]) ** 2 + p["v_eps"] ** 2)
    F_f = p["mu"] * N * reg
    return pen, N, F_f, p["R_d"] * F_f.sum(axis=0)


def _located(p, t, y, N, F_f, T_B, rhs, vals) -> dict:
    """The friction peaks, the torque peak and the first contacts located on the
    solution's interpolant (:class:`~brakelab.numeric.brake_common.Interpolant`), the
    same on every solver path; the forces at many points of it at once (:func:`_outputs`)."""
    return located_metrics(
        Interpolant(t, y, rhs), N, F_f, T_B, lambda tt, yy: _outputs(p, vals, yy)[1:]
    )


def _integrate_compiled(p, F_s0, y0, T, rtol, atol, w_stop, budget):
    """The compiled path (:mod:`brakelab.numeric.compiled`): states x steps, stop flag."""
    extra = (*_sym_values(p, F_s0), p["k"], p["n"], p["d_max"], p["p_max"], rise(p))
    with np.errstate(all="ignore"):
        t, y, status, nfev = compiled.integrate(
            _fused()[0],
            3,
            extra,
            p["T_R"],
            y0,
            T,
            rtol,
            atol,
            0.01,
            3,
            w_stop,
            max_steps=budget.steps(),
        )
    if status == -2:
        budget.spent(float(t[-1]))
    if status < 0 or not np.isfinite(y).all():
        raise SolverError(
            f"drum-brake integration failed: {compiled.STATUS.get(status)}; "
            "check the parameters (contact stiffness, gap, forces)"
        )
    return t, y, status == 1, dict(nfev=int(nfev), njev=0, steps=len(t), method="compiled")


def _integrate_scipy(rhs, jac, y0, T, rtol, atol, w_stop, method):
    """scipy's ``solve_ivp`` with the stop event: states x steps, stop flag."""

    def stop(t, y):
        return y[3] - w_stop

    stop.terminal = True
    stop.direction = -1
    try:
        with np.errstate(over="raise"):
            sol = solve_ivp(
                rhs,
                (0.0, T),
                y0,
                method=method,
                jac=jac,
                rtol=rtol,
                atol=atol,
                events=stop,
                dense_output=False,
                max_step=0.01,
            )
    except FloatingPointError:
        raise SolverError(
            "drum-brake integration overflowed; check the parameters "
            "(contact stiffness, gap, forces)"
        ) from None
    if sol.status < 0:
        raise SolverError(f"drum-brake integration failed: {sol.message}")
    return (
        sol.t,
        sol.y,
        bool(sol.t_events[0].size),
        dict(nfev=sol.nfev, njev=sol.njev, steps=len(sol.t), method=method),
    )


def metrics(run: DrumRun, located: dict | None = None) -> dict:
    """Braking time, steady torque, dynamic coefficients and the energy audit.

    - ``braking_time`` [s]: paper B's t_B, the interval during which the braking
      torque acts (Fig. 1, Eq. (2)): from the first lining-drum contact
      (``t_contact``, the onset of T_B) to the instant the sliding speed omega R_d
      falls to the regularisation speed v_eps (then the linings stick); None if
      the drum does not stop. The same definition for every case;
    - ``t_stop`` [s]: that stop instant, counted from the release (t = 0);
    - ``T_B_steady`` [N*m]: mean braking torque over the second half of the
      interval from full spring force (rise time after first contact) to the stop;
    - ``Kd``: per shoe, max friction force / static friction force mu N_i,static
      (paper B: "ratio of the maximum dynamic friction force to the static friction
      force"); ``Kd_max`` the larger; ``Kd_torque`` the same for T_B. The maxima and
      the first contact are located on the solution's interpolant (``located``, from
      :func:`simulate`), not read off the output points;
    - ``energy_residual`` [-]: (1/2 J w0**2 + W_R - W_f - 1/2 J w**2) / (1/2 J w0**2 + |W_R|).
    """
    p = run.params
    t, y = run.t, run.y
    e = engagement_metrics(
        t, run.N, run.T_B, run.F_f, run.static["F_static"], run.stopped, rise(p), located
    )
    t_stop, t_c, tb, T_ss, Kd = (
        e[k] for k in ("t_stop", "t_contact", "braking_time", "T_B_steady", "Kd")
    )
    E0 = 0.5 * p["J"] * p["omega"] ** 2
    W_f, W_R = float(y[6, -1]), float(y[7, -1])
    E1 = 0.5 * p["J"] * float(y[3, -1]) ** 2
    res = (E0 + W_R - W_f - E1) / (E0 + abs(W_R))
    return dict(
        braking_time=tb,
        t_stop=t_stop,
        T_B_steady=T_ss,
        Kd=Kd,
        Kd_max=max(Kd.values()),
        Kd_torque=float(
            (run.T_B.max() if located is None else located["T_B_max"]) / run.static["T_static"]
        ),
        shaft_force_peak=float(np.hypot(run.F_f[1] - run.F_f[0], run.N[0] - run.N[1]).max()),
        energy_residual=float(res),
        t_contact=t_c,
        T_B_static=run.static["T_static"],
        N_mean_steady=T_ss / (p["mu"] * 2 * p["R_d"]),
    )


def convergence(p: Params, **kw) -> dict:
    """Metrics at the default and at tenfold tighter tolerances, and the largest change
    (:meth:`brakelab.numeric.protocol.Model.convergence`)."""
    return MODEL.convergence(p, **kw)


def check_physics(p) -> None:
    """The drum-brake's own check (:attr:`brakelab.numeric.protocol.Model.check_physics`):
    J_drum <= J, omega above the sticking speed, lift_sense +-1, a spring that presses both shoes
    onto the drum; ParameterError naming the parameter the user gave."""
    V.at_most(p, "J_drum", "J", "kg*m**2", "the drum is part of the reduced inertia")
    w_stick = p["v_eps"] / p["R_d"]
    if not p["omega"] > w_stick:
        raise ParameterError(
            "omega",
            f"{p['omega']:g}",
            "rad/s",
            f"must be > v_eps/R_d = {w_stick:g} rad/s (below it the linings stick at once)",
        )
    if abs(p["lift_sense"]) != 1:
        raise ParameterError("lift_sense", p["lift_sense"], "", "+1 or -1")
    st = static_state(p)
    N = [float(x) for x in st["N_static"]]
    ok = all(math.isfinite(x) for x in (st["F_s0"], st["eps"], *N))
    if not ok or min(N) <= 0 or st["F_s0"] <= 0 or not 0 <= st["eps"] < 1:
        n = V.given(p, ("d_f", "h_s", "H", "k_s", "T_set"))
        u = {"T_set": "N*m", "k_s": "N/m"}.get(n, "m")
        raise ParameterError(
            n,
            f"{p[n]:g}",
            u,
            f"with d_f = {p['d_f']:g} m, h_s = {p['h_s']:g} m, H = {p['H']:g} m, "
            f"k_s = {p['k_s']:g} N/m the spring does not press both shoes onto the drum "
            f"(static N_1 = {N[0]:.4g} N, N_2 = {N[1]:.4g} N, preload "
            f"{st['F_s0']:.4g} N, relaxation {st['eps']:.3g} of it): a brake that "
            "cannot hold",
        )


# --- the model protocol (brakelab.numeric.protocol) -----------------------------------
def columns(run: DrumRun) -> dict:
    """The CLI's time series of a run: t, phi, omega, T_B, N_1, F_1, N_2, F_2, F_shaft (SI)."""
    return run_columns(
        run.t,
        run.y[0],
        run.y[3],
        run.T_B,
        run.N,
        run.F_f,
        F_shaft=np.hypot(run.F_f[1] - run.F_f[0], run.N[0] - run.N[1]),
    )


#: the two-lever drum brake on the model protocol. The CLI solves with scipy's LSODA: one
#: solve per process, and loading numba and the compiled code costs more than it saves.
#: Instants (first contact, t_B) agree with the compiled path to 1e-5, K_d to 5e-3:
#: peaks and contacts are located on the interpolant, what is left is each path's
#: integration error at rtol 1e-6 (tests/test_compiled.py, AGREE)
MODEL = Model(
    name="drum-brake",
    summary="TKT-300 drum brake (--set actuator=thruster: TKTG-300M); defaults: Table 4 inputs",
    specs=SPECS,
    case="table4",
    cases=case_names,
    load=case,
    solver=simulate,
    metrics=RIGID_METRICS,
    columns=columns,
    check_physics=check_physics,
    static_state=static_state,
    options={"method": "LSODA"},
)
MODELS = (MODEL,)


# --- the braking impulse: what a braking time says about the first contact ----------
def required_contact(p, T_s: float, t_B: float, half_unit: float = 0.0) -> dict:
    """First-contact instants [s] that a braking time ``t_B`` (counted from the contact)
    requires of any rigid-lever model of this brake, by identity (E2) of
    :mod:`brakelab.numeric.engagement`.

    ``T_s`` is the steady torque [N*m] the result comes with, ``half_unit`` [s] half the
    last printed digit of ``t_B``. The spring's relaxation ``eps`` is this model's (the
    drawing's spring travel, paper B's k_s); it enters only through ``eps t_c``.
    Returns ``{"release": (lo, mid, hi), "contact": (...)}`` for the reaction torque
    acting from the release or from the first contact only; ``eps``.
    """
    eps = static_state(p)["eps"]
    out = {"eps": eps}
    for reading in ("release", "contact"):
        c = [
            E.contact_for_braking_time(
                p["J"], p["omega"], T_s, p["T_R"], rise(p), t_B + d, reading, eps=eps
            )
            for d in (half_unit, 0.0, -half_unit)
        ]
        out[reading] = tuple(c)
    return out


@results  # a sweep: kept on disk by its inputs' hash (brakelab.cache.results)
def first_contacts(p, m_L=(1.0, 2.0, 5.0, 8.0), h_M=(0.05, 0.10, 0.30, 0.50)) -> np.ndarray:
    """This model's first lining contact [s after the release] over a grid of the two
    identified lever values (rows m_L [kg], columns h_M [m]); the levers fly on the spring
    alone until then, so J, T_R and mu do not enter."""
    out = np.empty((len(m_L), len(h_M)))
    for i, a in enumerate(m_L):
        for j, b in enumerate(h_M):
            r = simulate(p.replace(m_L=float(a), h_M=float(b)), t_end=0.12)
            out[i, j] = r.metrics["t_contact"]
    return out
