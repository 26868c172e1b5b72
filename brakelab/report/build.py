"""Run every claim function and write the reproduction report.

``report.json`` holds ``{"claims": [...], "summary": {...}}`` with one object per ID
of the targets file, always, in its order: ``id, quantity, unit, paper,
reproduced, rel_error, tolerance, status, note, source, basis, figures, score, scored,
diagnosis, quotes, readings, criterion, detail, latex, extra`` (see
:class:`~brakelab.report.registry.Result`). ``rel_error`` is that of the scored quantity
(``score``: the overshoot K_d - 1 of a dynamic coefficient, else the value); ``scored``
gives both scored quantities; ``null`` the null model judged (:mod:`brakelab.report.judge`),
``same_evidence`` the claim whose evidence a claim repeats, ``rule`` the stated rule of a
status that overrides the tolerance. The summary counts claims by status and by basis x
status (drawings apart), and carries the headline ``quantitative predictions: N of M
pass``, the verdicts per part and paper B's conclusions (:mod:`brakelab.report.verdict`)
and, for a whole report, the paper's tensions (:mod:`brakelab.report.tensions`).
``report.md`` is the same for people: the verdicts first, then the headline, the
conclusions and tensions, the counts, the rules, the reading matrix, one narrow table per
paper, the details below it.
"""

from __future__ import annotations

import io
import re
import traceback
from pathlib import Path

from brakelab.jsonio import atomic_write_bytes, atomic_write_text, dumps
from brakelab.report import claim_cache, judge, verdict
from brakelab.report.registry import BASES, STATUSES, Context, Result, registered, sentences
from brakelab.report.targets import Target, scored, targets
from brakelab.report.text import flavour, md_text, table_note, units

#: the judge's decision and relative error (:mod:`brakelab.report.judge`), kept by name here
_decide = judge.decide
_rel = judge.rel


def _readings(t: Target, r: Result) -> list[dict]:
    out = []
    for rd in r.readings:
        v = _jsonable(rd["value"])
        x = dict(
            name=rd["name"],
            value=v,
            rel_error=rd.get("rel_error", _rel(t, v)),
            primary=bool(rd.get("primary", False)),
        )
        if "choices" in rd:
            x["choices"] = dict(rd["choices"])
        if "plausible" in rd:
            x["plausible"] = bool(rd["plausible"])
        if "passes" in rd:  # a claim that states its own criterion: it, under the reading
            x["passes"] = bool(rd["passes"])
        out.append(x)
    return out


def _row(t: Target, r: Result | None) -> dict:
    """One claim row of ``report.json`` (every key always present)."""
    row = dict(
        id=t.id,
        quantity=t.quantity,
        unit=t.unit,
        paper=t.paper,
        reproduced=None,
        rel_error=None,
        tolerance=t.tolerance,
        status="todo",
        note="not implemented yet",
        source=t.source,
        basis=None,
        figures=[],
        score=t.score if t.kind == "number" else None,
        scored=None,
        diagnosis=None,
        quotes=[],
        readings=[],
        criterion="",
        detail="",
        latex="",
        extra={},
        null=None,
        same_evidence=t.same_evidence,
        rule=None,
    )
    if r is None:
        return row
    status, rel = _decide(t, r)
    rep = _jsonable(r.reproduced)
    row.update(
        reproduced=rep,
        rel_error=rel,
        status=status,
        note=r.note,
        basis=r.basis,
        figures=list(r.figures),
        diagnosis=r.diagnosis if status == "fail" else None,
        quotes=list(r.quotes),
        readings=_readings(t, r),
        criterion=r.criterion,
        detail=r.detail,
        latex=r.latex,
        extra={k: _jsonable(v) for k, v in r.extra.items()},
    )
    if t.kind == "number" and isinstance(rep, int | float):
        row["scored"] = {"paper": scored(t.score, t.paper), "brakelab": scored(t.score, rep)}
    null = judge.null_row(t, r.null)
    row["null"] = None if null is None else dict(null, value=_jsonable(null["value"]))
    return judge.check(t, row, r.status)


