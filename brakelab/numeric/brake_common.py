"""What paper B's two multibody models share.

- the operating inputs the paper states next to each figure (J, omega, mu, T_R, gap,
  run-out, rise time, torque setting) and the contact, spring and solver parameters of
  its sec. 3.3, as :class:`~brakelab.params.ParamSpec` lists;
- :class:`CaseFile`: a brake's parameter file, one ``[brake]`` table and the
  ``[cases.NAME]`` tables of the operating inputs, loaded and unit-checked;
  :func:`layered_case`: a multibody model's case over the simpler model's.
"""

from __future__ import annotations

import functools

import numpy as np

from brakelab.data import load
from brakelab.errors import ParameterError, SolverError
from brakelab.numeric import compiled
from brakelab.params import Params, ParamSpec, load_table

#: inputs every case must state
CASE_REQUIRED = ("J", "omega", "T_R", "gap", "mu", "T_set")


def operating_specs(rotor: str, surface: str) -> list[ParamSpec]:
    """Specs of the operating inputs; ``rotor`` is "drum"/"disc", ``surface`` "lining"/"pad"."""
    return [
        ParamSpec(
            "J", "kg*m**2", 0.05, 1e3, description=f"reduced moment of inertia at the {rotor} shaft"
        ),
        ParamSpec(
            "omega",
            "rad/s",
            0,
            300,
            lo_open=True,
            description=f"{rotor} speed when the brake is applied",
        ),
        ParamSpec("mu", "1", 0.05, 1.0, description=f"coefficient of friction {surface}/{rotor}"),
        ParamSpec("T_R", "N*m", -5e3, 5e3, description="reaction torque: + lifting, - lowering"),
        ParamSpec(
            "gap",
            "m",
            0,
            0.005,
            lo_open=True,
            description=f"gap lambda between {surface} and {rotor}",
        ),
        ParamSpec(
            "runout", "m", 0, 0.002, description=f"radial run-out of the {rotor} (axis offset)"
        ),
    ]


def contact_specs() -> list[ParamSpec]:
    """Spring, contact (Eq. 17), gravity and friction-regularisation parameters (sec. 3.3)."""
    return [
        ParamSpec("k_s", "N/m", 0, 1e8, description="spring stiffness"),
        ParamSpec(
            "k",
            "N/m**1.5",
            1,
            1e13,
            description="contact stiffness, Eq. (17), in N/m**n",
            unit_follows=("n", "N/m**{}"),
        ),
        ParamSpec("n", "1", 1, 3, description="contact exponent, Eq. (17)"),
        ParamSpec("d_max", "N*s/m", 0, 1e6, description="maximum contact damping, Eq. (17)"),
        ParamSpec("p_max", "m", 1e-7, 0.01, description="penetration of full damping, Eq. (17)"),
        ParamSpec("g", "m/s**2", 0, 20, description="gravity"),
        ParamSpec("v_eps", "m/s", 1e-6, 0.1, description="friction regularisation speed"),
        ParamSpec("phi_e", "rad", -10, 10, description="angle of the run-out at t = 0"),
    ]


def spec_table(*groups) -> dict[str, ParamSpec]:
    """One ``name -> ParamSpec`` dict from lists of specs (a name may appear once)."""
    out: dict[str, ParamSpec] = {}
    for group in groups:
        for s in group:
            if s.name in out:
                raise ValueError(f"parameter {s.name} specified twice")
            out[s.name] = s
    return out


