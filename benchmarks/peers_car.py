"""Paper A's three-mass system (standard brake, both pumps sliding) written three ways.

- **brakelab**: the functions :func:`brakelab.numeric.car.generated` lambdifies from
  the Lagrange derivation (:mod:`brakelab.symbolic.car`);
- **hand-written**: the same Eq. (4) typed as a numpy function;
- **PyDy**: the same particles, springs and forces through
  ``sympy.physics.mechanics.KanesMethod`` and ``pydy.system.System``, with the
  ``lambdify`` code generator and, where it builds, the ``cython`` one.

All three are solved by ``scipy.integrate.solve_ivp`` with the same method and
tolerances over the same interval (0 to ``T_END`` = 5 s, before the car stops at
about 6.2 s and while both pumps still slide, so the mode flags of the hybrid model
stay constant), from the same initial state; :func:`check` proves the trajectories
agree before anything is timed. PyDy's own ``System.integrate`` (LSODA via odeint)
is timed too.

    .venv/bin/python benchmarks/peers_car.py      # check, then print the ratio table

States (SI): X1, X2, X3 [m], v1, v2, v3 [m/s]; brakelab and the hand-written version
also integrate the work of the resistances W_R and of the brakes W_T [J] (the energy
audit brakelab's model carries), PyDy only the six mechanical states.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))

T_END = 5.0  # [s] end of the compared interval
RTOL = 1e-8  # [-] as brakelab.numeric.car.simulate's default
METHOD = "RK45"  # brakelab's choice for the non-stiff standard brake
#: agreement of the right-hand sides at random states: max |difference| / max |value|;
#: the same formulas in a different order of operations: round-off only
AGREE_RHS = 1e-12
#: agreement asked of every trajectory: max |difference| / max |state| over the 6
#: mechanical states at 200 times. Against a DOP853 rtol 1e-13 reference, brakelab's
#: and the hand-written 8-state solves are within 9e-7, PyDy's 6-state solve within
#: 4.4e-5 (without the work states RK45's error control takes larger steps); 1e-4 is a
#: bound that a wrong sign or coefficient (changes of order 1e-2 and more) cannot pass.
AGREE = 1e-4


def params() -> dict:
    from _common import car_params

    return car_params("standard")


def y0(p, n=8) -> np.ndarray:
    y = np.zeros(n)
    y[3:6] = p["v0"]
    return y


def atol(n=8) -> np.ndarray:
    """brakelab's absolute tolerances: rtol x 1 m, 1 m/s; x 100 J for the work states."""
    return RTOL * np.array([1, 1, 1, 1, 1, 1, 1e2, 1e2][:n], dtype=float)


# --- brakelab ------------------------------------------------------------------------------
def brakelab_rhs(p):
    from brakelab.numeric import car as C

    g = C.generated("standard")
    pv = [float(p[k]) for k in g["params"]]
    f = g["rhs"]
    modes = (1.0, 1.0, 0.0, 0.0)  # both pumps sliding forward (d = +1, s = 0)

    def rhs(t, y):
        return np.array(f(*y, *modes, *pv), dtype=float)

    return rhs


# --- hand-written ----------------------------------------------------------------------
def hand_rhs(p):
    """Eq. (4) by hand.

    ``m1 a1 = -C_T (X1 - X2) - C_T (X1 - X3) - k_B v1^2``,
    ``m_j a_j = C_T (X1 - X_j) - F_T - F_CT`` [N]; work rates [W].
    """
    m1, m2, m3, C_T = p["m1"], p["m2"], p["m3"], p["C_T"]
    k_B, F_CT, F_T = p["k_B"], p["F_CT"], p["F_T"]

    def rhs(t, y):
        X1, X2, X3, v1, v2, v3 = y[:6]
        F12, F13 = C_T * (X1 - X2), C_T * (X1 - X3)
        FB = k_B * v1 * v1
        return np.array(
            [
                v1,
                v2,
                v3,
                (-F12 - F13 - FB) / m1,
                (F12 - F_T - F_CT) / m2,
                (F13 - F_T - F_CT) / m3,
                FB * v1 + F_CT * (v2 + v3),
                F_T * (v2 + v3),
            ]
        )

    return rhs


