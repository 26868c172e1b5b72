r"""Paper A's three-mass brake model: generated solvers, stop events, metrics, energy audit.

Paper A: V.A. Ryzhikov, D.Y. Batyshchev, "Differential Braking Device", Procedia
Engineering 206 (2017) 1570-1576, doi:10.1016/j.proeng.2017.10.679.

The state equations come from :func:`brakelab.symbolic.car.state_model` (Lagrange's
equations, Eq. 4, with Eqs. 5 and 6); :func:`brakelab.codegen.numeric_function`
lambdifies them (and the Jacobian of the compressible reading) once. Nothing of
the model is written twice.

Systems:

- ``standard``: a constant braking force ``F_T`` on each pump/wheel row while it
  turns (Coulomb friction: a stopped pump is held while ``|C_T (X1 - Xj)| <= F_T +
  F_CT``, else it slides again);
- ``steady``: the differential brake, one pressure ``P`` for both pumps from the
  steady flow balance, Eq. (6);
- ``compressible``: the same with the pressure as a state, ``beta V dP/dt``.

Solvers: ``standard`` and ``steady`` are not stiff (the fastest time scale is the
elastic period, ~0.2 s) and use RK45, by default compiled with the generated right-hand
side and the stick/slip events (:mod:`brakelab.numeric.car_compiled`; ``method="scipy"``:
``solve_ivp``, one call per segment between switches); ``compressible`` is stiff (the
pressure settles in ``beta V/(C_DR + C_U)``, ~0.1 ms) and uses scipy's Radau with the
Jacobian sympy derives. Absolute tolerances are ``rtol`` times 1 m, 1 m/s, 1e5 Pa and 100 J.

Definitions used for the results (all by solver events, never by scanning samples):

- *stopped*: the car mass speed ``v1`` falls to 0 (terminal event); braking time is
  that instant, braking distance ``X1`` there;
- *period*: mean interval between successive maxima of the link force ``F_C12``
  (events ``v1 - v2 = 0``), first up to 4 intervals;
- *force amplitude*: half the swing of ``F_C12`` from its first maximum to the next
  minimum; *speed amplitude*: half the swing of the relative speed ``v1 - v2`` (the
  braked wheel's speed about the car's) from its first maximum to the next minimum
  (events ``dv1/dt - dv2/dt = 0``);
- *decay time*: the elastic-mode amplitude
  ``A = sqrt((F_C12 - F_qs)^2 + (C_T (v1 - v2)/omega_s)^2)`` (``F_qs`` the
  quasi-static link force for the present forces, ``omega_s`` the in-phase
  natural frequency) falls to 5 % of its value at ``t = 0`` (event); ``None`` if it
  never does (the standard brake):

  .. math::

     A = \sqrt{(F_{C12} - F_{qs})^2 + \left(\frac{C_T (v_1 - v_2)}{\omega_s}\right)^2},
     \qquad \omega_s = \sqrt{C_T \left(\frac{1}{m_2} + \frac{2}{m_1}\right)};

- *energy residual*: ``(E(0) - E(t_end) - W_R - W_T) / E_kin(0)`` with ``E = T + Pi``
  (Eqs. 1, 2) and ``W_R``, ``W_T`` the integrated power of resistances and brakes:

  .. math::

     r_E = \frac{E(0) - E(t_\mathrm{end}) - W_R - W_T}{\tfrac12 (m_1 + m_2 + m_3) v_0^2}.

The CLI's two models, ``car-standard`` and ``car-differential`` (:data:`MODELS`), are
objects of the model protocol (:mod:`brakelab.numeric.protocol`).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.integrate import solve_ivp

from brakelab import validate as V
from brakelab.cache import results
from brakelab.codegen import generated as _kept_source
from brakelab.codegen import numeric_function
from brakelab.errors import ParameterError, SolverError
from brakelab.numeric.budget import (
    CAR_DIFFERENTIAL_SPAN,
    CAR_T_MAX,
    MAX_RHS,
    RhsBudget,
    car_stiffness,
    check_t_end,
)
from brakelab.numeric.protocol import Model, SimResult
from brakelab.params import Params, ParamSpec, load_table

DECAY_FRACTION = 0.05  # "dynamic loads reduced": elastic amplitude below 5 % of initial

#: Every parameter of paper A's model (SI units).
SPECS: dict[str, ParamSpec] = {
    p.name: p
    for p in (
        ParamSpec(
            "m1",
            "kg",
            0,
            1e5,
            lo_open=True,
            latex="m_1",
            description="car mass reduced to the wheel shaft",
        ),
        ParamSpec(
            "m2",
            "kg",
            0,
            1e4,
            lo_open=True,
            latex="m_2",
            description="reduced mass of pump/braked wheel 2, Eq. (3)",
        ),
        ParamSpec(
            "m3",
            "kg",
            0,
            1e4,
            lo_open=True,
            latex="m_3",
            description="reduced mass of pump/braked wheel 3, Eq. (3)",
        ),
        ParamSpec(
            "C_T",
            "N/m",
            0,
            1e9,
            lo_open=True,
            latex="C_T",
            description="reduced stiffness of shafts and rollers, each link, Eq. (2)",
        ),
        ParamSpec(
            "v0", "m/s", 0, 70, lo_open=True, latex="v_0", description="initial speed of the car"
        ),
        ParamSpec(
            "F_T",
            "N",
            0,
            1e6,
            lo_open=True,
            latex="F_T",
            description="constant braking force per wheel, standard brake",
        ),
        ParamSpec(
            "F_CT",
            "N",
            0,
            1e5,
            latex="F_{CT}",
            description="resistance force of the car per braked wheel row, Eq. (4)",
        ),
        ParamSpec(
            "k_B",
            "N*s**2/m**2",
            0,
            100,
            latex="k_B",
            description="air resistance factor, F_B = k_B v1^2, Eq. (4)",
        ),
        ParamSpec(
            "q",
            "m**3",
            0,
            1e-2,
            lo_open=True,
            latex="q",
            description="volumetric constant of a pump (per revolution), Eqs. (5), (6)",
        ),
        ParamSpec(
            "eta",
            "1",
            0,
            1,
            lo_open=True,
            latex=r"\eta",
            description="efficiency of the drive, Eq. (5)",
        ),
        ParamSpec(
            "i",
            "1",
            0,
            1e3,
            lo_open=True,
            latex="i",
            description="reduction ratio of the toothed gearing, Eqs. (3), (5)",
        ),
        ParamSpec(
            "J_r",
            "kg*m**2",
            0,
            10,
            lo_open=True,
            latex="J_r",
            description="moment of inertia of a roller, Eq. (3)",
        ),
        ParamSpec(
            "n_p", "1", 1, 100, latex="n_p", description="number of rollers per pump, Eq. (3)"
        ),
        ParamSpec(
            "R_T", "m", 0, 1, lo_open=True, latex="R_T", description="brake drum radius, Eq. (5)"
        ),
        ParamSpec(
            "R_r",
            "m",
            0,
            0.5,
            lo_open=True,
            latex="R_r",
            description="roller radius, Eqs. (3), (5)",
        ),
        ParamSpec("R_K", "m", 0, 2, lo_open=True, latex="R_K", description="wheel radius, Eq. (5)"),
        ParamSpec(
            "P_0",
            "Pa",
            0,
            1e7,
            latex="P_0",
            description="accumulator pre-pressure of the pressure line",
        ),
        ParamSpec(
            "C_DR",
            "m**3/(s*Pa)",
            0,
            1e-3,
            lo_open=True,
            latex="C_{DR}",
            description="throttle flow coefficient, Eq. (6)",
        ),
        ParamSpec(
            "C_U",
            "m**3/(s*Pa)",
            0,
            1e-3,
            latex="C_U",
            description="leakage coefficient of the pumps, Eq. (6)",
        ),
        ParamSpec(
            "beta",
            "1/Pa",
            0,
            1e-6,
            lo_open=True,
            latex=r"\beta",
            description="elasticity coefficient of the hydraulics (1/bulk modulus), Eq. (6)",
        ),
        ParamSpec(
            "V",
            "m**3",
            0,
            1,
            lo_open=True,
            latex="V",
            description="volume of hydraulic liquid, Eq. (6)",
        ),
        ParamSpec(
            "reading",
            "",
            choices=("compressible", "steady"),
            description="Eq. (6): pressure state with beta V dP/dt, or the steady balance",
        ),
    )
}

COMMON = ("m1", "m2", "m3", "C_T", "v0", "F_CT", "k_B")
STANDARD_KEYS = COMMON + ("F_T",)
DIFFERENTIAL_KEYS = COMMON + (
    "J_r",
    "n_p",
    "q",
    "eta",
    "i",
    "R_T",
    "R_r",
    "R_K",
    "P_0",
    "C_DR",
    "C_U",
    "beta",
    "V",
    "reading",
)

DATA_FILE = "gaz3110.toml"


@functools.cache
def _parameter_file() -> Params:
    from brakelab.data import data_path
    from brakelab.params import read_toml

    raw = read_toml(data_path(DATA_FILE))
    return load_table(raw["parameters"], SPECS, DATA_FILE, required=list(SPECS))


def parameters(keys=None) -> Params:
    """The GAZ-3110 parameter set of ``data/gaz3110.toml`` (SI), optionally a subset."""
    p = _parameter_file()
    if keys is None:
        return Params(dict(p.values), dict(p.sources), dict(p.given))
    return Params(
        {k: p.values[k] for k in keys},
        {k: p.sources[k] for k in keys},
        {k: p.given[k] for k in keys},
    )


def check(p) -> None:
    """Check every value of mapping ``p`` against :data:`SPECS` (ParameterError)."""
    for k, x in p.items():
        if k not in SPECS:
            raise ParameterError(k, x, "", "unknown parameter of paper A's model")
        SPECS[k].check(x)


# --- generated functions ----------------------------------------------------------------
@_kept_source  # kept on disk as source: a warm process neither derives nor imports sympy
def generated(system: str) -> dict:
    """Lambdified right-hand side, Jacobian and force expressions of ``system``."""
    import sympy as sp

    from brakelab.symbolic import car as S

    sm = S.state_model(system)
    args = [*sm.states, *sm.modes, *sm.params]
    out = {
        "rhs": numeric_function(
            list(sm.rhs),
            args,
            f"rhs_{system}",
            f"State derivatives, paper A Eq. (4), {system} brake.",
            "list of state derivatives (SI)",
        ),
        "forces": numeric_function(
            [sm.forces[k] for k in ("F_T2", "F_T3", "F_C12", "F_C13")],
            args,
            f"forces_{system}",
            "Braking forces F_T2, F_T3 [N] (magnitudes) and link forces F_C12, F_C13 [N].",
            "[N]",
        ),
        "states": tuple(s.name for s in sm.states),
        "params": tuple(s.name for s in sm.params),
    }
    if system != "standard":
        u = S.pump_speed_ratio()
        Pst = (
            S.pressure()
            .result["steady"]
            .rhs.subs({sp.Symbol("omega_1"): u * S.v2, sp.Symbol("omega_2"): u * S.v3})
        )
        out["P_steady"] = numeric_function(
            Pst,
            [S.v2, S.v3, *sm.params],
            "P_eq6_steady",
            "Pressure of the steady flow balance, Eq. (6).",
            "P [Pa]",
        )
        F_per_P = S.braking_force().result.rhs.subs(S.P, 1)
        out["F_per_P"] = numeric_function(
            F_per_P,
            list(sm.params),
            "F_T_per_P_eq5",
            "Braking force per unit pressure, Eq. (5).",
            "F_T/P [m**2]",
        )
    if system == "compressible":
        out["jac"] = numeric_function(
            sm.jac.tolist(), args, f"jac_{system}", "Jacobian of the state derivatives.", "matrix"
        )
    return out


def _system(p) -> str:
    if "F_T" in p and "C_DR" not in p:
        return "standard"
    return p.get("reading", "compressible")


def linear_theory(p) -> dict:
    """Small-oscillation results of linear vibration theory for the standard brake.

    Eigenvalues of ``M^-1 K`` (Eqs. 1, 2) give the natural frequencies; the step of
    the constant forces at ``t = 0`` (``F_T + F_CT`` on each wheel row, ``F_B`` at
    ``v0`` on the car) is split into the rigid-body deceleration and a static
    deflection ``x_s`` in the accelerating frame; the elastic motion is
    ``x_s (1 - cos w t)``. Returns ``omega`` [rad/s] of the in-phase mode, ``period``
    [s], ``force_amplitude`` ``C_T |x_s1 - x_s2|`` [N], ``speed_amplitude``
    ``w |x_s1 - x_s2|`` [m/s], the eigen-``periods`` [s] and the mean deceleration [m/s^2].
    """
    m = np.array([p["m1"], p["m2"], p["m3"]])
    c = p["C_T"]
    M = np.diag(m)
    K = c * np.array([[2.0, -1, -1], [-1, 1, 0], [-1, 0, 1]])
    w2, modes = np.linalg.eig(np.linalg.solve(M, K))
    order = np.argsort(w2.real)
    w2, modes = w2.real[order], modes.real[:, order]
    FT = p.get("F_T", 0.0)
    f = -np.array([p["k_B"] * p["v0"] ** 2, FT + p["F_CT"], FT + p["F_CT"]])
    a = f.sum() / m.sum()
    rhs = f - m * a  # load in the accelerating frame
    xs = np.linalg.lstsq(K, rhs, rcond=None)[0]  # K singular; rhs has zero sum
    # project the deflection onto the elastic modes (M-orthogonal)
    amp = {}
    for k in (1, 2):
        phi = modes[:, k]
        amp[k] = (phi @ M @ xs) / (phi @ M @ phi) * phi
    # the mode excited by equal wheel forces is the one with X2 = X3
    k_s = max((1, 2), key=lambda k: abs(amp[k][0] - amp[k][1]) + abs(amp[k][0] - amp[k][2]))
    om = math.sqrt(w2[k_s])
    d12 = abs(amp[k_s][0] - amp[k_s][1])
    return {
        "omega": om,
        "period": 2 * math.pi / om,
        "force_amplitude": c * d12,
        "speed_amplitude": om * d12,
        "periods": [2 * math.pi / math.sqrt(x) for x in w2[1:]],
        "mean_deceleration": -a,
    }


# --- the hybrid (stick-slip) integration -----------------------------------------------------
#: segments between stick/slip switches a run may have before it is refused as chatter
MAX_SEGMENTS = 200
_CHATTER = (
    f"car model: more than {MAX_SEGMENTS} stick/slip switches; "
    "the pumps chatter (check F_T, C_T and the masses)"
)


class _Run:
    """One simulation: segments between pump stick/slip switches, until the car stops."""

    def __init__(self, p, system, rtol, t_end, extrema=True, decay=True):
        check({k: v for k, v in p.items()})
        self.system = system
        self.g = generated(system)
        self.pv = [float(p[k]) for k in self.g["params"]]
        self.p = p
        self.rtol = rtol
        self.t_end = t_end
        self.n = len(self.g["states"])
        self.iP = self.g["states"].index("P") if "P" in self.g["states"] else None
        self.modes = [1.0, 1.0, 0.0, 0.0]  # d2, d3, s2, s3
        self.extrema = extrema
        self.decay = decay
        m1, m2, C_T = p["m1"], p["m2"], p["C_T"]
        self.omega_s = math.sqrt(C_T * (1 / m2 + 2 / m1))
        self.scale = np.array(
            [1, 1, 1, 1, 1, 1] + ([1e5] if self.iP is not None else []) + [1e2, 1e2], dtype=float
        )

    # right-hand side and Jacobian with the current modes
    def f(self, t, y):
        return np.array(self.g["rhs"](*y, *self.modes, *self.pv), dtype=float)

    def jac(self, t, y):
        return np.array(self.g["jac"](*y, *self.modes, *self.pv), dtype=float)

    def forces(self, y):
        return self.g["forces"](*y, *self.modes, *self.pv)

    def amplitude(self, y):
        """Elastic in-phase mode amplitude [N] (see module docstring)."""
        p = self.p
        FT2 = self.forces(y)[0]
        F2 = self.modes[0] * (FT2 + p["F_CT"])
        FB = p["k_B"] * y[3] ** 2
        Fqs = (F2 / p["m2"] - FB / p["m1"]) / (1 / p["m2"] + 2 / p["m1"])
        Fc = p["C_T"] * (y[0] - y[1])
        return math.hypot(Fc - Fqs, p["C_T"] * (y[3] - y[4]) / self.omega_s)

    def _steady_start(self, y):
        """The initial state with the pressure at its steady value (Eq. 6, steady).

        The reference amplitude of the decay criterion is that of the force step the
        brake applies; in the compressible reading ``P`` starts at ``P_0`` and reaches
        this within ``beta V / (C_DR + C_U)``.
        """
        if self.iP is None:
            return y
        z = y.copy()
        z[self.iP] = self.g["P_steady"](y[4], y[5], *self.pv)
        return z

    def run(self):
        p = self.p
        y = np.zeros(self.n)
        y[3:6] = p["v0"]
        if self.iP is not None:
            y[self.iP] = p["P_0"]
        self.A0 = self.amplitude(self._steady_start(y))
        t0 = 0.0
        ts, ys, modes_log = [], [], []
        ev = {"dF": [], "dw": [], "decay": [], "stick": []}
        stopped = None
        method = "Radau" if self.system == "compressible" else "RK45"
        atol = self.rtol * self.scale
        n_seg = 0
        f_budget = self._budget()
        f = f_budget.wrap(self.f)
        while t0 < self.t_end and stopped is None:
            n_seg += 1
            if n_seg > MAX_SEGMENTS:
                raise SolverError(_CHATTER)
            events, kinds = self._events()
            kw = {"jac": self.jac} if method == "Radau" else {}
            sol = solve_ivp(
                f,
                (t0, self.t_end),
                y,
                method=method,
                rtol=self.rtol,
                atol=atol,
                events=events,
                dense_output=True,
                **kw,
            )
            if sol.status < 0:
                raise SolverError(
                    f"car model: the ODE solver failed at t = {sol.t[-1]:.4g} s ({sol.message})"
                )
            ts.append(sol.t)
            ys.append(sol.y)
            modes_log.append((sol.t[0], sol.t[-1], list(self.modes), sol.sol))
            for kind, te, ye in zip(kinds, sol.t_events, sol.y_events, strict=True):
                if kind in ev and len(te):
                    # classify extrema now, with this segment's modes
                    ev[kind].extend(
                        (a, b, self._curvature(kind, a, b)) for a, b in zip(te, ye, strict=True)
                    )
            t0 = sol.t[-1]
            y = sol.y[:, -1].copy()
            if sol.status == 1:  # a terminal event: which one?
                hit = [
                    (k, te[-1])
                    for k, te in zip(kinds, sol.t_events, strict=True)
                    if len(te)
                    and k in ("stop", "slide2", "slide3", "break2", "break3")
                    and abs(te[-1] - t0) <= 1e-12 * max(1.0, t0)
                ]
                for k, _ in hit:
                    if k == "stop":
                        stopped = t0
                        y[3] = 0.0
                    elif k.startswith("slide"):
                        self._slide_ended(int(k[-1]), y, t0, ev)
                    else:
                        self._break_away(int(k[-1]), y)
        self.ts, self.ys, self.ev, self.stopped = ts, ys, ev, stopped
        self.segments = modes_log
        self.info = {"method": method, "segments": n_seg, "nfev": f_budget.n}
        return self

    def run_compiled(self):
        """The same run by the compiled hybrid integrator (:mod:`brakelab.numeric.car_compiled`):
        the same segments, events and switching, decided inside the compiled loop."""
        from brakelab.numeric import car_compiled as K

        p = self.p
        y = np.zeros(self.n)
        y[3:6] = p["v0"]
        self.A0 = self.amplitude(self._steady_start(y))
        budget = self._budget()
        aux = [
            p["C_T"],
            p["F_CT"],
            p["m1"],
            p["m2"],
            p["k_B"],
            self.omega_s,
            DECAY_FRACTION * self.A0,
        ]
        with np.errstate(all="ignore"):
            out = K.integrate(
                self.system,
                y,
                self.pv,
                aux,
                self.t_end,
                self.rtol,
                self.rtol * self.scale,
                self.extrema,
                self.decay,
                budget.limit,
                MAX_SEGMENTS,
            )
        status = out["status"]
        if status == -2:
            budget.spent(out["t_end"])
        if status == -3:
            raise SolverError(_CHATTER)
        if status < 0 or not np.isfinite(out["y_end"]).all():
            raise SolverError(
                f"car model: the ODE solver failed at t = {out['t_end']:.4g} s "
                f"({K.STATUS.get(status)})"
            )
        st, sh, sy, sq, sseg = out["steps"]
        segt, segm = out["segments"]
        self.segments = []
        for s_i, ((ta, tb), modes) in enumerate(zip(segt, segm, strict=True)):
            sel = sseg == s_i
            self.segments.append(
                (
                    float(ta),
                    float(tb),
                    [float(x) for x in modes],
                    K.StepsDense(st[sel], sh[sel], sy[sel], sq[sel]),
                )
            )
        ev = {"dF": [], "dw": [], "decay": [], "stick": []}
        for kd, te, ye, c in zip(*out["events"], strict=True):
            ev[K.KINDS[kd]].append((float(te), ye, float(c)))
        ev["stick"] = [(float(t), int(j)) for t, j in out["stick"]]
        self.ev, self.stopped = ev, out["stopped"]
        self.ts = [np.array([0.0, out["t_end"]])]
        self.ys = [np.stack([y, out["y_end"]], axis=1)]  # the ends (A_end is read there)
        self.info = {"method": "compiled", "segments": len(self.segments), "nfev": out["nfev"]}
        return self

    def _budget(self):
        p = self.p
        return RhsBudget(
            MAX_RHS["car" if self.system == "standard" else "car-differential"],
            "car model",
            "the link is too stiff for the masses "
            f"(C_T = {p['C_T']:g} N/m, m2 = {p['m2']:g} kg, m3 = {p['m3']:g} kg) "
            "or the pressure too fast (beta, V); shorten --t-end",
            self.t_end,
        )

    def _events(self):
        evs, kinds = [], []

        def stop(t, y):
            return y[3]

        stop.terminal, stop.direction = True, -1
        evs.append(stop)
        kinds.append("stop")
        for j in (2, 3):
            k = j - 2
            if self.modes[2 + k] == 0:  # sliding: ends when v_j = 0

                def slide(t, y, j=j):
                    return y[2 + j]

                slide.terminal, slide.direction = True, -self.modes[k]
                evs.append(slide)
                kinds.append(f"slide{j}")
            else:  # stuck: breaks away when the link wins

                def brk(t, y, j=j):
                    Fm = self.forces(y)[j - 2]
                    return abs(self.p["C_T"] * (y[0] - y[j - 1])) - (Fm + self.p["F_CT"])

                brk.terminal, brk.direction = True, 1
                evs.append(brk)
                kinds.append(f"break{j}")
        if self.extrema:

            def dF(t, y):  # extrema of F_C12: dF/dt = C_T (v1 - v2)
                return y[3] - y[4]

            dF.direction = 0
            evs.append(dF)
            kinds.append("dF")

            def dw(t, y):  # extrema of v1 - v2
                d = self.f(t, y)
                return d[3] - d[4]

            evs.append(dw)
            kinds.append("dw")
        if self.decay:

            def dec(t, y):
                return self.amplitude(y) - DECAY_FRACTION * self.A0

            dec.direction = -1
            evs.append(dec)
            kinds.append("decay")
        return evs, kinds

    def _curvature(self, kind, t, y):
        """Sign of the second derivative at an extremum event (-1: a maximum)."""
        d = self.f(t, y)
        if kind == "dF":  # F_C12' = C_T (v1 - v2); F_C12'' ~ v1' - v2'
            return math.copysign(1.0, d[3] - d[4])
        if kind == "dw":  # w = v1 - v2; w'' along the flow, finite difference
            h = 1e-6
            d2 = self.f(t + h, y + h * d)
            return math.copysign(1.0, (d2[3] - d2[4]) - (d[3] - d[4]))
        return 0.0

    def _slide_ended(self, j, y, t, ev):
        k = j - 2
        y[2 + j] = 0.0
        Fm = self.forces(y)[k]
        link = self.p["C_T"] * (y[0] - y[j - 1])
        if abs(link) <= Fm + self.p["F_CT"]:
            self.modes[2 + k] = 1.0  # held by friction
            ev["stick"].append((t, j))
        else:
            self.modes[k] = math.copysign(1.0, link)

    def _break_away(self, j, y):
        k = j - 2
        self.modes[2 + k] = 0.0
        self.modes[k] = math.copysign(1.0, self.p["C_T"] * (y[0] - y[j - 1]))


def _split_extrema(r):
    """Sort the extremum events into maxima and minima of F_C12 and of v1 - v2."""
    out = {"Fmax": [], "Fmin": [], "wmax": [], "wmin": []}
    for t, y, c in r.ev["dF"]:
        (out["Fmax"] if c < 0 else out["Fmin"]).append((t, r.p["C_T"] * (y[0] - y[1])))
    for t, y, c in r.ev["dw"]:
        (out["wmax"] if c < 0 else out["wmin"]).append((t, y[3] - y[4]))
    return out


# --- public API -----------------------------------------------------------------------------
@results  # kept on disk by its inputs' hash: chapters, claims and frame sets share the runs
def simulate(
    p, t_end=None, rtol=1e-8, system=None, extrema=True, decay=True, samples=2000, method=None
) -> SimResult:
    """Simulate paper A's brake with parameters ``p`` (mapping, SI).

    Parameters
    ----------
    p : mapping
        Parameters by name (see :data:`SPECS`): ``F_T`` present and no ``C_DR`` means
        the standard brake, else the differential brake in ``p["reading"]`` of Eq. (6).
    t_end : float, optional
        End of the simulation [s]; default: until the car stops (at most 120 s).
    rtol : float
        Relative tolerance of the ODE solver [-] (absolute: ``rtol`` times 1 m, 1 m/s,
        1e5 Pa, 100 J for the state groups).
    samples : int
        Number of evenly spaced output times (plus the event times).
    method : str, optional
        ``"compiled"`` (the generated right-hand side and a hybrid Dormand-Prince
        integrator with the stick/slip events compiled together,
        :mod:`brakelab.numeric.car_compiled`; the default for the ``standard`` and
        ``steady`` systems where numba is installed and their machine code is kept,
        :func:`_method`) or ``"scipy"`` (``solve_ivp``, one call per segment between
        switches: RK45, or Radau for ``compressible``, which is stiff and always takes
        this path). Both give the same metrics (``tests/test_car_compiled.py``).

    Returns
    -------
    SimResult
        ``columns``: ``t, X1, X2, X3, v1, v2, v3, F_C12, F_C13, F_T2, F_T3`` then
        ``a1, a2, a3, P`` (differential), ``W_R, W_T, E``; ``metrics``: ``braking_time``
        [s], ``braking_distance`` [m], ``period`` [s], ``force_amplitude`` [N],
        ``speed_amplitude`` [m/s], ``decay_time`` [s], ``energy_residual`` [-].
    """
    system = system or _system(p)
    method = _method(system, method)
    horizon = 120.0 if t_end is None else check_t_end(float(t_end), CAR_T_MAX)
    r = _Run(p, system, rtol, horizon, extrema, decay)
    if system == "standard":  # the stop Eq. (4) predicts without air drag, or t_end
        stop = p["v0"] * (p["m1"] + p["m2"] + p["m3"]) / (2 * (p["F_T"] + p["F_CT"]))
    else:
        stop = CAR_DIFFERENTIAL_SPAN
    car_stiffness(p, min(horizon, stop), "car" if system == "standard" else "car-differential")
    if method == "compiled":
        r.run_compiled()
    else:
        r.run()
    return _result(r, samples)


METHODS = ("compiled", "scipy")


def warm_compiled() -> None:
    """Make the compiled kernels ready (nothing if the compiled path is off): a slider
    panel calls it when it is built. Kept machine code is loaded now (~0.5 s), not at the
    first move; kernels not yet compiled are compiled in a process beside this one
    (:func:`brakelab.numeric.car_compiled.build_beside`, ~15 s), while the panel answers
    on scipy's path."""
    from brakelab.numeric import car_compiled, compiled

    if compiled.available():
        for system in car_compiled.SYSTEMS:
            if car_compiled.kept(system):
                car_compiled.warm(system)
        car_compiled.build_beside()