def run_claims(
    out: Path, only: str | None = None, log=None, ids=None, progress=None, jobs: int = 1
) -> list[dict]:
    """Run the claim functions (IDs starting with ``only``, or in ``ids``); return rows.

    ``progress``, if given, is called once per claim function as
    ``progress(done, total, id)`` (``done`` counts the functions run so far).
    ``jobs > 1``: the missing heavy results those claims read are computed in up to
    ``jobs`` worker processes while the other claims run (:mod:`brakelab.report.prewarm`);
    the rows are the same.
    """
    out.mkdir(parents=True, exist_ok=True)
    ctx = Context(out)
    reg = registered()
    tg = targets()
    unknown = sorted(set(reg) - set(tg))
    if unknown:
        raise KeyError(f"claims registered for IDs not in targets.toml: {unknown}")
    results: dict[str, Result] = {}
    done: set = set()
    with _report_style():
        batch = _prewarm(ctx, reg, tg, only, ids, jobs, progress) if jobs > 1 else None
        try:
            _run_each(out, ctx, reg, tg, only, ids, log, progress, results, done, batch)
        finally:
            if batch is not None:
                batch.close()
    return [_row(t, results.get(tid)) for tid, t in tg.items() if wanted_id(tid, only, ids)]


def wanted_id(tid, only, ids) -> bool:
    return (not only or tid.startswith(only)) and (ids is None or tid in ids)


def _report_style():
    """matplotlib's settings as its configuration file gives them, whoever calls (a
    notebook's inline backend changes the figure size, resolution and background), and
    stable SVG ids: the report's figures are the same files from the CLI and a chapter."""
    import matplotlib

    rc = {
        k: v
        for k, v in matplotlib.rcParamsOrig.items()
        if not k.startswith("backend") and k != "interactive"
    }
    rc["svg.hashsalt"] = "brakelab"
    return matplotlib.rc_context(rc=rc)


def _prewarm(ctx, reg, tg, only, ids, jobs, progress):
    """Start computing the heavy results that the wanted claims without a kept result
    read and the results cache lacks (:mod:`brakelab.report.prewarm`): the started
    :class:`~brakelab.report.prewarm.Batch`, or None. A warm run only looks at files."""
    from brakelab.report import prewarm

    readers = set()
    for tid in tg:
        if wanted_id(tid, only, ids) and tid in reg:
            func = reg[tid][1]
            names = prewarm.reader_of(func)
            if names[1] not in readers:
                kept_at = claim_cache.entry_path(func, ctx.formats)
                if kept_at is not None and not kept_at.is_file():
                    readers.update(names)
    names = prewarm.missing(readers) if readers else []
    return prewarm.start(
        names,
        jobs,
        show=getattr(progress, "show", None) if progress is not None else False,
    )


