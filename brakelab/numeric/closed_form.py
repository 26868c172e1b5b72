"""Paper B's closed-form relations as fast, checked numpy functions.

Every formula here is generated from :mod:`brakelab.symbolic.closed_form` by
:func:`brakelab.codegen.numeric_function`; nothing is written twice. The public
functions check their inputs against :data:`SPECS` (one clear
:class:`~brakelab.errors.ParameterError` for a bad value) and broadcast over numpy
arrays.

References: paper B, Eqs. (3)-(8), (12), (13), (19).
"""

from __future__ import annotations

import numpy as np

from brakelab.codegen import generated as _kept_source
from brakelab.codegen import numeric_function
from brakelab.errors import NoStopError, ParameterError
from brakelab.params import ParamSpec

#: What each closed-form parameter may be (SI units).
SPECS: dict[str, ParamSpec] = {
    p.name: p
    for p in (
        ParamSpec(
            "J",
            "kg*m**2",
            0,
            1e4,
            lo_open=True,
            description="reduced moment of inertia at the brake shaft",
            latex="J",
        ),
        ParamSpec(
            "omega",
            "rad/s",
            0,
            1e3,
            lo_open=True,
            description="angular velocity of the drum/disc when braking starts",
            latex=r"\omega",
        ),
        ParamSpec("T_B", "N*m", 0, 1e5, lo_open=True, description="braking torque", latex="T_B"),
        ParamSpec(
            "T_R", "N*m", 0, 1e5, description="reaction (load) torque, magnitude", latex="T_R"
        ),
        ParamSpec(
            "mu", "1", 0, 1, lo_open=True, description="coefficient of friction", latex=r"\mu"
        ),
        ParamSpec("R_d", "m", 0, 2, lo_open=True, description="drum radius", latex="R_d"),
        ParamSpec("R_o", "m", 0, 2, lo_open=True, description="outer friction radius", latex="R_o"),
        ParamSpec("R_i", "m", 0, 2, lo_open=True, description="inner friction radius", latex="R_i"),
        ParamSpec("k_f", "1", 0.5, 1.5, description="pad-shape coefficient", latex="k_f"),
        ParamSpec("z", "1", 1, 8, description="number of friction pairs", latex="z"),
        ParamSpec(
            "J_drum", "kg*m**2", 0, 1e3, lo_open=True, description="drum inertia", latex=r"J_{drum}"
        ),
        ParamSpec(
            "J_disc", "kg*m**2", 0, 1e3, lo_open=True, description="disc inertia", latex=r"J_{disc}"
        ),
        ParamSpec(
            "mode",
            "",
            choices=("lifting", "lowering"),
            description="load lifting (T_B + T_R) or load descent (T_B - T_R)",
        ),
    )
}

SIGN = {"lifting": 1.0, "lowering": -1.0}


def check(**values):
    """Check each named value (scalar or array) against :data:`SPECS`."""
    for name, x in values.items():
        spec = SPECS[name]
        if spec.choices:
            spec.check(x)
            continue
        a = np.asarray(x, dtype=float)
        bad = ~np.isfinite(a)
        bad |= (a <= spec.lo) if spec.lo_open else (a < spec.lo)
        bad |= (a >= spec.hi) if spec.hi_open else (a > spec.hi)
        if bad.any():
            v = a[bad].flat[0] if a.ndim else float(a)
            raise ParameterError(name, f"{v:g}", spec.unit, spec.allowed())


