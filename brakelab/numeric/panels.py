"""What the drum and disc brakes' slider panels run, on the model floor.

A panel is a case of a brake's parameter file moved by a few sliders. This module is
the one place that says which: the ``[panel]`` table of ``data/tkt300.toml`` and
``data/sime45k.toml`` names the case the sliders start from and each slider's range,
step and unit (:func:`sliders`; the start values are the case's own, so the panel
starts at the paper's values and changes with the data file); :class:`PanelModel`
objects name the models a panel can run (:data:`TWO_LEVER`, :data:`MULTIBODY`,
:data:`DISC`); :func:`drum_run` and :func:`disc_run` are the scenario the sliders run,
called by the widgets (:mod:`brakelab.widgets.brakes`) and by the book's precomputed
frames (:mod:`brakelab.frames`) alike. Inputs here are SI; a slider's value in its own
unit goes through :meth:`Slider.si` (:func:`brakelab.units.to_unit`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from types import ModuleType

from brakelab.data import load
from brakelab.errors import DataFileError, ParameterError
from brakelab.numeric import disc_brake, drum_brake, drum_brake_mbs
from brakelab.units import to_unit


@dataclass(frozen=True)
class PanelModel:
    """A model a panel runs: ``label`` (what its button shows), the numeric ``module``
    (with ``case(name, **changes)``, ``simulate(p, t_end=)`` and ``SPECS``), the
    parameter file ``data`` whose ``[panel]`` table sets the sliders, and
    ``thruster_step``: the thruster is released by a STEP over the piston's descent
    (paper B's reading) in a model whose magnet is an armature body."""

    label: str
    module: ModuleType
    data: str
    thruster_step: bool = False

    def case(self, **changes):
        """The panel's case of this model (SI) with ``changes`` (SI)."""
        return self.module.case(panel_case(self.data), **changes)

    def simulate(self, p, t_end: float | None = None):
        return self.module.simulate(p, t_end=t_end)


#: the TKT-300 as two rigid levers (the teaching model, :mod:`brakelab.numeric.drum_brake`)
TWO_LEVER = PanelModel("two-lever", drum_brake, "tkt300.toml")
#: the TKT-300 with paper B's elements (:mod:`brakelab.numeric.drum_brake_mbs`)
MULTIBODY = PanelModel("multibody", drum_brake_mbs, "tkt300.toml", thruster_step=True)
#: the drum panel's models, in the order of its buttons
DRUM_MODELS = (TWO_LEVER, MULTIBODY)
#: the SIME 45K caliper disc brake (:mod:`brakelab.numeric.disc_brake`)
DISC = PanelModel("SIME 45K", disc_brake, "sime45k.toml")


def drum_model(model) -> PanelModel:
    """A drum :class:`PanelModel`, given as itself or by its label."""
    if isinstance(model, PanelModel):
        return model
    for m in DRUM_MODELS:
        if m.label == model:
            return m
    raise ParameterError("model", model, "", " or ".join(m.label for m in DRUM_MODELS))


@dataclass(frozen=True)
class Slider:
    """One slider of a panel: the parameter ``name``, its ``label`` and ``unit`` (as the
    slider shows it), ``lo``, ``hi``, ``step`` and ``start`` in that unit, and ``si_unit``,
    the unit of the model's parameter."""

    name: str
    label: str
    unit: str
    lo: float
    hi: float
    step: float
    start: float
    si_unit: str

    def si(self, value: float) -> float:
        """A value of this slider (in :attr:`unit`) in the model's unit."""
        return to_unit(value, self.unit or "1", self.si_unit or "1")

    @property
    def description(self) -> str:
        """``"shoe gap λ [mm]"``: the label and its unit, as every panel writes them."""
        from brakelab.output import unit_text

        u = unit_text(self.unit) if self.unit not in ("", "1") else "–"
        return f"{self.label} [{u}]"


def panel_case(data: str) -> str:
    """The case named in the ``[panel]`` table of ``data`` (e.g. ``"fig12_case3"``)."""
    return _panel_table(data)["case"]


def _panel_table(data: str) -> dict:
    table = load(data).get("panel")
    if not isinstance(table, dict) or "case" not in table:
        raise DataFileError(f"{data}: no [panel] table with its 'case'")
    return table


@functools.cache
def sliders(model: PanelModel) -> dict[str, Slider]:
    """The sliders of ``model``'s panel, by parameter name (see the module docstring).

    Each start value is the panel case's value in the slider's unit; the range must hold
    it and the step put it on the grid (a slider snaps its value to ``lo + k step``), or
    the data file is wrong (DataFileError).
    """
    table = _panel_table(model.data)
    p = model.case()
    out = {}
    for name, s in table.items():
        if name == "case":
            continue
        spec = model.module.SPECS[name]
        start = to_unit(p[name], spec.unit or "1", s["unit"] or "1")
        start = float(f"{start:.12g}")
        k = (start - s["min"]) / s["step"]
        if not s["min"] <= start <= s["max"] or not math.isclose(k, round(k), abs_tol=1e-6):
            raise DataFileError(
                f"{model.data} [panel] {name}: the start {start:g} {s['unit']} (case "
                f"{table['case']}) is not on the slider's grid {s['min']:g} to {s['max']:g} "
                f"step {s['step']:g}"
            )
        out[name] = Slider(
            name,
            s["label"],
            s["unit"],
            float(s["min"]),
            float(s["max"]),
            float(s["step"]),
            start,
            spec.unit,
        )
    return out


def drum_run(model=TWO_LEVER, t_end: float | None = None, **inputs):
    """The drum panel's run: its case (``data/tkt300.toml`` [panel]) with ``inputs`` (SI:
    ``gap`` [m], ``rise_time`` [s], ``mu``, ``runout`` [m], ``ovality`` [m], ``J``
    [kg*m**2], ``T_R`` [N*m], ``actuator``), simulated by ``model`` (a
    :class:`PanelModel` or its label)."""
    m = drum_model(model)
    if m.thruster_step and inputs.get("actuator", "magnet") != "magnet":
        inputs["release"] = "step"
    return m.simulate(m.case(**inputs), t_end=t_end)


def disc_run(t_end: float | None = None, **inputs):
    """The disc panel's run: its case (``data/sime45k.toml`` [panel]) with ``inputs`` (SI:
    ``gap`` [m], ``mu``, ``runout`` [m], ``J`` [kg*m**2], ``T_R`` [N*m], ``arrangement``
    of Fig. 13)."""
    return DISC.simulate(DISC.case(**inputs), t_end=t_end)
