"""Execute the notebooks in place and store them clean.

    python tools/execute_notebooks.py [notebooks/NAME.ipynb ...]

Runs every cell (nbclient, kernel ``python3``), then removes what changes from run to
run or does not belong in the repository: execution timings, widget state, stray cell
metadata. Outputs stay, so the notebooks read well on GitHub and in the book, and nbval
compares the printed numbers against them.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
KEEP_CELL_META = {"tags"}


def clean(nb) -> None:
    nb.metadata.pop("widgets", None)
    nb.metadata = {k: v for k, v in nb.metadata.items() if k in ("kernelspec", "language_info")}
    for i, c in enumerate(nb.cells):
        c.metadata = {k: v for k, v in c.metadata.items() if k in KEEP_CELL_META}
        c.id = f"c{i:02d}"  # stable ids: no churn in diffs


def execute(path: Path, timeout: int = 600) -> float:
    nb = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=timeout, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    dt = time.perf_counter() - t0
    clean(nb)
    nbformat.write(nb, path, version=4)
    return dt


def main(argv) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip())
        return 0
    paths = [Path(a) for a in argv] or sorted((ROOT / "notebooks").glob("*.ipynb"))
    for p in paths:
        if p.suffix != ".ipynb" or not p.is_file():
            print(f"execute_notebooks: error: {p}: not a notebook file (NAME.ipynb)",
                  file=sys.stderr)
            return 2
    for p in paths:
        print(f"{p.name}: {execute(p):.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
