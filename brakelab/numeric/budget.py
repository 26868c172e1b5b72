"""Run-time budgets of the simulations: every run ends, with a clear line when it cannot.

A budget is fixed by the inputs before the run and counted during it, never by the
wall clock (the same inputs give the same answer on any machine):

- the simulated span: ``t_end`` given by the user must lie in
  [:data:`T_END_MIN`, the model's cap]; without ``t_end`` the span the model predicts
  (for a brake 4 x the stop time of Eq. (3) of paper B plus the rise time) must not
  exceed the cap, else "the drum does not stop within ..." before any integration;
- the right-hand-side evaluations (:class:`RhsBudget`): a run that needs more than
  the model's limit (a contact or link too stiff for the span) stops with "the ...
  is too stiff for ..." instead of running on;
- the output points (:data:`MAX_OUTPUT_ROWS`) a CSV file may hold.

The caps are stated with their reason where they are defined. With them, every
simulation of the CLI answers within about 20 s on one core of a 2024 laptop (the
regression tests of ``tests/test_errors.py`` run the cases of issue 13 that hung).
"""

from __future__ import annotations

import math

from brakelab.errors import BudgetError, NoStopError
from brakelab.params import ParamSpec

#: the shortest simulated span [s] (a STEP rise takes >= 5 ms; 1e-300 s never returned)
T_END_MIN = 1e-3
#: the longest simulated span [s] of a hoist brake: paper B's brakes stop within
#: ~2 s; 60 s is 30 times that
BRAKE_T_MAX = 60.0
#: the longest simulated span [s] of paper A's car: it stops from 70 m/s (the v0 cap)
#: at 0.3 g in 24 s; the default horizon is 120 s
CAR_T_MAX = 600.0
#: right-hand-side evaluations allowed per run; the default runs need ~5e3 (drum,
#: disc), ~8.5e3 (car, standard, RK45) and ~1.4e4 (car, differential, Radau); at
#: ~15-20 us per evaluation (~50 us with Radau's Jacobian work for the differential car)
#: each limit costs <= ~10 s
MAX_RHS = {
    "drum-brake": 250_000,
    "disc-brake": 250_000,
    "car": 500_000,
    "car-differential": 150_000,
    # the multibody TKT-300 (drum_brake_mbs): its default runs need ~2e4 (Table 4
    # with Radau); ~40 us per evaluation, so the limit costs <= ~10 s
    "drum-brake-mbs": 250_000,
    # its compiled path: explicit steps bounded by the stiff contact, ~1e5
    # evaluations for Table 4's 1.7 s, ~1-3 us each: the same ~10 s
    "drum-brake-mbs-compiled": 3_000_000,
}
#: RK45 right-hand-side evaluations per elastic period of the car at rtol 1e-8
#: (measured: 8.5e3 evaluations for 30 periods of the default run), for the estimate
CAR_RHS_PER_PERIOD = 300
#: the estimate of :func:`car_stiffness` is rough (within ~2x): it refuses up front only
#: a run that needs this many times the budget; the counter decides the rest
PRECHECK_FACTOR = 3.0
#: the span [s] the estimate of :func:`car_stiffness` assumes for the differential brake
#: (no closed-form stop time): it stops the car within ~12 s at the stored parameters
CAR_DIFFERENTIAL_SPAN = 20.0
#: rows written to a CSV file at most (evenly thinned, first and last kept)
MAX_OUTPUT_ROWS = 200_000


def check_t_end(t_end: float | None, t_max: float) -> float | None:
    """``t_end`` [s] if inside [T_END_MIN, t_max]; ParameterError otherwise."""
    if t_end is None:
        return None
    spec = ParamSpec("--t-end", "s", T_END_MIN, t_max)
    return spec.check(t_end)


def brake_span(
    rotor: str,
    J: float,
    omega: float,
    T_set: float,
    T_R: float,
    rise: float,
    t_end: float | None,
    span: float,
) -> float:
    """The span to integrate [s]: ``t_end`` (checked), or ``span`` (the model's own
    prediction) if it fits the cap; a span beyond the cap is refused up front.

    ``J`` [kg*m**2], ``omega`` [rad/s], ``T_set``, ``T_R`` [N*m], ``rise`` [s]: for the
    message (Eq. (3) of paper B: ``t_B = J omega / (T_B + T_R)``).
    """
    if t_end is not None:
        return check_t_end(t_end, BRAKE_T_MAX)
    if math.isfinite(span) and span <= BRAKE_T_MAX:
        return span
    net = T_set + T_R
    t_b = J * omega / net if net > 0 else math.inf
    raise NoStopError(
        f"the {rotor} does not stop within {BRAKE_T_MAX:g} s: Eq. (3) predicts "
        f"t_B = J omega/(T_set + T_R) = {J:g}*{omega:g}/({T_set:g} + {T_R:g}) = {t_b:.4g} s "
        f"(the run would need {span:.4g} s); raise T_set or lower J, omega or |T_R|, "
        f"or give --t-end <= {BRAKE_T_MAX:g} s to see the start"
    )


class RhsBudget:
    """Counts right-hand-side evaluations of one run; past ``limit`` raises BudgetError.

    ``what`` names the model, ``hint`` says what is probably too stiff (with values).
    """

    def __init__(self, limit: int, what: str, hint: str, span: float):
        self.limit, self.what, self.hint, self.span = int(limit), what, hint, span
        self.n = 0

    def wrap(self, f):
        """``f(t, y)`` counted."""

        def counted(t, y):
            self.n += 1
            if self.n > self.limit:
                self.spent(t)
            return f(t, y)

        return counted

    def steps(self, evaluations_per_step: int = 6) -> int:
        """The step limit of an integrator that counts steps, not evaluations (the
        compiled Dormand-Prince pair makes 6 evaluations per step)."""
        return max(1, self.limit // evaluations_per_step)

    def spent(self, t: float):
        """Raise the :class:`BudgetError` of a run that used its budget at ``t`` [s]."""
        raise BudgetError(
            f"{self.what}: the solver's budget of {self.limit} evaluations is spent "
            f"at t = {t:.4g} s of {self.span:.4g} s: {self.hint}"
        )


def car_stiffness(p, span: float, system: str = "car") -> None:
    """Refuse a car whose elastic period is too short for ``span`` [s] within the budget.

    The in-phase period ``2 pi / sqrt(C_T (1/m2 + 2/m1))`` (paper A, Eqs. 1, 2) sets
    RK45's step; the run needs about :data:`CAR_RHS_PER_PERIOD` evaluations per period;
    refused when that is :data:`PRECHECK_FACTOR` times the budget.
    """
    w = math.sqrt(p["C_T"] * (1 / p["m2"] + 2 / p["m1"]))
    period = 2 * math.pi / w
    need = CAR_RHS_PER_PERIOD * span / period
    limit = MAX_RHS[system]
    if need > PRECHECK_FACTOR * limit:
        raise BudgetError(
            f"the link is too stiff for the masses: C_T = {p['C_T']:g} N/m with "
            f"m2 = {p['m2']:g} kg, m1 = {p['m1']:g} kg gives an elastic period of "
            f"{period:.3g} s; {span:.4g} s of braking would need ~{need:.2g} solver "
            f"evaluations (budget {limit}): lower C_T or raise m2, m3"
        )