class CaseFile:
    """A brake's parameter file: ``[brake]`` and ``[cases.NAME]``, checked against ``specs``.

    ``defaults`` fill the inputs a case may leave out (their source reads ``default``).
    """

    def __init__(self, data: str, specs: dict[str, ParamSpec], defaults: dict):
        self.data, self.specs, self.defaults = data, specs, dict(defaults)
        self._case = functools.cache(self._load_case)

    def brake_params(self) -> Params:
        """The ``[brake]`` table (SI)."""
        return load_table(load(self.data)["brake"], self.specs, f"{self.data} [brake]")

    def case_names(self) -> list[str]:
        return list(load(self.data)["cases"])

    def _load_case(self, name: str) -> Params:
        raw = load(self.data)
        if name not in raw["cases"]:
            raise ParameterError("case", name, "", "one of " + ", ".join(raw["cases"]))
        b = self.brake_params()
        c = load_table(
            raw["cases"][name], self.specs, f"{self.data} [cases.{name}]", required=CASE_REQUIRED
        )
        return Params(
            {**self.defaults, **b.values, **c.values},
            {**{k: "default" for k in self.defaults}, **b.sources, **c.sources},
            {**b.given, **c.given},
        )

    def case(self, name: str, **changes) -> Params:
        """The parameters of case ``name`` (SI), with ``changes`` applied."""
        p = self._case(name)
        return p.replace(**changes) if changes else p


def layered_case(
    base: Params, table: Params, defaults: dict, specs, model: str, **changes
) -> Params:
    """A multibody model's case: ``defaults`` (its switches), then ``base`` (the same case
    of the simpler model), then ``table`` (its own table of the data file), then
    ``changes`` (SI), each of which must be one of ``specs`` (ParameterError naming
    ``model``); every value keeps its source."""
    p = Params(
        {**defaults, **base.values, **table.values},
        {**{k: "default" for k in defaults}, **base.sources, **table.sources},
        {**base.given, **table.given},
    )
    for k, v in changes.items():
        if k not in specs:
            raise ParameterError(k, v, "", f"a parameter of the {model} model")
    return p.replace(**changes) if changes else p


#: the metrics of the CLI's rigid-lever brakes (``drum-brake``, ``disc-brake``) and of
#: the multibody ones (``drum-brake-mbs``, ``disc-brake-mbs``); units in
#: :data:`brakelab.numeric.protocol.METRIC_UNITS`
RIGID_METRICS = (
    "braking_time",
    "T_B_steady",
    "Kd",
    "Kd_max",
    "shaft_force_peak",
    "energy_residual",
)
MULTIBODY_METRICS = (
    "braking_time",
    "t_stop",
    "held",
    "T_B_steady",
    "Kd",
    "Kd_max",
    "Kd_torque",
    "t_contact",
    "energy_residual",
)
#: what a multibody brake's convergence compares (the first contact too: the armature's
#: flight sets it)
MULTIBODY_CONVERGENCE = ("braking_time", "T_B_steady", "Kd_max", "Kd_torque", "t_contact")


def run_columns(t, phi, omega, T_B, N, F_f, sides=("1", "2"), **more) -> dict:
    """The CLI's time series of a brake's run (SI, :meth:`brakelab.numeric.protocol.Model.run`):
    ``t`` [s], the rotor's ``phi`` [rad] and ``omega`` [rad/s], ``T_B`` [N*m], then each
    side's normal and friction force ``N_<side>``, ``F_<side>`` [N] (rows of ``N``,
    ``F_f``), then ``more``."""
    out = dict(t=t, phi=phi, omega=omega, T_B=T_B)
    for i, s in enumerate(sides):
        out[f"N_{s}"], out[f"F_{s}"] = N[i], F_f[i]
    return {**out, **more}


def hermite(th: float, h: float, y0, f0, y1, f1):
    """The cubic Hermite interpolant of one interval at ``th`` in [0, 1]: ends ``y0``,
    ``y1``, derivatives ``f0``, ``f1``, length ``h`` [s]."""
    h00 = (1 + 2 * th) * (1 - th) ** 2
    h10 = th * (1 - th) ** 2
    h01 = th * th * (3 - 2 * th)
    h11 = th * th * (th - 1)
    return h00 * y0 + h10 * h * f0 + h01 * y1 + h11 * h * f1


