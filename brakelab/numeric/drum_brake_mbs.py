"""The TKT-300 with paper B's multibody elements: simulation, audit, ablation.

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

Every run carries an energy audit over all bodies (kinetic and potential energy of
drum, levers, shoes, armature, spring, bushings and push rod, against the integrated
power of the contacts, the friction, ``T_R`` and the release force) and
:func:`convergence` repeats it with tolerances tightened tenfold.

The variant of the model is chosen by four parameters: ``bushings`` ("on"/"off"),
``n_c`` (contact points per lining), ``release`` ("armature"/"step"), ``stop``
("stick"/"regularized"); :func:`ablation` walks from the two-lever model
(off, 1, step, regularized) to the full one.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from brakelab.cache import results
from brakelab.codegen import generated, numeric_function
from brakelab.data import load
from brakelab.errors import NoStopError, ParameterError, SolverError
from brakelab.numeric import drum_brake as D2
from brakelab.numeric.brake_common import (
    compiled_mbs_run,
    engagement_metrics,
    scipy_rhs_jac,
    spec_table,
)
from brakelab.numeric.budget import MAX_RHS, RhsBudget, brake_span
from brakelab.params import Params, ParamSpec, load_table
from brakelab.simulate import Model, SimResult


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
    base = D2.case(name)
    mb = _mbs_table()
    p = Params(
        {**_DEFAULTS, **base.values, **mb.values},
        {**{k: "default" for k in _DEFAULTS}, **base.sources, **mb.sources},
        {**base.given, **mb.given},
    )
    for k, v in changes.items():
        if k not in SPECS:
            raise ParameterError(k, v, "", "a parameter of the drum-brake-mbs model")
    return p.replace(**changes) if changes else p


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
    return dict(rhs=f, energy=ef, static=sf, static_jac=sjf, nq=nq,
                params=tuple(s.name for s in S.PARAMS),
                q_names=tuple(s.name for s in S.derive(*var).q))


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
        with np.errstate(invalid="ignore"):   # k p**n of a contact point not touching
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

    def fj(x):   # central differences: f is linear in the sags (exact to rounding)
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
    installed (:mod:`brakelab.numeric.compiled`; Table 3 to the stop ~25 ms, Table 4 to
    the stop ~0.2 s, its metrics within 1e-3 of a run at 1000x tighter tolerances),
    else ``"auto"``; scipy's ``"LSODA"``, ``"Radau"`` or ``"auto"``: LSODA
    for runs shorter than 0.5 s, Radau for longer ones. LSODA stays in its non-stiff
    mode with the shoes' bushing modes (about 1.5 kHz) and takes ~20 000 steps per
    second of braking; Radau takes ~2 000 but each costs more (Table 4, 1.7 s: LSODA
    3.0 s, Radau 1.35 s; Table 3, 0.19 s: LSODA 0.35 s, Radau 0.88 s). The two agree on
    the metrics within 0.2 % (tests).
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
    T = brake_span("drum", p["J"], p["omega"], p["T_set"], p["T_R"], D2.rise(p), t_end,
                   4 * t_guess + 2 * D2.rise(p) + 0.2)
    if method is None:
        from brakelab.numeric import compiled

        method = "compiled" if compiled.available() else "auto"
    budget = RhsBudget(MAX_RHS["drum-brake-mbs-compiled" if method == "compiled"
                               else "drum-brake-mbs"], "drum-brake-mbs",
                       f"the contact or the bushings are too stiff for this span (k = "
                       f"{p['k']:g} N/m**{p['n']:g}, k_s = {p['k_s']:g} N/m); soften them or "
                       "shorten --t-end", T)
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
        t, y, stopped, outs, info = compiled_mbs_run(G, extra, y0, T, rtol, atol, w_stop,
                                                     budget, "drum-brake-mbs", n_out)
    else:
        f_rhs = G["rhs"]
        rhs, jac = scipy_rhs_jac(f_rhs, G["jac"], nq, extra)
        t, y, stopped, outs, info = _integrate_scipy(
            budget.wrap(rhs), jac, y0, T, rtol, atol, stop, method, n_out, f_rhs, extra, nq)
    T_B = outs[:, nq]
    F_f = outs[:, nq + 2 : nq + 4].T
    N = outs[:, nq + 4 : nq + 6].T
    if stick:  # at omega = 0 the Coulomb sign is undefined: the friction of the sliding drum
        F_f = p["mu"] * N
        T_B = p["R_d"] * F_f.sum(axis=0)
    held = None
    if stopped:
        held = bool(p["mu_s"] * p["R_d"] * N[:, -1].sum() >= abs(p["T_R"]))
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
    run.metrics = metrics(run, G, vals)
    return run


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
    return t, y, bool(sol.t_events[0].size), outs, dict(
        nfev=sol.nfev, njev=sol.njev, steps=len(sol.t), method=method)


def metrics(run: MBSRun, G=None, vals=None) -> dict:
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
    e = engagement_metrics(t, run.N, run.T_B, run.F_f, run.static["F_static"], run.stopped,
                           D2.rise(p))
    t_stop, t_c, tb, T_ss, Kd = (e[k] for k in ("t_stop", "t_contact", "braking_time",
                                                "T_B_steady", "Kd"))
    if G is None:
        G = _generated(variant(p))
        vals = _values(p, run.static["F_s0"], p["stop"] == "stick", G["params"])
    E0 = float(G["energy"](*y[: 2 * nq, 0], *vals))
    E1 = float(G["energy"](*y[: 2 * nq, -1], *vals))
    W = float(y[-1, -1])
    scale = 0.5 * p["J"] * p["omega"] ** 2 + abs(p["T_R"] * y[0, -1])
    # first contact of each shoe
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
        Kd_torque=float(run.T_B.max() / run.static["T_static"]),
        energy_residual=float((E1 - E0 - W) / scale),
        t_contact=t_c,
        t_contact_shoe=tuple(tc_each),
        T_B_static=run.static["T_static"],
        N_mean_steady=T_ss / (p["mu"] * 2 * p["R_d"]),
        shaft_force_peak=float(np.hypot(run.F_f[1] - run.F_f[0], run.N[0] - run.N[1]).max()),
    )


def convergence(p: Params, **kw) -> dict:
    """Metrics at the default and at tenfold tighter tolerances, and the largest change."""
    a = simulate(p, **kw).metrics
    b = simulate(p, rtol=1e-7, atol_scale=0.1, **kw).metrics
    keys = ["braking_time", "T_B_steady", "Kd_max", "Kd_torque", "t_contact"]
    rel = {k: abs(a[k] - b[k]) / abs(b[k]) for k in keys if a[k] is not None and b[k]}
    return dict(default=a, tight=b, rel_change=rel, max_rel_change=max(rel.values()))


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


# --- declared identification ---------------------------------------------------------
#: the values no source gives, identified together: name -> (lower, upper bound, why)
IDENTIFIED = {
    "m_L": (
        2.0,
        6.85,
        "one lever [kg]: at least a 0.6 m steel flat of 40 x 10 mm (1.9 kg); at most half "
        "of Table 1's 92 kg less magnet 40, drum 30.3 and two shoes 2 x 4 (13.7 kg for "
        "two levers, rod, spring and base)",
    ),
    "h_M": (
        0.24,
        0.60,
        "magnet's centre of mass above the pivot [m]: between the shoe pin (h_s) and just "
        "above the spring rod (H = 0.55 m), paper B Fig. 3",
    ),
    "m_a": (
        0.1,
        10.0,
        "armature inertia reduced to the rod line [kg]: at most a quarter of the 40 kg "
        "MO-300B turning at the rod's radius",
    ),
}

#: the declared claims: (name, case, what is scored)
CLAIMS = (
    ("Fig. 8 K_d - 1, magnet lever", "table4", "overshoot of lever 1"),
    ("Fig. 8 K_d - 1, other lever", "table4", "overshoot of lever 2"),
    ("Table 3 first contact by E2", "table3", "first lining contact [s]"),
    ("Table 4 first contact by E2", "table4", "first lining contact [s]"),
)


def spring_relaxation(p, st=None) -> float:
    """eps = k_s Delta x_c / F_s0: the spring's relaxation at the static contact, relative
    to its preload (:mod:`brakelab.symbolic.engagement`)."""
    st = static_state(p) if st is None else st
    th1, th2 = st["q_static"][0], st["q_static"][1]
    return float(p["k_s"] * p["H"] * (np.sin(th1) + np.sin(th2)) / st["F_s0"])


def identification_targets() -> dict:
    """The values of the declared claims (:data:`CLAIMS`), from the paper's values.

    The first-contact instants are what Tables 3 and 4's 3-D braking times and torques
    require by the braking-impulse identity (E2, :mod:`brakelab.numeric.engagement`,
    the load torque acting from the release), with this model's spring relaxation; each
    with the band of its last printed digit. Returns ``{claim: (target, lo, hi)}``.
    """
    from brakelab.numeric import engagement as E
    from brakelab.report.targets import paper_value  # the papers' values live there

    out = {
        CLAIMS[0][0]: (paper_value("B.fig8.Kd_magnet_lever") - 1,) * 3,
        CLAIMS[1][0]: (paper_value("B.fig8.Kd_other_lever") - 1,) * 3,
    }
    for claim, tab, half in ((CLAIMS[2][0], "table3", 0.5e-3), (CLAIMS[3][0], "table4", 5e-3)):
        p = case(tab)
        t_B = paper_value(f"B.{tab}.t_B.model3d")
        T_s = paper_value(f"B.{tab}.T_B.model3d")
        eps = spring_relaxation(p)
        c = [
            E.contact_for_braking_time(
                p["J"], p["omega"], T_s, p["T_R"], D2.rise(p), t_B + d, "release", eps=eps
            )
            for d in (0.0, half, -half)
        ]
        out[claim] = tuple(c)
    return out


def claim_values(**values) -> dict:
    """The model's values of the declared claims with the given identified values."""
    r4 = simulate(case("table4", **values), t_end=0.35)
    r3 = simulate(case("table3", **values), t_end=0.08)
    return {
        CLAIMS[0][0]: r4.metrics["Kd"]["lever1"] - 1,
        CLAIMS[1][0]: r4.metrics["Kd"]["lever2"] - 1,
        CLAIMS[2][0]: r3.metrics["t_contact"],
        CLAIMS[3][0]: r4.metrics["t_contact"],
    }


