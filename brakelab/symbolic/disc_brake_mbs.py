"""Paper B, secs. 3.3, 4.2: the SIME 45K with the elements of the paper's multibody model.

The lumped model of :mod:`brakelab.symbolic.disc_brake` makes the moving pillar, the
lever-cam, the armature and both pads one rigid body turning by ``theta``, touches the
disc at one point per pad, releases the spring by a STEP on the force alone and ends
the run at a friction-regularisation speed. This module derives, by Lagrange's
equations of the second kind, the caliper as paper B describes it (sec. 3, Fig. 4 and
the discussion of Fig. 12): "one of the vertical levers (pillars) is fixed and the
other lever is movable. The fixed lever carries the electromagnet ... The movable lever
... is driven by a one-sided compressed spring, one end of which is connected to the
fixed lever and the other end ... to the anchor of the electromagnet ... the anchor
moves together with the movable vertical lever. Along with the movable vertical lever,
a horizontal lever-cam mechanism is also driven. In this way, the brake pads are
simultaneously contacting the brake disc."

The closing plane holds the disc axis (``x``, towards the disc from the moving side)
and the radial direction at the caliper (the pillars' length). Bodies:

- **moving pillar** (Fig. 4, item 5): turns by ``theta`` about its pivot on the base;
  a point at height ``h`` above the pivot moves towards the disc by
  ``x_P + h sin(theta)``. With ``bushings`` the pivot is a steel pin with the
  translational stiffness ``k_b`` along the axis (the pivot's axial give ``x_P``; damping
  and rotational stiffness neglected, as for the TKT-300's shoes, sec. 3.3);
- **armature** (anchor): pulled by the spring, joined to the pillar's top (height
  ``H_p``) by a rigid rod; it moves along the axis with ``s = x_P + H_p sin(theta)``,
  its inertia ``m_a``. The magnet's pull ``F_M`` on it holds the spring in the released
  state; the release is the decay of that pull (a STEP over the rise time, Eq. (14)).
  The STEP reading (``armature=False``): the balancing force ``F_b`` at the pillar's
  top, no armature body (paper B's Fig. 6 way);
- **lever-cam** (item 3): a balanced lever (centre of mass on its pivot) turning by
  ``psi`` about its pivot on the fixed pillar; its input arm ``a_c`` is driven by the
  pillar at height ``h_l`` through a link pin (a steel bushing ``k_b`` along the axis,
  ``levercam=True``), its cam arm ``b_c = a_c h_p / h_l`` moves the fixed side's pad
  towards the disc by ``b_c sin(psi)``: the same travel as the moving side's pad, so
  the pads touch together (the paper's "simultaneously"). ``levercam=False``: the
  lever-cam rigid, its inertia reflected to the pillar, and the fixed side's pad
  carried like the moving side's (the lumped model's tie);
- **pads** (item 1): with ``bushings`` each a body translating along the axis by
  ``x_a``, ``x_b`` (held parallel to the disc face), joined to its carrier's pin
  (pillar at ``h_p``, lever-cam's cam) by ``k_b``; without, fused to the carrier;
- **gravity**: along the pillar's length it is ``g_r = g sin(alpha)`` for a caliper at
  the angle ``alpha`` from the horizontal on the disc (the disc axis is horizontal, so
  gravity has no axial component): the pillar's weight moment ``m_P g_r h_G sin(theta)``.
  The pads and the armature move along the axis and the lever-cam is balanced, so
  gravity does no work on them.

**Contact**: ``n_c`` points per pad over its annulus (wrap ``beta``, radii ``R_i`` to
``R_o``, Fig. 2): the annulus cut into equal-area cells (two rings at the equal-area
radius if ``n_c`` is even, ``n_c / 2`` or ``n_c`` sectors), a point at each cell's mean
radius and mid angle, each an Eq. (17) contact with ``k / n_c`` and ``d_max / n_c`` (a
uniform penetration gives the paper's contact force); ``n_c = 1``: one point at
``R_m = (R_o + R_i) / 2``, the lumped model's. Lateral run-out ``w_l`` moves the disc
face at a point at angle ``alpha_j`` by ``w_l cos(phi - alpha_j)`` (towards pad a,
away from pad b); radial run-out ``e_r`` moves every point's friction radius by
``e_r cos(phi + phi_e)``. Friction ``mu F`` is tangential to the disc, normal to the
closing plane: it does work on the disc only.

``z_cal`` identical calipers act on the disc (the lumped model's convention): the
Lagrangian is ``J omega**2 / 2 + z_cal L_caliper``.

Planar degrees of freedom of the full variant: disc ``phi``; pillar ``theta``, pivot
give ``x_P``; lever-cam ``psi``; pads ``x_a``, ``x_b``: 6.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic import disc_brake as S1
from brakelab.symbolic import solver_functions as SF
from brakelab.symbolic.drum_brake_mbs import _blocks
from brakelab.symbolic.notation import symbol

t, phi, theta, omega, Omega = S1.t, S1.phi, S1.theta, S1.omega, S1.Omega
J, h_p, H_p, k_s, F_s0, F_b, lam, mu, T_R = (
    S1.J,
    S1.h_p,
    S1.H_p,
    S1.k_s,
    S1.F_s0,
    S1.F_b,
    S1.lam,
    S1.mu,
    S1.T_R,
)
e_r, w_l, phi_e, v_eps = S1.e_r, S1.w_l, S1.phi_e, S1.v_eps

m_P = symbol("m_P", "kg", "mass of the moving pillar (no pads, no armature)", positive=True)
I_P = symbol("I_P", "kg*m**2", "inertia of the moving pillar about its pivot", positive=True)
h_G = symbol("h_G", "m", "height of the moving pillar's centre of mass above its pivot")
m_pad = symbol("m_pad", "kg", "mass of one pad with its holder", positive=True)
m_a = symbol("m_a", "kg", "armature (anchor) mass moving with the rod", positive=True)
I_c = symbol("I_c", "kg*m**2", "inertia of the lever-cam about its pivot", positive=True)
a_c = symbol("a_c", "m", "lever-cam input arm (link pin to pivot)", positive=True)
h_l = symbol("h_l", "m", "height of the lever-cam link on the moving pillar", positive=True)
k_b = symbol("k_b", "N/m", "translational stiffness of a steel pin (bushing)", positive=True)
g_r = symbol("g_r", "m/s**2", "gravity along the pillar, g sin(alpha)")
R_o = symbol("R_o", "m", "outer radius of the pad annulus", positive=True)
R_i = symbol("R_i", "m", "inner radius of the pad annulus", positive=True)
beta = symbol("beta_p", "rad", "wrap angle of one pad (Table 1)", latex=r"\beta", positive=True)
z_cal = symbol("z_cal", "1", "number of identical calipers on the disc", positive=True)
F_M = symbol("F_M", "N", "magnet's pull on the armature (along the rod)")
t_r = symbol("t_r", "s", "rise time of the spring force (decay of the magnet/balancing force)")
x_P = symbol("x_P", "m", "axial give of the moving pillar's pivot (towards the disc)")
psi = symbol("psi", "rad", "rotation of the lever-cam")
x_a = symbol("x_a", "m", "travel of pad a (moving side) towards the disc")
x_b = symbol("x_b", "m", "travel of pad b (fixed side) towards the disc")
xd_P = symbol("xd_P", "m/s", "velocity of x_P")
Psi = symbol("Psi", "rad/s", "angular velocity of the lever-cam")
xd_a = symbol("xd_a", "m/s", "velocity of x_a")
xd_b = symbol("xd_b", "m/s", "velocity of x_b")

#: every constant, in the order the generated functions take them (all variants)
PARAMS = (
    J,
    m_P,
    I_P,
    h_G,
    m_pad,
    m_a,
    I_c,
    a_c,
    h_l,
    g_r,
    h_p,
    H_p,
    k_s,
    F_s0,
    k_b,
    lam,
    R_o,
    R_i,
    beta,
    mu,
    T_R,
    e_r,
    w_l,
    phi_e,
    v_eps,
    z_cal,
)
#: Eq. (17) constants and the rise time, appended after PARAMS in the fused functions
CONTACT = (SF.k, SF.n, SF.d_max, SF.p_max, t_r)


def contact_points(n_c: int) -> list[tuple]:
    """``(radius, angle)`` of the contact points of one pad: equal-area cells of the
    annulus; ``n_c = 1``: ``R_m = (R_o + R_i) / 2`` on the centre line."""
    if n_c == 1:
        return [((R_o + R_i) / 2, sp.Integer(0))]
    if n_c % 2 == 0:
        R_s = sp.sqrt((R_o**2 + R_i**2) / 2)  # splits the annulus into equal areas
        rings, n_t = [(R_i, R_s), (R_s, R_o)], n_c // 2
    else:
        rings, n_t = [(R_i, R_o)], n_c
    out = []
    for a, b in rings:
        r = sp.Rational(2, 3) * (b**3 - a**3) / (b**2 - a**2)  # the cell's mean radius
        for j in range(n_t):
            out.append((r, beta * (sp.Rational(2 * j + 1, 2 * n_t) - sp.Rational(1, 2))))
    return out


@dataclass(frozen=True)
class DiscMBSModel:
    variant: tuple  # (bushings, n_c, levercam, armature)
    q: tuple
    u: tuple
    mass: sp.Matrix
    acc: sp.Matrix  # u' in terms of q, u, the contact forces and F_M / F_b
    F_c: tuple  # contact-force symbols, pad-major (pad a's n_c first)
    pen: tuple
    pen_rate: tuple
    pad_of: tuple
    T_B: sp.Expr  # braking torque on the disc (all calipers)
    energy: sp.Expr
    power: sp.Expr  # power of the forces not in the energy
    spring_force: sp.Expr
    lagrangian: sp.Expr
    generalized_forces: tuple


def _reg():
    R_m = (R_o + R_i) / 2
    return omega * R_m / sp.sqrt((omega * R_m) ** 2 + v_eps**2)


@derivation
def derive(
    bushings: bool = True, n_c: int = 6, levercam: bool = True, armature: bool = True
) -> DiscMBSModel:
    """Lagrange's equations of the variant; see the module docstring for the elements."""
    q, u = [phi, theta], [omega, Omega]
    if bushings:
        q.append(x_P)
        u.append(xd_P)
    if levercam:
        q.append(psi)
        u.append(Psi)
    if bushings:
        q += [x_a, x_b]
        u += [xd_a, xd_b]
    dot = dict(zip(q, u, strict=True))

    def ddt(expr):
        return sum((sp.diff(expr, a) * dot[a] for a in q), sp.Integer(0))

    xP = x_P if bushings else sp.Integer(0)

    def pillar_x(h):  # travel towards the disc of the pillar point at height h
        return xP + h * sp.sin(theta)

    b_c = a_c * h_p / h_l  # the cam arm: pad b's travel equals pad a's (simultaneous)
    carrier_b = b_c * sp.sin(psi) if levercam else pillar_x(h_p)
    s = pillar_x(H_p)  # the rod / armature's stroke

    # --- one caliper's energy ---
    vGx, vGz = ddt(pillar_x(h_G)), ddt(h_G * sp.cos(theta))
    Tk = m_P * (vGx**2 + vGz**2) / 2 + (I_P - m_P * h_G**2) * Omega**2 / 2
    V = m_P * g_r * h_G * sp.cos(theta)
    V += -F_s0 * s + k_s * s**2 / 2  # operating spring, preload F_s0 when released
    if levercam:
        Tk += I_c * Psi**2 / 2
        V += k_b * (pillar_x(h_l) - a_c * sp.sin(psi)) ** 2 / 2  # the link pin
    else:  # rigid lever-cam: a_c psi' = the link's speed
        Tk += I_c * (ddt(pillar_x(h_l)) / a_c) ** 2 / 2
    if bushings:
        V += k_b * xP**2 / 2  # the pillar's pivot pin
        V += k_b * (x_a - pillar_x(h_p)) ** 2 / 2 + k_b * (x_b - carrier_b) ** 2 / 2
        Tk += m_pad * (xd_a**2 + xd_b**2) / 2
        trav = [lambda dz: x_a, lambda dz: x_b]
    else:
        pad_a_v2 = ddt(pillar_x(h_p)) ** 2 + ddt(h_p * sp.cos(theta)) ** 2
        Tk += m_pad * pad_a_v2 / 2
        Tk += m_pad * (ddt(carrier_b) ** 2 if levercam else pad_a_v2) / 2
        trav = [
            lambda dz: pillar_x(h_p + dz),
            (lambda dz: carrier_b) if levercam else (lambda dz: pillar_x(h_p + dz)),
        ]
    if armature:
        Tk += m_a * ddt(s) ** 2 / 2
    L = J * omega**2 / 2 + z_cal * (Tk - V)

    # --- forces not in V: contacts (Eq. 17), friction, T_R, magnet pull / balancing force
    pts = contact_points(n_c)
    R_m = (R_o + R_i) / 2
    F_c, pen, pad_of = [], [], []
    Qg = [sp.Integer(0)] * len(q)
    Qg[0] = -T_R
    power = -T_R * omega
    T_B = sp.Integer(0)
    for i, side in enumerate((1, -1)):
        for j, (r, a) in enumerate(pts):
            Fij = sp.Symbol(f"F_c{'ab'[i]}_{j + 1}")
            dz = r * sp.cos(a) - R_m  # height of the point above the pad line
            p = trav[i](dz) - lam + side * w_l * sp.cos(phi - a)
            for k_, qk in enumerate(q):
                Qg[k_] += -z_cal * Fij * sp.diff(p, qk)
            power += -z_cal * Fij * ddt(p)
            Tf = z_cal * mu * Fij * (r + e_r * sp.cos(phi + phi_e)) * _reg()
            Qg[0] += -Tf
            T_B += Tf
            power += -Tf * omega
            F_c.append(Fij)
            pen.append(p)
            pad_of.append(i)
    F_rel = F_M if armature else F_b
    for k_, qk in enumerate(q):
        Qg[k_] += -z_cal * F_rel * sp.diff(s, qk)
    power += -z_cal * F_rel * ddt(s)

    nq = len(q)
    Ttot = J * omega**2 / 2 + z_cal * Tk
    M = sp.Matrix(nq, nq, lambda a, b: sp.trigsimp(sp.expand(sp.diff(Ttot, u[a], u[b]))))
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
        sub = M.extract(grp, grp)
        sol = sub.LUsolve(rhs.extract(grp, [0]))
        for k_, a in enumerate(grp):
            acc[a] = sol[k_]  # cse at generation does the rest; simplify costs a minute
    energy = J * omega**2 / 2 + z_cal * (Tk + V)
    rate = tuple(sp.expand(ddt(p)) for p in pen)
    return DiscMBSModel(
        (bushings, n_c, levercam, armature),
        tuple(q),
        tuple(u),
        M,
        acc,
        tuple(F_c),
        tuple(pen),
        rate,
        tuple(pad_of),
        T_B,
        energy,
        power,
        F_s0 - k_s * s,
        L,
        tuple(Qg),
    )


