"""Peaks and first contacts located on the solution's interpolant
(brakelab.numeric.brake_common.located_metrics): where they are, and in how many calls."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from brakelab.numeric import brake_common as BC
from brakelab.numeric import drum_brake as D

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import peers_drum as PD  # noqa: E402  (the scalar searches: the benchmark's peer)

#: a two-shoe test signal: shoe i's normal force sin(w t) - c_i (positive from its first
#: contact), its friction half that, the torque their sum; samples 0.1 s apart
W, C = 7.0, (0.3, 0.6)


def _interp():
    t = np.linspace(0.0, 1.0, 11)
    y = np.vstack([np.sin(W * t), np.cos(W * t)])  # the state and its own rate
    return BC.Interpolant(t, y, lambda tt, yy: np.array([W * yy[1], -W * yy[0]]))


def _fields(calls):
    def fields(tt, yy):
        calls.append(len(tt))
        n = np.vstack([yy[0] - c for c in C])
        return n, 0.5 * n, 0.5 * n.sum(axis=0)

    return fields


def _samples(interp):
    n, f, tb = _fields([])(interp.t, interp.y)
    return n, f, tb


def test_states_are_the_interpolant_at_many_points():
    interp = _interp()
    k, th = np.array([0, 3, 3, 9]), np.array([0.0, 0.25, 1.0, 0.7])
    t, y = interp.states(k, th)
    for m in range(len(k)):
        tm, ym = interp.at(int(k[m]), float(th[m]))
        assert t[m] == tm
        np.testing.assert_allclose(y[:, m], ym, rtol=0, atol=1e-15)


def test_peaks_and_contacts_as_the_scalar_searches_find_them():
    """The batched searches give the peaks of scipy's scalar Brent search to round-off
    (the largest value of a smooth peak: an error of the peak's place th enters squared)
    and the first contacts of 50 bisections exactly (the same dyadic grid of th)."""
    interp = _interp()
    n, f, tb = _samples(interp)
    out = BC.located_metrics(interp, n, f, tb, _fields([]))
    for i in range(2):
        ref = PD.scalar_peak(interp, lambda tt, yy, i=i: 0.5 * (yy[0] - C[i]), f[i])
        assert out["F_f_max"][i] == pytest.approx(ref, rel=1e-13)
        # the interpolant's peak lies between the samples: above the largest sample
        assert out["F_f_max"][i] > f[i].max() + 1e-4
        first = int(np.flatnonzero(n[i] > 0)[0])
        assert out["t_contact_shoe"][i] == PD.bisection(
            interp, first, lambda tt, yy, i=i: yy[0] - C[i] > 0
        )
        # and near the true instant arcsin(c) / w (the interpolant's error, h = 0.1 s)
        assert out["t_contact_shoe"][i] == pytest.approx(np.arcsin(C[i]) / W, abs=1e-4)
    ref_t = PD.scalar_peak(interp, lambda tt, yy: 0.5 * (2 * yy[0] - sum(C)), tb)
    assert out["T_B_max"] == pytest.approx(ref_t, rel=1e-13)
    assert out["t_contact"] == min(out["t_contact_shoe"])


def test_every_search_shares_each_call():
    """About ten calls of ``fields`` in all, each with the points of every search still
    running (the panel's move paid about 300 scalar calls before, 1 ms each)."""
    interp = _interp()
    calls = []
    BC.located_metrics(interp, *_samples(interp), _fields(calls))
    assert len(calls) <= 10
    assert calls[0] == 3 * (BC.SECTIONS + 1) + 2 * (BC.SECTIONS - 1)


def test_no_contact_and_contact_from_the_start():
    interp = _interp()
    n, f, tb = _samples(interp)
    none = BC.located_metrics(interp, -np.abs(n) - 1, f, tb, _fields([]))
    assert none["t_contact"] is None and none["t_contact_shoe"] == (None, None)
    first = BC.located_metrics(interp, np.abs(n) + 1, f, tb, _fields([]))
    assert first["t_contact_shoe"] == (0.0, 0.0)


def test_drum_run_peaks_as_the_scalar_search_finds_them():
    """On a drum run (the panel's start, Fig. 12 case 3) the located K_d of each shoe, the
    torque's and the first contact are those of the scalar searches on the same
    interpolant (the benchmark's peer, benchmarks/peers_drum.py), to round-off."""
    r = D.simulate(D.case("fig12_case3"))
    ref = PD.scalar_located(r)
    for i in range(2):
        assert r.metrics["Kd"][f"lever{i + 1}"] == pytest.approx(
            ref["F_f_max"][i] / r.static["F_static"][i], rel=1e-12
        )
    assert r.metrics["Kd_torque"] == pytest.approx(ref["T_B_max"] / r.static["T_static"], rel=1e-12)
    assert r.metrics["t_contact"] == pytest.approx(ref["t_contact"], rel=1e-14)
