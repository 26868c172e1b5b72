"""Exercises a student checks alone: ``check(ID, answer, unit=...)`` says right or not,
and why not — without ever showing the solution.

The expected answer is computed by brakelab's own functions when ``check`` is called
(never typed in here, never printed). An answer is a number in the exercise's unit, a
number with ``unit=``, or a string with its unit (``"0.25 kN*m"``); ``None`` prints the
question and how to answer::

    >>> from brakelab.exercises import check
    >>> check("B.closed.friction-radius", None)     # doctest: +ELLIPSIS
    B.closed.friction-radius: ...
    >>> check("B.closed.friction-radius", 0.1)      # doctest: +ELLIPSIS
    not right (hint: ... the expected value is larger)

A wrong answer gets a hint: larger or smaller, a unit slip when the number is right in
another unit (:data:`SLIPS`: min/s, kgf/N, kgf·m/N·m, km/h/m/s, kN/N, mm/m), a typical
factor (1000, 60, 9.81, 3.6, the sign), the exercise's own likely mistake, or, for an
answer of the wrong kind, what it is and what is asked ("281.9 N is a force, but the
question asks for a torque"). Messages are plain words, never the unit library's.

Adding an exercise is one :func:`exercise` entry (bottom of this module): an ID, the
chapter, the question, the unit, a function computing the expected value with brakelab,
and optionally a function naming the likely mistake for a wrong answer.
"""

from __future__ import annotations

import decimal
import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass

from brakelab.output import unit_text
from brakelab.params import parse_quantity_string
from brakelab.units import UnitError, check_kind, parse_unit, quantity

# the imports left inside functions are lazy on purpose: an answer imports the model it
# computes with (numeric/, numba behind it, scipy.optimize) only when it is asked for

#: every exercise, by ID
REGISTRY: dict[str, Exercise] = {}


@dataclass
class Exercise:
    """One exercise (see the module docstring)."""

    id: str
    chapter: str
    question: str
    unit: str
    expected: Callable[[], object]
    rel_tol: float = 0.01
    #: ``mistake(answer_in_unit, expected) -> str | None``: the likely slip, as a hint
    mistake: Callable[[float, float], str | None] | None = None
    choices: tuple = ()

    def how(self) -> str:
        if self.choices:
            return f"answer with one of {', '.join(map(repr, self.choices))}"
        u = "" if self.unit in ("", "1") else f" in {self.unit} (or a string with its unit)"
        return f"answer with a number{u}, e.g. check({self.id!r}, 1.23)"


class Verdict:
    """What :func:`check` returns: true if right; shows as its one-line message."""

    def __init__(self, ok: bool, message: str):
        self.ok, self.message = ok, message

    def __bool__(self):
        return self.ok

    def __repr__(self):
        return self.message

    __str__ = __repr__

    def _repr_pretty_(self, p, cycle):  # IPython
        p.text(self.message)


def exercise(id: str, chapter: str, question: str, unit: str, expected, **kw) -> Exercise:
    """Register an exercise (a later entry with the same ID replaces it)."""
    ex = Exercise(id, chapter, question, unit, expected, **kw)
    REGISTRY[id] = ex
    return ex


def for_chapter(chapter: str) -> list[Exercise]:
    """The exercises of a chapter (the notebook's stem, e.g. ``B_closed_form``)."""
    _builtin()
    return [e for e in REGISTRY.values() if e.chapter == chapter]


# --- reading an answer, and the unit slips a hint names ----------------------------------------
#: what a quantity of each dimension is called in a message (pint dimensionality -> words)
_KINDS = {
    "[mass] * [length] / [time] ** 2": "a force",
    "[mass] * [length] ** 2 / [time] ** 2": "a torque",
    "[time]": "a time",
    "[length]": "a length",
    "[length] / [time]": "a speed",
    "1 / [time]": "an angular speed (or a frequency)",
    "[mass]": "a mass",
    "[mass] * [length] ** 2": "a moment of inertia",
    "[mass] / [length] / [time] ** 2": "a pressure",
    "dimensionless": "a pure number",
}

