"""The multibody brakes' right-hand sides put the contact and release forces into the
model with ``xreplace`` (a structural replacement, a thousandth of ``subs``' time on the
large accelerations): the expressions must be those ``subs`` gives, to the tree, or the
generated code and every result would change."""

import pytest

from brakelab.symbolic import disc_brake_mbs as DS
from brakelab.symbolic import drum_brake_mbs as S


@pytest.mark.parametrize("var", [(True, 1, False), (False, 2, True)])
def test_drum_fused_rhs_is_the_subs_of_the_closure(var):
    m = S.derive(*var)
    sub = S.closure(m, var[1], var[2])
    outs, _, nq = S.fused_rhs(*var)
    assert outs[:nq] == [a.subs(sub) for a in m.acc]
    assert outs[nq : nq + 2] == [m.T_B.subs(sub), m.power.subs(sub)]


def test_disc_fused_is_the_subs_of_the_closure():
    var = (False, 1, False, False)
    m = DS.derive(*var)
    sub = DS.closure(m, 1, False)
    outs, _, _, nq = DS.fused(*var)
    assert outs[:nq] == [a.subs(sub) for a in m.acc]
    assert outs[nq : nq + 2] == [m.T_B.subs(sub), m.power.subs(sub)]