def _method(system: str, method) -> str:
    """The solver path: ``compiled`` where it applies (non-stiff system, numba, a cache
    folder for the machine code) and its machine code is kept
    (:func:`brakelab.numeric.car_compiled.kept`: compiling it, ~15 s, is repaid only by
    many runs, so a slider panel has it compiled beside, :func:`warm_compiled`), else
    ``scipy``."""
    from brakelab.numeric import car_compiled, compiled

    if method is None:
        if system in car_compiled.SYSTEMS and compiled.available():
            return "compiled" if car_compiled.kept(system) else "scipy"
        return "scipy"
    if method not in METHODS:
        raise ParameterError("method", method, "", f"one of {', '.join(METHODS)}")
    if method == "compiled" and system not in car_compiled.SYSTEMS:
        raise ParameterError(
            "method",
            method,
            "",
            "'scipy' for the compressible reading "
            "of Eq. (6) (stiff: Radau), or 'compiled' with reading = steady "
            "or the standard brake",
        )
    return method


def _result(r, samples):
    p = r.p
    t_end = r.ts[-1][-1]
    grid = np.linspace(0.0, t_end, samples)
    cols_t, cols_y, cols_m = [], [], []
    for ta, tb, modes, sol in r.segments:
        sel = grid[(grid >= ta) & (grid < tb)]
        tt = np.concatenate([sel, [tb]]) if tb > ta else np.array([tb])
        yy = sol(tt)
        cols_t.append(tt)
        cols_y.append(yy)
        cols_m.append(np.tile(np.array(modes)[:, None], (1, tt.size)))
    t = np.concatenate(cols_t)
    Y = np.concatenate(cols_y, axis=1)
    Mo = np.concatenate(cols_m, axis=1)
    if r.stopped is not None:
        Y[3, -1] = 0.0
    names = r.g["states"]
    ix = {n: k for k, n in enumerate(names)}
    F = np.array(
        [
            np.broadcast_to(np.asarray(x, dtype=float), t.shape)
            for x in r.g["forces"](*Y, *Mo, *r.pv)
        ]
    )
    # a stuck pump: the brake holds with the static force C_T (X1 - Xj) - F_CT (its share)
    for k in (0, 1):
        stuck = Mo[2 + k] == 1
        if stuck.any():
            link = F[2 + k][stuck]
            F[k][stuck] = np.sign(link) * np.maximum(np.abs(link) - p["F_CT"], 0.0)
    D = r.g["rhs"](*Y, *Mo, *r.pv)
    acc = [np.broadcast_to(np.asarray(D[3 + k], dtype=float), t.shape) for k in range(3)]
    m = np.array([p["m1"], p["m2"], p["m3"]])
    E = 0.5 * (m[:, None] * Y[3:6] ** 2).sum(0) + 0.5 * p["C_T"] * (
        (Y[0] - Y[1]) ** 2 + (Y[0] - Y[2]) ** 2
    )
    cols = {
        "t": t,
        "X1": Y[0],
        "X2": Y[1],
        "X3": Y[2],
        "v1": Y[3],
        "v2": Y[4],
        "v3": Y[5],
        "F_C12": F[2],
        "F_C13": F[3],
        "F_T2": F[0],
        "F_T3": F[1],
        "a1": acc[0],
        "a2": acc[1],
        "a3": acc[2],
    }
    if "P" in ix:
        cols["P"] = Y[ix["P"]]
    elif r.system == "steady":
        # Eq. (6), steady
        cols["P"] = np.asarray(r.g["P_steady"](Y[4], Y[5], *r.pv), dtype=float)
    cols["W_R"] = Y[ix["W_R"]]
    cols["W_T"] = Y[ix["W_T"]]
    cols["E"] = E
    Ekin0 = 0.5 * m.sum() * p["v0"] ** 2
    residual = (E[0] - E[-1] - Y[ix["W_R"], -1] - Y[ix["W_T"], -1]) / Ekin0
    metrics = {
        "braking_time": r.stopped,
        "braking_distance": float(Y[0, -1]) if r.stopped is not None else None,
        "period": None,
        "force_amplitude": None,
        "speed_amplitude": None,
        "decay_time": None,
        "energy_residual": float(residual),
    }
    info = {
        "system": r.system,
        "stick_events": r.ev["stick"],
        "A0": r.A0,
        "omega_s": r.omega_s,
        **r.info,
    }
    # extrema of F_C12 and of v1 - v2, and the decay time
    if r.extrema:
        ex = _split_extrema(r)
        Fmax, Fmin = ex["Fmax"], ex["Fmin"]
        if len(Fmax) >= 2:
            tm = [x[0] for x in Fmax[:5]]
            metrics["period"] = float(np.mean(np.diff(tm)))
        if Fmax:
            after = [x for x in Fmin if x[0] > Fmax[0][0]]
            if after:
                metrics["force_amplitude"] = 0.5 * (Fmax[0][1] - after[0][1])
        wmax, wmin = ex["wmax"], ex["wmin"]
        if wmax:
            after = [x for x in wmin if x[0] > wmax[0][0]]
            if after:
                metrics["speed_amplitude"] = 0.5 * (wmax[0][1] - after[0][1])
        info["extrema"] = ex
    if r.decay and r.ev["decay"]:
        metrics["decay_time"] = float(r.ev["decay"][0][0])
    _say_undefined(metrics, info, r)
    A_end = r.amplitude(r.ys[-1][:, -1]) if r.stopped is None else None
    info["A_end"] = A_end
    return SimResult(cols, metrics, info)


