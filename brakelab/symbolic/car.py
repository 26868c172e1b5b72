"""Paper A, sec. 3: the three-mass model of the differential braking device, derived.

Paper A: V.A. Ryzhikov, D.Y. Batyshchev, "Differential Braking Device", Procedia
Engineering 206 (2017) 1570-1576, doi:10.1016/j.proeng.2017.10.679.

Generalized coordinates (linear, reduced to the wheel): ``X1`` the car mass ``m1``;
``X2``, ``X3`` the braked wheels with their brake drums and the reduced masses of
the hydraulic pumps ``m2``, ``m3``; two elastic links ``C_T`` (shafts and rollers)
between ``m1`` and ``m2``, ``m1`` and ``m3``.

What is *derived* here rather than typed in:

- Eq. (4), Lagrange's equations of the second kind, from T (Eq. 1), Pi (Eq. 2) and
  the generalized forces of the virtual work
  ``dW = -F_B dX1 - (F_T2 + F_CT) dX2 - (F_T3 + F_CT) dX3`` (the paper's print puts
  the air resistance ``F_B`` on the car row and the braking force ``F_T`` and the
  car's resistance ``F_CT`` on each pump row; we keep that placement).
- Eq. (3), the reduced pump mass, from the kinetic energy of ``n_p`` rollers.
- Eq. (5), the braking force, from the power balance of a pump.
- Eq. (6), the pressure, from the flow balance of the pressure line, in two
  readings: the steady balance, and with the compressibility ``beta V dP/dt``.
- The state equations of the standard brake (constant ``F_T``) and of the
  differential brake (one pressure for both pumps), and the Jacobian of the
  latter, all lambdified by :mod:`brakelab.numeric.car`.

Sign convention: every resisting force is a magnitude; it acts against the
velocity of the mass it acts on. ``d2``, ``d3`` (+1/-1) are the directions of
sliding of the pumps and ``s2``, ``s3`` (0/1) say whether a pump is stuck (stopped
and held by friction); the numeric layer switches them at events.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic.notation import symbol

# --- symbols (paper A's names) ------------------------------------------------------
t = symbol("t", "s", "time", paper="A", nonnegative=True)
m1 = symbol(
    "m1", "kg", "car mass reduced to the wheel shaft", paper="A", positive=True, latex="m_1"
)
m2 = symbol(
    "m2",
    "kg",
    "reduced mass of the first hydraulic pump (and braked wheel)",
    paper="A",
    positive=True,
    latex="m_2",
)
m3 = symbol(
    "m3",
    "kg",
    "reduced mass of the second hydraulic pump (and braked wheel)",
    paper="A",
    positive=True,
    latex="m_3",
)
C_T = symbol(
    "C_T",
    "N/m",
    "reduced stiffness of shafts and rollers (each link)",
    paper="A",
    positive=True,
    latex="C_T",
)
F_B = symbol("F_B", "N", "air resistance force on the car", paper="A", latex="F_B")
F_CT = symbol(
    "F_CT", "N", "resistance force of the car, per braked wheel", paper="A", latex="F_{CT}"
)
F_T = symbol("F_T", "N", "braking force on a car wheel", paper="A", latex="F_T")
F_T2 = symbol("F_T2", "N", "braking force on pump/wheel 2", paper="A", latex="F_{T2}")
F_T3 = symbol("F_T3", "N", "braking force on pump/wheel 3", paper="A", latex="F_{T3}")
k_B = symbol(
    "k_B",
    "N*s**2/m**2",
    "air-resistance factor, F_B = k_B v1^2",
    paper="A",
    nonnegative=True,
    latex="k_B",
)
J_r = symbol(
    "J_r", "kg*m**2", "moment of inertia of a roller", paper="A", positive=True, latex="J_r"
)
n_p = symbol("n_p", "1", "number of rollers", paper="A", positive=True, latex="n_p")
i = symbol("i", "1", "reduction ratio of the toothed gearing", paper="A", positive=True)
R_r = symbol("R_r", "m", "roller radius", paper="A", positive=True, latex="R_r")
R_T = symbol(
    "R_T", "m", "brake drum radius (undefined in the paper)", paper="A", positive=True, latex="R_T"
)
R_K = symbol("R_K", "m", "wheel radius", paper="A", positive=True, latex="R_K")
P = symbol("P", "Pa", "pressure of the working liquid", paper="A", latex="P")
P_0 = symbol(
    "P_0",
    "Pa",
    "accumulator pre-pressure of the pressure line",
    paper="A",
    nonnegative=True,
    latex="P_0",
)
q = symbol("q", "m**3", "volumetric constant of a pump (per revolution)", paper="A", positive=True)
eta = symbol("eta", "1", "efficiency of the drive", paper="A", positive=True, latex=r"\eta")
C_DR = symbol(
    "C_DR", "m**3/(s*Pa)", "throttle flow coefficient", paper="A", positive=True, latex="C_{DR}"
)
C_U = symbol(
    "C_U",
    "m**3/(s*Pa)",
    "leakage coefficient of the pumps",
    paper="A",
    nonnegative=True,
    latex="C_U",
)
beta = symbol(
    "beta",
    "1/Pa",
    "elasticity (compressibility) coefficient of the hydraulics",
    paper="A",
    positive=True,
    latex=r"\beta",
)
V = symbol("V", "m**3", "volume of hydraulic liquid", paper="A", positive=True)
omega_p = symbol(
    "omega_p", "rad/s", "rotary speed of a hydraulic pump", paper="A", latex=r"\omega_p"
)
omega_r = symbol("omega_r", "rad/s", "rotary speed of a roller", paper="A", latex=r"\omega_r")
v = symbol("v", "m/s", "speed of a braked wheel (reduced coordinate)", paper="A")
n = symbol("n", "1", "number of hydraulic pumps", paper="A", positive=True, integer=True)

d2, d3 = sp.symbols("d2 d3")  # sliding directions (+1 / -1)
s2, s3 = sp.symbols("s2 s3")  # stuck flags (0 sliding, 1 stuck)

X1, X2, X3 = (sp.Function(f"X{k}")(t) for k in (1, 2, 3))
COORDS = (X1, X2, X3)
MASSES = (m1, m2, m3)

# state symbols of the numeric layer (X, v, P, and the two work integrals)
x1, x2, x3 = (symbol(f"X{k}", "m", f"generalized coordinate X{k}", paper="A") for k in (1, 2, 3))
v1, v2, v3 = (symbol(f"v{k}", "m/s", f"velocity dX{k}/dt", paper="A") for k in (1, 2, 3))
W_R = symbol("W_R", "J", "work done by the resistances F_B, F_CT", paper="A")
W_T = symbol("W_T", "J", "work done by the braking forces F_T2, F_T3", paper="A")


# --- the paper's equations as a careful reading gives them (signs resolved) --------
T_eq1 = m1 / 2 * X1.diff(t) ** 2 + m2 / 2 * X2.diff(t) ** 2 + m3 / 2 * X3.diff(t) ** 2  # Eq. (1)
Pi_eq2 = C_T / 2 * (X1 - X2) ** 2 + C_T / 2 * (X1 - X3) ** 2  # Eq. (2)
m2_eq3_printed = J_r * i**2 * n_p / R_r**2  # Eq. (3)
F_T_eq5_printed = P * q * eta * i * R_T / (2 * sp.pi * R_r * R_K)  # Eq. (5)


def eq4_hand(F2=F_T, F3=F_T):
    """Eq. (4) as the paper prints it, with the lost operators and signs restored.

    ``m1 X1'' + C_T (X1-X2) + C_T (X1-X3) = -F_B``,
    ``m2 X2'' - C_T (X1-X2) = -F_T - F_CT``, ``m3 X3'' - C_T (X1-X3) = -F_T - F_CT``.
    """
    a = [c.diff(t, 2) for c in COORDS]
    return (
        sp.Eq(m1 * a[0] + C_T * (X1 - X2) + C_T * (X1 - X3), -F_B),
        sp.Eq(m2 * a[1] - C_T * (X1 - X2), -F2 - F_CT),
        sp.Eq(m3 * a[2] - C_T * (X1 - X3), -F3 - F_CT),
    )


@dataclass(frozen=True)
class Derived:
    """A derived relation: the result, the steps, the assumptions."""

    result: object
    steps: tuple
    assumptions: tuple = ()


# --- derivations ----------------------------------------------------------------------
@derivation
def lagrange_equations() -> Derived:
    """Eq. (4) from T (Eq. 1), Pi (Eq. 2) and the generalized forces.

    ``d/dt dL/dX_j' - dL/dX_j = Q_j``, ``L = T - Pi``, with ``Q_j`` the coefficient of
    ``dX_j`` in the virtual work of the forces that are not in Pi:
    ``dW = -F_B dX1 - (F_T2 + F_CT) dX2 - (F_T3 + F_CT) dX3`` (all acting against
    positive motion, i.e. forward driving of the car).
    """
    L = T_eq1 - Pi_eq2
    dX = sp.symbols("delta_X1:4")
    dW = -F_B * dX[0] - (F_T2 + F_CT) * dX[1] - (F_T3 + F_CT) * dX[2]
    Q = [sp.expand(dW).coeff(d) for d in dX]
    eqs = []
    for c, Qj in zip(COORDS, Q, strict=True):
        lhs = sp.diff(L.diff(c.diff(t)), t) - L.diff(c)
        eqs.append(sp.Eq(sp.expand(lhs), Qj))
    return Derived(
        tuple(eqs),
        (sp.Eq(sp.Symbol("L"), L), sp.Eq(sp.Symbol("delta W"), dW)),
        (
            "stationary bilateral constraints, no damping in the links, constant "
            "masses, no backlash (paper A, sec. 3)",
            "F_B on the car, F_T and F_CT on each pump row, as printed",
        ),
    )


@derivation
def reduced_pump_mass() -> Derived:
    """Eq. (3) from the kinetic energy of ``n_p`` rollers turning at ``omega_r = i v / R_r``.

    ``n_p J_r omega_r^2 / 2 = m2 v^2 / 2``  gives  ``m2 = J_r i^2 n_p / R_r^2``.
    """
    T_rollers = n_p * J_r * omega_r**2 / 2
    kin = sp.Eq(omega_r, i * v / R_r)
    m = sp.Symbol("m")
    (sol,) = sp.solve(sp.Eq(T_rollers.subs(omega_r, kin.rhs), m * v**2 / 2), m)
    return Derived(
        sp.Eq(m2, sol),
        (kin, sp.Eq(T_rollers, m * v**2 / 2)),
        (
            "the roller speed is i v / R_r, i.e. v is the speed at the roller "
            "circumference reduced through the gearing",
        ),
    )


@derivation
def braking_force() -> Derived:
    """Eq. (5) from the power balance of one pump.

    A pump of displacement ``q`` per revolution at pressure ``P`` takes the torque
    ``P q / (2 pi)``. Its shaft turns at ``omega_p = i R_T v / (R_r R_K)`` (the wheel
    at ``v / R_K``, the drum surface at ``R_T v / R_K``, the roller at that over
    ``R_r``, the pump through the gearing ``i``). With the drive efficiency ``eta``
    applied as the paper does (a factor), ``F_T v = eta P q omega_p / (2 pi)``.
    """
    kin = sp.Eq(omega_p, i * R_T * v / (R_r * R_K))
    power = sp.Eq(F_T * v, eta * P * q / (2 * sp.pi) * kin.rhs)
    (sol,) = sp.solve(power, F_T)
    return Derived(
        sp.Eq(F_T, sol),
        (kin, power),
        (
            "eta multiplies the pump torque as printed; a pump driven by the "
            "wheel would strictly need 1/eta (only the product eta*q*i enters)",
        ),
    )


def pump_speed_ratio():
    """``u = omega_p / v = i R_T / (R_r R_K)`` [1/m] (the kinematics behind Eq. 5)."""
    return i * R_T / (R_r * R_K)


@derivation
def pressure() -> Derived:
    """Eq. (6): flow balance of the common pressure line of ``n`` pumps.

    Flow in: ``sum_j q omega_j / (2 pi)``; out: throttle ``C_DR (P - P_0)`` and leakage
    ``C_U (P - P_0)``; stored: ``beta V dP/dt``. The pressure is counted from the
    accumulator pre-pressure ``P_0`` that keeps the line charged (paper A, sec. 2).
    ``result`` holds both readings: the compressible balance (a state equation for
    P) and its steady state, which is the printed Eq. (6) (with ``P_0 = 0``).
    """
    w = sp.symbols("omega_1:3")
    Q_in = sum(q * wj / (2 * sp.pi) for wj in w)
    Pf = sp.Function("P")(t)
    dyn = sp.Eq(beta * V * Pf.diff(t), Q_in - (C_DR + C_U) * (Pf - P_0))
    (steady,) = sp.solve(dyn.subs(Pf.diff(t), 0).subs(Pf, P), P)
    return Derived(
        {"compressible": dyn, "steady": sp.Eq(P, steady)},
        (sp.Eq(sp.Symbol("Q_in"), Q_in),),
        (
            "gear pumps of equal displacement q; leakage proportional to the "
            "pressure; bulk elasticity beta = 1/K of the liquid",
            "in the Laplace operator s = d/dt, P = sum q omega/(2 pi (C_DR + C_U + "
            "beta V s)): the printed denominator",
        ),
    )


def accelerations() -> tuple:
    """Eq. (4) solved for ``(X1'', X2'', X3'')``, in state symbols, forces as symbols."""
    eqs = lagrange_equations().result
    acc = [c.diff(t, 2) for c in COORDS]
    sol = sp.solve(eqs, acc, dict=True)[0]
    rep = {X1.diff(t): v1, X2.diff(t): v2, X3.diff(t): v3, X1: x1, X2: x2, X3: x3}
    return tuple(sp.simplify(sol[a].subs(rep)) for a in acc)


@dataclass(frozen=True)
class StateModel:
    """State equations ``y' = f(y, params)`` and their Jacobian (sympy)."""

    states: tuple
    params: tuple
    modes: tuple
    rhs: sp.Matrix
    jac: sp.Matrix
    forces: dict


