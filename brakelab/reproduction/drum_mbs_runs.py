"""The multibody TKT-300 in paper B's cases: runs memoised per process, Fig. 9's curve,
Figs. 10-11's K_d over the surface's phase, Fig. 15's increase with a STEP release.
"""

from __future__ import annotations

import functools

from brakelab.numeric.drum_brake_mbs import (
    MBSRun,
    case,
    simulate,
)

# --- the drum claims under this model ------------------------------------------------
PHASES = (0.0, 2.1, 4.2)  # run-out / major-axis angles at t = 0 [rad] (the claims' set)
FIG9_GAPS = (0.6e-3, 0.75e-3, 1.0e-3, 1.25e-3, 1.3e-3)


@functools.lru_cache(maxsize=64)
def _run(name: str, t_end, kw: tuple) -> MBSRun:
    return simulate(case(name, **dict(kw)), t_end=t_end)


def run(name: str, t_end=None, **kw) -> MBSRun:
    """:func:`simulate` of case ``name`` with ``kw`` on top, memoised per process."""
    return _run(name, t_end, tuple(sorted(kw.items())))


def fig9_curve(gaps=FIG9_GAPS, **kw) -> dict:
    """K_d (larger shoe) against the gap [m], Fig. 9 inputs, 0.35 s runs; and the ratio of
    K_d at 1.25 mm to K_d at 0.75 mm (the paper's shape: its Fig. 9 value over its Fig. 8
    magnet-lever value)."""
    kd = {float(g): run("fig9", 0.35, gap=float(g), **kw).metrics["Kd_max"] for g in gaps}
    k125 = run("fig9", 0.35, gap=1.25e-3, **kw).metrics["Kd_max"]
    k075 = run("fig9", 0.35, gap=0.75e-3, **kw).metrics["Kd_max"]
    return dict(Kd=kd, Kd_1p25=k125, ratio_1p25_0p75=k125 / k075)


def surface_kd(name: str, kind: str, **kw) -> float:
    """Largest K_d of the braking torque over the run-out / ovality phases (Figs. 10, 11)."""
    ph = "phi_e" if kind == "runout" else "phi_o"
    return max(run(name, **kw, **{ph: a}).metrics["Kd_torque"] for a in PHASES)


def fig15_increase(**kw) -> float:
    """Increase [%] of t_B (first contact to stop) of the TKTG-300M over the TKT-300, Fig. 15
    inputs (no magnet or thruster mass): the thruster's piston descent taken as the STEP
    release over t_piston (the armature belongs to the magnet brake only)."""
    a = run("fig15", **kw).metrics["braking_time"]
    b = run("fig15", actuator="thruster", release="step", **kw).metrics["braking_time"]
    return 100.0 * (b / a - 1.0)