def _say_undefined(metrics: dict, info: dict, r: _Run) -> None:
    """The reason for each oscillation metric the run leaves undefined, in
    ``info["undefined"]`` (printed as ``n/a (reason)``, ``undefined`` in ``--json``)."""
    why = info.setdefault("undefined", {})
    end = "the stop" if r.stopped is not None else "the end of the run"
    reasons = {
        "period": (
            f"fewer than two maxima of the link force F_C12 before {end}"
            if r.extrema
            else "the link force's extrema were not tracked"
        ),
        "force_amplitude": (
            f"no minimum of F_C12 after its first maximum before {end}"
            if r.extrema
            else "the link force's extrema were not tracked"
        ),
        "speed_amplitude": (
            f"no minimum of v1 - v2 after its first maximum before {end}"
            if r.extrema
            else "the relative speed's extrema were not tracked"
        ),
        "decay_time": (
            f"the elastic-mode amplitude stays above 5 % of its start until {end}"
            if r.decay
            else "the decay was not tracked"
        ),
    }
    for k, reason in reasons.items():
        if metrics.get(k) is None:
            why.setdefault(k, reason)


def amplitude_history(res: SimResult, p) -> np.ndarray:
    """Elastic-mode amplitude [N] along a result's samples (see module docstring)."""
    c = res.columns
    om = math.sqrt(p["C_T"] * (1 / p["m2"] + 2 / p["m1"]))
    F2 = c["F_T2"] + p["F_CT"]
    FB = p["k_B"] * c["v1"] ** 2
    Fqs = (F2 / p["m2"] - FB / p["m1"]) / (1 / p["m2"] + 2 / p["m1"])
    return np.hypot(c["F_C12"] - Fqs, p["C_T"] * (c["v1"] - c["v2"]) / om)


