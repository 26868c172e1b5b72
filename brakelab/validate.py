"""Validation by physics: what a parameter set must satisfy beyond each value's range.

Each model declares its own check
(:attr:`brakelab.numeric.protocol.Model.check_physics`, and
:func:`brakelab.numeric.closed_form_case.check` for ``brakelab closed-form``), built
from the helpers here; this module knows no model. :func:`check` runs a model's check
and turns a parameter set without a static state into a
:class:`~brakelab.errors.ParameterError`. Shared by ``brakelab simulate``,
``brakelab closed-form``, ``brakelab check-params`` and the notebooks'
:func:`brakelab.classroom.check_file`: the error names one parameter the user gave,
its value and unit, and what is allowed given the others:

- geometry: R_i < R_o (friction radii), R_o <= D_disc / 2 (the pads on the disc);
- inertia: J_drum <= J, J_disc <= J (the rotor is part of the reduced inertia);
- counts: z (friction pairs) and n_p (rollers per pump) are whole numbers;
- a brake that can act (the models' own checks): omega above the sticking speed
  v_eps / R, a spring that presses both shoes onto the drum, a pad contact that can
  hold the static force within the pad lever, paper A's Eq. (3) pump mass within
  m2's range.

Whether a brake stops within the time budget is checked by
:mod:`brakelab.numeric.budget` when the run starts.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from brakelab.errors import BrakelabError, ParameterError


def given(p, names) -> str:
    """The first of ``names`` the user gave (a file or --set), else the first."""
    src = getattr(p, "sources", {}) or {}
    for n in names:
        if src.get(n) == "set by user":
            return n
    return names[0]


def integer(p, name: str, unit: str = "") -> None:
    """``p[name]`` (if present) must be a whole number."""
    if name in p:
        x = float(p[name])
        if x != round(x):
            raise ParameterError(name, f"{x:g}", unit, "must be a whole number (a count)")


def at_most(p, small: str, big: str, unit: str, what: str) -> None:
    """``p[small] <= p[big]`` (when both are present); ``what`` says why."""
    if small in p and big in p and p[small] > p[big]:
        raise ParameterError(
            small, f"{p[small]:g}", unit, f"must be <= {big} = {p[big]:g} {unit} ({what})"
        )


def radii(p) -> None:
    """R_i < R_o (when both are present), the error on the one the user gave."""
    if "R_o" in p and "R_i" in p and not p["R_i"] < p["R_o"]:
        n = given(p, ("R_i", "R_o"))
        other = "R_o" if n == "R_i" else "R_i"
        rel = "<" if n == "R_i" else ">"
        raise ParameterError(
            n,
            f"{p[n]:g}",
            "m",
            f"must be {rel} {other} = {p[other]:g} m (inner radius below the outer)",
        )


def rotor_inertia(p) -> None:
    """J_drum <= J and J_disc <= J: the rotor is part of the reduced inertia."""
    at_most(p, "J_drum", "J", "kg*m**2", "the drum is part of the reduced inertia")
    at_most(p, "J_disc", "J", "kg*m**2", "the disc is part of the reduced inertia")


def check(model: str, p: Mapping, physics: Callable[[Mapping], None] | None) -> None:
    """Check the parameter set ``p`` (SI) of ``model`` as a whole by the model's own
    ``physics`` (None: nothing beyond the ranges); ParameterError if not."""
    if physics is None:
        return
    try:
        physics(p)
    except BrakelabError:
        raise
    except (ArithmeticError, ValueError) as e:  # a geometry without a static state
        raise ParameterError(
            "parameters",
            "(as given)",
            "",
            f"no static state of the {model} exists for them ({type(e).__name__}: {e})",
        ) from None
