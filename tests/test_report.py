"""The reproduction report: every ID, always; statuses honest; scoring on the effect; the
record check; the exit status and the printed summary; the page people read."""

import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from brakelab.data import data_path
from brakelab.report import expected
from brakelab.report.build import _decide, console_lines, md_text, summary
from brakelab.report.registry import BASES, DIAGNOSES, STATUSES, Result
from brakelab.targets import Target, targets

KEYS = {"id", "quantity", "unit", "paper", "reproduced", "rel_error", "tolerance", "status",
        "note", "source", "basis", "figures", "score", "scored", "diagnosis", "quotes",
        "readings", "criterion", "detail", "latex", "extra"}


def target_ids():
    with open(data_path("targets.toml"), "rb") as f:
        return [t["id"] for t in tomllib.load(f)["target"]]


def _cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "brakelab.cli", *args], capture_output=True,
                          text=True, timeout=timeout)


# --- the whole run ----------------------------------------------------------------------
@pytest.mark.slow
def test_every_target_id_exactly_once(reproduction):
    code, doc, out, err = reproduction
    assert [c["id"] for c in doc["claims"]] == target_ids()
    for c in doc["claims"]:
        assert KEYS <= set(c), c["id"]
        assert c["status"] in STATUSES
        assert c["basis"] in BASES, c["id"]


@pytest.mark.slow
def test_exit_status_zero_and_files(reproduction):
    code, doc, out, err = reproduction
    # the run completed and wrote the report: 0, whatever the claims' statuses
    assert code == 0, err
    assert (out / "report.md").is_file() and (out / "report.json").is_file()
    for c in doc["claims"]:
        for f in c["figures"]:
            assert (out / f).is_file() and (out / f).stat().st_size > 0, f


@pytest.mark.slow
def test_every_erratum_quotes_two_printed_statements(reproduction):
    _, doc, _, _ = reproduction
    errata = [c for c in doc["claims"] if c["status"] == "erratum"]
    assert errata
    for c in errata:
        q = c["quotes"]
        assert len(q) == 2 and q[0] != q[1], c["id"]
        assert all(len(x) > 20 for x in q), c["id"]


@pytest.mark.slow
def test_every_fail_has_a_diagnosis_and_says_why(reproduction):
    _, doc, _, _ = reproduction
    for c in doc["claims"]:
        if c["status"] == "fail":
            assert c["diagnosis"] in DIAGNOSES, c["id"]
            assert len(c["note"]) > 60, c["id"]
        else:
            assert c["diagnosis"] is None, c["id"]


@pytest.mark.slow
def test_summary_by_basis_and_status(reproduction):
    _, doc, _, _ = reproduction
    s = doc["summary"]
    assert s == summary(doc["claims"])
    assert sum(c["total"] for c in s["by_basis"].values()) == s["total"] == len(doc["claims"])
    for st in STATUSES:
        assert sum(c[st] for c in s["by_basis"].values()) == s[st]
    pred = [c for c in doc["claims"] if c["basis"] == "predicted"]
    n = sum(c["status"] == "pass" for c in pred)
    assert s["headline"] == f"predictions: {n} of {len(pred)} pass"


@pytest.mark.slow
def test_no_kd_claim_passes_outside_its_overshoot_tolerance(reproduction):
    _, doc, _, _ = reproduction
    tg = targets()
    kd = [c for c in doc["claims"] if tg[c["id"]].score == "overshoot"]
    assert len(kd) >= 9   # Figs. 8-12
    for c in kd:
        sc = c["scored"]
        rel = (sc["brakelab"] - sc["paper"]) / sc["paper"]
        assert rel == pytest.approx(c["rel_error"])
        if c["status"] == "pass":
            assert abs(rel) <= tg[c["id"]].tolerance, c["id"]


@pytest.mark.slow
def test_claims_the_model_cannot_tell_apart_do_not_both_pass(reproduction):
    _, doc, _, _ = reproduction
    tg = targets()
    nums = [c for c in doc["claims"] if tg[c["id"]].kind == "number"
            and isinstance(c["reproduced"], int | float)]
    pairs = []
    for i, a in enumerate(nums):
        for b in nums[i + 1:]:
            same = abs(a["reproduced"] - b["reproduced"]) <= 1e-9 * max(abs(a["reproduced"]), 1)
            apart = abs(a["paper"] / b["paper"] - 1) > 1e-3   # different printed values
            if same and apart:
                pairs.append((a["id"], b["id"]))
                assert not (a["status"] == b["status"] == "pass"), (a["id"], b["id"])
    assert ("B.fig14.F_case1", "B.fig14.F_case3") in pairs   # one caliper at 17 or 0 deg


