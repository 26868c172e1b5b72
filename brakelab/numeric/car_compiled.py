"""The compiled solver path of paper A's car: the generated right-hand side and a hybrid
(stick/slip) Dormand-Prince integrator compiled together by numba.

scipy's ``solve_ivp`` returns to Python at every step, calls the right-hand side and
every event function as Python functions, and the stick/slip switching of the pumps
makes :class:`brakelab.numeric.car._Run` start a new ``solve_ivp`` at every switch
(about seven per braking). Here the right-hand side and the force expressions that
:func:`scalar_functions` lambdifies from :func:`brakelab.symbolic.car.state_model`
(``modules="math"``, the same expressions as :func:`brakelab.numeric.car.generated`)
are written with the integrator into one module beside the generated code
(``<cache>/generated/car_compiled_*.py``, keyed by the generated source, this module and
the numba version) and compiled by numba with its on-disk cache: a warm process loads
machine code, it does not compile it.

The integrator is scipy's ``RK45`` step for step (the Dormand-Prince 5(4) tableau, the
error norm ``rms(err / (atol + rtol max(|y|, |y_new|)))``, the step factor
``0.9 err**(-1/5)`` within [0.2, 10], no growth right after a rejected step, the same
first-step rule at every segment start, the quartic dense output of each step), and the
events are ``solve_ivp``'s: an event function changes sign between two step ends in its
direction, its root is found on that step's dense output (to ``4 eps``), the first
terminal one ends the segment. The events and the switching are those of
:class:`brakelab.numeric.car._Run` (the car stops; a sliding pump stops and sticks or
slides back; a stuck pump breaks away; the extrema of ``F_C12`` and of ``v1 - v2``; the
decay of the elastic amplitude), decided inside the compiled loop: no Python between
segments. What it returns (steps with their dense-output coefficients, segments with
their modes, events) is what ``_Run.run`` keeps, so the samples and metrics are made by
the same Python code for both paths.

Only the non-stiff systems (``standard``, ``steady``) take this path; the compressible
reading of Eq. (6) is stiff (``beta V/(C_DR + C_U)`` ~ 0.1 ms) and stays on scipy's
Radau. ``BRAKELAB_COMPILED=off``, ``BRAKELAB_CACHE=off`` or numba missing:
:func:`brakelab.numeric.compiled.available` is False and the car solves with scipy.
"""

from __future__ import annotations

import functools

import numpy as np

from brakelab.codegen import FORMAT, function_source, generated, numeric_function

#: the systems this path integrates (explicit method: not the stiff compressible reading)
SYSTEMS = ("standard", "steady")

#: status codes of the compiled run
STATUS = {
    0: "reached the end time",
    1: "the car stopped",
    -1: "step size too small",
    -2: "budget of right-hand-side evaluations spent",
    -3: "more than the allowed stick/slip switches",
}

#: event kinds, as the compiled loop numbers them (``_Run._events`` names them)
KINDS = ("stop", "slide2", "slide3", "break2", "break3", "dF", "dw", "decay")


@generated  # kept on disk as source: a warm process neither derives nor imports sympy
def scalar_functions(system: str) -> dict:
    """The right-hand side and the forces of ``system`` lambdified for scalar calls
    (``modules="math"``: plain arithmetic that numba compiles), from the same
    :func:`brakelab.symbolic.car.state_model` as :func:`brakelab.numeric.car.generated`."""
    from brakelab.symbolic import car as S

    sm = S.state_model(system)
    args = [*sm.states, *sm.modes, *sm.params]
    return {
        "rhs": numeric_function(
            tuple(sm.rhs),
            args,
            f"rhs_{system}_scalar",
            f"State derivatives, paper A Eq. (4), {system} brake.",
            "list of state derivatives (SI)",
            modules="math",
        ),
        "forces": numeric_function(
            tuple(sm.forces[k] for k in ("F_T2", "F_T3")),
            args,
            f"braking_forces_{system}_scalar",
            "Braking forces F_T2, F_T3 [N] (magnitudes).",
            "[N]",
            modules="math",
        ),
        "states": tuple(s.name for s in sm.states),
        "params": tuple(s.name for s in sm.params),
    }


