"""Paper B's input sets (Tables 3-5) evaluated with the closed-form relations.

The input sets live in ``data/paper_B/closed_form_inputs.toml``; :func:`defaults`
loads one (unit- and range-checked), :func:`evaluate` applies Eqs. (3)-(7), (13) to
it. Used by ``brakelab closed-form``, the report and the notebook.
"""

from __future__ import annotations

from collections.abc import Mapping

from brakelab import validate as V
from brakelab.data import load
from brakelab.errors import ParameterError
from brakelab.numeric import closed_form as cf
from brakelab.params import Params, ParamSpec, load_table

INPUTS = "paper_B/closed_form_inputs.toml"

#: parameters of an input set (SI); those of :data:`closed_form.SPECS` and a few more
SPECS: dict[str, ParamSpec] = {
    **{k: v for k, v in cf.SPECS.items() if k != "mode"},
    "mode": ParamSpec(
        "mode",
        "",
        choices=("both", "lifting", "lowering"),
        description="load lifting, load descent, or both",
    ),
    "Q": ParamSpec("Q", "kg", 0, 1e6, lo_open=True, description="nominal load capacity"),
    "v": ParamSpec("v", "m/s", 0, 10, lo_open=True, description="load (hoisting) speed"),
    "eta_M": ParamSpec(
        "eta_M", "1", 0, 1, lo_open=True, description="efficiency of the hoisting mechanism"
    ),
    "J_1": ParamSpec(
        "J_1",
        "kg*m**2",
        0,
        1e4,
        lo_open=True,
        description="reduced inertia, stand experiment [1] (drum brake)",
    ),
    "J_1u": ParamSpec(
        "J_1u",
        "kg*m**2",
        0,
        1e4,
        lo_open=True,
        description="reduced inertia, hoist of ref. [2] (drum brake)",
    ),
}


def check(p) -> None:
    """``brakelab closed-form``'s check by physics: whole z, R_i < R_o, J_drum and J_disc
    at most J (:mod:`brakelab.validate`)."""
    V.integer(p, "z")
    V.radii(p)
    V.at_most(p, "J_drum", "J", "kg*m**2", "the drum is part of the reduced inertia")
    V.at_most(p, "J_disc", "J", "kg*m**2", "the disc is part of the reduced inertia")


def input_set(name: str) -> Params:
    """The paper's input set ``name`` (``table3``, ``table4``, ``table5``, ``hoist``)."""
    raw = load(INPUTS)
    if name not in raw:
        raise ParameterError("case", name, "", f"one of {', '.join(sorted(raw))}")
    return load_table(raw[name], SPECS, f"{INPUTS} [{name}]")


def defaults(case: str = "table3") -> Params:
    """The input set of ``case``, with ``mode = both``."""
    p = input_set(case)
    return p.replace(mode="both")


def evaluate(p) -> dict:
    """Closed-form results for the parameters ``p`` (a mapping of SI values).

    Returns a dict of named results (SI). Keys present depend on the inputs given:
    ``t_B_lifting``/``t_B_lowering`` (Eq. 3) need J, omega, T_B, T_R; ``N_1`` (Eq. 4)
    needs mu and R_d; the disc-brake keys (Eqs. 5-7, 13) need R_o, R_i, mu, z, k_f.
    """
    out: dict[str, float] = {}
    mode = p.get("mode", "both")
    modes = ("lifting", "lowering") if mode == "both" else (mode,)
    T_R = p.get("T_R", 0.0)
    for m in modes:
        out[f"t_B_{m} [s]"] = cf.braking_time(p["J"], p["omega"], p["T_B"], T_R, m)
    if "mu" in p and "R_d" in p and "R_o" not in p:
        out["N_1 (one shoe, Eq. 4) [N]"] = cf.drum_normal_force(p["T_B"], p["mu"], 2 * p["R_d"])
    if "R_o" in p and "R_i" in p:
        r_w = cf.friction_radius(p["R_o"], p["R_i"], "wear")
        r_p = cf.friction_radius(p["R_o"], p["R_i"], "pressure")
        k_f = p.get("k_f", 1.0)
        r_e = cf.equivalent_radius(r_w, k_f)
        z = p.get("z", 2)
        out["R_ave uniform wear (Eq. 7) [m]"] = r_w
        out["R_ave uniform pressure [m]"] = r_p
        out["R_ave Eq. 8 as printed [m]"] = cf.friction_radius(p["R_o"], p["R_i"], "eq8-printed")
        out["R_e (Eq. 6) [m]"] = r_e
        if "mu" in p:
            n2 = cf.disc_normal_force(p["T_B"], p["mu"], r_e, z)
            out["N_2 (one pad, Eq. 5) [N]"] = n2
            out["F_B = mu N_2 (one pad) [N]"] = p["mu"] * n2
        if "R_d" in p:
            out["N_2/N_1 (Eq. 13) [-]"] = cf.normal_force_ratio(p["R_d"], r_e)
    return out


class _Reads(Mapping):
    """``p`` as a read-only mapping that notes every key read (``in`` is not a read)."""

    def __init__(self, p, seen: set):
        self._p, self._seen = p, seen

    def __getitem__(self, k):
        v = self._p[k]
        self._seen.add(k)
        return v

    def __contains__(self, k):
        return k in self._p

    def __iter__(self):
        return iter(self._p)

    def __len__(self):
        return len(self._p)


def inputs_read(p) -> set:
    """The names of the inputs of ``p`` that :func:`evaluate` reads: an input outside it
    (the load capacity Q, the hoisting speed v, eta_M, J_1 of an input set) changes no
    result, and ``brakelab closed-form`` refuses a change of it (:func:`refuse_unread`)."""
    seen: set = set()
    evaluate(_Reads(p, seen))
    return seen


def refuse_unread(p, changed) -> None:
    """ParameterError (one line) for the first of ``changed`` that no relation reads."""
    read = inputs_read(p)
    for k in changed:
        if k not in read and k in SPECS:
            spec = SPECS[k]
            uses = ", ".join(x for x in SPECS if x in read)
            raise ParameterError(
                k,
                p[k],
                spec.unit,
                f"not an input of the closed-form relations: {k} "
                f"({spec.description}) is recorded with the case but no relation of Eqs. "
                f"(3)-(7), (13) reads it, so changing it would change no result; they read "
                f"{uses} (a heavier load acts through T_R and J)",
            )