class Interpolant:
    """The solution between output points: on each interval the cubic Hermite interpolant
    of its ends and of the right-hand side there (the compiled path's own interpolant;
    for a scipy path it is of the same order as the step's).

    ``t`` [s] the output points, ``y`` the states (states x points), ``deriv(t, y)`` the
    right-hand side of one state. The same on every solver path, so that peaks and first
    contacts located on it do not depend on where a path happened to put its points.
    """

    def __init__(self, t, y, deriv):
        self.t, self.y, self.deriv = t, y, deriv
        self._f: dict[int, np.ndarray] = {}

    def _rate(self, k: int) -> np.ndarray:
        if k not in self._f:
            self._f[k] = np.asarray(self.deriv(float(self.t[k]), self.y[:, k]), float)
        return self._f[k]

    def at(self, k: int, th: float) -> tuple[float, np.ndarray]:
        """(time, state) at ``th`` in [0, 1] of the interval from point ``k`` to ``k + 1``."""
        h = float(self.t[k + 1] - self.t[k])
        return (
            float(self.t[k]) + th * h,
            hermite(th, h, self.y[:, k], self._rate(k), self.y[:, k + 1], self._rate(k + 1)),
        )

    def states(self, k, th) -> tuple[np.ndarray, np.ndarray]:
        """(times, states x points) at ``th[m]`` in [0, 1] of the intervals ``k[m]`` (each
        from point ``k`` to ``k + 1``): :meth:`at` for many points at once."""
        k = np.asarray(k, int)
        th = np.asarray(th, float)
        ends, i = np.unique(np.concatenate([k, k + 1]), return_inverse=True)
        f = np.stack([self._rate(int(j)) for j in ends], axis=1)
        h = self.t[k + 1] - self.t[k]
        return (
            self.t[k] + th * h,
            hermite(th, h, self.y[:, k], f[:, i[: len(k)]], self.y[:, k + 1], f[:, i[len(k) :]]),
        )


#: each pass of :func:`located_metrics` samples a search's bracket at this many sections
SECTIONS = 64
#: a peak is located to this width of its output interval (as a fraction of it)
PEAK_XATOL = 1e-10
#: a first contact is bracketed by this many halvings of its output interval
CROSSING_HALVINGS = 50


class _Peak:
    """The search for the largest value of one output (row ``row`` of the fields) on the
    interpolant over the output intervals beside the largest sample ``k``: in the
    coordinate ``s = j + th`` (interval ``j``, ``th`` in [0, 1]) over [lo, hi], each pass
    samples the bracket at :data:`SECTIONS` + 1 points and keeps the two sections beside
    the best one, until a section is narrower than :data:`PEAK_XATOL`."""

    def __init__(self, row: int, samples, t):
        k = int(np.argmax(samples))
        self.row, self.best = row, float(samples[k])
        ok = [j for j in (k - 1, k) if 0 <= j and j + 1 < len(t) and t[j + 1] > t[j]]
        self.lo, self.hi = (min(ok), max(ok) + 1) if ok else (k, k)
        self.done = not ok

    def points(self):
        self.s = np.linspace(self.lo, self.hi, SECTIONS + 1)
        return _split(self.s, self.hi)

    def take(self, values) -> None:
        i = int(np.argmax(values))
        self.best = max(self.best, float(values[i]))
        w = (self.hi - self.lo) / SECTIONS
        self.lo, self.hi = max(self.lo, self.s[i] - w), min(self.hi, self.s[i] + w)
        self.done = w < PEAK_XATOL


class _Crossing:
    """The search for the first instant in the output interval ``k - 1`` where row
    ``row`` of the fields turns positive: a bracket [a, b] of ``th`` narrowed by
    :data:`SECTIONS` sections a pass (the points of plain bisection's grid: for a
    predicate that turns true once, the same ``b`` as :data:`CROSSING_HALVINGS`
    halvings), ``t`` at ``b`` at the end."""

    def __init__(self, row: int, k: int):
        self.row, self.k, self.a, self.b = row, k - 1, 0.0, 1.0
        self.left = CROSSING_HALVINGS
        self.done = k <= 0

    def points(self):
        n = 2 ** min(self.left, int(np.log2(SECTIONS)))
        self.n = n
        th = self.a + (self.b - self.a) * np.arange(1, n) / n
        return np.full(n - 1, self.k), th

    def take(self, values) -> None:
        n, w = self.n, (self.b - self.a) / self.n
        pos = np.flatnonzero(values > 0)
        i = int(pos[0]) + 1 if pos.size else n  # the first section end that is positive
        self.a, self.b = self.a + (i - 1) * w, (self.b if i == n else self.a + i * w)
        self.left -= int(np.log2(n))
        self.done = self.left <= 0