#: units a student may write for one another: (unit, mixed up with, how they relate)
SLIPS = (
    ("s", "min", "1 min = 60 s"),
    ("s", "h", "1 h = 3600 s"),
    ("s", "ms", "1 s = 1000 ms"),
    ("N", "kgf", "1 kgf = 9.807 N"),
    ("N", "kN", "1 kN = 1000 N"),
    ("N*m", "kgf*m", "1 kgf·m = 9.807 N·m"),
    ("N*m", "kN*m", "1 kN·m = 1000 N·m"),
    ("m/s", "km/h", "1 m/s = 3.6 km/h"),
    ("m", "mm", "1 m = 1000 mm"),
)

#: a bare number off by one of these factors: the slip it suggests
_FACTORS = (
    (1e3, "a factor 1000: check the unit prefix (mm/m, kN/N)"),
    (60.0, "a factor 60: minutes or seconds? (1 min = 60 s)"),
    (3600.0, "a factor 3600: hours or seconds?"),
    (9.80665, "a factor 9.81: kgf or N? (1 kgf = 9.807 N, 1 kgf·m = 9.807 N·m)"),
    (3.6, "a factor 3.6: km/h or m/s?"),
)


class AnswerError(ValueError):
    """An answer that cannot be read as asked; the message is meant for the student."""


def is_pure(unit: str) -> bool:
    """True for an exercise whose answer is a pure number (``""`` or ``"1"``)."""
    return unit in ("", "1", "dimensionless")


def _unit_words(unit: str) -> str:

    return unit_text(unit) or "a pure number"


def _right_as(unit: str) -> str:
    """``"the number would be right in N·m"``, or, for a pure number, ``"... right
    without a unit (the answer is a pure number)"``: a hint's words for the unit asked."""
    if is_pure(unit):
        return "the number would be right without a unit (the answer is a pure number)"
    return f"the number would be right in {_unit_words(unit)}"


def _kind(unit: str) -> str:

    dim = str(parse_unit(unit).dimensionality)
    return _KINDS.get(dim, f"a quantity in {_unit_words(unit)}")


def _clean_unit(unit: str) -> str:
    """Accept the way messages print units: ``N·m`` -> ``N*m``, ``kg·m²`` -> ``kg*m**2``."""
    u = unit.strip().replace("·", "*").replace("⋅", "*").replace("×", "*")
    return u.replace("²", "**2").replace("³", "**3").replace("^", "**")


def _real(x) -> float:
    """``x`` as a float if it is one real number of any type numpy or the standard library
    has (int, float, ``Fraction``, ``Decimal``, a numpy scalar or 0-d array); AnswerError
    in plain words otherwise (a bool, a complex number, an array of several, text)."""

    if hasattr(x, "ndim") and hasattr(x, "item") and getattr(x, "ndim", None) == 0:
        x = x.item()  # a numpy scalar or 0-d array
    elif hasattr(x, "shape") and hasattr(x, "size"):
        raise AnswerError(f"an array of shape {tuple(x.shape)} is not one number")
    if isinstance(x, bool):
        raise AnswerError(f"{x} is a truth value, not a number")
    if not isinstance(x, numbers.Real | decimal.Decimal):
        kind = (
            "a complex number"
            if isinstance(x, numbers.Complex)
            else f"{type(x).__name__} {_short_repr(x)}"
        )
        raise AnswerError(f"{kind} is not a real number")
    try:
        v = float(x)
    except (OverflowError, ValueError, TypeError, decimal.InvalidOperation):
        raise AnswerError(f"{_short_repr(x)} is too large a number") from None
    if math.isinf(v) and str(x).strip().lower().lstrip("+-") not in ("inf", "infinity"):
        raise AnswerError(f"{_short_repr(x)} is too large a number")
    return v