# The compiled part, in two modules. Each system's (``_SYSTEM``): its generated right-hand
# side and braking forces wrapped as ``rhs(y, m, pv)`` and ``forces(y, m, pv)`` of one
# explicit type (:data:`CAR_TYPES`), small to compile. The hybrid integrator's
# (``_INTEGRATOR``), one for both systems: it takes ``rhs`` and ``forces`` as first-class
# functions (called through their address, the arithmetic unchanged), so numba compiles
# it once per cache folder, not once per system (it was most of a system's compilation).
# ``aux``: C_T [N/m], F_CT [N], m1, m2 [kg], k_B [N s^2/m^2], omega_s [rad/s], the decay
# level [N] (DECAY_FRACTION A0). Modes m: d2, d3, s2, s3.
CAR_TYPES = (
    "from numba import boolean, float64, int64, types",
    "CAR_SIGNATURE = float64[::1](float64[::1], float64[::1], float64[::1])",
    "CAR_FUNCTION = types.FunctionType(CAR_SIGNATURE)",
)

_SYSTEM = """
@njit(CAR_SIGNATURE, cache=True)
def rhs(y, m, pv):
    r = rhs_core({ys}, m[0], m[1], m[2], m[3], {ps})
    dy = np.empty({n})
{assign}
    return dy


@njit(CAR_SIGNATURE, cache=True)
def forces(y, m, pv):
    r = forces_core({ys}, m[0], m[1], m[2], m[3], {ps})
    out = np.empty(2)
    out[0] = r[0]
    out[1] = r[1]
    return out
"""

