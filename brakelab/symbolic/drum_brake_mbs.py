"""Paper B, sec. 3.3: the TKT-300 with the elements of the paper's multibody model.

The two-lever model of :mod:`brakelab.symbolic.drum_brake` fuses each shoe to its
lever, touches the drum at one point, releases the spring by a STEP on the force
alone and ends the run at a friction-regularisation speed. This module derives, by
Lagrange's equations of the second kind, the brake with the elements paper B's
SolidWorks Motion model has (sec. 3.3, Table 2, Figs. 3, 5, 6):

- **bushings**: each shoe is a body of its own, joined to the pin of its lever by a
  bushing with translational stiffness ``k_b`` only ("damping, as well as the
  rotational stiffness are neglected"); its orientation is held by the parallel
  primitive of Fig. 5, so in the plane it translates, ``(x_i, y_i)`` (inward
  horizontal, up) from its released position;
- **lining contact**: ``n_c`` contact points spread over the wrap angle ``beta``
  (Table 1), at the midpoints of ``n_c`` equal arcs, each an Eq. (17) contact with
  ``k / n_c`` and ``d_max / n_c`` (a uniform penetration gives the paper's contact
  force), acting along the drum radius through the point;
- **armature**: the MO-300B's armature turns in the magnet on lever 1 as the push rod
  from lever 2's top drives it, so its stroke along the rod is the closing ``c`` of
  the lever tops (the rod taken rigid); its inertia reduced to the rod line is
  ``m_a``. The magnet's pull ``F_M`` on it holds the spring in the released state; the
  release is the decay of that pull (a STEP over the rise time, Eq. (14)), and the
  spring closes the levers only as fast as it can swing the armature, which also
  couples the two levers' motions (the armature's kinetic energy
  ``m_a (H (cos theta_1 Omega_1 + cos theta_2 Omega_2))**2 / 2``);
- the STEP reading (``armature=False``): the balancing force ``F_b`` of Fig. 6
  (pos. 2) at the lever tops, as in the two-lever model;
- **gravity** on every body (levers with the magnet, shoes, armature).

The static friction at the stop is an event of the numeric layer
(:mod:`brakelab.numeric.drum_brake_mbs`): Coulomb friction ``mu N`` while the drum
slides, the run ends when the drum's speed reaches zero and static friction holds
it (``mu_s R_d sum N >= |T_R|``).

Planar degrees of freedom: drum ``phi``; levers ``theta_1, theta_2``; shoes
``x_i, y_i``: 7. Table 2's 11 (7 moving parts x 6 - 3 revolutes x 5 - 2 fixed x 6 -
2 parallel primitives x 2) are these 7 in-plane ones (drum 1, levers 2, shoes 2 x 2)
and 4 out of the plane: each shoe's axial translation and its rotation about the
vertical, which no in-plane load excites. The armature adds no degree of freedom (its
motion is the rod's); paper B's model has no armature body, it replaces it by the
balancing forces.

Geometry as in the two-lever model: lever 1 (with the magnet) on the left (shoe
centre line at ``psi = pi``), lever 2 on the right (``psi = 0``); the pivots at
``h_s`` below the shoe pins, the spring rod at ``H`` above the pivots; ``d_f`` the
inward offset of the pin from the lever line. Contact penetrations are first order
in the shoe's displacement over ``R_d`` (displacements of a few 0.1 mm on 150 mm).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic import drum_brake as S2
from brakelab.symbolic import solver_functions as SF
from brakelab.symbolic.notation import symbol

# --- symbols (those of the two-lever model are reused) ----------------------------------
t, phi, theta_1, theta_2, omega, Omega_1, Omega_2 = (
    S2.t,
    S2.phi,
    S2.theta_1,
    S2.theta_2,
    S2.omega,
    S2.Omega_1,
    S2.Omega_2,
)
J, g, h_s, H, d_f, k_s, F_s0, lam, R_d, mu, T_R = (
    S2.J,
    S2.g,
    S2.h_s,
    S2.H,
    S2.d_f,
    S2.k_s,
    S2.F_s0,
    S2.lam,
    S2.R_d,
    S2.mu,
    S2.T_R,
)
e_r, o_v, phi_e, phi_o, v_eps, s_w, F_b = (
    S2.e_r,
    S2.o_v,
    S2.phi_e,
    S2.phi_o,
    S2.v_eps,
    S2.s_w,
    S2.F_b,
)
I_L1 = symbol(
    "I_L1", "kg*m**2", "inertia of lever 1 with the magnet about its pivot (no shoe)", positive=True
)
I_L2 = symbol("I_L2", "kg*m**2", "inertia of lever 2 about its pivot (no shoe)", positive=True)
m_L1 = symbol("m_L1", "kg", "mass of lever 1 with the magnet (no shoe)", positive=True)
m_L2 = symbol("m_L2", "kg", "mass of lever 2 (no shoe)", positive=True)
h_L1 = symbol("h_L1", "m", "height of lever 1's (with magnet) centre of mass above the pivot")
h_L2 = symbol("h_L2", "m", "height of lever 2's centre of mass above the pivot")
m_sh = symbol("m_sh", "kg", "mass of one shoe with its lining", positive=True)
m_a = symbol("m_a", "kg", "armature inertia reduced to the push-rod line (stroke c)", positive=True)
k_b = symbol("k_b", "N/m", "translational stiffness of a shoe bushing (steel pin)", positive=True)
beta = symbol("beta_w", "rad", "wrap angle of one lining (Table 1)", latex=r"\beta", positive=True)
F_M = symbol("F_M", "N", "magnet's pull on the armature (along the push rod)")
t_r = symbol("t_r", "s", "rise time of the spring force (decay of the balancing/magnet force)")
x_1 = symbol("x_sh1", "m", "inward displacement of shoe 1 from its released position")
y_1 = symbol("y_sh1", "m", "upward displacement of shoe 1")
x_2 = symbol("x_sh2", "m", "inward displacement of shoe 2 from its released position")
y_2 = symbol("y_sh2", "m", "upward displacement of shoe 2")
xd_1 = symbol("xd_sh1", "m/s", "velocity of x_sh1")
yd_1 = symbol("yd_sh1", "m/s", "velocity of y_sh1")
xd_2 = symbol("xd_sh2", "m/s", "velocity of x_sh2")
yd_2 = symbol("yd_sh2", "m/s", "velocity of y_sh2")

#: every constant, in the order the generated functions take them (the same for all variants)
PARAMS = (
    J,
    I_L1,
    I_L2,
    m_L1,
    m_L2,
    h_L1,
    h_L2,
    m_sh,
    m_a,
    g,
    h_s,
    H,
    d_f,
    k_s,
    F_s0,
    k_b,
    lam,
    R_d,
    beta,
    mu,
    T_R,
    e_r,
    o_v,
    phi_e,
    phi_o,
    v_eps,
    s_w,
)
#: Eq. (17) constants and the rise time, appended after PARAMS in the fused functions
CONTACT = (SF.k, SF.n, SF.d_max, SF.p_max, t_r)

PSI = S2.PSI  # shoe centre lines: lever 1 at pi, lever 2 at 0
E_IN = (sp.Matrix([1, 0]), sp.Matrix([-1, 0]))  # inward horizontal of each side
E_Y = sp.Matrix([0, 1])


def contact_angles(n_c: int) -> list:
    """Angles of the contact points from the shoe's centre line: midpoints of n_c arcs."""
    return [beta * (sp.Rational(2 * j + 1, 2 * n_c) - sp.Rational(1, 2)) for j in range(n_c)]


