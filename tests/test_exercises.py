"""Exercises: right answers pass, wrong ones say why not, the solution is never shown."""

import math

import pytest

from brakelab import exercises as E


@pytest.fixture(scope="module")
def registry():
    E._builtin()
    return E.REGISTRY


def test_every_chapter_notebook_with_code_has_exercises(registry):
    assert E.for_chapter("B_closed_form"), "the closed-form chapter has no exercise"


@pytest.mark.slow
def test_right_and_wrong_answers(registry):
    for ex_id, ex in registry.items():
        if ex.choices:
            continue
        want = float(ex.expected())
        assert math.isfinite(want), ex_id
        assert E.check(ex_id, want * (1 + ex.rel_tol / 4)), ex_id
        v = E.check(ex_id, want * 1.5)
        assert not v and "smaller" in repr(v), (ex_id, repr(v))
        v = E.check(ex_id, want * 0.5)
        assert not v and "larger" in repr(v), (ex_id, repr(v))
        # the verdict never reveals the expected value
        for a in (None, want * 1.5, want * 0.5):
            text = repr(E.check(ex_id, a))
            assert f"{want:.3g}" not in text and f"{want:.4g}" not in text, (ex_id, text)


def test_units_and_hints():
    want = float(E.REGISTRY["B.closed.lowering-1s"].expected())
    assert E.check("B.closed.lowering-1s", f"{want / 1e3} kN*m")
    assert E.check("B.closed.lowering-1s", want / 1e3, unit="kN*m")
    v = E.check("B.closed.lowering-1s", want * 1e3)
    assert "factor 1000" in repr(v)
    assert "3 kg is a mass, but the question asks for a torque" in repr(
        E.check("B.closed.lowering-1s", 3, unit="kg")
    )
    assert "the sign of T_R" in repr(E.check("B.closed.lowering-1s", -want))
    assert "how" not in repr(E.check("nope", 1)) and "no exercise" in repr(E.check("nope", 1))
    q = repr(E.check("B.closed.lowering-1s", None))
    assert "answer with a number in N*m" in q


# --- unit slips: each hint, and no library wording --------------------------------------------
TORQUE = "B.closed.lowering-1s"  # answered in N*m
TIME = "B.closed.eq19-lowering-time"  # answered in s
FORCE = "B.disc.shaft-force-600"  # answered in N


@pytest.fixture(scope="module")
def want(registry):
    """The expected values, computed by brakelab as check() computes them."""
    return {k: float(registry[k].expected()) for k in (TORQUE, TIME)}


def _no_jargon(text):
    # pint's own wording ("Cannot convert from", "DimensionalityError", "dimensionality",
    # "UndefinedUnitError", the [length] notation) must never reach a student
    for w in (
        "Cannot convert",
        "Dimensionality",
        "dimensionality",
        "Undefined",
        "[mass]",
        "[length]",
        "[time]",
        "Traceback",
        "Error",
    ):
        assert w not in text, (w, text)


def test_a_force_where_a_torque_is_asked(want):
    v = repr(E.check(TORQUE, f"{want[TORQUE]:.4g} N"))
    assert not E.check(TORQUE, f"{want[TORQUE]:.4g} N")
    assert f"{want[TORQUE]:.4g} N is a force, but the question asks for a torque (in N·m)" in v
    assert "the number would be right in N·m" in v  # the number was right, the unit not
    _no_jargon(v)
    # a wrong number with a wrong dimension: the dimension is named, no claim on the number
    v = repr(E.check(TORQUE, f"{2 * want[TORQUE]:.4g} N"))
    assert "is a force" in v and "would be right" not in v
    _no_jargon(v)


def test_the_units_a_message_prints_are_read_back(want):
    # N·m and kg·m² as the messages print them are accepted as answers
    assert E.check(TORQUE, f"{want[TORQUE]:.5g} N·m")
    assert E.check(TORQUE, f"{want[TORQUE] / 1e3:.5g} kN·m")


