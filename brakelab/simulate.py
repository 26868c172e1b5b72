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
import io
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from brakelab import validate
from brakelab.errors import ResultError
from brakelab.jsonio import atomic_write_text
from brakelab.numeric.budget import BRAKE_T_MAX, CAR_T_MAX, MAX_OUTPUT_ROWS, check_t_end
from brakelab.params import Params, ParamSpec

#: modules that define simulation models (each has a list ``MODELS``)
PROVIDERS: list[str] = ["brakelab.numeric.car", "brakelab.numeric.drum_brake",
                         "brakelab.numeric.drum_brake_mbs", "brakelab.numeric.disc_brake",
                         "brakelab.numeric.disc_brake_mbs"]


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


#: metrics that cannot be negative (times, distances, forces, torques, amplitudes) and
#: those that must be positive (dynamic coefficients: a ratio of two friction forces)
NON_NEGATIVE = ("braking_time", "t_stop", "braking_distance", "period", "force_amplitude",
                "speed_amplitude", "decay_time", "T_B_steady", "shaft_force_peak",
                "t_contact")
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
        raise ResultError(f"{model}: the result {name} = {v} is not physical ({why}); the "
                          "inputs are outside what the model resolves")

    def one(name, v, key):
        if v is None:
            return
        x = float(v)
        if not math.isfinite(x):
            bad(name, v, "not a finite number")
        if key in POSITIVE and x == 0:
            raise ResultError(f"{model}: no friction contact during the run ({name} = 0): "
                              "the rotor stopped, or --t-end ended, before the first "
                              "contact; raise omega or --t-end")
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
    metric_units : mapping
        ``metric -> SI unit`` (pint spelling, ``"1"`` for a pure number) of every
        metric ``run`` returns; a metric that is a dict (``Kd`` per lever) has one unit
        for all its entries. ``brakelab simulate`` prints and ``--json`` gives them.
    case : str
        What the defaults are (``"table4"``: paper B's Table 4 inputs), named in the
        output.
    check : callable, optional
        The model's own check by physics, ``check(params)``: raises
        :class:`~brakelab.errors.ParameterError` for a parameter set that passes each
        value's range but not the model as a whole (built from the helpers of
        :mod:`brakelab.validate`; None: the ranges are all).
    """

    name: str
    summary: str
    specs: Mapping[str, ParamSpec]
    defaults: Callable[[], Params]
    run: Callable[[Params, float | None], SimResult]
    metric_units: Mapping[str, str] = field(default_factory=dict)
    case: str = ""
    check: Callable[[Params], None] | None = None

    def checked_run(self, params: Params, t_end: float | None = None) -> SimResult:
        """:attr:`run` after the model's own :attr:`check` (:func:`brakelab.validate.check`),
        its metrics checked by :func:`check_metrics` (the CLI's path: every result shown
        is plausible); a run that does not stop, and the metrics it does not define, as
        :func:`refuse_no_stop` and :func:`mark_undefined` say."""
        cap = CAR_T_MAX if self.name.startswith("car") else BRAKE_T_MAX
        check_t_end(t_end, cap)
        validate.check(self.name, params, self.check)
        res = self.run(params, t_end)
        check_metrics(self.name, res.metrics)
        refuse_no_stop(self.name, res, t_end, cap)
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
    from brakelab.errors import NoStopError

    if t_end is not None or "braking_time" not in res.metrics or _stopped(res.metrics):
        return
    what = "car" if model.startswith("car") else "brake"
    t = res.columns.get("t")
    last = float(t[-1]) if t is not None and len(t) else cap
    raise NoStopError(f"{model}: the {what} does not stop within {last:.4g} s (the span of "
                      "a run without --t-end): there is no braking time; raise the braking "
                      f"force or torque, or give --t-end (at most {cap:g} s) to see the run")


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
    normal = [np.asarray(v, dtype=float) for k, v in res.columns.items()
              if k.startswith("N_") and np.ndim(v) == 1 and len(v) == t.size]
    on = np.flatnonzero(np.any([n > 0 for n in normal], axis=0)) if normal else []
    if len(on) == 0:
        return res                 # no contact: check_metrics has refused the run
    rise = 0.0 if params.get("release") == "step" else float(params["rise_time"])
    t_full = float(t[on[0]]) + rise
    if t_last >= t_full:
        return res
    if stopped:
        reason = (f"the brake stopped at {t_last:.4g} s, before the spring force was full "
                  f"(first contact + rise_time = {t_full:.4g} s): no steady torque")
        keys = STEADY
    else:
        reason = (f"the run ended at {t_last:.4g} s, before the spring force was full "
                  f"(first contact + rise_time = {t_full:.4g} s); give --t-end > "
                  f"{t_full:.4g} s")
        keys = ENGAGED + STEADY
    for k in keys:
        if k in m:
            m[k] = {kk: None for kk in m[k]} if isinstance(m[k], dict) else None
            why[k] = reason
    return res


def models() -> dict[str, Model]:
    """All models of all providers, by name."""
    out: dict[str, Model] = {}
    for mod in PROVIDERS:
        for m in importlib.import_module(mod).MODELS:
            out[m.name] = m
    return out