def _run_each(out, ctx, reg, tg, only, ids, log, progress, results, done, batch=None):
    """Run (or load, :mod:`brakelab.report.claim_cache`) each wanted claim function
    once, filling ``results``; with a started ``batch`` of heavy results, the claims
    that read none of them first, then those that do, each once the results it reads
    are ready (:meth:`~brakelab.report.prewarm.Batch.wait_for`)."""

    from brakelab.report import prewarm

    def wanted(tid):
        return wanted_id(tid, only, ids)

    todo = []
    for tid in tg:
        if wanted(tid) and tid in reg and reg[tid][0] not in todo:
            todo.append(reg[tid][0])

    def needs(g):  # the heavy results of the batch that group g's claim function reads
        return [] if batch is None else batch.needed(prewarm.reader_of(reg[g[0]][1]))

    def reads(g):
        return bool(needs(g))

    def last_needed(g):  # the readers whose results come first (the queue's order) first
        return max(batch.order.index(n) for n in needs(g))

    first = [g for g in todo if not reads(g)]
    then = [g for g in todo if reads(g)]
    todo = first + (sorted(then, key=last_needed) if then else [])
    for n, group in enumerate(todo):
        tid = group[0]
        if tid in done:
            continue
        func = reg[tid][1]
        if reads(group):
            batch.wait_for(needs(group))  # its heavy results are in the results cache now
        kept_at = claim_cache.entry_path(func, ctx.formats)
        kept = claim_cache.load(kept_at, func)
        if kept is not None:  # the same code, data and libraries: the same result
            res, files = kept
            for rel, data in files.items():
                (out / rel).parent.mkdir(parents=True, exist_ok=True)
                atomic_write_bytes(out / rel, data)
        else:
            claim_cache.STATS["miss"] += 1
            ctx.written.clear()
            try:
                res = func(ctx)
                if not isinstance(res, dict):
                    res = {group[0]: res}
                claim_cache.store(
                    kept_at, func, res, {rel: (out / rel).read_bytes() for rel in ctx.written}
                )
            except Exception as e:  # a broken claim is a failed claim, with its reason
                tb = traceback.format_exc(limit=3).strip().splitlines()[-1]
                res = {i: Result(None, "fail", f"claim function raised: {tb}") for i in group}
                if log:
                    log(f"{tid}: {type(e).__name__}: {e}")
        for i in group:
            done.add(i)
            if i not in res:
                res[i] = Result(None, "fail", "claim function returned no result for this ID")
        results.update(res)
        if progress is not None:
            progress(n + 1, len(todo), tid)
    if batch is not None:
        batch.wait()  # every worker's status (prewarm.LAST), then the pool is closed


def _jsonable(x):
    try:
        import numpy as np

        if isinstance(x, np.generic):
            return x.item()
        if isinstance(x, np.ndarray):
            return x.tolist()
    except ImportError:  # pragma: no cover
        pass
    return x


def evaluate(ids, out: Path | None = None) -> list[dict]:
    """Rows of the claims ``ids`` (for notebooks); files go to ``out`` or a temporary folder."""
    import tempfile

    if out is None:
        with tempfile.TemporaryDirectory() as d:
            return run_claims(Path(d), ids=set(ids))
    return run_claims(Path(out), ids=set(ids))


def print_rows(rows, digits: int = 6) -> None:
    """Print claim rows as a fixed-width table: ID, paper, brakelab, rel. error, status."""
    print(f"{'ID':<32} {'paper':>12} {'brakelab':>12} {'rel. error':>10}  status")
    for r in rows:
        rep = r["reproduced"]
        rep = f"{rep:.{digits}g}" if isinstance(rep, int | float) else "-"
        pap = r["paper"]
        pap = f"{pap:.{digits}g}" if isinstance(pap, int | float) else str(pap)
        rel = "" if r["rel_error"] is None else f"{100 * r['rel_error']:+.3f} %"
        print(f"{r['id']:<32} {pap:>12} {rep:>12} {rel:>10}  {r['status']}")


def summary(rows: list[dict]) -> dict:
    """Counts by status, by basis, and by basis x status; the headline; the verdicts.

    ``{"pass": n, ..., "total": n, "by_basis": {basis: {status: n, "total": n}},
    "drawings": {"pass": n, "total": m}, "predictions": {"quantitative": {"pass", "total"},
    "qualitative": {...}}, "headline": "quantitative predictions: n of m pass ...",
    "verdicts": [...], "conclusions": [...]}`` (:mod:`brakelab.report.verdict`). The
    counts are the reproduction's: the drawings (brakelab's drawings against its own data)
    are counted apart; a claim without a basis counts under ``"none"``.
    """
    out: dict = {s: 0 for s in STATUSES}
    by: dict = {}
    for b in BASES:
        by[b or "none"] = {s: 0 for s in STATUSES} | {"total": 0}
    repro = [r for r in rows if not verdict.is_drawing(r)]
    for r in repro:
        out[r["status"]] += 1
        cell = by[r["basis"] or "none"]
        cell[r["status"]] += 1
        cell["total"] += 1
    out["total"] = len(repro)
    out["by_basis"] = {b: c for b, c in by.items() if c["total"] or b != "none"}
    h = verdict.headline(rows)
    out["drawings"] = h["drawings"]
    out["predictions"] = {"quantitative": h["quantitative"], "qualitative": h["qualitative"]}
    out["headline"] = h["text"]
    out["verdicts"] = verdict.verdicts(rows)
    out["conclusions"] = verdict.conclusions(rows)
    return out


