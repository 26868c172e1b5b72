"""The multibody TKT-300's declared identification: ``m_L``, ``h_M`` and ``m_a`` from
the declared claims (Fig. 8's two overshoots, the first contacts Tables 3 and 4 imply),
with the identifiability of that fit (:mod:`brakelab.numeric.drum_brake_mbs`).
"""

from __future__ import annotations

import itertools

import numpy as np
from scipy.optimize import least_squares

from brakelab.numeric import drum_brake as D2
from brakelab.numeric import engagement as E
from brakelab.numeric.drum_brake_mbs import (
    case,
    simulate,
    spring_relaxation,
)
from brakelab.targets import paper_value

# --- declared identification ---------------------------------------------------------
#: the values no source gives, identified together: name -> (lower, upper bound, why)
IDENTIFIED = {
    "m_L": (
        2.0,
        6.85,
        "one lever [kg]: at least a 0.6 m steel flat of 40 x 10 mm (1.9 kg); at most half "
        "of Table 1's 92 kg less magnet 40, drum 30.3 and two shoes 2 x 4 (13.7 kg for "
        "two levers, rod, spring and base)",
    ),
    "h_M": (
        0.24,
        0.60,
        "magnet's centre of mass above the pivot [m]: between the shoe pin (h_s) and just "
        "above the spring rod (H = 0.55 m), paper B Fig. 3",
    ),
    "m_a": (
        0.1,
        10.0,
        "armature inertia reduced to the rod line [kg]: at most a quarter of the 40 kg "
        "MO-300B turning at the rod's radius",
    ),
}

#: the declared claims: (name, case, what is scored)
CLAIMS = (
    ("Fig. 8 K_d - 1, magnet lever", "table4", "overshoot of lever 1"),
    ("Fig. 8 K_d - 1, other lever", "table4", "overshoot of lever 2"),
    ("Table 3 first contact by E2", "table3", "first lining contact [s]"),
    ("Table 4 first contact by E2", "table4", "first lining contact [s]"),
)


def identification_targets() -> dict:
    """The values of the declared claims (:data:`CLAIMS`), from the paper's values.

    The first-contact instants are what Tables 3 and 4's 3-D braking times and torques
    require by the braking-impulse identity (E2, :mod:`brakelab.numeric.engagement`,
    the load torque acting from the release), with this model's spring relaxation; each
    with the band of its last printed digit. Returns ``{claim: (target, lo, hi)}``.
    """
    out = {
        CLAIMS[0][0]: (paper_value("B.fig8.Kd_magnet_lever") - 1,) * 3,
        CLAIMS[1][0]: (paper_value("B.fig8.Kd_other_lever") - 1,) * 3,
    }
    for claim, tab, half in ((CLAIMS[2][0], "table3", 0.5e-3), (CLAIMS[3][0], "table4", 5e-3)):
        p = case(tab)
        t_B = paper_value(f"B.{tab}.t_B.model3d")
        T_s = paper_value(f"B.{tab}.T_B.model3d")
        eps = spring_relaxation(p)
        c = [
            E.contact_for_braking_time(
                p["J"], p["omega"], T_s, p["T_R"], D2.rise(p), t_B + d, "release", eps=eps
            )
            for d in (0.0, half, -half)
        ]
        out[claim] = tuple(c)
    return out


def claim_values(**values) -> dict:
    """The model's values of the declared claims with the given identified values."""
    r4 = simulate(case("table4", **values), t_end=0.35)
    r3 = simulate(case("table3", **values), t_end=0.08)
    return {
        CLAIMS[0][0]: r4.metrics["Kd"]["lever1"] - 1,
        CLAIMS[1][0]: r4.metrics["Kd"]["lever2"] - 1,
        CLAIMS[2][0]: r3.metrics["t_contact"],
        CLAIMS[3][0]: r4.metrics["t_contact"],
    }


def _residuals(values: dict, targets: dict) -> np.ndarray:
    got = claim_values(**values)
    return np.array([got[c] / targets[c][0] - 1.0 for c, _, _ in CLAIMS])


