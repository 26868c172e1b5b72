"""Every A.* claim of the report: its status and basis as recorded (an erratum with its
two printed statements and its derivation); the fits reach their targets; the
unidentifiable split i*q stored at a plausible value and flagged."""

import math

import pytest

from brakelab.report.build import evaluate
from brakelab.reproduction import car_identify as ID
from brakelab.targets import targets


@pytest.fixture(scope="module")
def rows():
    ids = [t for t in targets() if t.startswith("A.")]
    return {r["id"]: r for r in evaluate(ids)}


def test_every_paper_A_claim_as_recorded(rows):
    from brakelab.report import expected

    rec = expected.read()
    assert set(rows) == {t for t in targets() if t.startswith("A.")}
    for tid, r in rows.items():
        assert (r["status"], r["basis"]) == (rec[tid]["status"], rec[tid]["basis"]), tid
        if r["status"] == "erratum":
            assert "Eq." in r["note"] and len(r["note"]) > 100  # the derivation is given
            assert len(r["quotes"]) == 2 and r["detail"]


def test_basis_declared(rows):
    for tid in ID.FIT_STANDARD + ID.FIT_DIFFERENTIAL:
        assert rows[tid]["basis"] == "fitted"
    # the decay time's 5 % band was chosen with the paper's value in view: not a
    # prediction's criterion; Figs. 4a and 5b restate it and the fitted stop
    for tid in (*ID.PREDICTED, "A.fig4a", "A.fig5b"):
        assert rows[tid]["basis"] == "fitted", tid
    assert rows["A.fig4a"]["same_evidence"] == "A.text.diff_decay_time"
    # true by the model's construction: no damping with a constant F_T; one pressure P
    for tid in ("A.text.std_undamped", "A.text.diff_equal_forces", "A.fig6a", "A.fig6b"):
        assert rows[tid]["basis"] == "structural"


def test_fits_reach_their_targets_and_a_pass_is_within_tolerance(rows):
    for tid in ID.FIT_STANDARD + ID.FIT_DIFFERENTIAL:
        # least_squares converges to ~1e-6; the file stores 6 significant digits
        assert abs(rows[tid]["rel_error"]) < 1e-4, tid
    for tid, r in rows.items():
        if targets()[tid].kind == "number" and r["status"] == "pass":
            assert abs(r["rel_error"]) <= targets()[tid].tolerance, tid


def test_figures_written(rows):
    for tid in ("A.fig4a", "A.fig4b", "A.fig5a", "A.fig5b", "A.fig6a", "A.fig6b"):
        assert any(f.endswith(".png") for f in rows[tid]["figures"]), tid


def test_decay_rate_reported_beside_the_decay_time(rows):
    r = rows["A.text.diff_decay_time"]
    rate = r["extra"]["decay_rate [1/s]"]
    # the 5 % band: A0 exp(-rate t) = 0.05 A0 at the decay time, if the decay is exponential;
    # 10 % allows for the first, non-exponential swing before the fit window (50 % of A0)
    assert rate * r["reproduced"] == pytest.approx(math.log(20), rel=0.1)
    names = [x["name"] for x in r["readings"]]
    assert names == ["band 10 %", "band 5 %", "band 2 %"] and r["criterion"]
    vals = [x["value"] for x in r["readings"]]
    assert vals == sorted(vals)  # a tighter band takes longer


def test_unidentifiable_split_is_plausible_and_flagged():
    from brakelab.data import load
    from brakelab.numeric import car as C

    p = C.parameters()
    raw = load("gaz3110.toml")
    for k in ("i", "q", "J_r"):
        assert (
            "not identifiable" in raw["parameters"][k]["note"]
            or "split" in raw["parameters"][k]["note"]
        ), k
    u = raw["unidentifiable"]["i_q"]
    # the product is what the fit fixes: the stored split keeps it (6 digits stored)
    assert p["i"] * p["q"] * 1e6 == pytest.approx(u["value"], rel=1e-5)
    # a gear pump turns at a few thousand rpm, not 23,000, at the paper's 36 km/h
    rpm = p["i"] * p["R_T"] * p["v0"] / (p["R_r"] * p["R_K"]) * 60 / (2 * math.pi)
    assert 1000 < rpm < 4000
