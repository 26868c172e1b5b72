"""The compiled solver path of the brake models: generated right-hand side and integrator
compiled together by numba.

scipy's ``solve_ivp`` returns to Python at every step and calls the right-hand side as a
Python function: for the TKT-300 braking (about 2,300 steps) that is nearly all of its
time. Here the fused right-hand side that :mod:`brakelab.codegen` generated for a model
(``_fused()`` of :mod:`brakelab.numeric.drum_brake` / ``disc_brake``; the ``rhs`` of a
variant of :mod:`brakelab.numeric.drum_brake_mbs`, whose work state is the integrated
power of its non-potential forces and whose output forces are evaluated by the
compiled ``outputs``) is written into a module beside the generated code
(``<cache>/generated/compiled_*.py``, keyed by the generated source, this module and the
numba version) and compiled by numba with its on-disk cache, so a warm process loads
machine code instead of compiling it; an explicit Dormand-Prince 5(4) integrator, one
module for every model (``compiled_integrator_*.py``), takes that ``rhs`` as a
first-class function: it is compiled once per cache folder, not once per model and
variant (it was about half of a variant's compilation).

The integrator is the one of scipy's ``RK45`` (the same tableau, the error norm
``rms(err / (atol + rtol max(|y|, |y_new|)))``, step factor ``0.9 err**(-1/5)`` within
[0.2, 10], no growth right after a rejected step, the same first-step rule and
``max_step``), so the hand-written RK45 peer differs from it only in being interpreted.
An explicit method suits the impact: while the linings strike the drum the accuracy
the peaks need sets a step as small as the stability limit would. After it, with the
linings pressed on the stiff contact, stability bounds the step (LSODA switches to BDF
and steps over it), so the cost grows linearly with the braking time; each step costs a
few microseconds here, against tens for a step of ``solve_ivp``. The stop is an event
on the drum speed, located inside the step on the cubic Hermite interpolant of the two
step ends (no re-solve); the state at the stop is that interpolant's.

``BRAKELAB_COMPILED=off``, ``BRAKELAB_CACHE=off`` or numba missing make :func:`available`
False; the models then solve with scipy as before, and ``tests/test_compiled.py``
checks that both paths give the same metrics.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import os
import sys
from pathlib import Path

import numpy as np

from brakelab.codegen import FORMAT, function_source, generated_dir

#: status codes of :func:`integrate`
STATUS = {
    0: "reached the end time",
    1: "stopped by the event",
    -1: "step size too small",
    -2: "too many steps",
}

#: the right-hand side of a two-lever model: the works of friction (T_B omega) and of T_R
_RHS_WORKS = """
@njit(RHS_SIGNATURE, cache=True)
def rhs(t, y, P, TR):
    r = core(t, {ys}, {ps})
    dy = np.empty({n})
{assign}
    dy[{w_f}] = r[{nq}] * y[{nq}]
    dy[{w_r}] = -TR * y[{nq}]
    return dy
