"""Equations typeset for a reader: the paper's symbols, long sums wrapped over lines.

:func:`latex` prints an expression with each registered symbol's LaTeX
(:mod:`brakelab.symbolic.notation`: ``v_eps`` as :math:`v_\\varepsilon`, ``theta_1`` as
:math:`\\theta_1`); :func:`aligned` writes ``lhs = rhs`` as an ``aligned`` block whose
terms are wrapped a few to a line, so a notebook or the book shows it without a
sideways scroll.
"""

from __future__ import annotations

import sympy as sp

from brakelab.symbolic.notation import entries

#: a code name's ending and the LaTeX it stands for where sympy would print it as letters
_GREEK_ENDINGS = {"_eps": r"_\varepsilon"}


def symbol_names(expr) -> dict:
    """``{symbol: LaTeX}`` for the free symbols of ``expr`` (registry first)."""
    known = {e.name: e.latex for e in entries()}
    out = {}
    for s in getattr(expr, "free_symbols", ()):
        name = s.name
        tex = known.get(name)
        for end, greek in _GREEK_ENDINGS.items():
            if name.endswith(end):
                tex = sp.latex(sp.Symbol(name[: -len(end)])) + greek
        if tex:
            out[s] = tex
    return out


def latex(expr, **kw) -> str:
    """``sp.latex(expr)`` with the paper's symbols (see the module docstring)."""
    return sp.latex(expr, symbol_names=symbol_names(expr), **kw)


def aligned(lhs, rhs, per_line: int = 2) -> str:
    """``lhs = rhs`` as ``\\begin{aligned}...\\end{aligned}``: the terms of ``rhs`` (a
    sum) ``per_line`` to a line, each later line starting with its sign."""
    rhs = sp.sympify(rhs)
    terms = list(sp.Add.make_args(rhs)) if isinstance(rhs, sp.Add) else [rhs]
    both = sp.Tuple(sp.sympify(lhs), rhs)
    names = symbol_names(both)

    def tex(x):
        return sp.latex(x, symbol_names=names)

    lines, cur = [], ""
    for k, t in enumerate(terms):
        neg = t.could_extract_minus_sign()
        body = tex(-t if neg else t)
        sign = "-" if neg else ("+" if k else "")
        cur += f" {sign} {body}" if cur or sign else body
        if (k + 1) % per_line == 0 and k + 1 < len(terms):
            lines.append(cur)
            cur = ""
    lines.append(cur)
    head = f"{tex(sp.sympify(lhs))} &= {lines[0].strip()}"
    rest = [rf"&\quad {ln.strip()}" for ln in lines[1:]]
    return r"\begin{aligned}" + r" \\ ".join([head, *rest]) + r"\end{aligned}"