def _fmt(x, digits: int = 4):
    if x is None:
        return ""
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    if isinstance(x, list | tuple):
        return "–".join(_fmt(v, digits) for v in x)
    if isinstance(x, dict):
        return ", ".join(f"{k}: {_fmt(v, digits)}" for k, v in x.items())
    return str(x)


def first_sentence(note: str) -> str:
    """The note's first sentence (up to the first '.', '!' or '?' before a capital)."""
    return sentences(note, 1)[0]


def _scored_cell(row, which: str) -> str:
    x = row["paper"] if which == "paper" else row["reproduced"]
    if row["score"] == "overshoot" and isinstance(x, int | float):
        return f"{_fmt(x)} (+{_fmt(x - 1, 3)})"
    if row["latex"] and which == "brakelab":
        return "formula, below"
    if isinstance(x, str):
        return md_text(x) if len(x) <= 24 else "below"
    if isinstance(x, dict | list) and len(_fmt(x)) > 24:
        return "below"
    return md_text(_fmt(x))


#: characters of a note's first sentence shown in the table (the whole note is below)
TABLE_NOTE = 120


def _pct(rel) -> str:
    if rel is None:
        return ""
    x = 100 * rel
    return "0.0 %" if abs(x) < 0.05 else f"{x:+.1f} %"


def _breakable(text: str) -> str:
    """A table cell's text (:func:`~brakelab.report.text.md_text`); the book's stylesheet
    lets a long word (a claim ID, a module path) wrap anywhere, so no markup is added."""
    return md_text(text)


def _breakable_id(tid: str) -> str:
    return _breakable(tid)


def _values_cell(row) -> str:
    """``paper → brakelab (error)`` for a number; for other claims what fits in a word."""
    pap, rep = _scored_cell(row, "paper"), _scored_cell(row, "brakelab")
    err = _pct(row["rel_error"])
    if not isinstance(row["paper"], int | float | list):
        return rep if rep not in ("below", "figure") else ""
    return f"{pap} → {rep}" + (f", {err}" if err else "")


def _status_cell(row) -> str:
    s = f"**{row['status']}**"
    return s + (f" ({row['diagnosis']})" if row["diagnosis"] else "")


RULES = [
    "**Scored on the effect.** A number is compared on the quantity it is about: a dynamic "
    "coefficient on its overshoot K_d − 1 (a brake without overshoot misses by −100 %), an "
    "increase on the increase, a residual force on the residual. Relative error = "
    "(brakelab − paper) / paper of that quantity; the table shows the value and, for K_d, "
    "the overshoot in brackets.",
    "**Tolerances** on the scored quantity: closed-form values 0.5 %, simulated values of "
    "paper A 5 %, of paper B 10 % (``data/targets.toml``).",
    "**Basis**: `input` (a value the computation starts from), `structural` (true by the "
    "model's construction), `fitted` (a parameter was identified from it), `derived` (a "
    "closed-form consequence of the stated data), `predicted` (a number the dynamics could "
    "have got wrong). The headline counts the quantitative predictions that could have "
    "failed, each evidence once; the drawings (brakelab's drawings against its own data) "
    "are counted apart.",
    "**Status**: `pass` within the tolerance or by the claim's stated criterion; `fail` "
    "with a diagnosis — `bounded` (no model of the stated class reaches it with the stated "
    "inputs; the bound is given), `underdetermined` (it needs data the paper does not give; "
    "which, and what value would reach it), `model` (brakelab lacks a feature the paper "
    "states); `erratum` only where the paper contradicts itself, both printed statements "
    "quoted.",
    "**Readings**: where the text allows several readings with no free parameter, each is "
    "computed and listed; the primary one is chosen by a criterion stated before the "
    "comparison.",
]