def _short_repr(x, limit: int = 40) -> str:
    try:
        r = repr(x)
    except Exception:  # noqa: BLE001 - an object whose repr fails
        r = f"<{type(x).__name__}>"
    return r if len(r) <= limit else r[:limit] + "..."


def _read(answer, unit: str | None) -> tuple[float, str | None]:
    """``(number, unit written or None)`` of an answer; AnswerError if it is not one."""
    if unit is not None and not isinstance(unit, str):
        raise AnswerError(
            f"unit={_short_repr(unit)} is not a unit: give it as text, e.g. unit='kN*m'"
        )
    if isinstance(answer, str):
        value, given = parse_quantity_string(answer)
        if isinstance(value, str):
            raise AnswerError(
                f"{answer!r} is not a number (with an optional unit, e.g. '0.25 kN*m')"
            )
        return float(value), _clean_unit(given) if given else (unit and _clean_unit(unit))
    if hasattr(answer, "to") and hasattr(answer, "magnitude"):  # a pint quantity
        return _real(answer.magnitude), _clean_unit(f"{answer.units:~C}")
    return _real(answer), (_clean_unit(unit) if unit else None)


def _convert(value: float, given: str | None, target: str) -> float:
    """``value`` in ``given`` expressed in ``target``; AnswerError (plain words) if not."""

    tgt = "dimensionless" if target in ("", "1") else target
    if given is None:
        return value
    try:
        parse_unit(given)
    except Exception:  # noqa: BLE001 - any unit pint cannot read
        raise AnswerError(
            f"'{given}' is not a unit brakelab knows (write e.g. N*m, kN*m, "
            "kgf*m, s, min, mm, m/s, km/h)"
        ) from None

    try:
        check_kind(given, tgt)
    except UnitError as e:
        raise AnswerError(str(e)) from None
    try:
        return float(quantity(value, given).to(tgt).magnitude)
    except Exception:  # noqa: BLE001 - a dimension that does not fit the question
        asked = _kind(tgt)
        where = f" (in {_unit_words(tgt)})" if tgt != "dimensionless" else ""
        raise AnswerError(
            f"{_echo(value)} {_unit_words(given)} is {_kind(given)}, but "
            f"the question asks for {asked}{where}"
        ) from None


def _echo(value: float) -> str:
    """A student's number as they typed it (up to 6 digits), for a message."""
    return f"{value:.6g}"


def _to_unit(answer, unit: str | None, target: str) -> float:
    """An answer (number, string with unit, pint quantity) as a number in ``target``."""
    value, given = _read(answer, unit)
    return _convert(value, given, target)


def _same_unit(a: str, b: str) -> bool:
    """``kgf m``, ``kgf*m`` and ``m*kgf`` are one unit; an unreadable one is none."""

    try:
        return parse_unit(_clean_unit(a)) == parse_unit(_clean_unit(b))
    except Exception:  # noqa: BLE001 - an unknown unit matches nothing
        return False


def _close(a: float, b: float, rel: float) -> bool:
    return math.isclose(a, b, rel_tol=rel, abs_tol=1e-12)


def unit_slip(value: float, given: str | None, target: str, want: float, rel: float) -> str | None:
    """The hint for an answer whose number is right in another unit than the one written.

    ``value`` as typed, in ``given`` (``None``: a bare number in ``target``); ``want``
    in ``target``. E.g. ``"8.6 min"`` where 8.6 s is right: the number is right, the
    unit is not.
    """

    written = given or target
    for a, b, relation in SLIPS:
        for mine, other in ((a, b), (b, a)):
            if not _same_unit(written, mine):
                continue
            try:
                x = _convert(value, other, target)
            except AnswerError:
                continue
            if _close(x, want, rel):
                mine_u, other_u = unit_text(mine) or mine, unit_text(other) or other
                if given is None:
                    return (
                        f"{_echo(value)} would be right in {other_u}, but the question "
                        f"asks in {mine_u} ({relation})"
                    )
                return (
                    f"{_echo(value)} {mine_u}: the number would be right in {other_u}, "
                    f"not in {mine_u} ({relation})"
                )
    return None


