"""The TKT-300 with paper B's multibody elements (brakelab.numeric.drum_brake_mbs)."""

import math

import numpy as np
import pytest
import sympy as sp

from brakelab.errors import ParameterError
from brakelab.numeric import drum_brake as D2
from brakelab.numeric import drum_brake_mbs as M
from brakelab.reproduction import drum_mbs_identify as MI
from brakelab.reproduction import drum_mbs_runs as MR
from brakelab.reproduction import fig15_piston as F15
from brakelab.reproduction import table2_dof as T2
from brakelab.symbolic import drum_brake_mbs as S
from brakelab.symbolic import solver_functions as SF


@pytest.fixture(scope="module")
def run_t3():
    return M.simulate(M.case("table3"))


def test_degrees_of_freedom_are_table2s_in_plane_ones():
    m = S.derive(True, 5, True)
    # Table 2: 11 = 7 in-plane (drum 1, levers 2, shoes 2 x 2) + 4 out of the plane
    assert [s.name for s in m.q] == [
        "phi",
        "theta_1",
        "theta_2",
        "x_sh1",
        "y_sh1",
        "x_sh2",
        "y_sh2",
    ]
    assert 7 * 6 - 3 * 5 - 2 * 6 - 2 * 2 == 11
    assert len(S.derive(False, 1, False).q) == 3  # the two-lever model


def test_contact_points_split_the_paper_force():
    """Uniform penetration: n_c points with k / n_c give the paper's k p**n (Eq. 17)."""
    outs, args, nq = S.fused_rhs(True, 5, True)
    N1 = outs[nq + 4]  # normal force of shoe 1
    pv = sp.Rational(1, 10000)
    sub = {a: 0 for a in args}
    sub.update({S.omega: 1, S.R_d: 1})
    sub.update(
        {
            S.x_1: sp.Rational(3, 10000) + pv,
            S.lam: sp.Rational(3, 10000),
            S.beta: 0,
            SF.k: 10**9,
            SF.n: sp.Rational(3, 2),
            SF.d_max: 1,
            SF.p_max: sp.Rational(1, 10000),
        }
    )
    # beta = 0: every point on the centre line, penetration pv
    assert float(N1.subs(sub)) == pytest.approx(1e9 * 1e-4**1.5, rel=1e-12)


# full run only: it re-derives the whole multibody model in sympy and evaluates it
# symbolically (evalf), minutes of CPU; the generated code it checks is what every other test runs
@pytest.mark.full
def test_generated_vs_evalf_full_model():
    p = M.case("fig10")
    var = M.variant(p)
    G = M._generated(var)
    outs, args, nq = S.fused_rhs(*var)
    st = M.static_state(p)
    vals = M._values(p, st["F_s0"], True)
    y = [0.3, *st["q_static"].tolist(), 50.0, 0.01, -0.02, 1e-3, 2e-3, -1e-3, 3e-3]
    num = G["rhs"](0.05, *y, *vals, *M._contact(p))
    sub = dict(zip(args, [0.05, *y, *vals, *M._contact(p)], strict=True))
    ref = [float(e.evalf(subs=sub)) for e in outs[: nq + 2]]
    np.testing.assert_allclose(num[: nq + 2], ref, rtol=1e-9, atol=1e-9)  # round-off only


def test_bushing_stiffness_is_the_pins():
    p = M.case("table4")
    d, L, E, G, kap = p["d_p"], p["L_p"], p["E_st"], p["G_st"], p["kappa_s"]
    bend = L**3 / (48 * E * math.pi * d**4 / 64)  # simply supported, load at mid-span
    shear = L / (4 * kap * G * math.pi * d**2 / 4)
    assert M.bushing_stiffness(p) == pytest.approx(1 / (bend + shear), rel=1e-12)


