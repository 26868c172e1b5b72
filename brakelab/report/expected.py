"""The committed record of every claim's expected status and basis.

``data/expected_claims.toml`` holds, per claim ID, the status and basis the reproduction
is expected to give (like pytest's ``xfail(strict=True)``: a known failure is recorded,
and the check fails when a claim flips either way). ``brakelab reproduce --check``
compares a run with it; ``brakelab reproduce --record`` rewrites it, on purpose only.
"""

from __future__ import annotations

import tomllib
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
    """``{id: {"status": ..., "basis": ...}}`` from the record (DataFileError if unreadable)."""
    path = Path(path) if path is not None else record_path()
    try:
        with open(path, "rb") as f:
            raw = tomllib.load(f)
    except FileNotFoundError:
        raise DataFileError(f"--expected = {path}: no such file; write it with "
                            "'brakelab reproduce --record'") from None
    except tomllib.TOMLDecodeError as e:
        raise DataFileError(f"--expected = {path}: not valid TOML ({e})") from None
    claims = raw.get("claims", {})
    for tid, v in claims.items():
        if not isinstance(v, dict) or "status" not in v:
            raise DataFileError(f"{path}: claim {tid} must be a table with status and basis")
    return {tid: {"status": v["status"], "basis": v.get("basis", "")} for tid, v in
            claims.items()}


def write(rows: list[dict], path: Path | None = None) -> Path:
    """Write the status and basis of ``rows`` (every claim of a full run) to the record."""
    path = Path(path) if path is not None else record_path()
    lines = [_HEADER, "[claims]"]
    for r in rows:
        lines.append(f'"{r["id"]}" = {{ status = "{r["status"]}", basis = '
                     f'"{r["basis"] or ""}" }}')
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
