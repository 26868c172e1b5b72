"""Property-based tests (hypothesis) over the command line and the loaders (issue 13).

Whatever a careless or hostile user types, ``brakelab`` answers with exit status 0 or
2; on 2 with exactly one line on stderr, on 0 with finite, physically possible numbers;
and within :data:`BOUND` seconds (the run-time budgets of
:mod:`brakelab.numeric.budget`: ~20 s on one laptop core at worst, 1.5x for a loaded CI
machine).

The calls are in-process (``brakelab.cli.main``): a few ms for the loaders and the
closed form, 0.1-0.5 s for a simulation. ``derandomize=True`` makes every CI run try the
same examples; ``max_examples`` is chosen per test so that the module stays under ~60 s
(the numbers are in each test's ``settings``; the simulations, the dear ones, have
20 + 20).
"""

import contextlib
import io
import json
import math
import os
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brakelab.cli import main
from brakelab.numeric import closed_form_case
from brakelab.simulate import models

BOUND = 30.0  # s, the longest answer allowed for one call

FUZZ = dict(
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)


def answer(args):
    """Run ``brakelab ARGS`` in-process: (exit code, stdout, stderr), checked for the
    properties every call has: exit 0 or 2, one line for 2, an answer within BOUND."""
    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    dt = time.perf_counter() - t0
    o, e = out.getvalue(), err.getvalue()
    assert code in (0, 2), (args, code, e)
    assert "Traceback" not in e, (args, e)
    if code == 2:
        assert e.count("\n") == 1 and e.startswith("brakelab: error: "), (args, e)
    assert dt < BOUND, (args, dt)
    return code, o, e


def finite_numbers(x, path="") -> None:
    """Every number in the JSON document ``x`` is finite (None allowed: 'does not apply')."""
    if isinstance(x, dict):
        for k, v in x.items():
            finite_numbers(v, f"{path}.{k}")
    elif isinstance(x, list):
        for v in x:
            finite_numbers(v, path)
    elif isinstance(x, int | float) and not isinstance(x, bool):
        assert math.isfinite(x), path


# --- numbers -----------------------------------------------------------------------------
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 5e-324, 1e-9, 1e300, 1.5, -1.0, 0.42]),
    st.integers(min_value=-(10**600), max_value=10**600),
    st.floats(min_value=1e-6, max_value=1e4),
)
CF_NAMES = sorted(k for k, s in closed_form_case.SPECS.items() if not s.choices)


def _unit_of(name):
    u = closed_form_case.SPECS[name].unit
    return "" if u in ("", "1") else u


@settings(max_examples=150, **FUZZ)  # ~10 ms each: ~2 s
@given(
    name=st.sampled_from(CF_NAMES),
    value=NUMBERS,
    unit=st.booleans(),
    case=st.sampled_from(["table3", "table4", "table5"]),
)
def test_closed_form_numbers(name, value, unit, case):
    text = f"{name}={value!r}" + (f" {_unit_of(name)}" if unit and _unit_of(name) else "")
    code, out, _ = answer(["closed-form", "--case", case, "--set", text, "--json"])
    if code == 0:
        doc = json.loads(out)
        finite_numbers(doc)
        assert all(v > 0 for v in doc["results"].values())
        assert doc["parameters"][name] == float(value)  # a bare number is SI


UNIT_CHARS = "kgmsNPaHzradegpmcu*/()^ 0123456789.eE-+%µ°"


@settings(max_examples=150, **FUZZ)  # ~10 ms each
@given(
    unit=st.one_of(
        st.text(alphabet=UNIT_CHARS, max_size=14),
        st.sampled_from(
            [
                "kg*m**2",
                "g*cm**2",
                "kg*m^2",
                "lb*ft**2",
                "rad",
                "kg*m**2/rad",
                "kg*(m)**2",
                "Hz",
                "1/0",
                "kg*(m",
            ]
        ),
    ),
    name=st.sampled_from(["J", "omega", "mu", "R_d", "T_B"]),
)
def test_unit_strings(unit, name):
    code, out, _ = answer(["closed-form", "--set", f"{name}=1.5 {unit}", "--json"])
    if code == 0:
        doc = json.loads(out)
        finite_numbers(doc)
        assert doc["parameters"][name] > 0