@pytest.mark.parametrize("name,changes", [("table4", {}), ("fig9", {"gap": 1.25e-3})])
def test_two_lever_variant_is_the_two_lever_model(name, changes):
    """The first ablation step (no bushings, one point, STEP, regularized stop) with the
    two-lever model's lever data is that model, gravity on in both (statics and
    dynamics), on the Table 4 and Fig. 9 cases: an independent rebuild of the two-lever
    model (its own Lagrangian in symbolic.drum_brake_mbs, checked against Kane's method
    in test_kane_and_lagrange_agree_through_the_impact; issue 19 quotes an Exudyn
    rebuild at 0.1 % in K_d, 0.04 % in t_B). Both at rtol 1e-9 on the compiled path:
    the two right-hand sides are the same equations written twice, so the metrics agree
    to the integration error, 1e-5 (the preload to 1e-7, the contact instant to 1e-6)."""
    b = D2.brake_params()
    te = 0.35 if name == "fig9" else None
    kw = dict(rtol=1e-9, atol_scale=1e-3, method="compiled", t_end=te)
    ra = M.simulate(M.case(name, m_L=b["m_L"], h_M=b["h_M"], **changes, **M.BASE_VARIANT), **kw)
    ro = D2.simulate(D2.case(name, **changes), **kw)
    assert ra.static["F_s0"] == pytest.approx(ro.static["F_s0"], rel=1e-6)
    a, o = ra.metrics, ro.metrics
    for k in ("braking_time", "T_B_steady", "Kd_torque", "t_contact"):
        if o[k] is not None:
            assert a[k] == pytest.approx(o[k], rel=1e-5), (name, k)
    for lv in ("lever1", "lever2"):
        assert a["Kd"][lv] == pytest.approx(o["Kd"][lv], rel=1e-5), (name, lv)


def test_energy_audit_whole_system(run_t3):
    m = run_t3.metrics
    assert abs(m["energy_residual"]) < 1e-4  # the charter's 1 %, with a wide margin


def test_stop_is_an_event_and_the_drum_is_held(run_t3):
    m = run_t3.metrics
    assert run_t3.stopped and m["held"]
    nq = len(run_t3.q_names)
    assert abs(run_t3.y[nq, -1]) < 1e-9  # the drum's speed is zero at the stop
    # not held: static friction below the load (lowering, mu_s R_d sum N < |T_R|)
    r = M.simulate(M.case("fig9", mu_s=0.05))
    assert r.stopped and r.held is False


def test_stick_stop_close_to_the_regularized_one():
    a = M.simulate(M.case("fig12_case3")).metrics
    b = M.simulate(M.case("fig12_case3", stop="regularized")).metrics
    # the regularized run ends at v_eps = 1 mm/s: J (v_eps / R_d) / (T_B + T_R) later
    # here, 1e-5 s of 0.17 s
    assert a["t_stop"] > b["t_stop"]
    assert a["t_stop"] - b["t_stop"] < 1e-3


@pytest.mark.slow
def test_convergence_tenfold_tolerances():
    c = M.convergence(M.case("table3"))
    assert c["max_rel_change"] < 0.01  # the charter's 1 %


# full run only: a second symbolic formulation (KanesMethod) derived and integrated
# through the impact, tens of seconds; the quick loop keeps the Lagrange model's own tests
@pytest.mark.full
@pytest.mark.slow
def test_kane_and_lagrange_agree_through_the_impact():
    p = M.case("fig12_case3", runout=0.25e-3)
    r = M.formulations_agree(p, t_end=0.03)
    assert r["t_contact"] is not None and r["t_contact"] < 0.025  # the impact is in the run
    assert r["N_peak"] > 1000.0  # the shoes are pressed, not just touched
    assert r["rhs_rel"] < 1e-10  # the two right-hand sides: round-off
    assert r["max_rel"] < 1e-6  # the 1e-6 on the states


def test_bad_inputs_one_line():
    with pytest.raises(ParameterError) as e:
        M.simulate(M.case("table3", n_c=2.5))
    assert "n_c" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(ParameterError) as e:
        M.case("table3", release="magnet").values and M.simulate(M.case("table3", release="magnet"))
    assert "release" in str(e.value)
    with pytest.raises(ParameterError):
        M.case("table3", nonsense=1.0)


