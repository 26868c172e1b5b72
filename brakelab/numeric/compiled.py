"""The compiled solver path of the brake models: generated right-hand side and integrator
compiled together by numba.

scipy's ``solve_ivp`` returns to Python at every step and calls the right-hand side as a
Python function: for the TKT-300 braking (about 2,300 steps) that is nearly all of its
time. Here the fused right-hand side that :mod:`brakelab.codegen` generated for a model
(``_fused()`` of :mod:`brakelab.numeric.drum_brake` / ``disc_brake``; the ``rhs`` of a
variant of :mod:`brakelab.numeric.drum_brake_mbs`, whose work state is the integrated
power of its non-potential forces and whose output forces are evaluated by the
compiled ``outputs``) and an explicit
Dormand-Prince 5(4) integrator are written into one module beside the generated code
(``<cache>/generated/compiled_*.py``, keyed by the generated source, this module and the
numba version) and compiled by numba with its on-disk cache, so a warm process loads
machine code instead of compiling it.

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
STATUS = {0: "reached the end time", 1: "stopped by the event", -1: "step size too small",
          -2: "too many steps"}

#: the right-hand side of a two-lever model: the works of friction (T_B omega) and of T_R
_RHS_WORKS = '''
@njit(cache=True)
def rhs(t, y, P, TR):
    r = core(t, {ys}, {ps})
    dy = np.empty({n})
{assign}
    dy[{w_f}] = r[{nq}] * y[{nq}]
    dy[{w_r}] = -TR * y[{nq}]
    return dy
'''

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


@njit(cache=True)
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

_INTEGRATOR = '''


@njit(cache=True)
def _norm(e, y, y1, rtol, atol):
    s = 0.0
    for i in range(e.shape[0]):
        sc = atol[i] + rtol * max(abs(y[i]), abs(y1[i]))
        s += (e[i] / sc) ** 2
    return np.sqrt(s / e.shape[0])


@njit(cache=True)
def _hermite(th, h, y0, f0, y1, f1):
    h00 = (1 + 2 * th) * (1 - th) ** 2
    h10 = th * (1 - th) ** 2
    h01 = th * th * (3 - 2 * th)
    h11 = th * th * (th - 1)
    return h00 * y0 + h10 * h * f0 + h01 * y1 + h11 * h * f1


@njit(cache=True)
def integrate(t0, T, y0, P, TR, rtol, atol, max_step, ev_i, ev_level, max_steps, dense):
    n = y0.shape[0]
    cap = 4096
    ts = np.empty(cap)
    ys = np.empty((cap, n))
    t = t0
    y = y0.copy()
    f = rhs(t, y, P, TR)
    nfev = 1
    ts[0] = t
    ys[0] = y
    k = 1
    # first step: scipy's select_initial_step (Hairer, Norsett, Wanner II.4) for order 5
    sc = atol + np.abs(y) * rtol
    d0 = np.sqrt(np.mean((y / sc) ** 2))
    d1 = np.sqrt(np.mean((f / sc) ** 2))
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, T - t0)
    y1 = y + h0 * f
    f1 = rhs(t + h0, y1, P, TR)
    nfev += 1
    d2 = np.sqrt(np.mean(((f1 - f) / sc) ** 2)) / h0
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
        k2 = rhs(t + h / 5, y + h * (k1 / 5), P, TR)
        k3 = rhs(t + 3 * h / 10, y + h * (3 * k1 / 40 + 9 * k2 / 40), P, TR)
        k4 = rhs(t + 4 * h / 5, y + h * (44 * k1 / 45 - 56 * k2 / 15 + 32 * k3 / 9), P, TR)
        k5 = rhs(t + 8 * h / 9, y + h * (19372 * k1 / 6561 - 25360 * k2 / 2187
                                         + 64448 * k3 / 6561 - 212 * k4 / 729), P, TR)
        k6 = rhs(t + h, y + h * (9017 * k1 / 3168 - 355 * k2 / 33 + 46732 * k3 / 5247
                                 + 49 * k4 / 176 - 5103 * k5 / 18656), P, TR)
        yn = y + h * (35 * k1 / 384 + 500 * k3 / 1113 + 125 * k4 / 192
                      - 2187 * k5 / 6784 + 11 * k6 / 84)
        k7 = rhs(t + h, yn, P, TR)
        nfev += 6
        # difference of the 5th- and the embedded 4th-order solutions
        e = h * (71 * k1 / 57600 - 71 * k3 / 16695 + 71 * k4 / 1920 - 17253 * k5 / 339200
                 + 22 * k6 / 525 - k7 / 40)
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
                    if _hermite(m, h, y, k1, yn, k7)[ev_i] - ev_level > 0:
                        a = m
                    else:
                        b = m
                status = 1
            if k + dense + 1 > cap:
                cap = 2 * cap + dense + 1
                ts2 = np.empty(cap)
                ys2 = np.empty((cap, n))
                ts2[:k] = ts[:k]
                ys2[:k] = ys[:k]
                ts, ys = ts2, ys2
            for j in range(1, dense + 1):   # points inside the step, on the interpolant
                th = b * j / (dense + 1)
                ts[k] = t + th * h
                ys[k] = _hermite(th, h, y, k1, yn, k7)
                k += 1
            if status == 1:
                y = _hermite(b, h, y, k1, yn, k7)
            else:
                y = yn
                f = k7
            t = t + b * h
            ts[k] = t
            ys[k] = y
            k += 1
            if status == 1:
                break
            h *= fac
        else:
            h *= max(0.2, 0.9 * err ** -0.2)
            rejected = True
    return ts[:k], ys[:k].T.copy(), status, nfev
'''


def available() -> bool:
    """numba importable, the compiled path not switched off (``BRAKELAB_COMPILED=off``)
    and a cache folder to keep the machine code in (with ``BRAKELAB_CACHE=off`` every
    process would compile anew, about 10 s per model: the scipy path is used instead)."""
    if os.environ.get("BRAKELAB_COMPILED", "").lower() in ("off", "0", "no"):
        return False
    if generated_dir() is None:
        return False
    return importlib.util.find_spec("numba") is not None


def _numba_version() -> str:
    from importlib.metadata import version

    return version("numba")


def module_source(core, nq: int, n_extra: int, power: int | None = None,
                  n_out: int | None = None) -> str:
    """The source of the compiled module: the fused function ``core`` and the integrator.

    Without ``power``: ``core`` returns the ``nq`` accelerations and T_B, the states are
    ``2 nq + 2`` (positions, speeds, the work of T_B, work of T_R). With ``power`` (the
    index of the output that is the power of the non-potential forces, the multibody
    drum): ``2 nq + 1`` states (positions, speeds, that work), and ``outputs`` evaluates
    the ``n_out`` outputs of ``core`` at every output point."""
    body, imports = function_source(core, "_core")
    assign = "\n".join([f"    dy[{i}] = y[{nq + i}]" for i in range(nq)]
                       + [f"    dy[{nq + i}] = r[{i}]" for i in range(nq)])
    ys = ", ".join(f"y[{i}]" for i in range(2 * nq))
    ps = ", ".join(f"P[{i}]" for i in range(n_extra))
    if power is None:
        rhs = _RHS_WORKS.format(ys=ys, ps=ps, n=2 * nq + 2, assign=assign, nq=nq,
                                w_f=2 * nq, w_r=2 * nq + 1)
    else:
        ys_w = ", ".join("w" if i == nq else f"y[{i}]" for i in range(2 * nq))
        rhs = _RHS_POWER.format(ys_w=ys_w, ps=ps, n=2 * nq + 1, assign=assign, nq=nq,
                                w_f=2 * nq, power=power, n_out=n_out)
    return "\n".join([f'"""Compiled by brakelab.numeric.compiled from {core.__name__}; '
                      'do not edit."""', f"FORMAT = {FORMAT!r}", "import numpy as np",
                      "from numba import njit", *sorted(imports), "", body,
                      "core = njit(cache=True)(_core)", rhs, _INTEGRATOR])


