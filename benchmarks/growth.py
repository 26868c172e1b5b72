"""How the cost grows: with the simulated duration, the contact stiffness, the number
of sweep points and the number of contact points (the disc brake's calipers, the
multibody drum's points over each lining). Writes plots (PNG + SVG), the numbers (JSON)
and a Markdown table fragment into ``book/performance/`` (shown by
``book/performance.md``).

    .venv/bin/python benchmarks/growth.py            # about 2-4 minutes on 2 cores
    .venv/bin/python benchmarks/growth.py mbs        # only the multibody drum's n_c, the
                                                     # rest kept from growth.json

Each point is the median wall time of ``REPEAT`` runs (one for the slow ones) in
this process, after one warm-up run (code generation excluded). The exponent ``b`` of
``time ~ x**b`` is the least-squares slope in log-log over the points.
"""

from __future__ import annotations

import json
import os
import platform
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
OUT = HERE.parent / "book" / "performance"
REPEAT = 3


def _median_time(fn, repeat=REPEAT):
    ts, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), out


def _slope(x, y) -> float:
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def duration():
    """Wall time vs simulated duration: TKT-300 (Table 4 case, stops at ~1.7 s) and paper A."""
    from _common import car_params

    from brakelab.numeric import car as C
    from brakelab.numeric import drum_brake as D

    res = {}
    p = D.case("table4")
    D.simulate(p, t_end=0.1)
    T = [0.05, 0.1, 0.2, 0.4, 0.8, 1.6]
    for key, method in (("drum_table4", None), ("drum_table4_scipy", "LSODA")):
        rows = []
        for t_end in T:
            s, r = _median_time(lambda t_end=t_end, m=method: D.simulate(p, t_end=t_end, method=m))
            rows.append(
                {"t_end": t_end, "time": s, "steps": r.info["steps"], "nfev": r.info["nfev"]}
            )
        res[key] = rows
    pc = car_params("standard")
    C.simulate(pc, t_end=0.5)
    rows = []
    for t_end in [0.375, 0.75, 1.5, 3.0, 6.0]:
        s, _ = _median_time(lambda t_end=t_end: C.simulate(pc, t_end=t_end))
        rows.append({"t_end": t_end, "time": s})
    res["car_standard"] = rows
    pd_ = car_params("differential")
    C.simulate(pd_, t_end=0.5)
    rows = []
    for t_end in [0.75, 1.5, 3.0, 6.0, 12.0]:
        s, _ = _median_time(lambda t_end=t_end: C.simulate(pd_, t_end=t_end))
        rows.append({"t_end": t_end, "time": s})
    res["car_differential"] = rows
    return res


def stiffness():
    """Wall time vs the contact stiffness k of Eq. (17) (TKT-300, Table 3 case):
    brakelab's compiled path (explicit Dormand-Prince), its scipy path (LSODA, analytic
    Jacobian) and the hand-written RK45."""
    import peers_drum as PD

    from brakelab.numeric import drum_brake as D

    p0 = D.case("table3")
    k0 = p0["k"]
    rows = []
    for f in [0.01, 0.1, 1.0, 10.0, 100.0]:
        p = p0.replace(k=k0 * f)
        D.simulate(p)
        s, r = _median_time(lambda p=p: D.simulate(p))
        ss, rs = _median_time(lambda p=p: D.simulate(p, method="LSODA"), repeat=1)
        sh, sol = _median_time(lambda p=p: PD.simulate_hand(p)[0], repeat=1)
        rows.append(
            {
                "k_factor": f,
                "k": k0 * f,
                "time": s,
                "steps": r.info["steps"],
                "nfev": r.info["nfev"],
                "time_scipy": ss,
                "steps_scipy": rs.info["steps"],
                "time_hand_rk45": sh,
                "nfev_hand_rk45": sol.nfev,
                "Kd_max": r.metrics["Kd_max"],
            }
        )
    return {"drum_table3": rows}


def _one_gap(g):
    from _common import fig9_sweep

    return fig9_sweep([g])[0]