# --- generated functions (built once, on first use; kept on disk as source) -------------
@_kept_source
def _generated():
    import sympy as sp

    from brakelab.symbolic import closed_form as S

    bt = S.braking_time().result.rhs
    (n1,) = sp.solve(S.drum_torque().result, S.N_1)
    (n2,) = sp.solve(S.eq5, S.N_2)
    wear = S.friction_radius_uniform_wear().result.rhs
    pres = S.friction_radius_uniform_pressure().result.rhs
    return dict(
        t_B=numeric_function(
            bt,
            [S.J, S.omega, S.T_B, S.T_R, S.s],
            "t_B_eq3",
            "Braking time, paper B Eq. (3).",
            "t_B [s]",
            paper="B",
        ),
        T_B1=numeric_function(
            S.drum_torque().result.rhs,
            [S.mu_1, S.N_1, S.D_d],
            "T_B1_eq4",
            "Drum-brake torque, Eq. (4).",
            "T_B1 [N*m]",
        ),
        N_1=numeric_function(
            n1,
            [S.T_B1, S.mu_1, S.D_d],
            "N_1_eq4",
            "Normal force on one shoe, Eq. (4) solved for N_1.",
            "N_1 [N]",
        ),
        N_2=numeric_function(
            n2,
            [S.T_B2, S.z, S.mu_2, S.R_e],
            "N_2_eq5",
            "Normal force on one pad, Eq. (5) solved for N_2.",
            "N_2 [N]",
        ),
        R_e=numeric_function(
            S.eq6.rhs,
            [S.R_ave, S.k_f],
            "R_e_eq6",
            "Equivalent friction radius, Eq. (6).",
            "R_e [m]",
        ),
        R_wear=numeric_function(
            wear,
            [S.R_o, S.R_i],
            "R_ave_eq7",
            "Average friction radius, uniform wear, Eq. (7).",
            "R_ave [m]",
        ),
        R_pressure=numeric_function(
            pres,
            [S.R_o, S.R_i],
            "R_ave_uniform_pressure",
            "Average friction radius, uniform pressure (the correct form of Eq. (8)).",
            "R_ave [m]",
        ),
        R_eq8_printed=numeric_function(
            S.R_ave_eq8_printed,
            [S.R_o, S.R_i],
            "R_ave_eq8_printed",
            "Eq. (8) as printed (not a friction radius).",
            "[m]",
        ),
        t_B2=numeric_function(
            S.time_disc_vs_drum().result.rhs,
            [S.t_B1, S.J_1, S.J_drum, S.J_disc],
            "t_B2_eq12",
            "Disc-brake braking time from the drum brake's, Eq. (12).",
            "t_B2 [s]",
        ),
        N2_over_N1=numeric_function(
            S.normal_force_ratio().result.rhs / S.N_1,
            [S.R_d, S.R_e],
            "N2_over_N1_eq13",
            "Normal-force ratio N_2/N_1, Eq. (13).",
            "[-]",
        ),
        T_R=numeric_function(
            S.reaction_torque().result.rhs,
            [S.Q, S.g, S.D, S.beta, S.u_M],
            "T_R_eq19",
            "Reaction torque, Eq. (19) with the load weight Q g.",
            "T_R [N*m]",
        ),
    )


def generated() -> dict:
    """The generated functions by short name (their docstrings give argument order)."""
    return dict(_generated())


# --- public, checked API -----------------------------------------------------------------
def braking_time(J, omega, T_B, T_R=0.0, mode="lifting", stop_required=True):
    """Braking time t_B = J omega / (T_B +- T_R), paper B Eq. (3).

    Parameters
    ----------
    J : float or array
        Reduced moment of inertia [kg*m**2].
    omega : float or array
        Angular velocity when braking starts [rad/s].
    T_B : float or array
        Braking torque, constant [N*m].
    T_R : float or array
        Reaction torque magnitude [N*m]; it helps the brake while lifting and
        opposes it while lowering.
    mode : {"lifting", "lowering"}
        Sign of T_R in Eq. (1).
    stop_required : bool
        If True (default), a brake that cannot stop the load (``T_B <= T_R``
        while lowering) raises :class:`~brakelab.errors.NoStopError`; if False,
        ``inf`` is returned there (for plotting).

    Returns
    -------
    t_B : float or array [s]

    Examples
    --------
    >>> round(braking_time(1.245, 73.3, 373.14, 213.2, "lifting"), 4)
    0.1556
    >>> round(braking_time(1.245, 73.3, 373.14, 213.2, "lowering"), 4)
    0.5706
    """
    check(J=J, omega=omega, T_B=T_B, T_R=T_R, mode=mode)
    net = np.asarray(T_B, dtype=float) + SIGN[mode] * np.asarray(T_R, dtype=float)
    if np.any(net <= 0):
        if stop_required:
            tb = np.broadcast_to(np.asarray(T_B, dtype=float), net.shape)[net <= 0].flat[0]
            tr = np.broadcast_to(np.asarray(T_R, dtype=float), net.shape)[net <= 0].flat[0]
            raise NoStopError(
                f"parameter T_B = {tb:g} N*m is not allowed while lowering with "
                f"T_R = {tr:g} N*m: the brake cannot hold the load (T_B must exceed T_R; "
                "no stop)"
            )
    with np.errstate(divide="ignore", invalid="ignore"):
        tb = _generated()["t_B"](J, omega, T_B, T_R, SIGN[mode])
    tb = np.where(net > 0, tb, np.inf)
    return tb.item() if tb.ndim == 0 else tb