def _split(s, hi):
    """Interval indices and ``th`` of the coordinates ``s = j + th`` (the last interval
    holds its right end)."""
    j = np.minimum(np.floor(s), np.ceil(hi) - 1).astype(int)
    return j, s - j


def located_metrics(interp: Interpolant, N, F_f, T_B, fields) -> dict:
    """Peaks and first contacts located on the interpolant instead of the output points.

    ``N``, ``F_f`` [N] (shoes x points) and ``T_B`` [N*m] the samples; ``fields(t, y)``
    the shoes' normal and friction forces and the braking torque at many points of the
    solution (``t[m]`` [s], ``y`` states x m): ``(N (shoes x m), F_f (shoes x m), T_B
    (m,))``. Every search runs at once, one call of ``fields`` a pass (about ten in all):
    each friction and the torque peak near its largest sample, in the two intervals beside
    it, to :data:`PEAK_XATOL` of an interval; each shoe's first contact in the interval
    before its first positive sample, as :data:`CROSSING_HALVINGS` bisections would.
    Returns ``F_f_max`` (per shoe), ``T_B_max``, ``t_contact`` (first contact of any shoe,
    None without one) and ``t_contact_shoe``.
    """
    n = N.shape[0]
    peaks = [_Peak(n + i, F_f[i], interp.t) for i in range(n)] + [_Peak(2 * n, T_B, interp.t)]
    firsts = [np.flatnonzero(N[i] > 0) for i in range(n)]
    crossings = {i: _Crossing(i, int(k[0])) for i, k in enumerate(firsts) if k.size}
    searches = peaks + list(crossings.values())
    while True:
        live = [s for s in searches if not s.done]
        if not live:
            break
        parts = [s.points() for s in live]
        rows = np.vstack(
            fields(
                *interp.states(
                    np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
                )
            )
        )
        at = 0
        for s, (j, _) in zip(live, parts, strict=True):
            s.take(rows[s.row, at : at + len(j)])
            at += len(j)
    t_each = [None] * n
    for i, c in crossings.items():
        t_each[i] = float(interp.t[0]) if c.k < 0 else interp.at(c.k, c.b)[0]
    touching = [v for v in t_each if v is not None]
    return dict(
        F_f_max=[p.best for p in peaks[:n]],
        T_B_max=peaks[n].best,
        t_contact=min(touching) if touching else None,
        t_contact_shoe=tuple(t_each),
    )


def engagement_metrics(
    t, N, T_B, F_f, F_static, stopped: bool, t_rise: float, located: dict | None = None
) -> dict:
    """The braking metrics both drum models report (paper B's definitions).

    ``t`` [s] the samples from the release, ``N`` [N] the shoes' normal forces (shoes x
    samples), ``T_B`` [N*m] the braking torque, ``F_f`` [N] the shoes' friction forces,
    ``F_static`` [N] their static values, ``stopped`` whether the run ended at the stop,
    ``t_rise`` [s] the spring force's rise time. Returns ``t_stop``, ``t_contact``
    (first lining contact), ``braking_time`` (contact to stop), ``T_B_steady`` (mean
    torque over the second half of the interval from full spring force to the stop)
    and ``Kd`` per shoe (max friction / static friction), ``None`` where undefined.
    ``located`` (:func:`located_metrics`): the first contact and the friction peaks
    located on the solution's interpolant; without it they are read off the samples.
    """
    t_stop = float(t[-1]) if stopped else None
    if located is not None:
        t_c = located["t_contact"]
    else:
        contact = np.flatnonzero((N > 0).any(axis=0))
        t_c = float(t[contact[0]]) if contact.size else None
    tb = t_stop - t_c if (t_stop is not None and t_c is not None) else None
    t_end_window = t_stop if t_stop is not None else float(t[-1])
    T_ss = 0.0
    if t_c is not None:
        t_full = t_c + t_rise
        lo = t_full + 0.5 * max(t_end_window - t_full, 0.0)
        win = (t >= lo) & (t <= t_end_window)
        if win.sum() < 3:
            win = t >= t_c
        tw, Tw = t[win], T_B[win]  # time average (trapezoid) over the window
        T_ss = float(np.trapezoid(Tw, tw) / (tw[-1] - tw[0])) if tw[-1] > tw[0] else float(Tw[-1])
    F_max = (
        located["F_f_max"] if located is not None else [F_f[i].max() for i in range(len(F_static))]
    )
    Kd = {f"lever{i + 1}": float(F_max[i] / F_static[i]) for i in range(len(F_static))}
    return dict(t_stop=t_stop, t_contact=t_c, braking_time=tb, T_B_steady=T_ss, Kd=Kd)