# --- TOML structures and bytes ---------------------------------------------------------
def _toml(v) -> str:
    """A TOML value (inline) for a Python value of the strategy below."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return {"nan": "nan", "inf": "inf", "-inf": "-inf"}.get(repr(v), repr(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    return "{" + ", ".join(f"{json.dumps(k)} = {_toml(x)}" for k, x in v.items()) + "}"


TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=12)
SCALARS = st.one_of(
    st.booleans(),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    TEXT,
    st.sampled_from(["0.75 mm", "1.2 kg*m**2", "73.3 1/s", "5 Hz", "0.3 rad"]),
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.dictionaries(st.sampled_from(["value", "unit", "source", "x"]), inner, max_size=3),
    ),
    max_leaves=6,
)
KEYS = st.sampled_from(
    [
        "J",
        "omega",
        "mu",
        "R_o",
        "R_i",
        "T_B",
        "T_R",
        "z",
        "gap",
        "m1",
        "k",
        "mode",
        "description",
        "bogus",
        "parameters",
    ]
)


@settings(max_examples=100, **FUZZ)  # ~20 ms each (two calls)
@given(table=st.dictionaries(KEYS, VALUES, max_size=5), header=st.booleans())
def test_toml_structures(tmp_path, table, header):
    f = tmp_path / "p.toml"
    body = "".join(f"{json.dumps(k)} = {_toml(v)}\n" for k, v in table.items())
    f.write_text(("[parameters]\n" if header else "") + body, encoding="utf-8")
    answer(["check-params", f])
    code, out, _ = answer(["closed-form", "--params", f, "--json"])
    if code == 0:
        finite_numbers(json.loads(out))


@settings(max_examples=100, **FUZZ)  # ~10 ms each
@given(
    data=st.one_of(
        st.binary(max_size=300),
        st.text(max_size=200).map(lambda s: s.encode("utf-8", "surrogatepass")),
        st.sampled_from(
            [
                b"[parameters]\nmu = 0.4\n".decode().encode("utf-16"),
                b"\xef\xbb\xbf[parameters]\nmu = 0.4\n",
            ]
        ),
    ),
    kind=st.sampled_from(["params", "tolerances"]),
)
def test_file_bytes(tmp_path, data, kind):
    f = tmp_path / "f.toml"
    f.write_bytes(data)
    if kind == "params":
        answer(["check-params", f])
    else:  # the tolerance file is read before any sample runs: --n 3, serial
        code, _, _ = answer(
            [
                "study",
                "drum-tolerance",
                "--tolerances",
                f,
                "--n",
                "3",
                "--executor",
                "serial",
                "--json",
            ]
        )


# --- paths -----------------------------------------------------------------------------
PARTS = st.sampled_from(
    ["a", "..", ".", "afile", "dir", "x.csv", " ", "ü", "a" * 300, "", "-x", "dir/afile"]
)


@settings(max_examples=60, **FUZZ)  # ~10 ms each
@given(
    parts=st.lists(PARTS, min_size=1, max_size=4),
    command=st.sampled_from(["csv", "out", "dir", "params"]),
)
def test_random_paths(tmp_path, parts, command):
    root = tmp_path / "root"
    (root / "dir").mkdir(parents=True, exist_ok=True)
    (root / "afile").write_text("x")
    (root / "dir" / "afile").write_text("x")
    before = sorted(str(p) for p in root.rglob("*"))
    path = os.path.join(str(root), *parts)
    if command == "csv":  # --t-end 1e-300 is refused after the path: nothing runs
        code, _, _ = answer(["simulate", "car-standard", "--csv", path, "--t-end", "1e-300"])
        assert code == 2
    elif command == "out":
        code, _, _ = answer(["reproduce", "--out", path, "--only", "no-such-claim"])
        assert code == 2
    elif command == "dir":
        answer(["lab", "--dir", path, "--dry-run"])
    else:
        code, _, _ = answer(["closed-form", "--params", path])
        assert code == 2  # nothing here is a parameter file
    assert sorted(str(p) for p in root.rglob("*")) == before  # nothing written


# --- simulations -----------------------------------------------------------------------
MODELS = models()
SIM = [(m, k) for m in sorted(MODELS) for k, s in MODELS[m].specs.items() if not s.choices]


def _in_range(spec):
    lo = spec.lo if math.isfinite(spec.lo) else -1e4
    hi = spec.hi if math.isfinite(spec.hi) else 1e4
    return st.floats(min_value=lo, max_value=hi)


@st.composite
def sim_inputs(draw, anything=True):
    """A model, one of its numeric parameters, a value and maybe ``--t-end``: any number
    (``anything``), or inside the parameter's own range (so that runs happen)."""
    model, name = draw(st.sampled_from(SIM))
    spec = MODELS[model].specs[name]
    value = draw(NUMBERS if anything else _in_range(spec))
    t_end = draw(
        st.one_of(
            st.none(),
            st.floats(min_value=1e-3, max_value=2.0),
            *([NUMBERS.filter(lambda x: not isinstance(x, int))] if anything else []),
        )
    )
    return model, name, value, t_end


