"""The energy audit written apart from the drum models' equations
(:mod:`brakelab.numeric.energy_audit`) on paper B's cases, for the report.

What it checks: along each model's own trajectory, every body's kinetic and potential
energy from its own kinematics against the work of the forces without a potential
(contact damping, friction on shoe and drum, the load torque, the release force)
computed as force . velocity; a force the equations of motion have wrong makes the two
disagree (tests/test_energy_audit.py injects a spring-moment sign slip and a missing
contact force and the residual rises above 1e-6 from below 1e-8). What it does not
check: whether a model's K_d or t_B is paper B's (no paper value enters), nor the
SIME 45K (no disc audit: its bodies, pins and lever-cam would need their own
kinematics written apart, as :class:`brakelab.numeric.energy_audit.Multibody` is for
the drum).
"""

from __future__ import annotations

from brakelab.cache import results
from brakelab.numeric import drum_brake as D2
from brakelab.numeric import drum_brake_mbs as M
from brakelab.numeric import energy_audit as A

#: (model, case, span [s], rtol): the runs audited, through the release, the closing and
#: the first impacts (first contact about 0.02 s), as tests/test_energy_audit.py does
RUNS = (
    ("two-lever", "table4", 0.1, 1e-8),
    ("two-lever", "fig10", 0.1, 1e-8),
    ("with the paper's elements", "table3", 0.03, 1e-7),
)


@results  # ~8 s of CPU: python right-hand sides at tight tolerances
def audits() -> list[dict]:
    """``[{"model", "case", "t_end", "residual"}]``: the largest ``|E - E(0) - W|`` of
    each run of :data:`RUNS` relative to its energy scale."""
    out = []
    for model, name, t_end, rtol in RUNS:
        if model == "two-lever":
            r = A.audit_two_lever(D2.case(name), t_end=t_end, rtol=rtol)
        else:
            r = A.audit_multibody(M.case(name), t_end=t_end, rtol=rtol)
        out.append(dict(model=model, case=name, t_end=t_end, residual=r["residual"]))
    return out