@pytest.mark.slow
def test_stored_identification_reproduces_its_targets():
    from brakelab.data import load

    rec = load("tkt300.toml")["mbs_identification"]
    p = M.case("table4")
    vals = {k: p[k] for k in MI.IDENTIFIED}
    got = MI.claim_values(**vals)
    c = [c for c, _, _ in MI.CLAIMS]
    # the record is rounded to 5 digits (peaks and first contacts located on the
    # interpolant since issue 19: before, the first contacts were sampled at the steps)
    assert got[c[0]] == pytest.approx(rec["Kd1_overshoot"], rel=1e-3)
    assert got[c[1]] == pytest.approx(rec["Kd2_overshoot"], rel=1e-3)
    assert got[c[2]] == pytest.approx(rec["t_contact_table3"], rel=1e-3)
    assert got[c[3]] == pytest.approx(rec["t_contact_table4"], rel=1e-3)
    # the stored values are the optimum within the bounds: each one moved inward by
    # 10 % makes the declared claims' squared error larger
    tg = MI.identification_targets()
    cost = float(np.sum(MI._residuals(vals, tg) ** 2))
    for k, (_lo, hi, _) in MI.IDENTIFIED.items():
        inward = vals[k] * (1.1 if vals[k] < hi else 0.9)
        moved = float(np.sum(MI._residuals({**vals, k: inward}, tg) ** 2))
        assert moved > cost, k


def test_identification_targets_follow_from_e2():
    from brakelab.numeric import engagement as E

    tg = MI.identification_targets()
    c = tg["Table 3 first contact by E2"][0]
    p = M.case("table3")
    from brakelab.targets import paper_value

    ts = E.stop_time(
        p["J"],
        p["omega"],
        paper_value("B.table3.T_B.model3d"),
        p["T_R"],
        D2.rise(p),
        eps=M.spring_relaxation(p),
        t_c=c,
    )
    # the contact instant and Table 3's braking time add up to E2's stop instant
    assert ts - c == pytest.approx(paper_value("B.table3.t_B.model3d"), rel=1e-9)


