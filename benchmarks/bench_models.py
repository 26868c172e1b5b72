"""Benchmarks of the numeric models: one right-hand-side evaluation, one simulation of
each CLI model, one widget update (re-solve and redraw) and the Fig. 9 gap sweep.

    .venv/bin/python benchmarks/run.py -k bench_models

The generated functions are built once per module (fixture ``warm``), so these
figures are the interactive cost, not the code generation (see bench_codegen.py).
"""

import numpy as np
import pytest
from _common import (
    FIG9_FINE_GAPS_MM,
    FIG9_PAPER_GAPS_MM,
    car_params,
    car_widget_plot,
    car_widget_solve,
    car_widget_update,
    drum_widget_plot,
    drum_widget_update,
    fig9_sweep,
)

from brakelab.numeric import car as C
from brakelab.numeric import disc_brake as DB
from brakelab.numeric import disc_brake_mbs as MD
from brakelab.numeric import drum_brake as D
from brakelab.numeric import drum_brake_mbs as M


@pytest.fixture(scope="module", autouse=True)
def warm():
    C.generated("standard"), C.generated("steady"), C.generated("compressible")
    D.simulate(D.case("table3"))
    DB.simulate(DB.case("table5"))
    car_widget_update()
    drum_widget_update()
    M.simulate(M.case("table4"), t_end=0.05)
    drum_widget_update(model="multibody")
    MD.simulate(MD.case("table5"), t_end=0.05, method="compiled")


# --- one right-hand-side evaluation -----------------------------------------------------
def test_rhs_car_compressible(benchmark):
    """Paper A, differential brake (compressible Eq. 6): y' = f(y), 9 states."""
    g = C.generated("compressible")
    p = car_params("differential")
    pv = [float(p[k]) for k in g["params"]]
    y = np.array([0.0, 0.0, 0.0, 20.0, 20.0, 20.0, 2e5, 0.0, 0.0])
    modes = (1.0, 1.0, 0.0, 0.0)
    out = benchmark(lambda: np.array(g["rhs"](*y, *modes, *pv), dtype=float))
    assert out.shape == (9,)


def test_rhs_car_standard(benchmark):
    g = C.generated("standard")
    p = car_params("standard")
    pv = [float(p[k]) for k in g["params"]]
    y = np.array([0.0, 0.0, 0.0, 20.0, 20.0, 20.0, 0.0, 0.0])
    out = benchmark(lambda: np.array(g["rhs"](*y, 1.0, 1.0, 0.0, 0.0, *pv), dtype=float))
    assert out.shape == (8,)


def test_rhs_drum_tkt300(benchmark):
    """TKT-300 (Table 4 case), in contact: the fused scalar RHS the Radau solver calls."""
    p = D.case("table4")
    st = D.static_state(p)
    rhs, jac, _ = D._rhs_factory(p, st["F_s0"])
    th = st["theta_c"] * 1.01
    y = np.array([0.1, th, th, 70.0, 0.0, 0.0, 0.0, 0.0])
    out = benchmark(rhs, 0.2, y)
    assert out.shape == (8,) and np.all(np.isfinite(out))


def test_jac_drum_tkt300(benchmark):
    p = D.case("table4")
    st = D.static_state(p)
    _, jac, _ = D._rhs_factory(p, st["F_s0"])
    th = st["theta_c"] * 1.01
    y = np.array([0.1, th, th, 70.0, 0.0, 0.0, 0.0, 0.0])
    assert benchmark(jac, 0.2, y).shape == (8, 8)


# --- one simulation of each model ---------------------------------------------------------
def test_sim_car_standard(benchmark):
    p = car_params("standard")
    r = benchmark(C.simulate, p)
    assert r.metrics["braking_time"] > 0


def test_sim_car_differential(benchmark):
    p = car_params("differential")
    r = benchmark(C.simulate, p)
    assert r.metrics["braking_time"] > 0


def test_sim_drum_brake(benchmark):
    """The CLI model drum-brake with its defaults (Table 4 inputs, electromagnet), on the
    default (compiled) path."""
    r = benchmark(D.simulate, D.case("table4"))
    assert r.stopped


def test_sim_drum_brake_scipy(benchmark):
    """The same on scipy's path (LSODA, what the one-shot CLI uses)."""
    r = benchmark(D.simulate, D.case("table4"), method="LSODA")
    assert r.stopped


def test_sim_drum_brake_thruster(benchmark):
    """The same brake as TKTG-300M (hydraulic thruster, piston descent 0.37 s)."""
    r = benchmark(D.simulate, D.case("table4", actuator="thruster"))
    assert r.stopped


