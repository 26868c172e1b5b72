"""The TKT-300 with paper B's multibody elements: simulation, energy audit, the Kane cross-check.

The equations come from :mod:`brakelab.symbolic.drum_brake_mbs` (Lagrange): shoes on
steel bushings, Eq. (17) contact at ``n_c`` points over the lining's wrap, the
armature as a body released by the decay of the magnet's pull (or, as an
alternative, the STEP balancing force of Fig. 6), gravity on every body. They are
generated with :func:`brakelab.codegen.numeric_function` with their Jacobian (kept on
disk as importable source: a warm process imports no sympy) and integrated on the
compiled path (:mod:`brakelab.numeric.compiled`: the fused right-hand side and a
Dormand-Prince 5(4) pair in machine code by numba, the stop located inside the step,
the output forces evaluated there too; the default where numba is installed), or by
scipy (``method="LSODA"``, ``"Radau"``, ``"auto"``); ``tests/test_drum_mbs.py`` checks
that they agree.

The stop: while the drum slides the friction is Coulomb's ``mu N`` (``stop="stick"``);
the run ends when the drum's speed reaches zero, and the drum is *held* if static
friction can carry the load, ``mu_s R_d sum N >= |T_R|`` (Karnopp's stick condition).
``stop="regularized"`` is the two-lever model's reading: friction
``mu N v / sqrt(v**2 + v_eps**2)``, the run ends at ``v = v_eps``.

Every run carries an energy balance over all bodies (kinetic and potential energy of
drum, levers, shoes, armature, spring, bushings and push rod, against the integrated
power of the contacts, the friction, ``T_R`` and the release force) and
:func:`convergence` repeats it with tolerances tightened tenfold. That power is built
from the same expressions as the generalized forces, so the balance checks the
integrator, not the forces; :mod:`brakelab.numeric.energy_audit` is the audit written
apart from the equations of motion, which catches a wrong force.

The variant of the model is chosen by four parameters: ``bushings`` ("on"/"off"),
``n_c`` (contact points per lining), ``release`` ("armature"/"step"), ``stop``
("stick"/"regularized"); the ablation of :mod:`brakelab.reproduction.drum_mbs_ablation`
walks from the two-lever model (off, 1, step, regularized) to the full one.

The CLI's ``drum-brake-mbs`` (:data:`MODEL`) is an object of the model protocol
(:mod:`brakelab.numeric.protocol`).

Paper B: "3-D computer research and comparative analysis of dynamic aspects of drum
brakes and caliper disc brakes" (crane hoisting mechanisms; SolidWorks Motion with the
ADAMS solver); the copy the project works from gives no authors, journal or DOI.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from brakelab.codegen import generated, numeric_function
from brakelab.data import load
from brakelab.errors import NoStopError, ParameterError, SolverError
from brakelab.numeric import compiled
from brakelab.numeric import drum_brake as D2
from brakelab.numeric.brake_common import (
    MULTIBODY_CONVERGENCE,
    MULTIBODY_METRICS,
    Interpolant,
    compiled_mbs_run,
    engagement_metrics,
    layered_case,
    located_metrics,
    run_columns,
    scipy_rhs_jac,
    spec_table,
)
from brakelab.numeric.budget import MAX_RHS, RhsBudget, brake_span
from brakelab.numeric.protocol import Model
from brakelab.params import Params, ParamSpec, load_table


def _symbolic():
    """The symbolic model (imported where it is used: a warm process loads the generated
    functions and never imports sympy)."""
    from brakelab.symbolic import drum_brake_mbs

    return drum_brake_mbs


DATA = D2.DATA

#: the two-lever model's parameters and the new elements' (SI units)
SPECS: dict[str, ParamSpec] = spec_table(
    list(D2.SPECS.values()),
    [
        ParamSpec("d_p", "m", 1e-3, 0.2, description="diameter of the shoe pin (bushing)"),
        ParamSpec("L_p", "m", 1e-3, 0.5, description="span of the shoe pin between lever cheeks"),
        ParamSpec("E_st", "Pa", 1e9, 1e12, description="Young's modulus of steel"),
        ParamSpec("G_st", "Pa", 1e9, 1e12, description="shear modulus of steel"),
        ParamSpec("kappa_s", "1", 0.1, 1.0, description="shear coefficient of the pin section"),
        ParamSpec("n_c", "1", 1, 15, description="contact points over one lining's wrap"),
        ParamSpec("mu_s", "1", 0.05, 1.0, description="static friction coefficient (the stop)"),
        ParamSpec("m_a", "kg", 0.01, 100, description="armature inertia reduced to the push rod"),
        ParamSpec(
            "sigma_T",
            "1",
            0.01,
            1.0,
            description="share of the thruster piston's descent that closes the gap",
        ),
        ParamSpec(
            "bushings",
            "",
            choices=("on", "off"),
            description="on: shoes on steel bushings; off: fused to the levers",
        ),
        ParamSpec(
            "release",
            "",
            choices=("armature", "step", "piston"),
            description="armature: the magnet's pull decays and the armature moves; "
            "step: the balancing force of Fig. 6 decays at the lever tops; piston: the "
            "thruster's piston descends at constant speed over t_piston (TKTG-300M)",
        ),
        ParamSpec(
            "stop",
            "",
            choices=("stick", "regularized"),
            description="stick: Coulomb friction, run ends when the drum is held; "
            "regularized: v/sqrt(v**2+v_eps**2), run ends at v_eps",
        ),
    ],
)

_DEFAULTS = dict(bushings="on", release="armature", stop="stick")
#: the variant of the two-lever model, and the elements added one at a time
BASE_VARIANT = dict(bushings="off", n_c=1.0, release="step", stop="regularized")


@functools.cache
def _mbs_table() -> Params:
    raw = load(DATA)["mbs"]
    return load_table(raw, SPECS, f"{DATA} [mbs]")


def case(name: str, **changes) -> Params:
    """Paper B's case ``name`` (``data/tkt300.toml`` [cases]) with [brake], then [mbs], SI."""
    return layered_case(D2.case(name), _mbs_table(), _DEFAULTS, SPECS, "drum-brake-mbs", **changes)