def _residuals(values: dict, targets: dict) -> np.ndarray:
    got = claim_values(**values)
    return np.array([got[c] / targets[c][0] - 1.0 for c, _, _ in CLAIMS])


def identify(x0=None, max_nfev: int = 40, fixed: dict | None = None) -> dict:
    """Identify m_L, h_M and m_a together from the declared claims, within the bounds.

    Least squares (scipy ``least_squares``, trust region within :data:`IDENTIFIED`'s
    bounds) of the relative errors of the claims' values (:data:`CLAIMS`:
    Fig. 8's two overshoots K_d - 1, the first contacts Tables 3 and 4 imply).
    Identifiability: the singular values of the Jacobian of those errors with respect
    to the logarithms of the parameters, at the optimum; a singular value near zero is
    a parameter combination the claims do not fix.

    Returns ``values``, ``residuals`` (per claim), ``claim_values``, ``targets``,
    ``singular_values``, ``directions`` (rows: parameter combinations, in the order of
    :data:`IDENTIFIED`), ``jacobian`` (claims x parameters, d error / d ln value),
    ``at_bound``, ``nfev``. ``fixed``: other parameters held at given values (e.g. the
    contact stiffness of the other reading, ``{"k": 1.1e8}``).
    """
    from scipy.optimize import least_squares

    names = list(IDENTIFIED)
    lo = np.array([IDENTIFIED[k][0] for k in names])
    hi = np.array([IDENTIFIED[k][1] for k in names])
    tg = identification_targets()

    fixed = dict(fixed or {})

    def fun(z):
        return _residuals({**fixed, **dict(zip(names, np.exp(z).tolist(), strict=True))}, tg)

    scan = []
    if x0 is None:  # start from the best of the box's corners and centre (a local method)
        import itertools

        starts = [np.array(c) for c in itertools.product(*zip(lo, hi, strict=True))]
        starts.append(np.sqrt(lo * hi))
        for x in starts:
            r = fun(np.log(x))
            scan.append((x.tolist(), float(0.5 * r @ r)))
        x0 = min(scan, key=lambda a: a[1])[0]
    z0 = np.log(np.clip(np.array(x0, float), lo, hi))

    sol = least_squares(
        fun,
        z0,
        bounds=(np.log(lo), np.log(hi)),
        diff_step=0.03,
        max_nfev=max_nfev,
        x_scale=1.0,
        xtol=1e-4,
        ftol=1e-6,
    )
    values = dict(zip(names, np.exp(sol.x).tolist(), strict=True))
    return dict(
        values=values,
        residuals=dict(zip([c for c, _, _ in CLAIMS], sol.fun.tolist(), strict=True)),
        claim_values=claim_values(**fixed, **values),
        fixed=fixed,
        targets=tg,
        **identifiability(sol.jac),
        at_bound=[
            k
            for k, v in values.items()
            if min(abs(v / IDENTIFIED[k][0] - 1), abs(v / IDENTIFIED[k][1] - 1)) < 1e-3
        ],
        nfev=int(sol.nfev),
        cost=float(sol.cost),
        scan=scan,
    )


