"""Run every benchmark, print the figures, the peer ratios, and compare with the baseline.

    .venv/bin/python benchmarks/run.py                 # run all, print, compare (~6 min)
    .venv/bin/python benchmarks/run.py --save-baseline # make this run the baseline
    .venv/bin/python benchmarks/run.py -k widget       # only benchmarks matching "widget"
    .venv/bin/python benchmarks/run.py -k browser      # only the browser test's figures
    .venv/bin/python benchmarks/run.py --peers         # only the peers, with the ratio table
    .venv/bin/python benchmarks/run.py --quick         # without reproduce and chapters

The benchmarks are the ``bench_*.py`` files beside this one (pytest-benchmark):
``bench_codegen`` (derivation and code generation, cold and cached), ``bench_models``
(one RHS evaluation, one simulation per model, widget updates, Fig. 9 sweeps),
``bench_widgets`` (every slider panel's move: solve, draw, encode), ``bench_startup``
(the CLI process against importing numpy + scipy + matplotlib), ``bench_chapters``
(Run All of every notebook, cold and warm), ``bench_reproduce`` (the whole ``brakelab
reproduce``, cold and warm cache), ``bench_peers`` (brakelab vs hand-written numpy and
PyDy; the TKT-300's compiled and scipy paths vs a hand-written RK45),
``bench_closed_form``, ``bench_car``, ``bench_brakes``. Figures are named
``file::test``. The browser test (tests/browser/test_browser_lab.py) writes the slider
latencies it measured to ``benchmarks/results/browser_sliders.json``; they are shown as
``browser::...`` figures (with the panel's in-process split) whenever that file exists.
The baseline is ``benchmarks/baseline.json``: one median per benchmark, in seconds, with
the machine and the load it was taken at. A figure more than ``--worse`` times its
baseline (default 1.3: run-to-run noise on a shared 2-core machine is about +-15 %) is
reported as worse, and the exit status is 1. The peer table: every benchmark of a group
named ``peers: ...`` as a ratio to the group's brakelab entry (> 1: slower than
brakelab).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
BASELINE = HERE / "baseline.json"
BOOK = HERE.parent / "book" / "performance"

#: speed targets (issue 14): (figure or prefix*, limit [s], what, peer figure or None);
#: a figure meets its target when its median is at most the limit; the peer, measured
#: in the same run, is what the figure cannot go below (the import floor)
TARGETS = [
    ("browser::*", 0.100, "slider move -> updated plot in the DOM, JupyterLab in Chromium", None),
    ("bench_widgets::test_move[*", 0.100, "one slider move in-process (solve, draw, encode)", None),
    ("bench_widgets::test_solve[paper_A]", 0.020, "paper A panel: solve", None),
    ("bench_widgets::test_draw[paper_A]", 0.030, "paper A panel: draw", None),
    (
        "bench_chapters::test_run_all_cold_then_warm[*",
        10.0,
        "Run All of a chapter, warm cache",
        "bench_chapters::test_run_all_floor",
    ),
    (
        "bench_reproduce::test_reproduce_warm",
        10.0,
        "brakelab reproduce, warm cache",
        "bench_reproduce::test_reproduce_warm_floor",
    ),
    (
        "bench_reproduce::test_reproduce_cold",
        60.0,
        "brakelab reproduce, cold cache",
        "bench_reproduce::test_reproduce_warm",
    ),
]
#: ratio targets: (slow figure, fast figure, minimum slow/fast, what)
RATIO_TARGETS = [
    (
        "bench_peers::test_drum_solve_hand_rk45",
        "bench_peers::test_drum_solve_brakelab",
        10.0,
        "TKT-300 braking >= 10x faster than the hand-written RK45",
    ),
    (
        "bench_peers::test_mbs_solve_kane_rk45",
        "bench_peers::test_mbs_solve_brakelab",
        10.0,
        "multibody TKT-300 braking >= 10x faster than the PyDy-like Kane/RK45 peer",
    ),
    (
        "bench_peers::test_located_scalar",
        "bench_peers::test_located_brakelab",
        5.0,
        "drum panel's located peaks >= 5x faster than the scalar Brent/bisection search",
    ),
]
#: ratio limits: (figure, peer figure, maximum figure/peer, what)
MAX_RATIO_TARGETS = [
    *[
        (
            f"bench_chapters::test_run_all_cold[{n}]",
            f"bench_chapters::test_run_all_cold_then_warm[{n}]",
            2.0,
            f"first Run All of {n}, empty cache <= 2x its warm Run All",
        )
        for n in ("A_differential_brake", "B_closed_form", "B_multibody_drum", "B_multibody_disc")
    ],
    *[
        (
            f"bench_cold::test_variant_cold[{n}]",
            f"bench_cold::test_variant_warm[{n}]",
            3.0,
            f"first run of a multibody variant ({n}), empty cache <= 3x the same command warm",
        )
        for n in ("drum_n_c_4", "drum_bushings_off", "disc_levercam_off")
    ],
    (
        "bench_reproduce::test_reproduce_cold",
        "bench_reproduce::test_reproduce_warm",
        10.0,
        "brakelab reproduce, empty cache <= 10x the same command warm (issue 23)",
    ),
    (
        "bench_startup::test_startup_brakelab",
        "bench_startup::test_startup_imports",
        1.5,
        "brakelab simulate drum-brake --json <= 1.5x importing numpy + scipy + matplotlib",
    ),
]
#: where tests/browser/test_browser_lab.py writes what it measured (not tracked)
BROWSER = HERE / "results" / "browser_sliders.json"
#: the stages of a move in the browser, as that test names them (its STAGES)
BROWSER_STAGES = ("to_kernel", "kernel", "from_kernel", "widget", "decode")


def browser_figures(path: Path = BROWSER) -> dict:
    """The browser test's slider latencies as figures ``browser::<notebook>::widget<i>``
    (median = slider change -> updated plot in the DOM [s]; the in-process split solve,
    redraw, draw, encode as the panel reported it; transfer = the rest)."""
    if not path.is_file():
        return {}
    raw = json.loads(path.read_text())
    out = {}
    for name, r in raw.get("panels", {}).items():
        out[f"browser::{name}"] = {
            "median": r["latency"],
            "min": r["latency"],
            "rounds": 1,
            "group": None,
            "split": r.get("split", {}),
            "stages": r.get("stages", {}),
        }
    return out


def run(select: str | None, files=None) -> dict:
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "bench.json"
        targets = [str(HERE / f) for f in files] if files else [str(HERE)]
        cmd = [
            sys.executable,
            "-m",
            "pytest",
            *targets,
            "-q",
            "-p",
            "no:cacheprovider",
            "--benchmark-only",
            f"--benchmark-json={out}",
            "-o",
            "python_files=bench_*.py",
            "--benchmark-columns=min,median,max,rounds",
            "--benchmark-sort=name",
            "-o",
            "addopts=",
            "-W",
            "ignore::DeprecationWarning",
        ]
        if select:
            cmd += ["-k", select]
        p = subprocess.run(cmd, cwd=HERE.parent)
        if p.returncode == 5 and not out.is_file():  # -k matched no benchmark (-k browser:
            return {}  # the browser test's figures alone)
        if not out.is_file():
            sys.exit(p.returncode or 1)
        data = json.loads(out.read_text())
    res = {}
    for b in data["benchmarks"]:
        file = b["fullname"].split("::")[0].rsplit("/", 1)[-1].removesuffix(".py")
        res[f"{file}::{b['name']}"] = {
            "median": b["stats"]["median"],
            "min": b["stats"]["min"],
            "rounds": b["stats"]["rounds"],
            "group": b.get("group"),
        }
    return res


def machine() -> dict:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    return {
        "python": platform.python_version(),
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
        "load_1min": load,
    }


def fmt(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:10.2f} us"
    return f"{s * 1e3:10.3f} ms" if s < 10 else f"{s:10.2f} s "


def peer_table(res: dict) -> list[str]:
    """Lines of the ratio table: each peers group relative to its brakelab entry."""
    groups: dict = {}
    for name, r in res.items():
        if (r.get("group") or "").startswith("peers"):
            groups.setdefault(r["group"], []).append((name, r["median"]))
    lines = []
    for g, rows in sorted(groups.items()):
        ref = next((m for n, m in rows if "brakelab]" in n or n.endswith("_brakelab")), None)
        lines.append(f"\n{g}")
        for n, m in sorted(rows, key=lambda x: x[1]):
            ratio = f"{m / ref:8.2f} x brakelab" if ref else ""
            lines.append(f"  {n.split('::', 1)[1]:<52} {fmt(m)} {ratio}")
    return lines


def _matches(name: str, pattern: str) -> bool:
    return name.startswith(pattern[:-1]) if pattern.endswith("*") else name == pattern


def target_lines(res: dict) -> list[str]:
    """One line per speed target whose figures were measured: met or missed."""
    out = []
    for pattern, limit, what, peer in TARGETS:
        for name in sorted(n for n in res if _matches(n, pattern)):
            v = res[name]["median"]
            which = name.split("::", 1)[1]
            vs = (
                f"; peer {peer.split('::', 1)[1]} {fmt(res[peer]['median']).strip()}"
                if peer in res
                else ""
            )
            out.append(
                f"  {'met   ' if v <= limit else 'MISSED'} {what} ({which}): "
                f"{fmt(v).strip()} (target {fmt(limit).strip()}{vs})"
            )
    for slow, fast, ratio, what in RATIO_TARGETS:
        if slow in res and fast in res:
            r = res[slow]["median"] / res[fast]["median"]
            out.append(f"  {'met   ' if r >= ratio else 'MISSED'} {what}: {r:.1f}x")
    for fig, peer, ratio, what in MAX_RATIO_TARGETS:
        if fig in res and peer in res:
            r = res[fig]["median"] / res[peer]["median"]
            out.append(f"  {'met   ' if r <= ratio else 'MISSED'} {what}: {r:.2f}x")
    return out


def target_table(res: dict) -> list[str]:
    """Markdown rows: every target with its measured figure (and its peer's, for ratios)."""
    L = ["| target | figure | measured | limit | |", "|---|---|---|---|---|"]
    for pattern, limit, what, peer in TARGETS:
        for name in sorted(n for n in res if _matches(n, pattern)):
            v = res[name]["median"]
            vs = (
                f" vs peer `{peer.split('::', 1)[1]}` {fmt(res[peer]['median']).strip()}"
                if peer in res
                else ""
            )
            L.append(
                f"| {what} | `{name.split('::', 1)[1]}`{vs} | {fmt(v).strip()} | "
                f"{fmt(limit).strip()} | {'met' if v <= limit else '**missed**'} |"
            )
    for slow, fast, ratio, what in RATIO_TARGETS:
        if slow in res and fast in res:
            r = res[slow]["median"] / res[fast]["median"]
            L.append(
                f"| {what} | `{fast.split('::', 1)[1]}` {fmt(res[fast]['median']).strip()}"
                f" vs peer `{slow.split('::', 1)[1]}` {fmt(res[slow]['median']).strip()} | "
                f"{r:.1f}x | >= {ratio:g}x | {'met' if r >= ratio else '**missed**'} |"
            )
    for fig, peer, ratio, what in MAX_RATIO_TARGETS:
        if fig in res and peer in res:
            r = res[fig]["median"] / res[peer]["median"]
            L.append(
                f"| {what} | `{fig.split('::', 1)[1]}` {fmt(res[fig]['median']).strip()} "
                f"vs peer `{peer.split('::', 1)[1]}` {fmt(res[peer]['median']).strip()} | "
                f"{r:.2f}x | <= {ratio:g}x | {'met' if r <= ratio else '**missed**'} |"
            )
    return L


def panel_table(res: dict) -> list[str]:
    """Markdown rows: each slider panel's move split in-process (bench_widgets) and, where
    the browser test ran, its latency in the browser and what the browser's side took."""
    names = sorted(
        {n.split("[", 1)[1].rstrip("]") for n in res if n.startswith("bench_widgets::test_move[")}
    )
    L = ["| panel | solve | draw | encode | move (in-process) |", "|---|---|---|---|---|"]
    for p in names:
        row = [
            res.get(f"bench_widgets::test_{k}[{p}]", {}).get("median")
            for k in ("solve", "draw", "encode", "move")
        ]
        L.append(f"| {p} | " + " | ".join("-" if v is None else fmt(v).strip() for v in row) + " |")
    br = sorted(n for n in res if n.startswith("browser::"))
    if br:
        L += [
            "",
            "In JupyterLab in headless Chromium (tests/browser/test_browser_lab.py): "
            "slider moved -> new figure in the DOM (median of the moves), the split the "
            "panel reported for that move, and the stages the page and the kernel's "
            "messages show (medians each; to kernel: the pointer event to the kernel "
            "starting on the value; kernel: until it sent the figure; from kernel: the "
            "figure's way to the page; widget: into the `<img>`; decode: until it "
            "loaded):",
            "",
            "| panel | in the DOM | solve | redraw | draw | encode | to kernel | kernel "
            "| from kernel | widget | decode |",
            "|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for n in br:
            r = res[n]
            sp, st = r.get("split", {}), r.get("stages", {})
            cells = [sp.get(k) for k in ("solve", "redraw", "draw", "encode")]
            cells += [st.get(k) for k in BROWSER_STAGES]
            L.append(
                f"| {n.split('::', 1)[1]} | {fmt(r['median']).strip()} | "
                + " | ".join("-" if v is None else fmt(v).strip() for v in cells)
                + " |"
            )
    return L


def write_book_fragment(results: dict, m: dict) -> None:
    """``book/performance/benchmarks.inc``: targets, the panels' split, every benchmark and
    the peers as Markdown tables (the book page includes it; the numbers are the
    measured ones, never typed)."""
    L = ["Speed targets (issue 14), each against its limit or its peer in the same run:", ""]
    L += target_table(results)
    L += ["", "Slider panels, one move:", ""] + panel_table(results)
    L += ["", "Every benchmark (median):", "", "| benchmark | median |", "|---|---|"]
    for name, r in sorted(results.items()):
        if not (r.get("group") or "").startswith("peers"):
            L.append(f"| `{name}` | {fmt(r['median']).strip()} |")
    L += ["", "Peers (median, and the ratio to brakelab in the same group; > 1 is slower):", ""]
    L += ["| group | version | median | x brakelab |", "|---|---|---|---|"]
    groups: dict = {}
    for name, r in results.items():
        if (r.get("group") or "").startswith("peers"):
            groups.setdefault(r["group"], []).append((name, r["median"]))
    for g, rows in sorted(groups.items()):
        ref = next((v for n, v in rows if "brakelab]" in n or n.endswith("_brakelab")), None)
        for n, v in sorted(rows, key=lambda x: x[1]):
            L.append(
                f"| {g.removeprefix('peers: ')} | `{n.split('::', 1)[1]}` | "
                f"{fmt(v).strip()} | {v / ref:.2f} |"
                if ref
                else ""
            )
    L += [
        "",
        f"Baseline taken with `benchmarks/run.py --save-baseline` on {m['cpus']} CPUs "
        f"(Python {m['python']}), load average {m['load_1min_before']:.2f} before and "
        f"{m['load_1min']:.2f} after (the machine is shared: the ratios to a peer in the "
        "same run are what to compare).",
    ]
    BOOK.mkdir(parents=True, exist_ok=True)
    (BOOK / "benchmarks.inc").write_text("\n".join(L) + "\n")


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--save-baseline", action="store_true")
    a.add_argument("--worse", type=float, default=1.3)
    a.add_argument("-k", dest="select", default=None)
    a.add_argument("--peers", action="store_true", help="only bench_peers.py, with the table")
    a.add_argument("--quick", action="store_true", help="skip reproduce and chapters")
    args = a.parse_args(argv)
    files = None
    if args.peers:
        files = ["bench_peers.py"]
    elif args.quick:
        files = sorted(
            p.name
            for p in HERE.glob("bench_*.py")
            if p.name not in ("bench_reproduce.py", "bench_chapters.py")
        )
    load0 = machine()["load_1min"]
    res = run(args.select, files)
    if not args.select or "browser" in args.select:
        res.update(browser_figures())
    base = json.loads(BASELINE.read_text()) if BASELINE.is_file() else {"results": {}}
    worse = []
    print(f"\n{'benchmark':<66} {'median':>13} {'baseline':>13} {'ratio':>7}")
    for name, r in sorted(res.items()):
        b = base["results"].get(name)
        ratio = r["median"] / b["median"] if b else None
        flag = ""
        if ratio is not None and ratio > args.worse:
            flag = "  WORSE"
            worse.append(name)
        print(
            f"{name:<66} {fmt(r['median'])} {fmt(b['median']) if b else ' ' * 13} "
            f"{'' if ratio is None else f'{ratio:7.2f}'}{flag}"
        )
    table = peer_table(res)
    if table:
        print("\npeers (median; ratio to brakelab in the same group):" + "\n".join(table))
    tlines = target_lines(res)
    if tlines:
        print("\nspeed targets:\n" + "\n".join(tlines))
    m = machine()
    print(
        f"\nload average (1 min): {load0:.2f} before, {m['load_1min']:.2f} after; {m['cpus']} cpus"
    )
    if args.save_baseline:
        merged = {
            **base.get("results", {}),
            **{
                k: {
                    "median": v["median"],
                    "min": v["min"],
                    "group": v.get("group"),
                    **({"split": v["split"]} if v.get("split") else {}),
                }
                for k, v in res.items()
            },
        }
        BASELINE.write_text(
            json.dumps(
                {"machine": {**m, "load_1min_before": load0}, "results": merged},
                indent=1,
                sort_keys=True,
            )
            + "\n"
        )
        print(f"\nbaseline written: {BASELINE.name} ({len(merged)} figures)")
        write_book_fragment(merged, {**m, "load_1min_before": load0})
        return 0
    if worse:
        print(
            f"\n{len(worse)} figure(s) worse than {args.worse}x the baseline: " + ", ".join(worse)
        )
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
