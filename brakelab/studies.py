"""Tolerance studies: Monte Carlo over input tolerances, run serially, on the local cores,
or on a Dask cluster, with the same result for the same seed however it is run.

Reproducibility: all random inputs are drawn up front, in the calling process, from
one ``numpy.random.default_rng(seed)``; each sample is then evaluated by a
deterministic model function. Chunking and scheduling therefore cannot change the
numbers, only the time.

    >>> from brakelab.studies import Tolerance, run_study
    >>> def model(p):
    ...     return {"double": 2 * p["x"]}
    >>> r = run_study(model, [Tolerance("x", 1.0, 0.1)], n=8, seed=1, executor="serial",
    ...               progress=False)
    >>> r.outputs["double"].shape
    (8,)

The TKT-300 tolerance study (:func:`drum_tolerance_study`, ``brakelab study
drum-tolerance``) reads its tolerances from ``data/studies/tkt300_tolerances.toml``
(:func:`load_tolerances`, units checked against the drum model's parameter
specifications) and evaluates :func:`tkt300_model`, one drum-brake simulation per sample.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from brakelab import progress as _progress
from brakelab.data import data_path
from brakelab.errors import DataFileError, ParameterError
from brakelab.jsonio import atomic_write_bytes, atomic_write_text, dumps
from brakelab.output import study_text
from brakelab.params import ParamSpec, convert, option_type, read_toml, read_value
from brakelab.progress import add_arguments

# the imports left inside functions are lazy on purpose: brakelab.cli imports this module
# to build its parser, so the models (numeric/, and numba behind them), scipy.stats,
# matplotlib and dask's distributed load only in the command that runs them

#: samples per task at most: a TKT-300 sample takes ~0.1 s, so a finished task (and the
#: progress bar) moves about once a second
CHUNK_MAX = 8
#: the sample count of ``brakelab study``: at least 3 (a rank correlation needs 3), at
#: most 100,000 (~1 h on two cores at ~0.07 s a sample); a count within these bounds is
#: still refused when its estimated time exceeds STUDY_MAX_SECONDS (on a slow or loaded
#: machine 100,000 may be)
N_MIN, N_MAX = 3, 100_000
#: ``brakelab study`` warns (one line on stderr) when its estimate exceeds this [s], and
#: refuses when it exceeds STUDY_MAX_SECONDS (estimate: the nominal sample's time x n /
#: workers)
STUDY_WARN_SECONDS = 60.0
STUDY_MAX_SECONDS = 4 * 3600.0


@dataclass(frozen=True)
class Tolerance:
    """One uncertain input.

    Parameters
    ----------
    name : str
        The model parameter (its ``--set`` name).
    nominal : float
        Nominal value [SI].
    half_width : float
        Half-width of the uniform distribution, or the standard deviation of the
        normal one [SI].
    dist : {"uniform", "normal"}
    lo, hi : float
        Physical bounds; samples are clipped into them (e.g. a gap stays > 0).
    source : str
        Where the tolerance comes from.
    """

    name: str
    nominal: float
    half_width: float
    dist: str = "uniform"
    lo: float = -math.inf
    hi: float = math.inf
    source: str = ""

    def __post_init__(self):
        if self.dist not in ("uniform", "normal"):
            raise ParameterError(f"{self.name}.dist", self.dist, "", "uniform or normal")
        if not (self.half_width >= 0 and math.isfinite(self.half_width)):
            raise ParameterError(
                f"{self.name}.half_width", self.half_width, "", "must be a finite number >= 0"
            )


def sample(tolerances: Sequence[Tolerance], n: int, seed: int) -> np.ndarray:
    """``n`` x ``len(tolerances)`` input samples, drawn in one go from ``seed``."""
    if n < 1:
        raise ParameterError("n", n, "", "must be >= 1 samples")
    rng = np.random.default_rng(seed)
    cols = []
    for t in tolerances:
        if t.dist == "uniform":
            x = t.nominal + t.half_width * rng.uniform(-1.0, 1.0, n)
        else:
            x = t.nominal + t.half_width * rng.standard_normal(n)
        cols.append(np.clip(x, t.lo, t.hi))
    return np.column_stack(cols) if cols else np.zeros((n, 0))


#: in a worker process of the local pool: where each finished sample is counted (a queue
#: the parent drains for its progress bar), or None
_DONE_QUEUE = None


def _count_into(queue) -> None:
    """Pool initializer: report every finished sample to ``queue``."""
    global _DONE_QUEUE
    _DONE_QUEUE = queue


def _evaluate_chunk(model: Callable, names: Sequence[str], base: Mapping, rows: np.ndarray):
    out = []
    for row in rows:
        p = dict(base)
        p.update(zip(names, (float(v) for v in row), strict=True))
        out.append(model(p))
        if _DONE_QUEUE is not None:
            _DONE_QUEUE.put(1)
    return out


def _drain(queue) -> int:
    """How many samples the workers reported since the last call."""
    k = 0
    while not queue.empty():
        k += queue.get()
    return k


@dataclass
class StudyResult:
    """Inputs, outputs and the sensitivity of each output to each input."""

    names: list
    inputs: np.ndarray
    outputs: dict = field(default_factory=dict)
    seed: int = 0

    def sensitivity(self) -> dict:
        """Spearman rank correlation of every output with every input.

        Returns ``{output: {input: rho}}``; ``nan`` where an input or output does not vary.
        """
        from scipy.stats import rankdata

        res = {}
        for k, y in self.outputs.items():
            ok = np.isfinite(y)  # e.g. a braking time of a run that never stops
            ry = rankdata(y[ok])
            res[k] = {}
            for j, n in enumerate(self.names):
                rx = rankdata(self.inputs[ok, j])
                if ok.sum() < 3 or np.ptp(rx) == 0 or np.ptp(ry) == 0:
                    res[k][n] = float("nan")
                else:
                    res[k][n] = float(np.corrcoef(rx, ry)[0, 1])
        return res

    def most_influential(self) -> dict:
        """``{output: input}`` with the largest |rank correlation|."""
        out = {}
        for k, s in self.sensitivity().items():
            finite = {n: abs(v) for n, v in s.items() if np.isfinite(v)}
            out[k] = max(finite, key=finite.get) if finite else None
        return out

    def summary(self) -> dict:
        """Mean, standard deviation, min, 5 %, 50 %, 95 % quantiles, max of each output.

        Over the finite values only; ``n`` counts them (a run that does not stop has
        no braking time).
        """
        out = {}
        for k, v in self.outputs.items():
            v = v[np.isfinite(v)]
            if v.size == 0:
                out[k] = {"n": 0}
                continue
            q = np.quantile(v, [0.05, 0.5, 0.95])
            out[k] = {
                "n": int(v.size),
                "mean": float(np.mean(v)),
                "std": float(np.std(v, ddof=1)) if v.size > 1 else 0.0,
                "min": float(v.min()),
                "p05": float(q[0]),
                "median": float(q[1]),
                "p95": float(q[2]),
                "max": float(v.max()),
            }
        return out

    def to_dict(self) -> dict:
        """Everything as plain JSON-able data (inputs and outputs as lists)."""
        return {
            "seed": self.seed,
            "n": int(self.inputs.shape[0]),
            "inputs": self.names,
            "samples": {n: self.inputs[:, j].tolist() for j, n in enumerate(self.names)},
            "outputs": {
                k: [None if not np.isfinite(x) else float(x) for x in v]
                for k, v in self.outputs.items()
            },
            "summary": self.summary(),
            "sensitivity": self.sensitivity(),
            "most_influential": self.most_influential(),
        }


def run_study(
    model: Callable[[dict], dict],
    tolerances: Sequence[Tolerance],
    n: int,
    seed: int,
    base: Mapping | None = None,
    executor="local",
    chunk: int | None = None,
    progress: bool | None = None,
) -> StudyResult:
    """Monte Carlo over ``tolerances``: ``n`` samples of ``model(params) -> {name: float}``.

    Parameters
    ----------
    model : callable
        A module-level (picklable) function of a parameter dict returning a dict of
        scalar outputs.
    tolerances : sequence of Tolerance
    n, seed : int
        Number of samples, and the seed that fixes them.
    base : mapping, optional
        The other parameters, passed unchanged to every call.
    executor : "serial", "local", a ``distributed.Client``, or a
        ``concurrent.futures.Executor``
        ``local`` uses a process pool on all local cores.
    chunk : int, optional
        Samples per task (default: about four tasks per worker, at most
        :data:`CHUNK_MAX`, so that the progress moves about once a second).
    progress : bool, optional
        Show a progress bar on stderr; default: as :mod:`brakelab.progress` decides
        (``--progress``, or stderr is a terminal). It counts samples as they finish:
        one by one serially and on the local cores, by chunk on Dask or a given
        Executor; its clock moves every second either way.
    """
    base = dict(base or {})
    names = [t.name for t in tolerances]
    X = sample(tolerances, n, seed)
    workers = os.cpu_count() or 1
    if _is_dask_client(executor):
        workers = max(1, sum(executor.nthreads().values()))
    chunk = chunk or max(1, min(CHUNK_MAX, math.ceil(n / (4 * workers))))
    chunks = [X[i : i + chunk] for i in range(0, n, chunk)]

    bar = _progress.bar(n, "tolerance study", unit="sample", show=progress)
    results: list = []
    try:
        if executor == "serial":
            for row in X:
                results.extend(_evaluate_chunk(model, names, base, row[None, :]))
                bar.update(1)
        elif _is_dask_client(executor):
            from distributed import as_completed

            futs = [
                executor.submit(_evaluate_chunk, model, names, base, c, pure=False) for c in chunks
            ]
            index = {f.key: i for i, f in enumerate(futs)}
            parts: list = [None] * len(futs)
            for f in as_completed(futs):
                parts[index[f.key]] = f.result()
                bar.update(len(parts[index[f.key]]))
            for p in parts:
                results.extend(p)
        else:
            import multiprocessing
            from concurrent.futures import FIRST_COMPLETED, Executor, ProcessPoolExecutor, wait

            own = executor == "local"
            counted = own and _progress.enabled(progress)  # per sample, through a queue
            queue = multiprocessing.SimpleQueue() if counted else None
            ex = (
                ProcessPoolExecutor(
                    max_workers=workers,
                    initializer=_count_into if counted else None,
                    initargs=(queue,) if counted else (),
                )
                if own
                else executor
            )
            if not isinstance(ex, Executor):
                raise ParameterError(
                    "executor", executor, "", "'serial', 'local', a dask Client or an Executor"
                )
            try:
                futs = [ex.submit(_evaluate_chunk, model, names, base, c) for c in chunks]
                pending = set(futs)
                while pending:
                    finished, pending = wait(
                        pending, timeout=_progress.TICK / 4, return_when=FIRST_COMPLETED
                    )
                    if counted:
                        bar.update(_drain(queue))
                    else:
                        bar.update(sum(len(f.result()) for f in finished))
                for f in futs:  # in order: results line up with inputs
                    results.extend(f.result())
                if counted:
                    bar.update(n - bar.n)
            finally:
                if own:
                    ex.shutdown()
                if queue is not None:
                    queue.close()
    finally:  # also when a sample fails
        bar.close()
    if len(results) != n:  # pragma: no cover - a lost task
        raise RuntimeError(f"study: {len(results)} results for {n} samples")
    keys = list(results[0]) if results else []
    outputs = {k: np.array([r[k] for r in results], dtype=float) for k in keys}
    return StudyResult(names, X, outputs, seed)


def _is_dask_client(x) -> bool:
    try:
        from distributed import Client
    except ImportError:  # dask is an optional extra
        return False
    return isinstance(x, Client)


# --- models for studies (module-level, so that worker processes can import them) -----------
def classic_drum_brake(p: Mapping) -> dict:
    """The classic drum-brake relations as a study model.

    Inputs: ``N_1`` shoe force [N], ``mu`` [-], ``R_d`` drum radius [m], ``J``
    [kg*m**2], ``omega`` [rad/s], ``T_R`` [N*m], ``mode``. Outputs: ``T_B`` by
    Eq. (4) of paper B [N*m] and ``t_B`` by Eq. (3) [s].
    """
    from brakelab.numeric import closed_form as cf

    torque = cf.drum_torque(p["mu"], p["N_1"], 2 * p["R_d"])  # Eq. (4)
    return {
        "T_B": torque,
        "t_B": cf.braking_time(
            p["J"], p["omega"], torque, p.get("T_R", 0.0), p.get("mode", "lifting")
        ),
    }


# --- the TKT-300 tolerance study ----------------------------------------------------------
DRUM_TOLERANCES = "studies/tkt300_tolerances.toml"
#: the outputs of :func:`tkt300_model`, with their units
DRUM_OUTPUTS = {
    "Kd_max": "1",
    "Kd_lever1": "1",
    "Kd_lever2": "1",
    "braking_time": "s",
    "T_B_steady": "N*m",
    "T_B_static": "N*m",
}


@dataclass(frozen=True)
class ToleranceSet:
    """A study's tolerances as loaded from a file: the case and the uncertain inputs."""

    model: str
    case: str
    tolerances: tuple
    description: str = ""
    path: str = ""


