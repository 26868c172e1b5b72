"""Where claim functions register.

A claim function takes a :class:`Context` and returns a :class:`Result` (when
registered for one ID) or a dict ``{id: Result}`` (when registered for several,
e.g. several numbers from one simulation)::

    @claim("B.text.t_Bu1")
    def _(ctx):
        return Result(reproduced=braking_time(...), note="Eq. (3), lifting")

Status: if the result sets ``status`` it is kept (it must then say why in
``note``); otherwise a ``number`` target passes when the relative error of its scored
quantity (``score`` of the target: the value, or the overshoot ``K_d - 1``) is within
``tolerance``, and a ``range`` target when the value lies inside the range.
"""

from __future__ import annotations

import io
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from brakelab.jsonio import atomic_write_bytes, atomic_write_text

STATUSES = ("pass", "fail", "erratum", "todo")
#: what a claim rests on, from the weakest evidence to the strongest:
#: ``input`` (a value the paper's computation starts from), ``structural`` (true by the
#: model's construction: a model of that form cannot get it wrong), ``fitted`` (a parameter
#: was identified from this claim), ``derived`` (a closed-form consequence of stated data),
#: ``predicted`` (a number the dynamics could have got wrong)
BASES = ("input", "structural", "fitted", "derived", "predicted", None)
#: why a value is out of brakelab's reach (only with status ``fail``):
#: ``bounded`` (no model of the stated class with the stated inputs reaches it; the note
#: gives the bound), ``underdetermined`` (it needs data the paper does not give: which, and
#: what value of it would reach the paper's number), ``model`` (brakelab lacks a feature the
#: paper states: named in the note)
#: ``contract`` is the report's own: the claim broke a rule of the judge
#: (:mod:`brakelab.report.judge`: a passing prediction without a failing null model, a
#: status against its tolerance without a stated rule), named in the note
DIAGNOSES = ("bounded", "underdetermined", "model", "contract")


#: a note longer than this, with no ``detail``, keeps its first two sentences; the rest
#: moves to ``detail`` (shown below the report's table)
NOTE_MAX = 300

_SENTENCE_END = re.compile(
    r"(?<![A-Z][a-z])(?<!\b[a-z])(?<!e\.g)(?<!i\.e)(?<!\bvs)"
    r"(?<!\bref)(?<!\bNo)[.!?](?=\s+[A-Z])"
)


def sentences(text: str, n: int = 1) -> tuple[str, str]:
    """``text`` split after its ``n``-th sentence (a '.', '!' or '?' before a capital
    letter, not an abbreviation such as 'Eq.' or 'e.g.'): ``(head, rest)``."""
    pos = 0
    for _ in range(n):
        m = _SENTENCE_END.search(text, pos)
        if m is None:
            return text, ""
        pos = m.end()
    return text[:pos], text[pos:].strip()