@derivation
def state_model(system: str) -> StateModel:
    """The first-order state equations of one brake system.

    ``system``: ``"standard"`` (constant F_T on each sliding pump), ``"steady"``
    (differential brake, Eq. 6 steady) or ``"compressible"`` (differential brake,
    pressure state ``P`` of Eq. 6 with ``beta V dP/dt``).

    States: ``X1 X2 X3 v1 v2 v3 [P] W_R W_T``; ``W_R``/``W_T`` integrate the power of
    the resistances and of the braking forces (for the energy audit). A stuck pump
    (``s_j = 1``) has zero acceleration; its static force is the link's.
    """
    a1, a2, a3 = accelerations()
    u = pump_speed_ratio()
    if system == "standard":
        F2mag = F3mag = F_T
        extra_states, extra_rhs = (), ()
        params = (m1, m2, m3, C_T, k_B, F_CT, F_T)
    else:
        # Eq. (5) with F_T = eta P q omega_p/(2 pi v): F_Tj = eta q u P / (2 pi), for both
        F_per_P = braking_force().result.rhs.subs(P, 1)
        w2, w3 = u * v2, u * v3  # pump speeds, omega_j = u v_j
        eq6 = pressure()
        params = (m1, m2, m3, C_T, k_B, F_CT, q, eta, i, R_T, R_r, R_K, P_0, C_DR, C_U)
        if system == "steady":
            Pst = eq6.result["steady"].rhs.subs(
                {sp.Symbol("omega_1"): w2, sp.Symbol("omega_2"): w3}
            )
            F2mag = F3mag = F_per_P * Pst
            extra_states, extra_rhs = (), ()
        elif system == "compressible":
            dyn = eq6.result["compressible"]
            Pf = sp.Function("P")(t)
            (dP,) = sp.solve(dyn, Pf.diff(t))
            dP = dP.subs({sp.Symbol("omega_1"): w2, sp.Symbol("omega_2"): w3, Pf: P})
            F2mag = F3mag = F_per_P * P
            extra_states, extra_rhs = (P,), (dP,)
            params = params + (beta, V)
        else:
            raise ValueError(f"unknown system {system!r}")
    F2 = d2 * F2mag + d2 * F_CT  # total resisting force on pump row 2
    F3 = d3 * F3mag + d3 * F_CT
    FB = k_B * v1**2  # air resistance, acts while v1 > 0
    subs = {F_B: FB, F_T2: d2 * F2mag, F_T3: d3 * F3mag}
    acc = [a1.subs(subs), (1 - s2) * a2.subs(subs), (1 - s3) * a3.subs(subs)]
    # power of the resistances and of the braking forces (magnitudes times speeds)
    dW_R = FB * v1 + F_CT * (d2 * v2 + d3 * v3)
    dW_T = F2mag * d2 * v2 + F3mag * d3 * v3
    states = (x1, x2, x3, v1, v2, v3, *extra_states, W_R, W_T)
    rhs = sp.Matrix([v1, v2, v3, *acc, *extra_rhs, dW_R, dW_T])
    jac = rhs.jacobian(states)
    forces = {
        "F_T2": F2mag,
        "F_T3": F3mag,
        "F_C12": C_T * (x1 - x2),
        "F_C13": C_T * (x1 - x3),
        "F_2": F2,
        "F_3": F3,
    }
    return StateModel(states, params, (d2, d3, s2, s3), rhs, jac, forces)


def mass_stiffness():
    """Mass and stiffness matrices of Eqs. (1), (2): ``T = v'Mv/2``, ``Pi = x'Kx/2``."""
    xs = sp.Matrix(COORDS)
    vs = xs.diff(t)
    M = sp.hessian(T_eq1, list(vs))
    K = sp.hessian(Pi_eq2, list(xs))
    return M, K


@derivation
def symmetric_mode() -> Derived:
    """Natural frequency of the in-phase elastic mode (``X2 = X3``), from ``det(K - w^2 M) = 0``.

    Eigenvalues of ``M^-1 K`` with ``m3 = m2``: ``0`` (rigid), ``C_T/m2`` (the pumps in
    antiphase, m1 at rest) and ``C_T (m1 + 2 m2)/(m1 m2)`` (pumps against the car).
    """
    M, K = mass_stiffness()
    w2 = sp.Symbol("omega^2")
    poly = sp.factor((K - w2 * M).subs(m3, m2).det())
    roots = sp.solve(poly, w2)
    return Derived(tuple(sp.simplify(r) for r in roots), (sp.Eq(poly, 0),))
