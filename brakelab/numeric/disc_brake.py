r"""Simulation of the SIME 45K caliper disc brake (paper B, secs. 3.3, 4.2).

Paper B: "3-D computer research and comparative analysis of dynamic aspects of drum
brakes and caliper disc brakes" (crane hoisting mechanisms; SolidWorks Motion with the
ADAMS solver); the copy the project works from gives no authors, journal or DOI.

Equations of motion from :mod:`brakelab.symbolic.disc_brake` (Lagrange; disc angle
and moving-pillar rotation), contact by Eq. (17), integrated by default on the compiled
path where numba is installed (:mod:`brakelab.numeric.compiled`), else with scipy's
LSODA (or Radau) and the analytic Jacobian (the CLI takes LSODA), stopped when the disc
stops. The force on the shaft (Fig. 14) is the vector sum of the pads' friction forces,
each tangential to the disc at its caliper's position (the pads' axial normal forces
cancel pairwise): with ``F`` one caliper's friction (both pads) and ``alpha_j`` the
calipers' positions,

.. math::

   F_\mathrm{shaft} = F \left|\sum_j (-\sin\alpha_j, \cos\alpha_j)\right|.

The preload from the torque setting is Eq. (5), ``N = T_set / (n_c z mu R_e)`` with
``z = 2`` pads per caliper. The CLI's ``disc-brake`` (:data:`MODEL`) is an object of the
model protocol (:mod:`brakelab.numeric.protocol`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from brakelab import validate as V
from brakelab.codegen import generated, numeric_function
from brakelab.data import load
from brakelab.errors import NoStopError, ParameterError, SolverError
from brakelab.numeric import compiled
from brakelab.numeric.brake_common import (
    RIGID_METRICS,
    CaseFile,
    contact_specs,
    operating_specs,
    run_columns,
    spec_table,
)
from brakelab.numeric.budget import MAX_RHS, RhsBudget, brake_span
from brakelab.numeric.closed_form import friction_radius
from brakelab.numeric.protocol import Model
from brakelab.params import Params, ParamSpec

DATA = "sime45k.toml"

#: every parameter of the disc-brake model (SI units); ``--set`` accepts these
SPECS: dict[str, ParamSpec] = spec_table(
    operating_specs("disc", "pad"),
    [
        ParamSpec(
            "lateral", "m", 0, 0.002, description="lateral run-out of the disc face at the pads"
        ),
        ParamSpec(
            "rise_time", "s", 0.005, 2.0, description="time over which the spring force develops"
        ),
        ParamSpec("T_set", "N*m", 1, 5e3, description="torque setting of the brake(s)"),
        ParamSpec(
            "arrangement",
            "",
            choices=("1", "2", "2*", "3"),
            description="Fig. 13 arrangement (1: one caliper at 17 deg, 2/2*: two "
            "opposed at 17/30 deg, 3: one at 0 deg)",
        ),
        ParamSpec("R_o", "m", 0.01, 1.0, description="outer friction radius"),
        ParamSpec("R_i", "m", 0.01, 1.0, description="inner friction radius"),
        ParamSpec("D_disc", "m", 0.05, 2.0, description="disc diameter"),
        ParamSpec("J_disc", "kg*m**2", 0, 100, description="disc inertia (part of J)"),
        ParamSpec(
            "m_p", "kg", 0.1, 200, description="mass of the moving pillar with armature and pads"
        ),
        ParamSpec("h_p", "m", 0.02, 2, description="pad line above the pillar pivot"),
        ParamSpec("H_p", "m", 0.02, 3, description="spring attachment above the pillar pivot"),
        ParamSpec("m_total", "kg", 0, 1e4, description="total mass of one brake (caliper)"),
    ],
    contact_specs(),
)

_CASE_DEFAULTS = dict(runout=0.0, lateral=0.0, arrangement="3", phi_e=0.0)


_CASES = CaseFile(DATA, SPECS, _CASE_DEFAULTS)


def brake_params() -> Params:
    """The brake's parameter set ``[brake]`` of ``data/sime45k.toml`` (SI)."""
    return _CASES.brake_params()