def load_tolerances(path: str | Path | None = None) -> ToleranceSet:
    """Read a tolerance file (default ``data/studies/tkt300_tolerances.toml``).

    Every ``nominal``, ``half_width``, ``lo``, ``hi`` is a value with its unit, converted
    to SI and checked against the drum model's parameter specification (nominal and
    bounds inside the parameter's range, half-width >= 0 in the same unit); a missing
    source, an unknown parameter or key, or a wrong unit raises ParameterError or
    DataFileError (one line).
    """
    from brakelab.numeric import drum_brake as D

    p = Path(path) if path is not None else data_path(DRUM_TOLERANCES)
    raw = read_toml(p, "tolerance file")
    extra = set(raw) - {"meta", "tolerances"}
    if extra:
        raise DataFileError(
            f"{p}: unknown section(s) {sorted(extra)}; a tolerance file has "
            "[meta] and [tolerances.NAME] tables"
        )
    meta = raw.get("meta", {})
    if not isinstance(meta, dict):
        raise DataFileError(
            f"{p}: 'meta' must be a table [meta] (model, case, description), "
            f"not {type(meta).__name__}"
        )
    if meta.get("model", "drum-brake") != "drum-brake":
        raise DataFileError(
            f"{p}: [meta] model = {meta.get('model')!r}: only 'drum-brake' has a tolerance study"
        )
    case = meta.get("case", "table3")
    if not isinstance(case, str) or case not in D.case_names():
        raise ParameterError("case", case, "", "one of " + ", ".join(D.case_names()), str(p))
    tabs = raw.get("tolerances")
    if not isinstance(tabs, dict) or not tabs:
        raise DataFileError(f"{p}: no [tolerances.NAME] tables")
    tols = []
    for name, t in tabs.items():
        where = f"{p.name} [tolerances.{name}]"
        if not isinstance(t, dict):
            raise DataFileError(
                f"{where}: must be a table with nominal, half_width, source "
                f"(optional dist, lo, hi), not {type(t).__name__} {t!r}"[:300]
            )
        if name not in D.SPECS or D.SPECS[name].choices:
            raise DataFileError(
                f"{where}: '{name}' is not a numeric parameter of the "
                "drum-brake model (see 'brakelab models')"
            )
        extra = set(t) - {"nominal", "half_width", "dist", "lo", "hi", "source"}
        if extra or "nominal" not in t or "half_width" not in t:
            raise DataFileError(
                f"{where}: needs nominal, half_width, source (optional dist, "
                f"lo, hi); got {sorted(t)}"
            )
        if not str(t.get("source", "")).strip():
            raise DataFileError(f"{where}: every tolerance needs its source or assumption")
        spec = D.SPECS[name]
        nominal = read_value(spec, t["nominal"], f"{where}, nominal")[0]
        hw_spec = ParamSpec(f"{name}.half_width", spec.unit, 0.0)
        hw_raw = t["half_width"]
        if isinstance(hw_raw, dict):
            hw = convert(hw_spec, hw_raw.get("value"), hw_raw.get("unit"), f"{where}, half_width")
        else:
            hw = read_value(hw_spec, hw_raw, f"{where}, half_width")[0]
        bounds = {}
        for b, default in (("lo", spec.lo), ("hi", spec.hi)):
            bounds[b] = read_value(spec, t[b], f"{where}, {b}")[0] if b in t else default
        if not bounds["lo"] <= nominal <= bounds["hi"]:
            raise ParameterError(
                f"{name}.lo/hi",
                f"[{bounds['lo']:g}, {bounds['hi']:g}]",
                spec.unit,
                f"lo <= nominal = {nominal:g} <= hi",
                where,
            )
        dist = t.get("dist", "uniform")
        if dist not in ("uniform", "normal"):
            raise ParameterError(f"{name}.dist", repr(dist)[:60], "", "uniform or normal", where)
        tols.append(
            Tolerance(name, nominal, hw, dist, bounds["lo"], bounds["hi"], str(t["source"]))
        )
    return ToleranceSet("drum-brake", case, tuple(tols), str(meta.get("description", "")), str(p))