def hand_braking(p, rtol=RTOL):
    """The whole braking of the standard brake by hand: Eq. (4) with Coulomb pumps, typed
    as numpy, solved by ``solve_ivp`` (RK45) segment by segment between the stick/slip
    switches (a pump stops: it sticks while ``|C_T (X1 - Xj)| <= F_T + F_CT``, else it
    slides back; a stuck pump breaks away when the link wins; the car stops at v1 = 0).
    As in brakelab's Eq. (4), the brake force turns with the sliding direction ``d`` and
    the car's resistance ``F_CT`` on a pump row always acts backwards.

    Returns ``(braking_time [s], braking_distance [m], switches)``; the hand-written
    peer of brakelab's hybrid run (what it does, not its extrema, decay or samples).
    """
    m = np.array([p["m1"], p["m2"], p["m3"]])
    C_T, k_B, F_CT, F_T = p["C_T"], p["k_B"], p["F_CT"], p["F_T"]
    d = [1.0, 1.0]  # sliding directions of pumps 2, 3
    s = [0.0, 0.0]  # 1: stuck

    def rhs(t, y):
        X1, X2, X3, v1, v2, v3 = y[:6]
        F12, F13 = C_T * (X1 - X2), C_T * (X1 - X3)
        FB = k_B * v1 * v1
        return np.array(
            [
                v1,
                v2,
                v3,
                (-F12 - F13 - FB) / m[0],
                (1 - s[0]) * (F12 - d[0] * F_T - F_CT) / m[1],
                (1 - s[1]) * (F13 - d[1] * F_T - F_CT) / m[2],
                FB * v1 + F_CT * (d[0] * v2 + d[1] * v3),
                F_T * (d[0] * v2 + d[1] * v3),
            ]
        )

    def events():
        def stop(t, y):
            return y[3]

        stop.terminal, stop.direction = True, -1
        out = [stop]
        for k in (0, 1):
            if s[k] == 0:

                def slide(t, y, k=k):
                    return y[4 + k]

                slide.terminal, slide.direction = True, -d[k]
                out.append(slide)
            else:

                def brk(t, y, k=k):
                    return abs(C_T * (y[0] - y[1 + k])) - (F_T + F_CT)

                brk.terminal, brk.direction = True, 1
                out.append(brk)
        return out

    y = y0(p)
    t0, switches = 0.0, 0
    while True:
        ev = events()
        sol = solve_ivp(rhs, (t0, 120.0), y, method=METHOD, rtol=rtol, atol=atol(), events=ev)
        t0, y = sol.t[-1], sol.y[:, -1].copy()
        if sol.status != 1:
            raise RuntimeError("the car did not stop")
        if len(sol.t_events[0]):
            return t0, y[0], switches
        switches += 1
        # every pump at its switch: the one whose event ended the segment, and the other
        # if it is there too (equal pumps stop together; solve_ivp ends the segment at
        # the first root and would miss the second one, a few ulp later)
        for k in (0, 1):
            link = C_T * (y[0] - y[1 + k])
            if s[k] == 0 and (len(sol.t_events[1 + k]) or d[k] * y[4 + k] <= atol()[4]):
                y[4 + k] = 0.0  # the pump stopped
                if abs(link) <= F_T + F_CT:
                    s[k] = 1.0
                else:
                    d[k] = float(np.sign(link))
            elif s[k] == 1 and (len(sol.t_events[1 + k]) or abs(link) > F_T + F_CT):
                s[k], d[k] = 0.0, float(np.sign(link))  # it breaks away


#: agreement asked of the hand-written braking with brakelab's (braking time and
#: distance, relative): both solve Eq. (4) by RK45 at rtol 1e-8 with the same events,
#: so they part by the solvers' tolerance (measured 1e-13); 1e-6 fails a wrong force,
#: sign or switching rule (changes of 1e-3 and more)
AGREE_BRAKING = 1e-6


