"""The one judge: a claim's status, its primary reading, its null model, its overrides.

Every rule is read from ``data/targets.toml`` (the ``[judge]`` tables), stated there before
any comparison with the papers and the same for every claim:

- :func:`decide`: a ``number`` passes when the relative error of its scored quantity is
  within its tolerance, a ``range`` when the value lies inside; other kinds carry the
  claim's own stated criterion.
- :func:`primary_reading`: where a claim computes several readings of an open choice
  (``readings[i].choices``), the primary one is the reading whose every choice takes the
  primary value of ``[judge.readings.primary]``; the claim cannot pick it.
- :func:`check`: the report's contracts on a decided row. A ``predicted`` claim that
  passes names a null model (the simplest model without the effect) that fails; a
  status set by a claim against its tolerance's verdict names a rule of
  ``[judge.overrides]`` in its target. A broken contract makes the row a ``fail`` with
  diagnosis ``contract``, the broken rule in its note.
"""

from __future__ import annotations

import functools
import math

from brakelab.data import load
from brakelab.errors import DataFileError
from brakelab.report.targets import Target, scored

#: the kinds whose claims are numbers (the others: curves, symbols, directions, drawings)
QUANTITATIVE = ("number", "range", "table")


@functools.cache
def rules() -> dict:
    """The ``[judge]`` tables of ``data/targets.toml`` (readings, overrides, verdicts)."""
    raw = load("targets.toml").get("judge")
    if not isinstance(raw, dict):
        raise DataFileError("targets.toml: the [judge] tables are missing")
    for key in ("readings", "overrides", "verdict"):
        if key not in raw:
            raise DataFileError(f"targets.toml: [judge.{key}] is missing")
    return raw


def reading_criterion() -> str:
    """The one criterion that picks every claim's primary reading (stated in data)."""
    return rules()["readings"]["criterion"]


def choice_values() -> dict[str, list[str]]:
    """``{choice: [allowed values]}``: the open choices a reading may name."""
    return {k: list(v) for k, v in rules()["readings"]["values"].items()}


def primary_values() -> dict[str, list[str]]:
    """``{choice: [primary values]}`` (one per brake where the choice is a brake's model)."""
    out = {}
    for k, v in rules()["readings"]["primary"].items():
        out[k] = [v] if isinstance(v, str) else list(v)
    return out


def each_value(v) -> list:
    """A choice's values: one, or one per brake of a claim about two brakes (a list, e.g.
    the model of the drum and of the disc brake in Fig. 12)."""
    return list(v) if isinstance(v, list | tuple) else [v]


def check_choices(choices: dict) -> None:
    """ValueError unless every choice is known and takes an allowed value (each of them,
    where a claim about two brakes names one per brake)."""
    allowed = choice_values()
    for k, v in choices.items():
        if k not in allowed:
            raise ValueError(f"reading choice {k!r} unknown; allowed: {', '.join(allowed)}")
        vals = each_value(v)
        if not vals or any(x not in allowed[k] for x in vals):
            raise ValueError(
                f"reading choice {k} = {v!r} unknown; allowed: {', '.join(allowed[k])}"
            )


def is_primary(choices: dict) -> bool:
    """True when every choice of a reading takes its primary value (every one of its
    values, where it names one per brake)."""
    prim = primary_values()
    return all(x in prim[k] for k, v in choices.items() for x in each_value(v))


def primary_reading(readings: list[dict]) -> int:
    """Index of the one reading the criterion makes primary (ValueError if none or two)."""
    keys = None
    for rd in readings:
        ch = rd.get("choices")
        if not isinstance(ch, dict) or not ch:
            raise ValueError(
                f"reading {rd.get('name')!r}: readings with choices all name their choices"
            )
        check_choices(ch)
        if keys is None:
            keys = set(ch)
        elif set(ch) != keys:
            raise ValueError(
                f"reading {rd.get('name')!r} names the choices {sorted(ch)}, "
                f"the others {sorted(keys)}"
            )
    hits = [i for i, rd in enumerate(readings) if is_primary(rd["choices"])]
    if len(hits) != 1:
        raise ValueError(
            f"{len(hits)} readings take every primary choice; the criterion needs exactly one"
        )
    return hits[0]