def variant(p) -> tuple:
    """(bushings, n_c, armature) of the symbolic model for parameters ``p``."""
    n = p["n_c"]
    if n != int(n):
        raise ParameterError("n_c", n, "", "a whole number 1-15")
    return (p["bushings"] == "on", int(n), p["release"] == "armature")


# --- generated functions -----------------------------------------------------------
# built from the symbolic model on first use and kept on disk as importable source
# (brakelab.codegen.generated), keyed by the derivation's hash
@generated
def _stiffness_functions():
    S = _symbolic()
    a = [S.d_p, S.L_p, S.E_st, S.G_st, S.kappa_s]
    return (
        numeric_function(S.pin_stiffness(), a, "k_bushing", "Bushing stiffness (pin).", "[N/m]"),
    )


def bushing_stiffness(p) -> float:
    """k_b [N/m] of the steel shoe pin (:func:`brakelab.symbolic.drum_brake_mbs.pin_stiffness`)."""
    return float(_stiffness_functions()[0](p["d_p"], p["L_p"], p["E_st"], p["G_st"], p["kappa_s"]))


class _Generated(dict):
    """A variant's generated functions; ``jac`` is built (or loaded) on first use: the
    compiled explicit path never asks for it, and deriving it is half a cold variant's
    symbolic work."""

    def __missing__(self, key):
        if key != "jac":
            raise KeyError(key)
        self["jac"] = _generated_jac(*self["variant"])["jac"]
        return self["jac"]


def _generated(var: tuple, piston: bool = False) -> dict:
    """The generated functions of a variant ``(bushings, n_c, armature)`` (and the piston
    law): ``rhs`` (accelerations, T_B, power, shoe friction and normal forces), ``jac``
    (built on first use), ``energy``, ``static``, ``static_jac``, ``nq``, ``params`` (the
    constants' names in their order), ``q_names``."""
    key = (tuple(var), bool(piston))
    return _Generated(_generated_variant(*key), variant=key)


def _variant_name(var: tuple, piston: bool) -> str:
    name = "drum_mbs_{}_{}_{}".format("b" if var[0] else "f", var[1], "a" if var[2] else "s")
    return name + ("_piston" if piston else "")


@generated
def _generated_jac(var: tuple, piston: bool) -> dict:
    S = _symbolic()
    _, jac, args, nq = S.fused(*var, piston)
    jf = numeric_function(
        jac,
        args,
        _variant_name(var, piston) + "_jac",
        "Jacobian of the accelerations over (q, u), row-major.",
        f"{nq * 2 * nq}",
        modules="math",
    )
    return dict(jac=jf)


