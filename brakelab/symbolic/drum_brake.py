r"""Paper B, sec. 3: a planar multibody model of the TKT-300 / TKTG-300M drum brake.

Minimal coordinates (Lagrange's equations of the second kind):

- ``phi``: drum angle (positive in the sense of the initial rotation, ``omega > 0``);
- ``theta_1``: closing rotation of lever 1 (the lever carrying the MO-300B
  electromagnet) about its fixed pivot (axis 3 of Fig. 5);
- ``theta_2``: closing rotation of lever 2 (axis 4 of Fig. 5).

``theta_i = 0`` is the released brake: the lining stands at the gap ``lambda``
from the round drum. Choices (documented in the notebook B_multibody_drum):

1. The shoes keep their orientation (paper B's "parallel primitives", Fig. 5)
   and translate with the shoe pin on the lever; shoe and lining masses are
   folded into the lever (their inertia about the lever pivot is part of
   ``I_i``). Paper B's bushings between shoe and lever are rigid here.
2. The operating spring (stiffness ``k_s``, force ``F_s0`` in the released state)
   acts horizontally between the lever tops at height ``H``; the balancing force
   ``F_b(t)`` (Fig. 6, pos. 2) acts against it at the same points and is released
   by a STEP (Eq. (14)) over the rise time.
3. Contact: one IMPACT (Eq. (17)) per shoe, on the penetration ``p_i`` of the
   lining into the drum at the shoe's centre line; the drum surface there is
   displaced by radial run-out ``e_r`` (the drum turning about an axis offset by
   ``e_r``) and ovality ``o_v`` (ellipse of semi-axes ``R_d + o_v`` and ``R_d``,
   first order in ``o_v / R_d``).
4. Coulomb friction ``mu N_i``, regularised as ``mu N_i v / sqrt(v**2 + v_eps**2)``
   of the sliding speed ``v = omega R_d``; it brakes the drum (Eq. (4) with the
   actual normal forces) and loads the levers: the friction force acts tangentially
   at the lining surface; the shoe, held parallel (choice 1), passes it to its lever at
   the shoe pin (the moment of the offset goes to the base through the parallel
   primitive). ``d_f`` is the horizontal offset of the shoe pin from the lever pivot,
   towards the drum, in the released position (:func:`pin_inward`, :func:`pin_up`):
   the friction force's arm about the pivot, ``F_f (d_f cos theta + h_s sin theta)``,
   which closes one lever (energised shoe) and opens the other (de-energised shoe).
   Which one depends on the sense of rotation ``s_w`` (``+1``: lever 1 energised),
   i.e. on lifting vs lowering. ``d_f = 0``: the pin on the vertical through the
   pivot (straight levers); ``d_f > 0``: the pin that far inward of the pivot.
5. The reaction torque ``T_R`` (Fig. 6, pos. 3) is signed as in paper B: positive
   while lifting (it decelerates the drum, Eq. (1) with +), negative while
   lowering.
6. Gravity acts on the levers (centres of mass at heights ``h_ic`` above the
   pivots, on the lever lines).

The equations of motion are Lagrange's of the second kind in ``q = (phi, theta_1,
theta_2)``, the contact forces ``N_i`` of Eq. (17) and the friction of Eq. (4) as
generalized forces ``Q``; on a round drum the drum's row is Eq. (1) with the braking
torque of Eq. (4) from the actual normal forces:

.. math::

   \frac{d}{dt} \frac{\partial L}{\partial \dot q} - \frac{\partial L}{\partial q} = Q,
   \qquad J \ddot\varphi = -\mu R_d \sum_i N_i \frac{v}{\sqrt{v^2 + v_\varepsilon^2}}
   - T_R, \qquad v = \dot\varphi R_d
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from brakelab.cache import derivation
from brakelab.symbolic.brake_symbols import (  # the brakes' shared symbols
    T_R,
    F_b,
    F_s0,
    J,
    e_r,
    k_s,
    lam,
    mu,
    omega,
    phi,
    phi_e,
    t,
    v_eps,
)
from brakelab.symbolic.notation import symbol

theta_1 = symbol("theta_1", "rad", "closing rotation of lever 1 (electromagnet lever)")
theta_2 = symbol("theta_2", "rad", "closing rotation of lever 2")
Omega_1 = symbol("Omega_1", "rad/s", "angular velocity of lever 1")
Omega_2 = symbol("Omega_2", "rad/s", "angular velocity of lever 2")

I_1 = symbol(
    "I_1",
    "kg*m**2",
    "moment of inertia of lever 1 with shoe and magnet about its pivot",
    positive=True,
)
I_2 = symbol(
    "I_2", "kg*m**2", "moment of inertia of lever 2 with shoe about its pivot", positive=True
)
m_1 = symbol("m_1", "kg", "mass of lever 1 with shoe and magnet", positive=True)
m_2 = symbol("m_2", "kg", "mass of lever 2 with shoe", positive=True)
h_1c = symbol("h_1c", "m", "height of the centre of mass of lever 1 above its pivot")
h_2c = symbol("h_2c", "m", "height of the centre of mass of lever 2 above its pivot")
g = symbol("g", "m/s**2", "standard gravity", positive=True)
h_s = symbol("h_s", "m", "height of the shoe pin (drum axis) above the lever pivots", positive=True)
H = symbol("H", "m", "height of the spring (rod) attachment above the lever pivots", positive=True)
d_f = symbol("d_f", "m", "horizontal offset of the shoe pin towards the drum from the lever pivot")
R_d = symbol("R_d", "m", "drum radius", positive=True)
o_v = symbol("o_v", "m", "ovality (semi-major minus semi-minor axis)", nonnegative=True)
phi_o = symbol("phi_o", "rad", "angle of the major axis at t = 0")
s_w = symbol(
    "s_w",
    "1",
    "sense of rotation: +1 the drum surface moves down at lever 1 (its shoe energised "
    "for d_f > 0), -1 the reverse",
)
N_1 = symbol("N_1", "N", "normal force at one shoe-drum contact", positive=True)
N_2 = symbol("N_2", "N", "normal force at the shoe of lever 2", positive=True)

Q = (phi, theta_1, theta_2)
U = (omega, Omega_1, Omega_2)
#: every constant of the model, in the order the generated functions take them
PARAMS = (
    J,
    I_1,
    I_2,
    m_1,
    m_2,
    h_1c,
    h_2c,
    g,
    h_s,
    H,
    d_f,
    k_s,
    F_s0,
    lam,
    R_d,
    mu,
    T_R,
    e_r,
    o_v,
    phi_e,
    phi_o,
    v_eps,
    s_w,
)

#: direction of each shoe (angle of the shoe centre line in the fixed frame):
#: lever 1 on the left (pi), lever 2 on the right (0)
PSI = (sp.pi, sp.Integer(0))
#: vertical direction of the friction force on each shoe for omega > 0 and s_w = +1
#: (drum turning counter-clockwise: the surface moves down at the left shoe, up at the
#: right one); s_w = -1 (the other sense of rotation) flips both
SIGMA = (-1, 1)


def reg(v):
    """Regularised sign of the sliding speed v: v / sqrt(v**2 + v_eps**2)."""
    return v / sp.sqrt(v**2 + v_eps**2)


def surface_shift(i):
    """Outward displacement of the drum surface at shoe ``i`` (0 or 1) [m].

    Run-out: the geometric centre at ``e_r (cos(phi + phi_e), sin(phi + phi_e))``
    moves the surface at the shoe direction ``psi`` by ``e_r cos(phi + phi_e - psi)``.
    Ovality: the ellipse radius ``R_d + o_v cos**2(psi - phi - phi_o)`` to first
    order in ``o_v / R_d``.
    """
    psi = PSI[i]
    return e_r * sp.cos(phi + phi_e - psi) + o_v * sp.cos(psi - phi - phi_o) ** 2


def pin_inward(th):
    """Inward (towards the drum axis) displacement of the shoe pin, lever turned by th [m]."""
    return d_f * (sp.cos(th) - 1) + h_s * sp.sin(th)


def pin_up(th):
    """Height of the shoe pin above the lever pivot, lever turned by th [m]."""
    return -d_f * sp.sin(th) + h_s * sp.cos(th)


@dataclass(frozen=True)
class DrumModel:
    """The derived model: accelerations and the outputs, as sympy expressions."""

    acc: sp.Matrix  # (phi'', theta_1'', theta_2'') in terms of Q, U, N_i, F_b
    penetration: tuple  # p_1, p_2 (q)
    penetration_rate: tuple  # dp_1/dt, dp_2/dt (q, u)
    friction: tuple  # friction force on each shoe F_f,i
    T_B: sp.Expr  # the shoes' torque on the drum (friction; normal forces if out of round)
    spring_force: sp.Expr  # force in the operating spring
    lagrangian: sp.Expr
    generalized_forces: tuple


@derivation
def derive() -> DrumModel:
    """Lagrange's equations for (phi, theta_1, theta_2) with the forces of Figs. 5-6."""
    qs = [sp.Function(str(s))(t) for s in Q]
    sub_q = dict(zip(Q, qs, strict=False))
    th = (theta_1, theta_2)
    # kinetic and potential energy (levers turn about fixed pivots, drum about its axis)
    Tk = (J * omega**2 + I_1 * Omega_1**2 + I_2 * Omega_2**2) / 2
    spring_shortening = H * (sp.sin(theta_1) + sp.sin(theta_2))
    V = (
        m_1 * g * h_1c * sp.cos(theta_1)
        + m_2 * g * h_2c * sp.cos(theta_2)
        - F_s0 * spring_shortening
        + k_s * spring_shortening**2 / 2
    )
    L = Tk - V
    # virtual work of the non-conservative forces
    F_f = tuple(mu * N * reg(omega * R_d) for N in (N_1, N_2))
    # the shoes' torque on the drum: friction, and the normal forces where the surface
    # under a shoe moves with phi (run-out, ovality: N does the work -N dp/dphi on the
    # drum; nothing on a round, centred drum)
    T_B = R_d * (F_f[0] + F_f[1]) + sum(
        (N * sp.diff(surface_shift(i), phi) for i, N in enumerate((N_1, N_2))), sp.Integer(0)
    )
    Qgen = [-(T_B + T_R), 0, 0]
    for i, (thi, N) in enumerate(zip(th, (N_1, N_2), strict=False)):
        Qgen[i + 1] += (
            -F_b * H * sp.cos(thi)  # balancing force, outward
            - N * sp.diff(pin_inward(thi), thi)  # normal force, outward
            + s_w * SIGMA[i] * F_f[i] * sp.diff(pin_up(thi), thi)
        )  # friction, acting on the lever at the horizontal arm d_f
    # Lagrange's equations of the second kind: d/dt dL/du - dL/dq = Q
    u_of = dict(zip(U, [sp.diff(qq, t) for qq in qs], strict=False))
    eqs = []
    for qi, ui, Qi in zip(Q, U, Qgen, strict=False):
        dLdu = sp.diff(L, ui).subs(u_of).subs(sub_q)
        dLdq = sp.diff(L, qi).subs(u_of).subs(sub_q)
        eqs.append(sp.diff(dLdu, t) - dLdq - Qi.subs(u_of).subs(sub_q))
    acc_f = [sp.diff(qq, t, 2) for qq in qs]
    sol = sp.solve(eqs, acc_f, dict=True)[0]
    back = {
        **{sp.diff(qq, t): uu for qq, uu in zip(qs, U, strict=False)},
        **{qq: s for qq, s in zip(qs, Q, strict=False)},
    }
    acc = sp.Matrix([sp.simplify(sol[a].subs(back)) for a in acc_f])
    pen = tuple(pin_inward(thi) - lam + surface_shift(i) for i, thi in enumerate(th))
    rate = tuple(sum(sp.diff(pp, qq) * uu for qq, uu in zip(Q, U, strict=False)) for pp in pen)
    Fs = F_s0 - k_s * spring_shortening
    return DrumModel(acc, pen, tuple(sp.expand(r) for r in rate), F_f, T_B, Fs, L, tuple(Qgen))


