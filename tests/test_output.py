"""Output for people: 4 significant digits with units, the case and the inputs shown;
``--json`` gives every parameter and metric its unit and names the case."""

import csv
import json
import re

import pytest

from brakelab import output as O
from brakelab.cli import main
from brakelab.simulate import models
from brakelab.units import parse_unit

MODELS = models()
#: a short run is enough for the keys and units (the values are tested elsewhere)
T_END = {
    "car-standard": "0.5",
    "car-differential": "0.5",
    "drum-brake": "0.3",
    "drum-brake-mbs": "0.3",
    "disc-brake": "0.3",
    "disc-brake-mbs": "0.3",
}


@pytest.mark.parametrize(
    "x, text",
    [
        (1.7042408233174684, "1.704"),
        (6758.609, "6759"),
        (30711.8, "3.071e4"),
        (9.62e-9, "9.620e-9"),
        (0.21, "0.2100"),
        (-0.5, "-0.5000"),
        (624.0, "624.0"),
        (9999.6, "1.000e4"),  # rounding moves it up a decade: still 4 digits
        (0.00099996, "0.001000"),
        (0.0001234, "1.234e-4"),
        (0.0, "0"),
        (2, "2"),
        (None, "n/a"),
        ("both", "both"),
        (float("inf"), "inf"),
    ],
)
def test_four_significant_digits(x, text):
    assert O.number(x) == text


def test_units_as_engineers_write_them():
    assert O.unit_text("kg*m**2") == "kg·m²"
    assert O.unit_text("N*m") == "N·m"
    assert O.unit_text("m**3/(s*Pa)") == "m³/(s·Pa)"
    assert O.unit_text("1") == O.unit_text("") == O.unit_text(None) == ""
    assert O.quantity(1.245, "kg*m**2") == "1.245 kg·m²"
    assert O.quantity(1.7178, "1") == "1.718"
    assert O.quantity(None, "s") == "n/a"
    assert O.input_text(0.15, "m") == "150.0 mm" and O.input_text(1.5, "m") == "1.500 m"
    assert O.input_text(2.0, "1") == "2" and O.input_text("magnet", None) == "magnet"


def _json(capsys, *args):
    assert main(list(args)) == 0
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_simulate_json_gives_every_unit_and_the_case(name, capsys):
    m = MODELS[name]
    doc = _json(capsys, "simulate", name, "--json", "--t-end", T_END[name])
    assert doc["case"] == m.case and m.case
    units = doc["units"]
    assert set(doc["metrics"]) <= set(units), set(doc["metrics"]) - set(units)
    assert set(doc["parameters"]) <= set(units)
    for k in doc["parameters"]:
        spec = m.specs[k]
        if spec.choices:
            assert units[k] is None
        else:
            assert units[k] == ("1" if spec.dimensionless else spec.unit)
    for k in doc["metrics"]:
        parse_unit(units[k])  # a unit pint reads
    # the metrics every model shares, with their physical units
    assert units["braking_time"] == "s" and units["energy_residual"] == "1"
    assert doc["changed"] == []


def test_metric_units_are_physical():
    """The declared unit has the dimension of what the metric is (not just any string)."""
    ureg_dim = {
        k: str(parse_unit(u).dimensionality)
        for m in MODELS.values()
        for k, u in m.metric_units.items()
    }
    assert ureg_dim["braking_distance"] == "[length]"
    assert (
        ureg_dim["force_amplitude"]
        == ureg_dim["shaft_force_peak"]
        == "[mass] * [length] / [time] ** 2"
    )
    assert ureg_dim["T_B_steady"] == "[mass] * [length] ** 2 / [time] ** 2"
    assert ureg_dim["speed_amplitude"] == "[length] / [time]"
    assert ureg_dim["Kd"] == ureg_dim["Kd_max"] == "dimensionless"


_NUMBER = re.compile(r"^-?(\d+(\.\d+)?)(e-?\d+)?$")


def _significant(text: str) -> int:
    """Significant digits of a number as printed (``0.2100`` -> 4, ``6759`` -> 4)."""
    mant = _NUMBER.match(text).group(1).replace(".", "").lstrip("0")
    return len(mant)


def _result_lines(out: str) -> list[str]:
    return out.split("results", 1)[1].splitlines()[1:]