@generated
def _generated_variant(var: tuple, piston: bool) -> dict:
    S = _symbolic()
    outs, args, nq = S.fused_rhs(*var, piston)
    name = _variant_name(var, piston)
    f = numeric_function(
        outs,
        args,
        name + "_rhs",
        "Accelerations, T_B, power of the non-potential forces, shoe friction and normal "
        "forces of the TKT-300 multibody model.",
        f"{nq} accelerations, T_B [N*m], P [W], F_f1, F_f2, N_1, N_2 [N]",
        modules="math",
    )
    E, eargs = S.energy_function(*var)
    ef = numeric_function(E, eargs, name + "_energy", "Kinetic + potential energy.", "[J]")
    res, sj, sargs, _ = S.static_equations(*var)
    sf = numeric_function(
        res, sargs, name + "_static", "Static residuals.", f"{nq - 1}", modules="math"
    )
    sjf = numeric_function(sj, sargs, name + "_static_jac", "Their Jacobian.", "", modules="math")
    return dict(
        rhs=f,
        energy=ef,
        static=sf,
        static_jac=sjf,
        nq=nq,
        params=tuple(s.name for s in S.PARAMS),
        q_names=tuple(s.name for s in S.derive(*var).q),
    )


def lever_properties(p) -> dict:
    """Mass, centre-of-mass height and inertia about the pivot of each lever without its
    shoe (the shoe is a body of its own): lever a slender rod m_L, L_L; the magnet
    (lever 1, actuator ``magnet``) m_M at h_M with its own I_M."""
    m_M = p["m_M"] if p["actuator"] == "magnet" else 0.0
    I_M = p["I_M"] if m_M > 0 else 0.0
    mL, L = p["m_L"], p["L_L"]
    I0 = mL * L**2 / 3
    m1 = mL + m_M
    return dict(
        I_L1=I0 + m_M * p["h_M"] ** 2 + I_M,
        I_L2=I0,
        m_L1=m1,
        m_L2=mL,
        h_L1=(mL * L / 2 + m_M * p["h_M"]) / m1,
        h_L2=L / 2,
    )


def _values(p, F_s0: float, stick: bool, names: tuple | None = None) -> list:
    """The constants of the generated functions, in their order (``names``: a generated
    set's ``params``; default the symbolic model's)."""
    lev = lever_properties(p)
    vals = dict(
        J=p["J"],
        **lev,
        m_sh=p["m_sh"],
        m_a=p["m_a"],
        g=p["g"],
        h_s=p["h_s"],
        H=p["H"],
        d_f=p["d_f"],
        k_s=p["k_s"],
        F_s0=F_s0,
        k_b=bushing_stiffness(p),
        lam=p["gap"],
        R_d=p["R_d"],
        beta_w=p["wrap"],
        mu=p["mu"],
        T_R=p["T_R"],
        e_r=p["runout"],
        o_v=p["ovality"],
        phi_e=p["phi_e"],
        phi_o=p["phi_o"],
        v_eps=0.0 if stick else p["v_eps"],
        s_w=D2.sense(p),
    )
    if names is None:
        names = tuple(s.name for s in _symbolic().PARAMS)
    return [float(vals[n]) for n in names]


def _contact(p) -> tuple:
    return (p["k"], p["n"], p["d_max"], p["p_max"], D2.rise(p))


def _piston(p) -> bool:
    return p["release"] == "piston"


def _piston_args(p, st) -> tuple:
    """(k_p, c_T) of the piston law: the link as stiff as a shoe pin; the piston's full
    descent closes the lever tops by the static contact's closing over ``sigma_T``."""
    if not _piston(p):
        return ()
    th1, th2 = st["q_static"][0], st["q_static"][1]
    c_c = p["H"] * (np.sin(th1) + np.sin(th2))
    return (bushing_stiffness(p), float(c_c / p["sigma_T"]))