def factor_slip(a: float, want: float, rel: float) -> str | None:
    """The hint for a number off by a typical factor (1000, 60, 3600, 9.81, 3.6, -1)."""
    if want == 0 or a == 0:
        return None
    r = a / want
    for f, what in _FACTORS:
        if _close(r, f, 2 * rel) or _close(r, 1 / f, 2 * rel):
            return what
    if _close(r, -1, 2 * rel):
        return "the sign"
    return None


def check(exercise_id: str, answer, unit: str | None = None) -> Verdict:
    """Is ``answer`` right for exercise ``exercise_id``? (see the module docstring)"""
    _builtin()
    if not isinstance(exercise_id, str):
        return Verdict(
            False,
            f"the exercise ID must be text such as "
            f"{next(iter(sorted(REGISTRY)), 'B.closed.lowering-1s')!r}; got "
            f"{type(exercise_id).__name__} {_short_repr(exercise_id)}",
        )
    if exercise_id not in REGISTRY:
        return Verdict(False, f"no exercise {exercise_id!r}; known: {', '.join(sorted(REGISTRY))}")
    ex = REGISTRY[exercise_id]
    if answer is None:
        return Verdict(False, f"{ex.id}: {ex.question}\n  -> {ex.how()}")
    if ex.choices:
        got = str(answer).strip().lower()
        if got not in ex.choices:
            return Verdict(False, f"not right: {answer!r} is not an answer here; {ex.how()}")
        ok = got == ex.expected()
        if ok:
            return Verdict(True, "right")
        hint = ex.mistake(got, None) if ex.mistake else None
        return Verdict(False, "not right" + (f" (hint: {hint})" if hint else ""))
    try:
        value, given = _read(answer, unit)
        a = _convert(value, given, ex.unit)
    except AnswerError as e:
        msg = f"not right: {e}"
        number_only = _number_of(answer)
        if number_only is not None and _close(number_only, float(ex.expected()), ex.rel_tol):
            # the number is right in the question's unit; only the unit written is wrong
            msg += f"; {_right_as(ex.unit)}"
        return Verdict(False, f"{msg}; {ex.how()}")
    want = float(ex.expected())
    if not math.isfinite(a):
        return Verdict(False, f"not right: {_echo(value)} is not a finite number; {ex.how()}")
    if _close(a, want, ex.rel_tol):
        return Verdict(True, f"right (within {100 * ex.rel_tol:g} %)")
    hints = []
    unit_hint = unit_slip(value, given, ex.unit, want, ex.rel_tol)
    if unit_hint:  # the number is right in another unit: that is the whole story
        hints.append(unit_hint)
    else:
        factor = factor_slip(a, want, ex.rel_tol)
        if factor:
            hints.append(factor)
        slip = ex.mistake(a, want) if ex.mistake else None
        if slip:
            hints.append(slip)
    hints.append(
        f"the expected value is {'larger' if want > a else 'smaller'} (in {_unit_words(ex.unit)})"
        if not is_pure(ex.unit)
        else f"the expected value is {'larger' if want > a else 'smaller'}"
    )
    return Verdict(False, "not right (hint: " + "; ".join(hints) + ")")


def _number_of(answer) -> float | None:
    """The bare number of an answer (without its unit), or None if there is none."""
    try:
        return _read(answer, None)[0]
    except AnswerError:
        return None


# --- the exercises ------------------------------------------------------------------------------
_DONE = False


def _near(a, b, tol=0.01):
    return b is not None and math.isclose(a, b, rel_tol=tol)