def tkt300_model(p: Mapping) -> dict:
    """One TKT-300 braking as a study model: ``p`` holds ``case`` and the changed inputs.

    The spring is set once, for the nominal friction coefficient ``mu_set`` (in ``p``;
    default the case's mu): a lining with another ``mu`` then brakes with the torque
    ``T_set mu / mu_set`` [N*m] (the static normal forces do not depend on mu when the
    shoe pins sit on the lever lines, d_f = 0, as in data/tkt300.toml), instead of
    the model's default of re-setting the spring to the torque setting for every mu.

    Outputs: ``Kd_max`` (the larger lever's K_d), ``Kd_lever1`` (magnet lever),
    ``Kd_lever2`` [-]; ``braking_time`` [s] (nan if the drum does not stop);
    ``T_B_steady`` [N*m], the simulated torque averaged late in the braking, and
    ``T_B_static`` [N*m], the static torque of the spring on this lining (see
    :func:`brakelab.numeric.drum_brake.metrics`).
    """
    from brakelab.numeric import drum_brake as D

    changes = {k: v for k, v in p.items() if k not in ("case", "mu_set")}
    c = D.case(p["case"])
    if "mu" in changes:
        changes["T_set"] = c["T_set"] * changes["mu"] / p.get("mu_set", c["mu"])
    m = D.simulate(c.replace(**changes)).metrics
    tb = m["braking_time"]
    return {
        "Kd_max": float(m["Kd_max"]),
        "Kd_lever1": float(m["Kd"]["lever1"]),
        "Kd_lever2": float(m["Kd"]["lever2"]),
        "braking_time": float("nan") if tb is None else float(tb),
        "T_B_steady": float(m["T_B_steady"]),
        "T_B_static": float(m["T_B_static"]),
    }