def static_state(p) -> dict:
    """The spring preload F_s0 giving the torque setting T_set, and the static forces.

    Every body but the drum in equilibrium (the release complete, the drum sliding,
    gravity on), Eq. (17) without damping at each contact point; F_s0 such that
    mu R_d (N_1 + N_2) = T_set (Eq. (4) with the actual shoe forces), by the secant
    method (N is nearly linear in F_s0).
    """
    var = variant(p)
    G = _generated(var)
    nq = G["nq"]
    kk, nn = p["k"], p["n"]
    target = p["T_set"] / (p["mu"] * p["R_d"])

    def solve(Fs, x0):
        vals = _values(p, Fs, True, G["params"])

        def f(x):
            return G["static"](*x, 0.0, *vals, kk, nn)

        def fj(x):
            return np.reshape(G["static_jac"](*x, 0.0, *vals, kk, nn), (nq - 1, nq - 1))

        with np.errstate(invalid="ignore"):
            x, info, ier, msg = fsolve(f, x0, fprime=fj, full_output=True, xtol=1e-13)
        if ier != 1 and np.max(np.abs(f(x))) > 1e-6 * Fs:
            raise SolverError(f"drum-brake-mbs static state not found: {msg}")
        u = np.zeros(nq)
        u[0] = 1e-12  # a sliding drum; its speed enters only the contact damping
        with np.errstate(invalid="ignore"):  # k p**n of a contact point not touching
            st = G["rhs"](0.0, 0.0, *x, *u, *vals, *_contact(p))
        # outs: nq accelerations, T_B, P, F_f1, F_f2, N_1, N_2 (at omega = 0 the friction
        # sign is that of the sliding drum: recompute from N)
        N = np.array(st[nq + 4 : nq + 6], float)
        return x, N

    x0 = np.zeros(nq - 1)
    p_est = (target / 2 / kk) ** (1 / nn)  # static penetration at the target force
    x0[0] = x0[1] = (p["gap"] + p_est) / p["h_s"]
    if var[0]:  # shoes at their pins
        x0[2] = x0[4] = p["gap"] + p_est
    F_a, F_b_ = 1000.0, 3000.0
    xa, Na = solve(F_a, x0)
    xb, Nb = solve(F_b_, xa)
    for _ in range(30):
        sa, sb = Na.sum() - target, Nb.sum() - target
        if abs(sb) < 1e-10 * target:
            break
        F_n = F_b_ - sb * (F_b_ - F_a) / (sb - sa)
        F_a, xa, Na = F_b_, xb, Nb
        F_b_ = F_n
        xb, Nb = solve(F_b_, xb)
    return dict(
        F_s0=float(F_b_),
        q_static=xb,
        N_static=Nb,
        F_static=p["mu"] * Nb,
        T_static=float(p["mu"] * p["R_d"] * Nb.sum()),
        theta_c=float(xb[0]),
    )


def _initial_state(p, F_s0, G, vals, extra_args=()) -> np.ndarray:
    """Released equilibrium at t = 0 (spring held, no contact): shoes sag on their
    bushings by their weight, the levers' weight moments balanced."""
    nq = G["nq"]
    cp = (*_contact(p), *extra_args)

    u = np.zeros(nq)
    u[0] = p["omega"]

    def f(x):
        y = np.concatenate([[0.0], x, u])
        return np.asarray(G["rhs"](0.0, *y, *vals, *cp)[1:nq], float)

    def fj(x):  # central differences: f is linear in the sags (exact to rounding)
        h = 1e-6 * np.maximum(np.abs(x), 1e-6)
        cols = []
        for j in range(nq - 1):
            e = np.zeros(nq - 1)
            e[j] = h[j]
            cols.append((f(x + e) - f(x - e)) / (2 * h[j]))
        return np.column_stack(cols)

    x = np.zeros(nq - 1)
    with np.errstate(invalid="ignore"):
        for _ in range(3):  # Newton: the sag on the bushings is linear in the loads
            # least squares: without gravity the levers' block is singular (the spring
            # alone cannot tell the two levers apart); the minimum-norm step keeps them at 0
            x = x - np.linalg.lstsq(fj(x), f(x), rcond=None)[0]
    y0 = np.concatenate([[0.0], x, np.zeros(nq)])
    y0[nq] = p["omega"]
    return y0


@dataclass
class MBSRun:
    """One simulation: time series (SI) and metrics."""

    t: np.ndarray
    y: np.ndarray  # q, u, W (work of the non-potential forces)
    N: np.ndarray  # 2 x len(t): normal force on each shoe (sum over its points)
    F_f: np.ndarray  # 2 x len(t): friction force on each shoe
    T_B: np.ndarray
    params: Params
    static: dict
    q_names: tuple
    metrics: dict = field(default_factory=dict)
    stopped: bool = False
    held: bool | None = None
    info: dict = field(default_factory=dict)