def judge_rules() -> list[str]:
    """The judge's rules of ``data/targets.toml`` as the method section states them."""
    r = judge.rules()
    out = [
        "**One criterion for every reading**: where a claim computes several readings "
        "(``choices``: the model, the contact stiffness's unit, where t_B starts), the "
        "primary one is " + md_text(judge.reading_criterion()) + ".",
        "**A prediction could have failed**: a `predicted` claim that passes names its null "
        "model, the simplest model without the effect it is about, judged by the same "
        "tolerance; it must fail. Otherwise the report fails the claim (diagnosis "
        "`contract`).",
        "**Same evidence counted once**: a claim whose evidence repeats another's names it "
        "(`same_evidence`) and is counted with it in the headline and the verdicts.",
        "**Overrides**: a claim's own status differs from its tolerance's verdict only by a "
        "rule named in its target: "
        + "; ".join(f"`{k}`: {md_text(v)}" for k, v in r["overrides"].items())
        + ".",
        "**Verdicts**: " + md_text(r["verdict"]["rule"]) + ".",
    ]
    return out


def _summary_table(s: dict) -> list[str]:
    cols = [c for c in STATUSES if c != "todo" or s["todo"]]
    lines = ["| basis | " + " | ".join(cols) + " | all |", "|---|" + "---:|" * (len(cols) + 1)]
    for b, c in s["by_basis"].items():
        lines.append(f"| {b} | " + " | ".join(str(c[k]) for k in cols) + f" | {c['total']} |")
    lines.append(
        "| **all** | " + " | ".join(f"**{s[k]}**" for k in cols) + f" | **{s['total']}** |"
    )
    return lines