def arrangements() -> dict:
    """Fig. 13 arrangements: name -> (number of calipers, position angle [rad])."""
    return {
        k: (int(v["calipers"]), math.radians(v["angle_deg"]))
        for k, v in load(DATA)["arrangements"].items()
    }


def case(name: str, **changes) -> Params:
    """The parameters of one of paper B's disc-brake cases (``table5``, ...), SI."""
    return _CASES.case(name, **changes)


# built from the symbolic model on first use and kept on disk as source
# (brakelab.codegen.generated): a warm process neither derives nor imports sympy
@generated
def _generated():
    import sympy as sp

    from brakelab.symbolic import disc_brake as S
    from brakelab.symbolic import solver_functions as SF

    m = S.derive()
    y = list(S.Q) + list(S.U)
    args = y + [S.N_a, S.N_b, S.F_b] + list(S.PARAMS)
    Nv = sp.Matrix([S.N_a, S.N_b])
    pen, rate = sp.Matrix(m.penetration), sp.Matrix(m.penetration_rate)
    cf = SF.contact_force()
    return dict(
        acc=numeric_function(m.acc, args, "disc_brake_acc", "Accelerations (phi'', theta'').", "2"),
        acc_jac=numeric_function(m.acc.jacobian(y), args, "disc_brake_acc_jac", "dacc/dy", "2x4"),
        acc_N=numeric_function(m.acc.jacobian(Nv), args, "disc_brake_acc_dN", "dacc/dN", "2x2"),
        pen=numeric_function(pen, args, "disc_brake_penetration", "Pad penetrations.", "[m] x 2"),
        rate=numeric_function(rate, args, "disc_brake_rate", "Penetration rates.", "[m/s] x 2"),
        pen_jac=numeric_function(pen.jacobian(y), args, "disc_brake_pen_jac", "dp/dy", "2x4"),
        rate_jac=numeric_function(rate.jacobian(y), args, "disc_brake_rate_jac", "dpdot/dy", "2x4"),
        R=numeric_function(m.friction_radius, args, "disc_friction_radius", "R_e(phi)", "[m]"),
        contact=numeric_function(
            sp.Matrix([cf, sp.diff(cf, SF.p), sp.diff(cf, SF.pdot)]),
            [SF.p, SF.pdot, SF.k, SF.n, SF.d_max, SF.p_max],
            "contact_eq17_with_derivatives",
            "Eq. (17) and derivatives.",
            "3",
        ),
        step=numeric_function(
            SF.step(S.t, SF.x0, SF.h0, SF.x1, SF.h1),
            [S.t, SF.x0, SF.h0, SF.x1, SF.h1],
            "STEP",
            "STEP",
        ),
    )


@generated
def _fused():
    """Scalar right-hand side and exact Jacobian (contact and STEP substituted), math module."""
    import sympy as sp

    from brakelab.symbolic import disc_brake as S
    from brakelab.symbolic import solver_functions as SF

    t_r = sp.Symbol("t_r", positive=True)
    m = S.derive()
    y = list(S.Q) + list(S.U)
    cf = SF.contact_force()
    N = [cf.subs({SF.p: m.penetration[i], SF.pdot: m.penetration_rate[i]}) for i in range(2)]
    Fb = S.F_s0 * (1 - SF.step(S.t, 0, 0, t_r, 1))
    sub = {S.N_a: N[0], S.N_b: N[1], S.F_b: Fb}
    acc = [a.subs(sub) for a in m.acc]
    args = [S.t] + y + list(S.PARAMS) + [SF.k, SF.n, SF.d_max, SF.p_max, t_r]
    f = numeric_function(
        acc + [m.T_B.subs(sub)],
        args,
        "disc_brake_rhs",
        "Accelerations and braking torque of the disc brake.",
        "3",
        modules="math",
    )
    jf = numeric_function(
        [sp.diff(a, v) for a in acc for v in y],
        args,
        "disc_brake_rhs_jac",
        "Jacobian, row-major 2x4.",
        "8",
        modules="math",
    )
    return f, jf