def _b_closed_lowering_1s():
    from scipy.optimize import brentq

    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set

    p = input_set("table3")
    f = lambda tr: cf.braking_time(p["J"], p["omega"], p["T_B"], tr, "lowering") - 1.0  # noqa: E731
    return brentq(f, 0.0, p["T_B"] * (1 - 1e-9))


def _b_closed_lowering_1s_mistake(a, want):
    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set

    p = input_set("table3")
    if a >= p["T_B"]:
        return (
            "with T_R >= T_B the brake cannot hold the load at all: lowering, the load "
            "drives the drum (T_B - T_R)"
        )
    if a < 0:
        return "check the sign of T_R: lowering, the load torque opposes the brake"
    # lifting instead of lowering: the time with T_B + T_R
    if math.isclose(
        cf.braking_time(p["J"], p["omega"], p["T_B"], abs(a), "lifting"), 1.0, rel_tol=0.02
    ):
        return "check the sign of T_R: that is lifting (T_B + T_R), the question is lowering"
    return None


def _ratio_pressure_wear(x):
    from brakelab.numeric import closed_form as cf

    return cf.friction_radius(1.0, x, "pressure") / cf.friction_radius(1.0, x, "wear")


def _b_closed_friction_radius():
    from scipy.optimize import brentq

    return brentq(lambda x: _ratio_pressure_wear(x) - 1.01, 0.01, 0.999)


def _b_closed_friction_radius_mistake(a, want):
    if not 0 < a < 1:
        return "R_i/R_o lies between 0 and 1 for an annular pad"
    r = _ratio_pressure_wear(a)
    return (
        f"at R_i/R_o = {a:g} the two radii differ by {100 * (r - 1):.2f} %, not 1 %; "
        "they approach each other as the pad gets narrow"
    )


def _b_closed_eq19_lowering_time():
    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.report.claims.paper_B_closed_form import reaction_torque_check

    p = input_set("table3")
    return cf.braking_time(
        p["J"], p["omega"], p["T_B"], reaction_torque_check()["lowering"], "lowering"
    )


def _b_closed_eq19_mistake(a, want):
    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set
    from brakelab.report.claims.paper_B_closed_form import reaction_torque_check

    p, c = input_set("table3"), reaction_torque_check()

    def t(tr):
        return cf.braking_time(p["J"], p["omega"], p["T_B"], tr, "lowering", stop_required=False)

    if _near(a, t(p["T_R"])):
        return "that is the time with the paper's T_R = 213.2 N*m; compute T_R from Eq. (19)"
    if _near(a, t(c["lifting"])):
        return "beta = eta_M while lowering (1/eta_M is for lifting)"
    if _near(a, t(c["lossless"])):
        return "Eq. (19) has the efficiency: beta = eta_M while lowering"
    return None


def _a_params(v0_kmh, keys):
    from brakelab.numeric import car as C

    p = dict(C.parameters(keys))
    p["v0"] = v0_kmh / 3.6
    return p


def _a_standard(v0_kmh, **changes):
    from brakelab.numeric import car as C

    p = {**_a_params(v0_kmh, C.STANDARD_KEYS), **changes}
    return C.simulate(p, rtol=1e-6, decay=False, samples=200).metrics


def _a_differential(v0_kmh):
    from brakelab.numeric import car as C

    p = _a_params(v0_kmh, C.DIFFERENTIAL_KEYS)
    p["reading"] = "steady"
    return C.simulate(p, rtol=1e-6, extrema=False, decay=False, samples=200).metrics


def _a_standard_speed_10s():
    """The initial speed [km/h] from which the standard brake stops in 10 s."""
    from scipy.optimize import brentq

    return brentq(lambda v: _a_standard(v)["braking_time"] - 10.0, 20.0, 150.0, xtol=0.01)


