"""The profile behind a speed target: where a whole command spends its time.

    .venv/bin/python benchmarks/profiles.py reproduce-cold   # ~3-10 min (profiled, cold)
    .venv/bin/python benchmarks/profiles.py reproduce-warm
    .venv/bin/python benchmarks/profiles.py chapter notebooks/B_multibody_drum.ipynb
    .venv/bin/python benchmarks/profiles.py reproduce-cold --from FILE.prof   # summarise

Each workload runs under cProfile in a fresh process with its own cache folder
(``reproduce-cold``: empty; ``reproduce-warm`` and ``chapter``: filled by one run
first, or ``--cache DIR``). ``chapter`` executes the notebook's code cells in one
namespace, in order, as Run All does (outside a kernel: what the kernel adds is measured by
``bench_chapters::test_run_all_floor``) and also times each cell. The summary, the
brakelab functions and the library calls with the largest cumulative time and their
share of the whole, goes to ``book/performance/profile_<workload>.inc`` (the
Performance page includes it). cProfile slows Python-heavy code (sympy) more than
compiled code, so the shares are what to read, not the absolute times.
"""

from __future__ import annotations

import argparse
import json
import os
import pstats
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
OUT = ROOT / "book" / "performance"
TOP = 12

#: functions that name a phase (inclusive time), each shown when present
PHASES = [
    ("brakelab/report/build.py", "run_claims", "all claims"),
    ("brakelab/reproduction/drum_mbs_evidence.py", "evidence", "paper's drum (MBS): evidence"),
    (
        "brakelab/numeric/drum_brake_mbs.py",
        "_generated",
        "  of it: MBS derivation + code generation (sympy)",
    ),
    (
        "brakelab/numeric/drum_brake_mbs.py",
        "simulate",
        "  of it: MBS simulations (the first of each variant derives)",
    ),
    ("brakelab/reproduction/disc_mbs_evidence.py", "evidence", "the 45K (MBS): evidence"),
    ("numba/core/dispatcher.py", "_compile_for_args", "numba compile (first call of each kernel)"),
    ("sympy/simplify/simplify.py", "simplify", "sympy simplify"),
    ("scipy/integrate/_ivp/ivp.py", "solve_ivp", "scipy solve_ivp"),
    ("matplotlib/figure.py", "savefig", "matplotlib savefig"),
    ("brakelab/plots/render.py", "render", "figure cache (inclusive of misses)"),
    ("brakelab/report/claim_cache.py", "load", "claim cache loads"),
]

_CHAPTER = r"""
import cProfile, json, sys, time, nbformat
nb = nbformat.read(sys.argv[1], as_version=4)
ns = {"__name__": "__main__"}
times = []
pr = cProfile.Profile()
for i, c in enumerate(nb.cells):
    if c.cell_type != "code":
        continue
    src = "\n".join(l for l in c.source.splitlines() if not l.lstrip().startswith(("%", "!")))
    t0 = time.perf_counter()
    pr.enable()
    exec(compile(src, f"<cell {i}>", "exec"), ns)
    pr.disable()
    first = [l for l in c.source.splitlines()            # the first line, not a test marker
             if l.strip() and not l.lstrip().startswith("# NBVAL_")]
    times.append((time.perf_counter() - t0, i, first[0][:60] if first else ""))
pr.dump_stats(sys.argv[2])
json.dump(times, open(sys.argv[3], "w"))
"""


