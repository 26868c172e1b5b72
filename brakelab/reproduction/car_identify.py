"""Identify the parameters paper A does not give from the results it reports.

Paper A gives no numeric parameter except ``v0 = 36 km/h`` and the accumulator
pre-pressure. The values no public source gives are fitted here with
:func:`scipy.optimize.least_squares` to a *declared* subset of the paper's reported
numbers (read from ``data/targets.toml``); every other reported number is then a
prediction. The result is stored in ``data/gaz3110.toml``;
``tests/test_car_identify.py`` re-runs this fit and checks the stored values.

Which parameter groups can the reported numbers determine at all?
(:func:`identifiability` computes the log-log sensitivities and their singular values.)

- Standard brake: period ``T``, force amplitude ``A_F`` and speed amplitude ``A_v``.
  Linear theory (Eqs. 1, 2, 4): ``w^2 = C_T (1/m2 + 2/m1)``, ``A_F ~ (F_T + F_CT)
  m1/(m1 + 2 m2)``, ``A_v = w A_F / C_T``. So ``T`` and ``A_v/A_F`` fix ``C_T`` and
  the combination ``1/m2 + 2/m1`` (with ``m1`` from the vehicle data, ``m2``), and
  ``A_F`` fixes ``F_T``. ``m1`` itself is almost invisible (``2/m1`` is a few
  per cent of ``1/m2``).
- Differential brake: braking time ``t_s`` and distance ``s``. Far from the
  transient the car obeys ``M v' = -F_0 - c v`` (``F_0`` from the accumulator
  pressure and the resistances, ``c`` the pump-throttle damping ``~ eta q^2 u^2 /
  (C_DR + C_U)``, ``u = i R_T/(R_r R_K)``). ``t_s`` and ``s`` fix ``F_0`` and ``c``;
  with ``P_0``, ``q``, ``eta`` and the radii from the data, they fix ``i`` and
  ``C_DR`` (only the products ``eta q i R_T/(R_r R_K)`` and ``P_0`` times it are
  seen: ``q``, ``eta``, ``R_T``, ``R_r``, ``R_K``, ``i`` are not separable).
- The decay time of the differential brake's oscillation is then computed, not used in
  the fit: it follows from ``c / m2`` and is insensitive to the fluid volume ``V`` (the
  pressure settles in ``beta V/(C_DR + C_U)``, well below a millisecond). The report
  counts it as ``fitted`` all the same: its 5 % band was chosen with the paper's value in
  view (a criterion fitted to it); the decay rate beside it depends on no band.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from scipy.optimize import least_squares

from brakelab.cache import results
from brakelab.codegen import numeric_function
from brakelab.numeric import car as C
from brakelab.symbolic import car as S
from brakelab.targets import paper_value

#: the claims used for fitting, and what each fit adjusts
FIT_STANDARD = ("A.text.std_period", "A.text.std_force_amplitude", "A.text.std_speed_amplitude")
FREE_STANDARD = ("C_T", "m2", "F_T")
FIT_DIFFERENTIAL = ("A.text.braking_time", "A.text.braking_distance")
FREE_DIFFERENTIAL = ("i", "C_DR")
#: reported numbers not used for fitting (the decay time: its band was chosen with the
#: paper's value in view, so the report's basis for it is ``fitted``)
PREDICTED = ("A.text.diff_decay_time",)

_METRIC = {
    "A.text.std_period": "period",
    "A.text.std_force_amplitude": "force_amplitude",
    "A.text.std_speed_amplitude": "speed_amplitude",
    "A.text.braking_time": "braking_time",
    "A.text.braking_distance": "braking_distance",
    "A.text.diff_decay_time": "decay_time",
}


#: the solver path of the report's car runs (:func:`brakelab.numeric.car.simulate`): scipy's.
#: Each is one run of 0.05-0.3 s on it (the stiff compressible reading always takes it),
#: and the report makes a few dozen, so compiling the car's kernel for them (~15 s on an
#: empty cache) would not be repaid; the two paths give the same metrics
#: (``tests/test_car_compiled.py``). The compiled path serves the sliders and the CLI.
METHOD = "scipy"


def _standard_metrics(p):
    # the first cycles suffice for period and amplitudes
    r = C.simulate(p, t_end=1.0, rtol=1e-9, decay=False, samples=10, method=METHOD)
    return r.metrics


def _differential_metrics(p):
    r = C.simulate(p, rtol=1e-8, extrema=False, decay=True, samples=10, method=METHOD)
    return r.metrics


def _fit(base, free, claims, metrics_of, x0):
    target = np.array([float(paper_value(c)) for c in claims])

    def resid(logx):
        p = dict(base)
        p.update({k: math.exp(v) for k, v in zip(free, logx, strict=True)})
        if "m3" in p and "m2" in free:
            p["m3"] = p["m2"]
        m = metrics_of(p)
        got = np.array([m[_METRIC[c]] if m[_METRIC[c]] is not None else np.nan for c in claims])
        r = got / target - 1.0
        return np.where(np.isfinite(r), r, 10.0)

    sol = least_squares(resid, np.log(x0), xtol=1e-12, ftol=1e-12, diff_step=1e-5)
    return {k: float(math.exp(v)) for k, v in zip(free, sol.x, strict=True)}, sol


def identify(base=None) -> dict:
    """Fit :data:`FREE_STANDARD` then :data:`FREE_DIFFERENTIAL`; return values (SI) and fits.

    Starting values come from linear theory (standard) and from the viscous-plus-
    constant-force law (differential); ``base`` defaults to the stored parameter set.
    """
    p = dict(base or C.parameters())
    # standard brake, starting from linear vibration theory
    T, AF, Av = (float(paper_value(c)) for c in FIT_STANDARD)
    w = 2 * math.pi / T
    CT0 = w * AF / Av
    m20 = 1.0 / (w**2 / CT0 - 2.0 / p["m1"])
    FT0 = AF * (p["m1"] + 2 * m20) / p["m1"] - p["F_CT"]
    std = {k: p[k] for k in C.STANDARD_KEYS}
    x_std, sol_std = _fit(std, FREE_STANDARD, FIT_STANDARD, _standard_metrics, [CT0, m20, FT0])
    p.update(x_std)
    p["m3"] = p["m2"]
    diff = {k: p[k] for k in C.DIFFERENTIAL_KEYS}
    x_diff, sol_diff = _fit(
        diff, FREE_DIFFERENTIAL, FIT_DIFFERENTIAL, _differential_metrics, [p["i"], p["C_DR"]]
    )
    p.update(x_diff)
    # Eq. (3) solved for the roller inertia: the stored J_r reproduces the identified m2
    (J_r,) = sp.solve(S.reduced_pump_mass().result.subs(S.m2, sp.Symbol("m")), S.J_r)
    J_r_of = numeric_function(
        J_r.subs(sp.Symbol("m"), S.m2),
        [S.m2, S.i, S.n_p, S.R_r],
        "J_r_eq3",
        "Roller inertia from Eq. (3).",
        "J_r [kg*m**2]",
    )
    x_diff["J_r"] = float(J_r_of(p["m2"], p["i"], p["n_p"], p["R_r"]))
    p["J_r"] = x_diff["J_r"]
    return {
        "values": {**x_std, "m3": x_std["m2"], **x_diff},
        "residuals": {"standard": sol_std.fun.tolist(), "differential": sol_diff.fun.tolist()},
        "parameters": p,
    }


#: the parameters whose log-log sensitivities :func:`identifiability` reports, per block
SENSITIVITY_PARAMS = {
    "standard": ("m1", "m2", "C_T", "F_T", "F_CT"),
    "differential": ("m1", "m2", "C_T", "i", "C_DR", "P_0", "V", "F_CT", "k_B"),
}


def _block(name: str) -> tuple:
    """(claims, metrics function, parameter keys) of the sensitivity block ``name``."""
    if name == "standard":
        return FIT_STANDARD, _standard_metrics, C.STANDARD_KEYS
    if name == "differential":
        return FIT_DIFFERENTIAL + PREDICTED, _differential_metrics, C.DIFFERENTIAL_KEYS
    raise ValueError(f"a sensitivity block is one of {', '.join(SENSITIVITY_PARAMS)}: {name!r}")


@results  # heavy: two runs per parameter (the differential brake's 18: Radau, it is stiff)
def sensitivities(block: str, p=None, rel_step: float = 1e-3) -> dict:
    """One block of :func:`identifiability` (``"standard"`` or ``"differential"``), kept
    on disk: ``{"claims", "params", "S", "singular_values"}``. The differential block is
    one of the report's heavy results (:data:`brakelab.report.prewarm.HEAVY`)."""
    claims, fn, keys = _block(block)
    params = SENSITIVITY_PARAMS[block]
    p = dict(p or C.parameters())
    base = {k: p[k] for k in keys}
    Smat = np.zeros((len(claims), len(params)))
    for j, k in enumerate(params):
        vals = []
        for sgn in (+1, -1):
            q = dict(base)
            q[k] = base[k] * math.exp(sgn * rel_step)
            if k == "m2":
                q["m3"] = q["m2"]
            m = fn(q)
            vals.append([m[_METRIC[c]] for c in claims])
        hi, lo = np.array(vals[0], float), np.array(vals[1], float)
        Smat[:, j] = (np.log(hi) - np.log(lo)) / (2 * rel_step)
    return {
        "claims": claims,
        "params": params,
        "S": Smat,
        "singular_values": np.linalg.svd(Smat, compute_uv=False),
    }


def identifiability(p=None, rel_step=1e-3) -> dict:
    """Log-log sensitivities of the reported numbers to the candidate parameters.

    Returns ``{block: {"claims", "params", "S", "singular_values"}}`` for the blocks
    ``"standard"`` and ``"differential"``, with ``S[k, j] = d ln(claim_k)/d ln(param_j)``
    (central differences of the simulations, relative step ``rel_step``) and the
    singular values of ``S`` (:func:`sensitivities`).
    """
    return {name: sensitivities(name, p, rel_step) for name in SENSITIVITY_PARAMS}


if __name__ == "__main__":  # pragma: no cover
    res = identify()
    for k, x in res["values"].items():
        print(f"{k} = {x:.6g}")
    print(res["residuals"])