def R_e(p) -> float:
    """Equivalent friction radius [m]: Eq. (7) (uniform wear), k_f not applied.

    Paper B's Table 5 normal force follows from R_e = (R_o + R_i)/2, without the stated
    k_f (the report's erratum on Table 5's computational normal force).
    """
    return float(friction_radius(p["R_o"], p["R_i"], "wear"))


def _vals(p, F_s0, n_c):
    I_p = p["m_p"] * p["H_p"] ** 2 / 3  # pillar as a slender rod about its pivot
    v = dict(
        J=p["J"],
        I_p=I_p,
        h_p=p["h_p"],
        H_p=p["H_p"],
        k_s=p["k_s"],
        F_s0=F_s0,
        lam=p["gap"],
        R_e=R_e(p),
        mu=p["mu"],
        T_R=p["T_R"],
        e_r=p["runout"],
        w_l=p["lateral"],
        phi_e=p["phi_e"],
        v_eps=p["v_eps"],
        n_c=n_c,
    )
    # S.PARAMS order: the generated functions' arguments after the 4 states and N_a, N_b, F_b
    return [float(v[name]) for name in _generated()["acc"].args[7:]]


def static_state(p, n_c):
    """Preload F_s0 giving T_set with n_c calipers, and the static pad force [N]."""
    N = p["T_set"] / (n_c * 2 * p["mu"] * R_e(p))  # Eq. (5), z = 2 per caliper
    pst = (N / p["k"]) ** (1 / p["n"])
    th = math.asin((p["gap"] + pst) / p["h_p"])
    F_s0 = 2 * N * p["h_p"] / p["H_p"] + p["k_s"] * p["H_p"] * math.sin(th)
    return dict(F_s0=F_s0, N_static=N, F_static=p["mu"] * N, T_static=p["T_set"])


@dataclass
class DiscRun:
    t: np.ndarray
    y: np.ndarray
    N: np.ndarray
    F_f: np.ndarray
    T_B: np.ndarray
    shaft: np.ndarray  # 2 x len(t): shaft force vector (x horizontal, y up) [N]
    params: Params
    static: dict
    metrics: dict = field(default_factory=dict)
    stopped: bool = False
    info: dict = field(default_factory=dict)