@pytest.mark.parametrize("written, factor", [("min", 1.0), ("h", 1.0)])
def test_minutes_for_seconds(want, written, factor):
    """``8.6 min`` where 8.6 s is right: the number is right, the unit written is not."""
    v = repr(E.check(TIME, f"{want[TIME]:.4g} {written}"))
    assert f"the number would be right in s, not in {written}" in v, v
    assert "1 min = 60 s" in v if written == "min" else "1 h = 3600 s" in v
    _no_jargon(v)


def test_bare_number_in_minutes_or_off_by_60(want):
    v = repr(E.check(TIME, want[TIME] / 60))  # the time given in minutes, as a number
    assert "would be right in min, but the question asks in s" in v, v
    v = repr(E.check(TIME, want[TIME] * 60))
    assert "a factor 60: minutes or seconds?" in v, v
    assert E.check(TIME, f"{want[TIME] / 60:.6g} min")  # minutes with their unit are right


def test_kgf_and_kgf_m(want):
    t = want[TORQUE]
    assert E.check(TORQUE, f"{t / 9.80665:.5g} kgf*m")  # a right answer in kgf·m
    v = repr(E.check(TORQUE, f"{t:.4g} kgf*m"))  # N·m number, kgf·m unit
    assert "the number would be right in N·m, not in kgf·m (1 kgf·m = 9.807 N·m)" in v, v
    # the exercise's own hint (T_R >= T_B) is not added: the unit explains the answer
    assert "cannot hold" not in v
    for spelt in ("kgf m", "m*kgf", "kgf·m"):  # however kgf·m is written
        assert "not in kgf·m" in repr(E.check(TORQUE, f"{t:.4g} {spelt}")), spelt
    v = repr(E.check(TORQUE, t / 9.80665))  # a bare number in kgf·m
    assert "would be right in kgf·m, but the question asks in N·m" in v, v
    f = float(E.REGISTRY[FORCE].expected())
    v = repr(E.check(FORCE, f"{f:.4g} kgf"))
    assert "the number would be right in N, not in kgf (1 kgf = 9.807 N)" in v, v
    v = repr(E.check(FORCE, f * 9.80665))
    assert "a factor 9.81: kgf or N?" in v, v


def test_km_per_h_or_m_per_s():
    # no exercise asks for a speed yet: the rules themselves, on a made-up expected value;
    # rel = 0.01 is the exercises' usual 1 % (36 km/h is 10 m/s exactly)
    assert E.unit_slip(36.0, None, "m/s", 12.0, 0.01) is None  # no unit explains it
    hint = E.unit_slip(36.0, None, "m/s", 10.0, 0.01)  # 36 km/h = 10 m/s
    assert hint == "36 would be right in km/h, but the question asks in m/s (1 m/s = 3.6 km/h)"
    hint = E.unit_slip(10.0, "km/h", "m/s", 10.0, 0.01)
    assert "the number would be right in m/s, not in km/h" in hint
    assert E.factor_slip(36.0, 10.0, 0.01) == "a factor 3.6: km/h or m/s?"
    assert E.factor_slip(10.0, 36.0, 0.01) == "a factor 3.6: km/h or m/s?"
    assert E.factor_slip(10.1, 10.0, 0.001) is None


def test_unreadable_answers_in_plain_words():
    for answer, words in (
        ("abc", "'abc' is not a number"),
        ("3 xyz", "'xyz' is not a unit brakelab knows"),
        ("3 m", "3 m is a length, but the question asks for a torque"),
    ):
        v = repr(E.check(TORQUE, answer))
        assert not E.check(TORQUE, answer)
        assert words in v and "answer with a number in N*m" in v, v
        _no_jargon(v)
    v = repr(E.check("B.closed.friction-radius", "0.9 m"))
    assert "0.9 m is a length, but the question asks for a pure number" in v, v
    _no_jargon(v)


def test_a_pint_quantity_is_an_answer(want):
    from brakelab.units import registry

    q = registry().Quantity
    assert E.check(TORQUE, q(want[TORQUE] / 1e3, "kN*m"))
    v = repr(E.check(TORQUE, q(want[TORQUE], "N")))
    assert "is a force, but the question asks for a torque" in v, v