_INTEGRATOR = '''
@njit(cache=True)
def braking_force(forces, y, m, pv, k):
    return forces(y, m, pv)[k]


@njit(cache=True)
def amplitude(forces, y, m, pv, aux):
    """Elastic in-phase mode amplitude [N] (brakelab.numeric.car._Run.amplitude)."""
    F2 = m[0] * (braking_force(forces, y, m, pv, 0) + aux[1])
    FB = aux[4] * y[3] ** 2
    Fqs = (F2 / aux[3] - FB / aux[2]) / (1 / aux[3] + 2 / aux[2])
    Fc = aux[0] * (y[0] - y[1])
    return math.hypot(Fc - Fqs, aux[0] * (y[3] - y[4]) / aux[5])


@njit(cache=True)
def event(rhs, forces, kind, y, m, pv, aux):
    """The event functions of brakelab.numeric.car._Run._events, by kind number."""
    if kind == 0:                      # stop: v1 = 0
        return y[3]
    if kind == 1 or kind == 2:         # a sliding pump stops: v_j = 0
        return y[3 + kind]
    if kind == 3 or kind == 4:         # a stuck pump breaks away: |link| = F_Tj + F_CT
        j = kind - 1
        return (abs(aux[0] * (y[0] - y[j - 1]))
                - (braking_force(forces, y, m, pv, j - 2) + aux[1]))
    if kind == 5:                      # extrema of F_C12: v1 - v2 = 0
        return y[3] - y[4]
    if kind == 6:                      # extrema of v1 - v2
        d = rhs(y, m, pv)
        return d[3] - d[4]
    return amplitude(forces, y, m, pv, aux) - aux[6]


@njit(cache=True)
def curvature(rhs, kind, y, m, pv):
    """Sign of the second derivative at an extremum event (-1: a maximum)."""
    d = rhs(y, m, pv)
    if kind == 5:
        return math.copysign(1.0, d[3] - d[4])
    if kind == 6:
        h = 1e-6
        z = np.empty(y.shape[0])
        for i in range(y.shape[0]):
            z[i] = y[i] + h * d[i]
        d2 = rhs(z, m, pv)
        return math.copysign(1.0, (d2[3] - d2[4]) - (d[3] - d[4]))
    return 0.0


@njit(cache=True)
def dense(x, h, y0, Q):
    """scipy RK45's quartic dense output at x = (t - t_old)/h of one step."""
    n = y0.shape[0]
    out = np.empty(n)
    x2 = x * x
    x3 = x2 * x
    x4 = x3 * x
    for i in range(n):
        out[i] = y0[i] + h * (Q[i, 0] * x + Q[i, 1] * x2 + Q[i, 2] * x3 + Q[i, 3] * x4)
    return out


@njit(cache=True)
def root(rhs, forces, kind, ta, tb, ga, h, y0, Q, m, pv, aux):
    """The event's root in [ta, tb] on the step's dense output (bisection to 4 eps, the
    tolerance solve_ivp asks of brentq)."""
    t0 = ta
    if ga == 0.0:
        return ta
    gb = event(rhs, forces, kind, dense((tb - t0) / h, h, y0, Q), m, pv, aux)
    if gb == 0.0:
        return tb
    a, b = ta, tb
    for _ in range(200):
        c = 0.5 * (a + b)
        if b - a <= 8.881784197001252e-16 * (1.0 + abs(c)):
            return c
        gc = event(rhs, forces, kind, dense((c - t0) / h, h, y0, Q), m, pv, aux)
        if gc == 0.0:
            return c
        if (gc > 0) == (ga > 0):
            a = c
        else:
            b = c
    return 0.5 * (a + b)


@njit(cache=True)
def initial_step(rhs, y, f, m, pv, T, t, rtol, atol):
    """scipy's select_initial_step for order 4 of the error estimate."""
    n = y.shape[0]
    interval = abs(T - t)
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        sc = atol[i] + abs(y[i]) * rtol
        d0 += (y[i] / sc) ** 2
        d1 += (f[i] / sc) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, interval)
    z = np.empty(n)
    for i in range(n):
        z[i] = y[i] + h0 * f[i]
    f1 = rhs(z, m, pv)
    d2 = 0.0
    for i in range(n):
        sc = atol[i] + abs(y[i]) * rtol
        d2 += ((f1[i] - f[i]) / sc) ** 2
    d2 = math.sqrt(d2 / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.2
    return min(100 * h0, h1, interval)


@njit(cache=True)
def stage(y, h, K, c, s):
    """y + h (c[0] K[0] + ... + c[s-1] K[s-1]): a Runge-Kutta stage's argument, from the
    stages of this attempt only (loops, not array expressions: each of those would be
    compiled apart)."""
    n = y.shape[0]
    out = np.empty(n)
    for i in range(n):
        acc = 0.0
        for r in range(s):
            acc += c[r] * K[r, i]
        out[i] = y[i] + h * acc
    return out


@njit(cache=True)
def grow1(a):
    b = np.empty(2 * a.shape[0])
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


@njit(cache=True)
def grow1i(a):
    b = np.empty(2 * a.shape[0], np.int64)
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


@njit(cache=True)
def grow2(a):
    b = np.empty((2 * a.shape[0], a.shape[1]))
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            b[i, j] = a[i, j]
    return b


@njit(cache=True)
def grow3(a):
    b = np.empty((2 * a.shape[0], a.shape[1], a.shape[2]))
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            for r in range(a.shape[2]):
                b[i, j, r] = a[i, j, r]
    return b


@njit(cache=True)
def put(A, k, v):
    """A[k] = v for a row v of A (a loop: numba compiles a slice assignment as a
    function of its own, several seconds each)."""
    for i in range(v.shape[0]):
        A[k, i] = v[i]


@njit(cache=True)
def put2(A, k, M):
    """A[k] = M for a matrix M of the 3-D A."""
    for i in range(M.shape[0]):
        for j in range(M.shape[1]):
            A[k, i, j] = M[i, j]


# scipy RK45's tableau (Dormand-Prince 5(4)): row r of RK_A makes stage r from 0..r-1
RK_A = np.array([
    [0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]])
RK_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
E1, E3, E4, E5, E6, E7 = -71 / 57600, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40
PD = np.array([
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408,
     701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])


@njit((CAR_FUNCTION, CAR_FUNCTION, float64[::1], float64[::1], float64[::1], float64,
       float64, float64[::1], boolean, boolean, int64, int64), cache=True)
def run(rhs, forces, y0, pv, aux, T, rtol, atol, extrema, decay, max_nfev, max_seg):
    """The hybrid run (brakelab.numeric.car._Run.run): segments between stick/slip
    switches until the car stops or T [s]."""
    n = y0.shape[0]
    m = np.array([1.0, 1.0, 0.0, 0.0])
    cap = 512
    st = np.empty(cap)
    sh = np.empty(cap)
    sy = np.empty((cap, n))
    sq = np.empty((cap, n, 4))
    sseg = np.empty(cap, np.int64)
    ns = 0
    ecap = 128
    ek = np.empty(ecap, np.int64)
    et = np.empty(ecap)
    ey = np.empty((ecap, n))
    ec = np.empty(ecap)
    ne = 0
    segt = np.empty((max_seg, 2))
    segm = np.empty((max_seg, 4))
    nseg = 0
    stick = np.empty((max_seg, 2))
    nstick = 0
    kinds = np.empty(8, np.int64)
    dirs = np.empty(8)
    g_old = np.empty(8)
    g_new = np.empty(8)
    roots = np.empty(8)
    act = np.zeros(8, np.bool_)
    K = np.zeros((7, n))
    Q = np.empty((n, 4))
    t = 0.0
    y = y0.copy()
    nfev = 0
    status = 0
    stopped = -1.0
    while t < T and stopped < 0:
        if nseg >= max_seg:
            status = -3
            break
        nk = 0
        kinds[nk] = 0
        dirs[nk] = -1.0
        nk += 1
        for k in range(2):
            if m[2 + k] == 0:
                kinds[nk] = 1 + k
                dirs[nk] = -m[k]
            else:
                kinds[nk] = 3 + k
                dirs[nk] = 1.0
            nk += 1
        if extrema:
            kinds[nk] = 5
            dirs[nk] = 0.0
            nk += 1
            kinds[nk] = 6
            dirs[nk] = 0.0
            nk += 1
        if decay:
            kinds[nk] = 7
            dirs[nk] = -1.0
            nk += 1
        for e in range(nk):
            g_old[e] = event(rhs, forces, kinds[e], y, m, pv, aux)
        segt[nseg, 0] = t
        put(segm, nseg, m)
        f = rhs(y, m, pv)
        h_abs = initial_step(rhs, y, f, m, pv, T, t, rtol, atol)
        nfev += 2
        ended = False
        while t < T and not ended:
            min_step = 10 * abs(np.nextafter(t, np.inf) - t)
            if h_abs < min_step:
                h_abs = min_step
            rejected = False
            accepted = False
            while not accepted:
                if h_abs < min_step:
                    status = -1
                    break
                t_new = t + h_abs
                if t_new > T:
                    t_new = T
                h = t_new - t
                h_abs = abs(h)
                put(K, 0, f)
                for r in range(1, 6):
                    put(K, r, rhs(stage(y, h, K, RK_A[r], r), m, pv))
                y_new = stage(y, h, K, RK_B, 6)
                f_new = rhs(y_new, m, pv)
                put(K, 6, f_new)
                nfev += 6
                s = 0.0
                for i in range(n):
                    e_i = h * (E1 * K[0, i] + E3 * K[2, i] + E4 * K[3, i] + E5 * K[4, i]
                               + E6 * K[5, i] + E7 * K[6, i])
                    sc = atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol
                    s += (e_i / sc) ** 2
                err = math.sqrt(s / n)
                if err < 1:
                    if err == 0:
                        fac = 10.0
                    else:
                        fac = min(10.0, 0.9 * err ** -0.2)
                    if rejected:
                        fac = min(1.0, fac)
                    h_abs *= fac
                    accepted = True
                else:
                    h_abs *= max(0.2, 0.9 * err ** -0.2)
                    rejected = True
            if status < 0:
                break
            # the step's dense output, kept
            for i in range(n):
                for j in range(4):
                    acc = 0.0
                    for r in range(7):
                        acc += K[r, i] * PD[r, j]
                    Q[i, j] = acc
            if ns >= st.shape[0]:
                st = grow1(st)
                sh = grow1(sh)
                sy = grow2(sy)
                sq = grow3(sq)
                sseg = grow1i(sseg)
            st[ns] = t
            sh[ns] = h
            put(sy, ns, y)
            put2(sq, ns, Q)
            sseg[ns] = nseg
            ns += 1
            if nfev > max_nfev:
                t = t_new
                y = y_new
                status = -2
                break
            # events between the step ends (solve_ivp's find_active_events)
            n_act = 0
            for e in range(nk):
                g_new[e] = event(rhs, forces, kinds[e], y_new, m, pv, aux)
                up = g_old[e] <= 0 and g_new[e] >= 0
                down = g_old[e] >= 0 and g_new[e] <= 0
                a = (up and dirs[e] > 0) or (down and dirs[e] < 0) or ((up or down)
                                                                       and dirs[e] == 0)
                act[e] = a
                if a:
                    roots[e] = root(rhs, forces, kinds[e], t, t_new, g_old[e], h, y, Q, m, pv,
                                    aux)
                    n_act += 1
            if n_act == 0:
                t = t_new
                y = y_new
                f = f_new
                for e in range(nk):
                    g_old[e] = g_new[e]
                continue
            t_term = np.inf
            for e in range(nk):
                if act[e] and kinds[e] <= 4 and roots[e] < t_term:
                    t_term = roots[e]
            for e in range(nk):   # the events up to the first terminal one
                if act[e] and kinds[e] >= 5 and roots[e] <= t_term:
                    if ne >= et.shape[0]:
                        ek = grow1i(ek)
                        et = grow1(et)
                        ey = grow2(ey)
                        ec = grow1(ec)
                    ye = dense((roots[e] - t) / h, h, y, Q)
                    ek[ne] = kinds[e]
                    et[ne] = roots[e]
                    put(ey, ne, ye)
                    ec[ne] = curvature(rhs, kinds[e], ye, m, pv)
                    ne += 1
            if t_term == np.inf:
                t = t_new
                y = y_new
                f = f_new
                for e in range(nk):
                    g_old[e] = g_new[e]
                continue
            # a terminal event: the segment ends there; switch (_Run.run's "hit")
            y = dense((t_term - t) / h, h, y, Q)
            t = t_term
            segt[nseg, 1] = t
            nseg += 1
            ended = True
            tol = 1e-12 * max(1.0, t)
            mo = m.copy()
            for e in range(nk):
                if not (act[e] and kinds[e] <= 4 and abs(roots[e] - t_term) <= tol):
                    continue
                kd = kinds[e]
                if kd == 0:
                    stopped = t
                    y[3] = 0.0
                elif kd <= 2:                    # _Run._slide_ended
                    j = kd + 1
                    k = j - 2
                    y[2 + j] = 0.0
                    Fm = braking_force(forces, y, mo, pv, k)
                    link = aux[0] * (y[0] - y[j - 1])
                    if abs(link) <= Fm + aux[1]:
                        m[2 + k] = 1.0
                        stick[nstick, 0] = t
                        stick[nstick, 1] = j
                        nstick += 1
                    else:
                        m[k] = math.copysign(1.0, link)
                else:                            # _Run._break_away
                    j = kd - 1
                    k = j - 2
                    m[2 + k] = 0.0
                    m[k] = math.copysign(1.0, aux[0] * (y[0] - y[j - 1]))
        if not ended:
            segt[nseg, 1] = t
            nseg += 1
        if status < 0:
            break
    if status == 0 and stopped >= 0:
        status = 1
    return (st[:ns].copy(), sh[:ns].copy(), sy[:ns].copy(), sq[:ns].copy(),
            sseg[:ns].copy(), segt[:nseg].copy(), segm[:nseg].copy(), ek[:ne].copy(),
            et[:ne].copy(), ey[:ne].copy(), ec[:ne].copy(), stick[:nstick].copy(), y,
            t, stopped, status, nfev)
'''