def sweep():
    """Wall time vs the number of Fig. 9 gap points: serially, and on a 2-process pool."""
    from _common import FIG9_T_END, fig9_sweep

    fig9_sweep([0.75])
    rows = []
    workers = min(2, os.cpu_count() or 1)
    with ProcessPoolExecutor(max_workers=workers) as ex:
        list(ex.map(_one_gap, [0.75] * workers))  # warm the workers
        for n in [1, 2, 4, 8, 16]:
            gaps = list(np.linspace(0.6, 1.3, n)) if n > 1 else [0.75]
            s, _ = _median_time(lambda gaps=gaps: fig9_sweep(gaps), repeat=1)
            sp, _ = _median_time(lambda gaps=gaps: list(ex.map(_one_gap, gaps)), repeat=1)
            rows.append({"points": n, "time_serial": s, "time_pool": sp, "workers": workers})
    return {"fig9": rows, "t_end": FIG9_T_END}


def contacts():
    """Wall time vs the number of contact points: the SIME 45K with the Fig. 13
    arrangements (2 pads per caliper), compiled and scipy paths."""
    from brakelab.numeric import disc_brake as DB

    by_n = {}
    for name, (n_c, _) in DB.arrangements().items():
        by_n.setdefault(n_c, name)
    rows = []
    for n_c, name in sorted(by_n.items()):
        p = DB.case("table5", arrangement=name)
        DB.simulate(p)
        s, r = _median_time(lambda p=p: DB.simulate(p))
        ss, _ = _median_time(lambda p=p: DB.simulate(p, method="LSODA"), repeat=1)
        rows.append(
            {
                "arrangement": name,
                "contact_points": 2 * n_c,
                "time": s,
                "steps": r.info["steps"],
                "time_scipy": ss,
            }
        )
    return {"disc_table5": rows}


#: contact points per lining of the multibody TKT-300 timed by :func:`mbs_contacts`
MBS_N_C = (1, 3, 5, 9)


def mbs_contacts():
    """Wall time vs the number of contact points n_c per lining of the multibody TKT-300
    (Table 3 case, to the stop): compiled and scipy paths (each n_c is its own generated
    and compiled model; the first run of each, not timed, builds it)."""
    from brakelab.numeric import drum_brake_mbs as M

    rows = []
    for n_c in MBS_N_C:
        p = M.case("table3", n_c=float(n_c))
        M.simulate(p)
        s, r = _median_time(lambda p=p: M.simulate(p))
        ss, rs = _median_time(lambda p=p: M.simulate(p, method="auto"), repeat=1)
        rows.append(
            {
                "n_c": n_c,
                "contact_points": 2 * n_c,
                "time": s,
                "steps": r.info["steps"],
                "time_scipy": ss,
                "steps_scipy": rs.info["steps"],
                "t_B": r.metrics["braking_time"],
            }
        )
    return {"drum_mbs_table3": rows}


def _plot(ax, x, y, label, marker="o"):
    ax.loglog(x, y, marker=marker, label=f"{label} (slope {_slope(x, y):.2f})")