def identifiability(jac) -> dict:
    """Singular values and parameter directions of a Jacobian (claims x ln-parameters)."""
    Jm = np.asarray(jac, float)
    U, s, Vt = np.linalg.svd(Jm, full_matrices=False)
    return dict(singular_values=s.tolist(), directions=Vt.tolist(), jacobian=Jm.tolist())


def identification_jacobian(values: dict, rel_step: float = 0.03) -> np.ndarray:
    """d (claim error) / d ln(value) at ``values`` by central differences (claims x params)."""
    names = list(IDENTIFIED)
    tg = identification_targets()
    cols = []
    for k in names:
        up = _residuals({**values, k: values[k] * np.exp(rel_step)}, tg)
        dn = _residuals({**values, k: values[k] * np.exp(-rel_step)}, tg)
        cols.append((up - dn) / (2 * rel_step))
    return np.array(cols).T


# --- Table 2's degrees of freedom and this model's ------------------------------------
#: the freedoms of a body and which of them move in the brake's plane (x, y)
FREEDOMS = ("tx", "ty", "tz", "rx", "ry", "rz")
IN_PLANE = ("tx", "ty", "rz")
#: this model's coordinate of each in-plane freedom Table 2's model leaves
COORDINATE = {("drum", "rz"): "phi", ("lever 1", "rz"): "theta_1",
              ("lever 2", "rz"): "theta_2", ("shoe 1", "tx"): "x_sh1",
              ("shoe 1", "ty"): "y_sh1", ("shoe 2", "tx"): "x_sh2", ("shoe 2", "ty"): "y_sh2"}