def check_braking() -> dict:
    """brakelab's hybrid run (compiled and scipy paths) against :func:`hand_braking`."""
    from brakelab.numeric import car as C

    p = params()
    tb, xb, _ = hand_braking(p)
    out = {}
    for method in ("compiled", "scipy"):
        r = C.simulate.uncached(p, rtol=RTOL, method=method, extrema=False, decay=False)
        dt = abs(r.metrics["braking_time"] - tb) / tb
        dx = abs(r.metrics["braking_distance"] - xb) / xb
        out[method] = max(dt, dx)
        assert out[method] < AGREE_BRAKING, (method, dt, dx)
    return out


# --- PyDy ----------------------------------------------------------------------------------
@functools.cache
def pydy_system():
    """The three particles on a line, two springs C_T, the forces of Eq. (4) (Kane's method)."""
    import sympy as sp
    from pydy.system import System
    from sympy.physics.mechanics import KanesMethod, Particle, Point, ReferenceFrame, dynamicsymbols

    q = dynamicsymbols("X1:4")
    u = dynamicsymbols("v1:4")
    m = sp.symbols("m1:4", positive=True)
    C_T, k_B, F_CT, F_T = sp.symbols("C_T k_B F_CT F_T")
    N = ReferenceFrame("N")
    origin = Point("O")
    origin.set_vel(N, 0)
    pts = []
    for k in range(3):
        P = origin.locatenew(f"P{k}", q[k] * N.x)
        P.set_vel(N, u[k] * N.x)
        pts.append(P)
    bodies = [Particle(f"mass{k}", pts[k], m[k]) for k in range(3)]
    F12, F13 = C_T * (q[0] - q[1]), C_T * (q[0] - q[2])
    loads = [
        (pts[0], (-F12 - F13 - k_B * u[0] ** 2) * N.x),
        (pts[1], (F12 - F_T - F_CT) * N.x),
        (pts[2], (F13 - F_T - F_CT) * N.x),
    ]
    kane = KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=[q[k].diff() - u[k] for k in range(3)])
    kane.kanes_equations(bodies, loads)
    return kane, System, (m, C_T, k_B, F_CT, F_T)


def pydy_rhs(p, generator="lambdify"):
    """PyDy's generated ODE function wrapped for solve_ivp (states X1..3, v1..3)."""
    kane, System, (m, C_T, k_B, F_CT, F_T) = pydy_system()
    sys_ = System(kane)
    consts = {
        m[0]: p["m1"],
        m[1]: p["m2"],
        m[2]: p["m3"],
        C_T: p["C_T"],
        k_B: p["k_B"],
        F_CT: p["F_CT"],
        F_T: p["F_T"],
    }
    sys_.constants = consts
    f = sys_.generate_ode_function(generator=generator)
    cv = np.array([consts[c] for c in sys_.constants_symbols], dtype=float)

    def rhs(t, y):
        return f(y, t, cv)

    return rhs


def pydy_integrator(p, generator="lambdify", n=200):
    """PyDy's own path: ``System.integrate`` (scipy odeint, LSODA) on ``n`` output times.

    Returns a function of no arguments that integrates (the code is generated here,
    once, outside what is timed).
    """
    kane, System, (m, C_T, k_B, F_CT, F_T) = pydy_system()
    sys_ = System(kane)
    sys_.constants = {
        m[0]: p["m1"],
        m[1]: p["m2"],
        m[2]: p["m3"],
        C_T: p["C_T"],
        k_B: p["k_B"],
        F_CT: p["F_CT"],
        F_T: p["F_T"],
    }
    sys_.initial_conditions = {c: (p["v0"] if k >= 3 else 0.0) for k, c in enumerate(sys_.states)}
    sys_.times = np.linspace(0, T_END, n)
    sys_.generate_ode_function(generator=generator)
    return functools.partial(sys_.integrate, rtol=RTOL, atol=RTOL)