def _warm_tkt300():
    """Generate the drum model's functions in this process (before forking workers)."""
    from brakelab.numeric import drum_brake as D

    D._generated()
    D._fused()
    return True


def drum_tolerance_study(
    n: int = 200,
    seed: int = 1,
    executor="local",
    tolerances: str | Path | None = None,
    chunk: int | None = None,
    progress: bool | None = None,
    estimate=None,
):
    """Monte Carlo of the TKT-300 over the tolerances of ``tolerances`` (file).

    ``executor``: ``"serial"``, ``"local"`` (process pool on the local cores) or a
    ``distributed.Client``. Returns ``(StudyResult, ToleranceSet, nominal_outputs)``;
    for the same ``n`` and ``seed`` the result is the same bit for bit however it runs.
    ``estimate(seconds, workers)``, if given, is called with the expected run time (the
    nominal sample's time x n / workers) before the samples run; it may raise.
    """
    ts = load_tolerances(tolerances)
    _warm_tkt300()  # forked pool workers inherit the generated functions
    if _is_dask_client(executor):
        executor.run(_warm_tkt300)
    base = {"case": ts.case}
    mu_t = [t for t in ts.tolerances if t.name == "mu"]
    if mu_t:
        base["mu_set"] = mu_t[0].nominal  # the spring is set for the nominal mu
    t0 = time.perf_counter()
    nominal = tkt300_model({**base, **{t.name: t.nominal for t in ts.tolerances}})
    if estimate is not None:
        workers = (
            max(1, sum(executor.nthreads().values()))
            if _is_dask_client(executor)
            else 1
            if executor == "serial"
            else os.cpu_count() or 1
        )
        estimate(n * (time.perf_counter() - t0) / workers, workers)
    r = run_study(
        tkt300_model,
        ts.tolerances,
        n,
        seed,
        base=base,
        executor=executor,
        chunk=chunk,
        progress=progress,
    )
    return r, ts, nominal


