"""The chapters' closing section (brakelab.report.audit): the report's rows rendered as the
chapter shows them, the reading matrix included."""

from brakelab.report import audit, judge


def _row(tid, readings, paper=2.0, unit=""):
    return {"id": tid, "paper": paper, "unit": unit, "readings": readings}


def _reading(value, rel, primary, **choices):
    return {"name": "r", "value": value, "rel_error": rel, "primary": primary, "choices": choices}


def test_readings_lists_every_reading_of_every_claim_with_the_criterion():
    rows = [
        _row(
            "B.x",
            [
                _reading(3.0, 1.0, True, model="two-lever"),
                _reading(2.1, 0.1, False, model="with the paper's elements"),
            ],
        ),
        _row("B.y", [_reading(5.0, None, False, model="lumped")], unit="N*m"),
        _row("B.z", [{"name": "no choices", "value": 1.0, "rel_error": 0.0, "primary": True}]),
    ]
    md = audit.readings("any chapter", rows)
    assert judge.reading_criterion().split(":")[0] in md
    table = [line for line in md.splitlines() if line.startswith("| ")]
    assert table == [
        "| reading | brakelab | error |",  # nothing judged yes/no: no such column
        "| primary — **model: two-lever** | **3** | **+100.0 %** |",
        "| model: with the paper's elements | 2.1 | +10.0 % |",
        "| reading | brakelab | error |",
        "| model: lumped | 5 N·m |  |",
    ]  # B.z names no choice: not listed
    assert "**B.x**, paper 2:" in md and "**B.y**, paper 2 N·m:" in md and "B.z" not in md
    assert "3 readings of 2 claims" in md


def test_a_dynamic_coefficient_shows_its_overshoot():
    kd = [_row("B.k", [_reading(1.5, 0.5, True, model="two-lever")], paper=1.2)]
    kd[0]["score"] = "overshoot"
    md = audit.readings("c", kd)
    assert "**B.k**, paper 1.2 (0.2):" in md
    assert "| primary — **model: two-lever** | **1.5 (0.5)** | **+50.0 %** |" in md


def test_a_choice_no_claim_had_before_gets_its_column():
    """A reading added by another claim (any choice name) shows without a code change."""
    rows = [
        _row(
            "B.x",
            [
                _reading(1.5, 0.0, True, model="two-lever", spring_law="linear"),
                _reading(1.7, 0.4, False, model="two-lever", spring_law="progressive"),
            ],
        )
    ]
    table = [line for line in audit.readings("c", rows).splitlines() if line.startswith("| ")]
    assert len(table) == 3
    assert table[2] == "| model: two-lever; spring law: progressive | 1.7 | +40.0 % |"


def test_a_reading_shows_the_reports_columns_and_a_scan_by_gap_as_text():
    """The chapter's table has the report's matrix columns: within the claim's tolerance
    (or its own criterion, ``passes``) and whether the reading's set is plausible; a value
    that is K_d by gap or one per lever reads as text, not as a Python dict or list."""
    rows = [
        _row(
            "B.x",
            [
                dict(_reading(2.1, 0.05, True, model="two-lever"), plausible=True),
                dict(_reading(3.0, 0.5, False, model="mbs"), plausible=False),
            ],
        ),
        _row(
            "B.c",
            [
                dict(
                    _reading({"0.3 mm": 1.6245, "1 mm": 3.2}, None, True, model="two-lever"),
                    passes=False,
                ),
                dict(_reading([2.61, 1.14], None, False, model="mbs"), passes=True),
            ],
        ),
    ]
    rows[0]["tolerance"] = 0.1
    table = [line for line in audit.readings("c", rows).splitlines() if line.startswith("| ")]
    assert table[1] == (
        "| primary — **model: two-lever** | **2.1** | **+5.0 %** | **yes** | **yes** |"
    )
    assert table[2] == "| model: mbs | 3 | +50.0 % | no | no |"
    assert table[4] == (
        "| primary — **model: two-lever** | **0.3 mm: 1.625, 1 mm: 3.2** |  | **no** |"
    )
    assert table[5] == "| model: mbs | 2.61 / 1.14 |  | yes |"
    # a column of numbers is right-aligned; one with a scan in words is left-aligned (the
    # book keeps a right-aligned cell on one line, and a scan on one line overflows the page)
    seps = [line for line in audit.readings("c", rows).splitlines() if line.startswith("|---")]
    assert seps == ["|---|---:|---:|---|---|", "|---|---|---:|---|"]
    # a claim whose sets are not judged for plausibility has no such column
    assert table[0].endswith("| within tolerance | plausible set |")
    assert table[3] == "| reading | brakelab | error | within tolerance |"


def test_no_reading_says_so():
    md = audit.readings("c", [_row("B.x", [])])
    assert "No claim of this chapter has more than one reading." in md
    assert "|" not in md