def surface_shift(psi):
    """Outward displacement of the drum surface at the fixed direction ``psi`` [m]
    (run-out ``e_r``, ovality ``o_v`` to first order; as the two-lever model)."""
    return e_r * sp.cos(phi + phi_e - psi) + o_v * sp.cos(psi - phi - phi_o) ** 2


@dataclass(frozen=True)
class MBSModel:
    """One variant of the derived model (sympy expressions)."""

    variant: tuple  # (bushings, n_c, armature)
    q: tuple
    u: tuple
    mass: sp.Matrix
    acc: sp.Matrix  # u' in terms of q, u, the contact forces F_c and F_b / F_M
    F_c: tuple  # contact-force symbols, shoe-major (shoe 1's n_c first)
    pen: tuple  # penetration of each contact point (q)
    pen_rate: tuple  # its rate (q, u)
    shoe_of: tuple  # shoe index (0, 1) of each contact point
    T_B: sp.Expr  # braking torque on the drum
    energy: sp.Expr  # kinetic + potential energy (gravity, spring, bushings)
    power: sp.Expr  # power of the forces not in the energy (contacts, friction, T_R, F_b/F_M)
    spring_force: sp.Expr  # force in the operating spring
    lagrangian: sp.Expr
    generalized_forces: tuple


def _reg():
    return S2.reg(omega * R_d)


