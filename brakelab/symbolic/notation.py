"""The registry of symbols: code name, LaTeX, unit and meaning.

Every symbol of the symbolic layer is made with :func:`symbol`, which records its
unit and meaning. The code name is the paper's symbol in ASCII (``T_B``, ``mu``,
``J_1u``) and sympy prints it as the paper does. The book's notation page and the
docstrings of generated functions read this registry.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Entry:
    name: str
    unit: str
    description: str
    paper: str
    latex: str


_REGISTRY: dict[tuple[str, str], Entry] = {}


def symbol(
    name: str,
    unit: str,
    description: str,
    paper: str = "B",
    latex: str | None = None,
    **assumptions,
) -> sp.Symbol:
    """Make the sympy symbol ``name`` and record its unit and meaning.

    Parameters
    ----------
    name : str
        Code name (the paper's symbol in ASCII).
    unit : str
        SI unit, pint syntax (``"N*m"``, ``"kg*m**2"``, ``"1"`` for none).
    description : str
        Meaning, in the paper's words where possible.
    paper : str
        ``"A"`` or ``"B"`` (or ``"both"``).
    latex : str, optional
        LaTeX, if sympy's default rendering of ``name`` is not the paper's.
    **assumptions
        sympy assumptions (``positive=True``, ...).
    """
    s = sp.Symbol(name, **assumptions)
    e = Entry(name, unit, description, paper, latex or sp.latex(s))
    old = _REGISTRY.get((paper, name))
    if old is not None and old.unit != unit:
        raise ValueError(
            f"symbol {name} of paper {paper} registered twice with units {old.unit} and {unit}"
        )
    _REGISTRY[(paper, name)] = e
    return s


def unit_of(name: str, paper: str | None = None) -> str:
    """The unit of the registered symbol ``name`` (``"?"`` if unknown or ambiguous)."""
    units = {
        e.unit for (p, n), e in _REGISTRY.items() if n == name and (paper is None or p == paper)
    }
    return units.pop() if len(units) == 1 else "?"


def entries(paper: str | None = None) -> list[Entry]:
    """All registered entries (of one paper), sorted by paper then name."""
    return sorted(
        (e for (p, _), e in _REGISTRY.items() if paper is None or p == paper),
        key=lambda e: (e.paper, e.name.lower()),
    )
