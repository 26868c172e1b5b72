"""The identified values of data/gaz3110.toml come out of the declared fit again."""

import pytest

from brakelab.numeric import car as C
from brakelab.reproduction import car_identify as ID


@pytest.mark.slow
def test_identification_reproduces_stored_values():
    stored = C.parameters()
    res = ID.identify()
    for k, x in res["values"].items():
        # the fit converges to ~1e-9; the file stores 6 significant digits
        assert x == pytest.approx(stored[k], rel=1e-4), k
        assert "identified" in stored.sources[k] or k in ("m3", "J_r")
    for r in res["residuals"]["standard"] + res["residuals"]["differential"]:
        assert abs(r) < 1e-6


def test_fitted_and_predicted_claims_are_disjoint():
    fitted = set(ID.FIT_STANDARD) | set(ID.FIT_DIFFERENTIAL)
    assert not fitted & set(ID.PREDICTED)
    assert len(ID.FREE_STANDARD) == len(ID.FIT_STANDARD)
    assert len(ID.FREE_DIFFERENTIAL) == len(ID.FIT_DIFFERENTIAL)


def test_fluid_volume_not_identifiable_and_fit_blocks_full_rank():
    s = ID.identifiability()
    d = s["differential"]
    j = d["params"].index("V")
    assert abs(d["S"][:, j]).max() < 1e-2
    import numpy as np

    # the fitted columns have full rank for the fitted claims
    std = s["standard"]
    cols = [std["params"].index(k) for k in ID.FREE_STANDARD]
    assert np.linalg.matrix_rank(std["S"][:, cols], tol=1e-3) == 3
    cols = [d["params"].index(k) for k in ID.FREE_DIFFERENTIAL]
    assert np.linalg.matrix_rank(d["S"][:2, cols], tol=1e-3) == 2


def test_stored_roller_inertia_gives_the_stored_mass_through_eq3():
    p = C.parameters()
    # 6 significant digits stored
    assert C.reduced_mass(p["J_r"], p["i"], p["n_p"], p["R_r"]) == pytest.approx(p["m2"], rel=1e-5)