def _env(cache: Path) -> dict:
    env = {**os.environ, "BRAKELAB_CACHE": str(cache), "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}
    env.pop("BRAKELAB_RESULTS", None)
    return env


def _reproduce(out: Path, cache: Path, prof: Path | None = None) -> float:
    """One ``brakelab reproduce`` with ``--jobs 1``: every claim and heavy result in this
    one profiled process (the default computes the heavy ones in workers cProfile would
    not see)."""
    pre = [sys.executable] + (["-m", "cProfile", "-o", str(prof)] if prof else [])
    t0 = time.perf_counter()
    subprocess.run(
        pre
        + ["-m", "brakelab.cli", "reproduce", "--out", str(out), "--no-progress", "--jobs", "1"],
        env=_env(cache),
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        check=False,
    )
    return time.perf_counter() - t0


def _key(func) -> str:
    file, line, name = func
    return f"{file.split('site-packages/')[-1].split(str(ROOT) + '/')[-1]}:{line}({name})"


def summarise(prof: Path, title: str, cells=None) -> list[str]:
    st = pstats.Stats(str(prof))
    total = max(v[3] for v in st.stats.values())
    L = [
        f"{title}: {total:.1f} s under cProfile.",
        "",
        "| phase | cumulative | share |",
        "|---|---|---|",
    ]
    for file, name, what in PHASES:
        cum = sum(
            v[3]
            for (f, _, n), v in st.stats.items()
            if f.endswith(file)
            and n == name
            and not any(c[0].endswith(file) and c[2] == name for c in v[4])
        )
        if cum > 0:
            L.append(f"| {what} (`{name}`) | {cum:.1f} s | {100 * cum / total:.0f} % |")
    own = sorted(
        (
            (v[3], k)
            for k, v in st.stats.items()
            if "/brakelab/" in k[0] and not k[2].startswith("<")
        ),
        reverse=True,
    )
    seen, rows = set(), []
    for cum, k in own:
        if (
            k[2] in ("wrapper", "main", "cmd_reproduce", "write_report", "run_claims", "_run_each")
            or (k[0], k[2]) in seen
        ):
            continue
        seen.add((k[0], k[2]))
        rows.append(f"| `{_key(k)}` | {cum:.1f} s | {100 * cum / total:.0f} % |")
        if len(rows) == TOP:
            break
    L += [
        "",
        "brakelab functions with the largest cumulative time:",
        "",
        "| function | cumulative | share |",
        "|---|---|---|",
    ] + rows
    if cells:
        L += [
            "",
            "Cells by wall time (executed in order in one process, profiled):",
            "",
            "| cell | first line | wall |",
            "|---|---|---|",
        ]
        for t, i, first in sorted(cells, reverse=True)[:8]:
            first = first.replace("|", "\\|")
            L.append(f"| {i} | `{first}` | {t:.2f} s |")
    return L


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("workload", choices=["reproduce-cold", "reproduce-warm", "chapter"])
    a.add_argument("notebook", nargs="?", default="notebooks/B_multibody_drum.ipynb")
    a.add_argument("--from", dest="prof", default=None, help="summarise this .prof file")
    a.add_argument(
        "--cache",
        default=None,
        help="a filled cache folder for the warm workloads (default: a new one, "
        "filled by one unprofiled run first)",
    )
    args = a.parse_args(argv)
    cells = None
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        prof = Path(args.prof) if args.prof else d / "run.prof"
        if args.workload == "reproduce-cold" and not args.prof:
            _reproduce(d / "out", d / "cache", prof)
        cache = Path(args.cache) if args.cache else d / "cache"
        if args.workload == "reproduce-warm" and not args.prof:
            if not args.cache:
                _reproduce(d / "out0", cache)
            _reproduce(d / "out", cache, prof)
        elif args.workload == "chapter":
            nb = str((ROOT / args.notebook).resolve())
            for _ in range(1 if args.cache else 2):  # the first run fills the cache
                subprocess.run(
                    [sys.executable, "-c", _CHAPTER, nb, str(prof), str(d / "c")],
                    env=_env(cache),
                    cwd=d,
                    check=True,
                    stdout=subprocess.DEVNULL,
                )
            cells = json.loads((d / "c").read_text())
        title = {
            "reproduce-cold": "`brakelab reproduce --jobs 1`, empty cache",
            "reproduce-warm": "`brakelab reproduce`, warm cache",
            "chapter": f"Run All of `{Path(args.notebook).name}`, warm cache",
        }[args.workload]
        lines = summarise(prof, title, cells)
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / f"profile_{args.workload.replace('-', '_')}.inc").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
