"""Symbolic layer: sympy derivations, symbols named as in the papers.

- :mod:`~brakelab.symbolic.notation` -- the registry of symbols (name, unit, meaning);
- :mod:`~brakelab.symbolic.brake_symbols` -- paper B's symbols its brakes share;
- :mod:`~brakelab.symbolic.closed_form` -- paper B, Eqs. (1)-(13) and (19);
- :mod:`~brakelab.symbolic.kinematics` -- DOF count of a joint inventory (Gruebler).
"""
