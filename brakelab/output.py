"""Output for people: numbers with their units, the case named, the inputs shown.

What ``brakelab simulate``, ``closed-form``, ``models`` and ``study`` print comes from
here, so every command writes numbers the same way: four significant digits
(:func:`number`), the unit after the value in the usual engineering spelling
(:func:`unit_text`: ``kg·m²``, ``N·m``), nothing for a pure number. ``--json`` keeps
the full-precision SI values and adds a ``units`` object naming the unit of every
parameter and metric in pint's spelling (``"N*m"``; ``"1"`` for a pure number,
``null`` for a choice such as ``arrangement``), which :func:`units` builds.

    >>> number(1.7042408233174684), number(6758.609), number(30711.8), number(9.62e-09)
    ('1.704', '6759', '3.071e4', '9.620e-9')
    >>> quantity(490.35105, "N*m"), quantity(1.245, "kg*m**2"), quantity(1.7178, "1")
    ('490.4 N·m', '1.245 kg·m²', '1.718')
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping

#: significant digits of every number printed for people
DIGITS = 4
#: what a metric that does not apply (``None``) prints as
MISSING = "n/a"
_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def number(x, digits: int = DIGITS) -> str:
    """``x`` with ``digits`` significant digits: plain from 0.001 to 9999, else ``1.234e5``.

    Integers print as they are (``2``); ``None`` as :data:`MISSING`; text unchanged.
    """
    if x is None:
        return MISSING
    if isinstance(x, bool) or isinstance(x, str):
        return str(x)
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    if x == 0:
        return "0"
    mantissa, exp = f"{x:.{digits - 1}e}".split("e")
    e = int(exp)  # the exponent after rounding (9999.6 -> 1.000e4)
    if -3 <= e < 4:
        return f"{x:.{max(digits - 1 - e, 0)}f}"
    return f"{mantissa}e{e}"


def is_pure_number(unit: str | None) -> bool:
    """True for a dimensionless unit (``""``, ``"1"``, ``"-"``, ``"dimensionless"``)."""
    return unit is not None and unit.strip() in ("", "1", "-", "dimensionless")


def unit_text(unit: str | None) -> str:
    """A pint unit string as an engineer writes it: ``kg*m**2`` -> ``kg·m²``.

    >>> unit_text("N*s**2/m**2"), unit_text("m**3/(s*Pa)"), unit_text("N/m**1.5")
    ('N·s²/m²', 'm³/(s·Pa)', 'N/m^1.5')
    >>> unit_text("1"), unit_text(None)
    ('', '')
    """
    if unit is None or is_pure_number(unit):
        return ""
    u = re.sub(r"\*\*(-?\d+)(?![.\d])", lambda m: m.group(1).translate(_SUPERSCRIPT), unit)
    u = u.replace("**", "^")
    return u.replace("*", "·")


def quantity(x, unit: str | None) -> str:
    """``x`` with four significant digits and its unit (nothing for a pure number)."""
    s = number(x)
    u = unit_text(unit)
    return f"{s} {u}" if u and x is not None and not isinstance(x, str) else s


def units(
    specs: Mapping,
    metric_units: Mapping | None = None,
    metrics: Mapping | None = None,
    names: Iterable[str] | None = None,
) -> dict:
    """The ``units`` object of a ``--json`` document.

    Every parameter of ``specs`` (name -> ParamSpec; only those in ``names`` if given)
    gets its SI unit (``"1"`` for a pure number, ``None`` for a choice); then every key
    of ``metrics`` gets its unit from ``metric_units``. A metric without a declared
    unit raises ``KeyError`` (a model must declare them all).
    """
    out: dict = {}
    values = names if isinstance(names, Mapping) else {}
    for k in names if names is not None else specs:
        s = specs[k]
        out[k] = None if s.choices else ("1" if s.dimensionless else s.unit_for(values))
    for k in metrics or {}:
        out[k] = (metric_units or {})[k]
    return out


def changed(params: Mapping, defaults: Mapping) -> list[str]:
    """The parameters whose value differs from the case's (or that the case lacks)."""
    return [k for k, v in params.items() if k not in defaults or defaults[k] != v]


def aligned(rows: Iterable[tuple[str, str]], indent: str = "  ") -> list[str]:
    """``(label, text)`` rows as lines with the texts lined up."""
    rows = list(rows)
    w = max((len(a) for a, _ in rows), default=0)
    return [f"{indent}{a:<{w}}  {b}".rstrip() for a, b in rows]