"""

#: the right-hand side of a model whose fused function returns the power of its
#: non-potential forces (output ``power``): one work state. The drum speed is taken at
#: least 1e-150 rad/s: Coulomb's friction keeps the sense of sliding up to the stop (the
#: terminal event at zero speed), so the trial step that crosses zero sees no switch of
#: its sign (which would make the error estimate reject every step ever closer to the
#: stop); what else the speed enters is continuous there, and the state at the stop is
#: the interpolant's at the crossing
_RHS_POWER = '''
@njit(cache=True)
def _args(y):
    w = y[{nq}]
    if w <= 0.0:
        w = 1e-150
    return w


@njit(RHS_SIGNATURE, cache=True)
def rhs(t, y, P, TR):
    w = _args(y)
    r = core(t, {ys_w}, {ps})
    dy = np.empty({n})
{assign}
    dy[{w_f}] = r[{power}]
    return dy


@njit(cache=True)
def outputs(ts, ys, P):
    """every output of the fused function at each point (points x outputs)"""
    out = np.empty((ts.shape[0], {n_out}))
    for k in range(ts.shape[0]):
        y = ys[:, k]
        w = _args(y)
        t = ts[k]
        r = core(t, {ys_w}, {ps})
        for j in range({n_out}):
            out[k, j] = r[j]
    return out
'''

#: scipy RK45's Dormand-Prince 5(4) pair, written once: the argument of each stage
#: k2..k6 from the earlier ones, the 5th-order solution and the difference of the 5th-
#: and the embedded 4th-order solutions (over h). :func:`stage_loop` writes each as a
#: loop over the state's components, the arithmetic of each component that of the
#: array expression (so the compiled integrator gives what it gave when written with
#: numpy arrays, bit for bit)
DOPRI = {
    "k2": ("t + h / 5", "k1 / 5"),
    "k3": ("t + 3 * h / 10", "3 * k1 / 40 + 9 * k2 / 40"),
    "k4": ("t + 4 * h / 5", "44 * k1 / 45 - 56 * k2 / 15 + 32 * k3 / 9"),
    "k5": (
        "t + 8 * h / 9",
        "19372 * k1 / 6561 - 25360 * k2 / 2187 + 64448 * k3 / 6561 - 212 * k4 / 729",
    ),
    "k6": (
        "t + h",
        "9017 * k1 / 3168 - 355 * k2 / 33 + 46732 * k3 / 5247 + 49 * k4 / 176 - 5103 * k5 / 18656",
    ),
    "yn": (
        "t + h",
        "35 * k1 / 384 + 500 * k3 / 1113 + 125 * k4 / 192 - 2187 * k5 / 6784 + 11 * k6 / 84",
    ),
    "e": (
        None,
        "71 * k1 / 57600 - 71 * k3 / 16695 + 71 * k4 / 1920 - 17253 * k5 / 339200 "
        "+ 22 * k6 / 525 - k7 / 40",
    ),
}


def stage_loop(target: str, combo: str, base: str | None, indent: str = "        ") -> str:
    """The loop that writes ``target[i] = base[i] + h * (combo)`` (``base`` None:
    ``h * (combo)``) component by component, every ``kN`` in ``combo`` read at ``i``:
    numba compiles a loop over scalars in a fraction of the time it takes to type and
    lower the same array expression (each array expression, each slice assignment is a
    function of its own for numba to compile).

    >>> print(stage_loop("z", "k1 / 5", "y", indent=""))
    z = np.empty(n)
    for i in range(n):
        z[i] = y[i] + h * (k1[i] / 5)
    """
    import re

    term = re.sub(r"\bk(\d)\b", r"k\1[i]", combo)
    rhs = f"h * ({term})" if base is None else f"{base}[i] + h * ({term})"
    return (
        f"{indent}{target} = np.empty(n)\n{indent}for i in range(n):\n"
        f"{indent}    {target}[i] = {rhs}"
    )


def _dopri_step() -> str:
    """The body of one Dormand-Prince attempt in :data:`_INTEGRATOR` (stages k2..k7, the
    new state ``yn`` and the error ``e``), from :data:`DOPRI`."""
    lines = []
    for k in ("k2", "k3", "k4", "k5", "k6"):
        at, combo = DOPRI[k]
        lines.append(stage_loop("z", combo, "y"))
        lines.append(f"        {k} = rhs({at}, z, P, TR)")
    lines.append(stage_loop("yn", DOPRI["yn"][1], "y"))
    lines.append("        k7 = rhs(t + h, yn, P, TR)")
    lines.append("        nfev += 6")
    lines.append("        # difference of the 5th- and the embedded 4th-order solutions")
    lines.append(stage_loop("e", DOPRI["e"][1], None))
    return "\n".join(lines)


_INTEGRATOR = """


@njit(cache=True)
def _norm(e, y, y1, rtol, atol):
    s = 0.0
    for i in range(e.shape[0]):
        sc = atol[i] + rtol * max(abs(y[i]), abs(y1[i]))
        s += (e[i] / sc) ** 2
    return np.sqrt(s / e.shape[0])


@njit(cache=True)
def _hermite_at(th, h, y0, f0, y1, f1, i):
    h00 = (1 + 2 * th) * (1 - th) ** 2
    h10 = th * (1 - th) ** 2
    h01 = th * th * (3 - 2 * th)
    h11 = th * th * (th - 1)
    return h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i]


@njit(cache=True)
def _hermite(th, h, y0, f0, y1, f1):
    n = y0.shape[0]
    out = np.empty(n)
    for i in range(n):
        out[i] = _hermite_at(th, h, y0, f0, y1, f1, i)
    return out