def _removed(kind: str, axis: str) -> set:
    """The freedoms (relative to what the body is joined to) a joint of ``kind`` removes:
    a revolute all but the rotation about its axis; on a bushing none (the bushing's
    elastic force replaces the joint); a fixed joint all; a parallel primitive (two
    planes kept parallel, normal ``axis``) the two rotations about the other axes."""
    if kind == "revolute":
        return set(FREEDOMS) - {"r" + axis}
    if kind == "revolute on bushing":
        return set()
    if kind == "fixed":
        return set(FREEDOMS)
    if kind == "parallel primitive":
        return {"r" + a for a in "xyz" if a != axis}
    raise ValueError(f"unknown joint type {kind!r} in data/tkt300.toml [table2_joints]")


def dof_map() -> dict:
    """Table 2's 11 degrees of freedom, body by body, from the joint inventory
    (``data/tkt300.toml`` [table2_joints]): what each body keeps, which of it moves in
    the brake's plane (this model's coordinates) and which out of it.

    Returns ``total``, ``in_plane`` and ``out_of_plane`` (lists of ``(body, freedom)``),
    ``coordinates`` (this model's coordinate of each in-plane freedom) and ``bodies``.
    """
    joints = load(DATA)["table2_joints"]["joints"]
    bodies: dict = {}
    for j in joints:
        left = bodies.setdefault(j["body"], set(FREEDOMS))
        left -= _removed(j["type"], j["axis"])
    inp = [(b, f) for b, fs in bodies.items() for f in FREEDOMS if f in fs and f in IN_PLANE]
    out = [(b, f) for b, fs in bodies.items() for f in FREEDOMS if f in fs and f not in IN_PLANE]
    return dict(total=len(inp) + len(out), in_plane=inp, out_of_plane=out,
                coordinates=[COORDINATE.get(x) for x in inp],
                bodies={b: [f for f in FREEDOMS if f in fs] for b, fs in bodies.items()})


# --- ablation: from the two-lever model to the paper's elements ------------------------
#: the steps, each adding one element to the one before
ABLATION_STEPS = (
    ("two-lever model", dict(BASE_VARIANT)),
    ("+ bushings", dict(BASE_VARIANT, bushings="on")),
    ("+ lining contact", dict(BASE_VARIANT, bushings="on", n_c=None)),
    ("+ armature", dict(BASE_VARIANT, bushings="on", n_c=None, release="armature")),
    ("+ stop", dict(bushings="on", n_c=None, release="armature", stop="stick")),
)

#: gaps of the ablation table [m]
ABLATION_GAPS = (0.3e-3, 0.75e-3, 1.25e-3)


def ablation(gaps=ABLATION_GAPS, kd_case: str = "fig9", tb_case: str = "table3", **values):
    """K_d at each gap, first contact and t_B as the paper's elements are added one by one.

    Every step uses the same parameters (``data/tkt300.toml`` [brake] + [mbs], with
    ``values`` on top, e.g. the two-lever model's m_L and h_M), so a change between
    rows is the element's. ``K_d`` is the larger shoe's, from the ``kd_case`` inputs
    (default Fig. 9's: lowering, J_1u, mu 0.33) run for 0.35 s at each gap [m]; the first
    contact [s] and t_B [s] (from first contact to the stop) from the ``tb_case``
    inputs (default Table 3's) run to the stop. ``n_c`` of a step that has the lining
    contact is [mbs]'s.

    Returns a list of rows ``dict(step, Kd={gap: K_d}, t_contact, t_B, energy_residual)``.
    """
    rows = []
    n_c = case(tb_case)["n_c"]
    for name, var in ABLATION_STEPS:
        v = {k: (n_c if (k == "n_c" and x is None) else x) for k, x in var.items()}
        kd = {}
        for gp in gaps:
            r = simulate(case(kd_case, gap=float(gp), **v, **values), t_end=0.35)
            kd[float(gp)] = r.metrics["Kd_max"]
        r = simulate(case(tb_case, **v, **values))
        rows.append(
            dict(
                step=name,
                Kd=kd,
                t_contact=r.metrics["t_contact"],
                t_B=r.metrics["braking_time"],
                energy_residual=r.metrics["energy_residual"],
            )
        )
    return rows


