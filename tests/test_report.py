"""The reproduction report: every ID, always; statuses honest; scoring on the effect; the
record check; the exit status and the printed summary; the page people read."""

import json
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from brakelab.cli import main
from brakelab.data import data_path
from brakelab.report import expected
from brakelab.report.build import _decide, console_lines, md_text, summary
from brakelab.report.registry import BASES, DIAGNOSES, STATUSES, Result
from brakelab.targets import Target, targets

KEYS = {
    "id",
    "quantity",
    "unit",
    "paper",
    "reproduced",
    "rel_error",
    "tolerance",
    "status",
    "note",
    "source",
    "basis",
    "figures",
    "score",
    "scored",
    "diagnosis",
    "quotes",
    "readings",
    "criterion",
    "detail",
    "latex",
    "extra",
    "null",
    "same_evidence",
    "rule",
}


def target_ids():
    with open(data_path("targets.toml"), "rb") as f:
        return [t["id"] for t in tomllib.load(f)["target"]]


def _cli(*args, timeout=600):
    return subprocess.run(
        [sys.executable, "-m", "brakelab.cli", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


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
    # the summary is a function of the rows; the paper's tensions come with a whole report
    assert {k: v for k, v in s.items() if k != "tensions"} == summary(doc["claims"])
    drawings = [c for c in doc["claims"] if targets()[c["id"]].kind == "drawing"]
    assert s["drawings"]["total"] == len(drawings) > 0  # counted apart
    assert (
        sum(c["total"] for c in s["by_basis"].values())
        == s["total"]
        == len(doc["claims"]) - len(drawings)
    )
    for st in STATUSES:
        assert sum(c[st] for c in s["by_basis"].values()) == s[st]
    # the headline: quantitative predictions, each evidence once
    tg = targets()
    pred = [
        c
        for c in doc["claims"]
        if c["basis"] == "predicted" and tg[c["id"]].kind in ("number", "range", "table")
    ]
    groups = {c["same_evidence"] or c["id"] for c in pred}
    q = s["predictions"]["quantitative"]
    assert q["total"] == len(groups) and q["pass"] <= q["total"]
    assert s["headline"].startswith(f"quantitative predictions: {q['pass']} of {q['total']}")
    # the verdicts: one per part, by the rule, consistent with their counts
    parts = [v["part"] for v in s["verdicts"]]
    assert parts[:4] == [
        "paper A",
        "paper B closed form",
        "paper B drum multibody",
        "paper B disc multibody",
    ]
    for v in s["verdicts"]:
        cell = v["quantitative"] if v["quantitative"]["total"] else v["qualitative"]
        want = (
            "reproduced"
            if cell["total"] and cell["pass"] == cell["total"]
            else "not reproduced"
            if cell["pass"] == 0
            else "partially reproduced"
        )
        assert v["verdict"] == want, v
    assert {c["conclusion"] for c in s["conclusions"]} >= {
        "the disc brake is less dynamic than the drum brake",
        "a larger gap raises K_d, rapidly above 0.6 mm",
        "the hydraulic thruster lengthens t_B",
    }
    assert len(s["tensions"]) >= 3


@pytest.mark.slow
def test_every_passing_prediction_names_a_failing_null_model(reproduction):
    _, doc, _, _ = reproduction
    pred = [c for c in doc["claims"] if c["basis"] == "predicted" and c["status"] == "pass"]
    for c in pred:
        assert c["null"] is not None and c["null"]["passes"] is False, c["id"]
    # the report's own check broke no claim
    assert not [c["id"] for c in doc["claims"] if c["diagnosis"] == "contract"]


@pytest.mark.slow
def test_no_kd_claim_passes_outside_its_overshoot_tolerance(reproduction):
    _, doc, _, _ = reproduction
    tg = targets()
    kd = [c for c in doc["claims"] if tg[c["id"]].score == "overshoot"]
    assert len(kd) >= 9  # Figs. 8-12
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
    nums = [
        c
        for c in doc["claims"]
        if tg[c["id"]].kind == "number" and isinstance(c["reproduced"], int | float)
    ]
    pairs = []
    for i, a in enumerate(nums):
        for b in nums[i + 1 :]:
            same = abs(a["reproduced"] - b["reproduced"]) <= 1e-9 * max(abs(a["reproduced"]), 1)
            apart = abs(a["paper"] / b["paper"] - 1) > 1e-3  # different printed values
            if same and apart:
                pairs.append((a["id"], b["id"]))
                assert not (a["status"] == b["status"] == "pass"), (a["id"], b["id"])
    assert ("B.fig14.F_case1", "B.fig14.F_case3") in pairs  # one caliper at 17 or 0 deg


@pytest.mark.slow
def test_readings_side_by_side(reproduction):
    _, doc, _, _ = reproduction
    rows = {c["id"]: c for c in doc["claims"]}
    for tid in (
        "B.table3.t_B.model3d",
        "B.table4.t_B.model3d",
        "B.table5.t_B.model3d",
        "B.fig15.braking_time_increase",
        "B.fig14.F_case1",
        "B.fig14.F_case2",
        "B.fig14.F_case2star",
        "B.fig10.Kd_runout",
        "B.fig11.Kd_oval",
    ):
        c = rows[tid]
        assert len(c["readings"]) >= 2 and c["criterion"], tid
        prim = [r for r in c["readings"] if r["primary"]]
        assert len(prim) == 1 and prim[0]["value"] == c["reproduced"], tid
        assert prim[0]["rel_error"] == pytest.approx(c["rel_error"]), tid
    # t_B from the release is later than from the first contact
    for tid in ("B.table3.t_B.model3d", "B.table4.t_B.model3d", "B.table5.t_B.model3d"):
        r = {
            (x["choices"]["model"], x["choices"]["t_B_start"]): x["value"]
            for x in rows[tid]["readings"]
            if x["choices"]["contact_stiffness"] == _values("contact_stiffness")[0]
        }
        model = rows[tid]["readings"][0]["choices"]["model"]
        first, release = _values("t_B_start")
        assert r[model, release] > r[model, first], tid
    # the reading matrix: every paper-B K_d claim names its choices, the drum's both
    # readings of the contact stiffness and both models, the primary by the one criterion
    from brakelab.report import judge

    for tid, c in rows.items():
        if not tid.startswith("B.") or targets()[tid].score != "overshoot":
            continue
        assert all("choices" in x for x in c["readings"]), tid
        assert c["criterion"] == judge.reading_criterion(), tid
        models = {x["choices"]["model"] for x in c["readings"]}
        assert len(models) == 2, tid
    for tid in (
        "B.fig9.Kd_at_1.25mm",
        "B.fig10.Kd_runout",
        "B.fig11.Kd_oval",
        "B.fig12.Kd_case1",
        "B.fig12.Kd_case3",
    ):
        ks = {x["choices"]["contact_stiffness"] for x in rows[tid]["readings"]}
        assert len(ks) == 2, tid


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
    body = lines[lines.index("not pass:") + 1 : -1]
    assert all(len(x) <= 120 for x in body)
    rest = [x for x in body if x.lstrip().startswith("... and ")]
    shown = {x.split()[0] for x in body if x not in rest}
    not_pass = {c["id"] for c in doc["claims"] if c["status"] != "pass"}
    # every claim that does not pass is named, or counted in the one closing "... and N
    # more" line when the list would not fit (the verdicts take the first lines)
    assert shown <= not_pass and len(rest) <= 1
    more = int(rest[0].split()[2]) if rest else 0
    assert len(shown) + more == len(not_pass), (sorted(shown), more)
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
    assert lines[2].startswith("**Verdict:** paper A ")  # the verdicts lead
    assert doc["summary"]["headline"] in lines[4]
    assert lines[6].startswith("| part | verdict |")
    basis = next(i for i, x in enumerate(lines) if x.startswith("| basis |"))
    assert basis < lines.index("## How the claims are scored")  # the counts before the rules
    for line in lines:
        if line.startswith("|"):
            assert line.count(" | ") <= 6, line[:80]  # at most 7 columns
    md = MarkdownIt("commonmark").enable("table").use(dollarmath_plugin)
    tokens = md.parse(text)
    maths = [t.content for t in tokens if t.type == "math_block"]
    assert any(r"\frac" in m for m in maths)  # sympy's LaTeX, shown as display math
    html = md.render(text)
    plain = re.sub(r'<(div|span) class="math[^"]*">.*?</\1>', "", html, flags=re.S)
    assert r"\frac" not in plain and r"\left" not in plain  # no raw LaTeX outside math
    assert "J*omega/t_B" in plain  # B.eq2's note, no emphasis
    n_png = sum(f.endswith(".png") for c in doc["claims"] for f in c["figures"])
    assert html.count("<img") == n_png
    # every figure captioned, by the claim it belongs to (not a running number)
    ids = {c["id"] for c in doc["claims"]}
    caps = re.findall(r"<p><em>([AB]\.[^\s:()]+)(?: \([a-z]\))?: ", html)
    assert len(caps) == n_png and set(caps) <= ids
    assert not re.search(r"<p><em>Figure \d+", html)


@pytest.mark.slow
def test_report_md_reads_as_plain_text(reproduction):
    """report.md in an editor: no <wbr>, no Markdown escapes outside the formulas, units
    as units (kg·m², not kg*m**2), no sympy Matrix(...) dump."""
    _, doc, out, _ = reproduction
    text = (out / "report.md").read_text(encoding="utf-8")
    prose = re.sub(r"^\$\$\n.*?\n\$\$$", "", text, flags=re.S | re.M)  # display math out
    assert "<wbr>" not in text
    escapes = re.findall(r"\\[()\[\]*_#+!$~{}<>`\\]", prose)
    assert not escapes, escapes[:10]
    assert "kg*m**2" not in prose and "kg*m^2" not in prose and "Matrix([" not in prose
    assert "kg·m²" in prose  # the notes' J = ... kg*m**2, written as a unit


# --- the record check and the exit status ----------------------------------------------
def test_check_fails_when_a_recorded_status_changes(tmp_path, capsys):
    rec = expected.read()
    good = tmp_path / "good.toml"
    bad = tmp_path / "bad.toml"
    rows = [{"id": k, **v} for k, v in rec.items()]
    expected.write(rows, good)
    rows_bad = [dict(r, status="fail") if r["id"] == "B.eq1" else r for r in rows]
    expected.write(rows_bad, bad)
    # in this process (brakelab.cli.main, as the command runs it): a second interpreter
    # per call cost ~15 s of imports under load; the exit status and the message are the
    # command's own (test_bad_input_exits_2_with_one_line keeps a real process)
    args = ["reproduce", "--only", "B.eq1", "--out", str(tmp_path / "r"), "--check"]
    assert main([*args, "--expected", str(good)]) == 0, capsys.readouterr().err
    capsys.readouterr()
    assert main([*args, "--expected", str(bad)]) == 1
    assert "B.eq1: status pass, recorded fail" in capsys.readouterr().err


def test_compare_catches_a_flip_either_way_and_a_basis_change():
    rec = {
        "X": {"status": "fail", "basis": "predicted"},
        "Y": {"status": "pass", "basis": "derived"},
    }
    rows = [
        {"id": "X", "status": "pass", "basis": "predicted"},
        {"id": "Y", "status": "pass", "basis": "fitted"},
    ]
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


def test_reproduce_prints_a_short_summary(tmp_path, capsys):
    assert main(["reproduce", "--only", "B.eq1", "--out", str(tmp_path / "r")]) == 0
    lines = capsys.readouterr().out.splitlines()  # in this process, as above
    doc = json.loads((tmp_path / "r" / "report.json").read_text())
    n = len(doc["claims"])  # B.eq1, B.eq10-B.eq19 and B.eq12/13.derivation
    assert n >= 10 and lines == console_lines(doc, tmp_path / "r")
    s = doc["summary"]
    # the headline and the verdicts lead, then the counts
    assert lines[0] == f"brakelab reproduce: {s['headline']}"
    assert lines[1].startswith(f"  {s['verdicts'][0]['part']}: {s['verdicts'][0]['verdict']}")
    assert any(x.startswith(f"{n} claims: {s['pass']} pass") for x in lines[:8])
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
    assert _decide(s, Result("x"))[0] == "fail"  # a curve/symbolic claim must decide
    d = Target("D", "q", "drawing", "", "drawing", None, "src")
    assert _decide(d, Result("drawn", "pass"))[0] == "pass"  # a drawing decides itself
    assert _decide(d, Result("drawn"))[0] == "fail"


def test_a_dynamic_coefficient_is_scored_on_its_overshoot():
    t = Target("K", "K_d", 1.05, "", "number", 0.1, "src", "overshoot")
    # a brake with no overshoot at all fails, although K_d is within 10 % of 1.05
    status, rel = _decide(t, Result(1.0001))
    assert status == "fail" and rel == pytest.approx(-0.998)
    assert _decide(t, Result(1.054))[0] == "pass"  # overshoot 0.054 against 0.05: +8 %
    assert _decide(t, Result(1.056))[0] == "fail"  # +12 %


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
    from markdown_it import MarkdownIt

    assert md_text("J*omega/(T_B + T_R*s)") == "`J*omega/(T_B + T_R*s)`"  # one code span
    assert md_text("a | b") == r"a \| b" and md_text("a | b", cell=False) == "a | b"
    html = MarkdownIt("commonmark").render(md_text("i*q and 2*C_T, then m*s*x", cell=False))
    assert "<em>" not in html and "i*q" in html and "2*C_T" in html
    assert (
        md_text("J = 1.245 kg*m**2, T = 5 N*m, a = 2 m/s**2")
        == "J = 1.245 kg·m², T = 5 N·m, a = 2 m/s²"
    )


def test_a_notes_matrix_reads_as_rows_and_is_typeset_in_the_book():
    from brakelab.report.text import flavour, table_note

    note = "its Hessian is M = Matrix([[m1,  0], [ 0, m2]]); v'Mv/2 gives T"
    assert md_text(note) == "its Hessian is M = `[[m1, 0], [0, m2]]`; v'Mv/2 gives T"
    with flavour("book"):
        assert r"$\left[\begin{matrix}m_{1} & 0\\0 & m_{2}\end{matrix}\right]$" in md_text(note)
    assert table_note(note, 120) == "its Hessian is M = [matrix below]; v'Mv/2 gives T"
    cut = table_note("word " * 40, 30)
    assert cut.endswith("word…") and len(cut) <= 30  # cut at a word, never inside one


def test_no_closed_form_claim_is_an_automatic_erratum():
    # an erratum needs the two printed statements: the closed-form errata carry them
    from brakelab.report.build import evaluate

    for r in evaluate(["B.eq8", "B.eq19", "B.table5.F_N.computational", "B.table1"]):
        if r["status"] == "erratum":
            assert len(r["quotes"]) == 2, r["id"]
        else:
            # Table 1's pad pressure is Table 4's 3-D torque over mu D_d and the area
            assert r["id"] == "B.table1" and r["status"] == "pass"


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


# --- the judge: one criterion for the readings, a null model, stated overrides -----------
def _values(choice):
    from brakelab.report import judge

    return judge.choice_values()[choice]


def _choices(model, k=None, t0=None):
    """A reading's choices, the values indexed from data/targets.toml
    [judge.readings.values] (default: the printed k, t_B from the first contact)."""
    return {
        "model": model,
        "contact_stiffness": _values("contact_stiffness")[0] if k is None else k,
        "t_B_start": _values("t_B_start")[0] if t0 is None else t0,
    }


def test_the_primary_reading_is_the_criterions_not_the_claims():
    from brakelab.report import judge

    two_lever, mbs = _values("model")[:2]
    rd = [
        dict(name="mbs", value=1.3, choices=_choices(mbs)),
        dict(name="two-lever", value=1.2, choices=_choices(two_lever)),
        dict(
            name="two-lever, SI k",
            value=1.9,
            choices=_choices(two_lever, _values("contact_stiffness")[1]),
        ),
    ]
    r = Result(None, None, "why", "predicted", readings=rd)
    assert r.reproduced == 1.2 and [x["primary"] for x in r.readings] == [False, True, False]
    assert r.criterion == judge.reading_criterion()
    with pytest.raises(ValueError, match="criterion's to say"):
        Result(None, None, "why", "predicted", readings=[dict(rd[0], primary=True), *rd[1:]])
    with pytest.raises(ValueError, match="primary reading's value"):
        Result(1.3, None, "why", "predicted", readings=rd)
    with pytest.raises(ValueError, match="not their own"):
        Result(None, None, "why", "predicted", readings=rd, criterion="the closest")
    with pytest.raises(ValueError, match="unknown"):
        Result(
            None,
            None,
            "why",
            "predicted",
            readings=[dict(rd[1], choices=_choices(two_lever, "1 N/m"))],
        )
    with pytest.raises(ValueError, match="exactly one"):  # no reading takes every primary
        Result(None, None, "why", "predicted", readings=[rd[0], rd[2]])
    # a claim about two brakes names one model per brake: primary only when both are
    lumped, rebuilt = _values("model")[2:]
    pair = [
        dict(
            name=f"{a} + {b}",
            value=i,
            choices={"model": [a, b], "contact_stiffness": _values("contact_stiffness")[0]},
        )
        for i, (a, b) in enumerate([(mbs, lumped), (two_lever, rebuilt), (two_lever, lumped)])
    ]
    r = Result(None, None, "why", "predicted", readings=pair)
    assert r.reproduced == 2 and [x["primary"] for x in r.readings] == [False, False, True]
    with pytest.raises(ValueError, match="unknown"):
        Result(
            None,
            None,
            "why",
            "predicted",
            readings=[dict(pair[2], choices={"model": [two_lever, "drum"]})],
        )
    from brakelab.report.verdict import reading_label

    assert reading_label(pair[2]["choices"]).startswith(f"model: {two_lever} + {lumped}; ")


def _kd_target(**kw):
    return Target("K", "K_d", 1.5, "", "number", 0.1, "src", "overshoot", **kw)


def test_a_passing_prediction_names_a_null_model_that_fails():
    from brakelab.report.build import _row

    t = _kd_target()
    bare = _row(t, Result(1.51, None, "why", "predicted"))
    assert bare["status"] == "fail" and bare["diagnosis"] == "contract"
    assert "null model" in bare["note"]
    # a closing without impact: no overshoot, fails by the same tolerance
    ok = _row(t, Result(1.51, None, "why", "predicted", null={"name": "no impact", "value": 1.0}))
    assert ok["status"] == "pass" and ok["null"]["passes"] is False
    # a null model that passes too: the claim could not have failed
    both = _row(
        t,
        Result(
            1.51, None, "why", "predicted", null={"name": "Eq. (3)", "value": 1.49, "passes": False}
        ),
    )
    assert both["null"]["passes"] is True  # judged by the report, not the claim
    assert both["status"] == "fail" and "passes too" in both["note"]
    # not a prediction, or a failed one: no null model asked for
    assert _row(t, Result(1.51, None, "why", "derived"))["status"] == "pass"
    assert _row(t, Result(1.9, None, "why", "predicted"))["diagnosis"] is None


def test_a_status_against_the_tolerance_needs_a_stated_rule():
    from brakelab.report import judge
    from brakelab.report.build import _row

    r = Result(1.51, "fail", "below the bound", "derived", diagnosis="bounded")
    row = _row(_kd_target(), r)
    assert row["diagnosis"] == "contract" and "[judge.overrides]" in row["note"]
    row = _row(_kd_target(override="below_bound"), r)
    assert row["status"] == "fail" and row["diagnosis"] == "bounded"
    assert row["rule"] == judge.rules()["overrides"]["below_bound"]
    # a status that agrees with the tolerance needs no rule
    assert (
        _row(_kd_target(), Result(1.9, "fail", "w", "derived", diagnosis="bounded"))["diagnosis"]
        == "bounded"
    )


def _r(tid, status, basis="predicted", same=None, value=None):
    return {"id": tid, "status": status, "basis": basis, "same_evidence": same, "reproduced": value}


def test_same_evidence_is_counted_once_and_drawings_apart():
    from brakelab.report import verdict

    rows = [
        _r("B.table4.t_B.model3d", "pass"),
        _r("B.fig7", "pass", same="B.table4.t_B.model3d"),
        _r("B.fig9", "pass"),
        _r("B.fig9.monotonic", "fail", same="B.fig9"),
        _r("B.fig9.Kd_at_1.25mm", "fail"),
        _r("B.fig3", "pass", "input"),
    ]
    h = verdict.headline(rows)
    # Table 4's t_B with Fig. 7 is one quantitative evidence; Fig. 9 and its monotonic
    # claim one qualitative one that fails with its weaker member
    assert h["quantitative"] == {"pass": 1, "total": 2}
    assert h["qualitative"] == {"pass": 0, "total": 1}
    assert h["drawings"] == {"pass": 1, "total": 1}
    s = summary(rows)
    assert s["total"] == 5 and s["drawings"]["total"] == 1


def test_verdict_rule_per_part():
    from brakelab.report import verdict

    drum = [
        _r("B.fig8.Kd_other_lever", "fail", "fitted"),
        _r("B.fig9.Kd_at_1.25mm", "fail"),
        _r("B.fig10.Kd_runout", "fail"),
    ]
    disc = [_r("B.table5.t_B.model3d", "pass"), _r("B.fig14.F_case1", "fail")]
    cf = [_r("B.text.t_Bu1", "pass", "derived"), _r("B.eq8", "erratum", "derived")]
    v = {x["part"]: x for x in verdict.verdicts(drum + disc + cf)}
    assert v["paper B drum multibody"]["verdict"] == "not reproduced"
    assert v["paper B drum multibody"]["quantitative"] == {"pass": 0, "total": 2}  # no fitted
    assert v["paper B disc multibody"]["verdict"] == "partially reproduced"
    assert v["paper B closed form"]["verdict"] == "reproduced"
    assert v["paper B closed form"]["erratum"] == 1
    for tid in targets():
        if targets()[tid].kind != "drawing":
            assert verdict.part_of(tid) is not None, tid  # every claim has its part


def test_conclusions_table():
    from brakelab.report import verdict

    rows = [
        _r("B.fig10", "pass"),
        _r("B.fig10.Kd_runout", "fail", value=1.4),
        _r("B.fig11", "pass"),
        _r("B.fig11.Kd_oval", "fail", value=1.5),
        _r("B.fig14", "pass", "structural"),
        _r("B.fig14.F_case2", "fail", "structural"),
        _r("B.fig14.F_case2star", "fail", "structural"),
        _r("B.fig15.lower_dynamics", "fail"),
    ]
    c = {x["conclusion"]: x["verdict"] for x in verdict.conclusions(rows)}
    assert c["radial run-out raises K_d"] == "direction only"
    assert c["ovality raises K_d more than run-out"] == "direction only"
    assert (
        c["two calipers at 17 deg are the best arrangement (they unload the shaft)"]
        == "by construction"
    )
    assert c["the hydraulic thruster lowers the dynamics"] == "not reproduced"
    # its claims are not in the rows
    assert "a larger gap raises K_d, rapidly above 0.6 mm" not in c


def test_every_prose_template_is_named_by_the_code():
    """No dead text: each ``## KEY`` of each data/prose file is written, as a string, in the
    package's source (a template no claim fills would be edited and never read; a key the
    code asks for and the file lacks is refused at run time by ``prose.fill``)."""
    from brakelab.report import prose

    root = Path(__file__).resolve().parents[1]
    src = "\n".join(p.read_text(encoding="utf-8") for p in (root / "brakelab").rglob("*.py"))
    files = sorted((root / "data" / "prose").glob("*.md"))
    assert files
    for f in files:
        keys = prose.templates(f.stem)
        assert keys, f
        dead = [k for k in keys if f'"{k}"' not in src]
        assert not dead, (f.name, dead)


def test_prose_templates_name_their_fields(tmp_path, monkeypatch):
    from brakelab.report import prose

    (tmp_path / "prose").mkdir()
    (tmp_path / "prose" / "x.md").write_text(
        "## a.note\nK_d {kd:.3f} against\nthe paper's {paper}.\n\nSecond paragraph.\n## b\nnone\n",
        encoding="utf-8",
    )
    monkeypatch.setattr(prose, "data_path", lambda name: tmp_path / name)
    prose.templates.cache_clear()
    try:
        assert (
            prose.fill("x", "a.note", kd=1.23456, paper=1.67)
            == "K_d 1.235 against the paper's 1.67.\n\nSecond paragraph."
        )
        assert prose.fill("x", "b") == "none"
        with pytest.raises(ValueError, match="missing"):
            prose.fill("x", "a.note", kd=1.0)
        with pytest.raises(ValueError, match="unused"):
            prose.fill("x", "a.note", kd=1.0, paper=1.0, extra=2)
        with pytest.raises(KeyError, match="no template"):
            prose.fill("x", "c")
    finally:
        prose.templates.cache_clear()


def test_every_tension_quotes_two_statements_and_checks_them():
    from brakelab.report import tensions

    items = tensions.tensions()
    assert {t["id"] for t in items} >= {
        "fig14_case3_vs_fig12_case2",
        "table3_vs_table4_first_contact",
        "eq14_vs_eq18_step_arguments",
    }
    for t in items:
        assert len(t["quotes"]) == 2 and t["quotes"][0] != t["quotes"][1], t["id"]
        assert t["kind"] in ("erratum", "tension") and t["check"], t["id"]
        assert set(t["claims"]) <= set(targets()), t["id"]
    c = {t["id"]: t["check"] for t in items}
    # 3634 N over 2 x 1820.96 N: no overshoot, against Fig. 12 case 2's 1.05
    assert "K_d of 0.9978" in c["fig14_case3_vs_fig12_case2"]


def test_the_reading_matrix_lists_every_reading_with_its_choices():
    from brakelab.report import verdict

    two_lever = _values("model")[0]
    rows = [
        {
            "id": "K",
            "paper": 2.0,
            "readings": [
                {
                    "name": "a",
                    "value": 1.2,
                    "rel_error": -0.8,
                    "primary": True,
                    "choices": _choices(two_lever),
                },
                {
                    "name": "b",
                    "value": 1.9,
                    "rel_error": -0.1,
                    "primary": False,
                    "choices": _choices(two_lever, _values("contact_stiffness")[1]),
                },
            ],
        },
        {"id": "L", "paper": 1.0, "readings": [{"name": "x", "value": 1.0}]},
    ]
    m = verdict.matrix(rows)
    assert [(x["id"], x["value"], x["primary"]) for x in m] == [("K", 1.2, True), ("K", 1.9, False)]
    # no tolerance, no plausibility given: neither is judged
    assert [(x["within_tolerance"], x["plausible"]) for x in m] == [(None, None)] * 2
    lines = verdict.matrix_lines(rows)
    assert lines[0] == (
        "| claim | reading | brakelab | error | within tolerance | plausible set |"
    )  # narrow: the choices in one cell
    assert "| K (primary) | model: two-lever; contact stiffness: " in lines[2]
    assert "t_B start: " in lines[2] and "-10.0 %" in lines[3]
    # with the claim's tolerance and each reading's plausibility: a reading is shown
    # whether it passes or not, and whether its parameter set is plausible
    rows[0]["tolerance"] = 0.1
    rows[0]["readings"][0]["plausible"] = True
    rows[0]["readings"][1]["plausible"] = False
    m = verdict.matrix(rows)
    assert [(x["within_tolerance"], x["plausible"]) for x in m] == [(False, True), (True, False)]
    lines = verdict.matrix_lines(rows)
    assert lines[2].endswith("| -80.0 % | no | yes |")
    assert lines[3].endswith("| -10.0 % | yes | no |")
    # a claim that states its own criterion (a direction, a curve): each reading says
    # whether the criterion holds under it, shown in the same column, whatever the error
    rows[0]["readings"][0]["passes"] = True
    rows[0]["readings"][1]["passes"] = False
    m = verdict.matrix(rows)
    assert [x["within_tolerance"] for x in m] == [True, False]
    lines = verdict.matrix_lines(rows)
    assert lines[2].endswith("| -80.0 % | yes | yes |")


def test_a_readings_own_criterion_reaches_the_report_row():
    from brakelab.report.build import _readings

    t = Target("D", "a direction", "qualitative", "", "qualitative", None, "src")
    rd = [
        dict(name="a", value="rises", choices=_choices(_values("model")[0]), passes=True),
        dict(name="b", value="falls", choices=_choices(_values("model")[1]), passes=0),
    ]
    r = Result(None, "pass", "criterion: rises", "predicted", readings=rd)
    out = _readings(t, r)
    assert [x["passes"] for x in out] == [True, False] and out[1]["passes"] is False
    assert [x["primary"] for x in out] == [True, False] and r.reproduced == "rises"
