"""Run every claim function and write the reproduction report.

``report.json`` holds ``{"claims": [...], "summary": {...}}`` with one object per ID
of the targets file, always, in its order: ``id, quantity, unit, paper,
reproduced, rel_error, tolerance, status, note, source`` (and ``basis`` and
``figures``). ``report.md`` is the same as a table, for people.
"""

from __future__ import annotations

import math
import time
import traceback
from pathlib import Path

from brakelab.jsonio import dumps
from brakelab.report.registry import Context, Result, registered
from brakelab.report.targets import Target, targets


def _decide(t: Target, r: Result) -> tuple[str, float | None]:
    """Status and relative error of result ``r`` against target ``t``."""
    rel = r.rel_error
    if t.kind == "number" and isinstance(r.reproduced, int | float) and rel is None:
        rel = (float(r.reproduced) - float(t.paper)) / float(t.paper)
    if r.status is not None:
        return r.status, rel
    if t.kind == "number":
        if rel is None or not math.isfinite(rel):
            return "fail", rel
        return ("pass" if abs(rel) <= t.tolerance else "fail"), rel
    if t.kind == "range":
        lo, hi = t.paper
        x = float(r.reproduced)
        return ("pass" if lo <= x <= hi else "fail"), None
    # curves, symbolic, qualitative: the claim function must decide
    return "fail", rel


def run_claims(out: Path, only: str | None = None, log=None, ids=None,
               progress=None) -> list[dict]:
    """Run the claim functions (IDs starting with ``only``, or in ``ids``); return rows.

    ``progress(done, total, id)``, if given, is called once per claim function run
    (``id``: the first ID of the claim just done).
    """
    out.mkdir(parents=True, exist_ok=True)
    ctx = Context(out)
    reg = registered()
    tg = targets()
    unknown = sorted(set(reg) - set(tg))
    if unknown:
        raise KeyError(f"claims registered for IDs not in targets.toml: {unknown}")
    results: dict[str, Result] = {}
    timings: dict[str, float] = {}
    done: set = set()
    def wanted(tid):
        return (not only or tid.startswith(only)) and (ids is None or tid in ids)

    total = len({tuple(reg[t][0]) for t in tg if wanted(t) and t in reg})
    for tid in tg:
        if not wanted(tid):
            continue
        if tid not in reg or tid in done:
            continue
        group, func = reg[tid]
        t0 = time.perf_counter()
        try:
            res = func(ctx)
            if not isinstance(res, dict):
                res = {group[0]: res}
        except Exception as e:  # a broken claim is a failed claim, with its reason
            tb = traceback.format_exc(limit=3).strip().splitlines()[-1]
            res = {i: Result(None, "fail", f"claim function raised: {tb}") for i in group}
            if log:
                log(f"{tid}: {type(e).__name__}: {e}")
        timings[tid] = time.perf_counter() - t0
        if progress is not None:
            progress(len(timings), total, tid)
        for i in group:
            done.add(i)
            if i not in res:
                res[i] = Result(None, "fail", "claim function returned no result for this ID")
        results.update(res)
    rows = []
    for tid, t in tg.items():
        if not wanted(tid):
            continue
        r = results.get(tid)
        if r is None:
            row = dict(id=tid, quantity=t.quantity, unit=t.unit, paper=t.paper,
                       reproduced=None, rel_error=None, tolerance=t.tolerance,
                       status="todo", note="not implemented yet", source=t.source,
                       basis=None, figures=[])
        else:
            status, rel = _decide(t, r)
            row = dict(id=tid, quantity=t.quantity, unit=t.unit, paper=t.paper,
                       reproduced=_jsonable(r.reproduced), rel_error=rel,
                       tolerance=t.tolerance, status=status, note=r.note, source=t.source,
                       basis=r.basis, figures=list(r.figures))
        rows.append(row)
    return rows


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
    """Counts of each status."""
    out = {s: 0 for s in ("pass", "fail", "erratum", "todo")}
    for r in rows:
        out[r["status"]] += 1
    out["total"] = len(rows)
    return out


def _fmt(x, unit=""):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.6g}"
    if isinstance(x, list | tuple):
        return "–".join(_fmt(v) for v in x)
    return str(x)


def _md_escape(s: str) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def write_markdown(rows: list[dict], path: Path, title: str = "Reproduction report") -> None:
    """``report.md``: a summary and one table row per claim, by paper."""
    s = summary(rows)
    lines = [f"# {title}", "",
             f"{s['total']} claims: {s['pass']} pass, {s['fail']} fail, "
             f"{s['erratum']} erratum (the paper is inconsistent; see the note), "
             f"{s['todo']} todo.", "",
             "Relative error = (brakelab − paper) / paper. Tolerances: closed-form values "
             "0.5 %, simulated values of paper A 5 %, of paper B 10 %.", ""]
    for paper, name in (("A", "Paper A — differential braking device"),
                        ("B", "Paper B — crane drum and disc brakes")):
        part = [r for r in rows if r["id"].startswith(paper + ".")]
        if not part:
            continue
        lines += [f"## {name}", "",
                  "| ID | quantity | paper | brakelab | unit | rel. error | tol. | status "
                  "| basis | note |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in part:
            rel = "" if r["rel_error"] is None else f"{100 * r['rel_error']:+.2f} %"
            tol = "" if r["tolerance"] is None else f"{100 * r['tolerance']:g} %"
            rep = r["reproduced"]
            rep = _fmt(rep) if not isinstance(rep, str) or len(rep) < 60 else "see note"
            lines.append("| " + " | ".join(_md_escape(c) for c in (
                r["id"], r["quantity"], _fmt(r["paper"]), rep, r["unit"], rel, tol,
                f"**{r['status']}**", r["basis"] or "", r["note"])) + " |")
        lines.append("")
    figs = [(r["id"], f) for r in rows for f in r["figures"] if f.endswith(".png")]
    if figs:
        lines += ["## Figures", ""]
        for tid, f in figs:
            lines += [f"![{tid}]({f})", ""]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def write_report(out: Path, only: str | None = None, log=None, progress=None) -> dict:
    """Run all claims and write ``report.json``/``report.md`` into ``out``."""
    out = Path(out)
    rows = run_claims(out, only=only, log=log, progress=progress)
    doc = {"claims": rows, "summary": summary(rows)}
    (out / "report.json").write_text(dumps(doc) + "\n", encoding="utf-8")
    write_tables(rows, out)
    write_markdown(rows, out / "report.md")
    return doc


def write_tables(rows: list[dict], out: Path) -> None:
    """``tables/claims.csv`` (every row) and one CSV per paper table (``B_table3.csv``...)."""
    import csv
    import re

    d = out / "tables"
    d.mkdir(parents=True, exist_ok=True)
    cols = ["id", "quantity", "unit", "paper", "reproduced", "rel_error", "tolerance", "status",
            "basis"]

    def cell(x):
        if isinstance(x, float):
            return f"{x:.10g}"
        if isinstance(x, list | tuple):
            return " ".join(cell(v) for v in x)
        return "" if x is None else str(x)

    def dump(name, part):
        with (d / name).open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(cols)
            for r in part:
                w.writerow([cell(r[c]) if not (c == "reproduced" and isinstance(r[c], str))
                            else "symbolic" for c in cols])

    dump("claims.csv", rows)
    groups: dict[str, list] = {}
    for r in rows:
        m = re.match(r"([AB])\.table(\d+)\.", r["id"])
        if m:
            groups.setdefault(f"{m.group(1)}_table{m.group(2)}.csv", []).append(r)
    for name, part in groups.items():
        dump(name, part)