def plots(d):
    figs = {}
    fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
    for key, label in (
        ("drum_table4", "TKT-300, Table 4 case, compiled"),
        ("drum_table4_scipy", "TKT-300, Table 4 case, scipy LSODA"),
        ("car_standard", "paper A, standard brake"),
        ("car_differential", "paper A, differential brake"),
    ):
        rows = d["duration"][key]
        _plot(ax, [r["t_end"] for r in rows], [r["time"] for r in rows], label)
    ax.set_xlabel("simulated duration t_end [s]")
    ax.set_ylabel("wall time [s]")
    ax.set_title("cost vs simulated duration", fontsize=10)
    ax.legend(fontsize=8)
    figs["growth_duration"] = fig
    fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
    rows = d["stiffness"]["drum_table3"]
    k = [r["k"] for r in rows]
    _plot(ax, k, [r["time"] for r in rows], "brakelab, compiled")
    _plot(ax, k, [r["time_scipy"] for r in rows], "brakelab, scipy LSODA", "^")
    _plot(ax, k, [r["time_hand_rk45"] for r in rows], "hand-written RK45", "s")
    ax.axvline(rows[2]["k"], color="0.6", lw=0.8, ls="--")
    ax.set_xlabel("contact stiffness k of Eq. (17) [N/m^1.5] (dashed: data/tkt300.toml)")
    ax.set_ylabel("wall time [s]")
    ax.set_title("TKT-300 (Table 3 case): cost vs contact stiffness", fontsize=10)
    ax.legend(fontsize=8)
    figs["growth_stiffness"] = fig
    fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
    rows = d["sweep"]["fig9"]
    n = [r["points"] for r in rows]
    _plot(ax, n, [r["time_serial"] for r in rows], "serial")
    _plot(ax, n, [r["time_pool"] for r in rows], f"process pool, {rows[0]['workers']} workers", "s")
    ax.set_xlabel("number of gap points of the Fig. 9 sweep")
    ax.set_ylabel("wall time [s]")
    ax.set_title("Fig. 9 sweep: cost vs number of points", fontsize=10)
    ax.legend(fontsize=8)
    figs["growth_sweep"] = fig
    fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
    rows = d["contacts"]["disc_table5"]
    n = [r["contact_points"] for r in rows]
    _plot(ax, n, [r["time"] for r in rows], "SIME 45K, compiled")
    _plot(ax, n, [r["time_scipy"] for r in rows], "SIME 45K, scipy LSODA", "s")
    if "drum_mbs_table3" in d["contacts"]:
        rows = d["contacts"]["drum_mbs_table3"]
        n = [r["contact_points"] for r in rows]
        _plot(ax, n, [r["time"] for r in rows], "TKT-300 multibody, compiled", "D")
        _plot(ax, n, [r["time_scipy"] for r in rows], "TKT-300 multibody, scipy", "v")
    ax.set_xlabel("contact points (SIME 45K: pads, Fig. 13; TKT-300: 2 n_c on the linings)")
    ax.set_ylabel("wall time [s]")
    ax.set_title(
        "SIME 45K (Table 5), TKT-300 multibody (Table 3): cost vs contact points", fontsize=10
    )
    ax.legend(fontsize=8)
    figs["growth_contacts"] = fig
    return figs


def table(d) -> str:
    """The Markdown fragment book/performance.md includes."""
    L = [
        "| quantity | model | range | wall time | exponent b (time ~ x^b) |",
        "|---|---|---|---|---|",
    ]
    for key, label in (
        ("drum_table4", "TKT-300, Table 4 case, compiled"),
        ("drum_table4_scipy", "TKT-300, Table 4 case, scipy"),
        ("car_standard", "paper A, standard"),
        ("car_differential", "paper A, differential"),
    ):
        rows = d["duration"][key]
        x, y = [r["t_end"] for r in rows], [r["time"] for r in rows]
        L.append(
            f"| simulated duration | {label} | {x[0]:g}-{x[-1]:g} s | "
            f"{y[0] * 1e3:.0f}-{y[-1] * 1e3:.0f} ms | {_slope(x, y):.2f} |"
        )
    rows = d["stiffness"]["drum_table3"]
    x = [r["k"] for r in rows]
    for key, label in (
        ("time", "TKT-300 brakelab compiled"),
        ("time_scipy", "TKT-300 brakelab scipy"),
        ("time_hand_rk45", "TKT-300 hand RK45"),
    ):
        y = [r[key] for r in rows]
        L.append(
            f"| contact stiffness k | {label} | {x[0]:.2g}-{x[-1]:.2g} N/m^1.5 | "
            f"{y[0] * 1e3:.0f}-{y[-1] * 1e3:.0f} ms | {_slope(x, y):.2f} |"
        )
    rows = d["sweep"]["fig9"]
    x = [r["points"] for r in rows]
    for key, label in (
        ("time_serial", "Fig. 9 serial"),
        ("time_pool", f"Fig. 9 pool of {rows[0]['workers']}"),
    ):
        y = [r[key] for r in rows]
        L.append(
            f"| sweep points | {label} | {x[0]}-{x[-1]} points | "
            f"{y[0] * 1e3:.0f}-{y[-1] * 1e3:.0f} ms | {_slope(x, y):.2f} |"
        )
    rows = d["contacts"]["disc_table5"]
    x = [r["contact_points"] for r in rows]
    for key, label in (("time", "SIME 45K compiled"), ("time_scipy", "SIME 45K scipy")):
        y = [r[key] for r in rows]
        b = f"{_slope(x, y):.2f}" if len(set(x)) > 1 else "-"
        L.append(
            f"| contact points | {label} | {x[0]}-{x[-1]} points | "
            f"{y[0] * 1e3:.0f}-{y[-1] * 1e3:.0f} ms | {b} |"
        )
    rows = d["contacts"].get("drum_mbs_table3", [])
    x = [r["contact_points"] for r in rows]
    for key, label in (
        ("time", "TKT-300 multibody compiled"),
        ("time_scipy", "TKT-300 multibody scipy"),
    ):
        if not rows:
            break
        y = [r[key] for r in rows]
        L.append(
            f"| contact points | {label} | {x[0]}-{x[-1]} points | "
            f"{y[0] * 1e3:.0f}-{y[-1] * 1e3:.0f} ms | {_slope(x, y):.2f} |"
        )
    m = d["machine"]
    L.append("")
    L.append(
        f"Measured by `benchmarks/growth.py` on {m['cpus']} CPUs, Python {m['python']}, "
        f"load average {m['load_before']:.2f} before and {m['load_after']:.2f} after; "
        f"took {d['elapsed']:.0f} s."
    )
    return "\n".join(L) + "\n"


