"""Paper B's dynamic coefficient K_d: what it measures and the variants brakelab reports.

A spring brake does not apply its torque gently: the shoes (pads) cross the gap, hit
the drum (disc) and the friction force overshoots its static value before it settles.
Paper B measures that shock by the dynamic coefficient (sec. 4.2), the peak of a force
over the value it settles to; brakelab's models report three variants
(:func:`definitions`): per lever ``K_d,i = max_t F_f,i(t) / F_f,i^st``, the larger of the
two shoes ``K_d = max_i K_d,i``, and of the braking torque ``K_d,T = max_t T_B(t) /
T_B^st``. A brake without the effect has ``K_d = 1``, so a claim on K_d is scored on
its overshoot :data:`overshoot` ``K_d - 1`` (brakelab.report.targets, score
``overshoot``): a K_d of 1.02 against 1.04 is +100 % on the overshoot, only +2.0 % on
K_d (the report's rows give paper B's own cases).
"""

from __future__ import annotations

import sympy as sp

from brakelab.symbolic.notation import symbol

K_d = symbol(
    "K_d",
    "1",
    "dynamic coefficient: the peak of a friction force (or the braking "
    "torque) over its static value, max F(t) / F_st (paper B, sec. 4.2); the larger "
    "of the shoes unless a shoe is named",
    latex="K_d",
)
K_d1 = symbol(
    "K_d1",
    "1",
    "dynamic coefficient of lever 1's shoe (the lever with the electromagnet)",
    latex="K_{d,1}",
)
K_d2 = symbol("K_d2", "1", "dynamic coefficient of lever 2's shoe", latex="K_{d,2}")
K_dT = symbol(
    "Kd_torque",
    "1",
    "dynamic coefficient of the braking torque, max T_B(t) / T_st",
    latex="K_{d,T}",
)
F_f1max = symbol("F_f1max", "N", "peak friction force at shoe 1", latex=r"F_{f,1}^{\max}")
F_f2max = symbol("F_f2max", "N", "peak friction force at shoe 2", latex=r"F_{f,2}^{\max}")
F_st = symbol(
    "F_static",
    "N",
    "static friction force of one shoe: mu N_s with the spring fully developed and no impact",
    latex=r"F_{st}",
    positive=True,
)
T_Bmax = symbol("T_Bmax", "N*m", "peak braking torque", latex=r"T_B^{\max}")
T_st = symbol(
    "T_static",
    "N*m",
    "static braking torque (the brake's torque setting T_set)",
    latex=r"T_{st}",
    positive=True,
)

#: what a claim on a dynamic coefficient is scored on: the overshoot over the static value
overshoot = K_d - 1


def definitions() -> list[sp.Eq]:
    """The variants as equations: per lever, the larger shoe, the torque, the overshoot."""
    return [
        sp.Eq(K_d1, F_f1max / F_st),
        sp.Eq(K_d2, F_f2max / F_st),
        sp.Eq(K_d, sp.Max(K_d1, K_d2)),
        sp.Eq(K_dT, T_Bmax / T_st),
        sp.Eq(sp.Symbol(r"\mathrm{overshoot}"), overshoot),
    ]