@_kept_source
def _eq3():
    from brakelab.symbolic import car as S

    d = S.reduced_pump_mass().result
    return numeric_function(
        d.rhs,
        [S.J_r, S.i, S.n_p, S.R_r],
        "m2_eq3",
        "Reduced pump mass, paper A Eq. (3).",
        "m2 [kg]",
    )


def reduced_mass(J_r, i, n_p, R_r):
    """Reduced pump mass ``m2 = J_r i^2 n_p / R_r^2`` [kg], Eq. (3) (generated).

    ``J_r`` [kg*m**2], ``i`` [-], ``n_p`` [-], ``R_r`` [m].
    """
    return float(_eq3()(J_r, i, n_p, R_r))


# --- the CLI models ------------------------------------------------------------------------------
#: the CLI's solver path: one solve per process, and scipy's costs less than importing
#: numba and loading the compiled kernel (benchmarks/bench_startup.py); the two agree to
#: round-off (tests/test_car_compiled.py)
CLI_METHOD = "scipy"


def _standard_inputs(p) -> dict:
    """The standard model's inputs to :func:`simulate`: the parameters as a plain dict."""
    return dict(p)


def _differential_inputs(p) -> dict:
    """The differential model of the CLI: ``m2 = m3`` follow Eq. (3) from ``J_r, i, n_p, R_r``.

    A mass given explicitly (``--set m2=...`` or in ``--params``) wins over Eq. (3).
    At the stored parameters Eq. (3) gives the stored (identified) ``m2``.
    """
    q = dict(p)
    m = reduced_mass(q["J_r"], q["i"], q["n_p"], q["R_r"])
    for k in ("m2", "m3"):
        if p.sources.get(k) != "set by user":
            q[k] = m
    check(q)
    return q