def simulate(
    p: Params,
    t_end: float | None = None,
    rtol: float = 1e-6,
    atol_scale: float = 1.0,
    method: str | None = None,
) -> DiscRun:
    """Simulate one braking of the SIME 45K with parameters ``p`` (see :data:`SPECS`).

    ``method``: ``"compiled"`` (default where numba is installed,
    :mod:`brakelab.numeric.compiled`) or a scipy integrator (``"LSODA"``, the default
    without numba; ``"Radau"``), as in :func:`brakelab.numeric.drum_brake.simulate`.
    """
    for name in ("J", "omega", "mu", "T_R", "gap", "runout", "T_set"):
        SPECS[name].check(p[name])
    SPECS["arrangement"].check(p["arrangement"])
    n_c, ang = arrangements()[p["arrangement"]]
    if p["T_R"] < 0 and p["T_set"] <= -p["T_R"] and t_end is None:
        raise NoStopError(
            f"parameter T_set = {p['T_set']:g} N*m is not allowed while lowering "
            f"with T_R = {p['T_R']:g} N*m: the brake cannot stop the load"
        )
    st = static_state(p, n_c)
    G = _generated()
    vals = _vals(p, st["F_s0"], n_c)
    cp = (p["k"], p["n"], p["d_max"], p["p_max"])
    t_r = p["rise_time"]

    def forces(t, y):
        a = (*y[:4], 0.0, 0.0, 0.0, *vals)
        pp = np.asarray(G["pen"](*a), float).ravel()
        pr = np.asarray(G["rate"](*a), float).ravel()
        with np.errstate(invalid="ignore"):
            c = np.asarray(G["contact"](pp, pr, *cp), float).reshape(3, 2)
        Fb = st["F_s0"] * (1.0 - float(G["step"](t, 0.0, 0.0, t_r, 1.0)))  # Eq. (14)
        return c, Fb

    f_rhs, f_jac = _fused()
    extra = (*vals, *cp, t_r)
    TR = p["T_R"]

    def rhs(t, y):
        a0, a1, TB = f_rhs(t, *y[:4], *extra)
        return np.array([y[2], y[3], a0, a1, TB * y[2], -TR * y[2]])

    Jm = np.zeros((6, 6))
    Jm[0, 2] = Jm[1, 3] = 1.0

    def jac(t, y):
        Jm[2:4, :4] = np.reshape(f_jac(t, *y[:4], *extra), (2, 4))
        return Jm.copy()

    net = p["T_set"] + p["T_R"]
    T = brake_span(
        "disc",
        p["J"],
        p["omega"],
        p["T_set"],
        p["T_R"],
        t_r,
        t_end,
        4 * p["J"] * p["omega"] / max(net, 1.0) + 2 * t_r + 0.2,
    )
    budget = RhsBudget(
        MAX_RHS["disc-brake"],
        "disc-brake",
        f"the contact is too stiff for this span (k = {p['k']:g} N/m**{p['n']:g}, "
        f"n = {p['n']:g}, k_s = {p['k_s']:g} N/m, d_max = {p['d_max']:g} "
        "N*s/m); soften it or shorten --t-end",
        T,
    )
    y0 = np.array([0.0, 0.0, p["omega"], 0.0, 0.0, 0.0])
    ang_tol = 1e-9 / p["h_p"]
    atol = atol_scale * np.array([1e-7, ang_tol, 1e-6, 1e-5, 1e-3, 1e-3])

    w_stop = p["v_eps"] / R_e(p)  # below the regularisation speed the pads stick

    if method is None:
        method = "compiled" if compiled.available() else "LSODA"
    if method == "compiled":
        with np.errstate(all="ignore"):
            t, y, status, nfev = compiled.integrate(
                f_rhs, 2, extra, TR, y0, T, rtol, atol, 0.01, 2, w_stop, max_steps=budget.steps()
            )
        if status == -2:
            budget.spent(float(t[-1]))
        if status < 0 or not np.isfinite(y).all():
            raise SolverError(f"disc-brake integration failed: {compiled.STATUS.get(status)}")
        stopped, info = status == 1, dict(nfev=int(nfev), njev=0, steps=len(t), method="compiled")
    else:

        def stop(t, y):
            return y[2] - w_stop

        stop.terminal, stop.direction = True, -1
        sol = solve_ivp(
            budget.wrap(rhs),
            (0.0, T),
            y0,
            method=method,
            jac=jac,
            rtol=rtol,
            atol=atol,
            events=stop,
            max_step=0.01,
        )
        if sol.status < 0:
            raise SolverError(f"disc-brake integration failed: {sol.message}")
        t, y = sol.t, sol.y
        stopped = bool(sol.t_events[0].size)
        info = dict(nfev=sol.nfev, njev=sol.njev, steps=len(sol.t), method=method)
    z = np.zeros_like(t)
    a = (*y[:4], z, z, z, *vals)
    pen = np.asarray(G["pen"](*a), float).reshape(2, -1)
    prt = np.asarray(G["rate"](*a), float).reshape(2, -1)
    with np.errstate(invalid="ignore"):
        N = np.vstack(
            [np.asarray(G["contact"](pen[i], prt[i], *cp)[0], float).ravel() for i in range(2)]
        )
    w = y[2]
    R = np.broadcast_to(np.asarray(G["R"](*a), float), t.shape)
    reg = w * R / np.sqrt((w * R) ** 2 + p["v_eps"] ** 2)
    F_f = p["mu"] * N * reg
    T_B = n_c * R * F_f.sum(axis=0)
    # shaft force: each caliper's pads pull the disc along the tangent at its position
    F_tan = F_f.sum(axis=0)  # one caliper (the calipers move alike)
    pos = [ang + k * 2 * math.pi / n_c for k in range(n_c)]
    tx = sum(-math.sin(a) for a in pos)
    ty = sum(math.cos(a) for a in pos)
    shaft = np.vstack([F_tan * tx, F_tan * ty])
    run = DiscRun(t, y, N, F_f, T_B, shaft, p, st, stopped=stopped, info=info)
    run.metrics = metrics(run)
    return run