# --- the drum claims under this model ------------------------------------------------
PHASES = (0.0, 2.1, 4.2)  # run-out / major-axis angles at t = 0 [rad] (the claims' set)
FIG9_GAPS = (0.6e-3, 0.75e-3, 1.0e-3, 1.25e-3, 1.3e-3)


@functools.lru_cache(maxsize=64)
def _run(name: str, t_end, kw: tuple) -> MBSRun:
    return simulate(case(name, **dict(kw)), t_end=t_end)


def run(name: str, t_end=None, **kw) -> MBSRun:
    """:func:`simulate` of case ``name`` with ``kw`` on top, memoised per process."""
    return _run(name, t_end, tuple(sorted(kw.items())))


def fig9_curve(gaps=FIG9_GAPS, **kw) -> dict:
    """K_d (larger shoe) against the gap [m], Fig. 9 inputs, 0.35 s runs; and the ratio of
    K_d at 1.25 mm to K_d at 0.75 mm (the paper's shape: its Fig. 9 value over its Fig. 8
    magnet-lever value)."""
    kd = {float(g): run("fig9", 0.35, gap=float(g), **kw).metrics["Kd_max"] for g in gaps}
    k125 = run("fig9", 0.35, gap=1.25e-3, **kw).metrics["Kd_max"]
    k075 = run("fig9", 0.35, gap=0.75e-3, **kw).metrics["Kd_max"]
    return dict(Kd=kd, Kd_1p25=k125, ratio_1p25_0p75=k125 / k075)


def surface_kd(name: str, kind: str, **kw) -> float:
    """Largest K_d of the braking torque over the run-out / ovality phases (Figs. 10, 11)."""
    ph = "phi_e" if kind == "runout" else "phi_o"
    return max(run(name, **kw, **{ph: a}).metrics["Kd_torque"] for a in PHASES)


def fig15_increase(**kw) -> float:
    """Increase [%] of t_B (first contact to stop) of the TKTG-300M over the TKT-300, Fig. 15
    inputs (no magnet or thruster mass): the thruster's piston descent taken as the STEP
    release over t_piston (the armature belongs to the magnet brake only)."""
    a = run("fig15", **kw).metrics["braking_time"]
    b = run("fig15", actuator="thruster", release="step", **kw).metrics["braking_time"]
    return 100.0 * (b / a - 1.0)


def drum_claims(**kw) -> dict:
    """This model's value for each TKT-300 dynamic claim of paper B (claim ID -> value).

    Fig. 15 three ways: ``B.fig15.braking_time_increase`` with the thruster's force
    released by a STEP over t_piston, from the first contact (predicted);
    ``B.fig15.piston_increase_release`` with the piston law, from the release (fitted:
    ``sigma_T`` comes from it); ``B.fig15.lower_dynamics``: (magnet, piston thruster)
    K_d of the shoes (predicted).

    K_d of Figs. 8, 9 per shoe's friction force (the paper's definition); Figs. 10-12 on
    the braking torque, as the two-lever model's claims; t_B from the first contact to
    the stop; T_B the steady torque; F_N = T_B / (mu D_d).
    """
    r4 = run("table4", **kw)
    r3 = run("table3", **kw)
    f9 = fig9_curve(**kw)
    out = {
        "B.fig8.Kd_magnet_lever": run("table4", 0.35, **kw).metrics["Kd"]["lever1"],
        "B.fig8.Kd_other_lever": run("table4", 0.35, **kw).metrics["Kd"]["lever2"],
        "B.fig9.Kd_at_1.25mm": f9["Kd_1p25"],
        "B.fig9.ratio_1.25_0.75": f9["ratio_1p25_0p75"],
        "B.fig9.monotonic": bool(np.all(np.diff(list(f9["Kd"].values())) > 0)),
        "B.fig10.Kd_runout": surface_kd("fig10", "runout", **kw),
        "B.fig11.Kd_oval": surface_kd("fig11", "ovality", **kw),
        "B.fig12.Kd_case1": run("fig12_case1", 0.35, **kw).metrics["Kd_torque"],
        "B.fig12.Kd_case3": run("fig12_case3", 0.35, **kw).metrics["Kd_torque"],
        "B.fig15.braking_time_increase": fig15_increase(**kw),
        "B.fig15.piston_increase_release": fig15_piston(**kw)["increase_release"],
        "B.fig15.lower_dynamics": fig15_piston(**kw)["Kd"],
        "B.table3.t_B.model3d": r3.metrics["braking_time"],
        "B.table3.T_B.model3d": r3.metrics["T_B_steady"],
        "B.table3.F_N.model3d": r3.metrics["N_mean_steady"],
        "B.table4.t_B.model3d": r4.metrics["braking_time"],
        "B.table4.T_B.model3d": r4.metrics["T_B_steady"],
    }
    return out


