"""Each chapter has exercises worth doing: at least three, each asked in the chapter, and
no answer printed anywhere in the chapter (its text, its code, its stored outputs)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from brakelab import exercises as E
from brakelab.cli import main

ROOT = Path(__file__).resolve().parent.parent
CHAPTERS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))


def chapter_text(stem: str) -> str:
    """Everything a student reads in a chapter: markdown, code, text outputs (not images)."""
    nb = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))
    parts = []
    for c in nb["cells"]:
        parts.append("".join(c["source"]))
        for o in c.get("outputs", []):
            parts.append("".join(o.get("text", "")))
            for mime, v in o.get("data", {}).items():
                if mime.startswith("text/"):
                    parts.append("".join(v) if isinstance(v, list) else v)
    return "\n".join(parts)


def typed(x: float, unit: str) -> set[str]:
    """How a student would write ``x`` (in the exercise's unit): 3 and 4 significant
    digits, whole numbers for hundreds and more, and milliseconds for a short time.

    >>> sorted(typed(0.01874, "s"))
    ['0.0187', '0.01874', '18.7', '18.74']
    >>> sorted(typed(4445.01, "N"))
    ['4445', '4445.0']
    """
    out = set()
    vals = [x] + ([1e3 * x] if unit == "s" and x < 1 else [])
    for v in vals:
        if abs(v) >= 100:
            out |= {f"{v:.0f}", f"{v:.1f}"}
        else:
            out |= {f"{v:.3g}", f"{v:.4g}"}
    return out


@pytest.fixture(scope="module")
def key():
    return {r["id"]: r for r in E.answer_key()}


@pytest.mark.parametrize("stem", CHAPTERS)
def test_each_chapter_has_three_exercises_asked_in_it(stem):
    exs = E.for_chapter(stem)
    assert len(exs) >= 3, f"{stem}: {len(exs)} exercises"
    text = chapter_text(stem)
    for ex in exs:
        assert f'check("{ex.id}"' in text, f"{stem}: {ex.id} has no check cell"


@pytest.mark.slow
@pytest.mark.parametrize("stem", CHAPTERS)
def test_no_answer_is_printed_in_its_chapter(stem, key):
    text = chapter_text(stem)
    for ex in E.for_chapter(stem):
        r = key[ex.id]
        for token in typed(float(r["answer"]), r["unit"]):
            hit = re.search(rf"(?<![\d.]){re.escape(token)}(?![\d])", text)
            assert hit is None, (
                f"{stem}: the answer of {ex.id} ({token} {r['unit']}) is "
                f"printed: ...{text[max(0, hit.start() - 80) : hit.end() + 40]}..."
            )


def test_the_checker_says_right_to_the_key(key):
    """The key is what check() accepts (one cheap exercise per kind of unit)."""
    for tid in ("B.closed.lowering-1s", "B.closed.friction-radius"):
        assert E.check(tid, key[tid]["answer"])
        assert not E.check(tid, 1.2 * key[tid]["answer"])


def test_answers_cli_prints_the_key_and_refuses_an_unknown_chapter(capsys):
    assert main(["answers", "--chapter", "B_closed_form"]) == 0
    out = capsys.readouterr().out
    want = E.answer_key("B_closed_form")
    assert len(want) >= 3
    for r in want:
        assert f"{r['id']} (B_closed_form): {r['answer']:.4g}" in out
    assert main(["answers", "--chapter", "nope"]) == 2
    err = capsys.readouterr().err
    assert "--chapter" in err and "nope" in err and "B_closed_form" in err