@pytest.mark.slow
def test_readings_side_by_side(reproduction):
    _, doc, _, _ = reproduction
    rows = {c["id"]: c for c in doc["claims"]}
    for tid in ("B.table3.t_B.model3d", "B.table4.t_B.model3d", "B.table5.t_B.model3d",
                "B.fig15.braking_time_increase", "B.fig14.F_case1", "B.fig14.F_case2",
                "B.fig14.F_case2star", "B.fig10.Kd_runout", "B.fig11.Kd_oval"):
        c = rows[tid]
        assert len(c["readings"]) >= 2 and c["criterion"], tid
        prim = [r for r in c["readings"] if r["primary"]]
        assert len(prim) == 1 and prim[0]["value"] == c["reproduced"], tid
        assert prim[0]["rel_error"] == pytest.approx(c["rel_error"]), tid
    # t_B from the release is later than from the first contact
    for tid in ("B.table3.t_B.model3d", "B.table4.t_B.model3d", "B.table5.t_B.model3d"):
        r = {x["name"]: x["value"] for x in rows[tid]["readings"]}
        assert r["from release"] > r["from first contact"], tid


@pytest.mark.slow
def test_committed_record_matches_the_run(reproduction):
    _, doc, _, _ = reproduction
    assert expected.compare(doc["claims"], expected.read()) == []


@pytest.mark.slow
def test_printed_summary_fits_a_terminal(reproduction):
    _, doc, out, _ = reproduction
    lines = console_lines(doc, out)
    assert len(lines) <= 30
    assert all(len(x) <= 200 for x in lines)
    body = lines[lines.index("not pass:") + 1:-1]
    assert all(len(x) <= 120 for x in body)
    shown = {x.split()[0] for x in body}
    assert shown == {c["id"] for c in doc["claims"] if c["status"] != "pass"}
    assert str(out / "report.md") in lines[-1]


@pytest.mark.slow
def test_report_page_scans(reproduction):
    """report.md: the headline and the basis x status table first; narrow tables; formulas
    as math from sympy's LaTeX, never through emphasis; captions on figures."""
    from markdown_it import MarkdownIt
    from mdit_py_plugins.dollarmath import dollarmath_plugin

    _, doc, out, _ = reproduction
    text = (out / "report.md").read_text(encoding="utf-8")
    lines = text.splitlines()
    assert doc["summary"]["headline"] in lines[2]
    assert lines[4].startswith("| basis |")
    for line in lines:
        if line.startswith("|"):
            assert line.count(" | ") <= 6, line[:80]   # at most 7 columns
    md = MarkdownIt("commonmark").enable("table").use(dollarmath_plugin)
    tokens = md.parse(text)
    maths = [t.content for t in tokens if t.type == "math_block"]
    assert any(r"\frac" in m for m in maths)   # sympy's LaTeX, shown as display math
    html = md.render(text)
    plain = re.sub(r'<(div|span) class="math[^"]*">.*?</\1>', "", html, flags=re.S)
    assert r"\frac" not in plain and r"\left" not in plain   # no raw LaTeX outside math
    assert "J*omega/t_B" in plain                              # B.eq2's note, no emphasis
    n_png = sum(f.endswith(".png") for c in doc["claims"] for f in c["figures"])
    assert html.count("<img") == n_png
    assert len(re.findall(r"<p><em>Figure \d+ ", html)) == n_png   # every figure captioned


# --- the record check and the exit status ----------------------------------------------
def test_check_fails_when_a_recorded_status_changes(tmp_path):
    rec = expected.read()
    good = tmp_path / "good.toml"
    bad = tmp_path / "bad.toml"
    rows = [{"id": k, **v} for k, v in rec.items()]
    expected.write(rows, good)
    rows_bad = [dict(r, status="fail") if r["id"] == "B.eq1" else r for r in rows]
    expected.write(rows_bad, bad)
    p = _cli("reproduce", "--only", "B.eq1", "--out", str(tmp_path / "r"), "--check",
             "--expected", str(good))
    assert p.returncode == 0, p.stderr
    p = _cli("reproduce", "--only", "B.eq1", "--out", str(tmp_path / "r"), "--check",
             "--expected", str(bad))
    assert p.returncode == 1
    assert "B.eq1: status pass, recorded fail" in p.stderr


def test_compare_catches_a_flip_either_way_and_a_basis_change():
    rec = {"X": {"status": "fail", "basis": "predicted"}, "Y": {"status": "pass",
                                                               "basis": "derived"}}
    rows = [{"id": "X", "status": "pass", "basis": "predicted"},
            {"id": "Y", "status": "pass", "basis": "fitted"}]
    d = expected.compare(rows, rec)
    assert d == ["X: status pass, recorded fail", "Y: basis fitted, recorded derived"]
    assert expected.compare(rows[:1], rec, full=True)[-1].startswith("Y: recorded")
    assert len(expected.compare(rows[:1], rec, full=False)) == 1