def check_differential(p) -> None:
    """The car-differential's own check
    (:attr:`brakelab.numeric.protocol.Model.check_physics`):
    whole n_p; the pump mass of Eq. (3) from J_r, i, n_p, R_r within m2's range (the
    message names the input, not the derived m2), unless m2 and m3 are given."""
    V.integer(p, "n_p")
    m = reduced_mass(p["J_r"], p["i"], p["n_p"], p["R_r"])
    src = getattr(p, "sources", {})
    if all(src.get(k) == "set by user" for k in ("m2", "m3")):
        return  # masses given explicitly win over Eq. (3)
    spec = SPECS["m2"]
    try:
        spec.check(m)
    except ParameterError:
        n = V.given(p, ("i", "J_r", "n_p", "R_r"))
        u = {"J_r": "kg*m**2", "R_r": "m"}.get(n, "")
        raise ParameterError(
            n,
            f"{p[n]:g}",
            u,
            f"with J_r = {p['J_r']:g} kg*m**2, i = {p['i']:g}, n_p = {p['n_p']:g}, "
            f"R_r = {p['R_r']:g} m Eq. (3) gives the pump mass m2 = J_r i**2 n_p / "
            f"R_r**2 = {m:.4g} kg, outside {spec.allowed()}",
        ) from None


