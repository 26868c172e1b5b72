"""The plausibility criterion of a drum-brake parameter set (issue 19, item 1).

Stated in ``data/plausibility.toml`` before any comparison with paper B's dynamic
values, and applied alike to every model (``drum-brake``, ``drum-brake-mbs``) and every
parameter set or reading: :func:`drum_checks` returns each check with its numbers. Only a
set that passes every check may be a model's primary one; the others are named readings.
"""

from __future__ import annotations

from dataclasses import dataclass

from brakelab.data import load
from brakelab.params import ParamSpec, load_table

DATA = "plausibility.toml"

_SPECS = {
    "m_L_min": ParamSpec("m_L_min", "kg", 0, 100),
    "m_L_max": ParamSpec("m_L_max", "kg", 0, 100),
    "h_M_min": ParamSpec("h_M_min", "m", 0, 5),
    "h_M_max": ParamSpec("h_M_max", "m", 0, 5),
    "gap_min": ParamSpec("gap_min", "m", 0, 0.01),
}


@dataclass(frozen=True)
class Check:
    """One check: ``value`` [``unit``] against ``lo``..``hi`` (None: no bound)."""

    name: str
    passes: bool
    value: float
    lo: float | None
    hi: float | None
    unit: str
    statement: str


def bounds() -> dict:
    """The criterion's bounds (SI) from ``data/plausibility.toml``."""
    return dict(load_table(load(DATA)["drum"], _SPECS, f"{DATA} [drum]").values)


def _check(name, value, lo, hi, unit, statement) -> Check:
    ok = (lo is None or value >= lo) and (hi is None or value <= hi)
    return Check(name, bool(ok), float(value), lo, hi, unit, statement)


def drum_checks(p) -> dict[str, Check]:
    """Every check of the criterion for the drum parameters ``p`` (the keys of
    :data:`brakelab.numeric.drum_brake.SPECS`, a case of either drum model), by name.

    The static contact is the two-lever model's static state (statics only: no dynamic
    run, no paper value enters), the penetration of the mean shoe force.
    """
    from brakelab.numeric import drum_brake as D

    b = bounds()
    out = [
        _check(
            "lever_mass",
            p["m_L"],
            b["m_L_min"],
            b["m_L_max"],
            "kg",
            "one lever's mass inside the drawing's and Table 1's bounds",
        ),
    ]
    if p["actuator"] == "magnet" and p["m_M"] > 0:
        out.append(
            _check(
                "magnet_height",
                p["h_M"],
                b["h_M_min"],
                b["h_M_max"],
                "m",
                "the magnet's centre of mass on lever 1 between the shoe pin and the lever top",
            )
        )
    m_M = p["m_M"] if p["actuator"] == "magnet" else 0.0
    total = p["m_drum"] + m_M + 2 * (p["m_L"] + p["m_sh"])
    out.append(
        _check(
            "mass_budget",
            total,
            None,
            p["m_total"],
            "kg",
            "drum + magnet + two levers + two shoes within Table 1's total mass",
        )
    )
    out.append(
        _check(
            "proportions",
            p["H"] - p["h_s"],
            1e-12,
            p["L_L"] - p["h_s"],
            "m",
            "the spring rod above the shoe pin and on the lever (h_s < H <= L_L): H - h_s",
        )
    )
    st = D.static_state(p)
    pen = (float(st["N_static"].mean()) / p["k"]) ** (1 / p["n"])
    out.append(
        _check(
            "static_contact",
            pen,
            None,
            b["gap_min"],
            "m",
            "static penetration (N_static / k)**(1/n) no deeper than the smallest gap paper B sets",
        )
    )
    return {c.name: c for c in out}


def passes(p) -> bool:
    """Whether the parameter set ``p`` passes every check of :func:`drum_checks`."""
    return all(c.passes for c in drum_checks(p).values())
