"""One pint unit registry for all of brakelab, and the one checked unit conversion.

Units in data files and on the command line are parsed here and converted to SI
base units (kg, m, s, N, N*m, Pa, rad/s). ``kgf`` (kilogram-force) is known to
pint, so Table 1's ``kgf/cm**2`` converts exactly (1 kgf = 9.80665 N).

:func:`to_unit` is stricter than pint about angles, which pint counts as
dimensionless:

- a unit holding an angle (``rad``, ``deg``, ``rpm``, ``turn``) is refused for a
  quantity without one (``mu = 0.3 rad``, ``J = 1 kg*m**2*rad``);
- for an angular quantity (``rad/s``, ``rad``) the radian may be left out (paper B
  writes omega in ``1/s``), and a hertz is a cycle per second: ``10 Hz`` is
  ``2 pi 10 = 62.83 rad/s`` (pint alone would read 10 rad/s);
- a unit text holding a number other than 1 (``2 m``, ``1e3``), a chained or large
  power (``m**2**9``, ``m**400``) or a text longer than 80 characters is refused.
"""

from __future__ import annotations

import functools
import math
import re

import pint

from brakelab.cachedir import cache_dir
from brakelab.errors import BrakelabError


class UnitError(BrakelabError, ValueError):
    """A unit text that cannot be read, or that does not fit the quantity. ``str`` is the
    reason, to be put after the parameter's name and value."""


@functools.cache
def registry() -> pint.UnitRegistry:
    """The shared :class:`pint.UnitRegistry` (created on first use). pint keeps its
    parsed unit definitions under ``$BRAKELAB_CACHE/pint`` (pint's own cache, keyed by
    the definition files' content): a warm process loads them instead of parsing."""
    d = cache_dir()
    kw = {"cache_folder": d / "pint"} if d is not None else {}
    try:
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True, **kw)
    except OSError:      # a cache folder that cannot be written: parse the definitions
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.formatter.default_format = "~P"
    return ureg


def quantity(value, unit: str):
    """``value`` in ``unit`` as a pint quantity (``unit`` may be ``""`` or ``"1"``)."""
    ureg = registry()
    return ureg.Quantity(value, unit if unit not in ("", None) else "dimensionless")


def parse_unit(unit: str):
    """Parse a unit string; raises :class:`pint.errors.UndefinedUnitError` if unknown."""
    return registry().Unit(unit if unit not in ("", None) else "dimensionless")


_POWER = re.compile(r"(\*\*|\^)\s*[-+(]*\s*(\d{3,}|\d*\.\d*e|\d+e)")
_CHAINED = re.compile(r"(\*\*|\^)[^*/^]*(\*\*|\^)")
MAX_UNIT_CHARS = 80
#: a unit is letters, digits, blanks and * / ^ ( ) . + - % ° ·; pint would skip a
#: comment (``# ...``) or a stray ``;`` silently
_FORBIDDEN = re.compile(r"[^\w\s*/^().+\-%°·]")


def _parse(unit: str):
    """``unit`` as a pint quantity of magnitude 1, or :class:`UnitError`."""
    if not isinstance(unit, str):
        raise UnitError(f"the unit must be text, got {type(unit).__name__} {unit!r}")
    s = unit.strip()
    if s in ("", "1", "-", "dimensionless"):
        return registry().Quantity(1.0, "dimensionless")
    if len(s) > MAX_UNIT_CHARS:
        raise UnitError(f"a unit of {len(s)} characters cannot be read "
                        f"(at most {MAX_UNIT_CHARS})")
    bad = _FORBIDDEN.search(s)
    if bad:
        raise UnitError(f"unit '{s}': the character {bad.group()!r} has no place in a unit")
    if _POWER.search(s) or _CHAINED.search(s):
        raise UnitError(f"unit '{s}': powers must be small integers, not chained")
    try:
        q = registry().parse_expression(s)
    except pint.errors.UndefinedUnitError as e:
        raise UnitError(f"unknown unit '{s}' ({' '.join(str(e).split())})") from None
    except Exception:     # pint's parser raises TokenError, ZeroDivisionError, SyntaxError...
        raise UnitError(f"unit '{s}' cannot be read (check brackets and operators)") from None
    if not isinstance(q, pint.Quantity):
        q = registry().Quantity(q, "dimensionless")
    m = q.magnitude
    if not (isinstance(m, int | float) and math.isfinite(m) and math.isclose(m, 1.0)):
        raise UnitError(f"unit '{s}' holds a number ({m:g}); write the number before it")
    return q


def _angles(q) -> int:
    """Exponent of the radian in ``q``'s root units (deg, rpm, turn count as angles)."""
    root = q.to_root_units()
    return int(round(dict(root.units._units).get("radian", 0)))


def _hertz(q) -> int:
    return int(round(sum(e for n, e in q.units._units.items() if n.endswith("hertz"))))


def to_unit(value: float, unit: str | None, target: str) -> float:
    """``value`` given in ``unit`` as a plain float in ``target`` (SI), or UnitError.

    >>> to_unit(0.75, "mm", "m")
    0.00075
    >>> round(to_unit(10, "Hz", "rad/s"), 4)
    62.8319
    >>> to_unit(73.3, "1/s", "rad/s")
    73.3
    >>> to_unit(0.3, "rad", "1")
    Traceback (most recent call last):
    ...
    brakelab.units.UnitError: unit 'rad' is an angle; this quantity has none (expected 1)
    """
    q = _parse(unit or "")
    t = _parse(target)
    a_t = _angles(t)
    factor = 1.0
    a_g = _angles(q)
    named = a_g != 0 or _hertz(q) != 0      # the unit names an angle (rad, deg, Hz, rpm)
    if a_t != 0:
        hz = _hertz(q)
        a_g += hz
        factor = (2 * math.pi) ** hz         # a hertz is one cycle (2 pi rad) per second
    if a_g != a_t and (a_g != 0 or (named and a_t != 0)):
        shown = unit.strip()
        what = ("is an angle" if a_g > 0 else "holds an inverse angle" if a_g < 0
                else "mixes angle units")
        has = "this quantity has none" if a_t == 0 else f"this quantity has rad**{a_t}"
        raise UnitError(f"unit '{shown}' {what}; {has} (expected {target})")
    try:
        out = (registry().Quantity(float(value), q.units) * factor).to(t.units).magnitude
    except pint.errors.DimensionalityError:
        dim = t.dimensionality
        raise UnitError(f"wrong dimension: expected {dim} (e.g. {target})") from None
    except (OverflowError, ValueError, TypeError):
        raise UnitError(f"the value cannot be converted to {target}") from None
    return float(out)


def si_value(value: float, unit: str, si_unit: str) -> float:
    """``value`` given in ``unit`` as a plain float in ``si_unit``.

    >>> si_value(0.75, "mm", "m")
    0.00075
    >>> round(si_value(1.555, "kgf/cm**2", "Pa"), 1)
    152493.4
    """
    return to_unit(value, unit, si_unit)