# --- what it takes -------------------------------------------------------------------
#: unknown (or ambiguously stated) inputs to try: name -> (lo, hi, plausible lo, hi, why)
LEVERS = {
    "k": (
        1e7,
        1e11,
        1.1e8,
        3.5e9,
        "contact stiffness [N/m**1.5]: paper B's 1.1e5 N/mm read "
        "in SI (1.1e8) or in the solver's mm units (3.48e9, brakelab's)",
    ),
    "m_a": (0.01, 100.0, 0.1, 10.0, "armature inertia reduced to the rod [kg] (IDENTIFIED)"),
    "m_L": (0.2, 50.0, 2.0, 6.85, "lever mass [kg] (IDENTIFIED)"),
    "rise_time": (0.01, 1.0, 0.05, 0.2, "rise of the spring force [s]: paper B 'about 0.1 s'"),
}

#: the claims still missed and the inputs tried for each: (ID, value function, inputs)
MISSED = (
    (
        "B.fig9.Kd_at_1.25mm",
        lambda **kw: fig9_curve(gaps=(1.25e-3,), **kw)["Kd_1p25"],
        ("k", "rise_time"),
    ),
    ("B.fig10.Kd_runout", lambda **kw: surface_kd("fig10", "runout", **kw), ("k", "m_L")),
    ("B.fig11.Kd_oval", lambda **kw: surface_kd("fig11", "ovality", **kw), ("k", "m_L")),
    (
        "B.fig12.Kd_case1",
        lambda **kw: run("fig12_case1", 0.35, **kw).metrics["Kd_torque"],
        ("k", "m_a"),
    ),
    (
        "B.fig12.Kd_case3",
        lambda **kw: run("fig12_case3", 0.35, **kw).metrics["Kd_torque"],
        ("k", "m_a"),
    ),
    ("B.fig15.braking_time_increase", lambda **kw: fig15_increase(**kw), ("rise_time", "k")),
    (
        "B.table3.t_B.model3d",
        lambda **kw: run("table3", **kw).metrics["braking_time"],
        ("m_a", "rise_time"),
    ),
)


def what_it_takes(claims=None, n_grid: int = 5, scored_on_overshoot: bool = True,
                  inputs=None) -> list:
    """For each missed claim and each input of :data:`MISSED`: the value that reaches the
    paper's, and whether it is plausible (inside :data:`LEVERS`' plausible range).

    The input is scanned on a log grid of ``n_grid`` points over its range; where the
    claim crosses the paper's value between two points the crossing is refined by the
    secant on the log (two more runs). K_d claims are scored on the overshoot K_d - 1.
    Returns rows ``dict(claim, paper, model, input, needed, plausible, range, note)``;
    ``needed`` is None if no value in the range reaches the paper's. ``inputs``: only
    those of :data:`LEVERS` (default: every input :data:`MISSED` names for the claim).
    """
    from brakelab.report.targets import paper_value

    rows = []
    for cid, fn, names in MISSED:
        if claims is not None and cid not in claims:
            continue
        tried = [x for x in names if inputs is None or x in inputs]
        target = paper_value(cid)
        off = 1.0 if (scored_on_overshoot and "Kd" in cid) else 0.0
        base = fn()
        for name in tried:
            lo, hi, plo, phi_, why = LEVERS[name]
            xs = np.geomspace(lo, hi, n_grid)
            ys = [fn(**{name: float(x)}) for x in xs]
            needed = None
            for i in range(n_grid - 1):
                a, b = ys[i] - target, ys[i + 1] - target
                if a == 0 or a * b < 0:
                    za, zb = np.log(xs[i]), np.log(xs[i + 1])
                    for _ in range(2):  # secant refinement on ln(x)
                        zc = za - a * (zb - za) / (b - a) if b != a else za
                        c = fn(**{name: float(np.exp(zc))}) - target
                        if a * c <= 0:
                            zb, b = zc, c
                        else:
                            za, a = zc, c
                    needed = (
                        float(np.exp(za - a * (zb - za) / (b - a))) if b != a else float(np.exp(za))
                    )
                    break
            plausible = None if needed is None else bool(plo <= needed <= phi_)
            rows.append(
                dict(
                    claim=cid,
                    paper=target,
                    model=base,
                    error=(base - off) / (target - off) - 1.0,
                    input=name,
                    needed=needed,
                    plausible=plausible,
                    range=(lo, hi),
                    plausible_range=(plo, phi_),
                    scan=list(zip(xs.tolist(), [float(y) for y in ys], strict=True)),
                    note=why,
                )
            )
    return rows