def _lever_pin(i, th):
    """Pin of lever i in the fixed frame, relative to its released position [m]."""
    return E_IN[i] * S2.pin_inward(th) + E_Y * (S2.pin_up(th) - h_s)


def _blocks(M: sp.Matrix) -> list[list[int]]:
    """Index groups of the connected blocks of a symmetric sparse matrix."""
    n = M.shape[0]
    seen, out = set(), []
    for i in range(n):
        if i in seen:
            continue
        stack, grp = [i], []
        while stack:
            a = stack.pop()
            if a in seen:
                continue
            seen.add(a)
            grp.append(a)
            stack += [b for b in range(n) if b not in seen and M[a, b] != 0]
        out.append(sorted(grp))
    return out


@derivation
def derive(bushings: bool = True, n_c: int = 5, armature: bool = True) -> MBSModel:
    """Lagrange's equations of the variant; see the module docstring for the elements."""
    th = (theta_1, theta_2)
    Om = (Omega_1, Omega_2)
    q = [phi, theta_1, theta_2]
    u = [omega, Omega_1, Omega_2]
    if bushings:
        q += [x_1, y_1, x_2, y_2]
        u += [xd_1, yd_1, xd_2, yd_2]
        shoe = [E_IN[0] * x_1 + E_Y * y_1, E_IN[1] * x_2 + E_Y * y_2]
    else:
        shoe = [_lever_pin(i, th[i]) for i in range(2)]
    dot = dict(zip(q, u, strict=True))

    def ddt(expr):
        return sum((sp.diff(expr, a) * dot[a] for a in q), sp.Integer(0))

    shoe_v = [sp.Matrix([ddt(c) for c in r]) for r in shoe]
    c = H * (sp.sin(theta_1) + sp.sin(theta_2))  # closing of the lever tops (spring line)

    # --- energy ---
    Tk = (J * omega**2 + I_L1 * Omega_1**2 + I_L2 * Omega_2**2) / 2
    Tk += sum((m_sh * (v.T * v)[0] / 2 for v in shoe_v), sp.Integer(0))
    V = m_L1 * g * h_L1 * sp.cos(theta_1) + m_L2 * g * h_L2 * sp.cos(theta_2)
    V += sum((m_sh * g * r[1] for r in shoe), sp.Integer(0))
    V += -F_s0 * c + k_s * c**2 / 2  # operating spring, preload F_s0 when released
    if bushings:
        for i in range(2):
            d = shoe[i] - _lever_pin(i, th[i])
            V += k_b * (d.T * d)[0] / 2
    if armature:
        # the armature turns in the magnet (on lever 1) as the push rod from lever 2's top
        # drives it: its stroke along the rod is the closing c of the lever tops; its
        # inertia reduced to the rod line is m_a (its weight and its turning with lever 1
        # are part of the magnet's)
        Tk += m_a * ddt(c) ** 2 / 2
    L = Tk - V

    # --- forces not in V: contacts (Eq. 17), friction, T_R, balancing force / magnet ---
    alphas = contact_angles(n_c)
    F_c, pen, shoe_of, fpow = [], [], [], []
    Qg = [sp.Integer(0)] * len(q)
    Qg[0] = -T_R
    power = -T_R * omega
    T_B = sp.Integer(0)
    for i in range(2):
        for j, a in enumerate(alphas):
            Fij = sp.Symbol(f"F_c{i + 1}_{j + 1}")
            psi = PSI[i] + a
            n_in = -sp.Matrix([sp.cos(psi), sp.sin(psi)])  # inward radial at the point
            tan = sp.Matrix([-sp.sin(psi), sp.cos(psi)])  # drum surface velocity direction
            p = (n_in.T * shoe[i])[0] - lam + surface_shift(psi)
            Ff = mu * Fij * _reg()  # Coulomb friction, sign of the sliding speed omega R_d
            # virtual work: normal force -F dp (also on the drum angle through the
            # run-out/ovality terms of p); friction on the shoe along tan, on the drum -R_d
            for k_, qk in enumerate(q):
                Qg[k_] += -Fij * sp.diff(p, qk) + s_w * Ff * (tan.T * sp.diff(shoe[i], qk))[0]
            Qg[0] += -R_d * Ff
            T_B += R_d * Ff
            power += -Fij * ddt(p) + s_w * Ff * (tan.T * shoe_v[i])[0] - R_d * Ff * omega
            F_c.append(Fij)
            pen.append(p)
            shoe_of.append(i)
    # the release force against the closing c: the magnet's pull on the armature
    # (armature reading) or the balancing force at the lever tops (STEP reading)
    F_rel = F_M if armature else F_b
    for i in range(2):
        Qg[1 + i] += -F_rel * sp.diff(c, th[i])
    power += -F_rel * ddt(c)
    del fpow, Om

    # --- Lagrange's equations of the second kind: M u' = Q + dL/dq - (d2L/du dq) u ---
    nq = len(q)
    M = sp.Matrix(nq, nq, lambda a, b: sp.diff(Tk, u[a], u[b]))
    rhs = sp.Matrix(
        [
            Qg[a]
            + sp.diff(L, q[a])
            - sum((sp.diff(sp.diff(L, u[a]), q[b]) * u[b] for b in range(nq)), sp.Integer(0))
            for a in range(nq)
        ]
    )
    acc = sp.zeros(nq, 1)
    for grp in _blocks(M):
        sub, r = M.extract(grp, grp), rhs.extract(grp, [0])
        if len(grp) == 1:
            acc[grp[0]] = r[0] / sub[0, 0]
            continue
        # a coupled block (the levers, through the armature or the shoes): M^-1 = adj M /
        # det M, with only the inertia terms simplified (simplifying the solved forces,
        # every contact point's in them, costs minutes and gains nothing numerically)
        det = sp.trigsimp(sp.factor_terms(sub.det()))
        adj = sub.adjugate().applyfunc(lambda e: sp.trigsimp(sp.factor_terms(e)))
        sol = adj * r
        for k_, a in enumerate(grp):
            acc[a] = sol[k_] / det
    energy = Tk + V
    rate = tuple(sp.expand(ddt(p)) for p in pen)
    return MBSModel(
        (bushings, n_c, armature),
        tuple(q),
        tuple(u),
        M,
        acc,
        tuple(F_c),
        tuple(pen),
        rate,
        tuple(shoe_of),
        T_B,
        energy,
        power,
        F_s0 - k_s * c,
        L,
        tuple(Qg),
    )


