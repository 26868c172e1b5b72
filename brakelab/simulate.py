"""The simulation models behind ``brakelab simulate NAME``, as objects.

Each model module builds its :class:`~brakelab.numeric.protocol.Model` objects (the
one declared model protocol, :mod:`brakelab.numeric.protocol`) and lists them in its
``MODELS``; :data:`MODELS` here gathers them by import, so a reader follows from a
name on the command line to the model's solver by objects. The CLI does the rest
generically: default parameters from the model's case, ``--params FILE``, ``--set
NAME=VALUE``, ``--t-end``, ``--csv``, ``--json``.

:class:`Model`, :class:`SimResult`, :func:`check_metrics`, :func:`refuse_no_stop` and
:func:`mark_undefined` are the protocol's, named here too.
"""

from __future__ import annotations

from brakelab.numeric import car, disc_brake, disc_brake_mbs, drum_brake, drum_brake_mbs
from brakelab.numeric.protocol import (  # noqa: F401 - the names this module always gave
    ENERGY_RESIDUAL_MAX,
    NON_NEGATIVE,
    POSITIVE,
    Model,
    ProtocolError,
    SimResult,
    SimulationModel,
    check_metrics,
    conform,
    mark_undefined,
    refuse_no_stop,
)

#: every simulation model, in the order of their modules
MODELS: tuple[SimulationModel, ...] = (
    *car.MODELS,
    *drum_brake.MODELS,
    *drum_brake_mbs.MODELS,
    *disc_brake.MODELS,
    *disc_brake_mbs.MODELS,
)


def register(models) -> dict[str, SimulationModel]:
    """``models`` by name, each checked against the protocol (:func:`conform`); a model
    that lacks a member, or a name given twice, is refused (:class:`ProtocolError`)."""
    out: dict[str, SimulationModel] = {}
    for m in models:
        conform(m)
        if m.name in out:
            raise ProtocolError(f"two models are named {m.name!r}")
        out[m.name] = m
    return out


def models() -> dict[str, SimulationModel]:
    """All models, by name (:data:`MODELS`, checked by :func:`register`)."""
    return register(MODELS)
