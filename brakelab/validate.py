"""Validation by physics: what a parameter set must satisfy beyond each value's range.

Shared by ``brakelab simulate``, ``brakelab closed-form``, ``brakelab check-params``
and the notebooks' :func:`brakelab.classroom.check_file`: :func:`check` raises a
:class:`~brakelab.errors.ParameterError` naming one parameter the user gave, its
value and unit, and what is allowed given the others:

- geometry: R_i < R_o (friction radii), R_o <= D_disc / 2 (the pads on the disc);
- inertia: J_drum <= J, J_disc <= J (the rotor is part of the reduced inertia);
- counts: z (friction pairs) and n_p (rollers per pump) are whole numbers;
- a brake that can act: omega above the sticking speed v_eps / R (else the linings
  stick at once and nothing is simulated); the spring must press both shoes
  onto the drum (static normal forces > 0, the spring's relaxation over the stroke
  below its preload); a pad contact that can hold the static force within the pad
  lever (``asin`` of the closing angle defined);
- paper A's Eq. (3): the pump mass it gives from J_r, i, n_p, R_r must lie in m2's
  range (the message names the input, not the derived m2).

Whether a brake stops within the time budget is checked by
:mod:`brakelab.numeric.budget` when the run starts.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from brakelab.errors import BrakelabError, ParameterError

#: the parameter names of paper A's Eq. (3)
_EQ3 = ("J_r", "i", "n_p", "R_r")


def _given(p, names) -> str:
    """The first of ``names`` the user gave (a file or --set), else the first."""
    src = getattr(p, "sources", {}) or {}
    for n in names:
        if src.get(n) == "set by user":
            return n
    return names[0]


def _integer(p, name: str, unit: str = "") -> None:
    if name in p:
        x = float(p[name])
        if x != round(x):
            raise ParameterError(name, f"{x:g}", unit, "must be a whole number (a count)")


def _at_most(p, small: str, big: str, unit: str, what: str) -> None:
    if small in p and big in p and p[small] > p[big]:
        raise ParameterError(small, f"{p[small]:g}", unit,
                             f"must be <= {big} = {p[big]:g} {unit} ({what})")


def _radii(p) -> None:
    if "R_o" in p and "R_i" in p and not p["R_i"] < p["R_o"]:
        n = _given(p, ("R_i", "R_o"))
        other = "R_o" if n == "R_i" else "R_i"
        rel = "<" if n == "R_i" else ">"
        raise ParameterError(n, f"{p[n]:g}", "m",
                             f"must be {rel} {other} = {p[other]:g} m (inner radius below "
                             "the outer)")


def check(model: str, p: Mapping) -> None:
    """Check the parameter set ``p`` (SI) of ``model`` as a whole; ParameterError if not."""
    try:
        _CHECKS.get(model, lambda p: None)(p)
    except BrakelabError:
        raise
    except (ArithmeticError, ValueError) as e:       # a geometry without a static state
        raise ParameterError("parameters", "(as given)", "",
                             f"no static state of the {model} exists for them "
                             f"({type(e).__name__}: {e})") from None


def _closed_form(p) -> None:
    _integer(p, "z")
    _radii(p)
    _at_most(p, "J_drum", "J", "kg*m**2", "the drum is part of the reduced inertia")
    _at_most(p, "J_disc", "J", "kg*m**2", "the disc is part of the reduced inertia")


def _drum(p) -> None:
    from brakelab.numeric import drum_brake as D

    _at_most(p, "J_drum", "J", "kg*m**2", "the drum is part of the reduced inertia")
    w_stick = p["v_eps"] / p["R_d"]
    if not p["omega"] > w_stick:
        raise ParameterError("omega", f"{p['omega']:g}", "rad/s",
                             f"must be > v_eps/R_d = {w_stick:g} rad/s (below it the "
                             "linings stick at once)")
    if abs(p["lift_sense"]) != 1:
        raise ParameterError("lift_sense", p["lift_sense"], "", "+1 or -1")
    st = D.static_state(p)
    N = [float(x) for x in st["N_static"]]
    ok = all(math.isfinite(x) for x in (st["F_s0"], st["eps"], *N))
    if not ok or min(N) <= 0 or st["F_s0"] <= 0 or not 0 <= st["eps"] < 1:
        n = _given(p, ("d_f", "h_s", "H", "k_s", "T_set"))
        u = {"T_set": "N*m", "k_s": "N/m"}.get(n, "m")
        raise ParameterError(
            n, f"{p[n]:g}", u,
            f"with d_f = {p['d_f']:g} m, h_s = {p['h_s']:g} m, H = {p['H']:g} m, "
            f"k_s = {p['k_s']:g} N/m the spring does not press both shoes onto the drum "
            f"(static N_1 = {N[0]:.4g} N, N_2 = {N[1]:.4g} N, preload "
            f"{st['F_s0']:.4g} N, relaxation {st['eps']:.3g} of it): a brake that "
            "cannot hold")


def _disc_geometry(p) -> None:
    """What any model of the SIME 45K needs: the pads on the disc, the disc part of J."""
    _radii(p)
    if "D_disc" in p and p["R_o"] > p["D_disc"] / 2:
        n = _given(p, ("R_o", "D_disc"))
        if n == "R_o":
            raise ParameterError("R_o", f"{p['R_o']:g}", "m",
                                 f"must be <= D_disc/2 = {p['D_disc'] / 2:g} m (the pads on "
                                 "the disc)")
        raise ParameterError("D_disc", f"{p['D_disc']:g}", "m",
                             f"must be >= 2 R_o = {2 * p['R_o']:g} m (the pads on the disc)")
    _at_most(p, "J_disc", "J", "kg*m**2", "the disc is part of the reduced inertia")


def _disc(p) -> None:
    from brakelab.numeric import disc_brake as C

    _disc_geometry(p)
    w_stick = p["v_eps"] / C.R_e(p)
    if not p["omega"] > w_stick:
        raise ParameterError("omega", f"{p['omega']:g}", "rad/s",
                             f"must be > v_eps/R_e = {w_stick:g} rad/s (below it the pads "
                             "stick at once)")
    n_c, _ = C.arrangements()[p["arrangement"]]
    N = p["T_set"] / (n_c * 2 * p["mu"] * C.R_e(p))       # Eq. (5), as static_state
    pst = (N / p["k"]) ** (1 / p["n"])
    s = (p["gap"] + pst) / p["h_p"]
    if not s < 1:
        if p["gap"] >= p["h_p"]:
            raise ParameterError("gap", f"{p['gap']:g}", "m",
                                 f"must be < h_p = {p['h_p']:g} m (the pad lever)")
        raise ParameterError(
            "k", f"{p['k']:g}", f"N/m**{p['n']:g}",
            f"too soft: the static pad force {N:.4g} N would press the pad "
            f"(N/k)**(1/n) = {pst:.3g} m deep, beyond the pad lever h_p = {p['h_p']:g} m "
            "less the gap (a contact that cannot hold)")


def _car_differential(p) -> None:
    from brakelab.numeric import car as A

    _integer(p, "n_p")
    m = A.reduced_mass(p["J_r"], p["i"], p["n_p"], p["R_r"])
    src = getattr(p, "sources", {})
    if all(src.get(k) == "set by user" for k in ("m2", "m3")):
        return                               # masses given explicitly win over Eq. (3)
    spec = A.SPECS["m2"]
    try:
        spec.check(m)
    except ParameterError:
        n = _given(p, ("i", "J_r", "n_p", "R_r"))
        u = {"J_r": "kg*m**2", "R_r": "m"}.get(n, "")
        raise ParameterError(
            n, f"{p[n]:g}", u,
            f"with J_r = {p['J_r']:g} kg*m**2, i = {p['i']:g}, n_p = {p['n_p']:g}, "
            f"R_r = {p['R_r']:g} m Eq. (3) gives the pump mass m2 = J_r i**2 n_p / "
            f"R_r**2 = {m:.4g} kg, outside {spec.allowed()}") from None


_CHECKS = {"closed-form": _closed_form, "drum-brake": _drum, "disc-brake": _disc,
           "disc-brake-mbs": _disc_geometry, "drum-brake-mbs": _drum,
           "car-differential": _car_differential}
