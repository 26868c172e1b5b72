"""The SIME 45K multibody model a second time: Kane's method (sympy.physics.mechanics).

An independent formulation of the full variant of :mod:`brakelab.symbolic.disc_brake_mbs`
(pillar on its pivot pin, lever-cam on its link pin, pads on their pins, armature), with
the same generalized coordinates, built from frames, points, rigid bodies and particles
and loads applied at points, with :class:`sympy.physics.mechanics.KanesMethod`; no
energy function and no Lagrangian enter. Only the symbols (and the contact points'
layout, :func:`~brakelab.symbolic.disc_brake_mbs.contact_points`) are shared.
:func:`brakelab.numeric.disc_brake_mbs.formulations_agree` integrates both through the
closing and the impact and compares the states.

Frame ``N``: ``N.x`` along the disc axis towards the disc from the moving side, ``N.y``
along the pillar. The pillar is a rigid body in the frame ``B`` turned by ``-theta``
about ``N.z`` (its top moves towards the disc), its pivot the point ``x_P N.x``; the
lever-cam a rigid body turning by ``psi`` about its fixed pivot (its input and cam
points on the arms ``a_c`` and ``a_c h_p / h_l`` along its frame's ``y``); the pads
and the armature particles on points that move along ``N.x`` only (guided). The pins
are springs along ``N.x`` between the points they join; the operating spring and the
magnet's pull act on the armature; each contact force along ``-N.x`` (pad a) or ``N.x``
(pad b) on its pad; friction as a torque on the disc; ``z_cal`` calipers: the disc's
loads from the calipers, and its inertia, divided by ``z_cal`` (one caliper's equations).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from brakelab.cache import derivation
from brakelab.symbolic import disc_brake_mbs as L


@dataclass(frozen=True)
class KaneModel:
    q: tuple
    u: tuple
    mass: sp.Matrix
    forcing: sp.Matrix
    F_c: tuple
    pen: tuple
    pen_rate: tuple


@derivation
def derive(n_c: int = 6) -> KaneModel:
    """Kane's equations of the full variant (bushings, lever-cam, armature)."""
    plain_q = [L.phi, L.theta, L.x_P, L.psi, L.x_a, L.x_b]
    plain_u = [L.omega, L.Omega, L.xd_P, L.Psi, L.xd_a, L.xd_b]
    q = list(np.atleast_1d(me.dynamicsymbols("kq0:6")))
    u = list(np.atleast_1d(me.dynamicsymbols("ku0:6")))
    tt = me.dynamicsymbols._t
    kd = [sp.diff(a, tt) - b for a, b in zip(q, u, strict=True)]
    to_u = {sp.diff(a, tt): b for a, b in zip(q, u, strict=True)}
    phi, th, xP, ps, xa, xb = q
    w, Om, vP, Ps, va, vb = u

    N = me.ReferenceFrame("N")
    Ob = me.Point("O")
    Ob.set_vel(N, 0)

    def guided(name, x):  # a point moving along N.x only
        P = Ob.locatenew(name, x * N.x)
        P.set_vel(N, P.pos_from(Ob).dt(N).subs(to_u))
        return P

    # disc: one caliper's share of its inertia (z_cal calipers act on it alike)
    Dm = N.orientnew("Dm", "Axis", [phi, N.z])
    Dm.set_ang_vel(N, w * N.z)
    disc = me.RigidBody("disc", Ob, Dm, 1, (me.inertia(Dm, 0, 0, L.J / L.z_cal), Ob))
    # moving pillar
    B = N.orientnew("B", "Axis", [-th, N.z])
    B.set_ang_vel(N, -Om * N.z)
    Pv = guided("Pv", xP)
    G = Pv.locatenew("G", L.h_G * B.y)
    G.v2pt_theory(Pv, N, B)
    I_G = L.I_P - L.m_P * L.h_G**2
    pillar = me.RigidBody("pillar", G, B, L.m_P, (me.inertia(B, 0, 0, I_G), G))
    pin_a = Pv.locatenew("pin_a", L.h_p * B.y)
    link = Pv.locatenew("link", L.h_l * B.y)
    top = Pv.locatenew("top", L.H_p * B.y)
    for P in (pin_a, link, top):
        P.v2pt_theory(Pv, N, B)
    # lever-cam about its fixed pivot
    C = N.orientnew("C", "Axis", [-ps, N.z])
    C.set_ang_vel(N, -Ps * N.z)
    Cp = me.Point("Cp")
    Cp.set_vel(N, 0)
    cam_in = Cp.locatenew("cam_in", L.a_c * C.y)
    cam_out = Cp.locatenew("cam_out", L.a_c * L.h_p / L.h_l * C.y)
    for P in (cam_in, cam_out):
        P.v2pt_theory(Cp, N, C)
    lever = me.RigidBody("levercam", Cp, C, 1, (me.inertia(C, 0, 0, L.I_c), Cp))
    # pads and armature, guided along the axis
    Pa, Pb = guided("Pa", xa), guided("Pb", xb)
    s = top.pos_from(Ob).dot(N.x)
    Aq = guided("Aq", s)
    bodies = [
        disc,
        pillar,
        lever,
        me.Particle("pad_a", Pa, L.m_pad),
        me.Particle("pad_b", Pb, L.m_pad),
        me.Particle("armature", Aq, L.m_a),
    ]

    def xof(P, frame_pt=Ob):
        return P.pos_from(frame_pt).dot(N.x)

    loads = [(G, -L.m_P * L.g_r * N.y)]
    # pins: springs along N.x between the points they join
    loads.append((Pv, -L.k_b * xP * N.x))
    for P1, d in ((Pa, xof(Pa) - xof(pin_a)), (Pb, xof(Pb) - xof(cam_out, Cp))):
        P2 = pin_a if P1 is Pa else cam_out
        loads += [(P1, -L.k_b * d * N.x), (P2, L.k_b * d * N.x)]
    d = xof(link) - xof(cam_in, Cp)
    loads += [(link, -L.k_b * d * N.x), (cam_in, L.k_b * d * N.x)]
    # operating spring and the magnet's pull on the armature
    loads.append((Aq, (L.F_s0 - L.k_s * s - L.F_M) * N.x))
    # contacts along the axis, friction on the disc, load torque
    F_c, pen, rate = [], [], []
    R_m = (L.R_o + L.R_i) / 2
    reg = w * R_m / sp.sqrt((w * R_m) ** 2 + L.v_eps**2)
    T_disc = -L.T_R / L.z_cal
    for i, (P, side) in enumerate(((Pa, 1), (Pb, -1))):
        for j, (r, a) in enumerate(L.contact_points(n_c)):
            Fij = sp.Symbol(f"F_c{'ab'[i]}_{j + 1}")
            face = side * L.w_l * sp.cos(phi - a)  # the disc face's shift towards the pad
            p = xof(P) - L.lam + face
            pr = P.vel(N).dot(N.x) + sp.diff(face, phi) * w
            # on the pad: pushed back, -N.x on pad a (towards the disc is +x for its
            # travel coordinate); the same for pad b in its own travel coordinate
            loads.append((P, -Fij * N.x))
            # on the disc: the face's motion against the force, and the friction torque
            T_disc += -Fij * sp.diff(face, phi) - L.mu * Fij * reg * (
                r + L.e_r * sp.cos(phi + L.phi_e)
            )
            F_c.append(Fij)
            pen.append(p)
            rate.append(pr)
    loads.append((Dm, T_disc * N.z))
    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    back = {**dict(zip(u, plain_u, strict=True)), **dict(zip(q, plain_q, strict=True))}
    return KaneModel(
        tuple(plain_q),
        tuple(plain_u),
        kane.mass_matrix.subs(back),
        kane.forcing.subs(back),
        tuple(F_c),
        tuple(sp.sympify(p).subs(back) for p in pen),
        tuple(sp.sympify(r).subs(back) for r in rate),
    )
