"""Table 2's degrees of freedom of the TKT-300, from the joint inventory of
``data/tkt300.toml`` [table2_joints], and the multibody model's coordinate of each.
"""

from __future__ import annotations

from brakelab.data import load
from brakelab.numeric.drum_brake_mbs import (
    DATA,
)

# --- Table 2's degrees of freedom and this model's ------------------------------------
#: the freedoms of a body and which of them move in the brake's plane (x, y)
FREEDOMS = ("tx", "ty", "tz", "rx", "ry", "rz")
IN_PLANE = ("tx", "ty", "rz")
#: this model's coordinate of each in-plane freedom Table 2's model leaves
COORDINATE = {
    ("drum", "rz"): "phi",
    ("lever 1", "rz"): "theta_1",
    ("lever 2", "rz"): "theta_2",
    ("shoe 1", "tx"): "x_sh1",
    ("shoe 1", "ty"): "y_sh1",
    ("shoe 2", "tx"): "x_sh2",
    ("shoe 2", "ty"): "y_sh2",
}


def _removed(kind: str, axis: str) -> set:
    """The freedoms (relative to what the body is joined to) a joint of ``kind`` removes:
    a revolute all but the rotation about its axis; on a bushing none (the bushing's
    elastic force replaces the joint); a fixed joint all; a parallel primitive (two
    planes kept parallel, normal ``axis``) the two rotations about the other axes."""
    if kind == "revolute":
        return set(FREEDOMS) - {"r" + axis}
    if kind == "revolute on bushing":
        return set()
    if kind == "fixed":
        return set(FREEDOMS)
    if kind == "parallel primitive":
        return {"r" + a for a in "xyz" if a != axis}
    raise ValueError(f"unknown joint type {kind!r} in data/tkt300.toml [table2_joints]")


def dof_map() -> dict:
    """Table 2's 11 degrees of freedom, body by body, from the joint inventory
    (``data/tkt300.toml`` [table2_joints]): what each body keeps, which of it moves in
    the brake's plane (this model's coordinates) and which out of it.

    Returns ``total``, ``in_plane`` and ``out_of_plane`` (lists of ``(body, freedom)``),
    ``coordinates`` (this model's coordinate of each in-plane freedom) and ``bodies``.
    """
    joints = load(DATA)["table2_joints"]["joints"]
    bodies: dict = {}
    for j in joints:
        left = bodies.setdefault(j["body"], set(FREEDOMS))
        left -= _removed(j["type"], j["axis"])
    inp = [(b, f) for b, fs in bodies.items() for f in FREEDOMS if f in fs and f in IN_PLANE]
    out = [(b, f) for b, fs in bodies.items() for f in FREEDOMS if f in fs and f not in IN_PLANE]
    return dict(
        total=len(inp) + len(out),
        in_plane=inp,
        out_of_plane=out,
        coordinates=[COORDINATE.get(x) for x in inp],
        bodies={b: [f for f in FREEDOMS if f in fs] for b, fs in bodies.items()},
    )
