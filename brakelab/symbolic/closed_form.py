r"""Paper B, section 2: the closed-form relations of braking, derived with sympy.

Paper B: "3-D computer research and comparative analysis of dynamic aspects of
drum brakes and caliper disc brakes" (crane hoisting mechanisms; SolidWorks Motion
with the ADAMS solver). The copy the project works from gives no authors, journal or
DOI.

The key relations, as paper B numbers them (``s = +1`` lifting, ``-1`` lowering):

.. math::

   T_B + s T_R = T_i \quad (1), \qquad T_i = \frac{J \omega}{t_B} \quad (2), \qquad
   t_B = \frac{J \omega}{T_B + s T_R} \quad (3)

.. math::

   T_{B1} = \mu_1 N_1 D_d \quad (4), \qquad T_{B2} = z \mu_2 N_2 R_e \quad (5), \qquad
   R_e = R_{ave} k_f \quad (6), \qquad R_{ave} = \frac{R_o + R_i}{2} \quad (7)

.. math::

   t_{B2} = t_{B1} \left(1 - \frac{J_{drum} - J_{disc}}{J_1}\right) \quad (12), \qquad
   N_2 = N_1 \frac{R_d}{R_e} \quad (13)

What is *derived* here rather than typed in:

- Eq. (3) (braking time) by integrating the equation of motion, Eq. (1), with
  constant torques; Eq. (2) falls out as the constant deceleration.
- Eq. (4) from the torques of two shoes at the drum radius.
- Eqs. (7) and (8) (average friction radius) by integrating the pressure over an
  annular pad, for uniform wear (``p r = const``) and uniform pressure
  (``p = const``). The printed Eq. (8) is kept as :data:`R_ave_eq8_printed` and
  shown to differ from the derived one.
- Eq. (10) from Eq. (9) under the paper's assumptions, Eq. (12) from
  Eqs. (10)-(11), and Eq. (13) from Eqs. (4)-(5) under ``T_B1 = T_B2``,
  ``mu_1 = mu_2``, ``z = 2``.
- Eq. (19) (reaction torque) from the power balance of the hoist; the printed
  form needs ``Q`` as a weight, not a mass.

The sign of the reaction torque is the symbol ``s``: ``s = +1`` while lifting
(the load helps the brake), ``s = -1`` while lowering (the load drives the drum),
as in the paper's ``T_B +- T_R``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic.brake_symbols import (  # the brakes' shared symbols
    J,
    mu,
    omega,
    t,
)
from brakelab.symbolic.notation import symbol

# --- symbols (names as in paper B's nomenclature) ---------------------------------
T_B = symbol("T_B", "N*m", "braking torque", positive=True)
T_R = symbol("T_R", "N*m", "total reaction (load) torque, magnitude", nonnegative=True)
T_i = symbol("T_i", "N*m", "total inertia torque of the rotating and reciprocating bodies")
epsilon = symbol("epsilon", "rad/s**2", "angular deceleration during braking")
t_B = symbol("t_B", "s", "braking time", positive=True)
s = symbol("s", "1", "sign of the reaction torque: +1 load lifting, -1 load descent")

mu_1 = symbol("mu_1", "1", "friction coefficient, drum brake", positive=True)
mu_2 = symbol("mu_2", "1", "friction coefficient, disc brake", positive=True)
N_1 = symbol("N_1", "N", "normal force at one shoe-drum contact", positive=True)
N_2 = symbol("N_2", "N", "normal axial force at one pad-disc friction pair", positive=True)
D_d = symbol("D_d", "m", "drum diameter, D_d = 2 R_d", positive=True)
R_d = symbol("R_d", "m", "drum radius", positive=True)
T_B1 = symbol("T_B1", "N*m", "braking torque of the drum brake", positive=True)
T_B2 = symbol("T_B2", "N*m", "braking torque of the caliper disc brake", positive=True)
z = symbol("z", "1", "number of friction pairs (pads-disc)", positive=True)
R_e = symbol("R_e", "m", "average equivalent friction radius", positive=True)
R_ave = symbol("R_ave", "m", "average friction radius", positive=True)
k_f = symbol("k_f", "1", "coefficient accounting for the pad shape", positive=True)
R_o = symbol("R_o", "m", "outer friction radius", positive=True)
R_i = symbol("R_i", "m", "inner friction radius", positive=True)
theta = symbol("theta", "rad", "pad angle theta_2 - theta_1", positive=True)
r = symbol("r", "m", "radius on the pad", positive=True)
p = symbol("p", "Pa", "contact pressure on the pad", positive=True)
c_w = symbol("c_w", "N/m", "uniform-wear constant, p r = c_w", positive=True)

t_B1 = symbol("t_B1", "s", "braking time, drum brake", positive=True)
t_B2 = symbol("t_B2", "s", "braking time, disc brake", positive=True)
J_1 = symbol("J_1", "kg*m**2", "reduced inertia of the hoist with the drum brake", positive=True)
J_2 = symbol("J_2", "kg*m**2", "reduced inertia of the hoist with the disc brake", positive=True)
omega_1 = symbol("omega_1", "rad/s", "angular velocity, drum-brake hoist", positive=True)
omega_2 = symbol("omega_2", "rad/s", "angular velocity, disc-brake hoist", positive=True)
T_R1 = symbol("T_R1", "N*m", "reaction torque, drum-brake hoist", nonnegative=True)
T_R2 = symbol("T_R2", "N*m", "reaction torque, disc-brake hoist", nonnegative=True)
J_drum = symbol("J_drum", "kg*m**2", "mass moment of inertia of the brake drum", positive=True)
J_disc = symbol("J_disc", "kg*m**2", "mass moment of inertia of the brake disc", positive=True)
Delta_J = symbol("Delta_J", "kg*m**2", "J_1 - J_2", latex=r"\Delta J")

Q = symbol("Q", "kg", "nominal load capacity (paper: in tonnes)", positive=True)
g = symbol("g", "m/s**2", "standard gravity", positive=True)
D = symbol("D", "m", "diameter of the rope drum", positive=True)
beta = symbol("beta", "1", "efficiency factor: 1/eta_M lifting, eta_M lowering", positive=True)
u_M = symbol("u_M", "1", "total gear ratio of the hoisting mechanism", positive=True)
eta_M = symbol("eta_M", "1", "efficiency coefficient of the mechanism", positive=True)
v = symbol("v", "m/s", "load (hoisting) speed", positive=True)


# --- the printed equations, as the paper writes them --------------------------------
eq1 = sp.Eq(T_B + s * T_R, T_i)  # Eq. (1)
eq2 = sp.Eq(T_i, J * omega / t_B)  # Eq. (2), T_i = J eps
eq3 = sp.Eq(t_B, J * omega / (T_B + s * T_R))  # Eq. (3)
eq4 = sp.Eq(T_B1, mu_1 * N_1 * D_d)  # Eq. (4)
eq5 = sp.Eq(T_B2, z * mu_2 * N_2 * R_e)  # Eq. (5)
eq6 = sp.Eq(R_e, R_ave * k_f)  # Eq. (6)
eq7 = sp.Eq(R_ave, (R_o + R_i) / 2)  # Eq. (7)
R_ave_eq8_printed = sp.Rational(1, 3) * (R_o**3 + R_i**3) / (R_o**2 - R_i**2)  # Eq. (8)
eq8_printed = sp.Eq(R_ave, R_ave_eq8_printed)
eq9 = (
    sp.Eq(t_B1, J_1 * omega_1 / (T_B1 + s * T_R1)),  # Eq. (9)
    sp.Eq(t_B2, J_2 * omega_2 / (T_B2 + s * T_R2)),
)
eq10 = sp.Eq(t_B2, t_B1 * J_2 / J_1)  # Eq. (10)
eq11 = sp.Eq(J_1 - J_2, J_drum - J_disc)  # Eq. (11)
eq12 = sp.Eq(t_B2, t_B1 * (1 - (J_drum - J_disc) / J_1))  # Eq. (12)
eq13 = sp.Eq(N_2, N_1 * R_d / R_e)  # Eq. (13)
eq19_printed = sp.Eq(T_R, Q * D * beta / (2 * u_M))  # Eq. (19)

#: the printed relations by paper B's equation number (Eqs. (8) and (19) as printed)
PRINTED = {
    1: eq1,
    2: eq2,
    3: eq3,
    4: eq4,
    5: eq5,
    6: eq6,
    7: eq7,
    8: eq8_printed,
    9: eq9,
    10: eq10,
    11: eq11,
    12: eq12,
    13: eq13,
    19: eq19_printed,
}


@dataclass(frozen=True)
class Derived:
    """A derived relation: the result, the steps as equations, and the assumptions."""

    result: sp.Eq
    steps: tuple
    assumptions: tuple = ()

    def matches(self, printed: sp.Eq) -> bool:
        """True if ``printed`` is the same relation (both sides, difference simplifies to 0).

        Both equations are solved for the printed left-hand side, so
        ``t = a/b`` and ``t*b = a`` count as the same relation.
        """
        lhs = printed.lhs
        if not isinstance(lhs, sp.Symbol):
            return (
                sp.simplify((self.result.lhs - self.result.rhs) - (printed.lhs - printed.rhs)) == 0
            )
        mine = sp.solve(self.result, lhs, dict=True)
        theirs = sp.solve(printed, lhs, dict=True)
        return (
            bool(mine)
            and bool(theirs)
            and all(any(sp.simplify(a[lhs] - b[lhs]) == 0 for b in theirs) for a in mine)
        )


# --- derivations ---------------------------------------------------------------------
@derivation
def braking_time() -> Derived:
    """Eqs. (1)-(3): integrate J dw/dt = -(T_B + s T_R) with constant torques.

    The drum decelerates uniformly; the time at which w reaches 0 is Eq. (3), and
    the constant deceleration w/t_B makes T_i = J eps = J w / t_B, Eq. (2).
    """
    w = sp.Function("w")
    ode = sp.Eq(J * w(t).diff(t), -(T_B + s * T_R))  # Eq. (1) with T_i = -J dw/dt
    sol = sp.dsolve(ode, w(t), ics={w(0): omega})
    stop = sp.solve(sp.Eq(sol.rhs, 0), t)
    (tb,) = stop
    eps = sp.simplify(-sol.rhs.diff(t))
    return Derived(
        sp.Eq(t_B, tb),
        (ode, sol, sp.Eq(epsilon, eps), sp.Eq(T_i, sp.simplify(J * omega / tb))),
        ("T_B and T_R constant over the braking interval",),
    )


@derivation
def drum_torque() -> Derived:
    """Eq. (4): two shoes, each pressed with N_1, friction mu_1 N_1 at radius R_d."""
    per_shoe = mu_1 * N_1 * R_d
    total = sp.Eq(T_B1, 2 * per_shoe)
    res = sp.Eq(T_B1, sp.simplify(total.rhs.subs(R_d, D_d / 2)))
    return Derived(
        res,
        (sp.Eq(sp.Symbol("T_shoe"), per_shoe), total),
        ("two opposed shoes, equal normal forces", "friction acts at R_d"),
    )


def _radius(pressure) -> sp.Expr:
    """Average friction radius T/(mu N) of an annular pad for the pressure law p(r)."""
    n = sp.integrate(sp.integrate(pressure * r, (r, R_i, R_o)), (sp.Symbol("phi"), 0, theta))
    tq = sp.integrate(
        sp.integrate(mu * pressure * r * r, (r, R_i, R_o)), (sp.Symbol("phi"), 0, theta)
    )
    return sp.factor(sp.simplify(tq / (mu * n)))


@derivation
def friction_radius_uniform_wear() -> Derived:
    """Eq. (7): wear ~ p v ~ p r constant, so p = c_w / r; R_ave = T / (mu N)."""
    res = sp.Eq(R_ave, _radius(c_w / r))
    return Derived(res, (sp.Eq(p, c_w / r),), ("uniform wear: p r = const",))


@derivation
def friction_radius_uniform_pressure() -> Derived:
    """The uniform-pressure radius that Eq. (8) means: p = const over the pad."""
    res = sp.Eq(R_ave, _radius(p))
    return Derived(res, (sp.Eq(p, sp.Symbol("p_0")),), ("uniform pressure: p = const",))


@derivation
def time_ratio() -> Derived:
    """Eq. (10) from Eq. (9) with omega_1 = omega_2, T_B1 = T_B2, T_R1 = T_R2."""
    assume = {omega_2: omega_1, T_B2: T_B1, T_R2: T_R1}
    tb1, tb2 = (e.rhs for e in eq9)
    ratio = sp.simplify(tb2.subs(assume) / tb1)
    return Derived(
        sp.Eq(t_B2, t_B1 * ratio),
        (sp.Eq(t_B2 / t_B1, ratio),),
        ("omega_1 = omega_2", "T_B1 = T_B2", "T_R1 = T_R2"),
    )


@derivation
def time_disc_vs_drum() -> Derived:
    """Eq. (12) from Eq. (10) and Eq. (11) (J_2 eliminated)."""
    eq10_derived = time_ratio().result
    (j2,) = sp.solve(eq11, J_2)
    res = sp.Eq(t_B2, sp.expand(eq10_derived.rhs.subs(J_2, j2)))
    return Derived(res, (eq10_derived, sp.Eq(J_2, j2)), time_ratio().assumptions)


@derivation
def normal_force_ratio() -> Derived:
    """Eq. (13) from Eqs. (4)-(5) with T_B1 = T_B2, mu_1 = mu_2 and z = 2."""
    drum = drum_torque().result
    (n2,) = sp.solve(sp.Eq(drum.rhs, eq5.rhs).subs({mu_2: mu_1, z: 2}), N_2)
    res = sp.Eq(N_2, sp.simplify(n2.subs(D_d, 2 * R_d)))
    return Derived(
        res,
        (sp.Eq(drum.rhs, eq5.rhs), sp.Eq(D_d, 2 * R_d)),
        ("T_B1 = T_B2", "mu_1 = mu_2", "z = 2"),
    )


@derivation
def reaction_torque() -> Derived:
    """Eq. (19) from the power balance of the hoist, load weight Q g.

    Without losses T_R0 omega = Q g v, and the drum kinematics give
    v = omega D / (2 u_M) (u_M including the rope reeving). Losses multiply by
    beta (1/eta_M lifting, eta_M lowering).
    """
    T_R0 = sp.Symbol("T_R0")
    power = sp.Eq(T_R0 * omega, Q * g * v)
    kin = sp.Eq(v, omega * D / (2 * u_M))
    (tr0,) = sp.solve(power.subs(v, kin.rhs), T_R0)
    res = sp.Eq(T_R, beta * tr0)
    return Derived(
        res,
        (power, kin, sp.Eq(T_R, beta * Q * g * v / omega)),
        ("steady hoisting speed v", "losses as the factor beta"),
    )


def dimension_check(eq: sp.Eq, units: dict | None = None) -> bool:
    """True if both sides of ``eq`` have the same physical dimension.

    Each symbol is replaced by a pint quantity of its registered unit.
    """
    from brakelab.symbolic.notation import unit_of
    from brakelab.units import registry

    ureg = registry()
    units = units or {}

    def unit(name):
        u = units.get(name) or unit_of(name, paper="B")
        return "dimensionless" if u in ("1", "") else u

    def dim(expr):
        syms = sorted(expr.free_symbols, key=lambda x: x.name)
        # distinct magnitudes, so that differences such as R_o**2 - R_i**2 are not zero
        qs = [ureg.Quantity(1.0 + 0.37 * (i + 1) ** 1.5, unit(x.name)) for i, x in enumerate(syms)]
        f = sp.lambdify(syms, expr, modules="math")
        q = f(*qs) if syms else float(expr)
        if not hasattr(q, "dimensionality"):
            q = ureg.Quantity(q, "dimensionless")
        return q.to_base_units().dimensionality

    try:
        return dim(eq.lhs) == dim(eq.rhs)
    except Exception:  # pint refuses to add unlike dimensions: not consistent
        return False
