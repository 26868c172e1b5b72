"""The plausibility criterion of the drum's parameter sets (data/plausibility.toml),
applied alike to both drum models and every named reading."""

import pytest

from brakelab.numeric import drum_brake as D
from brakelab.numeric import drum_brake_mbs as M
from brakelab.numeric import plausibility as P


def test_primary_set_passes_and_is_the_same_for_both_drum_models():
    a, b = D.case("table4"), M.case("table4")
    for k in ("m_L", "h_M", "m_M", "I_M", "L_L", "m_sh", "h_s", "H", "d_f", "k", "n"):
        assert a[k] == b[k], k  # one parameter set serves both models
    for p in (a, b):
        checks = P.drum_checks(p)
        assert P.passes(p), {k: (c.passes, c.value) for k, c in checks.items()}
        assert set(checks) == {
            "lever_mass",
            "magnet_height",
            "mass_budget",
            "proportions",
            "static_contact",
        }


def test_former_effective_lever_data_fail_the_magnet_height():
    p = D.case("table4", **D.alternative("fig8_effective"))
    c = P.drum_checks(p)
    assert not c["magnet_height"].passes
    assert c["magnet_height"].value == pytest.approx(0.10)
    assert c["magnet_height"].lo == pytest.approx(0.24)  # the shoe pin's height
    assert not P.passes(p)


def test_si_contact_reading_sinks_deeper_than_the_gap():
    # k = 1.1e8 N/m**1.5: (3.9 kN / k)**(1/1.5) = 1.08 mm, against 0.108 mm at 1.1e5
    # N/mm**1.5; the smallest gap is 0.3 mm
    p = D.case("table4", **D.alternative("contact_si"))
    c = P.drum_checks(p)["static_contact"]
    assert not c.passes and c.value == pytest.approx(1.08e-3, rel=0.02)
    q = P.drum_checks(D.case("table4"))["static_contact"]
    assert q.passes and q.value == pytest.approx(1.08e-4, rel=0.02)


def test_drawing_reading_passes_and_bounds_bite():
    assert P.passes(D.case("table4", **D.alternative("drawing")))
    c = P.drum_checks(D.case("table4", m_L=8.0))
    assert not c["lever_mass"].passes
    # 30.3 + 40 + 2 (8 + 4) = 94.3 kg > 92 kg
    assert not c["mass_budget"].passes and c["mass_budget"].value == pytest.approx(94.283)
    assert not P.drum_checks(D.case("table4", H=0.2))["proportions"].passes
    # without the magnet on lever 1 (the thruster) there is no magnet height to check
    assert "magnet_height" not in P.drum_checks(D.case("table4", actuator="thruster"))
