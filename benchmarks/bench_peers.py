"""Peers side by side: brakelab's generated functions against a hand-written numpy
version and PyDy (lambdify and Cython), the TKT-300 (compiled path and scipy path)
against a hand-written RK45, and the multibody TKT-300 (compiled and scipy paths) against
a PyDy-like peer (Kane's equations, mass matrix solved per call, RK45).

    .venv/bin/python benchmarks/run.py -k bench_peers     # with the ratio table

Each comparison is checked first (same trajectory within the stated tolerance, see
peers_car.py and peers_drum.py); ``run.py`` prints every figure as a ratio to the
brakelab entry of its group.
"""

import numpy as np
import peers_car as PC
import peers_drum as PD
import pytest

from brakelab.numeric import car as C
from brakelab.numeric import drum_brake as D
from brakelab.numeric import drum_brake_mbs as M

CYTHON = PC.cython_status()
CAR_VERSIONS = ["brakelab", "hand-written numpy", "pydy lambdify", "pydy cython"]


@pytest.fixture(scope="module")
def car_versions():
    vs = PC.versions(CYTHON == "ok")
    PC.check(vs)  # same equations, same trajectory: else nothing is timed
    return vs


def _version(vs, name):
    if name not in vs:
        pytest.fail(f"PyDy's Cython generator does not build here: {CYTHON}")
    return vs[name]


@pytest.mark.parametrize("name", CAR_VERSIONS)
def test_car_rhs(benchmark, car_versions, name):
    benchmark.group = "peers: paper A rhs"
    f, n = _version(car_versions, name)
    y = PC.y0(PC.params(), n)
    benchmark(f, 0.0, y)


@pytest.mark.parametrize("name", CAR_VERSIONS)
def test_car_solve(benchmark, car_versions, name):
    benchmark.group = "peers: paper A solve"
    f, n = _version(car_versions, name)
    benchmark(PC.solve, f, n)


@pytest.mark.parametrize("gen", ["lambdify", "cython"])
def test_car_solve_pydy_integrate(benchmark, car_versions, gen):
    """PyDy's own System.integrate (odeint/LSODA) on the same interval."""
    benchmark.group = "peers: paper A solve"
    if gen == "cython" and CYTHON != "ok":
        pytest.fail(f"PyDy's Cython generator does not build here: {CYTHON}")
    benchmark(PC.pydy_integrator(PC.params(), gen))


def test_car_solve_brakelab_simulate(benchmark, car_versions):
    """brakelab's full hybrid simulate of the standard brake (events, outputs), to the stop."""
    benchmark.group = "peers: paper A solve"
    benchmark(C.simulate, PC.params())


@pytest.fixture(scope="module")
def drum_checked():
    p = PD.drum_case("table4")
    PD.check(p)
    return p


def test_drum_solve_brakelab(benchmark, drum_checked):
    """brakelab's default path: the compiled RHS and integrator (brakelab.numeric.compiled)."""
    benchmark.group = "peers: TKT-300 solve"
    r = benchmark(D.simulate, drum_checked)
    assert r.info["method"] == "compiled" and r.stopped


def test_drum_solve_brakelab_scipy(benchmark, drum_checked):
    """brakelab's scipy path: the generated RHS and Jacobian, solve_ivp(LSODA)."""
    benchmark.group = "peers: TKT-300 solve"
    r = benchmark.pedantic(D.simulate, (drum_checked,), {"method": "LSODA"}, rounds=5, iterations=1)
    assert r.stopped


def test_drum_solve_hand_rk45(benchmark, drum_checked):
    benchmark.group = "peers: TKT-300 solve"
    sol = benchmark.pedantic(PD.simulate_hand, (drum_checked,), rounds=3, iterations=1)[0]
    assert np.isfinite(sol.y).all()


@pytest.fixture(scope="module")
def drum_panel_run():
    """The drum panel's start (Fig. 12 case 3, two-lever model) and its located metrics by
    both searches, checked to agree (else nothing is timed)."""
    from brakelab.numeric import panels

    r = panels.drum_run(panels.TWO_LEVER)
    ref = PD.scalar_located(r)
    got = _located(r)
    for a, b in zip(
        [*got["F_f_max"], got["T_B_max"], got["t_contact"]],
        [*ref["F_f_max"], ref["T_B_max"], ref["t_contact"]],
        strict=True,
    ):
        assert abs(a - b) <= 1e-12 * abs(b), (a, b)
    return r


def _located(r):
    from brakelab.numeric import brake_common as BC

    interp, _ = PD.drum_located_inputs(r)
    p = r.params
    vals = D._sym_values(p, r.static["F_s0"])
    return BC.located_metrics(interp, r.N, r.F_f, r.T_B, lambda t, y: D._outputs(p, vals, y)[1:])


def test_located_brakelab(benchmark, drum_panel_run):
    """The drum panel's peaks and first contacts on the interpolant: brakelab's batched
    search (about ten vectorised calls of the shoes' forces)."""
    benchmark.group = "peers: TKT-300 located peaks"
    benchmark(_located, drum_panel_run)


def test_located_scalar(benchmark, drum_panel_run):
    """The same by scipy's scalar Brent search and bisection, one call a point (what
    brakelab did until the batched search: 213 ms of a 251 ms drum panel move, load 7)."""
    benchmark.group = "peers: TKT-300 located peaks"
    benchmark.pedantic(PD.scalar_located, (drum_panel_run,), rounds=5, iterations=1)


@pytest.fixture(scope="module")
def mbs_checked():
    p = M.case("table3")
    PD.check_mbs(p)  # the same trajectory's metrics within 1 %: else nothing is timed
    return p


def test_mbs_solve_brakelab(benchmark, mbs_checked):
    """The multibody TKT-300 (bushings, 5 contact points per lining, armature, Coulomb
    stop), Table 3 to the stop: brakelab's default (compiled) path."""
    benchmark.group = "peers: TKT-300 multibody solve"
    r = benchmark(M.simulate, mbs_checked)
    assert r.info["method"] == "compiled" and r.stopped


def test_mbs_solve_brakelab_scipy(benchmark, mbs_checked):
    """The same on scipy's path (generated RHS and Jacobian, LSODA)."""
    benchmark.group = "peers: TKT-300 multibody solve"
    r = benchmark.pedantic(M.simulate, (mbs_checked,), {"method": "auto"}, rounds=3, iterations=1)
    assert r.stopped


def test_mbs_solve_kane_rk45(benchmark, mbs_checked):
    """PyDy-like: KanesMethod's mass matrix and forcing by numpy, solved per call, RK45."""
    benchmark.group = "peers: TKT-300 multibody solve"
    sol = benchmark.pedantic(PD.simulate_mbs_kane, (mbs_checked,), rounds=1, iterations=1)[0]
    assert sol.status == 1
