"""The verdict a referee would write: the headline, one verdict per part, paper B's
conclusions, by the rules of ``data/targets.toml`` ``[judge.verdict]`` and
``[[judge.conclusion]]``.

- :func:`headline`: the quantitative predictions that could have failed (basis
  ``predicted``, a quantitative kind), each evidence once (``same_evidence``); the
  qualitative ones beside them; drawings apart.
- :func:`verdicts`: ``[{"part", "verdict", "quantitative": {"pass", "total"},
  "qualitative": {"pass", "total"}, "erratum"}]``.
- :func:`conclusions`: ``[{"conclusion", "verdict", "direction", "magnitude"}]``, verdict
  one of :data:`CONCLUSION_VERDICTS`.
- :func:`lines`: the same as Markdown lines, for the report's first lines.

All take the report's rows (``report.json``'s ``claims``) and nothing else.
"""

from __future__ import annotations

import re
from fnmatch import fnmatchcase

from brakelab.report.judge import rules

VERDICTS = ("reproduced", "partially reproduced", "not reproduced")
CONCLUSION_VERDICTS = ("reproduced", "direction only", "by construction", "not reproduced")


def _quantitative_kinds():
    return tuple(rules()["verdict"]["quantitative_kinds"])


def _kinds() -> dict[str, str]:
    from brakelab.report.targets import targets

    return {tid: t.kind for tid, t in targets().items()}


def is_drawing(row) -> bool:
    return _kinds().get(row["id"]) == "drawing"


def groups(rows: list[dict]) -> list[list[dict]]:
    """The rows gathered by evidence: a row with ``same_evidence`` joins the group of the
    claim it names (in the rows' order; a named claim outside ``rows`` leaves it alone)."""
    by_id = {r["id"]: r for r in rows}
    head: dict[str, str] = {}

    def root(tid):
        seen = set()
        while by_id.get(tid, {}).get("same_evidence") in by_id and tid not in seen:
            seen.add(tid)
            tid = by_id[tid]["same_evidence"]
        return tid

    out: dict[str, list] = {}
    for r in rows:
        h = root(r["id"])
        head[r["id"]] = h
        out.setdefault(h, []).append(r)
    return list(out.values())


def _group_status(members) -> str:
    st = [m["status"] for m in members]
    if all(s == "pass" for s in st):
        return "pass"
    if "erratum" in st and all(s in ("pass", "erratum") for s in st):
        return "erratum"
    return "fail"


def _count(rows, bases) -> dict:
    """``{"quantitative": {pass, total}, "qualitative": {pass, total}, "erratum": n}`` of
    the rows of ``bases``, each evidence once, errata apart, drawings left out."""
    kinds = _kinds()
    quant = _quantitative_kinds()
    out = {
        "quantitative": {"pass": 0, "total": 0},
        "qualitative": {"pass": 0, "total": 0},
        "erratum": 0,
    }
    for g in groups([r for r in rows if not is_drawing(r)]):
        counted = [m for m in g if m["basis"] in bases]
        if not counted:
            continue
        st = _group_status(counted)
        if st == "erratum":
            out["erratum"] += 1
            continue
        q = any(kinds.get(m["id"]) in quant for m in counted)
        cell = out["quantitative" if q else "qualitative"]
        cell["total"] += 1
        cell["pass"] += st == "pass"
    return out


def headline(rows: list[dict]) -> dict:
    """``{"quantitative": {...}, "qualitative": {...}, "drawings": {...}, "text"}``: the
    predictions that could have failed, each evidence once; the drawings apart."""
    c = _count(rows, ("predicted",))
    dr = [r for r in rows if is_drawing(r)]
    d = {"pass": sum(r["status"] == "pass" for r in dr), "total": len(dr)}
    q, ql = c["quantitative"], c["qualitative"]
    text = (
        f"quantitative predictions: {q['pass']} of {q['total']} pass (each evidence "
        f"once; qualitative: {ql['pass']} of {ql['total']})"
    )
    return {"quantitative": q, "qualitative": ql, "drawings": d, "text": text}


def _verdict(cell_q, cell_l) -> str:
    cell = cell_q if cell_q["total"] else cell_l
    if cell["total"] and cell["pass"] == cell["total"]:
        return "reproduced"
    if cell["pass"] == 0:
        return "not reproduced"
    return "partially reproduced"


