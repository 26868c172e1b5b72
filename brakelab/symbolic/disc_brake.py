r"""Paper B, secs. 3.3, 4.2: a planar multibody model of the SIME 45K caliper disc brake.

Minimal coordinates (Lagrange's equations):

- ``phi``: disc angle;
- ``theta``: rotation of the moving pillar (Fig. 4, item 5) about its pivot on the
  base. Through the horizontal lever-cam mechanism (item 3) the pillar moves both
  pads towards the disc by the same ``u = h_p sin(theta)``: the pads reach the disc
  together ("dynamically balanced", sec. 4.2).

The fixed pillar (item 7) carries the electromagnet (item 6) and does not move.
The operating spring (stiffness ``k_s``, preload ``F_s0``) pushes the moving pillar
at height ``H_p``; the balancing force ``F_b(t)`` (Eq. (14)) holds it open until
released. One IMPACT contact (Eq. (17)) per pad; lateral run-out ``w_l`` tilts the
disc face (pad a sees ``+w_l cos(phi)``, pad b ``-w_l cos(phi)``); radial run-out
``e_r`` moves the friction radius, ``R_e + e_r cos(phi + phi_e)``: it changes the
braking torque's lever arm, not the pad forces. Pad friction is tangential to the
disc, perpendicular to the pillar's plane of motion: it exerts no moment on it.

The disc's equation is Eq. (1) with the braking torque of Eq. (5) from the actual pad
forces (``n_c`` calipers, two pads each):

.. math::

   J \ddot\varphi = -n_c R \mu (N_a + N_b) \frac{v}{\sqrt{v^2 + v_\varepsilon^2}} - T_R,
   \qquad R = R_e + e_r \cos(\varphi + \varphi_e), \qquad v = \dot\varphi R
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
    t,  # noqa: F401 - read through this module by its users
    v_eps,
)
from brakelab.symbolic.notation import symbol

theta = symbol("theta", "rad", "closing rotation of the moving pillar")
Omega = symbol("Omega", "rad/s", "angular velocity of the moving pillar")
I_p = symbol(
    "I_p",
    "kg*m**2",
    "inertia of moving pillar, armature, lever-cam and pads, reduced to the pillar pivot",
    positive=True,
)
h_p = symbol("h_p", "m", "height of the pad line above the pillar pivot", positive=True)
H_p = symbol("H_p", "m", "height of the spring attachment above the pillar pivot", positive=True)
R_e = symbol("R_e", "m", "average equivalent friction radius", positive=True)
w_l = symbol("w_l", "m", "lateral run-out of the disc face at the pads", nonnegative=True)
N_a = symbol("N_a", "N", "normal force on pad a", positive=True)
N_b = symbol("N_b", "N", "normal force on pad b", positive=True)
n_c = symbol("n_c", "1", "number of calipers (pairs of pads) on the disc", positive=True)

Q = (phi, theta)
U = (omega, Omega)
PARAMS = (J, I_p, h_p, H_p, k_s, F_s0, lam, R_e, mu, T_R, e_r, w_l, phi_e, v_eps, n_c)


@dataclass(frozen=True)
class DiscModel:
    acc: sp.Matrix
    penetration: tuple
    penetration_rate: tuple
    friction: tuple
    friction_radius: sp.Expr
    T_B: sp.Expr


@derivation
def derive() -> DiscModel:
    """Lagrange's equations for (phi, theta); ``n_c`` identical calipers move alike."""
    R = R_e + e_r * sp.cos(phi + phi_e)
    u = h_p * sp.sin(theta)
    reg = omega * R / sp.sqrt((omega * R) ** 2 + v_eps**2)
    F_f = (mu * N_a * reg, mu * N_b * reg)
    T_B = n_c * R * (F_f[0] + F_f[1])  # Eq. (5) with the actual pad forces
    s = H_p * sp.sin(theta)
    # one caliper's pillar; the disc sees n_c calipers
    V = -F_s0 * s + k_s * s**2 / 2
    Tk = (J * omega**2 + n_c * I_p * Omega**2) / 2
    Qgen = [-(T_B + T_R), n_c * (-F_b * H_p * sp.cos(theta) - (N_a + N_b) * sp.diff(u, theta))]
    acc = sp.Matrix(
        [
            sp.simplify((Qgen[0] - sp.diff(-V, phi)) / sp.diff(Tk, omega, 2)),
            sp.simplify((Qgen[1] + sp.diff(-V, theta) * n_c) / sp.diff(Tk, Omega, 2)),
        ]
    )
    pen = (u - lam + w_l * sp.cos(phi), u - lam - w_l * sp.cos(phi))
    rate = tuple(sp.diff(pp, phi) * omega + sp.diff(pp, theta) * Omega for pp in pen)
    return DiscModel(acc, pen, rate, F_f, R, T_B)