def _detail(row) -> list[str]:
    tid = row["id"]
    out = [
        f"### {tid}",
        "",
        f"{_status_cell(row)} · {row['basis'] or 'no basis'} · "
        f"{md_text(row['quantity'], cell=False)} · source: {md_text(row['source'], cell=False)}",
        "",
    ]
    if row["scored"] is not None:
        sc = row["scored"]
        rel = (
            "" if row["rel_error"] is None else f", relative error {100 * row['rel_error']:+.2f} %"
        )
        what = {
            "overshoot": "overshoot K_d − 1",
            "value": "value",
            "increase": "increase",
            "residual": "residual",
        }[row["score"]]
        unit = f" {md_text(units(row['unit']), cell=False)}" if row["unit"] else ""
        out += [
            f"Paper {_fmt(row['paper'], 6)}{unit}, brakelab {_fmt(row['reproduced'], 6)}"
            f"{unit}; scored on the {what}: {_fmt(sc['paper'], 4)} against "
            f"{_fmt(sc['brakelab'], 4)}{rel} (tolerance "
            f"{_fmt(100 * (row['tolerance'] or 0), 3)} %).",
            "",
        ]
    elif row["reproduced"] is not None and not row["latex"]:
        out += [f"brakelab: {md_text(_fmt(row['reproduced'], 6), cell=False)}", ""]
    out += [md_text(row["note"], cell=False), ""]
    if row["latex"]:
        out += ["$$", row["latex"], "$$", ""]
    if row["quotes"]:
        out += ["The paper's two statements:", ""]
        for q in row["quotes"]:
            out += [f"> {md_text(q, cell=False)}", ""]
    if row["readings"]:
        keys = list(row["readings"][0].get("choices", {}))
        out += [
            f"Readings (primary by the stated criterion: {md_text(row['criterion'])}):",
            "",
            "| reading | " + "".join(f"{md_text(k)} | " for k in keys) + "brakelab | error |",
            "|---|"
            + "---|" * len(keys)
            + verdict.value_align(rd["value"] for rd in row["readings"])
            + "|---:|",
        ]
        for rd in row["readings"]:
            name = md_text(rd["name"]) + (" (primary)" if rd["primary"] else "")
            ch = "".join(
                f"{md_text(verdict.choice_label(rd.get('choices', {}).get(k, '')))} | "
                for k in keys
            )
            out.append(f"| {name} | {ch}{md_text(_fmt(rd['value']))} | {_pct(rd['rel_error'])} |")
        out.append("")
    if row.get("null"):
        n = row["null"]
        res = {True: "passes", False: "fails", None: "not judged"}[n["passes"]]
        err = f", {_pct(n['rel_error'])}" if n.get("rel_error") is not None else ""
        out += [
            f"Null model (without the effect): {md_text(n['name'])}: "
            f"{md_text(_fmt(n['value']))}{err}, {res}.",
            "",
        ]
    if row.get("rule"):
        out += [f"Status by the rule of data/targets.toml: {md_text(row['rule'])}.", ""]
    if row["extra"]:
        items = "; ".join(
            f"{k} = " + (" / ".join(_fmt(x) for x in v) if isinstance(v, list) else _fmt(v))
            for k, v in row["extra"].items()
        )
        out += ["Also reported: " + md_text(items, cell=False) + ".", ""]
    pngs = [f for f in row["figures"] if f.endswith(".png")]
    for f in row["figures"]:
        if f.endswith(".png"):
            # named by its claim (a figure number would change whenever a claim is added)
            which = f" ({chr(ord('a') + pngs.index(f))})" if len(pngs) > 1 else ""
            cap = f"{tid}{which}: {row['quantity']}. {first_sentence(row['note'])}"
            out += [f"![{tid}]({f})", "", f"*{md_text(cap, cell=False)}*", ""]
        elif f.endswith(".csv"):
            out += [f"Table: [{md_text(f)}]({f})", ""]
    if row["detail"]:
        # folded: the derivation behind the note (raw HTML, closed before the next heading)
        out += [
            "<details>",
            "<summary>Derivation and checks</summary>",
            "",
            md_text(row["detail"], cell=False),
            "",
            "</details>",
            "",
        ]
    return out


def write_markdown(
    rows: list[dict],
    path: Path,
    title: str = "Reproduction report",
    tensions: list | None = None,
    style: str = "text",
) -> None:
    """``report.md``: the headline and the counts by basis x status first, the scoring
    rules, one narrow table per paper (status and basis, ID, paper → brakelab with the
    error, the diagnosis and the note's first sentence) and below it each claim in detail
    (note, formula as math, quotes, readings, figures with captions named by their claim,
    the derivation folded). ``style``: ``"text"`` (readable in an editor) or ``"book"``
    (the book's page: a note's matrices typeset; :mod:`brakelab.report.text`)."""
    with flavour(style):
        _write_markdown(rows, path, title, tensions)


