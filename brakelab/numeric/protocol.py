"""The model protocol: what every simulation model declares, and the pipeline they share.

A simulation model (:class:`SimulationModel`) is one object that a reader follows from
``brakelab simulate NAME`` (:mod:`brakelab.simulate` lists them) to its solver. It
declares:

- ``name``, ``summary``: its CLI entry (``brakelab simulate NAME``, ``brakelab models``);
- ``specs``: its parameters (name -> :class:`~brakelab.params.ParamSpec`; every parameter
  ``--set`` accepts, the same names as its default parameter set);
- ``case``, ``case_names()``, ``params(name, **changes)``: its cases, read from its data
  file (``case`` the one the CLI starts from); ``defaults()`` is ``params(case)``;
- ``static_state(p)``: the static equilibrium the run starts towards (``None`` for a
  model that has none);
- ``simulate(p, t_end=None, **options)``: the model's own solver (a run with its
  ``metrics``), and ``run(p, t_end)`` the CLI's solve, a :class:`SimResult` of its
  columns and exactly its declared metrics;
- ``metrics`` and ``metric_units``: the metrics ``run`` returns and their SI units (one
  table, :data:`METRIC_UNITS`: a metric's name means one quantity in every model);
- ``convergence(p)``: the metrics at the default and at tenfold tighter tolerances;
- ``check(p)``: the model's own check by physics (``ParameterError``), built from the
  helpers of :mod:`brakelab.validate`.

:class:`Model` is the base every model is an instance of: it holds the pipeline the
models shared (defaults from the case, the CLI's solve, the metrics picked from a run,
convergence, :meth:`Model.checked_run`: validation, budget, plausible metrics, the stop).
:func:`conform` refuses an object that lacks a member, with one line naming it.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from brakelab import validate
from brakelab.errors import NoStopError, ResultError
from brakelab.jsonio import atomic_write_text
from brakelab.numeric.budget import BRAKE_T_MAX, MAX_OUTPUT_ROWS, check_t_end
from brakelab.params import Params, ParamSpec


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

    def write_csv(self, path, max_rows: int | None = None) -> None:
        """Write the columns to ``path`` atomically (:func:`brakelab.jsonio.atomic_write_text`);
        at most ``max_rows`` rows (default :data:`brakelab.numeric.budget.MAX_OUTPUT_ROWS`),
        evenly thinned with the first and the last kept."""
        names = list(self.columns)
        data = np.column_stack([np.asarray(self.columns[n], dtype=float) for n in names])
        limit = max_rows or MAX_OUTPUT_ROWS
        if len(data) > limit:
            data = data[np.unique(np.linspace(0, len(data) - 1, limit).round().astype(int))]
        buf = io.StringIO(newline="")
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(names)
        for row in data:
            w.writerow([f"{x:.10g}" for x in row])
        atomic_write_text(path, buf.getvalue())


#: the SI unit (pint spelling, ``"1"`` a pure number) of every metric a model may declare;
#: a metric that is a dict (``Kd`` per lever or pad) has one unit for all its entries
METRIC_UNITS: dict[str, str] = {
    "braking_time": "s",
    "t_stop": "s",
    "braking_distance": "m",
    "held": "1",
    "period": "s",
    "force_amplitude": "N",
    "speed_amplitude": "m/s",
    "decay_time": "s",
    "T_B_steady": "N*m",
    "Kd": "1",
    "Kd_max": "1",
    "Kd_torque": "1",
    "t_contact": "s",
    "shaft_force_peak": "N",
    "energy_residual": "1",
}

#: metrics that cannot be negative (times, distances, forces, torques, amplitudes) and
#: those that must be positive (dynamic coefficients: a ratio of two friction forces)
NON_NEGATIVE = (
    "braking_time",
    "t_stop",
    "braking_distance",
    "period",
    "force_amplitude",
    "speed_amplitude",
    "decay_time",
    "T_B_steady",
    "shaft_force_peak",
    "t_contact",
)
POSITIVE = ("Kd", "Kd_max", "Kd_torque")
#: the energy audit must close to this [-]: the default runs close to 1e-7 or better
ENERGY_RESIDUAL_MAX = 1e-2


def check_metrics(model: str, metrics: dict) -> dict:
    """``metrics`` if every value is plausible, else ResultError (one line with the reason).

    ``None`` means "does not apply" (e.g. no braking time for a run that did not stop
    within ``t_end``); a number must be finite, of its possible sign, and the energy
    residual within :data:`ENERGY_RESIDUAL_MAX`.
    """

    def bad(name, v, why):
        raise ResultError(
            f"{model}: the result {name} = {v} is not physical ({why}); the "
            "inputs are outside what the model resolves"
        )

    def one(name, v, key):
        if v is None:
            return
        x = float(v)
        if not math.isfinite(x):
            bad(name, v, "not a finite number")
        if key in POSITIVE and x == 0:
            raise ResultError(
                f"{model}: no friction contact during the run ({name} = 0): "
                "the rotor stopped, or --t-end ended, before the first "
                "contact; raise omega or --t-end"
            )
        if key in POSITIVE and not x > 0:
            bad(name, f"{x:.6g}", "a dynamic coefficient is a ratio of forces > 0")
        if key in NON_NEGATIVE and x < 0:
            bad(name, f"{x:.6g}", "it cannot be negative")
        if key == "energy_residual" and abs(x) > ENERGY_RESIDUAL_MAX:
            bad(name, f"{x:.3g}", f"the energy audit does not close to {ENERGY_RESIDUAL_MAX:g}")

    for k, v in metrics.items():
        if isinstance(v, dict):
            for kk, vv in v.items():
                one(f"{k}.{kk}", vv, k)
        elif isinstance(v, bool | str):
            continue
        else:
            one(k, v, k)
    return metrics


@runtime_checkable
class SimulationModel(Protocol):
    """The members every simulation model declares (see the module docstring)."""

    name: str
    summary: str
    specs: Mapping[str, ParamSpec]
    case: str
    metrics: tuple[str, ...]
    static_state: Callable[[Params], dict] | None

    @property
    def metric_units(self) -> Mapping[str, str]: ...
    def case_names(self) -> list[str]: ...
    def params(self, name: str | None = None, **changes) -> Params: ...
    def defaults(self) -> Params: ...
    def simulate(self, p: Params, t_end: float | None = None, **options) -> Any: ...
    def run(self, p: Params, t_end: float | None = None) -> SimResult: ...
    def convergence(self, p: Params, **options) -> dict: ...
    def check(self, p: Params) -> None: ...
    def checked_run(self, p: Params, t_end: float | None = None) -> SimResult: ...


#: the protocol's members, each with what it is (the message of :func:`conform`)
MEMBERS: dict[str, str] = {
    "name": "the CLI name (brakelab simulate NAME)",
    "summary": "one line for brakelab models",
    "specs": "its parameters, name -> ParamSpec",
    "case": "the name of the case the CLI starts from",
    "case_names": "case_names(): the cases of its data file",
    "params": "params(name, **changes): a case's parameters (SI)",
    "defaults": "defaults(): the parameters of its case",
    "static_state": "static_state(p): its static state (None: the model has none)",
    "simulate": "simulate(p, t_end=None, **options): its solver",
    "run": "run(p, t_end): the CLI's solve, a SimResult",
    "metrics": "the names of the metrics run returns",
    "metric_units": "metric -> SI unit",
    "convergence": "convergence(p): the metrics at tenfold tighter tolerances",
    "check": "check(p): its own check by physics",
    "checked_run": "checked_run(p, t_end): check, run, metrics checked",
}
#: members that are data, not called; ``static_state`` may be declared None
_DATA = ("name", "summary", "specs", "case", "metrics", "metric_units")


class ProtocolError(TypeError):
    """An object that does not satisfy the model protocol (a bug in a model, not input)."""


def conform(model) -> SimulationModel:
    """``model`` if it declares every member of the protocol (:data:`MEMBERS`), its
    metrics have a unit in :data:`METRIC_UNITS` and its specs are keyed by their names;
    else :class:`ProtocolError`, one line naming the model and what is missing."""
    who = getattr(model, "name", None) or type(model).__name__
    where = "the model protocol (brakelab.numeric.protocol.SimulationModel)"
    unknown = [k for k in getattr(model, "metrics", ()) if k not in METRIC_UNITS]
    if unknown:
        raise ProtocolError(
            f"model {who!r}: the metric(s) {', '.join(unknown)} have no unit "
            "in brakelab.numeric.protocol.METRIC_UNITS"
        )
    for m, what in MEMBERS.items():
        try:
            v = getattr(model, m)
        except AttributeError:
            raise ProtocolError(
                f"model {who!r} does not satisfy {where}: it has no member {m!r} ({what})"
            ) from None
        if m == "static_state" and v is None:
            continue
        if m not in _DATA and not callable(v):
            raise ProtocolError(
                f"model {who!r} does not satisfy {where}: member {m!r} is not callable ({what})"
            )
    if not isinstance(model.name, str) or not model.name:
        raise ProtocolError(f"model {who!r}: its name must be a non-empty string")
    if not model.specs or any(k != s.name for k, s in model.specs.items()):
        raise ProtocolError(f"model {who!r}: specs must map each parameter's name to its ParamSpec")
    if not model.metrics:
        raise ProtocolError(f"model {who!r}: it declares no metric")
    return model


@dataclass(frozen=True, eq=False)
class Model:
    """A simulation model: what it declares (the fields) and the pipeline the models share.

    Attributes
    ----------
    name, summary : str
        CLI name (``car-standard``) and one line for ``brakelab models``.
    specs : mapping
        ``name -> ParamSpec`` of every parameter ``--set`` accepts.
    case : str
        The case the CLI starts from (``"table4"``: paper B's Table 4 inputs), named in
        the output.
    cases : callable
        ``cases()``: the names of the model's cases (its data file).
    load : callable
        ``load(name, **changes)``: the parameters of case ``name`` (SI).
    solver : callable
        ``solver(p, t_end=None, **options)``: the model's own simulation, a run with
        ``metrics`` (and ``info``).
    metrics : tuple of str
        The metrics :meth:`run` returns, in this order (units in :data:`METRIC_UNITS`).
    columns : callable, optional
        ``columns(run)``: the time series of a run (SI, ``t`` first); None: ``solver``
        returns a :class:`SimResult` itself.
    check : callable, optional
        The model's own check by physics, ``check(p)``: raises
        :class:`~brakelab.errors.ParameterError` for a parameter set that passes each
        value's range but not the model as a whole (None: the ranges are all).
    static_state : callable, optional
        ``static_state(p)``: the static state (None: the model has none).
    prepare : callable, optional
        ``prepare(p)``: the mapping the CLI's solve passes to ``solver`` (None: ``p``).
    options : mapping
        Keyword options of the CLI's solve (``method="LSODA"``).
    tight : mapping
        The options of :meth:`convergence`'s tighter run; ``convergence_keys`` the
        metrics it compares.
    t_max : float
        The longest ``--t-end`` [s].
    """

    name: str
    summary: str
    specs: Mapping[str, ParamSpec]
    case: str
    cases: Callable[[], list[str]]
    load: Callable[..., Params]
    solver: Callable[..., Any]
    metrics: tuple[str, ...]
    columns: Callable[[Any], dict] | None = None
    check_physics: Callable[[Params], None] | None = None
    static_state: Callable[[Params], dict] | None = None
    prepare: Callable[[Params], Mapping] | None = None
    options: Mapping[str, Any] = field(default_factory=dict)
    tight: Mapping[str, Any] = field(default_factory=lambda: {"rtol": 1e-7, "atol_scale": 0.1})
    convergence_keys: tuple[str, ...] = ("braking_time", "T_B_steady", "Kd_max", "Kd_torque")
    t_max: float = BRAKE_T_MAX

    def __post_init__(self):
        conform(self)

    @property
    def metric_units(self) -> dict[str, str]:
        """``metric -> SI unit`` of every metric :meth:`run` returns."""
        return {k: METRIC_UNITS[k] for k in self.metrics}

    def case_names(self) -> list[str]:
        return list(self.cases())

    def params(self, name: str | None = None, **changes) -> Params:
        """The parameters of case ``name`` (default :attr:`case`), SI, with ``changes``."""
        return self.load(self.case if name is None else name, **changes)

    def defaults(self) -> Params:
        """The parameters the CLI starts from (the case :attr:`case`)."""
        return self.params()

    def simulate(self, p, t_end: float | None = None, **options):
        """The model's own solver (:attr:`solver`)."""
        return self.solver(p, t_end=t_end, **options)

    def result(self, run) -> SimResult:
        """A run as the CLI shows it: its columns and the declared :attr:`metrics`."""
        if self.columns is None:
            return run
        return SimResult(
            self.columns(run), {k: run.metrics[k] for k in self.metrics}, dict(run.info)
        )

    def run(self, p: Params, t_end: float | None = None) -> SimResult:
        """The CLI's solve: :attr:`solver` with :attr:`options` on ``prepare(p)``."""
        q = p if self.prepare is None else self.prepare(p)
        return self.result(self.solver(q, t_end=t_end, **self.options))

    def check(self, p) -> None:
        """The model's own check by physics (:func:`brakelab.validate.check`)."""
        validate.check(self.name, p, self.check_physics)

    def convergence(self, p, **options) -> dict:
        """The metrics at the default and at tenfold tighter tolerances (:attr:`tight`),
        the relative change of each of :attr:`convergence_keys` and the largest."""
        a = self.solver(p, **options).metrics
        b = self.solver(p, **{**options, **self.tight}).metrics
        rel = {
            k: abs(a[k] - b[k]) / abs(b[k])
            for k in self.convergence_keys
            if a[k] is not None and b[k]
        }
        return dict(default=a, tight=b, rel_change=rel, max_rel_change=max(rel.values()))

    def checked_run(self, params: Params, t_end: float | None = None) -> SimResult:
        """:meth:`run` after the model's own :meth:`check`, its metrics checked by
        :func:`check_metrics` (the CLI's path: every result shown is plausible); a run
        that does not stop, and the metrics it does not define, as
        :func:`refuse_no_stop` and :func:`mark_undefined` say."""
        check_t_end(t_end, self.t_max)
        self.check(params)
        res = self.run(params, t_end)
        check_metrics(self.name, res.metrics)
        refuse_no_stop(self.name, res, t_end, self.t_max)
        mark_undefined(res, params, t_end)
        return res


#: the metrics of an engagement that need the spring force fully risen, and those that
#: need the stop (see :func:`mark_undefined`)
ENGAGED = ("Kd", "Kd_max", "Kd_torque")
STEADY = ("T_B_steady",)
STOPPED = ("braking_time", "t_stop", "braking_distance")


def _stopped(metrics: Mapping) -> bool:
    return any(metrics.get(k) is not None for k in ("braking_time", "t_stop"))


def refuse_no_stop(model: str, res: SimResult, t_end: float | None, cap: float) -> None:
    """The car and the brakes alike: a run asked to go on until the stop (no
    ``--t-end``) that does not stop is refused (:class:`~brakelab.errors.NoStopError`,
    exit 2: its braking time does not exist); with ``--t-end`` the run is shown up to
    that time and the stop's metrics are n/a with the reason (:func:`mark_undefined`)."""
    if t_end is not None or "braking_time" not in res.metrics or _stopped(res.metrics):
        return
    what = "car" if model.startswith("car") else "brake"
    t = res.columns.get("t")
    last = float(t[-1]) if t is not None and len(t) else cap
    raise NoStopError(
        f"{model}: the {what} does not stop within {last:.4g} s (the span of "
        "a run without --t-end): there is no braking time; raise the braking "
        f"force or torque, or give --t-end (at most {cap:g} s) to see the run"
    )


def mark_undefined(res: SimResult, params: Mapping, t_end: float | None) -> SimResult:
    """Set to ``None`` every metric the run does not define, with the reason in
    ``res.info["undefined"]`` ({metric: reason}; printed as ``n/a (reason)``):

    - ``braking_time``, ``t_stop``, ``braking_distance``: the run ended at ``--t-end``
      before the stop;
    - ``Kd``, ``Kd_max``, ``Kd_torque`` (peak over static friction) and ``T_B_steady``:
      the run ended before the spring force was full (first contact + ``rise_time``;
      at the contact for ``release=step``), so neither the peak nor a steady torque was
      reached; ``T_B_steady`` also when the brake stopped before that instant.
    """
    m = res.metrics
    why: dict = res.info.setdefault("undefined", {})
    t = np.asarray(res.columns.get("t", ()), dtype=float)
    if t.size == 0:
        return res
    t_last = float(t[-1])
    stopped = _stopped(m)
    if not stopped and t_end is not None:
        for k in STOPPED:
            if k in m and m[k] is None:
                what = "car" if "braking_distance" in m else "brake"
                why[k] = f"the {what} had not stopped at --t-end = {t_end:g} s"
    if not any(k in m for k in ENGAGED + STEADY) or "rise_time" not in params:
        return res
    normal = [
        np.asarray(v, dtype=float)
        for k, v in res.columns.items()
        if k.startswith("N_") and np.ndim(v) == 1 and len(v) == t.size
    ]
    on = np.flatnonzero(np.any([n > 0 for n in normal], axis=0)) if normal else []
    if len(on) == 0:
        return res  # no contact: check_metrics has refused the run
    rise = 0.0 if params.get("release") == "step" else float(params["rise_time"])
    t_full = float(t[on[0]]) + rise
    if t_last >= t_full:
        return res
    if stopped:
        reason = (
            f"the brake stopped at {t_last:.4g} s, before the spring force was full "
            f"(first contact + rise_time = {t_full:.4g} s): no steady torque"
        )
        keys = STEADY
    else:
        reason = (
            f"the run ended at {t_last:.4g} s, before the spring force was full "
            f"(first contact + rise_time = {t_full:.4g} s); give --t-end > "
            f"{t_full:.4g} s"
        )
        keys = ENGAGED + STEADY
    for k in keys:
        if k in m:
            m[k] = {kk: None for kk in m[k]} if isinstance(m[k], dict) else None
            why[k] = reason
    return res