def drum_torque(mu, N_1, D_d):
    """Drum-brake torque T_B1 = mu N_1 D_d of two shoes, Eq. (4) [N*m].

    >>> round(drum_torque(0.42, 1000.0, 0.3), 6)
    126.0
    """
    check(mu=mu, R_d=np.asarray(D_d) / 2)
    return _scalar(_generated()["T_B1"](mu, N_1, D_d))


def drum_normal_force(T_B, mu, D_d):
    """Normal force on one shoe N_1 = T_B / (mu D_d), Eq. (4) [N].

    >>> round(drum_normal_force(373.14, 0.33, 0.300), 2)
    3769.09
    """
    check(T_B=T_B, mu=mu, R_d=np.asarray(D_d) / 2)
    return _scalar(_generated()["N_1"](T_B, mu, D_d))


def disc_normal_force(T_B, mu, R_e, z=2):
    """Normal force on one pad N_2 = T_B / (z mu R_e), Eq. (5) [N].

    >>> round(disc_normal_force(490.33, 0.42, 0.135), 2)
    4323.9
    """
    check(T_B=T_B, mu=mu, R_o=R_e, z=z)
    return _scalar(_generated()["N_2"](T_B, z, mu, R_e))


def friction_radius(R_o, R_i, law="wear"):
    """Average friction radius R_ave of an annular pad [m].

    Parameters
    ----------
    R_o, R_i : float or array
        Outer and inner friction radius [m], ``R_i < R_o``.
    law : {"wear", "pressure", "eq8-printed"}
        ``wear``: uniform wear, Eq. (7); ``pressure``: uniform pressure,
        (2/3)(R_o^3 - R_i^3)/(R_o^2 - R_i^2), the correct form of Eq. (8);
        ``eq8-printed``: Eq. (8) as the paper prints it, for comparison only.

    >>> round(friction_radius(0.155, 0.115, "wear"), 4)
    0.135
    >>> round(friction_radius(0.155, 0.115, "pressure"), 5)
    0.13599
    """
    check(R_o=R_o, R_i=R_i)
    if np.any(np.asarray(R_i) >= np.asarray(R_o)):
        ri = np.broadcast_to(np.asarray(R_i, float), np.broadcast(R_i, R_o).shape)
        ro = np.broadcast_to(np.asarray(R_o, float), ri.shape)
        k = np.flatnonzero(ri >= ro)[0]
        raise ParameterError(
            "R_i",
            f"{ri.flat[k]:g}",
            "m",
            f"must be < R_o = {ro.flat[k]:g} m (inner radius below outer)",
        )
    key = {"wear": "R_wear", "pressure": "R_pressure", "eq8-printed": "R_eq8_printed"}
    if law not in key:
        raise ParameterError("law", law, "", "one of wear, pressure, eq8-printed")
    return _scalar(_generated()[key[law]](R_o, R_i))


def equivalent_radius(R_ave, k_f=1.0):
    """R_e = R_ave k_f, Eq. (6) [m]."""
    check(k_f=k_f)
    return _scalar(_generated()["R_e"](R_ave, k_f))


def disc_braking_time_from_drum(t_B1, J_1, J_drum, J_disc):
    """t_B2 = t_B1 (1 - (J_drum - J_disc)/J_1), Eq. (12) [s]."""
    check(J=J_1, J_drum=J_drum, J_disc=J_disc)
    return _scalar(_generated()["t_B2"](t_B1, J_1, J_drum, J_disc))


def normal_force_ratio(R_d, R_e):
    """N_2/N_1 = R_d/R_e for equal torques and friction, z = 2, Eq. (13) [-]."""
    check(R_d=R_d, R_o=R_e)
    return _scalar(_generated()["N2_over_N1"](R_d, R_e))


def reaction_torque(Q, D, u_M, eta_M, mode, g=9.80665):
    """Reaction torque at the brake shaft, Eq. (19) with the weight Q g [N*m].

    ``beta = 1/eta_M`` while lifting and ``eta_M`` while lowering, as the paper says.
    """
    beta = 1.0 / eta_M if mode == "lifting" else eta_M
    return _scalar(_generated()["T_R"](Q, g, D, beta, u_M))


def _scalar(x):
    a = np.asarray(x)
    return a.item() if a.ndim == 0 else a
