"""A chapter's closing section, "How far the paper holds up", in the report's own words.

The chapters do not write their verdicts: :func:`holds_up` runs the chapter's claims
through the report (:func:`brakelab.report.build.run_claims`, cached like the report's)
and renders their rows as Markdown — status, basis, the numbers and what they are scored
on (a dynamic coefficient on its overshoot K_d − 1), the diagnosis of a fail, the paper's
two statements of an erratum, and the claim's note, word for word as in ``report.md``.
One source for both: change a claim's text and the chapter says the same at its next run.

:func:`readings` renders the same rows' reading matrix (issue 19,
:func:`brakelab.report.verdict.matrix`): every reading a claim computes where the text
leaves a choice open, with the one criterion of ``data/targets.toml`` ``[judge.readings]``
that picks the primary one. It reads whatever readings the claims compute (no reading is
named here), so a claim that adds one shows it at the chapter's next run.

:data:`CHAPTER_CLAIMS` says which claims a chapter closes with (by ID).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from brakelab.report import judge
from brakelab.report.build import md_text, run_claims
from brakelab.report.targets import targets
from brakelab.report.verdict import (
    YES_NO,
    YES_NO_HEAD,
    choice_name,
    matrix,
    reading_label,
    value_align,
    value_text,
)

#: the closed-form chapter: Eqs. (1)-(13), (18) and (19), the text's braking times and
#: inertias, Tables 1-2 and the computational and experimental columns of Tables 3-5,
#: Fig. 2; the drum chapter: its equations, tables 3-4 (3-D model), Figs. 1, 7-12 (the
#: drum's cases) and 15; the disc chapter: Table 5 (3-D model), Fig. 12 cases 2 and 4,
#: Figs. 13, 14 and the run-out text
CHAPTER_CLAIMS = {
    "B_closed_form": lambda tid: (
        tid.startswith("B.eq")
        and tid != "B.eq17"
        or tid in ("B.fig2", "B.table1", "B.table2")
        or tid.startswith(("B.text.t_Bu", "B.text.J2"))
        or tid.startswith(("B.table3.", "B.table4.", "B.table5."))
        and "model3d" not in tid
    ),
    "B_multibody_drum": lambda tid: (
        tid in ("B.eq17", "B.eq18", "B.fig1", "B.fig7", "B.fig10", "B.fig11", "B.fig15")
        or tid.startswith(("B.table3.", "B.table4."))
        and "model3d" in tid
        or tid.startswith(("B.fig8", "B.fig9", "B.fig10.", "B.fig11.", "B.fig15."))
        or tid in ("B.fig12", "B.fig12.Kd_case1", "B.fig12.Kd_case3")
    ),
    "B_multibody_disc": lambda tid: (
        tid.startswith("B.table5.")
        and "model3d" in tid
        or tid in ("B.fig12.Kd_case2", "B.fig12.Kd_case4", "B.text.disc_runout_insensitive")
        or tid.startswith(("B.fig13", "B.fig14"))
    ),
}

#: the sections, in the order a reader meets them: status -> heading
SECTIONS = (
    ("pass", "What holds up"),
    ("erratum", "Where the paper contradicts itself (errata)"),
    ("fail", "What the model does not reach, and why"),
)

_SCORED = {
    "overshoot": "its overshoot K_d − 1",
    "value": "its value",
    "increase": "the increase",
    "residual": "the residual",
}


def chapter_ids(chapter: str) -> list[str]:
    """The IDs of ``chapter``'s claims (:data:`CHAPTER_CLAIMS`), in the report's order."""
    pick = CHAPTER_CLAIMS[chapter]
    return [tid for tid in targets() if pick(tid)]


def rows_for(chapter: str) -> list[dict]:
    """The report's rows of ``chapter``'s claims (computed, or read from the claim cache);
    on a cold cache the heavy results they read are computed in worker processes as
    ``reproduce``'s are (:func:`brakelab.report.prewarm.default_jobs`; the same rows)."""
    from brakelab.report.prewarm import default_jobs

    with tempfile.TemporaryDirectory() as d:
        return run_claims(Path(d), ids=set(chapter_ids(chapter)), jobs=default_jobs())


def _num(x, digits: int = 4) -> str:
    return f"{x:.{digits}g}" if isinstance(x, int | float) else md_text(x)


def _numbers(r: dict) -> str:
    """The line with the paper's and brakelab's numbers and what they are scored on."""
    if r["scored"] is None:
        return ""
    unit = f" {md_text(r['unit'])}" if r["unit"] else ""
    line = f"Paper {_num(r['paper'])}{unit}, brakelab {_num(r['reproduced'])}{unit}"
    if r["score"] != "value":
        sc = r["scored"]
        line += (
            f"; scored on {_SCORED[r['score']]}: {_num(sc['paper'], 3)} against "
            f"{_num(sc['brakelab'], 3)}"
        )
    if r["rel_error"] is not None:
        line += f", {100 * r['rel_error']:+.1f} %"
        if r["tolerance"]:
            line += f" (tolerance {100 * r['tolerance']:g} %)"
    return line + "."