def scipy_rhs_jac(f_rhs, f_jac, nq: int, extra):
    """scipy's ``rhs(t, y)`` and ``jac(t, y)`` of a multibody brake's generated scalar
    functions: the state is ``nq`` coordinates, ``nq`` speeds and the dissipated energy;
    ``f_rhs`` returns the accelerations, the constraint output and the power (index
    ``nq + 1``), ``f_jac`` the accelerations' Jacobian with respect to the ``2 nq`` states."""
    n2 = 2 * nq

    def rhs(t, y):
        yl = y[:n2].tolist()  # Python floats: the generated scalar code runs 2x faster
        if yl[nq] == 0.0:  # Coulomb's sign at rest: take the sliding one (the event is here)
            yl[nq] = 1e-150
        o = f_rhs(t, *yl, *extra)
        return np.array(yl[nq:] + o[:nq] + [o[nq + 1]])

    Jm = np.zeros((n2 + 1, n2 + 1))
    for i in range(nq):
        Jm[i, nq + i] = 1.0

    def jac(t, y):
        yl = y[:n2].tolist()
        if yl[nq] == 0.0:
            yl[nq] = 1e-150
        Jm[nq:n2, :n2] = np.reshape(f_jac(t, *yl, *extra), (nq, n2))
        return Jm.copy()

    return rhs, jac


def compiled_mbs_run(
    G, extra, y0, T, rtol, atol, w_stop, budget, model: str, n_out: int | None = None
):
    """The compiled path of a multibody brake (:mod:`brakelab.numeric.compiled`): the
    generated right-hand side of ``G`` (output ``nq + 1`` the power of the non-potential
    forces) and the Dormand-Prince pair in machine code, the stop (the rotor speed, state
    ``nq``, falling through ``w_stop``) located on the step's interpolant, the ``nq + 6``
    outputs (T_B, the shoes' or pads' forces) evaluated there too, after thinning to
    ``n_out`` points. Returns ``t, y, stopped, outputs, info``; ``model`` names the model
    in the error of a failed integration."""
    nq = G["nq"]
    n_o = nq + 6
    with np.errstate(all="ignore"):
        t, y, status, nfev = compiled.integrate(
            G["rhs"],
            nq,
            extra,
            0.0,
            y0,
            T,
            rtol,
            atol,
            0.01,
            nq,
            w_stop,
            max_steps=budget.steps(),
            power=nq + 1,
            n_out=n_o,
        )
    if status == -2:
        budget.spent(float(t[-1]))
    if status < 0 or not np.isfinite(y).all():
        raise SolverError(
            f"{model} integration failed: {compiled.STATUS.get(status)}; "
            "check the parameters (contact stiffness, gap, forces)"
        )
    steps = len(t)
    if n_out is not None and len(t) > n_out:
        keep = np.unique(np.linspace(0, len(t) - 1, n_out).astype(int))
        t, y = t[keep], y[:, keep]
    out_f = compiled.outputs_function(G["rhs"], nq, len(extra), nq + 1, n_o)
    with np.errstate(all="ignore"):
        outs = out_f(np.ascontiguousarray(t), np.ascontiguousarray(y), np.asarray(extra, float))
    return t, y, status == 1, outs, dict(nfev=int(nfev), njev=0, steps=steps, method="compiled")