def release_force():
    """Balancing force (STEP reading) or magnet pull (armature reading) [N], Eq. (14):
    ``F_s0 (1 - STEP(t, 0, 0, t_r, 1))``."""
    return F_s0 * (1 - SF.step(t, 0, 0, t_r, 1))


k_p = symbol("k_p", "N/m", "stiffness of the thruster's link to the lever tops", positive=True)
c_T = symbol(
    "c_T", "m", "closing of the lever tops at the end of the piston's descent", positive=True
)


def piston_force(c):
    """The TKTG-300M's hold on the levers [N]: the TGM-50's piston descends at constant
    speed over ``t_r`` (its descending time) to the closing ``c_T``; the levers follow
    it through the link of stiffness ``k_p``, which only pushes:
    ``max(0, F_s0 + k_p (c - c_T min(t / t_r, 1)))`` (``F_s0`` at rest: the spring held)."""
    z = sp.Piecewise((t / t_r, t < t_r), (1, True))
    f = F_s0 + k_p * (c - c_T * z)
    return sp.Piecewise((f, f > 0), (0, True))


@derivation
def fused(bushings: bool = True, n_c: int = 5, armature: bool = True, piston: bool = False):
    """:func:`fused_rhs` and the Jacobian of its accelerations over the state ``(q, u)``,
    row-major: ``(exprs, jac, args, n_q)`` (the Jacobian is for scipy's implicit
    methods; the compiled explicit path does without it)."""
    outs, args, nq = fused_rhs(bushings, n_c, armature, piston)
    y = args[1 : 1 + 2 * nq]
    jac = [sp.diff(a, v) for a in outs[:nq] for v in y]
    return outs, jac, args, nq


def closure(m, n_c: int, armature: bool, piston: bool = False) -> dict:
    """What :func:`fused_rhs` puts into the model ``m`` of :func:`derive`: each contact
    point's force (Eq. (17), ``k / n_c`` and ``d_max / n_c``) and the release force
    (the armature's pull or the balancing force; the piston's with ``piston``)."""
    cf = SF.contact_force()
    sub = {}
    for Fij, p, r in zip(m.F_c, m.pen, m.pen_rate, strict=True):
        sub[Fij] = cf.subs(
            {SF.p: p, SF.pdot: r, SF.k: SF.k / n_c, SF.d_max: SF.d_max / n_c}, simultaneous=True
        )
    rel = release_force()
    if piston:
        rel = piston_force(H * (sp.sin(theta_1) + sp.sin(theta_2)))
    sub[F_M if armature else F_b] = rel
    return sub


