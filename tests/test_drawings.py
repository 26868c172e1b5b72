"""The drawings of the papers' schemes: drawn from the parameter files, labelled with the
equations' symbols, and checked by a criterion that can fail."""

import math

import pytest

from brakelab.numeric import car as C
from brakelab.numeric import disc_brake as DB
from brakelab.numeric import drum_brake as DR
from brakelab.plots import brake_schemes as S
from brakelab.plots import car_schemes as A
from brakelab.plots import drafting as d
from brakelab.report.registry import Context


def test_dimensions_are_drawn_at_the_data_lengths():
    p = DR.case("table4")
    fig = S.tkt300_construction(p)
    for k in ("R_d", "h_s", "H"):
        # 1e-9: the same floating-point numbers, drawn and read back
        assert d.dimension_length(fig, k) == pytest.approx(1e3 * p[k], rel=1e-9), k
    q = DB.case("table5")
    fig = S.pad_annulus(q["R_o"], q["R_i"], q["D_disc"] / 2, math.radians(60))
    assert d.dimension_length(fig, "R_o") == pytest.approx(1e3 * q["R_o"], rel=1e-9)
    assert d.dimension_length(fig, "R_i") == pytest.approx(1e3 * q["R_i"], rel=1e-9)


def test_a_changed_parameter_changes_the_drawing():
    p = dict(DR.case("table4"))
    p["H"] = 0.70
    assert d.dimension_length(S.tkt300_construction(p), "H") == pytest.approx(700.0)


def test_part_numbers_of_the_papers_captions():
    fig = S.tkt300_construction(DR.case("table4"))
    assert {f"part:{n}" for n in range(1, 10)} <= d.tags(fig)
    fig = S.sime45k_construction(DB.case("table5"))
    assert {f"part:{n}" for n in range(1, 9)} <= d.tags(fig)


def test_calculation_scheme_has_the_symbols_of_eq4():
    tags = d.tags(A.calculation_scheme(C.parameters()))
    names = [t[4:].split("#")[0] for t in tags if t.startswith("sym:")]
    for s in ("m_1", "m_2", "m_3", "X_1", "X_2", "X_3", "F_B"):
        assert names.count(s) == 1, s
    for s in ("C_T", "F_T", "F_CT"):
        assert names.count(s) == 2, s  # two links; F_T and F_CT on each pump row


def test_claim_fails_when_a_label_is_missing(tmp_path):
    from brakelab.report.claims import drawings as D

    fig = A.calculation_scheme(C.parameters())
    ok = D._judge(Context(tmp_path), "ok", fig, syms=("m_1", "C_T*2"))
    assert ok.status == "pass" and ok.basis == "input" and ok.figures
    fig = A.calculation_scheme(C.parameters())
    bad = D._judge(Context(tmp_path), "bad", fig, syms=("m_4", "C_T*3"), dims={"R_T": 125.0})
    assert bad.status == "fail"
    assert "symbol m_4" in bad.note and "C_T x3" in bad.note and "R_T: drawn nan" in bad.note


def test_every_drawing_claim_passes_on_the_committed_data(tmp_path):
    from brakelab.report.build import run_claims

    ids = {"A.fig1", "A.fig2", "A.fig3", "B.fig2", "B.fig3", "B.fig4", "B.fig5", "B.fig6"}
    rows = run_claims(tmp_path, ids=ids)
    assert {r["id"] for r in rows} == ids
    for r in rows:
        assert r["status"] == "pass", (r["id"], r["note"])
        assert r["basis"] == "input" and any(f.endswith(".png") for f in r["figures"])


def test_animation_player_is_self_contained():
    from brakelab.plots import mechanism as M

    html = M.html_player(DR.simulate(DR.case("table3"), t_end=0.06), frames=3, t_max=0.05)
    assert html.count("data:image/png;base64,") == 3 + 1  # the list and the first frame
    assert "http" not in html and "//cdn" not in html and "<link" not in html
