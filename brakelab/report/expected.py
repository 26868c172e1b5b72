"""The committed record of every claim's expected status and basis.

``data/expected_claims.toml`` holds, per claim ID, the status and basis the reproduction
is expected to give (like pytest's ``xfail(strict=True)``: a known failure is recorded,
and the check fails when a claim flips either way). ``brakelab reproduce --check``
compares a run with it; ``brakelab reproduce --record`` rewrites it, on purpose only.
"""

from __future__ import annotations

from pathlib import Path

from brakelab.data import data_path
from brakelab.errors import DataFileError
from brakelab.jsonio import atomic_write_text

RECORD = "expected_claims.toml"

_HEADER = """\
# The expected status and basis of every claim of the reproduction report.
#
# `brakelab reproduce --check` exits 1 when a claim's status or basis differs from this
# record, so a claim that flips either way (a pass that fails, a fail that passes, a
# basis that changes) is caught. Rewritten only on purpose: `brakelab reproduce --record`.
"""


def record_path() -> Path:
    """The committed record ``data/expected_claims.toml``."""
    return data_path(RECORD)


def read(path: Path | None = None) -> dict[str, dict]:
    """``{id: {"status": ..., "basis": ...}}`` from the record, read by the one checked
    loader (:func:`brakelab.params.read_toml`: UTF-8, size, special files, depth); any
    problem is a DataFileError of one line naming ``--expected``, the path and what is
    allowed."""
    from brakelab.params import read_toml

    shown = Path(path) if path is not None else record_path()
    raw = read_toml(shown, what="--expected record")
    claims = raw.get("claims")
    if not isinstance(claims, dict):
        got = "missing" if claims is None else _kind(claims, article=True)
        raise DataFileError(
            f"--expected = {shown}: 'claims' must be a table [claims] of "
            f'"ID" = {{ status = "...", basis = "..." }} lines; it is {got} '
            "(write the record with 'brakelab reproduce --record')"
        )
    out = {}
    for tid, v in claims.items():
        if not (
            isinstance(v, dict)
            and isinstance(v.get("status"), str)
            and isinstance(v.get("basis", ""), str)
        ):
            raise DataFileError(
                f"--expected = {shown}: claim {tid!r} must be a table "
                '{ status = "...", basis = "..." } of text; it is '
                f"{_kind(v, article=True)} {str(v)[:60]}"
            )
        out[tid] = {"status": v["status"], "basis": v.get("basis", "")}
    return out


def _kind(x, article: bool = False) -> str:
    k = {
        dict: "table",
        list: "array",
        str: "string",
        bool: "boolean",
        int: "integer",
        float: "number",
    }.get(type(x), type(x).__name__)
    return (("an " if k[0] in "aeiou" else "a ") + k) if article else k


def write(rows: list[dict], path: Path | None = None) -> Path:
    """Write the status and basis of ``rows`` (every claim of a full run) to the record."""
    path = Path(path) if path is not None else record_path()
    lines = [_HEADER, "[claims]"]
    for r in rows:
        lines.append(f'"{r["id"]}" = {{ status = "{r["status"]}", basis = "{r["basis"] or ""}" }}')
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path


def compare(rows: list[dict], expected: dict[str, dict], full: bool = True) -> list[str]:
    """One line per difference between a run's ``rows`` and the ``expected`` record.

    ``full``: the run covered every target, so a recorded ID it lacks is a difference too.
    """
    out = []
    seen = set()
    for r in rows:
        tid = r["id"]
        seen.add(tid)
        e = expected.get(tid)
        if e is None:
            out.append(f"{tid}: not in the record (now {r['status']}, {r['basis']})")
            continue
        for key in ("status", "basis"):
            got = r[key] or ""
            if got != e[key]:
                out.append(f"{tid}: {key} {got or '-'}, recorded {e[key] or '-'}")
    if full:
        for tid in expected:
            if tid not in seen:
                out.append(f"{tid}: recorded, but no longer a claim of the report")
    return out
