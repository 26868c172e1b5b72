"""The compiled solver path (brakelab.numeric.compiled) against scipy's path and an exact
solution."""

import math

import numpy as np
import pytest
import sympy as sp

from brakelab.codegen import numeric_function
from brakelab.numeric import compiled
from brakelab.numeric import disc_brake as DB
from brakelab.numeric import drum_brake as D

#: agreement of the compiled run's metrics with scipy's LSODA run. Both solve at
#: rtol 1e-6 by different methods. The peaks and first contacts are located on the
#: solution's interpolant (brake_common.Interpolant), so what is left is each path's
#: integration error: the peak K_d of Table 4 is a late bounce of the magnet lever on
#: the contact (0.06-0.08 s after the release), whose amplitude each path carries to
#: within 2e-3 of a run at 1e4x tighter tolerances (h_M 0.10 m: compiled +1.7e-3, LSODA
#: -1.3e-3, Radau -0.2e-3, 1.7212 / 1.7160 / 1.7180 against 1.7182; the shared set, h_M
#: 0.24 m: 2.6059 / 2.6031 / 2.6038 against 2.6039), so two paths differ by up
#: to twice that; 5e-3 is still below the effect of any parameter step of interest (a
#: 0.05 mm gap step moves K_d by ~1 %). Instants (the first contact, t_B) agree to
#: 1e-5 (test_paths_agree_on_instants_and_tight_peaks).
AGREE = 5e-3
KEYS = ("braking_time", "Kd_max", "Kd_torque", "T_B_steady", "shaft_force_peak")


def _rel(a: dict, b: dict) -> dict:
    return {k: abs(a[k] - b[k]) / abs(b[k]) for k in KEYS if b.get(k)}


def test_numba_is_there():
    # numba is a dependency (pyproject): the default path is the compiled one
    assert compiled.available()


@pytest.mark.parametrize(
    "name,t_end", [("table4", None), ("table3", None), ("fig9", 0.35), ("fig12_case3", None)]
)
def test_drum_compiled_matches_scipy(name, t_end):
    p = D.case(name)
    a = D.simulate(p, t_end=t_end, method="compiled")
    b = D.simulate(p, t_end=t_end, method="LSODA")
    assert a.info["method"] == "compiled" and b.info["method"] == "LSODA"
    assert a.stopped == b.stopped
    if t_end is None:
        assert a.stopped  # the stop event is kept
    rel = _rel(a.metrics, b.metrics)
    assert rel and max(rel.values()) < AGREE, rel
    for lv in ("lever1", "lever2"):
        assert abs(a.metrics["Kd"][lv] / b.metrics["Kd"][lv] - 1) < AGREE


def test_paths_agree_on_instants_and_tight_peaks():
    """Table 4, lever 1 (issue: compiled 1.7205, LSODA 1.7178, Radau 1.7165 when read off
    the output points). The first contact and t_B are instants located on the
    interpolant (bisection) and by the stop event: the three paths give them within
    1e-5 (before: t_contact 0.017226 / 0.017209 / 0.017215, 1e-3). The peak K_d depends
    on how well each path carries the lever's bounces; with the tolerances tightened
    (compiled rtol 1e-9, Radau 1e-10) the two methods agree to 1e-5, so the spread at
    rtol 1e-6 is integration error, bounded by AGREE."""
    p = D.case("table4")
    runs = {m: D.simulate(p, method=m).metrics for m in ("compiled", "LSODA", "Radau")}
    for k in ("t_contact", "braking_time", "t_stop"):
        vals = [r[k] for r in runs.values()]
        assert max(vals) / min(vals) - 1 < 1e-5, (k, vals)
    kd = [r["Kd"]["lever1"] for r in runs.values()]
    assert max(kd) / min(kd) - 1 < AGREE, kd
    a = D.simulate(p, t_end=0.3, method="compiled", rtol=1e-9, atol_scale=1e-3).metrics
    b = D.simulate(p, t_end=0.3, method="Radau", rtol=1e-10, atol_scale=1e-4).metrics
    assert a["Kd"]["lever1"] == pytest.approx(b["Kd"]["lever1"], rel=1e-5)
    assert a["t_contact"] == pytest.approx(b["t_contact"], rel=1e-7)


@pytest.mark.parametrize("changes", [{}, {"arrangement": "1"}, {"gap": 1.0e-3, "T_R": 200.0}])
def test_disc_compiled_matches_scipy(changes):
    p = DB.case("table5", **changes)
    a = DB.simulate(p, method="compiled")
    b = DB.simulate(p, method="LSODA")
    assert a.stopped and b.stopped
    rel = _rel(a.metrics, b.metrics)
    assert rel and max(rel.values()) < AGREE, rel


