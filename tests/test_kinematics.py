import pytest

from brakelab.symbolic.kinematics import gruebler_dof


def test_textbook_mechanisms():
    assert gruebler_dof(3, {"revolute": 4}, spatial=False) == 1  # four-bar
    assert gruebler_dof(1, {"revolute": 1}) == 1  # a pendulum in space
    assert gruebler_dof(1, {"spherical": 1}) == 3
    assert gruebler_dof(2, {"fixed": 2}) == 0


def test_unknown_joint():
    with pytest.raises(ValueError, match="unknown joint"):
        gruebler_dof(1, {"hinge-ish": 1})