def test_sim_drum_brake_mbs(benchmark):
    """The CLI model drum-brake-mbs with its defaults (Table 4 inputs, to the stop at
    ~1.7 s), on the default (compiled) path."""
    r = benchmark(M.simulate, M.case("table4"))
    assert r.info["method"] == "compiled" and r.stopped


def test_sim_drum_brake_mbs_scipy(benchmark):
    """The same on scipy's path (Radau for a run this long: LSODA takes twice as long)."""
    r = benchmark.pedantic(
        M.simulate, (M.case("table4"),), {"method": "auto"}, rounds=2, iterations=1
    )
    assert r.stopped


def test_sim_disc_brake(benchmark):
    """The CLI model disc-brake with its defaults (Table 5 inputs), compiled path."""
    r = benchmark(DB.simulate, DB.case("table5"))
    assert r.stopped


def test_sim_disc_brake_scipy(benchmark):
    r = benchmark(DB.simulate, DB.case("table5"), method="LSODA")
    assert r.stopped


def test_sim_disc_brake_mbs_compiled(benchmark):
    """The multibody SIME 45K (disc-brake-mbs), Table 5 inputs to the stop at ~1.7 s, on
    the compiled path: explicit steps of ~26 us bounded by the stability of the pins'
    and pads' modes (~9.5 kHz), ~5.5e5 evaluations."""
    r = benchmark(MD.simulate, MD.case("table5"), method="compiled")
    assert r.info["method"] == "compiled" and r.stopped


def test_sim_disc_brake_mbs_scipy(benchmark):
    """The same run on scipy's Radau (the model's default, the report's path); its peer."""
    r = benchmark.pedantic(
        MD.simulate, (MD.case("table5"),), {"method": "Radau"}, rounds=3, iterations=1
    )
    assert r.stopped


def test_sim_disc_brake_mbs_case4_compiled(benchmark):
    """Fig. 12 case 4 to the stop at ~0.16 s, compiled (the braking time sets the cost)."""
    r = benchmark(MD.simulate, MD.case("fig12_case4"), method="compiled")
    assert r.info["method"] == "compiled" and r.stopped


def test_sim_disc_brake_mbs_case4_scipy(benchmark):
    r = benchmark.pedantic(
        MD.simulate, (MD.case("fig12_case4"),), {"method": "Radau"}, rounds=3, iterations=1
    )
    assert r.stopped


# --- one widget update: re-solve and redraw -------------------------------------------------
def test_widget_car(benchmark):
    """Paper A's slider: standard + differential simulation and the 2 x 2 figure."""
    vals = {"v0": 50 / 3.6}
    std, dif = benchmark(car_widget_update, vals)
    assert std.metrics["braking_time"] and dif.metrics["braking_time"]


def test_widget_car_solve_only(benchmark):
    benchmark(car_widget_solve, {"v0": 50 / 3.6})


def test_widget_car_plot_only(benchmark):
    std, dif = car_widget_solve({"v0": 50 / 3.6})
    assert benchmark(car_widget_plot, std, dif) > 1000


def test_widget_drum(benchmark):
    """Drum-brake slider (fig12_case3 with gap 0.5 mm): one simulation and Fig. 8's plot."""
    r = benchmark(drum_widget_update, gap_mm=0.5)
    assert r.stopped


def test_widget_drum_solve_only(benchmark):
    from brakelab.widgets.brakes import drum_update

    benchmark(drum_update, gap_mm=0.5)


def test_widget_drum_mbs(benchmark):
    """The drum slider on the multibody model: one simulation and Fig. 8's plot."""
    r = benchmark(drum_widget_update, gap_mm=0.5, model="multibody")
    assert r.stopped


def test_widget_drum_mbs_solve_only(benchmark):
    from brakelab.widgets.brakes import drum_update

    benchmark(drum_update, gap_mm=0.5, model="multibody")


def test_widget_drum_plot_only(benchmark):
    from brakelab.widgets.brakes import drum_update

    r = drum_update(gap_mm=0.5)
    assert benchmark(drum_widget_plot, r) > 1000


# --- Fig. 9 gap sweep -------------------------------------------------------------------------
def test_fig9_sweep_paper_gaps(benchmark):
    """K_d at the 4 gaps paper B plots (0.6, 0.75, 1.0, 1.3 mm)."""
    kd = benchmark.pedantic(fig9_sweep, (FIG9_PAPER_GAPS_MM,), rounds=3, iterations=1)
    assert kd[0] < kd[-1]


def test_fig9_sweep_fine(benchmark):
    """K_d at 15 gaps, 0.6-1.3 mm in 0.05 mm steps."""
    kd = benchmark.pedantic(fig9_sweep, (FIG9_FINE_GAPS_MM,), rounds=2, iterations=1)
    assert len(kd) == len(FIG9_FINE_GAPS_MM)
