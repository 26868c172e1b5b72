"""Paper B, Fig. 15: the TKTG-300M's thruster against the magnet brake (engagement times).

See :mod:`brakelab.report.paper_B_shared` for the models, parameter sets and bases
these claims share.
"""

from __future__ import annotations

import numpy as np

from brakelab.numeric import drum_brake as DR
from brakelab.numeric import drum_brake_mbs as MB
from brakelab.numeric import engagement as E
from brakelab.plots import drum_brake as P
from brakelab.report.paper_B_shared import (
    TB_CRITERION,
    _audit,
    _closed_tb,
    _drum,
    _mbs,
)
from brakelab.report.registry import Result, claim
from brakelab.targets import paper_value


def _fig15_release(a, b):
    """What identity E2 says of the Fig. 15 increase counted from the release."""
    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    eps = a.static["eps"]
    target = paper_value("B.fig15.braking_time_increase")
    need = E.eps_for_increase(*args, target, t_c=tc)
    ratio = (need / (1 - need)) / (eps / (1 - eps))  # eps/(1 - eps) ~ (H/h_s)**2
    return (
        "By the braking-impulse identity (E2, brakelab.numeric.engagement) the increase "
        "counted from the release depends on no lever mass or contact datum, only on the "
        f"spring's relaxation eps over the closing stroke: {E.stop_increase(*args):.1f} % "
        f"for a spring that does not relax, {E.stop_increase(*args, eps, tc):.1f} % with "
        f"this model's eps = {eps:.3f} (k_s of paper B, the drawing's spring travel); "
        f"{target:g} % needs eps = {need:.2f}, a spring travel {np.sqrt(ratio):.1f} times "
        "the drawing's. Counted from the contact the thruster's later contact lowers it "
        "further."
    )


def _piston_text():
    """The TKTG-300M's piston law in the multibody model, with its basis."""
    f = _mbs()["fig15_piston"]
    sigma = MB.case("fig15")["sigma_T"]
    return (
        "The thruster as the multibody model's piston law (brakelab.numeric.drum_brake_mbs, "
        "release=piston: the TGM-50's piston descends at constant speed over its "
        f"{MB.case('fig15')['t_piston']:g} s and "
        "the levers follow it until the shoes touch, at the share sigma_T of its stroke): "
        f"with sigma_T = {sigma:g} the stop comes {f['increase_release']:.1f} % later than the "
        f"magnet brake's, counted from the release ({f['increase_contact']:+.1f} % from the "
        "first contact, where the piston brake is always the faster). That reading is "
        "fitted, not predicted: sigma_T was identified from this claim's "
        f"{paper_value('B.fig15.braking_time_increase'):g} % (identify_sigma_T), because "
        "the share of the stroke that closes the gap needs the "
        "thruster's stroke and the TKTG-300M's linkage ratio, which neither paper B nor a "
        "public drawing or specification in data/ gives. The same law's lower shoe K_d "
        f"({f['Kd'][1]:.3f} against the magnet brake's {f['Kd'][0]:.3f}) is its prediction "
        "for Fig. 15's lower dynamics."
    )


def _eps_needed(a, b):
    """The spring relaxation at which identity E2 gives the paper's Fig. 15 increase."""
    p = a.params
    args = (p["J"], p["omega"], p["T_set"], p["T_R"], DR.rise(a.params), DR.rise(b.params))
    tc = (a.metrics["t_contact"], b.metrics["t_contact"])
    need = E.eps_for_increase(*args, paper_value("B.fig15.braking_time_increase"), t_c=tc)
    return float("nan") if need is None else need


def _step_share(t, t2):
    """The share of a STEP from 0 at t = 0 to 1 at ``t2`` reached at ``t`` (Eq. (18),
    with the corrected middle branch)."""
    z = min(max(t / t2, 0.0), 1.0)
    return z * z * (3 - 2 * z)


@claim("B.fig15", "B.fig15.braking_time_increase", "B.fig15.lower_dynamics")
def fig15(ctx):
    a = _drum("fig15", actuator="magnet")
    b = _drum("fig15", actuator="thruster")
    ta, tb = a.metrics["braking_time"], b.metrics["braking_time"]
    inc = 100 * (tb / ta - 1)
    figs = ctx.figure("B_fig15", P.fig15(a, b, paper_value("B.fig15.braking_time_increase")))
    fa, fb = a.F_f[0].max(), b.F_f[0].max()
    inc_release = 100 * (b.metrics["t_stop"] / a.metrics["t_stop"] - 1)
    inc_piston = 100 * (_closed_tb(a.params, a.params["T_set"]) / ta - 1)
    need_eps = _eps_needed(a, b)
    return {
        "B.fig15": Result(
            f"t_B {ta:.3f} s vs {tb:.3f} s",
            "pass" if tb > ta else "fail",
            "criterion: the thruster brake stops later. Derived: by the braking-impulse "
            "identity E2 a slower force rise delays the stop of any STEP-released brake. "
            + _audit(a, b) + ".",
            "derived",
            figs,
        ),
        "B.fig15.braking_time_increase": Result(
            inc,
            None,
            f"Increase of t_B from the first contact, thruster (force released by a STEP over "
            f"0.37 s) against magnet; by identity E2 the paper's "
            f"{paper_value('B.fig15.braking_time_increase'):g} % needs a spring relaxation "
            f"over the closing stroke eps = {need_eps:.2f}, against the drawing's "
            f"{a.static['eps']:.3f}: the spring travel is not given.",
            "predicted",
            diagnosis="underdetermined",
            readings=[
                dict(name="from first contact, STEP release", value=inc, primary=True),
                dict(name="from release, STEP release", value=inc_release),
                dict(name="from first contact, piston at constant speed", value=inc_piston),
                dict(name="from release, multibody piston law (sigma_T fitted to this claim)",
                     value=_mbs()["fig15_piston"]["increase_release"]),
                dict(name="from first contact, multibody piston law (same sigma_T)",
                     value=_mbs()["fig15_piston"]["increase_contact"]),
            ],
            criterion=TB_CRITERION + "; the thruster as paper B models its balancing forces "
            "(a STEP function, Eq. (14), over the piston descent)",
            detail="100 (t_B,TKTG / t_B,TKT - 1), t_B from first contact to stop (as for every "
            "case); with J_u and lifting the drum stops "
            f"({b.metrics['t_stop']:.3f} s after the release) before the thruster's force is "
            "fully developed. A piston descending at a constant, oil-flow-limited speed would "
            "only delay the contact (the torque then builds within the contact compliance): "
            "from the contact on it brakes like the magnet brake without its force rise, "
            f"Eq. (3) {_closed_tb(a.params, a.params['T_set']):.4f} s; from the release it "
            "depends on the share of the stroke that closes the gap, which paper B does not "
            "give. " + _fig15_release(a, b) + " " + _piston_text(),
        ),
        "B.fig15.lower_dynamics": Result(
            f"peak shoe friction {fb:.0f} N vs {fa:.0f} N",
            "pass" if fb < fa else "fail",
            "criterion: peak friction force on a shoe lower with the thruster. By "
            "construction: the thruster's force is a STEP over 0.37 s and the drum stops "
            f"{b.metrics['t_stop']:.3f} s after the release, when it has reached "
            f"{_step_share(b.metrics['t_stop'], 0.37):.2f} of its full value, so its "
            "peak is lower whatever the dynamics (structural).",
            "structural",
        ),
    }
