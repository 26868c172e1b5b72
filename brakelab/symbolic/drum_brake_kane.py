"""The TKT-300 multibody model a second time: Kane's method (sympy.physics.mechanics).

An independent formulation of the mechanism of :mod:`brakelab.symbolic.drum_brake_mbs`
(same bodies, joints and forces, same generalized coordinates), built from frames,
points, rigid bodies and particles, and loads applied at points, with
:class:`sympy.physics.mechanics.KanesMethod`; no energy function and no Lagrangian
enter (the symbols are the Lagrange module's, e.g. the wrap angle ``beta_w``).
:func:`brakelab.numeric.drum_brake_mbs.formulations_agree` integrates both through the
closing and the impact and compares the states.

Bodies: the drum (rotation ``phi`` about the fixed axis ``N.z``); lever 1 (frame
rotated by ``-theta_1`` about ``N.z``: its top moves towards the drum) and lever 2
(``+theta_2``), each a rigid body with its centre of mass on the lever line; the
shoes as particles translated by ``(x_i, y_i)`` (the parallel primitive holds their
orientation), joined to the lever pins by the bushing force ``k_b (pin - shoe)``;
the armature as a particle moving with the closing ``c`` of the lever tops along
``N.x`` (its reduced inertia ``m_a``). Loads: gravity on every body, the operating
spring and the release force between the lever tops (the magnet's pull on the
armature particle in the armature reading), the contact forces along the inward
normal at each contact point, Coulomb friction along the drum surface's velocity on
the shoes and ``-R_d mu F`` on the drum, ``-T_R`` on the drum.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from brakelab.cache import derivation
from brakelab.symbolic import drum_brake_mbs as L

# same symbols as the Lagrange model (the comparison feeds both the same numbers)
S = L


@dataclass(frozen=True)
class KaneModel:
    q: tuple
    u: tuple
    mass: sp.Matrix  # M(q) of M u' = f
    forcing: sp.Matrix  # f(q, u, F_c, F_rel)
    F_c: tuple  # contact-force symbols, shoe-major
    pen: tuple  # penetration of each point, from the points' positions
    pen_rate: tuple  # its rate, from the points' velocities
    F_rel: sp.Symbol  # release force (magnet pull or balancing force)


@derivation
def derive(bushings: bool = True, n_c: int = 5, armature: bool = True) -> KaneModel:
    """Kane's equations of the variant (the same variants as the Lagrange model).

    Coordinates and speeds are ``dynamicsymbols`` while the equations are formed, then
    replaced by the Lagrange model's symbols, so the two can be fed the same numbers.
    """
    plain_q = [S.phi, S.theta_1, S.theta_2]
    plain_u = [S.omega, S.Omega_1, S.Omega_2]
    if bushings:
        plain_q += [S.x_1, S.y_1, S.x_2, S.y_2]
        plain_u += [S.xd_1, S.yd_1, S.xd_2, S.yd_2]
    q = me.dynamicsymbols(" ".join(f"kq{k}" for k in range(len(plain_q))))
    u = me.dynamicsymbols(" ".join(f"ku{k}" for k in range(len(plain_q))))
    q, u = list(np.atleast_1d(q)), list(np.atleast_1d(u))
    tt = me.dynamicsymbols._t
    kd = [sp.diff(qq, tt) - uu for qq, uu in zip(q, u, strict=True)]
    to_u = {sp.diff(qq, tt): uu for qq, uu in zip(q, u, strict=True)}
    phi, th1, th2 = q[:3]
    w, Om1, Om2 = u[:3]
    th, Om = (th1, th2), (Om1, Om2)

    N = me.ReferenceFrame("N")
    Ob = me.Point("O")
    Ob.set_vel(N, 0)
    # drum about the fixed axis
    Dm = N.orientnew("Dm", "Axis", [phi, N.z])
    Dm.set_ang_vel(N, w * N.z)
    drum = me.RigidBody("drum", Ob, Dm, 1, (me.inertia(Dm, 0, 0, S.J), Ob))
    # levers: lever 1 on the left turns by -theta_1 about N.z (its top moves to +x)
    X0 = sp.Symbol("X_0")  # distance of the released pins from the drum axis (drops out)
    sgn = (1, -1)  # inward direction of each side along N.x
    pins, tops, levers, masscentres = [], [], [], []
    for i in range(2):
        Li = N.orientnew(f"L{i + 1}", "Axis", [-sgn[i] * th[i], N.z])
        Li.set_ang_vel(N, -sgn[i] * Om[i] * N.z)
        P = Ob.locatenew(f"P{i + 1}", -sgn[i] * (X0 + S.d_f) * N.x - S.h_s * N.y)
        P.set_vel(N, 0)
        m_i, I_i, h_i = ((S.m_L1, S.I_L1, S.h_L1), (S.m_L2, S.I_L2, S.h_L2))[i]
        G = P.locatenew(f"G{i + 1}", h_i * Li.y)
        G.v2pt_theory(P, N, Li)
        levers.append(
            me.RigidBody(f"lever{i + 1}", G, Li, m_i, (me.inertia(Li, 0, 0, I_i - m_i * h_i**2), G))
        )
        masscentres.append(G)
        pin = P.locatenew(f"pin{i + 1}", sgn[i] * S.d_f * Li.x + S.h_s * Li.y)
        pin.v2pt_theory(P, N, Li)
        top = P.locatenew(f"A{i + 1}", S.H * Li.y)
        top.v2pt_theory(P, N, Li)
        pins.append(pin)
        tops.append(top)
    released = {qq: 0 for qq in q}
    # shoes: translated by (x_i inward, y_i up), or the pins themselves (fused)
    shoe_pts = []
    for i in range(2):
        if bushings:
            xi, yi = q[3 + 2 * i], q[4 + 2 * i]
            Sp = Ob.locatenew(f"S{i + 1}", -sgn[i] * X0 * N.x + sgn[i] * xi * N.x + yi * N.y)
            Sp.set_vel(N, Sp.pos_from(Ob).dt(N).subs(to_u))
        else:
            Sp = pins[i]
        shoe_pts.append(Sp)
    shoes = [me.Particle(f"shoe{i + 1}", shoe_pts[i], S.m_sh) for i in range(2)]
    bodies = [drum, *levers, *shoes]
    loads = [(G, -b.mass * S.g * N.y) for G, b in zip(masscentres, levers, strict=True)]
    loads += [(sh.point, -S.m_sh * S.g * N.y) for sh in shoes]
    if bushings:  # translational spring between pin and shoe (no damping, no moment)
        for i in range(2):
            d = (pins[i].pos_from(Ob) - shoe_pts[i].pos_from(Ob)).express(N)
            d = d - d.subs(released)
            loads += [(shoe_pts[i], S.k_b * d), (pins[i], -S.k_b * d)]
    # operating spring between the lever tops, along N.x
    c = (tops[0].pos_from(Ob) - tops[1].pos_from(Ob)).express(N).dot(N.x)
    c = c - c.subs(released)
    F_sp = S.F_s0 - S.k_s * c
    loads += [(tops[0], F_sp * N.x), (tops[1], -F_sp * N.x)]
    F_rel = S.F_M if armature else S.F_b
    if armature:
        # the armature moves with the closing c (rigid push rod); the magnet's pull on it
        # acts against c, its reaction is carried by lever 1 inside the magnet's mass
        Aq = Ob.locatenew("Q_a", c * N.x)
        Aq.set_vel(N, Aq.pos_from(Ob).dt(N).subs(to_u))
        bodies.append(me.Particle("armature", Aq, S.m_a))
        loads.append((Aq, -F_rel * N.x))
    else:  # the balancing force of Fig. 6 at the lever tops
        loads += [(tops[0], -F_rel * N.x), (tops[1], F_rel * N.x)]
    # contacts (Eq. 17 magnitudes F_c), friction, load torque
    F_c, pen, rate = [], [], []
    reg = w * S.R_d / sp.sqrt((w * S.R_d) ** 2 + S.v_eps**2)
    T_drum = -S.T_R
    for i in range(2):
        r_s = shoe_pts[i].pos_from(Ob).express(N)  # in N's basis, so that subs reaches it
        disp = r_s - r_s.subs(released)
        for j, a in enumerate(L.contact_angles(n_c)):
            Fij = sp.Symbol(f"F_c{i + 1}_{j + 1}")
            psi = L.PSI[i] + a
            n_in = -(sp.cos(psi) * N.x + sp.sin(psi) * N.y)
            tan = -sp.sin(psi) * N.x + sp.cos(psi) * N.y
            shift = L.surface_shift(psi).subs(S.phi, phi)
            p = disp.dot(n_in) - S.lam + shift
            pr = shoe_pts[i].vel(N).dot(n_in) + sp.diff(shift, phi) * w
            Ff = S.mu * Fij * reg
            loads.append((shoe_pts[i], -Fij * n_in + S.s_w * Ff * tan))
            # on the drum: the friction torque, and the normal force's moment about the
            # axis when the surface is displaced (run-out, ovality)
            T_drum += -S.R_d * Ff - Fij * sp.diff(shift, phi)
            F_c.append(Fij)
            pen.append(p)
            rate.append(pr)
    loads.append((Dm, T_drum * N.z))
    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    back = {**dict(zip(u, plain_u, strict=True)), **dict(zip(q, plain_q, strict=True)), X0: 0}
    # speeds before coordinates: u(t) and q(t) are distinct functions
    return KaneModel(
        tuple(plain_q),
        tuple(plain_u),
        kane.mass_matrix.subs(back),
        kane.forcing.subs(back),
        tuple(F_c),
        tuple(sp.sympify(p).subs(back) for p in pen),
        tuple(sp.sympify(r).subs(back) for r in rate),
        F_rel,
    )