def module_source(system: str) -> str:
    """The source of the compiled module of ``system``: the generated scalar right-hand
    side and forces, wrapped as ``rhs`` and ``forces`` of :data:`CAR_TYPES` (integrated by
    the shared :func:`integrator_source`)."""
    g = scalar_functions(system)
    rhs_body, rhs_imp = function_source(g["rhs"], "_rhs_core")
    f_body, f_imp = function_source(g["forces"], "_forces_core")
    n = len(g["states"])
    wrappers = _SYSTEM.format(
        ys=", ".join(f"y[{i}]" for i in range(n)),
        ps=", ".join(f"pv[{i}]" for i in range(len(g["params"]))),
        n=n,
        assign="\n".join(f"    dy[{i}] = r[{i}]" for i in range(n)),
    )
    return "\n".join(
        [
            f'"""Compiled by brakelab.numeric.car_compiled for the {system} brake '
            'of paper A; do not edit."""',
            f"FORMAT = {FORMAT!r}",
            "import math",
            "import numpy as np",
            "from numba import njit",
            CAR_TYPES[0],
            CAR_TYPES[1],
            *sorted(set(rhs_imp) | set(f_imp)),
            "",
            rhs_body,
            f_body,
            "rhs_core = njit(cache=True)(_rhs_core)",
            "forces_core = njit(cache=True)(_forces_core)",
            wrappers,
        ]
    )