def release_force():
    """Magnet pull (armature reading) or balancing force (STEP reading) [N], Eq. (14):
    ``F_s0 (1 - STEP(t, 0, 0, t_r, 1))``."""
    return F_s0 * (1 - SF.step(t, 0, 0, t_r, 1))


def closure(m, n_c: int, armature: bool) -> dict:
    """What :func:`fused` puts into the model ``m`` of :func:`derive`: each contact
    point's force (Eq. (17), ``k / n_c`` and ``d_max / n_c``) and the release force."""
    cf = SF.contact_force()
    sub = {}
    for Fij, p, r in zip(m.F_c, m.pen, m.pen_rate, strict=True):
        sub[Fij] = cf.subs(
            {SF.p: p, SF.pdot: r, SF.k: SF.k / n_c, SF.d_max: SF.d_max / n_c}, simultaneous=True
        )
    sub[F_M if armature else F_b] = release_force()
    return sub


@derivation
def fused(bushings: bool = True, n_c: int = 6, levercam: bool = True, armature: bool = True):
    """The right-hand side with Eq. (17) and the release substituted, and its Jacobian.

    Returns ``(exprs, jac, args, n_q)``: the accelerations, then ``T_B``, the power of
    :attr:`DiscMBSModel.power`, the pads' normal forces (2, one caliper) and the pads'
    friction forces (2, one caliper); the Jacobian of the accelerations over ``(q, u)``,
    row-major; the arguments ``(t, q, u, PARAMS, CONTACT)``.
    """
    m = derive(bushings, n_c, levercam, armature)
    sub = closure(m, n_c, armature)
    # xreplace: a structural replacement of the symbols, the same expressions as subs
    # (tests compare the two) at a thousandth of its time on the large accelerations
    acc = [a.xreplace(sub) for a in m.acc]
    y = list(m.q) + list(m.u)
    N = [
        sum((sub[F] for F, s in zip(m.F_c, m.pad_of, strict=True) if s == i), sp.Integer(0))
        for i in range(2)
    ]
    fric = [mu * f * _reg() for f in N]
    outs = acc + [m.T_B.xreplace(sub), m.power.xreplace(sub)] + N + fric
    jac = [sp.diff(a, v) for a in acc for v in y]
    args = [t] + y + list(PARAMS) + list(CONTACT)
    return outs, jac, args, len(m.q)