@njit(cache=True)
def _grow(ts, ys, k, cap):
    ts2 = np.empty(cap)
    ys2 = np.empty((ys.shape[0], cap))
    for j in range(k):
        ts2[j] = ts[j]
        for i in range(ys.shape[0]):
            ys2[i, j] = ys[i, j]
    return ts2, ys2


@njit(cache=True)
def _keep(ts, ys, k, t, y):
    ts[k] = t
    for i in range(y.shape[0]):
        ys[i, k] = y[i]


@njit(cache=True)
def _mean_sq(a, sc):
    s = 0.0
    for i in range(a.shape[0]):
        s += (a[i] / sc[i]) ** 2
    return s / a.shape[0]


@njit((RHS, float64, float64, float64[::1], float64[::1], float64, float64, float64[::1],
       float64, int64, float64, int64, int64), cache=True)
def integrate(rhs, t0, T, y0, P, TR, rtol, atol, max_step, ev_i, ev_level, max_steps, dense):
    n = y0.shape[0]
    cap = 4096
    ts = np.empty(cap)
    ys = np.empty((n, cap))
    t = t0
    y = y0.copy()
    f = rhs(t, y, P, TR)
    nfev = 1
    _keep(ts, ys, 0, t, y)
    k = 1
    # first step: scipy's select_initial_step (Hairer, Norsett, Wanner II.4) for order 5
    sc = np.empty(n)
    for i in range(n):
        sc[i] = atol[i] + abs(y[i]) * rtol
    d0 = np.sqrt(_mean_sq(y, sc))
    d1 = np.sqrt(_mean_sq(f, sc))
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, T - t0)
    y1 = np.empty(n)
    for i in range(n):
        y1[i] = y[i] + h0 * f[i]
    f1 = rhs(t + h0, y1, P, TR)
    nfev += 1
    df = np.empty(n)
    for i in range(n):
        df[i] = f1[i] - f[i]
    d2 = np.sqrt(_mean_sq(df, sc)) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.2
    h = min(100 * h0, h1, max_step)
    status = 0
    rejected = False
    steps = 0
    while t < T:
        steps += 1
        if steps > max_steps:
            status = -2
            break
        h = min(h, max_step, T - t)
        if h < 10 * np.abs(np.nextafter(t, np.inf) - t):
            status = -1
            break
        k1 = f
{step}
        err = _norm(e, y, yn, rtol, atol)
        if err < 1.0:
            fac = 10.0 if err == 0 else min(10.0, max(0.2, 0.9 * err ** -0.2))
            if rejected:
                fac = min(1.0, fac)
            rejected = False
            g0 = y[ev_i] - ev_level
            g1 = yn[ev_i] - ev_level
            b = 1.0
            if g0 > 0 and g1 <= 0:   # the event, falling: locate it on the interpolant
                a = 0.0
                for _ in range(60):
                    m = 0.5 * (a + b)
                    if _hermite_at(m, h, y, k1, yn, k7, ev_i) - ev_level > 0:
                        a = m
                    else:
                        b = m
                status = 1
            if k + dense + 1 > cap:
                cap = 2 * cap + dense + 1
                ts, ys = _grow(ts, ys, k, cap)
            for j in range(1, dense + 1):   # points inside the step, on the interpolant
                th = b * j / (dense + 1)
                _keep(ts, ys, k, t + th * h, _hermite(th, h, y, k1, yn, k7))
                k += 1
            if status == 1:
                y = _hermite(b, h, y, k1, yn, k7)
            else:
                y = yn
                f = k7
            t = t + b * h
            _keep(ts, ys, k, t, y)
            k += 1
            if status == 1:
                break
            h *= fac
        else:
            h *= max(0.2, 0.9 * err ** -0.2)
            rejected = True
    return ts[:k].copy(), ys[:, :k].copy(), status, nfev