def integrator_source() -> str:
    """The source of the hybrid integrator's module, with no system in it: ``run(rhs,
    forces, ...)`` takes a system's compiled ``rhs`` and ``forces`` (:func:`kernel`) as
    first-class functions, so numba compiles it once per cache folder."""
    return "\n".join(
        [
            '"""The hybrid integrator of brakelab.numeric.car_compiled; do not edit."""',
            f"FORMAT = {FORMAT!r}",
            "import math",
            "import numpy as np",
            "from numba import njit",
            *CAR_TYPES,
            _INTEGRATOR,
        ]
    )


@functools.cache
def kernel(system: str):
    """The compiled module of ``system`` (``rhs``, ``forces``; written and imported once
    per process; numba's cache keeps the machine code across processes)."""
    if system not in SYSTEMS:
        raise ValueError(f"the compiled car path integrates {SYSTEMS}, not {system!r}")
    from brakelab.numeric.compiled import import_source

    stem = _stems(system)[0]
    return import_source(module_source(system), stem, f"_brakelab_{stem}")


@functools.cache
def _integrator_stem() -> str:
    """The kept file stem of the integrator's module (keyed by its source)."""
    from brakelab.numeric.compiled import source_key

    return f"car_integrator_{source_key(integrator_source(), __file__)}"