def part_of(tid: str) -> str | None:
    """The part a claim ID belongs to (its first matching pattern), None for none."""
    for p in rules()["verdict"]["part"]:
        if any(fnmatchcase(tid, pat) for pat in p["ids"]):
            return p["part"]
    return None


def verdicts(rows: list[dict]) -> list[dict]:
    """One entry per part of ``[[judge.verdict.part]]`` that has rows, by its rule."""
    out = []
    for p in rules()["verdict"]["part"]:
        mine = [r for r in rows if not is_drawing(r) and part_of(r["id"]) == p["part"]]
        if not mine:
            continue
        c = _count(mine, tuple(p["bases"]))
        out.append(
            {
                "part": p["part"],
                "verdict": _verdict(c["quantitative"], c["qualitative"]),
                "quantitative": c["quantitative"],
                "qualitative": c["qualitative"],
                "erratum": c["erratum"],
                "bases": list(p["bases"]),
            }
        )
    return out


def _conclusion(c, by_id) -> dict | None:
    ids = list(c.get("direction", [])) + list(c.get("compare", [])) + list(c["magnitude"])
    if any(i not in by_id for i in ids):
        return None
    mag = [by_id[i] for i in c["magnitude"]]
    if "compare" in c:
        a, b = (by_id[i] for i in c["compare"])
        ok = (
            isinstance(a["reproduced"], int | float)
            and isinstance(b["reproduced"], int | float)
            and a["reproduced"] > b["reproduced"]
        )
        made = all(x["basis"] in ("structural", "derived") for x in (a, b))
        direction = (
            f"{a['id']} {a['reproduced']:.4g} > {b['id']} {b['reproduced']:.4g}"
            if ok
            else f"{a['id']} not above {b['id']}"
        )
    else:
        d = [by_id[i] for i in c["direction"]]
        ok = all(x["status"] == "pass" for x in d)
        made = all(x["basis"] in ("structural", "derived") for x in d)
        direction = ", ".join(f"{x['id']} {x['status']} ({x['basis']})" for x in d)
    if not ok:
        v = "not reproduced"
    elif made:
        v = "by construction"
    elif all(x["status"] == "pass" for x in mag):
        v = "reproduced"
    else:
        v = "direction only"
    return {
        "conclusion": c["text"],
        "verdict": v,
        "direction": direction,
        "magnitude": {
            "pass": sum(x["status"] == "pass" for x in mag),
            "total": len(mag),
            "ids": list(c["magnitude"]),
        },
    }


def conclusions(rows: list[dict]) -> list[dict]:
    """Paper B's conclusions judged from their claims (those with every claim in rows)."""
    by_id = {r["id"]: r for r in rows}
    out = [_conclusion(c, by_id) for c in rules().get("conclusion", [])]
    return [c for c in out if c is not None]


def lines(summary: dict, esc=str) -> list[str]:
    """The verdicts and the conclusions as Markdown lines (the report's first section);
    ``esc`` makes a text cell plain Markdown text."""
    out = ["| part | verdict | quantitative | qualitative | errata |", "|---|---|---:|---:|---:|"]
    for v in summary["verdicts"]:
        q, ql = v["quantitative"], v["qualitative"]
        out.append(
            f"| {v['part']} | **{v['verdict']}** | {q['pass']} of {q['total']} | "
            f"{ql['pass']} of {ql['total']} | {v['erratum']} |"
        )
    out.append("")
    if summary.get("conclusions"):
        out += [
            "Paper B's conclusions:",
            "",
            "| conclusion | verdict | direction | magnitude |",
            "|---|---|---|---:|",
        ]
        for c in summary["conclusions"]:
            m = c["magnitude"]
            mag = f"{m['pass']} of {m['total']}" if m["total"] else "-"
            out.append(
                f"| {esc(c['conclusion'])} | **{c['verdict']}** | {esc(c['direction'])} | {mag} |"
            )
        out.append("")
    return out


def console(summary: dict) -> list[str]:
    """One line per part for the console summary."""
    return [
        f"  {v['part']}: {v['verdict']} (quantitative {v['quantitative']['pass']} of "
        f"{v['quantitative']['total']}, qualitative {v['qualitative']['pass']} of "
        f"{v['qualitative']['total']})"
        for v in summary["verdicts"]
    ]


