"""Unit-checked loading: every bad input gives one line naming parameter, value, unit, rule."""

import pytest

from brakelab.errors import DataFileError, ParameterError
from brakelab.params import ParamSpec, load_table, parse_assignment, read_toml

SPECS = {
    "J": ParamSpec("J", "kg*m**2", 0, 1e4, lo_open=True),
    "gap": ParamSpec("gap", "m", 0, 0.005, lo_open=True),
    "mu": ParamSpec("mu", "1", 0, 1, lo_open=True),
    "mode": ParamSpec("mode", "", choices=("lifting", "lowering")),
}


def test_units_converted_to_si():
    p = load_table(
        {
            "J": {"value": 12500, "unit": "kg*cm**2", "source": "x"},
            "gap": "0.75 mm",
            "mu": 0.42,
            "mode": "lowering",
        },
        SPECS,
        "t",
    )
    assert p["J"] == pytest.approx(1.25)
    assert p["gap"] == pytest.approx(7.5e-4)
    assert p.sources["J"] == "x"
    assert p["mode"] == "lowering"


def test_kgf_pressure():
    s = {"p": ParamSpec("p", "Pa", 0, 1e9)}
    assert load_table({"p": "1 kgf/cm**2"}, s, "t")["p"] == pytest.approx(98066.5)


@pytest.mark.parametrize(
    "table, pattern",
    [
        ({"gap": 0.75}, r"gap = 0.75 \(no unit\).*needs its unit"),
        ({"gap": "0.75 kg"}, r"gap = 0.75 kg.*wrong dimension"),
        ({"gap": "0.75"}, r"gap = 0.75 \(no unit\)"),
        ({"gap": "0.75 m"}, r"gap = 0.75 m.*must be 0 < gap <= 0.005 m"),
        ({"J": "-3 kg*m**2"}, r"J = -3 kg\*m\*\*2.*must be 0 < J"),
        ({"mu": 1.5}, r"mu = 1.5 .*must be 0 < mu <= 1"),
        ({"mu": "abc"}, r"mu = 'abc'.*number"),
        ({"gap": "1 furlongs_per_fortnight"}, r"unknown unit"),
        ({"mode": "sideways"}, r"mode = sideways.*one of lifting, lowering"),
    ],
)
def test_bad_values(table, pattern):
    with pytest.raises(ParameterError, match=pattern) as e:
        load_table(table, SPECS, "file.toml")
    assert "\n" not in str(e.value)


def test_unknown_and_malformed_keys():
    with pytest.raises(DataFileError, match="unknown parameter 'Jay'"):
        load_table({"Jay": 1}, SPECS, "f")
    with pytest.raises(DataFileError, match="must be a table with keys value, unit"):
        load_table({"J": {"valu": 1, "unit": "kg*m**2"}}, SPECS, "f")


def test_malformed_toml(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("J = = 3\n")
    with pytest.raises(DataFileError, match="not valid TOML"):
        read_toml(f)
    with pytest.raises(DataFileError, match="does not exist"):
        read_toml(tmp_path / "nope.toml")


def test_set_assignments():
    assert parse_assignment("gap=0.00075", SPECS) == ("gap", 0.00075)  # bare = SI
    assert parse_assignment("gap=0.75mm", SPECS) == ("gap", pytest.approx(0.00075))
    with pytest.raises(ParameterError, match="gap = 0.75 m"):
        parse_assignment("gap=0.75", SPECS)  # metres: out of range, caught
    with pytest.raises(DataFileError, match="NAME=VALUE"):
        parse_assignment("gap", SPECS)