@functools.cache
def _stems(system: str) -> tuple[str, str]:
    """The kept file stems of ``system``'s module and of the integrator's."""
    from brakelab.numeric.compiled import source_key

    return f"car_compiled_{system}_{source_key(module_source(system), __file__)}", (
        _integrator_stem()
    )


def _ready_file(system: str):
    """The mark that ``system``'s machine code is in numba's cache (written once a
    process has run it, :func:`integrate`); None without a cache folder."""
    from brakelab.codegen import generated_dir

    d = generated_dir()
    return None if d is None else d / f"{'+'.join(_stems(system))}.ready"


def kept(system: str) -> bool:
    """Is ``system``'s machine code kept (loading it costs ~0.5 s, compiling it ~15 s)?"""
    f = _ready_file(system)
    return f is not None and f.is_file()


#: the process compiling the kernels beside this one (:func:`build_beside`), if started
_BESIDE: list = []

#: a build mark older than this [s] is a build that died: another may start
BUILD_STALE = 600.0


def build_beside() -> bool:
    """Compile the kernels of :data:`SYSTEMS` that are not :func:`kept` in a process of
    their own, beside this one (at most one per cache folder at a time: a mark file
    created exclusively, stale after :data:`BUILD_STALE`); returns whether one runs now.
    Until it has kept them, :func:`brakelab.numeric.car.simulate` takes scipy's path: a
    slider panel answers at once on it (~0.3 s a run) instead of waiting ~15 s for numba."""
    import os
    import subprocess
    import sys
    import time

    from brakelab.codegen import generated_dir

    if _BESIDE and _BESIDE[0].poll() is None:
        return True
    todo = [s for s in SYSTEMS if not kept(s)]
    d = generated_dir()
    if not todo or d is None:
        return False
    mark = _build_mark()
    try:
        d.mkdir(parents=True, exist_ok=True)
        if mark.is_file() and time.time() - mark.stat().st_mtime > BUILD_STALE:
            mark.unlink(missing_ok=True)
        fd = os.open(mark, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        os.close(fd)
    except OSError:  # another process builds them (or the folder is read-only)
        return False
    code = (
        "import sys\n"
        "from brakelab.numeric import car_compiled as K\n"
        "try:\n"
        "    [K.warm(s) for s in sys.argv[1:]]\n"
        "finally:\n"
        "    K._build_mark().unlink(missing_ok=True)\n"
    )
    try:
        _BESIDE[:] = [
            subprocess.Popen(
                [sys.executable, "-c", code, *todo],
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
        ]
    except OSError:
        mark.unlink(missing_ok=True)
        return False
    return True


def _build_mark():
    """The mark of a build beside in progress (:func:`build_beside`)."""
    from brakelab.codegen import generated_dir

    return generated_dir() / "car_compiled.building"


@functools.cache
def integrator():
    """The module of :func:`integrator_source` (``run``; one per process, its machine
    code in numba's cache)."""
    from brakelab.numeric.compiled import import_source

    stem = _integrator_stem()
    return import_source(integrator_source(), stem, f"_brakelab_{stem}")


class StepsDense:
    """The dense output of a run of steps (scipy RK45's quartic per step), callable on
    times ``tt`` [s] -> states x times."""

    def __init__(self, t0, h, y0, Q):
        self.t0, self.h, self.y0, self.Q = t0, h, y0, Q

    def __call__(self, tt):
        tt = np.atleast_1d(np.asarray(tt, dtype=float))
        i = np.clip(np.searchsorted(self.t0, tt, side="right") - 1, 0, len(self.t0) - 1)
        h = self.h[i]
        x = ((tt - self.t0[i]) / h)[:, None]
        Q = self.Q[i]  # times x n x 4
        poly = (((Q[:, :, 3] * x + Q[:, :, 2]) * x + Q[:, :, 1]) * x + Q[:, :, 0]) * x
        return (self.y0[i] + h[:, None] * poly).T


def integrate(system, y0, pv, aux, T, rtol, atol, extrema, decay, max_nfev, max_seg):
    """Run the compiled hybrid integration; returns a dict of the run (see
    ``_INTEGRATOR``'s ``run``): ``steps`` (t_old, h, y_old, Q, segment of each step),
    ``segments`` ((t_start, t_end), modes), ``events`` (kind, t, y, curvature), ``stick`` (t, j),
    ``y_end``, ``t_end``, ``stopped`` (None if not), ``status``, ``nfev``."""
    mod = kernel(system)
    c = np.ascontiguousarray
    (
        st,
        sh,
        sy,
        sq,
        sseg,
        segt,
        segm,
        ek,
        et,
        ey,
        ec,
        stick,
        y_end,
        t_end,
        stopped,
        status,
        nfev,
    ) = integrator().run(
        mod.rhs,
        mod.forces,
        c(y0, float),
        c(pv, float),
        c(aux, float),
        float(T),
        float(rtol),
        c(atol, float),
        bool(extrema),
        bool(decay),
        int(max_nfev),
        int(max_seg),
    )
    _mark_kept(system)
    return {
        "steps": (st, sh, sy, sq, sseg),
        "segments": (segt, segm),
        "events": (ek, et, ey, ec),
        "stick": stick,
        "y_end": y_end,
        "t_end": float(t_end),
        "stopped": None if stopped < 0 else float(stopped),
        "status": int(status),
        "nfev": int(nfev),
    }


def warm(system: str) -> None:
    """Load the machine code of ``system``'s kernel now: numba loads it from its cache at
    the first call (about 0.5 s in a fresh process, with numba's own start), which a
    slider panel pays when it is built rather than at the first move (its first figure
    may come from the results cache). One step of a unit problem; nothing is kept."""
    g = scalar_functions(system)
    n = len(g["states"])
    y = np.zeros(n)
    y[3:6] = 1.0
    integrate(
        system,
        y,
        np.ones(len(g["params"])),
        np.ones(7),
        1e-9,
        1e-3,
        np.full(n, 1e-3),
        False,
        False,
        100,
        2,
    )


def _mark_kept(system: str) -> None:
    """Mark ``system``'s machine code as kept (:func:`kept`) in the cache folder of now:
    it has run here, so numba has it in its cache."""
    f = _ready_file(system)
    if f is not None and not f.is_file():
        try:
            f.parent.mkdir(parents=True, exist_ok=True)
            f.touch()
        except OSError:  # a read-only cache: it is only not marked
            pass