def _write_markdown(rows: list[dict], path: Path, title: str, tensions: list | None = None) -> None:
    s = summary(rows)
    lines = [
        f"# {title}",
        "",
        "**Verdict:** " + "; ".join(f"{v['part']} {v['verdict']}" for v in s["verdicts"]) + ".",
        "",
        f"**{s['headline']}** (numbers the dynamics could have got wrong). "
        f"{s['total']} claims: {s['pass']} pass, {s['fail']} fail, "
        f"{s['erratum']} erratum, {s['todo']} todo; drawings apart (brakelab's "
        f"drawings against its own data): {s['drawings']['pass']} of "
        f"{s['drawings']['total']} pass.",
        "",
    ]
    lines += verdict.lines(s, md_text)
    if tensions:
        from brakelab.report import tensions as T

        lines += [
            "Tensions inside paper B (two printed statements that cannot both "
            "hold; data/paper_B/tensions.toml):",
            "",
        ] + T.lines(tensions, md_text)
    lines += _summary_table(s) + ["", "## How the claims are scored", ""]
    lines += [f"- {r}" for r in RULES + judge_rules()] + [""]
    grid = verdict.matrix_lines(rows, md_text)
    if grid:
        lines += [
            "## The reading matrix",
            "",
            "Every reading of the claims whose text leaves a choice open (the model, "
            "the contact stiffness's unit, where t_B starts, the disc's arrangement, the "
            "thruster's law), the primary one by the "
            "one criterion above; errors on the scored quantity.",
            "",
        ] + grid
    details = []
    for paper, name in (
        ("A", "Paper A — differential braking device"),
        ("B", "Paper B — crane drum and disc brakes"),
    ):
        part = [r for r in rows if r["id"].startswith(paper + ".")]
        if not part:
            continue
        lines += [
            f"## {name}",
            "",
            "| status, basis | claim | paper → brakelab | note |",
            "|---|---|---|---|",
        ]
        for r in part:
            diag = f"{r['diagnosis']}: " if r["diagnosis"] else ""
            lines.append(
                "| "
                + " | ".join(
                    (
                        f"**{r['status']}**, {r['basis'] or '-'}",
                        _breakable_id(r["id"]),
                        _values_cell(r),
                        table_note(diag + first_sentence(r["note"]), TABLE_NOTE),
                    )
                )
                + " |"
            )
        lines.append("")
        details += [f"## Details, paper {paper}", ""]
        for r in part:
            details += _detail(r)
    lines += details
    atomic_write_text(path, "\n".join(lines) + "\n")


def write_report(
    out: Path, only: str | None = None, log=None, progress=None, jobs: int = 1
) -> dict:
    """Run all claims (``jobs``: :func:`run_claims`) and write ``report.json``/``report.md``
    into ``out``."""
    out = Path(out)
    mark_incomplete(out, "is being written by 'brakelab reproduce'")
    try:
        rows = run_claims(out, only=only, log=log, progress=progress, jobs=jobs)
        doc = {"claims": rows, "summary": summary(rows)}
        if only is None:  # the paper's own tensions, checked (a whole report only)
            from brakelab.report import tensions

            doc["summary"]["tensions"] = tensions.tensions()
        atomic_write_text(out / "report.json", dumps(doc) + "\n")
        write_tables(rows, out)
        write_markdown(rows, out / "report.md", tensions=doc["summary"].get("tensions"))
    except BaseException as e:  # an error, Ctrl+C: the note says the run did not finish
        why = (
            "interrupted"
            if isinstance(e, KeyboardInterrupt)
            else (f"stopped by an error ({type(e).__name__}: {' '.join(str(e).split())[:300]})")
        )
        try:
            mark_incomplete(out, f"was left half-written: the run was {why}")
        except Exception:  # noqa: BLE001 - the note is best effort; the error goes on
            pass
        raise
    (out / INCOMPLETE).unlink(missing_ok=True)
    return doc


#: the note a report folder holds while it is written, and keeps when the run was
#: interrupted (a kill, Ctrl+C, a full disk, an error): its files are then not one report
INCOMPLETE = "INCOMPLETE.txt"


def mark_incomplete(out: Path, state: str) -> None:
    """Write (atomically) the note :data:`INCOMPLETE` into the report folder ``out``."""
    import datetime

    when = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    atomic_write_text(
        out / INCOMPLETE,
        (
            f"This report folder {state} ({when}).\n"
            "While this file is here, the files beside it are not one report: some may come "
            "from an earlier run, some may be missing. Run 'brakelab reproduce' again; it "
            "removes this note when the report is whole.\n"
        ),
    )