def main() -> int:
    # time the computations, not the results cache (set here, not at import: tests/test_perf
    # imports this module, and an import-time switch turned the results and claim caches
    # off for the whole test session)
    os.environ["BRAKELAB_RESULTS"] = "off"
    t0 = time.perf_counter()
    load0 = os.getloadavg()[0]
    only = sys.argv[1:]  # e.g. "mbs_contacts": only that part, the rest from the
    old = {}  # last growth.json
    if only and (OUT / "growth.json").is_file():
        old = json.loads((OUT / "growth.json").read_text())
    if only:
        d = {k: old[k] for k in ("duration", "stiffness", "sweep", "contacts")}
        d["contacts"] = {**d["contacts"], **mbs_contacts()}
    else:
        d = {
            "duration": duration(),
            "stiffness": stiffness(),
            "sweep": sweep(),
            "contacts": {**contacts(), **mbs_contacts()},
        }
    d["elapsed"] = time.perf_counter() - t0
    d["machine"] = {
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "load_before": load0,
        "load_after": os.getloadavg()[0],
    }
    if only:  # the table's machine line stays the full run's; this part's is kept apart
        d["mbs_contacts_run"] = {"elapsed": d["elapsed"], **d["machine"]}
        d["elapsed"], d["machine"] = old["elapsed"], old["machine"]
    d["exponents"] = {
        "duration": {
            k: _slope([r["t_end"] for r in v], [r["time"] for r in v])
            for k, v in d["duration"].items()
        },
        "stiffness": {
            k: _slope(
                [r["k"] for r in d["stiffness"]["drum_table3"]],
                [r[k] for r in d["stiffness"]["drum_table3"]],
            )
            for k in ("time", "time_scipy", "time_hand_rk45")
        },
        "sweep": {
            k: _slope([r["points"] for r in d["sweep"]["fig9"]], [r[k] for r in d["sweep"]["fig9"]])
            for k in ("time_serial", "time_pool")
        },
    }
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "growth.json").write_text(json.dumps(d, indent=1) + "\n")
    plt.rcParams["svg.hashsalt"] = "brakelab"  # stable SVG ids
    for name, fig in plots(d).items():
        fig.savefig(OUT / f"{name}.png", dpi=100)
        fig.savefig(OUT / f"{name}.svg", metadata={"Date": None})
        plt.close(fig)
    (OUT / "growth_table.inc").write_text(table(d))
    print(table(d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