def metrics(run: DiscRun) -> dict:
    """As :func:`brakelab.numeric.drum_brake.metrics` (``braking_time`` from the first
    pad contact to the stop, ``t_stop`` from the release), per pad, plus the shaft force."""
    p, t, y = run.params, run.t, run.y
    t_stop = float(t[-1]) if run.stopped else None
    on = np.flatnonzero((run.N > 0).any(axis=0))
    t_c = float(t[on[0]]) if on.size else None
    # paper B's t_B: from the onset of the braking torque (first pad contact) to the stop
    tb = t_stop - t_c if (t_stop is not None and t_c is not None) else None
    te = t_stop if t_stop is not None else float(t[-1])
    if t_c is not None:
        lo = t_c + p["rise_time"] + 0.5 * max(te - t_c - p["rise_time"], 0.0)
        win = (t >= lo) & (t <= te)
        if win.sum() < 3:
            win = t >= t_c
        tw = t[win]
        T_ss = float(np.trapezoid(run.T_B[win], tw) / (tw[-1] - tw[0]))
        F_ss = float(np.trapezoid(run.F_f[0][win], tw) / (tw[-1] - tw[0]))
        N_ss = float(np.trapezoid(run.N[0][win], tw) / (tw[-1] - tw[0]))
    else:
        T_ss = F_ss = N_ss = 0.0
    Fst = run.static["F_static"]
    Kd = {"pad_a": float(run.F_f[0].max() / Fst), "pad_b": float(run.F_f[1].max() / Fst)}
    E0 = 0.5 * p["J"] * p["omega"] ** 2
    W_f, W_R = float(y[4, -1]), float(y[5, -1])
    res = (E0 + W_R - W_f - 0.5 * p["J"] * float(y[2, -1]) ** 2) / (E0 + abs(W_R))
    return dict(
        braking_time=tb,
        t_stop=t_stop,
        T_B_steady=T_ss,
        Kd=Kd,
        Kd_max=max(Kd.values()),
        Kd_torque=float(run.T_B.max() / run.static["T_static"]),
        shaft_force_peak=float(np.hypot(*run.shaft).max()),
        energy_residual=float(res),
        t_contact=t_c,
        F_N_steady=N_ss,
        F_B_steady=F_ss,
    )


# --- the model protocol (brakelab.numeric.protocol) -----------------------------------
def columns(run: DiscRun) -> dict:
    """The CLI's time series of a run: t, phi, omega, T_B, N_a, F_a, N_b, F_b, F_shaft (SI)."""
    return run_columns(
        run.t, run.y[0], run.y[2], run.T_B, run.N, run.F_f, ("a", "b"), F_shaft=np.hypot(*run.shaft)
    )


def case_names() -> list[str]:
    """The cases of ``data/sime45k.toml`` ([cases.NAME])."""
    return _CASES.case_names()


def check_geometry(p) -> None:
    """What any model of the SIME 45K needs: the pads on the disc, the disc part of J."""
    V.radii(p)
    if "D_disc" in p and p["R_o"] > p["D_disc"] / 2:
        n = V.given(p, ("R_o", "D_disc"))
        if n == "R_o":
            raise ParameterError(
                "R_o",
                f"{p['R_o']:g}",
                "m",
                f"must be <= D_disc/2 = {p['D_disc'] / 2:g} m (the pads on the disc)",
            )
        raise ParameterError(
            "D_disc",
            f"{p['D_disc']:g}",
            "m",
            f"must be >= 2 R_o = {2 * p['R_o']:g} m (the pads on the disc)",
        )
    V.at_most(p, "J_disc", "J", "kg*m**2", "the disc is part of the reduced inertia")