def file_name(core, key: str) -> str:
    return f"compiled_{core.__name__}_{key}.py"


@functools.cache
def solver(core, nq: int, n_extra: int, power: int | None = None, n_out: int | None = None):
    """The compiled ``integrate`` of the fused function ``core`` (written and imported
    once per process; numba's cache keeps the machine code across processes)."""
    return _module(core, nq, n_extra, power, n_out).integrate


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
    """The cache key of a compiled module's source: ``src``, numba's version and the text of
    ``files`` (the modules whose templates made it)."""
    text = src + _numba_version() + "".join(Path(f).read_text() for f in files)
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


def integrate(core, nq, extra, T_R, y0, T, rtol, atol, max_step, ev_i, ev_level,
              max_steps=200_000, dense=DENSE, power=None, n_out=None):
    """Integrate the model of ``core`` from 0 to ``T`` [s] with the stop event
    ``y[ev_i]`` falling through ``ev_level``.

    Returns ``(t, y, status, nfev)``: every accepted step and ``dense`` points inside
    each (``y`` states x points), the last one at the event if it occurred; ``status`` as
    in :data:`STATUS`. ``power``, ``n_out``: see :func:`module_source`.
    """
    f = solver(core, nq, len(extra), power, n_out)
    return f(0.0, float(T), np.asarray(y0, float), np.asarray(extra, float), float(T_R),
             float(rtol), np.asarray(atol, float), float(max_step), int(ev_i),
             float(ev_level), int(max_steps), int(dense))