def test_bad_input_exits_2_with_one_line(tmp_path):
    p = _cli("reproduce", "--only", "Z.", "--out", str(tmp_path / "r"))
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "--only" in p.stderr
    f = tmp_path / "file"
    f.write_text("x")
    p = _cli("reproduce", "--out", str(f))
    assert p.returncode == 2 and "--out" in p.stderr
    p = _cli("reproduce", "--only", "B.eq1", "--record")
    assert p.returncode == 2 and "--record" in p.stderr


def test_reproduce_prints_a_short_summary(tmp_path):
    p = _cli("reproduce", "--only", "B.eq1", "--out", str(tmp_path / "r"))
    assert p.returncode == 0
    lines = p.stdout.splitlines()
    doc = json.loads((tmp_path / "r" / "report.json").read_text())
    n = len(doc["claims"])     # B.eq1, B.eq10-B.eq19 and B.eq12/13.derivation
    assert n >= 10 and lines == console_lines(doc, tmp_path / "r")
    s = doc["summary"]
    assert lines[0].startswith(f"brakelab reproduce: {n} claims: {s['pass']} pass")
    assert "report.md" in lines[-1] and len(lines) <= 30


# --- deciding a status --------------------------------------------------------------------
def test_decide_by_tolerance():
    t = Target("X", "q", 10.0, "s", "number", 0.005, "src")
    assert _decide(t, Result(10.04)) == ("pass", pytest.approx(0.004))
    assert _decide(t, Result(10.06))[0] == "fail"
    assert _decide(t, Result(float("nan")))[0] == "fail"
    r = Target("R", "q", [0.1, 0.15], "MPa", "range", None, "src")
    assert _decide(r, Result(0.12))[0] == "pass"
    assert _decide(r, Result(0.2))[0] == "fail"
    s = Target("S", "q", "symbolic", "", "symbolic", None, "src")
    assert _decide(s, Result("x"))[0] == "fail"       # a curve/symbolic claim must decide
    d = Target("D", "q", "drawing", "", "drawing", None, "src")
    assert _decide(d, Result("drawn", "pass"))[0] == "pass"   # a drawing decides itself
    assert _decide(d, Result("drawn"))[0] == "fail"


def test_a_dynamic_coefficient_is_scored_on_its_overshoot():
    t = Target("K", "K_d", 1.05, "", "number", 0.1, "src", "overshoot")
    # a brake with no overshoot at all fails, although K_d is within 10 % of 1.05
    status, rel = _decide(t, Result(1.0001))
    assert status == "fail" and rel == pytest.approx(-0.998)
    assert _decide(t, Result(1.054))[0] == "pass"      # overshoot 0.054 against 0.05: +8 %
    assert _decide(t, Result(1.056))[0] == "fail"      # +12 %


def test_result_rules():
    with pytest.raises(ValueError, match="two"):
        Result(1.0, "erratum", "why", "derived", quotes=["only one"])
    with pytest.raises(ValueError, match="diagnosis"):
        Result(1.0, "fail", "why", "derived", diagnosis="misprint")
    with pytest.raises(ValueError, match="criterion"):
        Result(1.0, None, "why", "derived", readings=[{"name": "a", "value": 1.0}])
    with pytest.raises(ValueError, match="basis"):
        Result(1.0, None, "why", "guessed")


def test_markdown_text_is_never_emphasis():
    assert md_text("J*omega/(T_B + T_R*s)") == r"J\*omega/\(T\_B \+ T\_R\*s\)"
    assert md_text("a | b") == r"a \| b"


def test_no_closed_form_claim_is_an_automatic_erratum():
    # an erratum needs the two printed statements: the closed-form errata carry them
    from brakelab.report.build import evaluate

    for r in evaluate(["B.eq8", "B.eq19", "B.table5.F_N.computational", "B.table1"]):
        if r["status"] == "erratum":
            assert len(r["quotes"]) == 2, r["id"]
        else:
            assert r["id"] == "B.table1" and r["diagnosis"] == "underdetermined"


def test_reproduced_values_are_not_the_papers_numbers():
    # the closed-form claims compute; they do not echo the targets file
    from brakelab.report.build import evaluate

    rows = evaluate(["B.text.t_Bu1", "B.table3.F_N.computational", "B.table5.t_B.computational"])
    for r in rows:
        assert r["reproduced"] != r["paper"]


def test_record_file_is_committed_and_readable():
    rec = expected.read()
    assert set(rec) <= set(target_ids())
    assert all(v["status"] in STATUSES for v in rec.values())
    assert Path(expected.record_path()).name == "expected_claims.toml"