#: the missed claims :func:`evidence` asks :func:`what_it_takes` about, with the inputs
#: (Figs. 10, 11 left out: their 3-phase scans cost most and the two-lever model's surface
#: bound covers them; the rise time, outside its stated range for both, left out)
EVIDENCE_MISSED = (
    ("B.fig9.Kd_at_1.25mm", ("k",)),
    ("B.fig12.Kd_case1", ("k", "m_a")),
    ("B.fig12.Kd_case3", ("k", "m_a")),
    ("B.table3.t_B.model3d", ("m_a",)),
)


@results   # the report's heavy runs: kept on disk by the inputs' and the code's hash
def evidence(missed=EVIDENCE_MISSED) -> dict:
    """What the report quotes of this model, in plain numbers (picklable).

    ``claims``: the K_d and t_B values of :func:`drum_claims` (Figs. 8-12, Tables 3, 4;
    not Fig. 15's); ``ablation``: :func:`ablation` (gaps in m);
    ``identification``: the declared claims' targets (target, lo, hi) and this model's
    values at the stored ``m_L``, ``h_M``, ``m_a`` with their :data:`IDENTIFIED` bounds;
    ``what_it_takes``: :func:`what_it_takes` of each ``(claim, inputs)`` of ``missed``
    (rows without the scans); ``identification`` also holds the sensitivity of the
    claims' relative errors to the logarithms of the identified values at the stored ones
    (``jacobian``, its ``singular_values`` and ``directions``, the ``gradient`` of half
    the squared error); ``fig15_piston``: :func:`fig15_piston` (the thruster's piston law
    with the stored ``sigma_T``).
    """
    p = case("table4")
    stored = {k: float(p[k]) for k in IDENTIFIED}
    tg = identification_targets()
    jac = identification_jacobian(stored)
    res = _residuals(stored, tg)
    ident = dict(
        targets={k: list(v) for k, v in tg.items()},
        values=claim_values(),
        params={k: (float(p[k]), float(IDENTIFIED[k][0]), float(IDENTIFIED[k][1]))
                for k in IDENTIFIED},
        residuals=res.tolist(),
        # d (1/2 |r|**2) / d ln value: positive where the claims ask for a smaller value
        gradient=dict(zip(IDENTIFIED, (jac.T @ res).tolist(), strict=True)),
        **identifiability(jac),
    )
    wit = [{k: v for k, v in r.items() if k != "scan"}
           for cid, ins in missed for r in what_it_takes(claims=(cid,), inputs=ins)]
    r4 = run("table4", 0.35)
    claims = {
        "B.fig8.Kd_magnet_lever": r4.metrics["Kd"]["lever1"],
        "B.fig8.Kd_other_lever": r4.metrics["Kd"]["lever2"],
        "B.fig9.Kd_at_1.25mm": run("fig9", 0.35, gap=1.25e-3).metrics["Kd_max"],
        "B.fig10.Kd_runout": surface_kd("fig10", "runout"),
        "B.fig11.Kd_oval": surface_kd("fig11", "ovality"),
        "B.fig12.Kd_case1": run("fig12_case1", 0.35).metrics["Kd_torque"],
        "B.fig12.Kd_case3": run("fig12_case3", 0.35).metrics["Kd_torque"],
        "B.table3.t_B.model3d": run("table3").metrics["braking_time"],
        "B.table4.t_B.model3d": run("table4").metrics["braking_time"],
    }
    f15 = fig15_piston()
    return dict(claims=claims, ablation=ablation(), identification=ident, what_it_takes=wit,
                fig15_piston={k: (list(v) if isinstance(v, tuple) else v)
                              for k, v in f15.items()})


# --- CLI model ------------------------------------------------------------------------
def sim_result(r: MBSRun) -> SimResult:
    """Columns t, phi, omega, T_B, N_1, F_1, N_2, F_2 (SI) and the CLI metrics."""
    nq = len(r.q_names)
    cols = dict(
        t=r.t,
        phi=r.y[0],
        omega=r.y[nq],
        T_B=r.T_B,
        N_1=r.N[0],
        F_1=r.F_f[0],
        N_2=r.N[1],
        F_2=r.F_f[1],
    )
    m = r.metrics
    keys = (
        "braking_time",
        "t_stop",
        "held",
        "T_B_steady",
        "Kd",
        "Kd_max",
        "Kd_torque",
        "t_contact",
        "energy_residual",
    )
    return SimResult(cols, {k: m[k] for k in keys}, dict(r.info))