def _a_standard_speed_mistake(a, want):
    from brakelab.numeric import car as C

    p = C.parameters(C.STANDARD_KEYS)
    force = 2 * p["F_T"] + 2 * p["F_CT"]  # two braked wheels (the model's halves)
    if _near(a, 3.6 * 10.0 * force / p["m1"], 0.05) or _near(a, 10.0 * force / p["m1"], 0.05):
        return (
            "a uniform deceleration from the braking forces alone is close but not the "
            "model: the air resistance and the elastic link change it; simulate"
        )
    return None


def _a_standard_force_same_distance():
    """F_T [N] of the standard brake that stops from 36 km/h in the differential's distance."""
    from scipy.optimize import brentq

    target = _a_differential(36)["braking_distance"]
    return brentq(
        lambda f: _a_standard(36, F_T=f)["braking_distance"] - target, 100.0, 3000.0, xtol=0.05
    )


def _a_standard_force_mistake(a, want):
    from brakelab.numeric import car as C

    if _near(a, C.parameters(C.STANDARD_KEYS)["F_T"], 0.02):
        return "that is the standard brake's own F_T; it stops in a shorter distance"
    return "a weaker brake stops in a longer distance: compare the two distances first"


def _a_differential_time_72():
    return _a_differential(72)["braking_time"]


def _a_differential_time_mistake(a, want):
    t36 = _a_differential(36)["braking_time"]
    if _near(a, 2 * t36, 0.03):
        return (
            "the time does not double: the differential brake's force grows with the "
            "speed (the pumps' pressure), so a faster car is braked harder"
        )
    if _near(a, t36, 0.03):
        return "that is the time from the paper's 36 km/h; the question starts twice as fast"
    return None


def _b_drum_metrics(case, **changes):
    from brakelab.numeric import drum_brake as DR

    return DR.simulate(DR.case(case, **changes)).metrics


def _b_drum_kd(gap_mm):
    """K_d (larger shoe) of the TKT-300 in the load-descent case of Fig. 9 at ``gap_mm``."""
    return _b_drum_metrics("fig9", gap=gap_mm * 1e-3)["Kd_max"]


def _b_drum_gap_kd(limit=1.5):
    """The gap [mm] at which K_d (Fig. 9's case) reaches ``limit``: the largest that keeps
    it below."""
    from scipy.optimize import brentq

    # bracketed below paper B's smallest gap (0.3 mm) too: with the traced lever data K_d
    # is already above 1.5 there
    return brentq(lambda g: _b_drum_kd(g) - limit, 0.05, 1.3, xtol=1e-3)


def _b_drum_gap_mistake(a, want):
    if not 0.05 <= a <= 1.3:
        return "answer in mm: a gap between 0.05 and 1.3 mm (paper B's run from 0.3 to 1.3)"
    kd = _b_drum_kd(a)
    side = "above" if kd > 1.5 else "below"
    return f"at {a:g} mm the model's K_d is {kd:.2f}, {side} 1.5"


def _b_drum_tb_j25():
    return _b_drum_metrics("table3", J=2.5)["braking_time"]


def _b_drum_tb_mistake(a, want):
    from brakelab.numeric import drum_brake as DR

    p = DR.case("table3", J=2.5)
    by_eq3 = [p["J"] * p["omega"] / (t + p["T_R"]) for t in (p["T_set"],)]
    if any(_near(a, x, 0.03) for x in by_eq3):
        return (
            "that is Eq. (3) with the set torque: a good estimate, but the torque "
            "builds up over the spring's rise and overshoots; simulate the model"
        )
    if _near(a, p["J"] * p["omega"] / p["T_set"], 0.03):
        return "lifting, the load torque T_R helps the brake: T_B + T_R in Eq. (3)"
    return None


def _b_drum_contact_1mm():
    return _b_drum_metrics("table4", gap=1.0e-3)["t_contact"]


def _b_contact_mistake(a, want):
    if a > 0.1:
        return "the shoes close in a few hundredths of a second: answer in s (0.01 s = 10 ms)"
    return None