def write_tables(rows: list[dict], out: Path) -> None:
    """``tables/claims.csv`` (every row) and one CSV per paper table (``B_table3.csv``...)."""
    import csv

    d = out / "tables"
    d.mkdir(parents=True, exist_ok=True)
    cols = [
        "id",
        "quantity",
        "unit",
        "paper",
        "reproduced",
        "rel_error",
        "tolerance",
        "status",
        "basis",
    ]

    def cell(x):
        if isinstance(x, float):
            return f"{x:.10g}"
        if isinstance(x, list | tuple):
            return " ".join(cell(v) for v in x)
        return "" if x is None else str(x)

    def dump(name, part):
        f = io.StringIO(newline="")
        w = csv.writer(f)
        w.writerow(cols)
        for r in part:
            w.writerow(
                [
                    cell(r[c]) if not (c == "reproduced" and isinstance(r[c], str)) else "symbolic"
                    for c in cols
                ]
            )
        atomic_write_text(d / name, f.getvalue())

    dump("claims.csv", rows)
    groups: dict[str, list] = {}
    for r in rows:
        m = re.match(r"([AB])\.table(\d+)\.", r["id"])
        if m:
            groups.setdefault(f"{m.group(1)}_table{m.group(2)}.csv", []).append(r)
    for name, part in groups.items():
        dump(name, part)


def _short(x, unit: str = "", score: str = "value") -> str:
    if isinstance(x, int | float) and not isinstance(x, bool):
        x = 0.0 if abs(x) < 1e-9 else x
        if score == "overshoot":
            return f"{x:.3f} (+{x - 1:.2g})"
        return f"{x:.4g}" + (f" {unit}" if unit else "")
    if isinstance(x, str):
        return x if len(x) <= 12 else "see report"
    return "see report"


def console_lines(doc: dict, where: Path, max_lines: int = 30, width: int = 120) -> list[str]:
    """What ``brakelab reproduce`` prints: counts by status and basis, the headline, one
    line (at most ``width`` characters) per claim that does not pass (ID, status,
    diagnosis, paper vs brakelab), and where the report is; at most ``max_lines`` lines."""
    s = doc["summary"]
    head = [
        f"brakelab reproduce: {s['headline']}",
        *verdict.console(s),
        f"{s['total']} claims: {s['pass']} pass, {s['fail']} fail, "
        f"{s['erratum']} erratum, {s['todo']} todo; drawings apart: "
        f"{s['drawings']['pass']} of {s['drawings']['total']}",
        "by basis: "
        + "; ".join(
            f"{b} {c['total']} ({c['pass']} pass)" for b, c in s["by_basis"].items() if c["total"]
        ),
    ]
    tail = [f"report: {Path(where) / 'report.md'} (with report.json, figures/, tables/)"]
    rows = [r for r in doc["claims"] if r["status"] != "pass"]
    body = []
    for r in rows:
        diag = f" ({r['diagnosis']})" if r["diagnosis"] else ""
        if isinstance(r["paper"], int | float):
            sc = r["score"] or "value"
            vs = (
                f": paper {_short(r['paper'], r['unit'], sc)} vs brakelab "
                f"{_short(r['reproduced'], r['unit'], sc)}"
            )
        else:
            vs = ": " + first_sentence(r["note"])
        line = f"  {r['id']:<31} {r['status']}{diag}{vs}"
        body.append(line if len(line) <= width else line[: width - 1] + "…")
    room = max_lines - len(head) - len(tail) - 1
    if body:
        if len(body) > room:
            body = body[: room - 1] + [f"  ... and {len(body) - room + 1} more (see report.md)"]
        body = ["not pass:"] + body
    return head + body + tail