def _entry(r: dict) -> list[str]:
    diag = f", diagnosis *{r['diagnosis']}*" if r.get("diagnosis") else ""
    head = (
        f"- **{md_text(r['id'])}** — {md_text(r['quantity'])} ({r['basis'] or 'no basis'}{diag})."
    )
    nums = _numbers(r)
    out = [head + (f" {nums}" if nums else "") + f" {md_text(r['note'])}"]
    for q in r["quotes"]:
        out.append(f"  > {md_text(q)}")
    return out


def holds_up(chapter: str, rows: list[dict] | None = None) -> str:
    """The closing section's body (Markdown) for ``chapter``: its claims by status."""
    rows = rows_for(chapter) if rows is None else rows
    lines = [
        f"{len(rows)} claims of paper B are this chapter's; what the report says of "
        "each (the same text as the reproduction report's, drawn from it at this run). "
        "A dynamic coefficient is scored on its overshoot K_d − 1: a model without "
        "the impact (K_d = 1) cannot pass by being close to 1.",
        "",
    ]
    for status, title in SECTIONS:
        group = [r for r in rows if r["status"] == status]
        if not group:
            continue
        lines += [f"**{title}** ({len(group)})", ""]
        for r in group:
            lines += _entry(r)
        lines.append("")
    rest = [r for r in rows if r["status"] not in dict(SECTIONS)]
    if rest:
        lines += ["**Not decided**", ""] + [x for r in rest for x in _entry(r)] + [""]
    return "\n".join(lines)


def show(chapter: str, rows: list[dict] | None = None):
    """:func:`holds_up` as a notebook's Markdown output."""
    from IPython.display import Markdown

    return Markdown(holds_up(chapter, rows))


def _kd(x, unit: str, score) -> str:
    """A value with its unit; a dynamic coefficient with its overshoot K_d − 1 in brackets."""
    out = f"{_num(x)}{unit}" if isinstance(x, int | float) else md_text(value_text(x))
    if score == "overshoot" and isinstance(x, int | float):
        out += f" ({_num(x - 1, 3)})"
    return out


def readings(chapter: str, rows: list[dict] | None = None) -> str:
    """The reading matrix of ``chapter``'s claims (Markdown): what a reading is, the
    criterion that picks the primary one, and per claim (with the paper's value) one table
    row per reading: its choices, brakelab's value, the error on the scored quantity,
    whether it is within the tolerance (or the claim's own criterion holds under it) and
    whether its parameter set is plausible, the columns of the report's matrix; the primary
    one in bold."""
    rows = rows_for(chapter) if rows is None else rows
    m = matrix(rows)
    choices = ", ".join(f"*{choice_name(k)}*" for k in judge.choice_values())
    lines = [
        "Where paper B's text leaves a choice open (" + choices + "), brakelab does not "
        "pick the answer that agrees with the paper. Each combination of the open choices "
        "is a **reading**, and the claim is computed under every one of them. One is the "
        "**primary reading**, the one the claim's status above is judged on. It is not the "
        "one closest to the paper: the report's rule, written in the data before any "
        "comparison and the same for every claim, makes primary "
        + md_text(judge.reading_criterion())
        + ".",
        "",
    ]
    if not m:
        return "\n".join(lines + ["No claim of this chapter has more than one reading.", ""])
    unit = {r["id"]: r["unit"] for r in rows}
    score = {r["id"]: r.get("score") for r in rows}
    keys = list(dict.fromkeys(k for x in m for k in x["choices"]))
    ids = list(dict.fromkeys(x["id"] for x in m))
    lines += [
        f"{len(m)} readings of {len(ids)} claims, claim by claim, the primary one in "
        "bold (the error is on the quantity the claim is scored on: for a dynamic "
        "coefficient its overshoot K_d − 1, given in brackets after K_d).",
        "",
    ]
    for tid in ids:
        mine = [x for x in m if x["id"] == tid]
        u = f" {md_text(unit[tid])}" if unit.get(tid) else ""
        # the yes/no columns a claim's readings judge (the disc's sets are not judged
        # for plausibility: no empty column)
        judged = [k for k in YES_NO_HEAD if any(x[k] is not None for x in mine)]
        lines += [
            f"**{md_text(tid)}**, paper {_kd(mine[0]['paper'], u, score.get(tid))}:",
            "",
            "| "
            + " | ".join(["reading", "brakelab", "error"] + [YES_NO_HEAD[k] for k in judged])
            + " |",
            f"|---|{value_align(x['value'] for x in mine)}|---:|" + "---|" * len(judged),
        ]
        for x in mine:
            err = "" if x["rel_error"] is None else f"{100 * x['rel_error']:+.1f} %"
            reading = reading_label(x["choices"], md_text, keys)
            cells = [reading, _kd(x["value"], u, score.get(tid)), err]
            cells += [YES_NO[x[k]] for k in judged]
            if x["primary"]:
                cells = [f"**{c}**" if c else c for c in cells]
                cells[0] = "primary — " + cells[0]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines + [""])


def show_readings(chapter: str, rows: list[dict] | None = None):
    """:func:`readings` as a notebook's Markdown output."""
    from IPython.display import Markdown

    return Markdown(readings(chapter, rows))
