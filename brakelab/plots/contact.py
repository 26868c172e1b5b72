"""Paper B's contact and release functions drawn: STEP (Eq. 18) and IMPACT (Eq. 17).

No solving: the values come from :mod:`brakelab.numeric.solver_functions` (the
functions generated from :mod:`brakelab.symbolic.solver_functions`).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from brakelab.numeric import solver_functions as SF


def step_figure(rise_time: float):
    """STEP(t, 0, 0, t_r, 1) and STEP5 over the rise time ``rise_time`` [s], and STEP's
    slope: the share of the spring force released at time t (Eq. 14 with Eq. 18)."""
    t = np.linspace(-0.2 * rise_time, 1.3 * rise_time, 400)
    s = np.array([SF.step(x, 0.0, 0.0, rise_time, 1.0) for x in t])
    s5 = np.array([SF.step5(x, 0.0, 0.0, rise_time, 1.0) for x in t])
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.3), layout="constrained")
    a.plot(t, s, lw=1.6, label="STEP (cubic, Eq. 18): ADAMS's")
    a.plot(t, s5, lw=1.0, ls="--", label="STEP5 (quintic)")
    a.set(
        xlabel="time t [s]",
        ylabel="STEP(t, 0, 0, $t_r$, 1) [–]",
        title=f"A smooth switch from 0 to 1 over $t_r$ = {rise_time:g} s",
    )
    a.legend(fontsize=8, loc="lower right")
    b.plot(t, np.gradient(s, t), lw=1.6, label="STEP's slope")
    b.set(
        xlabel="time t [s]",
        ylabel="d STEP / dt [1/s]",
        title="Its slope is continuous: no jerk at either end",
    )
    b.legend(fontsize=8, loc="lower center")
    for ax in (a, b):
        ax.grid(alpha=0.3)
    return fig


def impact_figure(k: float, n: float, d_max: float, p_max: float, rate: float = 0.5):
    """IMPACT, Eq. (17), with a brake's contact data [SI: k in N/m**n, d_max in N*s/m,
    p_max in m]. Left: the normal force against the penetration p for the closing rate
    ``rate`` [m/s], for the rate's opposite and at rest, and the same law with full
    damping from the first touch (p_max -> 0): its force jumps at p = 0 and would pull
    at separation. Right: the damping coefficient, STEP(p, 0, 0, p_max, d_max)."""
    p = np.linspace(0.0, 2.0 * p_max, 400)[1:]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
    for r, ls in ((rate, "-"), (0.0, "--"), (-rate, ":")):
        f = [SF.contact_force(x, r, k, n, d_max, p_max) for x in p]
        a.plot(1e3 * p, f, ls=ls, lw=1.4, label=f"dp/dt = {r:+g} m/s")
    f0 = [SF.contact_force(x, rate, k, n, d_max, 1e-3 * p_max) for x in p]
    a.plot(
        1e3 * p,
        f0,
        color="tab:red",
        lw=0.9,
        alpha=0.7,
        label=f"full damping from the touch,\ndp/dt = {rate:+g} m/s",
    )
    a.axvline(1e3 * p_max, color="0.5", lw=0.8)
    a.set(
        xlabel="penetration p [mm]",
        ylabel="normal force $F_n$ [N]",
        xlim=(0, None),
        ylim=(0, None),
        title="Eq. (17): $F_n = k p^n$ + c(p) dp/dt",
    )
    a.legend(fontsize=8, loc="upper left")
    c = [SF.step(x, 0.0, 0.0, p_max, d_max) for x in p]
    b.plot(1e3 * p, c, lw=1.6, label="c(p) = STEP(p, 0, 0, $p_{max}$, $d_{max}$)")
    b.axhline(d_max, color="0.5", lw=0.8, ls="--", label=f"$d_{{max}}$ = {d_max:g} N·s/m")
    b.axvline(1e3 * p_max, color="0.5", lw=0.8)
    b.set(
        xlabel="penetration p [mm]",
        ylabel="damping coefficient c [N·s/m]",
        xlim=(0, None),
        ylim=(0, 1.15 * d_max),
        title="The damping ramps in over $p_{max}$ (grey line)",
    )
    b.legend(fontsize=8, loc="lower right")
    for ax in (a, b):
        ax.grid(alpha=0.3)
    return fig