def simulate(
    p: Params,
    t_end: float | None = None,
    rtol: float = 1e-6,
    atol_scale: float = 1.0,
    n_out: int | None = None,
    method: str | None = None,
) -> MBSRun:
    """Simulate one braking with parameters ``p`` (see :data:`SPECS`, :func:`case`).

    ``t_end`` [s]: default until the drum stops (at most 4 x the closed-form braking time
    plus twice the rise time). ``rtol``, ``atol_scale``: tolerances (:func:`convergence`
    tightens both tenfold). ``method``: ``None`` (default): ``"compiled"`` where numba is
    installed (:mod:`brakelab.numeric.compiled`; its metrics within 1e-3 of a run at
    1000x tighter tolerances), else ``"auto"``; scipy's ``"LSODA"``, ``"Radau"`` or
    ``"auto"``: LSODA for runs shorter than 0.5 s of braking, Radau for longer ones.
    LSODA stays in its non-stiff mode with the shoes' bushing modes (about 1.5 kHz) and
    takes about ten times Radau's steps per second of braking, each cheaper; which is
    faster depends on the span (benchmarks/bench_models.py measures both). The two
    agree on the metrics within 0.2 % (tests).
    """
    for name in ("J", "omega", "mu", "T_R", "gap", "runout", "ovality", "T_set", "n_c", "m_a"):
        SPECS[name].check(p[name])
    for name in ("bushings", "release", "stop", "actuator"):
        SPECS[name].check(p[name])
    if p["T_R"] < 0 and p["T_set"] <= -p["T_R"] and t_end is None:
        raise NoStopError(
            f"parameter T_set = {p['T_set']:g} N*m is not allowed while lowering "
            f"with T_R = {p['T_R']:g} N*m: the brake cannot stop the load "
            "(T_set must exceed |T_R|; or give --t-end)"
        )
    if _piston(p) and p["actuator"] != "thruster":
        raise ParameterError(
            "release", "piston", "", "the thruster's law: give actuator=thruster with it"
        )
    var = variant(p)
    G = _generated(var, _piston(p))
    nq = G["nq"]
    stick = p["stop"] == "stick"
    st = static_state(p)
    vals = _values(p, st["F_s0"], stick, G["params"])
    pa = _piston_args(p, st)
    cp = (*_contact(p), *pa)
    extra = (*vals, *cp)

    net = p["T_set"] + p["T_R"]
    t_guess = p["J"] * p["omega"] / net if net > 0 else 1.0
    T = brake_span(
        "drum",
        p["J"],
        p["omega"],
        p["T_set"],
        p["T_R"],
        D2.rise(p),
        t_end,
        4 * t_guess + 2 * D2.rise(p) + 0.2,
    )
    if method is None:
        method = "compiled" if compiled.available() else "auto"
    budget = RhsBudget(
        MAX_RHS["drum-brake-mbs-compiled" if method == "compiled" else "drum-brake-mbs"],
        "drum-brake-mbs",
        f"the contact or the bushings are too stiff for this span (k = "
        f"{p['k']:g} N/m**{p['n']:g}, k_s = {p['k_s']:g} N/m); soften them or "
        "shorten --t-end",
        T,
    )
    if method == "auto":
        expected = t_end if t_end is not None else t_guess + D2.rise(p)
        method = "LSODA" if expected < 0.5 else "Radau"
    y0 = np.concatenate([_initial_state(p, st["F_s0"], G, vals, pa), [0.0]])
    ang = 1e-9 / p["h_s"]
    atol_q = [1e-7, ang, ang] + [1e-9] * (nq - 3)
    atol_u = [1e-6, 1e-5, 1e-5] + [1e-5] * (nq - 3)
    atol = atol_scale * np.array(atol_q + atol_u + [1e-3])
    w_stop = 0.0 if stick else p["v_eps"] / p["R_d"]

    def stop(t, y):
        return y[nq] - w_stop

    stop.terminal = True
    stop.direction = -1
    if method == "compiled":
        t, y, stopped, outs, info = compiled_mbs_run(
            G, extra, y0, T, rtol, atol, w_stop, budget, "drum-brake-mbs", n_out
        )
    else:
        f_rhs = G["rhs"]
        rhs, jac = scipy_rhs_jac(f_rhs, G["jac"], nq, extra)
        t, y, stopped, outs, info = _integrate_scipy(
            budget.wrap(rhs), jac, y0, T, rtol, atol, stop, method, n_out, f_rhs, extra, nq
        )
    T_B = outs[:, nq]
    F_f = outs[:, nq + 2 : nq + 4].T
    N = outs[:, nq + 4 : nq + 6].T
    if stick:  # at omega = 0 the Coulomb sign is undefined: the friction of the sliding drum
        F_f = p["mu"] * N
        T_B = p["R_d"] * F_f.sum(axis=0)
    held = None
    if stopped:
        held = bool(p["mu_s"] * p["R_d"] * N[:, -1].sum() >= abs(p["T_R"]))
    located = _located(p, t, y, N, F_f, T_B, G, extra, stick, method == "compiled")
    run = MBSRun(
        t,
        y,
        N,
        F_f,
        T_B,
        p,
        st,
        G["q_names"],
        stopped=stopped,
        held=held,
        info=info,
    )
    run.metrics = metrics(run, G, vals, located)
    return run


