"""Parameter specifications, unit-checked loading and ``NAME=VALUE`` parsing.

A parameter file is TOML. Each parameter is either an inline table with its unit
and source, or a string holding a number and a unit::

    [inputs]
    J     = { value = 1.245, unit = "kg*m**2", source = "paper B, sec. 4.1" }
    omega = "73.3 1/s"
    mu    = 0.33            # a bare number is allowed for dimensionless values only

Loading converts every value to SI with pint, and checks the dimension, the range
and that no key is unknown. Problems raise :class:`~brakelab.errors.ParameterError`
or :class:`~brakelab.errors.DataFileError` with one line naming the parameter, the
value, the unit and what is allowed.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

from brakelab.errors import DataFileError, ParameterError
from brakelab.units import UnitError, to_unit


@dataclass(frozen=True)
class ParamSpec:
    """What one parameter may be.

    Parameters
    ----------
    name : str
        Code name, the paper's symbol in ASCII (``J``, ``mu``, ``R_o``, ``C_T``).
    unit : str
        SI unit the numeric layer works in (``"kg*m**2"``, ``"m"``, ``"1"``).
    lo, hi : float
        Allowed range in ``unit``; ``lo_open``/``hi_open`` make an end exclusive.
    description : str
        One line, with the paper's meaning.
    latex : str
        The symbol as the paper prints it, for the notation page.
    choices : tuple, optional
        For a discrete parameter (e.g. ``mode``), the allowed values; then the
        value is kept as given (a string) and ``unit``/range are not used.
    unit_follows : tuple, optional
        ``(other, template)``: the unit depends on the value of parameter ``other``
        (the contact stiffness k of F = k p**n is in ``N/m**n``: ``("n", "N/m**{}")``);
        ``unit`` is the one at ``other``'s usual value. See :meth:`unit_for`.
    """

    name: str
    unit: str
    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    hi_open: bool = False
    description: str = ""
    latex: str = ""
    choices: tuple = ()
    unit_follows: tuple = ()

    def unit_for(self, values: Mapping) -> str:
        """The unit at the parameter values ``values`` (``N/m**1`` for k with n = 1)."""
        if self.unit_follows and self.unit_follows[0] in values:
            x = values[self.unit_follows[0]]
            if isinstance(x, int | float) and math.isfinite(x):
                return self.unit_follows[1].format(f"{x:g}")
        return self.unit

    @property
    def floor(self) -> float:
        """The smallest value accepted above an open lower end at 0: ``FLOOR`` times the
        range's upper end (a smaller positive value is a slip, a zero or a wrong unit,
        and would divide by almost zero; e.g. ``m2 = 1e-300 kg``); else ``lo``."""
        if self.lo == 0 and self.lo_open and math.isfinite(self.hi) and self.hi > 0:
            return FLOOR * self.hi
        return self.lo

    @property
    def dimensionless(self) -> bool:
        return self.unit in ("", "1", "dimensionless")

    def allowed(self) -> str:
        """The allowed range as text, e.g. ``"0 < mu <= 1"``."""
        if self.choices:
            return "one of " + ", ".join(map(str, self.choices))
        u = "" if self.dimensionless else f" {self.unit}"
        parts = []
        if self.lo > -math.inf:
            parts.append(f"{_fmt(self.lo)} {'<' if self.lo_open else '<='} ")
        parts.append(self.name)
        if self.hi < math.inf:
            parts.append(f" {'<' if self.hi_open else '<='} {_fmt(self.hi)}")
        return "must be " + "".join(parts) + u if len(parts) > 1 else f"any value{u}"

    def check(self, value_si, given=None, given_unit=None, where=""):
        """Return ``value_si`` if inside the range, else raise ParameterError."""
        if self.choices:
            if value_si not in self.choices:
                raise ParameterError(self.name, value_si, "", self.allowed(), where)
            return value_si
        try:
            v = float(value_si)
        except (OverflowError, TypeError, ValueError):
            raise ParameterError(
                self.name,
                value_si,
                given_unit or self.unit,
                "must be a finite number; " + self.allowed(),
                where,
            ) from None
        ok = math.isfinite(v)
        ok = ok and (v > self.lo if self.lo_open else v >= self.lo)
        ok = ok and (v < self.hi if self.hi_open else v <= self.hi)
        allowed = self.allowed()
        if ok and v < self.floor:
            ok = False
            u = "" if self.dimensionless else f" {self.unit}"
            allowed += (
                f", and not below {self.floor:g}{u} (a smaller value would divide "
                "by almost zero: a zero or a wrong unit?)"
            )
        if not ok:
            shown = given if given is not None else v
            shown = f"{shown:.12g}" if isinstance(shown, float) else shown
            raise ParameterError(self.name, shown, given_unit or self.unit, allowed, where)
        return v


#: a positive value below FLOOR times the range's upper end is refused (ParamSpec.floor)
FLOOR = 1e-9

#: the largest parameter or tolerance file read [bytes]; TOML nested deeper than this
#: many levels is refused (tomllib would recurse until Python's limit)
MAX_FILE_BYTES = 1_000_000
MAX_DEPTH = 20


def option_type(
    flag: str,
    kind=float,
    lo: float = -math.inf,
    hi: float = math.inf,
    unit: str = "",
    lo_open: bool = False,
):
    """An argparse ``type=`` for a numeric option: the value and its allowed range in the
    one-line message (``argument --port: --port = 70000 is not allowed: ...``).

    >>> option_type("--port", int, 1, 65535)("8888")
    8888
    """
    import argparse

    u = f" {unit}" if unit else ""
    what = "a whole number" if kind is int else "a number"
    if kind is int:  # whole numbers printed whole (not 9.22337e+18)
        allowed = (
            f"must be {lo:d} {'<' if lo_open else '<='} {flag}"
            + (f" <= {hi:d}" if hi < math.inf else "")
            + u
        )
    else:
        allowed = ParamSpec(flag, unit, lo, hi, lo_open=lo_open).allowed()

    def parse(text: str):
        try:
            x = kind(text)
        except (ValueError, OverflowError):
            raise argparse.ArgumentTypeError(
                f"{flag} = {text!r}{u} is not allowed: must be {what}; {allowed}"
            ) from None
        ok = math.isfinite(x) and (x > lo if lo_open else x >= lo) and x <= hi
        if not ok:
            raise argparse.ArgumentTypeError(f"{flag} = {text}{u} is not allowed: {allowed}")
        return x

    parse.__name__ = flag.lstrip("-").replace("-", "_")
    return parse


def _fmt(x: float) -> str:
    return f"{x:g}"


@dataclass
class Params(Mapping):
    """Checked parameter values in SI units, with where each came from.

    Behaves as a read-only mapping ``name -> float`` (SI).
    """

    values: dict = field(default_factory=dict)
    sources: dict = field(default_factory=dict)
    given: dict = field(default_factory=dict)

    def __getitem__(self, k):
        return self.values[k]

    def __iter__(self):
        return iter(self.values)

    def __len__(self):
        return len(self.values)

    def __getattr__(self, k):
        try:
            return self.__dict__["values"][k]
        except KeyError:
            raise AttributeError(k) from None

    def replace(self, **changes) -> Params:
        """A copy with some values changed (SI floats), sources marked ``user``."""
        v = dict(self.values)
        s = dict(self.sources)
        g = dict(self.given)
        for k, x in changes.items():
            v[k] = x
            s[k] = "set by user"
            g[k] = x
        return Params(v, s, g)


def convert(spec: ParamSpec, value, unit: str | None, where: str = ""):
    """Convert ``value`` given in ``unit`` to ``spec.unit`` and check it.

    ``unit=None`` means the value came without a unit: allowed only for a
    dimensionless parameter (or a parameter with ``choices``). The conversion is
    :func:`brakelab.units.to_unit` (angles and hertz handled strictly).
    """
    if spec.choices:
        return spec.check(value, where=where)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ParameterError(spec.name, repr(value), unit or "", "must be a number", where)
    if isinstance(value, int):
        try:
            float(value)
        except OverflowError:
            raise ParameterError(
                spec.name, value, unit or spec.unit, "too large a number; " + spec.allowed(), where
            ) from None
    if unit is not None and not isinstance(unit, str):
        raise ParameterError(
            spec.name, value, repr(unit), f'the unit must be text such as "{spec.unit}"', where
        )
    if unit is None or unit.strip() == "":
        if not spec.dimensionless:
            raise ParameterError(
                spec.name,
                value,
                "(no unit)",
                f'a value in {spec.unit} needs its unit, e.g. "{value} {spec.unit}"',
                where,
            )
        unit = "dimensionless"
    target = spec.unit if not spec.dimensionless else "dimensionless"
    try:
        v = to_unit(value, unit, target)
    except UnitError as e:
        raise ParameterError(
            spec.name,
            value,
            unit,
            f"{e}; expected a unit of {spec.unit}" if "expected" not in str(e) else str(e),
            where,
        ) from None
    return spec.check(v, given=value, given_unit=unit, where=where)


def parse_quantity_string(text: str):
    """Split ``"1.245 kg*m**2"`` into ``(1.245, "kg*m**2")``; ``"0.33"`` -> ``(0.33, None)``.

    >>> parse_quantity_string("0.75 mm")
    (0.75, 'mm')
    >>> parse_quantity_string("73.3")
    (73.3, None)
    """
    s = text.strip()
    num, _, unit = s.partition(" ")
    # allow "0.75mm": split at the first letter that cannot belong to a number
    if not unit:
        for i, ch in enumerate(s):
            if ch.isalpha() and ch not in "eE" or ch in "/*%":
                num, unit = s[:i], s[i:]
                break
            if ch in "eE" and i + 1 < len(s) and not (s[i + 1].isdigit() or s[i + 1] in "+-"):
                num, unit = s[:i], s[i:]
                break
    try:
        return float(num), (unit.strip() or None)
    except ValueError:
        return text, None


def read_value(spec: ParamSpec, raw, where: str):
    """A raw TOML value (number, string, or ``{value, unit, source}``) -> (SI, source)."""
    source = ""
    if isinstance(raw, dict):
        extra = set(raw) - {"value", "unit", "source", "note"}
        if "value" not in raw or extra:
            raise DataFileError(
                f"{where}: parameter {spec.name} must be a table with keys value, unit, "
                f"source (and optionally note); got keys {sorted(raw)}"
            )
        source = str(raw.get("source", ""))
        value, unit = raw["value"], raw.get("unit")
        if spec.choices:
            return spec.check(value, where=where), source
    elif isinstance(raw, str) and not spec.choices:
        value, unit = parse_quantity_string(raw)
        if isinstance(value, str):
            raise ParameterError(spec.name, repr(raw), "", "must be a number with its unit", where)
    else:
        value, unit = raw, None
    return convert(spec, value, unit, where), source


def load_table(
    table: Mapping, specs: Mapping[str, ParamSpec], where: str, required: Iterable[str] = ()
) -> Params:
    """Check one TOML table of parameters against ``specs``."""
    if not isinstance(table, Mapping):
        raise DataFileError(f"{where}: expected a table of parameters")
    out = Params()
    for key, raw in table.items():
        if key in ("description", "source", "note"):
            continue
        if key not in specs:
            raise DataFileError(
                f"{where}: unknown parameter '{key}'; allowed: {', '.join(sorted(specs))}"
            )
        spec = specs[key]
        v, src = read_value(spec, raw, f"{where}, key {key}")
        out.values[key] = v
        out.sources[key] = src
        out.given[key] = raw
    missing = [k for k in required if k not in out.values]
    if missing:
        raise DataFileError(f"{where}: missing parameter(s) {', '.join(missing)}")
    return out


def read_toml(path: str | Path, what: str = "parameter file") -> dict:
    """Read a TOML file; every problem raises DataFileError (one line, with the path).

    Refused: a missing file, a folder or special file (``/dev/zero``), more than
    :data:`MAX_FILE_BYTES`, text that is not UTF-8 (latin-1, UTF-16, binary), TOML
    that does not parse (with its position), nesting deeper than :data:`MAX_DEPTH`.
    """
    p = Path(path)
    if str(path).strip() == "":
        raise DataFileError(f"{what}: an empty path is not allowed")
    try:
        if not p.exists():
            _refuse_link(p, what)
            raise DataFileError(f"{what} {p} does not exist")
        if not p.is_file():
            raise DataFileError(f"{what} {p} is not a regular file")
        with p.open("rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise DataFileError(f"{what} {p} cannot be read: {e.strerror or e}") from None
    except ValueError as e:  # a path with a NUL character
        raise DataFileError(f"{what} {str(path)[:80]!r} is not a usable path ({e})") from None
    if len(data) > MAX_FILE_BYTES:
        raise DataFileError(
            f"{what} {p} is larger than {MAX_FILE_BYTES // 1000} kB; "
            "a parameter file is a few lines of TOML"
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise DataFileError(
            f"{what} {p} is not UTF-8 text (byte {e.start}: "
            f"{data[e.start : e.start + 1]!r}); save it as UTF-8"
        ) from None
    if text.startswith("\ufeff"):
        text = text[1:]  # a byte-order mark some editors write
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise DataFileError(f"{what} {p} is not valid TOML: {e}") from None
    except RecursionError:
        raise DataFileError(
            f"{what} {p}: arrays or tables nested too deeply (at most {MAX_DEPTH} levels)"
        ) from None
    if _depth(raw) > MAX_DEPTH:
        raise DataFileError(
            f"{what} {p}: arrays or tables nested too deeply (at most {MAX_DEPTH} levels)"
        )
    return raw


def _refuse_link(p: Path, what: str) -> None:
    """A path that does not resolve because of a symbolic link: a loop, or a link whose
    target is missing, named as such (DataFileError); else nothing."""
    import errno
    import os

    try:
        os.stat(p)
    except OSError as e:
        if e.errno == errno.ELOOP:
            raise DataFileError(
                f"{what} {p} is a loop of symbolic links (it points back "
                "to itself); give the file itself"
            ) from None
    if p.is_symlink():
        raise DataFileError(
            f"{what} {p} is a symbolic link to {os.readlink(p)}, which does not exist"
        )


def _depth(x, level: int = 0) -> int:
    if level > MAX_DEPTH:
        return level
    if isinstance(x, dict):
        return max((_depth(v, level + 1) for v in x.values()), default=level + 1)
    if isinstance(x, list):
        return max((_depth(v, level + 1) for v in x), default=level + 1)
    return level


def parameter_table(raw: Mapping, path) -> Mapping:
    """The ``[parameters]`` table of a parameter file read by :func:`read_toml` (or the
    top level if it has none); DataFileError for any other structure."""
    if "parameters" not in raw:
        return raw
    table = raw["parameters"]
    if not isinstance(table, Mapping):
        kind = (
            ("an array of tables" if all(isinstance(x, dict) for x in table) else "an array")
            if isinstance(table, list)
            else type(table).__name__
        )
        raise DataFileError(
            f"{path}: 'parameters' must be one table [parameters] of NAME = value lines, not {kind}"
        )
    extra = set(raw) - {"parameters", "meta"}
    if extra:
        raise DataFileError(
            f"{path}: unknown section(s) {sorted(extra)}; put parameters under [parameters]"
        )
    return table


def load_params(
    specs: Mapping[str, ParamSpec], defaults: Params, params_file=None, sets: Iterable[str] = ()
) -> Params:
    """``defaults`` changed by a parameter file (``--params``) and ``--set`` assignments,
    each value unit- and range-checked (the CLI's and the notebooks' one loader)."""
    p = defaults
    follows = {k for k, s in specs.items() if s.unit_follows}
    later: list = []  # (name, how) of a value whose unit follows another's value
    if params_file is not None:
        raw = read_toml(params_file)
        table = parameter_table(raw, params_file)
        if not set(table) - {"description", "source", "note"}:
            raise DataFileError(
                f"{params_file}: no parameters found; write them as NAME = "
                "value lines under [parameters] (see 'brakelab models')"
            )
        now = {k: v for k, v in table.items() if k not in follows}
        later += [(k, ("file", v)) for k, v in table.items() if k in follows]
        loaded = load_table(now, specs, str(params_file))
        p = p.replace(**loaded.values)
    for s in sets or []:
        if s.partition("=")[0].strip() in follows:
            later.append((s.partition("=")[0].strip(), ("set", s)))
            continue
        k, v = parse_assignment(s, specs)
        p = p.replace(**{k: v})
    for k, (how, item) in later:  # in N/m**n at the n just read (k of F = k p**n)
        spec = specs[k]
        own = {k: replace(spec, unit=spec.unit_for(p))}
        if how == "file":
            v = load_table({k: item}, own, str(params_file)).values[k]
        else:
            v = parse_assignment(item, own)[1]
        p = p.replace(**{k: v})
    return p


def parse_assignment(text: str, specs: Mapping[str, ParamSpec]):
    """Parse one ``--set NAME=VALUE[UNIT]`` into ``(name, SI value)``.

    A bare number is read in the parameter's SI unit (``gap=0.00075`` is metres);
    a number with a unit is converted (``gap=0.75mm``). The range check catches a
    number given in the wrong unit (``gap=0.75`` would be 0.75 m).

    >>> from brakelab.params import ParamSpec
    >>> s = {"gap": ParamSpec("gap", "m", 0, 0.005, lo_open=True)}
    >>> parse_assignment("gap=0.75 mm", s)
    ('gap', 0.00075)
    """
    name, eq, value = text.partition("=")
    name = name.strip()
    if not eq or not name:
        raise DataFileError(f"--set expects NAME=VALUE, got '{text}'")
    if name not in specs:
        raise DataFileError(
            f"--set: unknown parameter '{name}'; allowed: {', '.join(sorted(specs))}"
        )
    spec = specs[name]
    where = "--set"
    if spec.choices:
        return name, spec.check(value.strip(), where=where)
    v, unit = parse_quantity_string(value)
    if isinstance(v, str):
        raise ParameterError(
            name,
            repr(value.strip()),
            "",
            "must be a number"
            + (
                " (dimensionless)"
                if spec.dimensionless
                else f" (with an optional unit; bare numbers are in {spec.unit})"
            ),
            where,
        )
    if math.isinf(v) and "inf" not in value.lower():  # 1e999, a 500-digit number
        raise ParameterError(
            name, value.strip(), "", "too large a number; " + spec.allowed(), where
        )
    if unit is None:
        unit = "dimensionless" if spec.dimensionless else spec.unit
    return name, convert(spec, v, unit, where)