""".replace("{step}", _dopri_step())


def available() -> bool:
    """numba importable, the compiled path not switched off (``BRAKELAB_COMPILED=off``)
    and a cache folder to keep the machine code in (with ``BRAKELAB_CACHE=off`` every
    process would compile anew, about 10 s per model: the scipy path is used instead)."""
    if os.environ.get("BRAKELAB_COMPILED", "").lower() in ("off", "0", "no"):
        return False
    if generated_dir() is None:
        return False
    return importlib.util.find_spec("numba") is not None


#: the type of every model's ``rhs(t, y, P, TR)`` (time [s], state, the constants, the
#: load torque [N*m]; the state derivatives): given explicitly, so numba compiles it when
#: its module is imported (or loads it from its cache) and the one integrator of
#: :func:`integrator_source` takes it as a first-class function
RHS_TYPES = (
    "from numba import float64, int64, types",
    "RHS_SIGNATURE = float64[::1](float64, float64[::1], float64[::1], float64)",
    "RHS = types.FunctionType(RHS_SIGNATURE)",
)


def integrator_source() -> str:
    """The source of the integrator module: :data:`_INTEGRATOR`, with no model in it.

    One module for every model: ``integrate(rhs, ...)`` calls the model's compiled
    ``rhs`` through its address, so numba compiles the Dormand-Prince loop once per cache
    folder (about half of what compiling a model's module took) and a new variant compiles
    only its own right-hand side and outputs. The arithmetic is the same as with the
    integrator compiled beside each model's ``rhs`` (a call, not an inlined body)."""
    return "\n".join(
        [
            '"""The Dormand-Prince integrator of brakelab.numeric.compiled; do not edit."""',
            f"FORMAT = {FORMAT!r}",
            "import numpy as np",
            "from numba import njit",
            *RHS_TYPES,
            _INTEGRATOR,
        ]
    )


def module_source(
    core, nq: int, n_extra: int, power: int | None = None, n_out: int | None = None
) -> str:
    """The source of a model's compiled module: the fused function ``core`` and ``rhs``
    (integrated by the shared :func:`integrator_source`).

    Without ``power``: ``core`` returns the ``nq`` accelerations and T_B, the states are
    ``2 nq + 2`` (positions, speeds, the work of T_B, work of T_R). With ``power`` (the
    index of the output that is the power of the non-potential forces, the multibody
    drum): ``2 nq + 1`` states (positions, speeds, that work), and ``outputs`` evaluates
    the ``n_out`` outputs of ``core`` at every output point."""
    body, imports = function_source(core, "_core")
    assign = "\n".join(
        [f"    dy[{i}] = y[{nq + i}]" for i in range(nq)]
        + [f"    dy[{nq + i}] = r[{i}]" for i in range(nq)]
    )
    ys = ", ".join(f"y[{i}]" for i in range(2 * nq))
    ps = ", ".join(f"P[{i}]" for i in range(n_extra))
    if power is None:
        rhs = _RHS_WORKS.format(
            ys=ys, ps=ps, n=2 * nq + 2, assign=assign, nq=nq, w_f=2 * nq, w_r=2 * nq + 1
        )
    else:
        ys_w = ", ".join("w" if i == nq else f"y[{i}]" for i in range(2 * nq))
        rhs = _RHS_POWER.format(
            ys_w=ys_w,
            ps=ps,
            n=2 * nq + 1,
            assign=assign,
            nq=nq,
            w_f=2 * nq,
            power=power,
            n_out=n_out,
        )
    return "\n".join(
        [
            f'"""Compiled by brakelab.numeric.compiled from {core.__name__}; do not edit."""',
            f"FORMAT = {FORMAT!r}",
            "import numpy as np",
            "from numba import njit",
            RHS_TYPES[0],
            RHS_TYPES[1],
            *sorted(imports),
            "",
            body,
            "core = njit(cache=True)(_core)",
            rhs,
        ]
    )


def file_name(core, key: str) -> str:
    return f"compiled_{core.__name__}_{key}.py"


@functools.cache
def solver(core, nq: int, n_extra: int, power: int | None = None, n_out: int | None = None):
    """The compiled integrator bound to the ``rhs`` of the fused function ``core``
    (``f(t0, T, y0, P, TR, rtol, atol, max_step, ev_i, ev_level, max_steps, dense)``;
    each module written and imported once per process; numba's cache keeps the machine
    code across processes)."""
    return functools.partial(integrator().integrate, _module(core, nq, n_extra, power, n_out).rhs)


@functools.cache
def integrator():
    """The module of :func:`integrator_source` (one per process, its machine code in
    numba's cache)."""
    src = integrator_source()
    key = source_key(src, __file__)
    return import_source(src, f"compiled_integrator_{key}", f"_brakelab_integrator_{key}")


def outputs_function(core, nq: int, n_extra: int, power: int, n_out: int):
    """The compiled ``outputs(ts, ys, P)`` of a model with a power output (see
    :func:`module_source`)."""
    return _module(core, nq, n_extra, power, n_out).outputs


@functools.cache
def _module(core, nq, n_extra, power, n_out):
    src = module_source(core, nq, n_extra, power, n_out)
    key = source_key(src, __file__)
    return import_source(src, file_name(core, key)[:-3], f"_brakelab_compiled_{key}")


def source_key(src: str, *files) -> str:
    """The cache key of a compiled module's source: ``src``, numba's and Python's versions
    (:func:`brakelab.fingerprint.libraries`) and the text of ``files`` (the modules whose
    templates made it)."""
    from brakelab.fingerprint import libraries

    text = src + libraries(("numba",)) + "".join(Path(f).read_text() for f in files)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def import_source(src: str, stem: str, name: str):
    """Module ``name`` from ``src``, kept as ``STEM.py`` in the generated-code folder
    (written atomically; in a private temporary folder when there is no writable one),
    imported once per process under ``name``: numba's cache finds the module's globals by
    its name. A kept file whose text is not ``src`` (truncated, edited) is written again,
    and numba's own cache reads an entry it cannot load as a miss
    (:func:`brakelab.cache.heal_numba_cache`)."""
    from brakelab.cache import heal_numba_cache

    heal_numba_cache()
    if name in sys.modules:
        return sys.modules[name]
    file = _kept_source(src, stem)
    spec = importlib.util.spec_from_file_location(name, file)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    try:
        spec.loader.exec_module(mod)
    except Exception:
        del sys.modules[name]
        raise
    return mod


def _kept_source(src: str, stem: str) -> Path:
    """The file holding ``src``: the kept one if its text is ``src``, else written anew
    (atomically, the temporary file removed on failure); a private temporary folder
    when the cache is off or cannot be written."""
    from brakelab.errors import OutputPathError
    from brakelab.jsonio import atomic_write_text

    d = generated_dir()
    file = None if d is None else d / f"{stem}.py"
    if file is not None:
        try:
            if file.is_file() and file.read_text() == src:
                return file
        except (OSError, UnicodeDecodeError):
            pass
        try:
            d.mkdir(parents=True, exist_ok=True)
            _drop_bytecode(file)
            atomic_write_text(file, src)
            return file
        except (OSError, OutputPathError):
            pass
    import tempfile

    file = Path(tempfile.mkdtemp(prefix="brakelab-compiled-")) / f"{stem}.py"
    file.write_text(src)
    return file


def _drop_bytecode(file: Path) -> None:
    """Remove Python's compiled copy of ``file`` (a stale or torn ``.pyc``)."""
    try:
        Path(importlib.util.cache_from_source(str(file))).unlink(missing_ok=True)
    except (OSError, ValueError, NotImplementedError):
        pass


#: output points inside each step, on the cubic Hermite interpolant of its ends: the
#: explicit method's steps are longer than LSODA's, and the metrics are maxima and first
#: contacts read off the output (with 3, K_d and t_B agree with a run at 1000x tighter
#: tolerances as closely as LSODA's step points do)
DENSE = 3


def integrate(
    core,
    nq,
    extra,
    T_R,
    y0,
    T,
    rtol,
    atol,
    max_step,
    ev_i,
    ev_level,
    max_steps=200_000,
    dense=DENSE,
    power=None,
    n_out=None,
):
    """Integrate the model of ``core`` from 0 to ``T`` [s] with the stop event
    ``y[ev_i]`` falling through ``ev_level``.

    Returns ``(t, y, status, nfev)``: every accepted step and ``dense`` points inside
    each (``y`` states x points), the last one at the event if it occurred; ``status`` as
    in :data:`STATUS`. ``power``, ``n_out``: see :func:`module_source`.
    """
    f = solver(core, nq, len(extra), power, n_out)
    c = np.ascontiguousarray
    return f(
        0.0,
        float(T),
        c(y0, float),
        c(extra, float),
        float(T_R),
        float(rtol),
        c(atol, float),
        float(max_step),
        int(ev_i),
        float(ev_level),
        int(max_steps),
        int(dense),
    )