#: the units of the CLI metrics of :func:`sim_result` (SI; "1": a pure number)
METRIC_UNITS = {"braking_time": "s", "t_stop": "s", "held": "1", "T_B_steady": "N*m",
                "Kd": "1", "Kd_max": "1", "Kd_torque": "1", "t_contact": "s",
                "energy_residual": "1"}


MODELS = [
    Model(
        "drum-brake-mbs",
        "TKT-300 with paper B's elements: shoe bushings, lining contact, armature, stick "
        "stop (--set bushings=off, n_c=1, release=step, stop=regularized: the two-lever "
        "model's readings); defaults: Table 4 inputs",
        SPECS,
        lambda: case("table4"),
        lambda p, t_end: sim_result(simulate(p, t_end=t_end)),
        metric_units=METRIC_UNITS,
        case="table4",
    )
]


def fig15_piston_share(increase: float | None = None) -> dict:
    """What Fig. 15's increase asks of a piston law for the TKTG-300M (an estimate).

    The law: the TGM-50's piston descends at constant speed over ``t_piston`` and the
    levers follow it until the shoes touch, at the share ``sigma`` of its stroke; the
    piston then leaves the levers and the spring's force reaches the shoes at once.
    The thruster brake then stops ``J omega / (T_s + T_R)`` after ``sigma t_piston``
    (Eq. (3) from the contact, the load acting from the release: (E2) with the drum
    decelerated by T_R before it). Counted from the first contact its braking time
    is shorter than the magnet brake's (whose force still rises after contact), so the
    paper's increase can only be read from the release: ``sigma`` is where the
    thruster's stop instant is ``1 + increase / 100`` times this model's magnet brake's.
    ``increase`` [%]: default paper B's (``B.fig15.braking_time_increase``). Returns
    ``sigma``, both stop instants and the braking times from the contact.
    """
    if increase is None:
        from brakelab.report.targets import paper_value

        increase = paper_value("B.fig15.braking_time_increase")
    a = run("fig15")
    q = case("fig15", actuator="thruster")
    T_s, TR = a.static["T_static"], q["T_R"]
    t_mag = a.metrics["t_stop"]
    t_thr = (1 + increase / 100.0) * t_mag
    # J w = T_R t_s + T_s (t_s - t_c): the drum decelerated by T_R from the release
    t_c = (T_s * t_thr + TR * t_thr - q["J"] * q["omega"]) / T_s
    return dict(
        sigma=t_c / q["t_piston"],
        t_contact_thruster=t_c,
        t_stop_magnet=t_mag,
        t_stop_thruster=t_thr,
        t_B_magnet=a.metrics["braking_time"],
        t_B_thruster=t_thr - t_c,
    )


def fig15_piston(sigma_T: float | None = None, **kw) -> dict:
    """Fig. 15 with the piston law (``release="piston"``) against the magnet brake.

    Returns the stop instants from the release, the braking times from the first
    contact, their increases [%] and the shoes' K_d of both brakes (Fig. 15 inputs).
    """
    extra = {} if sigma_T is None else {"sigma_T": float(sigma_T)}
    a = run("fig15", **kw)
    b = run("fig15", actuator="thruster", release="piston", **extra, **kw)
    ma, mb = a.metrics, b.metrics
    return dict(
        t_stop=(ma["t_stop"], mb["t_stop"]),
        t_B=(ma["braking_time"], mb["braking_time"]),
        increase_release=100 * (mb["t_stop"] / ma["t_stop"] - 1),
        increase_contact=100 * (mb["braking_time"] / ma["braking_time"] - 1),
        Kd=(ma["Kd_max"], mb["Kd_max"]),
        t_contact=(ma["t_contact"], mb["t_contact"]),
    )


def identify_sigma_T(increase: float | None = None) -> dict:
    """The piston's share ``sigma_T`` that gives Fig. 15's braking-time increase, read from
    the release (the only reading the law can meet, :func:`fig15_piston_share`), by the
    secant method on the dynamic simulations, started from that estimate."""
    from scipy.optimize import brentq

    if increase is None:
        from brakelab.report.targets import paper_value

        increase = paper_value("B.fig15.braking_time_increase")
    s0 = fig15_piston_share(increase)["sigma"]

    def f(s):
        return fig15_piston(s)["increase_release"] - increase

    lo, hi = 0.8 * s0, min(1.0, 1.25 * s0)
    sig = brentq(f, lo, hi, xtol=1e-4)
    return dict(sigma_T=float(sig), estimate=float(s0), **fig15_piston(sig))
