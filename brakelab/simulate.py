"""The registry of simulation models behind ``brakelab simulate NAME``.

A model module (e.g. :mod:`brakelab.numeric.car`) builds :class:`Model` objects
and lists them in a module-level ``MODELS``; its name goes into
:data:`PROVIDERS`. The CLI does the rest generically: default parameters from the
model's data file, ``--params FILE``, ``--set NAME=VALUE``, ``--t-end``, ``--csv``,
``--json``.
"""

from __future__ import annotations

import csv
import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from brakelab.params import Params, ParamSpec

#: modules that define simulation models (each has a list ``MODELS``)
PROVIDERS: list[str] = ["brakelab.numeric.car", "brakelab.numeric.drum_brake",
                         "brakelab.numeric.drum_brake_mbs", "brakelab.numeric.disc_brake"]


@dataclass
class SimResult:
    """What one simulation gives.

    Attributes
    ----------
    columns : dict
        Ordered ``name -> 1-D array`` (SI units), the first being ``t``; the CSV
        header is the keys in order.
    metrics : dict
        Scalar results (SI; ``None`` where a metric does not apply).
    """

    columns: dict
    metrics: dict
    info: dict = field(default_factory=dict)

    def write_csv(self, path) -> None:
        names = list(self.columns)
        data = np.column_stack([np.asarray(self.columns[n], dtype=float) for n in names])
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(names)
            for row in data:
                w.writerow([f"{x:.10g}" for x in row])


@dataclass
class Model:
    """A simulation model for the CLI.

    Attributes
    ----------
    name : str
        CLI name (``car-standard``).
    summary : str
        One line for ``--help``.
    specs : mapping
        ``name -> ParamSpec`` of every parameter ``--set`` accepts.
    defaults : callable
        Returns the default :class:`~brakelab.params.Params` (from ``data/``).
    run : callable
        ``run(params, t_end) -> SimResult``; ``t_end`` may be ``None``.
    """

    name: str
    summary: str
    specs: Mapping[str, ParamSpec]
    defaults: Callable[[], Params]
    run: Callable[[Params, float | None], SimResult]


def models() -> dict[str, Model]:
    """All models of all providers, by name."""
    out: dict[str, Model] = {}
    for mod in PROVIDERS:
        for m in importlib.import_module(mod).MODELS:
            out[m.name] = m
    return out
