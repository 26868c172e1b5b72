"""Degrees of freedom of a multibody model from its joint inventory (Gruebler/Kutzbach).

    DOF = 6 n - sum_j c_j          (spatial)
    DOF = 3 n - sum_j c_j          (planar)

with ``n`` the moving parts and ``c_j`` the number of freedoms joint ``j`` removes.
The constraint counts are those of the ADAMS / SolidWorks Motion joints and joint
primitives (Table 2 of paper B lists revolute 5, fixed 6, parallel primitive 2).
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

#: freedoms removed by each joint or joint primitive in space
SPATIAL_CONSTRAINTS: dict[str, int] = {
    "revolute": 5,
    "prismatic": 5,
    "cylindrical": 4,
    "spherical": 3,
    "universal": 4,
    "planar": 3,
    "fixed": 6,
    "screw": 5,
    # joint primitives
    "inline_primitive": 2,
    "inplane_primitive": 1,
    "orientation_primitive": 3,
    "parallel_primitive": 2,
    "perpendicular_primitive": 1,
}
#: freedoms removed by each joint in the plane
PLANAR_CONSTRAINTS: dict[str, int] = {
    "revolute": 2,
    "prismatic": 2,
    "fixed": 3,
    "cam": 1,
    "gear": 1,
}


def gruebler_dof(
    moving_parts: int, joints: Mapping[str, int], spatial: bool = True, redundant: int = 0
) -> int:
    """Gruebler count of the degrees of freedom.

    Parameters
    ----------
    moving_parts : int
        Number of moving rigid parts (the ground not counted).
    joints : mapping
        ``joint type -> count``; types from :data:`SPATIAL_CONSTRAINTS` (or
        :data:`PLANAR_CONSTRAINTS` with ``spatial=False``).
    redundant : int
        Redundant constraints, added back (they remove no freedom).

    Examples
    --------
    >>> gruebler_dof(3, {"revolute": 4}, spatial=False)   # four-bar linkage
    1
    """
    table = SPATIAL_CONSTRAINTS if spatial else PLANAR_CONSTRAINTS
    unknown = set(joints) - set(table)
    if unknown:
        raise ValueError(f"unknown joint type(s) {sorted(unknown)}; known: {sorted(table)}")
    if moving_parts < 0 or any(c < 0 for c in joints.values()):
        raise ValueError("counts must be >= 0")
    return int(
        (6 if spatial else 3) * moving_parts
        - sum(table[j] * c for j, c in joints.items())
        + redundant
    )


def gruebler_expression(joint_types, spatial: bool = True) -> sp.Expr:
    """The Gruebler count as a sympy expression in the counts (for the notebook)."""
    n = sp.Symbol("n")
    table = SPATIAL_CONSTRAINTS if spatial else PLANAR_CONSTRAINTS
    return (6 if spatial else 3) * n - sum(table[j] * sp.Symbol(f"n_{{{j}}}") for j in joint_types)