@derivation
def energy_function(
    bushings: bool = True, n_c: int = 6, levercam: bool = True, armature: bool = True
):
    """``(energy, args)``: kinetic + potential energy over ``(q, u, PARAMS)``."""
    m = derive(bushings, n_c, levercam, armature)
    return m.energy, list(m.q) + list(m.u) + list(PARAMS)


@derivation
def static_equations(
    bushings: bool = True, n_c: int = 6, levercam: bool = True, armature: bool = True
):
    """Equilibrium of the caliper's bodies, released spring, disc sliding.

    Returns ``(res, jac, args, n_q)``: ``Q + dL/dq`` of the coordinates after ``phi`` with
    all speeds zero except ``omega``, the release force zero and Eq. (17) without damping;
    its Jacobian over those coordinates; arguments ``(q[1:], phi, PARAMS, k, n)``.
    """
    m = derive(bushings, n_c, levercam, armature)
    zero_u = {uu: 0 for uu in m.u[1:]}
    sub = {F_M: 0, F_b: 0, v_eps: 0}
    for Fij, p in zip(m.F_c, m.pen, strict=True):
        sub[Fij] = sp.Piecewise((SF.k / n_c * p**SF.n, p > 0), (0, True))
    res = []
    for a in range(1, len(m.q)):
        e = m.generalized_forces[a] + sp.diff(m.lagrangian, m.q[a])
        res.append(e.xreplace(zero_u).xreplace(sub).xreplace({omega: 1}))
    qs = list(m.q[1:])
    jac = [sp.diff(r, v) for r in res for v in qs]
    return res, jac, qs + [phi] + list(PARAMS) + [SF.k, SF.n], len(m.q)
