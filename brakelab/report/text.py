"""The report's words as Markdown: readable as plain text, safe as Markdown, and in the
book with its formulas typeset.

``report.md`` is read in an editor as often as it is rendered, so nothing is escaped
for Markdown's sake that a reader would trip over (no ``\\(``, no ``<wbr>``):

- a unit written as pint writes it (``kg*m**2``, ``N*m``, ``m/s**2``) reads as a unit
  (``kg·m²``, ``N·m``, ``m/s²``), in the report and the book alike (:func:`units`);
- a word with a ``*`` (``J*omega/t_B``), a ``$``, a ``<`` or a backslash becomes a code span
  (```J*omega/t_B```): Markdown never reads it as emphasis, math or HTML, and a reader
  sees the expression as written;
- ``|`` is escaped in table cells only (``md_text(s, cell=True)``), where a table needs it;
- a sympy matrix in a note (``Matrix([[m1, 0], [0, m2]])``) reads as its rows in
  ``report.md`` and is typeset as a matrix on the book's page.

:func:`flavour` selects the target: ``"text"`` (``report.md``, the default) or
``"book"`` (the book's report page, MyST with dollar math;
:func:`brakelab.book.prepare` writes it from ``report.json``).
"""

from __future__ import annotations

import contextlib
import contextvars
import re

FLAVOURS = ("text", "book")
_FLAVOUR = contextvars.ContextVar("brakelab_report_flavour", default="text")


@contextlib.contextmanager
def flavour(name: str):
    """Render the report's text for ``name`` (:data:`FLAVOURS`) inside the block."""
    if name not in FLAVOURS:
        raise ValueError(f"report flavour {name!r}: one of {', '.join(FLAVOURS)}")
    token = _FLAVOUR.set(name)
    try:
        yield
    finally:
        _FLAVOUR.reset(token)


#: unit symbols a note writes in pint's notation
_ATOM = r"(?:kgf|kg|mm|ms|min|rpm|MPa|kPa|Pa|kN|Hz|rad|m|s|N)"
_POW = r"(?:(?:\*\*|\^)-?\d+)"
#: a product or quotient of units (at least one ``*`` or ``**``), standing alone as a word
_UNIT = re.compile(rf"(?<![\w*/.]){_ATOM}{_POW}?(?:[*/]{_ATOM}{_POW}?)*(?![\w*(])")
_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _unit(m: re.Match) -> str:
    u = m.group(0)
    if "*" not in u and "^" not in u:
        return u
    u = re.sub(r"(?:\*\*|\^)(-?\d+)", lambda p: p.group(1).translate(_SUP), u)
    return u.replace("*", "·")


def units(s: str) -> str:
    """``kg*m**2`` (or ``kg*m^2``) -> ``kg·m²``, ``N*m`` -> ``N·m``, ``m/s**2`` -> ``m/s²``
    where a unit stands as a word; expressions (``J*omega``, ``2*C_T``) are left as they are."""
    return _UNIT.sub(_unit, s)


def _matrix_spans(s: str) -> list[tuple[int, int]]:
    """(start, end) of every ``Matrix([...])`` in ``s`` (brackets balanced)."""
    spans, i = [], 0
    while (i := s.find("Matrix([", i)) >= 0:
        depth, j = 0, i + len("Matrix")
        for j in range(i + len("Matrix"), len(s)):
            depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(s[j], 0)
            if depth == 0:
                break
        else:
            break
        spans.append((i, j + 1))
        i = j + 1
    return spans


def _matrix_rows(m: str) -> str:
    """``Matrix([[m1,  0], [ 0, m2]])`` -> ``[[m1, 0], [0, m2]]`` (spaces normalised)."""
    inner = m[len("Matrix(") : -1]
    inner = re.sub(r"\s*,\s*", ", ", inner)
    return re.sub(r"\[\s+", "[", re.sub(r"\s+\]", "]", inner))


def _matrix_latex(m: str) -> str | None:
    """The LaTeX of a sympy matrix written as text, or None if it does not parse."""
    try:
        import sympy as sp

        expr = sp.sympify(m, locals={"Matrix": sp.Matrix})
        return sp.latex(expr)
    except Exception:  # noqa: BLE001 - any parse failure: shown as text instead
        return None


def _code(tok: str) -> str:
    tick = "``" if "`" in tok else "`"
    pad = " " if tok.startswith("`") or tok.endswith("`") else ""
    return f"{tick}{pad}{tok}{pad}{tick}"


_RISKY = re.compile(r"[*$\\`]|<[A-Za-z/!?]")


def _word(w: str) -> str:
    """A word as Markdown: a code span if Markdown could read it as markup."""
    if not _RISKY.search(w):
        return w
    lead = re.match(r"^[(\[\"']*", w).group(0)
    trail = re.search(r"[)\]\"',.;:!?]*$", w[len(lead) :]).group(0)
    core = w[len(lead) : len(w) - len(trail)]
    # keep brackets that belong to the expression inside the span
    while trail.startswith((")", "]")) and core.count("(") + core.count("[") > core.count(
        ")"
    ) + core.count("]"):
        core, trail = core + trail[0], trail[1:]
    while lead.endswith(("(", "[")) and core.count(")") + core.count("]") > core.count(
        "("
    ) + core.count("["):
        core, lead = lead[-1] + core, lead[:-1]
    if not core:
        return w
    return lead + _code(core) + trail


def _balance(w: str) -> int:
    return w.count("(") + w.count("[") - w.count(")") - w.count("]")


def _plain(s: str) -> str:
    """Words as Markdown; a risky word that opens a bracket takes the words up to its
    closing one into the same code span (``J*omega/(T_B + T_R*s)`` is one span)."""
    words, out, i = s.split(" "), [], 0
    while i < len(words):
        j, chunk = i, words[i]
        if _RISKY.search(chunk) and _balance(chunk) > 0:
            k, depth = i, _balance(chunk)
            while depth > 0 and k + 1 < len(words) and k - i < 12:
                k += 1
                depth += _balance(words[k])
            if depth <= 0:
                j, chunk = k, " ".join(words[i : k + 1])
        out.append(_word(chunk))
        i = j + 1
    return " ".join(out)


def md_text(s, cell: bool = True) -> str:
    """Plain text as Markdown that reads as it is written (see the module): units as
    units, expressions as code spans, a sympy matrix as rows (``"text"``) or typeset
    (``"book"``), ``|`` escaped where ``cell`` (a table cell) needs it.

    >>> md_text("J*omega/t_B with J in kg*m**2")
    '`J*omega/t_B` with J in kg·m²'
    """
    s = units(str(s).replace("\n", " "))
    out, at = [], 0
    for a, b in _matrix_spans(s):
        out.append(_plain(s[at:a]))
        m = s[a:b]
        tex = _matrix_latex(m) if _FLAVOUR.get() == "book" else None
        out.append(f"${tex}$" if tex else _code(_matrix_rows(m)))
        at = b
    out.append(_plain(s[at:]))
    text = "".join(out)
    return text.replace("|", "\\|") if cell else text


def table_note(s: str, n: int) -> str:
    """A note's first sentence for a table cell: a matrix is left to the claim's details
    ("matrix below"), the text cut at a word before ``n`` characters with "…"."""
    s = units(str(s).replace("\n", " "))
    for a, b in reversed(_matrix_spans(s)):
        s = s[:a] + "[matrix below]" + s[b:]
    if len(s) > n:
        cut = s.rfind(" ", 0, n - 1)
        s = s[: cut if cut > n // 2 else n - 1].rstrip(" ,;:") + "…"
    return md_text(s)
