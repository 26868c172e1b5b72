"""The two-lever TKT-300's identification from Fig. 8 (and Fig. 9).

Grid searches of the two values no source gives, the lever mass ``m_L`` and the
magnet's centre-of-mass height ``h_M``, on the two-lever model
(:mod:`brakelab.numeric.drum_brake`), against paper B's dynamic coefficients.
"""

from __future__ import annotations

import numpy as np

from brakelab.cache import results
from brakelab.numeric.drum_brake import case, simulate
from brakelab.progress import track
from brakelab.targets import paper_value


# --- identification -------------------------------------------------------------------
@results  # a sweep: kept on disk by its inputs' hash (brakelab.cache.results)
def identify_fig8(targets=None, m_L=None, h_M=None, fit="both", **changes):
    """Grid search of the two values no source gives, from Fig. 8's dynamic coefficients.

    Parameters
    ----------
    targets : (float, float), optional
        K_d of the lever with the electromagnet and of the other lever; default: paper
        B's values read from ``data/targets.toml`` (B.fig8.Kd_magnet_lever,
        B.fig8.Kd_other_lever).
    m_L, h_M : sequences, optional
        Grid of the lever mass [kg] and of the magnet's centre-of-mass height [m].

    fit : str
        ``"both"`` (the parameter set: the larger relative deviation of the two K_d) or
        ``"magnet"`` (the magnet lever's K_d only; used for ``[alternatives.contact_si]``).
    **changes
        Parameter overrides of the base case (e.g. ``k`` of the alternative reading).

    Returns
    -------
    dict
        ``best`` (m_L, h_M, Kd_1, Kd_2, error) and ``table`` (every grid point); the
        error as ``fit`` says. Inputs: Table 4 / Fig. 8
        (``case("table4")``), run for 0.35 s (the peaks come in the first 0.2 s).
    """
    if targets is None:
        targets = (paper_value("B.fig8.Kd_magnet_lever"), paper_value("B.fig8.Kd_other_lever"))
    m_L = np.arange(1.0, 8.01, 0.5) if m_L is None else m_L
    h_M = np.arange(0.05, 0.501, 0.025) if h_M is None else h_M
    rows = []
    grid = [(a, b) for a in m_L for b in h_M]
    for a, b in track(grid, "Fig. 8 fit over m_L x h_M", unit="run"):
        q = case("table4", **changes, m_L=float(a), h_M=float(b))
        kd = simulate(q, t_end=0.35).metrics["Kd"]
        e1, e2 = abs(kd["lever1"] / targets[0] - 1), abs(kd["lever2"] / targets[1] - 1)
        err = max(e1, e2) if fit == "both" else e1
        rows.append((float(a), float(b), kd["lever1"], kd["lever2"], err))
    best = min(rows, key=lambda r: r[4])
    return dict(best=best, table=rows)


@results  # a sweep: kept on disk by its inputs' hash (brakelab.cache.results)
def joint_fit_fig8_fig9(
    targets=None, gap_fig9=1.25e-3, m_L=(1.0, 2.0, 3.0, 5.0), h_M=(0.05, 0.10, 0.20)
):
    """Could any lever pair fit Fig. 8's two K_d and Fig. 9's together?

    For each grid point (m_L [kg], h_M [m]) the largest relative deviation of the three:
    K_d of both levers at the Table 4 inputs (Fig. 8) and K_d_max at ``gap_fig9`` [m]
    with the Fig. 9 inputs. ``targets``: (Fig. 8 magnet lever, Fig. 8 other lever,
    Fig. 9), default the paper's values from ``data/targets.toml``.
    Returns ``best`` (m_L, h_M, error) and ``table`` (m_L, h_M, Kd_1, Kd_2, Kd_9, error).
    """
    if targets is None:
        targets = (
            paper_value("B.fig8.Kd_magnet_lever"),
            paper_value("B.fig8.Kd_other_lever"),
            paper_value("B.fig9.Kd_at_1.25mm"),
        )
    rows = []
    grid = [(a, b) for a in m_L for b in h_M]
    for a, b in track(grid, "Fig. 8 + Fig. 9 fit over m_L x h_M", unit="pair"):
        kd = simulate(case("table4", m_L=float(a), h_M=float(b)), t_end=0.35).metrics["Kd"]
        k9 = simulate(case("fig9", gap=gap_fig9, m_L=float(a), h_M=float(b)), t_end=0.35).metrics[
            "Kd_max"
        ]
        got = (kd["lever1"], kd["lever2"], k9)
        err = max(abs(g / t - 1) for g, t in zip(got, targets, strict=True))
        rows.append((float(a), float(b), *got, err))
    best = min(rows, key=lambda r: r[-1])
    return dict(best=(best[0], best[1], best[-1]), table=rows)