def plot_study(result: StudyResult, outputs=("Kd_max", "braking_time"), units=None):
    """Histograms of ``outputs`` and a bar chart of the rank correlations (one Figure)."""
    import matplotlib.pyplot as plt

    units = units or DRUM_OUTPUTS
    sens = result.sensitivity()
    fig, axs = plt.subplots(
        1, len(outputs) + 1, figsize=(4.2 * (len(outputs) + 1), 3.4), layout="constrained"
    )
    for ax, k in zip(axs, outputs, strict=False):
        v = result.outputs[k]
        v = v[np.isfinite(v)]
        ax.hist(v, bins=max(5, min(30, v.size // 8)), color="C0", alpha=0.8)
        u = units.get(k, "")
        ax.set_xlabel(f"{k} [{u}]" if u not in ("", "1") else f"{k} [-]")
        ax.set_ylabel("samples")
        ax.set_title(f"{k}: n = {v.size}", fontsize=9)
    ax = axs[-1]
    names = result.names
    w = 0.8 / len(outputs)
    x = np.arange(len(names))
    for j, k in enumerate(outputs):
        ax.bar(x + (j - (len(outputs) - 1) / 2) * w, [sens[k][nm] for nm in names], w, label=k)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xticks(x, names, rotation=30, fontsize=8)
    ax.set_ylabel("Spearman rank correlation")
    ax.set_ylim(-1, 1)
    ax.legend(fontsize=8)
    ax.set_title("sensitivity", fontsize=9)
    return fig


# --- command line: brakelab study drum-tolerance ----------------------------------------------
STUDIES = {
    "drum-tolerance": "TKT-300 drum brake: Monte Carlo over gap, mu, run-out, ovality "
    "and spring rise time (data/studies/tkt300_tolerances.toml)"
}


def add_parser(sub) -> None:
    """Add the ``study`` subcommand to the ``brakelab`` parser's subparsers ``sub``."""

    s = sub.add_parser(
        "study",
        help="a tolerance study (Monte Carlo), serial, on the local "
        "cores or on a Dask cluster; the same result for the same seed",
    )
    s.add_argument(
        "name", choices=sorted(STUDIES), help="; ".join(f"{k}: {v}" for k, v in STUDIES.items())
    )
    s.add_argument(
        "--n",
        type=option_type("--n", int, N_MIN, N_MAX),
        default=200,
        help=f"number of samples, {N_MIN}..{N_MAX} (default 200), and at most "
        f"~{STUDY_MAX_SECONDS / 3600:g} h of work: the study times the nominal "
        "sample first and refuses an estimate (its time x n / workers) beyond "
        "that, so the largest n allowed depends on the machine and its load",
    )
    s.add_argument(
        "--seed",
        type=option_type("--seed", int, 0, 2**63 - 1),
        default=1,
        help="random seed >= 0 (default 1)",
    )
    s.add_argument(
        "--executor",
        choices=("serial", "local"),
        default="local",
        help="serial, or a process pool on the local cores (default)",
    )
    s.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="run on the Dask cluster of this scheduler (e.g. tcp://10.0.0.5:8786)",
    )
    s.add_argument(
        "--tolerances",
        metavar="FILE",
        default=None,
        help="tolerance file (default data/studies/tkt300_tolerances.toml)",
    )
    s.add_argument("--json", action="store_true", help="print the result as JSON")
    s.add_argument(
        "--out",
        metavar="DIR",
        default=None,
        help="write study.json, samples.csv and study.png/.svg there",
    )

    add_arguments(s)
    s.set_defaults(func=cmd_study)


#: the longest a ``--scheduler`` address may take to answer [s]: the probe of the
#: scheduler's handshake, then the client's own connect (together about 15 s at most)
PROBE_SECONDS = 6.0
CONNECT_SECONDS = 6.0
#: a Dask handshake is a few hundred bytes; more is not a scheduler
HANDSHAKE_MAX_BYTES = 1 << 16


def _connect(address: str):
    """A ``distributed.Client`` of the scheduler at ``address``, or ParameterError (one
    line) within about :data:`PROBE_SECONDS` + :data:`CONNECT_SECONDS`: a TCP address
    is probed first (:func:`probe_scheduler`: a server that is not a Dask scheduler, one
    that never answers, one that closes at once are refused without the client, which
    would wait for an answer without a bound or read a web page's first bytes as a frame
    length)."""

    def refuse(why: str):
        return ParameterError(
            "--scheduler",
            address,
            "",
            f"a reachable Dask scheduler address such as tcp://127.0.0.1:8786 ({why})",
        )

    try:
        from distributed import Client
    except ImportError:
        raise ParameterError(
            "--scheduler", address, "", "needs dask[distributed] (pip install 'brakelab[cluster]')"
        ) from None
    why = probe_scheduler(address)
    if why is not None:
        raise refuse(why)
    try:
        return Client(address, timeout=f"{CONNECT_SECONDS:g}s")
    except Exception as e:  # noqa: BLE001 - whatever the address answers: one line
        msg = " ".join(str(e).split())[:160] or type(e).__name__
        raise refuse(msg) from None


def _host_port(address: str):
    """``(host, port)`` of a TCP scheduler address (``tcp://host:port``, ``host:port``,
    ``[::1]:port``), or None for another scheme (tls://, ws://, inproc://...)."""
    scheme, sep, rest = address.strip().partition("://")
    if not sep:
        scheme, rest = "tcp", address.strip()
    if scheme != "tcp":
        return None
    rest = rest.rstrip("/")
    if rest.startswith("["):
        host, _, port = rest[1:].partition("]")
        port = port.lstrip(":")
    else:
        host, _, port = rest.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        return ("", 0)
    return host, int(port)


class _Closed(Exception):
    """The server closed the connection before its handshake was read."""


def probe_scheduler(address: str, seconds: float = PROBE_SECONDS) -> str | None:
    """Why ``address`` is not a Dask scheduler, or None if it answers like one.

    A Dask server writes its handshake as soon as a connection is accepted: an 8-byte
    length, then that many bytes that unpack to a mapping with ``pickle-protocol``.
    Everything here is bounded by ``seconds`` in all (connect and every read); nothing
    is sent. Addresses of other schemes are left to the client (None)."""
    import socket
    import struct
    import time

    hp = _host_port(address)
    if hp is None:
        return None
    host, port = hp
    if not host:
        return "expected HOST:PORT with a port 1..65535"
    deadline = time.monotonic() + seconds

    def left() -> float:
        r = deadline - time.monotonic()
        if r <= 0:
            raise TimeoutError
        return r

    def read(sock, n: int) -> bytes:
        buf = b""
        while len(buf) < n:
            sock.settimeout(left())
            chunk = sock.recv(n - len(buf))
            if not chunk:
                raise _Closed
            buf += chunk
        return buf

    try:
        with socket.create_connection((host, port), timeout=left()) as sock:
            (size,) = struct.unpack("<Q", read(sock, 8))
            if not 0 < size <= HANDSHAKE_MAX_BYTES:
                return (
                    f"the server at {host}:{port} answered, but not with a Dask "
                    "handshake: not a Dask scheduler"
                )
            body = read(sock, size)
    except TimeoutError:
        return f"no answer from {host}:{port} within {seconds:g} s: a Dask scheduler greets at once"
    except ConnectionRefusedError:
        return f"nothing listens at {host}:{port} (connection refused)"
    except (_Closed, ConnectionError):
        return (
            f"the server at {host}:{port} closed the connection without a Dask "
            "handshake: not a Dask scheduler"
        )
    except (OSError, UnicodeError, ValueError) as e:
        return " ".join(str(e).split())[:160] or type(e).__name__
    try:
        from distributed.protocol.core import loads
        from distributed.protocol.utils import unpack_frames

        frames, rest = unpack_frames(body, partial=True)
        info = loads(frames) if not rest else None
    except Exception:  # noqa: BLE001 - bytes that are not Dask frames
        info = None
    if not (isinstance(info, dict) and "pickle-protocol" in info):
        return (
            f"the server at {host}:{port} answered, but not with a Dask handshake: "
            "not a Dask scheduler"
        )
    return None


def cmd_study(a) -> int:
    import json
    import sys

    if not N_MIN <= a.n <= N_MAX:
        raise ParameterError("--n", a.n, "", f"must be {N_MIN} <= --n <= {N_MAX} samples")

    def estimate(seconds, workers):
        if seconds > STUDY_MAX_SECONDS:
            raise ParameterError(
                "--n",
                a.n,
                "",
                f"at most ~{STUDY_MAX_SECONDS / 3600:.3g} h of "
                f"work: {a.n} samples would take ~{seconds / 3600:.2g} h on "
                f"{workers} worker(s); use fewer samples or a cluster",
            )
        if seconds > STUDY_WARN_SECONDS:
            print(
                f"brakelab: study: {a.n} samples will take about {seconds / 60:.2g} min on "
                f"{workers} worker(s)",
                file=sys.stderr,
                flush=True,
            )

    client = _connect(a.scheduler) if a.scheduler else None
    try:
        r, ts, nominal = drum_tolerance_study(
            a.n, a.seed, client or a.executor, a.tolerances, progress=a.progress, estimate=estimate
        )
        where = f"dask {a.scheduler}" if client else a.executor
    finally:
        if client is not None:
            client.close()
    doc = {
        "study": a.name,
        "case": ts.case,
        "executor": where,
        "tolerances": [
            {
                "name": t.name,
                "nominal": t.nominal,
                "half_width": t.half_width,
                "dist": t.dist,
                "lo": t.lo,
                "hi": t.hi,
                "source": t.source,
            }
            for t in ts.tolerances
        ],
        "units": {**DRUM_OUTPUTS, **_input_units(ts)},
        "nominal": nominal,
        **r.to_dict(),
    }
    if a.out:
        _write_outputs(Path(a.out), doc, r, where)
    if a.json:
        print(_json({k: v for k, v in doc.items() if k not in ("samples", "outputs")}))
        return 0

    print(
        study_text(
            doc,
            a.name,
            where,
            ("Kd_max", "braking_time", "T_B_steady", "T_B_static"),
            _input_units(ts),
        )
    )
    if a.out:
        print(f"wrote {Path(a.out) / 'study.json'}, samples.csv, study.png/.svg")
    sys.stdout.flush()
    del json
    return 0


def _input_units(ts: ToleranceSet) -> dict:
    """The SI unit of each uncertain input of ``ts`` (the drum model's specifications)."""
    from brakelab.numeric import drum_brake as D

    return {
        t.name: ("1" if D.SPECS[t.name].dimensionless else D.SPECS[t.name].unit)
        for t in ts.tolerances
    }


def _most(sens: dict, most: dict, k: str) -> str:
    """``"input (+0.83)"``, or ``"none (no variation)"`` when nothing correlates."""
    m = most.get(k)
    return f"{m} ({sens[k][m]:+.2f})" if m is not None else "none (no variation)"


def _write_outputs(out: Path, doc: dict, r, where: str) -> None:
    """study.json, samples.csv, study.png/.svg and summary.txt in ``out``, each written
    atomically (:func:`brakelab.jsonio.atomic_write_bytes`)."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise DataFileError(f"--out {out}: cannot write there ({e.strerror})") from None
    atomic_write_text(out / "study.json", _json(doc) + "\n")
    cols = r.names + list(r.outputs)
    rows = np.column_stack([r.inputs] + [r.outputs[k] for k in r.outputs])
    buf = io.StringIO()
    np.savetxt(buf, rows, delimiter=",", header=",".join(cols), comments="", fmt="%.17g")
    atomic_write_text(out / "samples.csv", buf.getvalue())
    plt.rcParams["svg.hashsalt"] = "brakelab"  # stable SVG ids
    fig = plot_study(r)
    try:
        for ext, kw in (("png", {"dpi": 110}), ("svg", {"metadata": {"Date": None}})):
            b = io.BytesIO()
            fig.savefig(b, format=ext, **kw)
            atomic_write_bytes(out / f"study.{ext}", b.getvalue())
    finally:
        plt.close(fig)
    atomic_write_text(out / "summary.txt", summary_table(doc, where))


def summary_table(doc: dict, where: str) -> str:
    """The study's result as a Markdown table (also plain-text readable)."""
    s, sens, most, nom = doc["summary"], doc["sensitivity"], doc["most_influential"], doc["nominal"]
    L = [
        f"{doc['n']} samples, seed {doc['seed']}, case {doc['case']}, run {where}.",
        "",
        "| output | nominal | mean | std | 5 % | 95 % | most influential (rank corr.) |",
        "|---|---|---|---|---|---|---|",
    ]
    for k, u in DRUM_OUTPUTS.items():
        if s[k].get("n", 0) == 0:
            continue
        unit = "" if u in ("", "1") else f" [{u}]"
        L.append(
            f"| {k}{unit} | {nom[k]:.4g} | {s[k]['mean']:.4g} | {s[k]['std']:.3g} | "
            f"{s[k]['p05']:.4g} | {s[k]['p95']:.4g} | {_most(sens, most, k)} |"
        )
    L += [
        "",
        "Rank correlation of each output with each input:",
        "",
        "| output | " + " | ".join(doc["inputs"]) + " |",
        "|---|" + "---|" * len(doc["inputs"]),
    ]
    for k in DRUM_OUTPUTS:
        L.append(f"| {k} | " + " | ".join(f"{sens[k][n]:+.2f}" for n in doc["inputs"]) + " |")
    L += ["", "Tolerances:", ""]
    for t in doc["tolerances"]:
        L.append(
            f"- `{t['name']}`: {t['nominal']:.4g} +- {t['half_width']:.3g} (SI, "
            f"{t['dist']}); {t['source']}"
        )
    return "\n".join(L) + "\n"


def _json(obj) -> str:

    return dumps(obj, indent=1)