def simulate(inputs):
    model, name, value, t_end = inputs
    args = [
        "simulate",
        model,
        "--set",
        f"{name}={value!r} {MODELS[model].specs[name].unit}",
        "--json",
    ]
    if t_end is not None:
        args += ["--t-end", repr(t_end)]
    code, out, _ = answer(args)
    if code == 0:
        doc = json.loads(out)
        m = doc["metrics"]
        finite_numbers(m)
        # a metric the run does not define is None with its reason, never a number
        for k, why in doc["undefined"].items():
            assert isinstance(why, str) and why
            assert m[k] is None or all(v is None for v in m[k].values())
        if t_end is None:  # until the stop: a run that does not stop is refused
            assert m["braking_time"] is not None
        kd = [
            v
            for k, v in m.items()
            if k.startswith("Kd") and not isinstance(v, dict) and v is not None
        ]
        assert all(x > 0 for x in kd)
        for k in ("braking_time", "braking_distance", "T_B_steady", "period"):
            assert m.get(k) is None or m[k] >= 0
        assert abs(m["energy_residual"]) <= 1e-2
    return code


@pytest.fixture(scope="module")
def generated():
    """Every model's generated code (and compiled solver) built once, before the timed
    calls: BOUND is a run's budget, not a cold cache's one-time derivation (the disc
    multibody model's takes ~10 s, and 31 s were seen on a machine at load 6). A 1 ms
    run of each model: exit 0, or 2 for "no contact yet", either way built."""
    for m in sorted(MODELS):
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            assert main(["simulate", m, "--t-end", "0.001", "--json"]) in (0, 2)


@settings(max_examples=20, **FUZZ)  # mostly refused at once: ~5 s
@given(inputs=sim_inputs(anything=True))
def test_simulate_any_numbers(generated, inputs):
    simulate(inputs)


@settings(max_examples=20, **FUZZ)  # 0.1-2 s a run, a budget-spending one ~10 s: ~20 s
@given(inputs=sim_inputs(anything=False))
def test_simulate_in_range(generated, inputs):
    simulate(inputs)


# --- issue 22: the multibody models, --expected, the Python API, units of other kinds ----
MBS = [(m, k) for m, k in SIM if m.endswith("-mbs")]


@settings(max_examples=6, **FUZZ)  # 0.1-3 s a run (the disc's Radau): ~15 s; --t-end
@given(
    pick=st.sampled_from(MBS),
    data=st.data(),  # <= 0.15 s: a 0.25 s Radau run took
    t_end=st.floats(min_value=0.005, max_value=0.15),
)  # 35 s once at load 15
def test_simulate_multibody_in_range(generated, pick, data, t_end):
    model, name = pick
    value = data.draw(_in_range(MODELS[model].specs[name]))
    simulate((model, name, value, t_end))


RECORD_KEYS = st.sampled_from(["claims", "status", "basis", "B.eq1", "x"])


@settings(max_examples=120, **FUZZ)  # ~1 ms each
@given(doc=st.dictionaries(RECORD_KEYS, VALUES, max_size=4))
def test_expected_record_of_any_structure(tmp_path, doc):
    from brakelab.errors import DataFileError
    from brakelab.report import expected

    f = tmp_path / "record.toml"
    f.write_text(
        "".join(f"{json.dumps(k)} = {_toml(v)}\n" for k, v in doc.items()), encoding="utf-8"
    )
    try:
        rec = expected.read(f)
    except DataFileError as e:
        assert "\n" not in str(e) and "--expected" in str(e)
        return
    for tid, v in rec.items():
        assert isinstance(tid, str) and set(v) == {"status", "basis"}
        assert all(isinstance(x, str) for x in v.values())


@settings(max_examples=40, **FUZZ)  # ~1 ms each
@given(
    data=st.one_of(
        st.binary(max_size=200),
        st.sampled_from([b"[claims]\n" + b"\xfe" * 3, b"claims = 1\n", b"[[claims]]\nx = 1\n"]),
    )
)
def test_expected_record_bytes(tmp_path, data):
    from brakelab.errors import DataFileError
    from brakelab.report import expected

    f = tmp_path / "record.toml"
    f.write_bytes(data)
    try:
        expected.read(f)
    except DataFileError as e:
        assert "\n" not in str(e)