def check_physics(p) -> None:
    """The disc-brake's own check (:attr:`brakelab.numeric.protocol.Model.check_physics`):
    the geometry (:func:`check_geometry`), omega above the sticking speed, a pad contact that
    holds the static force within the pad lever."""
    check_geometry(p)
    w_stick = p["v_eps"] / R_e(p)
    if not p["omega"] > w_stick:
        raise ParameterError(
            "omega",
            f"{p['omega']:g}",
            "rad/s",
            f"must be > v_eps/R_e = {w_stick:g} rad/s (below it the pads stick at once)",
        )
    n_c, _ = arrangements()[p["arrangement"]]
    N = p["T_set"] / (n_c * 2 * p["mu"] * R_e(p))  # Eq. (5), as static_state
    pst = (N / p["k"]) ** (1 / p["n"])
    s = (p["gap"] + pst) / p["h_p"]
    if not s < 1:
        if p["gap"] >= p["h_p"]:
            raise ParameterError(
                "gap", f"{p['gap']:g}", "m", f"must be < h_p = {p['h_p']:g} m (the pad lever)"
            )
        raise ParameterError(
            "k",
            f"{p['k']:g}",
            f"N/m**{p['n']:g}",
            f"too soft: the static pad force {N:.4g} N would press the pad "
            f"(N/k)**(1/n) = {pst:.3g} m deep, beyond the pad lever h_p = {p['h_p']:g} m "
            "less the gap (a contact that cannot hold)",
        )


def _static_state(p) -> dict:
    """:func:`static_state` with the calipers of the arrangement ``p["arrangement"]``."""
    return static_state(p, arrangements()[p["arrangement"]][0])


#: the lumped disc brake on the model protocol. The CLI solves with scipy's LSODA (one
#: solve per process: loading numba and the compiled code costs more than it saves; the
#: two agree to 1e-3, tests/test_compiled.py)
MODEL = Model(
    name="disc-brake",
    summary="SIME 45K caliper disc brake; defaults: Table 5 inputs "
    "(--set arrangement=1|2|2*|3 for Fig. 13/14)",
    specs=SPECS,
    case="table5",
    cases=case_names,
    load=case,
    solver=simulate,
    metrics=RIGID_METRICS,
    columns=columns,
    check_physics=check_physics,
    static_state=_static_state,
    options={"method": "LSODA"},
)
MODELS = (MODEL,)


def gravity_asymmetry(p) -> dict:
    """What gravity can do to two opposed calipers (Fig. 13, arrangements 2 and 2*).

    The pads close along the disc axis (the moving pillar turns about an axis
    tangential to the disc, its pad line moving axially to first order); the disc
    axis is horizontal, so gravity has no component along the closing motion and
    does no work on it: both calipers close at the same instant whatever their
    position angle. Its only moment about the pillar pivot comes from the pillar
    tilting by the closing angle theta_c = asin((gap + p_static)/h_p):
    ``m_p g H_p sin(theta_c)`` at most (centre of mass no higher than the pillar's
    spring end), against the spring's ``F_s0 H_p``. Returns
    those moments, their ratio (the relative change of one caliper's pad force, hence
    of its friction force) and the shaft force that a difference of that size would
    leave, ``ratio * 2 F_B`` (F_B: one pad's friction force with two calipers).
    """
    n_c = 2
    st = static_state(p, n_c)
    pst = (st["N_static"] / p["k"]) ** (1 / p["n"])
    th = math.asin((p["gap"] + pst) / p["h_p"])
    M_g = p["m_p"] * p["g"] * p["H_p"] * math.sin(th)  # centre of mass at most at the top
    M_s = st["F_s0"] * p["H_p"]
    ratio = M_g / M_s
    return dict(
        axial_gravity=0.0,
        theta_c=th,
        M_gravity=M_g,
        M_spring=M_s,
        ratio=ratio,
        shaft_force=ratio * 2 * st["F_static"],
        weight=p["m_total"] * p["g"],
    )


def shaft_force_layout(run: DiscRun, positions) -> float:
    """Peak shaft force [N] of a run's calipers placed at ``positions`` [rad, from the
    horizontal] instead of its own arrangement (Fig. 13 readings, e.g. two calipers at
    ``alpha`` and ``pi - alpha``, mirrored about the vertical).

    Every caliper of a run moves alike, so each pulls the disc along the tangent at its
    position with the same force ``F_f[0] + F_f[1]`` (its two pads); the shaft carries the
    vector sum, ``F (sum of -sin a, sum of cos a)``.
    """
    F_tan = run.F_f.sum(axis=0)
    tx = sum(-math.sin(a) for a in positions)
    ty = sum(math.cos(a) for a in positions)
    return float(np.abs(F_tan).max() * math.hypot(tx, ty))