@derivation
def fused_rhs(bushings: bool = True, n_c: int = 5, armature: bool = True, piston: bool = False):
    """The right-hand side with Eq. (17) and the release substituted.

    Each contact point carries ``k / n_c`` and ``d_max / n_c`` with the paper's exponent
    and ``p_max``. Returns ``(exprs, args, n_q)``: the accelerations, then ``T_B``,
    the power of :attr:`MBSModel.power`, the shoes' friction forces (2) and normal
    forces (2); the arguments ``(t, q, u, PARAMS, CONTACT)``, then ``(k_p, c_T)`` for the
    piston.

    ``piston=True`` (STEP reading only): the balancing force is the thruster's
    :func:`piston_force` instead of the STEP.
    """
    if piston and armature:
        raise ValueError("the piston replaces the balancing force of the STEP reading")
    m = derive(bushings, n_c, armature)
    sub = closure(m, n_c, armature, piston)
    # xreplace: a structural replacement of the symbols, the same expressions as subs
    # (tests compare the two) at a thousandth of its time on the large accelerations
    acc = [a.xreplace(sub) for a in m.acc]
    y = list(m.q) + list(m.u)
    Fsh = [
        sum((sub[F] for F, s in zip(m.F_c, m.shoe_of, strict=True) if s == i), sp.Integer(0))
        for i in range(2)
    ]
    fric = [mu * f * _reg() for f in Fsh]
    outs = acc + [m.T_B.xreplace(sub), m.power.xreplace(sub)] + fric + Fsh
    args = [t] + y + list(PARAMS) + list(CONTACT) + ([k_p, c_T] if piston else [])
    return outs, args, len(m.q)


@derivation
def energy_function(bushings: bool = True, n_c: int = 5, armature: bool = True):
    """``(energy, args)``: kinetic + potential energy of the variant over ``(q, u, PARAMS)``."""
    m = derive(bushings, n_c, armature)
    return m.energy, list(m.q) + list(m.u) + list(PARAMS)


@derivation
def static_equations(bushings: bool = True, n_c: int = 5, armature: bool = True):
    """Equilibrium of every body but the drum, released spring, drum sliding.

    Returns ``(res, jac, args, n_q)``: the generalized forces ``Q + dL/dq`` of the
    coordinates after ``phi`` with all speeds zero except ``omega`` (sliding: the friction
    sign is 1), the balancing force / magnet pull zero and Eq. (17) without damping; its
    Jacobian over those coordinates; arguments ``(q[1:], PARAMS, k, n)``.
    """
    m = derive(bushings, n_c, armature)
    zero_u = {uu: 0 for uu in m.u[1:]}
    sub = {F_M: 0, F_b: 0, v_eps: 0}
    for Fij, p in zip(m.F_c, m.pen, strict=True):
        sub[Fij] = sp.Piecewise((SF.k / n_c * p**SF.n, p > 0), (0, True))
    L = m.lagrangian
    res = []
    for a in range(1, len(m.q)):
        e = m.generalized_forces[a] + sp.diff(L, m.q[a])
        e = e.xreplace(zero_u).xreplace(sub)
        e = e.xreplace({omega: 1})  # reg(omega R_d) = 1 at v_eps = 0, omega > 0
        res.append(e)
    qs = list(m.q[1:])
    jac = [sp.diff(r, v) for r in res for v in qs]
    return res, jac, qs + [phi] + list(PARAMS) + [SF.k, SF.n], len(m.q)


# --- stiffness of the steel parts from their size -------------------------------------
d_p = symbol("d_p", "m", "diameter of the shoe pin (bushing)", positive=True)
L_p = symbol("L_p", "m", "span of the shoe pin between the lever cheeks", positive=True)
E_st = symbol("E_st", "Pa", "Young's modulus of steel", positive=True)
G_st = symbol("G_st", "Pa", "shear modulus of steel", positive=True)
kappa_s = symbol("kappa_s", "1", "shear coefficient of a circular section", positive=True)


def pin_stiffness():
    """Translational stiffness of a shoe bushing [N/m]: the steel pin as a beam of span
    ``L_p`` between the lever cheeks, loaded at mid-span by the shoe's boss (bending
    ``L**3 / (48 E I)`` plus shear ``L / (4 kappa G A)``, ``I = pi d**4 / 64``,
    ``A = pi d**2 / 4``); the bore and the boss are taken as rigid (they are shorter
    and wider than the pin)."""
    I_p = sp.pi * d_p**4 / 64
    A_p = sp.pi * d_p**2 / 4
    return 1 / (L_p**3 / (48 * E_st * I_p) + L_p / (4 * kappa_s * G_st * A_p))