def choice_name(key: str) -> str:
    """A choice's data name as words (``contact_stiffness`` -> ``contact stiffness``,
    ``t_B_start`` -> ``t_B start``: an underscore before a word, not a subscript)."""
    return re.sub(r"_(?=[a-z]{2})", " ", key)


def reading_label(choices: dict, esc=str, order=None) -> str:
    """A reading's choices as one cell, ``choice: value; ...`` (in ``order`` of the choice
    keys where given, else the reading's own)."""
    keys = [k for k in order if k in choices] if order is not None else list(choices)
    return "; ".join(f"{choice_name(k)}: {esc(choice_label(choices[k]))}" for k in keys)


def choice_label(v) -> str:
    """A choice's value as words: one value, or one per brake joined by ' + ' (Fig. 12's
    drum and disc models)."""
    return " + ".join(v) if isinstance(v, list | tuple) else str(v)


def matrix(rows: list[dict]) -> list[dict]:
    """The reading matrix: every reading of every claim whose readings name their choices,
    ``{"id", "paper", "choices", "value", "rel_error", "primary", "within_tolerance",
    "plausible"}``: ``within_tolerance`` whether the reading's error on the scored quantity
    is inside the claim's tolerance, for a claim that states its own criterion (a curve,
    a direction) whether that criterion holds under the reading (its ``passes``; None:
    neither), ``plausible`` whether its parameter set passes the plausibility criterion
    (None: not judged)."""
    out = []
    for r in rows:
        tol = r.get("tolerance")
        for rd in r.get("readings", []):
            if "choices" in rd:
                e = rd["rel_error"]
                within = (
                    rd["passes"]
                    if "passes" in rd
                    else None
                    if e is None or not isinstance(tol, int | float)
                    else abs(e) <= tol
                )
                out.append(
                    {
                        "id": r["id"],
                        "paper": r["paper"],
                        "choices": rd["choices"],
                        "value": rd["value"],
                        "rel_error": e,
                        "primary": rd["primary"],
                        "within_tolerance": within,
                        "plausible": rd.get("plausible"),
                    }
                )
    return out


def value_text(v) -> str:
    """A reading's value as text: a number to 4 significant digits, a mapping (K_d by gap)
    as ``key: value, ...``, a list (one value per lever or brake) as ``a / b``."""
    if isinstance(v, int | float) and not isinstance(v, bool):
        return f"{v:.4g}"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {value_text(x)}" for k, x in v.items())
    if isinstance(v, list | tuple):
        return " / ".join(value_text(x) for x in v)
    return str(v)


def value_align(values) -> str:
    """The Markdown alignment of a table's value column: right (``---:``) when every value
    is a number, else left (``---``): the book keeps a right-aligned cell on one line, and a
    K_d-by-gap scan in one line is wider than the page."""
    numbers = all(isinstance(v, int | float) and not isinstance(v, bool) for v in values)
    return "---:" if numbers else "---"


#: a reading's yes/no columns (None: not judged, an empty cell) and their headings
YES_NO = {True: "yes", False: "no", None: ""}
YES_NO_HEAD = {"within_tolerance": "within tolerance", "plausible": "plausible set"}


def matrix_lines(rows: list[dict], esc=str) -> list[str]:
    """The reading matrix as one narrow Markdown table: the claim, its reading (the
    choices it takes, ``choice: value``, in one cell: the claims name different choices),
    the value, the error, whether inside the tolerance, whether the reading's parameter
    set is plausible."""
    m = matrix(rows)
    if not m:
        return []
    yes = YES_NO
    out = [
        "| claim | reading | brakelab | error | " + " | ".join(YES_NO_HEAD.values()) + " |",
        f"|---|---|{value_align(x['value'] for x in m)}|---:|---|---|",
    ]
    for x in m:
        v = esc(value_text(x["value"]))
        e = "" if x["rel_error"] is None else f"{100 * x['rel_error']:+.1f} %"
        star = " (primary)" if x["primary"] else ""
        out.append(
            f"| {esc(x['id'])}{star} | {esc(reading_label(x['choices']))} | {v} | {e} | "
            f"{yes[x.get('within_tolerance')]} | {yes[x.get('plausible')]} |"
        )
    return out + [""]