def test_cli_model_and_bad_input(capsys):
    import json

    from brakelab.cli import main

    args = ["simulate", "drum-brake-mbs", "--set", "J=1.245", "--set", "T_R=213.2"]
    assert main([*args, "--set", "gap=0.3mm", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["metrics"]["held"] is True and out["metrics"]["braking_time"] > 0
    assert main([*args, "--set", "n_c=2.5"]) == 2
    assert main([*args, "--set", "release=magnet"]) == 2
    assert "drum-brake" in __import__("brakelab.simulate").simulate.models()  # the old one


def test_lsoda_and_radau_agree():
    p = M.case("fig12_case3")
    a = M.simulate(p, method="LSODA").metrics
    b = M.simulate(p, method="Radau").metrics
    for k in ("braking_time", "T_B_steady", "Kd_max", "Kd_torque"):
        assert b[k] == pytest.approx(a[k], rel=0.01), k  # the charter's 1 %


# full run only: the model re-derived and run at more contact points (tens of seconds)
@pytest.mark.full
@pytest.mark.slow
def test_five_contact_points_are_enough():
    a = M.simulate(M.case("fig12_case3")).metrics
    b = M.simulate(M.case("fig12_case3", n_c=9.0)).metrics
    for k in ("braking_time", "Kd_max", "Kd_torque"):
        assert b[k] == pytest.approx(a[k], rel=0.01), k  # the charter's 1 %


def test_fig15_piston_share_estimate():
    r = F15.fig15_piston_share()
    q = M.case("fig15")
    T_s = MR.run("fig15").static["T_static"]
    # Eq. (1) integrated: the load decelerates the drum from the release, the brake from
    # the contact with its full torque
    lhs = q["J"] * q["omega"]
    rhs = q["T_R"] * r["t_stop_thruster"] + T_s * r["t_B_thruster"]
    assert rhs == pytest.approx(lhs, rel=1e-12)
    assert 0 < r["sigma"] < 1  # a share of the stroke
    assert r["t_B_thruster"] < r["t_B_magnet"]  # from the contact the thruster is faster


def test_piston_law_thruster():
    with pytest.raises(ParameterError) as e:
        M.simulate(M.case("fig15", release="piston"))  # the magnet brake has no piston
    assert "release" in str(e.value)
    r = MR.run("fig15", actuator="thruster", release="piston")
    assert r.stopped and r.held
    assert abs(r.metrics["energy_residual"]) < 1e-4  # the charter's 1 %, with margin
    p = r.params
    # the levers follow the piston until the shoes touch: the tops' closing is the
    # piston's, c_T t / t_piston, within the link's give F / k_p
    k_p, c_T = M._piston_args(p, r.static)
    i = int(np.flatnonzero((r.N > 0).any(axis=0))[0])
    c = p["H"] * (np.sin(r.y[1, i]) + np.sin(r.y[2, i]))
    assert c == pytest.approx(c_T * r.t[i] / p["t_piston"], rel=1e-3)
    # they touch before the piston reaches sigma_T, where the static closing (with the
    # linings pressed in) is
    assert r.t[i] < p["sigma_T"] * p["t_piston"]


@pytest.mark.slow
def test_stored_sigma_reproduces_fig15():
    from brakelab.targets import paper_value

    f = F15.fig15_piston()
    # secant tolerance 1e-4 on sigma, value rounded to 3 digits in data: 0.5 % on the increase
    target = paper_value("B.fig15.braking_time_increase")
    assert f["increase_release"] == pytest.approx(target, rel=5e-3)
    assert f["Kd"][1] < f["Kd"][0]  # predicted: the thruster brake is the less dynamic


def test_a_run_prints_no_runtime_warning():
    # a chapter cell that writes to stderr fails nbval and the browser test: the contact
    # points that do not touch evaluate k p**n at p < 0, which must stay silent (their
    # force is switched off), in the static state as in the integration; a stiff contact
    # (k = 1e10 N/m**1.5, as the "what it takes" scans try) leaves points off the drum
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        st = M.static_state(M.case("fig9", k=1e10))
        r = M.simulate(M.case("table3"), t_end=0.05)
    assert min(st["N_static"]) > 0 and r.t[-1] > 0.04


# --- the compiled path (brakelab.numeric.compiled) against scipy's ------------------------
#: agreement of the compiled run's metrics with scipy's (LSODA / Radau, the "auto" choice).
#: Measured against runs at 1000x tighter tolerances (rtol 1e-9, atol / 1000), the compiled
#: path is within 1.0e-3 and scipy's within 1.7e-3 on these cases (K_d, t_B, first contact
#: are maxima and instants read off the output points), so they differ by less than the
#: sum; 5e-3 is below the effect of any step of interest (0.05 mm of gap moves K_d ~1 %).
#: The piston law: scipy's LSODA is 4e-3 from the tight run there (the law's kink at the
#: end of the descent), so the charter's 1 % is the bound for that case.
MBS_AGREE = 5e-3
MBS_KEYS = ("braking_time", "t_stop", "Kd_max", "Kd_torque", "T_B_steady", "t_contact")


@pytest.mark.parametrize(
    "name,t_end,changes,tol",
    [
        ("table3", None, {}, MBS_AGREE),
        ("table4", 0.35, {}, MBS_AGREE),
        ("fig9", 0.35, {"gap": 1.25e-3}, MBS_AGREE),
        ("table3", None, dict(M.BASE_VARIANT), MBS_AGREE),
        ("fig9", None, {"mu_s": 0.05}, MBS_AGREE),  # lowering to the stop, not held
        ("fig15", None, dict(actuator="thruster", release="piston"), 1e-2),
    ],
)
def test_compiled_matches_scipy(name, t_end, changes, tol):
    p = M.case(name, **changes)
    a = M.simulate(p, t_end=t_end, method="compiled")
    b = M.simulate(p, t_end=t_end, method="auto")
    assert a.info["method"] == "compiled" and b.info["method"] in ("LSODA", "Radau")
    assert a.stopped == b.stopped and a.held == b.held
    if t_end is None:
        assert a.stopped  # the stop event and the stick condition kept
    for k in MBS_KEYS:
        if b.metrics[k] is not None:
            assert a.metrics[k] == pytest.approx(b.metrics[k], rel=tol), k
    for lv in ("lever1", "lever2"):
        assert a.metrics["Kd"][lv] == pytest.approx(b.metrics["Kd"][lv], rel=tol), lv
    assert abs(a.metrics["energy_residual"]) < 1e-4  # the charter's 1 %, with a margin
    nq = len(a.q_names)
    if a.stopped:  # the drum's speed at the stop: zero (stick) or v_eps / R_d
        w_stop = 0.0 if p["stop"] == "stick" else p["v_eps"] / p["R_d"]
        assert abs(a.y[nq, -1] - w_stop) < 1e-9


def test_compiled_is_the_default_and_off_switch(monkeypatch):
    p = M.case("table3")
    assert M.simulate(p, t_end=0.05).info["method"] == "compiled"
    monkeypatch.setenv("BRAKELAB_COMPILED", "off")
    assert M.simulate(p, t_end=0.05).info["method"] == "LSODA"


def test_compiled_keeps_the_run_time_budget(monkeypatch):
    from brakelab.errors import BudgetError
    from brakelab.numeric import budget

    monkeypatch.setitem(budget.MAX_RHS, "drum-brake-mbs-compiled", 600)  # 100 steps: too few
    with pytest.raises(BudgetError, match="budget of 600 evaluations is spent"):
        M.simulate(M.case("table3"), method="compiled")


# a fresh process: one multibody run; whether sympy was imported and whether numba
# compiled anything (its dispatchers' cache misses) in this process
_WARM_PROBE = """
import json, sys
from brakelab.numeric import compiled
from brakelab.numeric import drum_brake_mbs as M
r = M.simulate(M.case("table3"))
G = M._generated(M.variant(r.params))
mod = compiled._module(G["rhs"], G["nq"], len(G["params"]) + 5, G["nq"] + 1, G["nq"] + 6)
miss = sum(sum(f.stats.cache_misses.values())
           for f in (compiled.integrator().integrate, mod.rhs, mod.outputs))
print(json.dumps({"sympy": "sympy" in sys.modules, "misses": miss,
                  "method": r.info["method"], "t_B": r.metrics["braking_time"]}))
"""


def _warm_probe():
    import json
    import subprocess
    import sys

    p = subprocess.run(
        [sys.executable, "-c", _WARM_PROBE], capture_output=True, text=True, timeout=900
    )
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_warm_process_neither_derives_nor_compiles():
    first = _warm_probe()  # may build (cold cache): derive, lambdify, compile
    warm = _warm_probe()
    assert warm["method"] == "compiled"
    assert not warm["sympy"]  # the generated functions loaded as source
    assert warm["misses"] == 0  # numba's machine code loaded from its cache
    assert warm["t_B"] == first["t_B"]


def test_table2_dof_map_from_the_joint_inventory():
    from brakelab.data import load
    from brakelab.symbolic.kinematics import gruebler_dof

    d = T2.dof_map()
    raw = load("paper_B/closed_form_inputs.toml")["table2"]
    n = {k: int(v["value"]) for k, v in raw.items() if isinstance(v, dict)}
    # the inventory's count is Table 2's Gruebler count
    assert d["total"] == gruebler_dof(
        n["moving_parts"],
        {
            "revolute": n["revolute"],
            "fixed": n["fixed"],
            "parallel_primitive": n["parallel_primitive"],
        },
        redundant=n["redundant"],
    )
    # the in-plane freedoms are this model's coordinates, in its order
    assert d["coordinates"] == [s.name for s in S.derive(True, 5, True).q]
    # the others: each shoe's axial translation and its turn about the vertical
    assert d["out_of_plane"] == [
        ("shoe 1", "tz"),
        ("shoe 1", "ry"),
        ("shoe 2", "tz"),
        ("shoe 2", "ry"),
    ]


def test_drum_widget_frames_and_drawing_take_either_model():
    from brakelab import frames
    from brakelab.plots import mechanism
    from brakelab.widgets.brakes import drum_update

    a = drum_update(gap_mm=0.5, model="two-lever")
    b = drum_update(gap_mm=0.5, model="multibody")
    assert isinstance(b, M.MBSRun) and b.stopped and b.held
    # the same inputs: t_B is set by J, omega and the torque setting in both (Eq. 3);
    # the paper's elements move it by < 0.5 % (the ablation), the lever data by ~1 %
    assert b.metrics["braking_time"] == pytest.approx(a.metrics["braking_time"], rel=0.02)
    with pytest.raises(ParameterError) as e:
        drum_update(model="3-d")
    assert "model" in str(e.value) and "\n" not in str(e.value)
    # the multibody thruster brake: the STEP over the piston descent, as paper B models it
    assert drum_update(actuator="thruster", model="multibody").params["release"] == "step"
    # the drawing places each shoe by its own displacement on the bushing
    i = int(np.argmax(b.N[0] > 0))
    shifts = mechanism._shoe_shifts(b, i, [None, None], 40.0)
    assert shifts[0] == pytest.approx(40.0 * b.y[3, i])  # x_sh1, inward (+x)
    assert shifts[1] == pytest.approx(-40.0 * b.y[5, i])  # x_sh2, inward (-x)
    assert mechanism.draw(b, i).axes
    assert "B-drum-mbs-gap-mu" in frames.registry()