def _located(p, t, y, N, F_f, T_B, G, extra, stick: bool, machine: bool) -> dict:
    """Friction and torque peaks and first contacts on the solution's interpolant
    (:class:`~brakelab.numeric.brake_common.Interpolant`), the same on every path; the
    outputs at many points of it at once (with ``machine``, a run on the compiled path,
    by its compiled outputs; else point by point)."""
    nq = G["nq"]
    f_rhs = G["rhs"]
    rhs, _ = scipy_rhs_jac(f_rhs, None, nq, extra)
    mu, R = p["mu"], p["R_d"]
    P = np.asarray(extra, float)
    out_f = compiled.outputs_function(f_rhs, nq, len(extra), nq + 1, nq + 6) if machine else None

    def outs(tt, yy):
        if out_f is not None:
            return out_f(np.ascontiguousarray(tt), np.ascontiguousarray(yy), P)
        yl = yy[: 2 * nq].copy()
        yl[nq] = np.where(yl[nq] <= 0.0, 1e-150, yl[nq])
        return np.array(
            [f_rhs(a, *b, *extra) for a, b in zip(tt.tolist(), yl.T.tolist(), strict=True)]
        )

    def fields(tt, yy):
        with np.errstate(invalid="ignore"):
            o = outs(tt, yy)
        n = o[:, nq + 4 : nq + 6].T
        if stick:
            f = mu * n
            return n, f, R * f.sum(axis=0)
        return n, o[:, nq + 2 : nq + 4].T, o[:, nq]

    return located_metrics(Interpolant(t, y, rhs), N, F_f, T_B, fields)


def _integrate_scipy(rhs, jac, y0, T, rtol, atol, stop, method, n_out, f_rhs, extra, nq):
    """scipy's ``solve_ivp`` with the stop event; the outputs evaluated point by point."""
    try:
        with np.errstate(over="raise", invalid="ignore"):
            sol = solve_ivp(
                rhs,
                (0.0, T),
                y0,
                method=method,
                jac=jac,
                rtol=rtol,
                atol=atol,
                events=stop,
                max_step=0.01,
            )
    except (FloatingPointError, OverflowError, ValueError):
        raise SolverError(
            "drum-brake-mbs integration overflowed; check the parameters "
            "(contact stiffness, gap, forces)"
        ) from None
    if sol.status < 0:
        raise SolverError(f"drum-brake-mbs integration failed: {sol.message}")
    t, y = sol.t, sol.y
    if n_out is not None and len(t) > n_out:
        keep = np.unique(np.linspace(0, len(t) - 1, n_out).astype(int))
        t, y = t[keep], y[:, keep]
    yo = y[: 2 * nq].copy()
    yo[nq] = np.where(yo[nq] == 0.0, 1e-150, yo[nq])
    with np.errstate(invalid="ignore"):
        outs = np.array(
            [f_rhs(tt, *yy, *extra) for tt, yy in zip(t.tolist(), yo.T.tolist(), strict=True)]
        )
    outs = np.atleast_2d(outs)
    return (
        t,
        y,
        bool(sol.t_events[0].size),
        outs,
        dict(nfev=sol.nfev, njev=sol.njev, steps=len(sol.t), method=method),
    )