def test_default_is_compiled_and_off_switch(monkeypatch):
    p = D.case("table3")
    assert D.simulate(p).info["method"] == "compiled"
    monkeypatch.setenv("BRAKELAB_COMPILED", "off")
    assert not compiled.available()
    assert D.simulate(p).info["method"] == "LSODA"
    monkeypatch.delenv("BRAKELAB_COMPILED")
    monkeypatch.setenv("BRAKELAB_CACHE", "off")  # nowhere to keep the machine code
    assert not compiled.available()


def _oscillator():
    """q'' = -w**2 q as a 'model' with one coordinate (the fused-function layout: t, q,
    u, parameters -> acceleration, torque); torque 0."""
    t, q, u, w = sp.symbols("t q u w")
    return numeric_function(
        [-(w**2) * q, sp.Integer(0)], [t, q, u, w], "oscillator", modules="math"
    )


def test_integrator_against_the_exact_solution():
    w = 7.0
    core = _oscillator()
    y0 = np.array([1.0, 0.0, 0.0, 0.0])
    atol = np.full(4, 1e-12)
    t, y, status, nfev = compiled.integrate(core, 1, (w,), 0.0, y0, 2.0, 1e-10, atol, 0.05, 1, -1e9)
    assert status == 0 and t[-1] == pytest.approx(2.0, abs=1e-12)
    # Dormand-Prince 5(4) at rtol 1e-10: global error of order 1e-9 over 2.2 periods;
    # a wrong tableau coefficient gives 1e-3 or worse
    err = np.max(np.abs(y[0] - np.cos(w * t)))
    assert err < 1e-7, err
    assert np.all(np.diff(t) > 0)


def test_event_located_on_the_interpolant():
    # u = -w sin(w t) falls through -w/2 first at w t = pi/6
    w = 7.0
    core = _oscillator()
    y0 = np.array([1.0, 0.0, 0.0, 0.0])
    t, y, status, _ = compiled.integrate(
        core, 1, (w,), 0.0, y0, 2.0, 1e-8, np.full(4, 1e-10), 0.05, 1, -w / 2
    )
    assert status == 1
    # cubic Hermite interpolant of a step of at most 0.05 s: error ~ (w h)**4 / 384
    assert t[-1] == pytest.approx(math.pi / 6 / w, abs=1e-6)
    assert y[1, -1] == pytest.approx(-w / 2, abs=1e-6)


def _damped():
    """q'' = -w**2 q - c u: another model of the same layout (not the oscillator's rhs)."""
    t, q, u, w, c = sp.symbols("t q u w c")
    return numeric_function(
        [-(w**2) * q - c * u, sp.Integer(0)], [t, q, u, w, c], "damped", modules="math"
    )


def test_one_integrator_for_every_model():
    # the Dormand-Prince loop is compiled once (one overload of the shared module), two
    # models of different constants each bring only their own rhs; the damped one decays
    # by exp(-c t / 2) (a shared loop that called the wrong rhs would not)
    w, c = 7.0, 0.8
    y0 = np.array([1.0, 0.0, 0.0, 0.0])
    a = compiled.integrate(
        _oscillator(), 1, (w,), 0.0, y0, 2.0, 1e-10, np.full(4, 1e-12), 0.05, 1, -1e9
    )
    b = compiled.integrate(
        _damped(), 1, (w, c), 0.0, y0, 2.0, 1e-10, np.full(4, 1e-12), 0.05, 1, -1e9
    )
    assert len(compiled.integrator().integrate.overloads) == 1
    assert np.max(np.abs(a[1][0] - np.cos(w * a[0]))) < 1e-7
    wd = math.sqrt(w**2 - c**2 / 4)
    exact = np.exp(-c * b[0] / 2) * (np.cos(wd * b[0]) + c / (2 * wd) * np.sin(wd * b[0]))
    assert np.max(np.abs(b[1][0] - exact)) < 1e-7
    mod = compiled._module(_damped(), 1, 2, None, None)
    assert not hasattr(mod, "integrate")  # the variant's module holds no integrator


@pytest.mark.parametrize("mod, name", [(D, "drum-brake"), (DB, "disc-brake")])
def test_compiled_path_keeps_the_run_time_budget(monkeypatch, mod, name):
    # the compiled integrator counts steps, not evaluations: a budget of 600 evaluations
    # (100 steps) cannot cover a braking run (thousands of steps), so the run must end
    # with the budget's one-line error instead of running on
    from brakelab.errors import BudgetError
    from brakelab.numeric import budget

    monkeypatch.setitem(budget.MAX_RHS, name, 600)
    with pytest.raises(BudgetError, match="budget of 600 evaluations is spent"):
        mod.simulate(mod.case("table4" if mod is D else "table5"), method="compiled")