@derivation
def static_normal_forces(theta_c=0):
    """Normal forces in equilibrium (levers at rest, drum sliding, gravity on).

    Solves the lever equations of :func:`derive` for ``N_1, N_2`` with ``F_b = 0``
    at lever angle ``theta_c`` (small: the contact angle), the levers' weight moments
    included as in the dynamics (so the run settles on the static state it was set up
    for). Returns (N_1, N_2).
    """
    m = derive()
    eq = [m.acc[1], m.acc[2]]
    sub = {
        theta_1: theta_c,
        theta_2: theta_c,
        Omega_1: 0,
        Omega_2: 0,
        F_b: 0,
        v_eps: 0,
    }  # sliding (omega > 0): the regularised sign is 1
    sol = sp.solve([e.subs(sub) for e in eq], [N_1, N_2], dict=True)[0]
    return sp.simplify(sol[N_1]), sp.simplify(sol[N_2])


t_r = sp.Symbol("t_r", positive=True)  # release time of the balancing force [s]


@derivation
def fused_rhs():
    """Right-hand side with the contact and the balancing force substituted, and its Jacobian.

    The contact forces (Eq. (17)) of the penetrations and the balancing force
    ``F_b = F_s0 (1 - STEP(t, 0, 0, t_r, 1))`` (Eq. (14)) are substituted into the
    accelerations, so the Jacobian is exact (sympy differentiates the Piecewise).
    Returns ``(exprs, jac, args)``: the three accelerations and ``T_B``, the 3 x 6
    Jacobian row-major, and the argument symbols in order.
    """
    from brakelab.symbolic import solver_functions as SF

    m = derive()
    y = list(Q) + list(U)
    cf = SF.contact_force()
    N = [cf.subs({SF.p: m.penetration[i], SF.pdot: m.penetration_rate[i]}) for i in range(2)]
    Fb = F_s0 * (1 - SF.step(t, 0, 0, t_r, 1))
    sub = {N_1: N[0], N_2: N[1], F_b: Fb}
    acc = [a.subs(sub) for a in m.acc]
    TB = m.T_B.subs(sub)
    args = [t] + y + list(PARAMS) + [SF.k, SF.n, SF.d_max, SF.p_max, t_r]
    jac = [sp.diff(a, v) for a in acc for v in y]
    return acc + [TB], jac, args