def test_simulate_text_for_people(capsys):
    assert main(["simulate", "drum-brake", "--t-end", "0.3", "--set", "gap=0.5mm"]) == 0
    out = capsys.readouterr().out
    m = MODELS["drum-brake"]
    assert out.splitlines()[1] == f"case: {m.case}; simulated for at most 0.3000 s"
    assert "changed from the case: gap" in out and "gap* = 0.5000 mm" in out
    for k in m.specs:  # every input is shown
        assert re.search(rf"\b{re.escape(k)}\*? = ", out), k
    assert "{" not in out  # no Python dict (Kd per lever)
    lines = _result_lines(out)
    assert any(ln.split()[:2] == ["Kd", "lever1"] for ln in lines)
    assert any(ln.split()[:2] == ["Kd", "lever2"] for ln in lines)
    units = {"braking_time": "s", "T_B_steady": "N·m", "shaft_force_peak": "N"}
    for ln in lines:
        parts = ln.split()
        if parts[0] == "Kd":
            parts = [f"Kd {parts[1]}", *parts[2:]]
        name, value = parts[0], parts[1]
        if value == "n/a":
            continue
        assert _significant(value) == 4, ln
        if name in units:
            assert parts[2] == units[name], ln


def test_simulate_csv_header_stays(tmp_path, capsys):
    f = tmp_path / "d.csv"
    assert main(["simulate", "drum-brake", "--t-end", "0.2", "--csv", str(f)]) == 0
    assert f"wrote {f}" in capsys.readouterr().out
    header = next(csv.reader(f.open()))
    assert header == ["t", "phi", "omega", "T_B", "N_1", "F_1", "N_2", "F_2", "F_shaft"]


def test_closed_form_lifting_and_lowering_apart_only_where_they_differ(capsys):
    from brakelab.numeric import closed_form_case as case

    p4 = case.defaults("table4")
    assert p4["T_R"] == 0  # the reason they coincide
    assert main(["closed-form", "--case", "table4"]) == 0
    out = capsys.readouterr().out
    assert "case: table4" in out
    assert "t_B (lifting = lowering)" in out and "t_B_lifting" not in out
    assert f"J = {O.quantity(p4['J'], 'kg*m**2')}" in out  # the inputs, with units
    assert f"T_B = {O.quantity(p4['T_B'], 'N*m')}" in out
    p3 = case.defaults("table3")
    assert p3["T_R"] != 0
    assert main(["closed-form", "--case", "table3"]) == 0
    out = capsys.readouterr().out
    assert "t_B_lifting" in out and "t_B_lowering" in out and "lifting = lowering" not in out
    res = case.evaluate(p3)
    assert f"{O.quantity(res['t_B_lifting [s]'], 's')}" in out
    for ln in _result_lines(out):
        value = ln.split()[-2] if ln.split()[-1] in ("s", "N", "m") else ln.split()[-1]
        assert _significant(value) == 4, ln


def test_closed_form_json_units(capsys):
    doc = _json(capsys, "closed-form", "--case", "table5", "--set", "mu=0.4", "--json")
    assert doc["case"] == "table5" and doc["changed"] == ["mu"]
    units = doc["units"]
    assert set(doc["parameters"]) | set(doc["results"]) <= set(units)
    assert units["t_B_lifting [s]"] == "s" and units["N_2/N_1 (Eq. 13) [-]"] == "1"
    assert units["J"] == "kg*m**2" and units["mode"] is None
    # the result keys stay as they were (scripts read them)
    assert "t_B_lifting [s]" in doc["results"]


def test_models_lists_defaults_with_units(capsys):
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    for name, m in MODELS.items():
        assert f"{name}: {m.summary}" in out
        assert f"defaults: case {m.case}" in out
        for k in m.metric_units:
            assert f"{k} [" in out
    d = MODELS["car-standard"].defaults()
    assert re.search(rf"\bm1 +{re.escape(O.quantity(d['m1'], 'kg'))} ", out)


def test_study_prints_units_case_and_inputs(capsys):
    assert main(["study", "drum-tolerance", "--n", "3", "--executor", "serial"]) == 0
    out = capsys.readouterr().out
    assert ", case " in out.splitlines()[0]
    assert "braking_time [s]" in out and "T_B_steady [N·m]" in out
    assert re.search(r"^  gap +\d", out, re.M)  # the uncertain inputs, shown
    assert " mm ± " in out
    doc = _json(capsys, "study", "drum-tolerance", "--n", "3", "--executor", "serial", "--json")
    assert doc["case"] and doc["units"]["gap"] == "m" and doc["units"]["braking_time"] == "s"