def input_text(value, unit: str | None) -> str:
    """One input for people: a length under 1 m in mm (as the papers give gaps and
    radii), a whole pure number without decimals (``z = 2``), else :func:`quantity`.

    >>> input_text(5e-4, "m"), input_text(2.0, "1"), input_text(0.42, "1")
    ('0.5000 mm', '2', '0.4200')
    """
    if isinstance(value, str) or value is None:
        return number(value)
    v = float(value)
    if unit == "m" and 0 < abs(v) < 1:
        return quantity(v * 1e3, "mm")
    if is_pure_number(unit) and v.is_integer() and abs(v) < 1e4:
        return str(int(v))
    return quantity(v, unit)


def inputs_block(
    params: Mapping, specs: Mapping, changed_keys: Iterable[str] = (), width: int = 92
) -> list[str]:
    """Every input as ``name = value unit``, several to a line; changed ones marked ``*``.

    In the order of ``specs`` (the model's own order), then any others.
    """
    marks = set(changed_keys)
    order = [k for k in specs if k in params] + [k for k in params if k not in specs]
    cells = []
    for k in order:
        s = specs.get(k)
        text = input_text(params[k], s.unit_for(params) if s is not None else "")
        cells.append(f"{k}{'*' if k in marks else ''} = {text}")
    if not cells:
        return []
    w = max(len(c) for c in cells) + 3
    per = max(1, (width - 2) // w)
    lines = []
    for i in range(0, len(cells), per):
        lines.append("  " + "".join(f"{c:<{w}}" for c in cells[i : i + per]).rstrip())
    return lines


def _inputs_heading(marked: list[str]) -> str:
    if not marked:
        return "inputs (the case's values):"
    return f"inputs (* changed from the case: {', '.join(marked)}):"


# --- brakelab simulate --------------------------------------------------------------------
def metric_rows(
    metrics: Mapping, metric_units: Mapping, undefined: Mapping | None = None
) -> list[tuple[str, str]]:
    """``(label, value with unit)`` of each metric; a dict metric (``Kd``) one row per key;
    a metric the run does not define (``undefined``: {metric: reason}) as ``n/a (reason)``."""
    rows = []
    why = undefined or {}

    def text(k, x, u):
        return f"{MISSING} ({why[k]})" if x is None and k in why else quantity(x, u)

    for k, v in metrics.items():
        u = metric_units.get(k)
        if isinstance(v, Mapping):
            rows += [(f"{k} {sub}", text(k, x, u)) for sub, x in v.items()]
        else:
            rows.append((k, text(k, v, u)))
    return rows


def simulation_text(
    model,
    params: Mapping,
    metrics: Mapping,
    defaults: Mapping,
    t_end: float | None = None,
    undefined: Mapping | None = None,
) -> str:
    """What ``brakelab simulate MODEL`` prints: the model and case, the inputs, the results."""
    marked = changed(params, defaults)
    head = f"{model.name}: {model.summary}"
    case = f"case: {model.case}" if model.case else "case: the model's defaults"
    if t_end is not None:
        case += f"; simulated for at most {quantity(t_end, 's')}"
    lines = [head, case, _inputs_heading(marked)]
    lines += inputs_block(params, model.specs, marked)
    lines.append("results:")
    lines += aligned(metric_rows(metrics, model.metric_units, undefined))
    return "\n".join(lines)


# --- brakelab closed-form -----------------------------------------------------------------
_KEY = re.compile(r"^(?P<name>.*?)\s*\[(?P<unit>[^\]]*)\]$")


def split_key(key: str) -> tuple[str, str]:
    """``"t_B_lifting [s]"`` -> ``("t_B_lifting", "s")``; no brackets: a pure number."""
    m = _KEY.match(key)
    if not m:
        return key, "1"
    u = m.group("unit").strip()
    return m.group("name"), "1" if is_pure_number(u) else u


def closed_form_rows(results: Mapping) -> list[tuple[str, str]]:
    """Result rows; lifting and lowering on one row where they are the same number."""
    rows = []
    pairs = {}
    for key in results:
        name, _ = split_key(key)
        for mode in ("lifting", "lowering"):
            if f"_{mode}" in name:
                pairs.setdefault(name.replace(f"_{mode}", ""), {})[mode] = key
    done = set()
    for key, v in results.items():
        if key in done:
            continue
        name, unit = split_key(key)
        stem = next((s for s, d in pairs.items() if key in d.values()), None)
        if stem is not None and len(pairs[stem]) == 2:
            a, b = results[pairs[stem]["lifting"]], results[pairs[stem]["lowering"]]
            if a == b or (a is not None and b is not None and math.isclose(a, b, rel_tol=1e-12)):
                rows.append((f"{stem} (lifting = lowering)", quantity(a, unit)))
                done.update(pairs[stem].values())
                continue
        rows.append((name, quantity(v, unit)))
    return rows


def closed_form_text(
    case: str, params: Mapping, specs: Mapping, results: Mapping, defaults: Mapping
) -> str:
    """What ``brakelab closed-form`` prints: the case, its inputs, the results."""
    marked = [k for k in changed(params, defaults)]
    lines = [f"closed-form: paper B's Eqs. (3)-(7), (13); case: {case}", _inputs_heading(marked)]
    lines += inputs_block(params, specs, marked)
    rows = closed_form_rows(results)
    if any("lifting = lowering" in a for a, _ in rows):
        tr = params.get("T_R", 0.0)
        note = f"lifting and lowering take the same time: T_R = {quantity(tr, 'N*m')}"
        lines.append(f"results ({note}):")
    else:
        lines.append("results:")
    lines += aligned(rows)
    return "\n".join(lines)


def closed_form_units(params: Mapping, specs: Mapping, results: Mapping) -> dict:
    """``units`` of ``closed-form --json``: each input's and each result's unit."""
    out = units(specs, names=[k for k in params if k in specs])
    for key in results:
        out[key] = split_key(key)[1]
    return out


# --- brakelab models ----------------------------------------------------------------------
def model_text(model, defaults: Mapping | None = None) -> str:
    """One model for ``brakelab models``: summary, case, parameters with defaults, metrics."""
    lines = [f"{model.name}: {model.summary}"]
    if model.case:
        lines.append(f"  defaults: case {model.case}")
    lines.append("  parameters (default value; description):")
    shown = {}
    for s in model.specs.values():
        v = None if defaults is None else defaults.get(s.name)
        shown[s.name] = "-" if v is None else input_text(v, s.unit_for(defaults or {}))
    w = max((len(v) for v in shown.values()), default=0)
    rows = []
    for s in model.specs.values():
        extra = f" (one of {', '.join(map(str, s.choices))})" if s.choices else ""
        rows.append((s.name, f"{shown[s.name]:<{w}}  {s.description}{extra}"))
    lines += aligned(rows, indent="    ")
    if model.metric_units:
        lines.append("  results (unit):")
        cells = [f"{k} [{unit_text(u) or '-'}]" for k, u in model.metric_units.items()]
        for i in range(0, len(cells), 4):
            lines.append("    " + ", ".join(cells[i : i + 4]))
    return "\n".join(lines)


# --- brakelab study -----------------------------------------------------------------------
def study_text(
    doc: Mapping, name: str, where: str, outputs: Iterable[str], input_units: Mapping
) -> str:
    """What ``brakelab study NAME`` prints: the case, the tolerances, each output's spread."""
    u = doc["units"]
    s, sens, most, nom = doc["summary"], doc["sensitivity"], doc["most_influential"], doc["nominal"]
    lines = [
        f"{name}: {doc['n']} samples, seed {doc['seed']}, case {doc['case']}, run {where}",
        "inputs (nominal ± half-width, distribution; sources in the tolerance file):",
    ]
    rows = []
    for t in doc["tolerances"]:
        iu = input_units.get(t["name"])
        rows.append(
            (
                t["name"],
                f"{input_text(t['nominal'], iu)} ± {input_text(t['half_width'], iu)} ({t['dist']})",
            )
        )
    lines += aligned(rows)
    head = ("output", "nominal", "mean", "std", "5 %", "95 %")
    table = []
    for k in outputs:
        ku = u.get(k, "1")
        label = f"{k} [{unit_text(ku)}]" if unit_text(ku) else k
        if s[k].get("n", 0) == 0:
            table.append((label, "no finite values", "", "", "", "", ""))
            continue
        m = most.get(k)
        table.append(
            (
                label,
                number(nom[k]),
                number(s[k]["mean"]),
                number(s[k]["std"]),
                number(s[k]["p05"]),
                number(s[k]["p95"]),
                f"{m} ({sens[k][m]:+.2f})" if m is not None else "none (no variation)",
            )
        )
    w0 = max(len(head[0]), *(len(r[0]) for r in table)) if table else len(head[0])
    lines.append("results:")
    lines.append(
        f"  {head[0]:<{w0}}"
        + "".join(f"{h:>10}" for h in head[1:])
        + "   most influential (rank corr.)"
    )
    for r in table:
        lines.append(f"  {r[0]:<{w0}}" + "".join(f"{c:>10}" for c in r[1:6]) + f"   {r[6]}")
    return "\n".join(lines)