def metrics(run: MBSRun, G=None, vals=None, located: dict | None = None) -> dict:
    """Braking time, steady torque, dynamic coefficients and the energy audit.

    As :func:`brakelab.numeric.drum_brake.metrics`: ``braking_time`` from the first
    lining contact to the stop (``t_stop``, from the release), ``T_B_steady`` the mean
    torque over the second half of full force, ``Kd`` per shoe max friction / static
    friction; ``held`` whether static friction holds the stopped drum; and
    ``energy_residual`` = (E(t_end) - E(0) - W) / (1/2 J w0**2 + |T_R phi|) with E the
    kinetic + potential energy of every body and W the integrated power of the contact,
    friction, load and release forces.
    """
    p = run.params
    t, y = run.t, run.y
    nq = len(run.q_names)
    e = engagement_metrics(
        t, run.N, run.T_B, run.F_f, run.static["F_static"], run.stopped, D2.rise(p), located
    )
    t_stop, t_c, tb, T_ss, Kd = (
        e[k] for k in ("t_stop", "t_contact", "braking_time", "T_B_steady", "Kd")
    )
    if G is None:
        G = _generated(variant(p))
        vals = _values(p, run.static["F_s0"], p["stop"] == "stick", G["params"])
    E0 = float(G["energy"](*y[: 2 * nq, 0], *vals))
    E1 = float(G["energy"](*y[: 2 * nq, -1], *vals))
    W = float(y[-1, -1])
    scale = 0.5 * p["J"] * p["omega"] ** 2 + abs(p["T_R"] * y[0, -1])
    # first contact of each shoe
    if located is not None:
        tc_each = list(located["t_contact_shoe"])
    else:
        tc_each = []
        for i in range(2):
            k = np.flatnonzero(run.N[i] > 0)
            tc_each.append(float(t[k[0]]) if k.size else None)
    return dict(
        braking_time=tb,
        t_stop=t_stop,
        held=run.held,
        T_B_steady=T_ss,
        Kd=Kd,
        Kd_max=max(Kd.values()),
        Kd_torque=float(
            (run.T_B.max() if located is None else located["T_B_max"]) / run.static["T_static"]
        ),
        energy_residual=float((E1 - E0 - W) / scale),
        t_contact=t_c,
        t_contact_shoe=tuple(tc_each),
        T_B_static=run.static["T_static"],
        N_mean_steady=T_ss / (p["mu"] * 2 * p["R_d"]),
        shaft_force_peak=float(np.hypot(run.F_f[1] - run.F_f[0], run.N[0] - run.N[1]).max()),
    )


def convergence(p: Params, **kw) -> dict:
    """Metrics at the default and at tenfold tighter tolerances, and the largest change
    (:meth:`brakelab.numeric.protocol.Model.convergence`)."""
    return MODEL.convergence(p, **kw)


# --- the second formulation (Kane) -----------------------------------------------------
@functools.cache
def _kane_generated(var: tuple) -> dict:
    import sympy as sp

    from brakelab.symbolic import drum_brake_kane as K
    from brakelab.symbolic import solver_functions as SF

    m = K.derive(*var)
    y = list(m.q) + list(m.u)
    args = y + list(m.F_c) + [m.F_rel] + list(_symbolic().PARAMS)
    name = "drum_kane_{}_{}_{}".format("b" if var[0] else "f", var[1], "a" if var[2] else "s")
    cf = SF.contact_force()
    return dict(
        mass=numeric_function(m.mass, args, name + "_mass", "Kane's mass matrix.", "n x n"),
        forcing=numeric_function(m.forcing, args, name + "_forcing", "Kane's forcing.", "n"),
        pen=numeric_function(sp.Matrix(m.pen), args, name + "_pen", "Penetrations.", "[m]"),
        rate=numeric_function(sp.Matrix(m.pen_rate), args, name + "_rate", "Rates.", "[m/s]"),
        contact=numeric_function(
            cf, [SF.p, SF.pdot, SF.k, SF.n, SF.d_max, SF.p_max], "eq17", "Eq. (17).", "[N]"
        ),
        n=len(m.q),
        n_c=len(m.F_c),
    )