#: the one case of paper A: the GAZ-3110 of ``data/gaz3110.toml``
CASE = "gaz3110"


def _case(keys):
    def load(name: str, **changes) -> Params:
        if name != CASE:
            raise ParameterError("case", name, "", f"{CASE} (paper A's one parameter set)")
        p = parameters(keys)
        return p.replace(**changes) if changes else p

    return load


def _model(name: str, summary: str, keys, **kw) -> Model:
    return Model(
        name=name,
        summary=summary,
        specs={k: SPECS[k] for k in keys},
        case=CASE,
        cases=lambda: [CASE],
        load=_case(keys),
        solver=simulate,
        metrics=(
            "braking_time",
            "braking_distance",
            "period",
            "force_amplitude",
            "speed_amplitude",
            "decay_time",
            "energy_residual",
        ),
        options={"rtol": 1e-8, "method": CLI_METHOD},
        tight={"rtol": 1e-9},
        convergence_keys=("braking_time", "braking_distance", "period", "force_amplitude"),
        t_max=CAR_T_MAX,
        **kw,
    )


#: paper A's two brakes on the model protocol (:mod:`brakelab.numeric.protocol`); the car
#: starts moving with its links relaxed: no static state
STANDARD = _model(
    "car-standard",
    "paper A: 3-mass car brake, standard system (constant F_T per wheel), Eq. (4)",
    STANDARD_KEYS,
    prepare=_standard_inputs,
)
DIFFERENTIAL = _model(
    "car-differential",
    "paper A: 3-mass car brake, differential system (one pressure, Eqs. 4-6)",
    DIFFERENTIAL_KEYS,
    prepare=_differential_inputs,
    check_physics=check_differential,
)
MODELS = (STANDARD, DIFFERENTIAL)