def _arrays():
    import numpy as np

    return st.one_of(
        st.floats(allow_nan=True, allow_infinity=True).map(np.array),
        st.floats(width=32).map(np.float32),
        st.lists(st.floats(), min_size=0, max_size=3).map(np.array),
        st.integers(-(10**6), 10**6).map(np.int64),
    )


ANSWERS = st.one_of(
    NUMBERS,
    st.decimals(),
    st.fractions(),
    TEXT,
    st.complex_numbers(),
    st.booleans(),
    st.lists(st.integers(), max_size=2),
    _arrays(),
    st.sampled_from(["1e999", "0.25 kN*m", "3 Bq", "5 min", "-", "nan m"]),
)
UNITS = st.one_of(
    st.none(),
    TEXT,
    st.integers(),
    st.floats(),
    st.sampled_from(["N*m", "kgf*m", "s", "min", "Bq", "dB", "count", "1/min", "m**400", "rpm"]),
)


@settings(max_examples=200, **FUZZ)  # ~1 ms each (the expected values are memoised)
@given(
    answer_=ANSWERS,
    unit=UNITS,
    eid=st.sampled_from(["B.closed.friction-radius", "B.closed.lowering-1s", "nope", 5, None]),
)
def test_check_any_answer(answer_, unit, eid):
    from brakelab.exercises import Verdict, check

    v = check(eid, answer_, unit=unit)
    assert isinstance(v, Verdict) and isinstance(str(v), str)
    if answer_ is not None and isinstance(eid, str) and eid != "nope":
        assert "\n" not in str(v), str(v)


@settings(max_examples=40, **FUZZ)
@given(
    kind=st.sampled_from(["float", "np0d", "np32", "decimal", "fraction", "string"]),
    eid=st.sampled_from(["B.closed.friction-radius", "B.closed.lowering-1s"]),
)
def test_check_right_answer_of_any_type(kind, eid):
    from decimal import Decimal
    from fractions import Fraction

    import numpy as np

    from brakelab.exercises import REGISTRY, check

    check(eid, None)
    ex = REGISTRY[eid]
    w = float(ex.expected())
    a = {
        "float": w,
        "np0d": np.array(w),
        "np32": np.float32(w),
        "decimal": Decimal(repr(w)),
        "fraction": Fraction(w),
        "string": f"{w!r} {ex.unit}",
    }[kind]
    assert check(eid, a), (kind, a, check(eid, a))


@settings(max_examples=60, **FUZZ)
@given(
    path=st.one_of(
        st.none(),
        st.integers(),
        st.floats(),
        st.binary(max_size=8),
        st.lists(TEXT, max_size=2),
        TEXT,
    ),
    model=st.one_of(st.none(), st.integers(), st.sampled_from(["closed-form", "x"])),
)
def test_check_file_of_any_argument(path, model):
    from brakelab.classroom import check_file

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        ok = check_file(path, model=model)
    assert ok in (True, False) and out.getvalue().count("\n") == 1, out.getvalue()


PREFIXES = st.sampled_from(["", "k", "M", "m", "u", "G"])
OTHER_KINDS = st.sampled_from(["Bq", "Ci", "count", "dB", "Np", "Gy", "Sv", "rem", "baud", "bit"])


@settings(max_examples=80, **FUZZ)  # ~10 ms each
@given(
    prefix=PREFIXES,
    kind=OTHER_KINDS,
    name=st.sampled_from(["omega", "mu", "T_R", "J"]),
    value=st.floats(min_value=1e-3, max_value=1e3),
    per=st.booleans(),
)
def test_units_of_another_kind(prefix, kind, name, value, per):
    unit = f"{prefix}{kind}" + ("/s" if per else "")
    code, _, err = answer(["closed-form", "--set", f"{name}={value!r} {unit}"])
    assert code == 2, (name, unit)


@settings(max_examples=40, **FUZZ)
@given(
    value=st.floats(min_value=1, max_value=3000),
    per=st.sampled_from(["min", "h", "ms", "d", "minute"]),
)
def test_angular_speed_per_other_time_is_refused(value, per):
    code, _, err = answer(["closed-form", "--set", f"omega={value!r} 1/{per}"])
    assert code == 2 and "names no angle" in err, err