def _b_drum_kd_mistake(a, want):
    if a < 1:
        return "K_d is the peak over the steady friction force: it is at least 1"
    return None


def _b_disc_metrics(**changes):
    from brakelab.numeric import disc_brake as DB

    return DB.metrics(DB.simulate(DB.case("table5", **changes)))


def _b_disc_shaft_force_600():
    return _b_disc_metrics(arrangement="3", T_set=600.0)["shaft_force_peak"]


def _b_disc_shaft_force_mistake(a, want):
    from brakelab.numeric import closed_form as cf
    from brakelab.numeric.closed_form_case import input_set

    p = input_set("table5")
    n = cf.disc_normal_force(600.0, p["mu"], cf.friction_radius(p["R_o"], p["R_i"]), p["z"])
    if _near(a, p["mu"] * n, 0.05):
        return "that is the friction force of one pad; the caliper has two pads on the disc"
    if _near(a, n, 0.05) or _near(a, 2 * n, 0.05):
        return (
            "the pads' normal forces are axial and cancel in the caliper; the shaft feels "
            "the friction forces"
        )
    if _near(a, _b_disc_metrics(arrangement="3")["shaft_force_peak"], 0.03):
        return "that is the force at Table 5's torque; the torque asked for is 600 N·m"
    return None


def _b_disc_tb_j5():
    return _b_disc_metrics(J=5.0)["braking_time"]


def _b_disc_tb_mistake(a, want):
    from brakelab.numeric import disc_brake as DB

    p = DB.case("table5", J=5.0)
    if _near(a, p["J"] * p["omega"] / p["T_set"], 0.03):
        return (
            "that is Eq. (3) with the set torque: a good estimate, but the torque "
            "builds up over the spring's rise; simulate the model"
        )
    return None


def _b_disc_contact_1mm():
    return _b_disc_metrics(gap=1.0e-3)["t_contact"]


