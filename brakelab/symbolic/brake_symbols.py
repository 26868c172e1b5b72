"""Paper B's symbols that its brakes share: the rotor, the load, the spring and its
release, the gap, friction and run-out, declared once for the drum brake
(:mod:`brakelab.symbolic.drum_brake`), the disc brake (:mod:`brakelab.symbolic.disc_brake`),
the braking-impulse identity (:mod:`brakelab.symbolic.engagement`) and the closed-form
relations (:mod:`brakelab.symbolic.closed_form`).

"Rotor" is the brake drum of the TKT-300 or the disc of the SIME 45K; "friction
element" its shoe's lining or its pad.
"""

from __future__ import annotations

from brakelab.symbolic.notation import symbol

t = symbol("t", "s", "time", nonnegative=True)
phi = symbol("phi", "rad", "rotor angle (drum or disc), positive in the initial rotation")
omega = symbol("omega", "rad/s", "nominal angular velocity of the brake drum/disc", positive=True)
J = symbol("J", "kg*m**2", "reduced mass moment of inertia (motor shaft)", positive=True)
mu = symbol("mu", "1", "coefficient of friction", positive=True)
T_R = symbol("T_R", "N*m", "reaction torque, signed: + lifting, - lowering")
k_s = symbol("k_s", "N/m", "stiffness of the spring element", positive=True)
F_s0 = symbol("F_s0", "N", "spring force in the released position", positive=True)
F_b = symbol("F_b", "N", "balancing force on each lever top (Fig. 6, pos. 2)")
lam = symbol(
    "lam",
    "m",
    "gap lambda between a friction element (lining or pad) and the rotor, released brake",
    latex=r"\lambda",
    positive=True,
)
e_r = symbol("e_r", "m", "radial run-out (offset of the rotor's axis)", nonnegative=True)
phi_e = symbol("phi_e", "rad", "angle of the run-out offset at t = 0")
v_eps = symbol("v_eps", "m/s", "regularisation speed of Coulomb friction", positive=True)