def formulations_agree(p: Params, t_end: float = 0.03, rtol: float = 1e-10) -> dict:
    """Integrate the Lagrange model and the Kane model of the same variant from the same
    released state to ``t_end`` [s] (through the closing and the impact) with LSODA at
    ``rtol`` (absolute tolerance 1e-15 on every state), and compare.

    Returns ``max_rel``: the largest state difference over the run, each state relative
    to its largest magnitude on the run; ``rhs_rel``: the largest difference of the two
    right-hand sides evaluated on the Lagrange trajectory, relative to its largest
    component; both trajectories; the first contact and the peak normal force. The
    contact law (Eq. (17)) and the release force (the STEP of Eq. (14)) are the
    project's single definitions; the equations of motion are formed independently.
    """
    var = variant(p)
    G = _generated(var)
    Kg = _kane_generated(var)
    nq = G["nq"]
    st = static_state(p)
    vals = _values(p, st["F_s0"], p["stop"] == "stick", G["params"])
    cp = _contact(p)
    extra = (*vals, *cp)
    y0 = _initial_state(p, st["F_s0"], G, vals)
    t_r = D2.rise(p)
    step_f = D2._generated()["step"]
    ncp = var[1]  # points per lining: each carries k / n_c, d_max / n_c
    kk, nn, dm, pm = p["k"], p["n"], p["d_max"], p["p_max"]
    zeros = np.zeros(Kg["n_c"])

    def lag(t, y):
        o = G["rhs"](t, *y.tolist(), *extra)
        return np.concatenate([y[nq:], o[:nq]])

    def lag_jac(t, y):
        Jm = np.reshape(G["jac"](t, *y.tolist(), *extra), (nq, 2 * nq))
        return np.vstack([np.hstack([np.zeros((nq, nq)), np.eye(nq)]), Jm])

    def kane(t, y):
        a = (*y, *zeros, 0.0, *vals)
        pen = np.asarray(Kg["pen"](*a), float).ravel()
        rate = np.asarray(Kg["rate"](*a), float).ravel()
        F = np.asarray(Kg["contact"](pen, rate, kk / ncp, nn, dm / ncp, pm), float).ravel()
        F_rel = st["F_s0"] * (1.0 - float(step_f(t, 0.0, 0.0, t_r, 1.0)))
        a = (*y, *F, F_rel, *vals)
        Mm = np.asarray(Kg["mass"](*a), float)
        f = np.asarray(Kg["forcing"](*a), float).ravel()
        return np.concatenate([y[nq:], np.linalg.solve(Mm, f)])

    te = np.linspace(0.0, t_end, 121)
    out = {}
    with np.errstate(invalid="ignore"):
        for name, fun, jac in (("lagrange", lag, lag_jac), ("kane", kane, None)):
            sol = solve_ivp(
                fun, (0.0, t_end), y0, method="LSODA", rtol=rtol, atol=1e-15, t_eval=te, jac=jac
            )
            if sol.status < 0:
                raise SolverError(f"{name} integration failed: {sol.message}")
            out[name] = sol.y
        scale = np.maximum(np.abs(out["lagrange"]).max(axis=1), 1e-300)
        rel = np.abs(out["lagrange"] - out["kane"]).max(axis=1) / scale
        rhs_rel = max(
            float(np.abs(lag(tt, yy) - kane(tt, yy)).max() / np.abs(lag(tt, yy)).max())
            for tt, yy in zip(te, out["lagrange"].T, strict=True)
        )
        o = np.array(
            [
                G["rhs"](tt, *yy, *extra)
                for tt, yy in zip(te.tolist(), out["lagrange"].T.tolist(), strict=True)
            ]
        )
    contact = np.flatnonzero(o[:, nq + 4 : nq + 6].max(axis=1) > 0)
    m = _symbolic().derive(*var)
    names = [s.name for s in m.q + m.u]
    return dict(
        max_rel=float(rel.max()),
        rel=dict(zip(names, rel.tolist(), strict=True)),
        rhs_rel=rhs_rel,
        t=te,
        lagrange=out["lagrange"],
        kane=out["kane"],
        t_contact=float(te[contact[0]]) if contact.size else None,
        N_peak=float(o[:, nq + 4 : nq + 6].max()),
    )


def spring_relaxation(p, st=None) -> float:
    """eps = k_s Delta x_c / F_s0: the spring's relaxation at the static contact, relative
    to its preload (:mod:`brakelab.symbolic.engagement`)."""
    st = static_state(p) if st is None else st
    th1, th2 = st["q_static"][0], st["q_static"][1]
    return float(p["k_s"] * p["H"] * (np.sin(th1) + np.sin(th2)) / st["F_s0"])


# --- the model protocol (brakelab.numeric.protocol) -----------------------------------
def columns(r: MBSRun) -> dict:
    """The CLI's time series of a run: t, phi, omega, T_B, N_1, F_1, N_2, F_2 (SI)."""
    return run_columns(r.t, r.y[0], r.y[len(r.q_names)], r.T_B, r.N, r.F_f)


#: the multibody drum brake on the model protocol (the CLI solves on the default path)
MODEL = Model(
    name="drum-brake-mbs",
    summary="TKT-300 with paper B's elements: shoe bushings, lining contact, armature, stick "
    "stop (--set bushings=off, n_c=1, release=step, stop=regularized: the two-lever "
    "model's readings); defaults: Table 4 inputs",
    specs=SPECS,
    case="table4",
    cases=D2.case_names,
    load=case,
    solver=simulate,
    metrics=MULTIBODY_METRICS,
    columns=columns,
    check_physics=D2.check_physics,
    static_state=static_state,
    convergence_keys=MULTIBODY_CONVERGENCE,
)
MODELS = (MODEL,)