def _builtin() -> None:
    """Register the built-in exercises, for every chapter whose code exists."""
    global _DONE
    if _DONE:
        return
    _DONE = True
    from brakelab.frames import has

    if has("brakelab.numeric.closed_form"):
        exercise(
            "B.closed.lowering-1s",
            "B_closed_form",
            "With J_1u, omega and T_B of Table 3, at which load torque T_R does the lowering "
            "braking time reach 1 s? (Solve Eq. (3) for T_R.)",
            "N*m",
            _b_closed_lowering_1s,
            rel_tol=0.005,
            mistake=_b_closed_lowering_1s_mistake,
        )
        exercise(
            "B.closed.friction-radius",
            "B_closed_form",
            "At which ratio R_i/R_o do the uniform-pressure and the uniform-wear friction "
            "radii of an annular pad differ by 1 %?",
            "1",
            _b_closed_friction_radius,
            rel_tol=0.01,
            mistake=_b_closed_friction_radius_mistake,
        )
        exercise(
            "B.closed.eq19-lowering-time",
            "B_closed_form",
            "Take T_R from Eq. (19) with eta_M = 0.8 and the data of reference [2] instead of "
            "the paper's 213.2 N*m: what is the lowering braking time t_Bu2?",
            "s",
            _b_closed_eq19_lowering_time,
            rel_tol=0.01,
            mistake=_b_closed_eq19_mistake,
        )
    if has("brakelab.numeric.car"):
        exercise(
            "A.standard-speed-10s",
            "A_differential_brake",
            "Design: from which initial speed v0 does the standard brake of the GAZ-3110 "
            "set stop the car in 10 s? (Estimate by hand from the forces first, then find "
            "it with the model.)",
            "km/h",
            _a_standard_speed_10s,
            rel_tol=0.02,
            mistake=_a_standard_speed_mistake,
        )
        exercise(
            "A.standard-force-same-distance",
            "A_differential_brake",
            "Design: which braking force F_T of the standard brake would stop the car from "
            "36 km/h in the same distance as the differential brake does?",
            "N",
            _a_standard_force_same_distance,
            rel_tol=0.02,
            mistake=_a_standard_force_mistake,
        )
        exercise(
            "A.differential-time-72",
            "A_differential_brake",
            "Predict, then run: from 72 km/h (twice the paper's speed), how long does the "
            "differential brake take to stop the car? Does the time double?",
            "s",
            _a_differential_time_72,
            rel_tol=0.02,
            mistake=_a_differential_time_mistake,
        )
    if has("brakelab.numeric.drum_brake"):
        exercise(
            "B.drum.gap-for-kd-1.5",
            "B_multibody_drum",
            "Design: in the load-descent case of Fig. 9 (two-lever model), which shoe gap "
            "keeps the dynamic coefficient K_d (larger of the two shoes) just at 1.5? Any "
            "smaller gap keeps it below.",
            "mm",
            _b_drum_gap_kd,
            rel_tol=0.02,
            mistake=_b_drum_gap_mistake,
        )
        exercise(
            "B.drum.tB-J2.5",
            "B_multibody_drum",
            "Estimate t_B from the mean torques by Eq. (3), then simulate: the hoist of "
            "Table 3 (lifting) with a reduced inertia J = 2.5 kg·m². What braking time, from "
            "the first contact to the stop, does the two-lever model give?",
            "s",
            _b_drum_tb_j25,
            rel_tol=0.01,
            mistake=_b_drum_tb_mistake,
        )
        exercise(
            "B.drum.contact-1mm",
            "B_multibody_drum",
            "The gap's closing time: in the case of Table 4 but with a gap of 1.0 mm, how long "
            "after the release do the shoes first touch the drum (two-lever model)?",
            "s",
            _b_drum_contact_1mm,
            rel_tol=0.02,
            mistake=_b_contact_mistake,
        )
    if has("brakelab.numeric.disc_brake"):
        exercise(
            "B.disc.shaft-force-600",
            "B_multibody_disc",
            "Design: the SIME 45K with the inputs of Table 5 and one caliper on the "
            "horizontal (arrangement 3 of Fig. 13), but set to a braking torque of 600 N·m: "
            "what peak force must the shaft's bearing take?",
            "N",
            _b_disc_shaft_force_600,
            rel_tol=0.02,
            mistake=_b_disc_shaft_force_mistake,
        )
        exercise(
            "B.disc.tB-J5",
            "B_multibody_disc",
            "Estimate t_B by Eq. (3) first, then simulate: the SIME 45K of Table 5 on a "
            "hoist of reduced inertia J = 5 kg·m². What braking time, from the first "
            "contact to the stop, does the model give?",
            "s",
            _b_disc_tb_j5,
            rel_tol=0.01,
            mistake=_b_disc_tb_mistake,
        )
        exercise(
            "B.disc.contact-1mm",
            "B_multibody_disc",
            "The gap's closing time: with the inputs of Table 5 but a pad gap of 1.0 mm, how "
            "long after the release do the pads first touch the disc?",
            "s",
            _b_disc_contact_1mm,
            rel_tol=0.02,
            mistake=_b_contact_mistake,
        )


def answer_key(chapter: str | None = None) -> list[dict]:
    """The instructor's key: every exercise (of ``chapter``) with its expected answer,
    computed now by brakelab: ``[{id, chapter, question, unit, answer, rel_tol}]``.

    The student's book never shows it (``brakelab answers`` prints it)."""
    _builtin()
    out = []
    for ex in REGISTRY.values():
        if chapter and ex.chapter != chapter:
            continue
        out.append(
            dict(
                id=ex.id,
                chapter=ex.chapter,
                question=ex.question,
                unit=ex.unit,
                answer=ex.expected(),
                rel_tol=ex.rel_tol,
            )
        )
    return out
