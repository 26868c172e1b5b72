"""Paper A's compiled solver path (brakelab.numeric.car_compiled) against scipy's path."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from brakelab.errors import BudgetError, ParameterError, SolverError
from brakelab.numeric import car as C
from brakelab.numeric import car_compiled as K
from brakelab.numeric import compiled

#: agreement of the compiled run with scipy's, relative: metrics (to the metric) and the
#: trajectories (max difference over the run / max |value|). Both take the same RK45 steps
#: (same tableau, error norm, step control, first-step rule at each segment start) and
#: locate the events to 4 eps on the same quartic dense output, so they part by round-off:
#: measured at most 2e-12 (metrics) and 8e-11 (trajectories, v0 = 120 km/h with unequal
#: pumps) for these cases, also where scipy ends a segment at each of two equal pumps'
#: simultaneous stops and the compiled loop switches both at once. 1e-9 leaves room for
#: round-off on another machine and is 1e4 times below the solvers' tolerance at
#: rtol 1e-5, where a wrong coefficient, event or switching rule would show.
AGREE = 1e-9
#: the continuous columns (compared by interpolation on one grid); the braking forces
#: F_T2, F_T3 jump where a pump sticks, and the runs sample such a jump differently
#: (scipy's extra segment ends), so they are checked through their work W_T
TRAJ = ("X1", "X2", "X3", "v1", "v2", "v3", "F_C12", "F_C13", "W_R", "W_T")

BASE = dict(C.parameters())


def _p(keys, **changes):
    p = {k: BASE[k] for k in keys}
    p.update(changes)
    return p


CASES = {
    "standard, report tolerances": (_p(C.STANDARD_KEYS), 1e-8, {}),
    "standard, panel": (_p(C.STANDARD_KEYS), 1e-5, {"decay": False, "samples": 800}),
    "standard, 120 km/h, unequal pumps": (_p(C.STANDARD_KEYS, v0=120 / 3.6, m3=40.0), 1e-5, {}),
    "standard, stiff link": (_p(C.STANDARD_KEYS, C_T=80e3, F_T=1500.0), 1e-6, {}),
    "steady, report tolerances": (_p(C.DIFFERENTIAL_KEYS, reading="steady"), 1e-8, {}),
    "steady, panel": (
        _p(C.DIFFERENTIAL_KEYS, reading="steady"),
        1e-5,
        {"extrema": False, "samples": 800},
    ),
    "steady, unequal pumps, high P_0": (
        _p(C.DIFFERENTIAL_KEYS, reading="steady", m3=60.0, P_0=4e5),
        1e-6,
        {},
    ),
}


def test_compiled_is_available():
    # numba is a dependency (pyproject): the widgets' default is the compiled path
    assert compiled.available()


@pytest.mark.parametrize("name", list(CASES))
def test_compiled_matches_scipy(name):
    p, rtol, kw = CASES[name]
    a = C.simulate.uncached(p, rtol=rtol, method="compiled", **kw)
    b = C.simulate.uncached(p, rtol=rtol, method="scipy", **kw)
    assert a.info["method"] == "compiled" and b.info["method"] == "RK45"  # scipy's
    assert a.metrics["braking_time"] is not None
    for k, x in b.metrics.items():
        y = a.metrics[k]
        assert (x is None) == (y is None), (k, y, x)
        if x is None:
            continue
        if k == "energy_residual":  # itself a round-off-sized number: absolute
            assert abs(y - x) < AGREE, (k, y, x)
        else:
            assert abs(y - x) <= AGREE * abs(x), (k, y, x)
    # the stick events: the same pumps at the same instants
    sa = sorted((j, t) for t, j in a.info["stick_events"])
    sb = sorted((j, t) for t, j in b.info["stick_events"])
    assert [j for j, _ in sa] == [j for j, _ in sb]
    assert np.allclose([t for _, t in sa], [t for _, t in sb], rtol=AGREE, atol=0)
    # trajectories: each run samples the same even grid plus its segment ends (scipy has
    # more: it splits simultaneous pump stops), compared on one grid by interpolation
    ca, cb = a.columns, b.columns
    assert ca["t"][-1] == pytest.approx(cb["t"][-1], rel=AGREE)
    tt = np.linspace(0.0, min(ca["t"][-1], cb["t"][-1]), 997)
    for c in TRAJ:
        d = np.max(np.abs(np.interp(tt, ca["t"], ca[c]) - np.interp(tt, cb["t"], cb[c])))
        assert d <= AGREE * np.max(np.abs(cb[c])), (c, d / np.max(np.abs(cb[c])))


def test_default_method_and_off_switch(monkeypatch):
    from brakelab.numeric import car_compiled as K

    p = _p(C.STANDARD_KEYS)
    K.warm("standard")  # run here: its machine code is kept
    assert K.kept("standard")
    assert C.simulate.uncached(p, rtol=1e-5).info["method"] == "compiled"
    monkeypatch.setattr(K, "kept", lambda system: False)  # not compiled yet: scipy's
    assert C.simulate.uncached(p, rtol=1e-5).info["method"] == "RK45"
    monkeypatch.undo()
    q = _p(C.DIFFERENTIAL_KEYS)  # compressible: stiff, scipy's Radau
    assert C._method("compressible", None) == "scipy"
    assert q["reading"] == "compressible"
    monkeypatch.setenv("BRAKELAB_COMPILED", "off")
    assert C.simulate.uncached(p, rtol=1e-5).info["method"] == "RK45"


def test_widget_update_uses_the_compiled_path(monkeypatch):
    from brakelab.numeric import car_compiled as K
    from brakelab.widgets import car as W

    for system in K.SYSTEMS:
        K.warm(system)
    # solved now, not loaded: a panel opened before the kernels were kept (a chapter in the
    # browser) has stored these runs from scipy's path
    monkeypatch.setenv("BRAKELAB_RESULTS", "off")
    std, dif = W.update({})
    assert std.info["method"] == dif.info["method"] == "compiled"


def test_a_build_beside_is_one_per_cache_folder(monkeypatch, tmp_path):
    # another process's fresh mark: none starts here; a stale one is taken over
    from brakelab.codegen import generated_dir
    from brakelab.numeric import car_compiled as K

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.setattr(K, "_BESIDE", [])
    started = []
    monkeypatch.setattr(
        "subprocess.Popen", lambda *a, **k: started.append(a) or type("P", (), {"poll": id})()
    )
    generated_dir().mkdir(parents=True, exist_ok=True)
    mark = generated_dir() / "car_compiled.building"
    mark.touch()
    assert not K.kept("standard") and K.build_beside() is False and started == []
    os.utime(mark, (0, 0))  # stale: the build that made it died
    assert K.build_beside() is True and len(started) == 1
    assert started[0][0][3:] == list(K.SYSTEMS)  # both systems, neither kept


@pytest.mark.full  # compiles both car kernels in a fresh cache folder (~20 s)
def test_the_build_beside_keeps_the_kernels(monkeypatch, tmp_path):
    import time

    from brakelab.numeric import car_compiled as K

    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    monkeypatch.setattr(K, "_BESIDE", [])
    p = _p(C.STANDARD_KEYS)
    C.warm_compiled()  # starts the build; this process goes on on scipy's path
    assert K._BESIDE and C.simulate.uncached(p, rtol=1e-5).info["method"] == "RK45"
    assert K._BESIDE[0].wait(timeout=300) == 0
    assert all(K.kept(s) for s in K.SYSTEMS) and not K._build_mark().exists()
    t = time.perf_counter()
    assert C.simulate.uncached(p, rtol=1e-5).info["method"] == "compiled"
    assert time.perf_counter() - t < 10  # loaded from numba's cache, not compiled (~15 s)
    assert K.build_beside() is False  # nothing left to build


@pytest.mark.parametrize("method,system", [("RK45", "standard"), ("compiled", "compressible")])
def test_bad_method_is_one_line(method, system):
    with pytest.raises(ParameterError, match="method"):
        C._method(system, method)


def test_compiled_path_keeps_the_run_time_budget(monkeypatch):
    from brakelab.numeric import budget

    # 3000 evaluations: past the up-front estimate (~8.9e3 needed, refused only beyond
    # 3x the budget) but short of the ~6,900 the run at rtol 1e-8 takes, so the compiled
    # loop itself must stop with the budget's one-line error
    monkeypatch.setitem(budget.MAX_RHS, "car", 3000)
    with pytest.raises(BudgetError, match="budget of 3000 evaluations is spent"):
        C.simulate.uncached(_p(C.STANDARD_KEYS), rtol=1e-8, method="compiled")


def test_compiled_path_refuses_chatter(monkeypatch):
    # the standard brake at the stored parameters switches 5 times (6 segments)
    monkeypatch.setattr(C, "MAX_SEGMENTS", 3)
    with pytest.raises(SolverError, match="stick/slip switches"):
        C.simulate.uncached(_p(C.STANDARD_KEYS), rtol=1e-5, method="compiled")


def test_kernel_source_is_generated_not_written():
    # the compiled module's right-hand side is the lambdified state model (codegen)
    src = K.module_source("standard")
    assert "Generated by lambdify" in src
    assert "def _rhs_core(X1, X2, X3, v1, v2, v3, W_R, W_T, d2, d3, s2, s3" in src


def test_one_integrator_for_both_systems():
    # the hybrid integrator is compiled once (its one explicit type takes each system's
    # rhs and forces as first-class functions), each system compiles only its own
    for system in K.SYSTEMS:
        K.warm(system)
    run = K.integrator().run
    assert len(run.signatures) == 1 and len(run.overloads) == 1
    mods = [K.kernel(s) for s in K.SYSTEMS]
    assert mods[0].rhs is not mods[1].rhs
    assert "def run(" not in K.module_source("standard")
    assert "rhs_core" not in K.integrator_source()


@pytest.mark.slow
def test_a_warm_process_loads_the_machine_code():
    # compiled (or loaded) here; a new process with the same cache must load it from
    # numba's cache, not compile it again, and import the generated source, not sympy
    C.simulate.uncached(_p(C.STANDARD_KEYS), rtol=1e-5, method="compiled")
    code = (
        "import json; from brakelab.numeric import car as C, car_compiled as K;"
        "p = {k: v for k, v in C.parameters(C.STANDARD_KEYS).items()};"
        "C.simulate.uncached(p, rtol=1e-5, method='compiled');"
        "d = K.integrator().run.stats;"
        "import sys;"
        "print(json.dumps([sum(d.cache_hits.values()), sum(d.cache_misses.values()),"
        " 'sympy' in sys.modules]))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env=dict(os.environ),
        timeout=600,
        check=True,
    )
    hits, misses, sympy = json.loads(out.stdout.strip().splitlines()[-1])
    assert (hits, misses) == (1, 0)  # machine code loaded, nothing compiled
    assert not sympy  # the generated source loaded, nothing derived