def rel(t: Target, x) -> float | None:
    """Relative error of ``x`` against the paper's value, on the scored quantity."""
    if t.kind != "number" or not isinstance(x, int | float) or isinstance(x, bool):
        return None
    ref = scored(t.score, t.paper)
    if ref == 0:
        return None
    return (scored(t.score, x) - ref) / ref


def by_tolerance(t: Target, x, rel_error=None) -> str | None:
    """``pass``/``fail`` of a value by its target's tolerance or range; None for the kinds
    a claim decides by its own criterion."""
    if t.kind == "number":
        r = rel(t, x) if rel_error is None else rel_error
        if r is None or not math.isfinite(r):
            return "fail"
        return "pass" if abs(r) <= t.tolerance else "fail"
    if t.kind == "range" and isinstance(x, int | float):
        lo, hi = t.paper
        return "pass" if lo <= float(x) <= hi else "fail"
    return None


def decide(t: Target, r) -> tuple[str, float | None]:
    """Status and relative error of result ``r`` against target ``t``.

    A number's relative error is that of its scored quantity (the overshoot ``K_d - 1`` of
    a dynamic coefficient, else the value). A status the claim sets is kept here;
    :func:`check` asks for the rule when it differs from the tolerance's.
    """
    rel_error = r.rel_error
    if t.kind == "number" and isinstance(r.reproduced, int | float) and rel_error is None:
        rel_error = rel(t, r.reproduced)
    if r.status is not None:
        return r.status, rel_error
    if t.kind == "number":
        return by_tolerance(t, r.reproduced, rel_error), rel_error
    if t.kind == "range":
        return by_tolerance(t, float(r.reproduced)), None
    # curves, symbolic, qualitative, drawings: the claim function must decide
    return "fail", rel_error


def null_row(t: Target, null: dict | None) -> dict | None:
    """The null model as the report shows it: ``{"name", "value", "passes"}``; a number's
    ``passes`` is judged here, by the claim's own tolerance (a claim may not say it)."""
    if null is None:
        return None
    v = null.get("value")
    passes = by_tolerance(t, v) if isinstance(v, int | float) else None
    if passes is None:
        passes = null.get("passes")
    else:
        passes = passes == "pass"
    return {"name": null["name"], "value": v, "passes": passes, "rel_error": rel(t, v)}


def override_rule(t: Target) -> str | None:
    """The text of the rule by which target ``t``'s status may differ from its tolerance's."""
    if not t.override:
        return None
    rule = rules()["overrides"].get(t.override)
    if rule is None:
        raise DataFileError(
            f"targets.toml entry {t.id}: override {t.override!r} is not a "
            f"rule of [judge.overrides] ({', '.join(rules()['overrides'])})"
        )
    return rule


def contract_breaks(t: Target, row: dict, claimed_status) -> list[str]:
    """The report's contracts a decided row breaks (empty when it keeps them)."""
    out = []
    if row["basis"] == "predicted" and row["status"] == "pass":
        n = row.get("null")
        if n is None:
            out.append(
                "a predicted claim that passes names its null model (the simplest "
                "model without the effect); this one names none"
            )
        elif n["passes"] is not False:
            out.append(
                f"its null model ({n['name']}) passes too, so the claim could not "
                "have failed: score it on the effect or give it the basis it has"
            )
    x = row["reproduced"]
    numeric = isinstance(x, int | float) and not isinstance(x, bool)
    tol = by_tolerance(t, x, row["rel_error"]) if numeric else None
    if (
        claimed_status is not None
        and tol is not None
        and claimed_status != tol
        and claimed_status in ("pass", "fail")
        and override_rule(t) is None
    ):
        out.append(
            f"the claim sets {claimed_status} against its tolerance's {tol} and its "
            "target names no rule of [judge.overrides]"
        )
    return out


def check(t: Target, row: dict, claimed_status) -> dict:
    """``row`` with its contracts enforced: a broken one makes it a ``fail`` with diagnosis
    ``contract`` and the broken rule first in its note."""
    broken = contract_breaks(t, row, claimed_status)
    if broken:
        row = dict(
            row,
            status="fail",
            diagnosis="contract",
            note="Report check: " + "; ".join(broken) + ". " + row["note"],
        )
    rule = override_rule(t) if claimed_status is not None else None
    if rule is not None:
        row = dict(row, rule=rule)
    return row
