"""The model protocol (:mod:`brakelab.numeric.protocol`): every registered model declares
its members and keeps to them; an object that lacks one is refused by name."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest

from brakelab.cli import main
from brakelab.numeric import drum_brake
from brakelab.numeric.protocol import (
    MEMBERS,
    METRIC_UNITS,
    Model,
    ProtocolError,
    SimResult,
    SimulationModel,
    conform,
)
from brakelab.simulate import MODELS, models, register
from brakelab.units import to_unit

NAMES = sorted(models())
#: a short run that still reaches each brake's first contact (the car's first link-force
#: extrema come within 0.5 s), so every declared metric is computed, not only named
T_END = {
    "car-standard": 0.5,
    "car-differential": 0.5,
    "drum-brake": 0.08,
    "drum-brake-mbs": 0.08,
    "disc-brake": 0.05,
    "disc-brake-mbs": 0.02,
}


def test_every_model_is_registered_once_and_conforms():
    assert set(NAMES) == set(T_END)
    assert len(MODELS) == len(NAMES)
    for m in MODELS:
        assert conform(m) is m
        assert isinstance(m, SimulationModel)
        assert isinstance(m, Model)


@pytest.mark.parametrize("name", NAMES)
def test_each_metric_has_a_unit_the_converter_knows(name):
    m = models()[name]
    assert m.metrics and list(m.metric_units) == list(m.metrics)
    for k, u in m.metric_units.items():
        assert u == METRIC_UNITS[k]
        # the strict converter reads it (an unknown unit would raise UnitError)
        assert to_unit(2.5, u, u) == pytest.approx(2.5)


@pytest.mark.parametrize("name", NAMES)
def test_simulate_returns_every_declared_metric(name):
    m = models()[name]
    res = m.run(m.defaults(), T_END[name])
    assert isinstance(res, SimResult)
    assert list(res.metrics) == list(m.metrics)  # each one, in the declared order
    assert next(iter(res.columns)) == "t"
    assert res.metrics["energy_residual"] is not None


@pytest.mark.parametrize("name", NAMES)
def test_the_cli_entry_lists_the_parameter_set(name, capsys):
    """What ``brakelab models`` lists for a model is its parameter set: the specs ``--set``
    accepts are the parameters of its default case, no more and no fewer."""
    m = models()[name]
    assert set(m.specs) == set(m.defaults())
    assert m.case in m.case_names()
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    block = out.split(f"{name}: {m.summary}\n", 1)[1]
    block = block.split("  results (unit):", 1)[0]
    listed = re.findall(r"^    (\S+) ", block, re.M)
    assert listed == list(m.specs)


class _Partial:
    """Everything the protocol asks for except ``convergence``."""

    name = "partial"
    summary = "a model without convergence"
    specs = drum_brake.SPECS
    case = "table4"
    metrics = ("braking_time",)
    metric_units = {"braking_time": "s"}
    static_state = None

    def case_names(self):
        return ["table4"]

    def params(self, name=None, **changes):
        return drum_brake.case(name or self.case, **changes)

    def defaults(self):
        return self.params()

    def simulate(self, p, t_end=None, **options):
        raise AssertionError("never run")

    run = check = checked_run = simulate


def test_a_model_missing_a_member_is_refused_by_name():
    with pytest.raises(
        ProtocolError,
        match=r"model 'partial' does not satisfy the model "
        r"protocol .*no member 'convergence' \(convergence\(p\)",
    ):
        register([_Partial()])
    obj = _Partial()
    obj.convergence = "not a function"
    with pytest.raises(ProtocolError, match="member 'convergence' is not callable"):
        conform(obj)
    assert set(MEMBERS) >= {
        "specs",
        "case_names",
        "static_state",
        "simulate",
        "metric_units",
        "convergence",
        "check",
        "run",
    }


def test_a_metric_without_a_unit_and_a_name_given_twice_are_refused():
    with pytest.raises(ProtocolError, match="the metric.s. peak_force have no unit"):
        replace(drum_brake.MODEL, metrics=("braking_time", "peak_force"))
    with pytest.raises(ProtocolError, match="two models are named 'drum-brake'"):
        register([drum_brake.MODEL, replace(drum_brake.MODEL)])


def test_convergence_compares_the_declared_metrics():
    """A module's ``convergence`` is its model's (:meth:`Model.convergence`): the metrics
    at the default and at tenfold tighter tolerances, on the keys the model declares."""
    c = drum_brake.convergence(drum_brake.case("table4"))
    assert set(c["rel_change"]) == set(drum_brake.MODEL.convergence_keys)
    assert c["default"]["braking_time"] != c["tight"]["braking_time"]  # two runs
    # tenfold tighter tolerances move the results by far less than a percent
    assert 0 <= c["max_rel_change"] < 1e-2


def test_the_cars_convergence_is_declared_too():
    """The car has no convergence function of its own: the protocol's runs it at tenfold
    tighter ``rtol`` (1e-9 against 1e-8)."""
    from brakelab.numeric import car

    c = car.STANDARD.convergence(dict(car.STANDARD.defaults()), method="scipy")
    assert set(c["rel_change"]) <= set(car.STANDARD.convergence_keys)
    assert {"braking_time", "braking_distance"} <= set(c["rel_change"])
    # rtol 1e-8 against 1e-9: the stop and the distance agree far below the 5 % tolerance
    # of paper A's simulated values
    assert c["max_rel_change"] < 1e-4