def cython_status() -> str:
    """'ok' if PyDy's Cython generator builds here, else the reason (one line)."""
    try:
        pydy_rhs(params(), "cython")
    except Exception as e:  # noqa: BLE001 - report why it does not build
        return f"{type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}"[:200]
    return "ok"


# --- solve and check -------------------------------------------------------------------
def solve(rhs, n=8):
    p = params()
    return solve_ivp(
        rhs, (0.0, T_END), y0(p, n), method=METHOD, rtol=RTOL, atol=atol(n), dense_output=True
    )


def versions(with_cython=None) -> dict:
    """name -> (rhs, number of states)."""
    p = params()
    v = {
        "brakelab": (brakelab_rhs(p), 8),
        "hand-written numpy": (hand_rhs(p), 8),
        "pydy lambdify": (pydy_rhs(p, "lambdify"), 6),
    }
    if with_cython is None:
        with_cython = cython_status() == "ok"
    if with_cython:
        v["pydy cython"] = (pydy_rhs(p, "cython"), 6)
    return v


def check(vs=None) -> dict:
    """Max relative difference of each version's trajectory from brakelab's (6 states).

    Raises AssertionError if any exceeds :data:`AGREE`, or if a pump stops within the
    interval (the comparison would then leave the sliding mode).
    """
    vs = vs or versions()
    rng = np.random.default_rng(0)
    ref_f = vs["brakelab"][0]
    for _ in range(50):
        y = rng.uniform(-1, 1, 8) * np.array([0.1, 0.1, 0.1, 30, 30, 30, 1e4, 1e4])
        a = ref_f(0.0, y)[:6]
        for name, (f, n) in vs.items():
            d = float(np.abs(np.asarray(f(0.0, y[:n]))[:6] - a).max() / np.abs(a).max())
            assert d < AGREE_RHS, f"{name}: right-hand side differs by {d:.1e}"
    t = np.linspace(0, T_END, 200)
    ref = solve(vs["brakelab"][0]).sol(t)[:6]
    assert ref[4].min() > 0 and ref[5].min() > 0, "a pump stops inside the interval"
    scale = np.abs(ref).max(axis=1, keepdims=True)
    out = {}
    for name, (f, n) in vs.items():
        y = solve(f, n).sol(t)[:6]
        out[name] = float((np.abs(y - ref) / scale).max())
        assert out[name] < AGREE, f"{name}: trajectory differs by {out[name]:.2e}"
    sol_p = pydy_integrator(params())()
    out["pydy System.integrate"] = float((np.abs(sol_p.T - ref) / scale).max())
    assert out["pydy System.integrate"] < AGREE, out
    return out


def _time(fn, repeat=5) -> float:
    from _common import median_time

    return median_time(fn, repeat)


def main() -> int:
    cs = cython_status()
    vs = versions(cs == "ok")
    diff = check(vs)
    p = params()
    y = y0(p)
    rows = []
    for name, (f, n) in vs.items():
        rows.append(
            (
                name,
                _time(lambda f=f, n=n: [f(0.0, y[:n]) for _ in range(1000)]) / 1000,
                _time(lambda f=f, n=n: solve(f, n)),
                diff[name],
            )
        )
    for gen in ("lambdify",) + (("cython",) if cs == "ok" else ()):
        rows.append(
            (
                f"pydy System.integrate ({gen})",
                float("nan"),
                _time(pydy_integrator(p, gen)),
                diff["pydy System.integrate"],
            )
        )
    b_rhs, b_sol = rows[0][1], rows[0][2]
    print(f"paper A 3-mass system, {METHOD} rtol {RTOL:g}, 0-{T_END:g} s; PyDy Cython: {cs}")
    print(
        f"{'version':<34}{'rhs [us]':>10}{'x brakelab':>11}{'solve [ms]':>12}"
        f"{'x brakelab':>11}{'max rel diff':>14}"
    )
    for name, r, s, d in rows:
        print(
            f"{name:<34}{r * 1e6:>10.2f}{r / b_rhs:>11.2f}{s * 1e3:>12.2f}{s / b_sol:>11.2f}"
            f"{d:>14.1e}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