def identify(x0=None, max_nfev: int = 40, fixed: dict | None = None) -> dict:
    """Identify m_L, h_M and m_a together from the declared claims, within the bounds.

    Least squares (scipy ``least_squares``, trust region within :data:`IDENTIFIED`'s
    bounds) of the relative errors of the claims' values (:data:`CLAIMS`:
    Fig. 8's two overshoots K_d - 1, the first contacts Tables 3 and 4 imply).
    Identifiability: the singular values of the Jacobian of those errors with respect
    to the logarithms of the parameters, at the optimum; a singular value near zero is
    a parameter combination the claims do not fix.

    Returns ``values``, ``residuals`` (per claim), ``claim_values``, ``targets``,
    ``singular_values``, ``directions`` (rows: parameter combinations, in the order of
    :data:`IDENTIFIED`), ``jacobian`` (claims x parameters, d error / d ln value),
    ``at_bound``, ``nfev``. ``fixed``: other parameters held at given values (e.g. the
    contact stiffness of the other reading, ``{"k": 1.1e8}``).
    """
    names = list(IDENTIFIED)
    lo = np.array([IDENTIFIED[k][0] for k in names])
    hi = np.array([IDENTIFIED[k][1] for k in names])
    tg = identification_targets()

    fixed = dict(fixed or {})

    def fun(z):
        return _residuals({**fixed, **dict(zip(names, np.exp(z).tolist(), strict=True))}, tg)

    scan = []
    if x0 is None:  # start from the best of the box's corners and centre (a local method)
        starts = [np.array(c) for c in itertools.product(*zip(lo, hi, strict=True))]
        starts.append(np.sqrt(lo * hi))
        for x in starts:
            r = fun(np.log(x))
            scan.append((x.tolist(), float(0.5 * r @ r)))
        x0 = min(scan, key=lambda a: a[1])[0]
    z0 = np.log(np.clip(np.array(x0, float), lo, hi))

    sol = least_squares(
        fun,
        z0,
        bounds=(np.log(lo), np.log(hi)),
        diff_step=0.03,
        max_nfev=max_nfev,
        x_scale=1.0,
        xtol=1e-4,
        ftol=1e-6,
    )
    values = dict(zip(names, np.exp(sol.x).tolist(), strict=True))
    return dict(
        values=values,
        residuals=dict(zip([c for c, _, _ in CLAIMS], sol.fun.tolist(), strict=True)),
        claim_values=claim_values(**fixed, **values),
        fixed=fixed,
        targets=tg,
        **identifiability(sol.jac),
        at_bound=[
            k
            for k, v in values.items()
            if min(abs(v / IDENTIFIED[k][0] - 1), abs(v / IDENTIFIED[k][1] - 1)) < 1e-3
        ],
        nfev=int(sol.nfev),
        cost=float(sol.cost),
        scan=scan,
    )


def identifiability(jac) -> dict:
    """Singular values and parameter directions of a Jacobian (claims x ln-parameters)."""
    Jm = np.asarray(jac, float)
    U, s, Vt = np.linalg.svd(Jm, full_matrices=False)
    return dict(singular_values=s.tolist(), directions=Vt.tolist(), jacobian=Jm.tolist())


#: the step in ln(value) of the identifiability's central differences (about 3 %)
JACOBIAN_STEP = 0.03


def identification_jacobian(values: dict, rel_step: float = JACOBIAN_STEP) -> np.ndarray:
    """d (claim error) / d ln(value) at ``values`` by central differences (claims x params)."""
    names = list(IDENTIFIED)
    tg = identification_targets()
    cols = []
    for k in names:
        up = _residuals({**values, k: values[k] * np.exp(rel_step)}, tg)
        dn = _residuals({**values, k: values[k] * np.exp(-rel_step)}, tg)
        cols.append((up - dn) / (2 * rel_step))
    return np.array(cols).T