@dataclass
class Result:
    """What a claim function found.

    Attributes
    ----------
    reproduced : float, str, list or None
        The computed value (in the target's unit), or for symbolic claims the
        derived relation as text (``sympy.sstr``).
    status : str or None
        ``pass``/``fail``/``erratum``; ``None`` lets the report decide by tolerance.
        ``erratum`` only where the paper contradicts itself: ``quotes`` then holds
        the two printed statements.
    note : str
        One or two sentences: what was computed and the verdict (the report's table
        shows the first sentence).
    basis : str or None
        One of :data:`BASES`.
    figures : list of str
        Files written for this claim, relative to the report folder.
    rel_error : float or None
        Set only where the report cannot compute it (it does for numbers).
    diagnosis : str or None
        One of :data:`DIAGNOSES`, kept when the claim fails.
    quotes : list of str
        The paper's own printed statements an ``erratum`` rests on (exactly two).
    readings : list of dict
        Where the text allows several readings with no free parameter:
        ``{"name", "value"}`` each (the report adds ``rel_error``); the primary one,
        chosen by ``criterion`` before any comparison with the paper, is ``reproduced``.
        A reading may name its open choices, ``{"name", "value", "choices": {"model":
        ..., "contact_stiffness": ..., "t_B_start": ...}}`` (the vocabulary of
        ``[judge.readings.values]`` in ``data/targets.toml``): then every reading names
        them, the primary one is the reading whose every choice is primary by the one
        criterion of ``[judge.readings]`` (:func:`brakelab.report.judge.primary_reading`;
        the claim does not pick it), ``criterion`` is that criterion and ``reproduced``
        (if not given) the primary value. A reading may say whether its parameter set is
        plausible (``plausible``) and, for a claim that states its own criterion (a curve,
        a direction), whether that criterion holds under it (``passes``; the reading
        matrix's within-tolerance column).
    criterion : str
        How the primary reading was chosen (it may not look at the paper's value).
    null : dict or None
        The null model of a ``predicted`` claim: ``{"name", "value"}`` (and ``"passes"``
        where the report cannot judge the value by the target's tolerance), the simplest
        model without the effect the claim is about. A prediction that passes must name
        one that fails (:func:`brakelab.report.judge.check`).
    detail : str
        The derivation, the checks and the observations behind the note (shown below
        the table).
    latex : str
        The reproduced relation as LaTeX (symbolic claims), rendered as math.
    extra : dict
        Further numbers the claim reports on its own (name -> value), e.g. a decay rate.
    """

    reproduced: object = None
    status: str | None = None
    note: str = ""
    basis: str | None = None
    figures: list = field(default_factory=list)
    rel_error: float | None = None
    diagnosis: str | None = None
    quotes: list = field(default_factory=list)
    readings: list = field(default_factory=list)
    criterion: str = ""
    detail: str = ""
    latex: str = ""
    extra: dict = field(default_factory=dict)
    null: dict | None = None

    def __post_init__(self):
        if self.status not in (*STATUSES, None):
            raise ValueError(f"unknown status {self.status!r}")
        if self.basis not in BASES:
            raise ValueError(f"unknown basis {self.basis!r}")
        if self.diagnosis not in (*DIAGNOSES, None):
            raise ValueError(f"unknown diagnosis {self.diagnosis!r}")
        if self.status == "erratum" and len(self.quotes) != 2:
            raise ValueError("an erratum quotes the paper's two contradicting statements")
        if self.null is not None and not ({"name", "value"} <= set(self.null)):
            raise ValueError("a null model names itself and its value: {'name', 'value'}")
        if any("choices" in rd for rd in self.readings):
            self._primary_by_choices()
        if self.readings and not self.criterion:
            raise ValueError("readings side by side need the criterion of the primary one")
        if len(self.note) > NOTE_MAX and not self.detail:
            self.note, self.detail = sentences(self.note, 2)

    def _primary_by_choices(self):
        from brakelab.report import judge

        i = judge.primary_reading(self.readings)
        for j, rd in enumerate(self.readings):
            if "primary" in rd and bool(rd["primary"]) != (i == j):
                raise ValueError(
                    f"reading {rd['name']!r}: primary is the criterion's to say, not the claim's"
                )
        self.readings = [dict(rd, primary=(i == j)) for j, rd in enumerate(self.readings)]
        value = self.readings[i]["value"]
        if self.reproduced is None:
            self.reproduced = value
        elif self.reproduced != value:
            raise ValueError(
                f"reproduced {self.reproduced!r} is not the primary reading's value {value!r}"
            )
        crit = judge.reading_criterion()
        if self.criterion and self.criterion != crit:
            raise ValueError(
                "readings with choices take the one criterion of [judge.readings], not their own"
            )
        self.criterion = crit


@dataclass
class Context:
    """Where a claim function may write figures and tables."""

    out: Path
    formats: tuple = ("png", "svg")
    #: the files written so far, relative to ``out`` (kept with the claim's result)
    written: list = field(default_factory=list)

    def figure(self, name: str, fig) -> list[str]:
        """Save a matplotlib figure as ``figures/NAME.{png,svg}``; return the paths."""
        import matplotlib.pyplot as plt

        d = self.out / "figures"
        d.mkdir(parents=True, exist_ok=True)
        paths = []
        try:
            from brakelab.plots.render import render

            files = render(
                fig, [(ext, dict(dpi=110, metadata=_metadata(ext))) for ext in self.formats]
            )
            for ext, data in zip(self.formats, files, strict=True):
                atomic_write_bytes(d / f"{name}.{ext}", data)
                paths.append(f"figures/{name}.{ext}")
                self.written.append(f"figures/{name}.{ext}")
        finally:
            plt.close(fig)
        return paths

    def table(self, name: str, header, rows) -> str:
        """Write ``tables/NAME.csv``; return its path."""
        import csv

        d = self.out / "tables"
        d.mkdir(parents=True, exist_ok=True)
        f = io.StringIO(newline="")
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
        atomic_write_text(d / f"{name}.csv", f.getvalue())
        self.written.append(f"tables/{name}.csv")
        return f"tables/{name}.csv"


def _metadata(ext):
    # no dates or versions in the files: the same inputs give the same bytes
    if ext == "svg":
        return {"Date": None, "Creator": None}
    if ext == "png":
        return {"Software": None}
    return None


_CLAIMS: dict[str, tuple[tuple[str, ...], Callable]] = {}


def claim(*ids: str):
    """Register the decorated function as the claim function of ``ids``."""

    def deco(func):
        for i in ids:
            if i in _CLAIMS:
                raise ValueError(f"claim {i} registered twice")
            _CLAIMS[i] = (ids, func)
        return func

    return deco


def registered() -> dict[str, tuple[tuple[str, ...], Callable]]:
    """All registered claims (importing every module of :mod:`brakelab.report.claims`)."""
    import importlib
    import pkgutil

    from brakelab.report import claims

    for m in pkgutil.iter_modules(claims.__path__):
        importlib.import_module(f"{claims.__name__}.{m.name}")
    return dict(_CLAIMS)
