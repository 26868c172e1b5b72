"""Execute the notebooks in place and store them clean.

    python tools/execute_notebooks.py [notebooks/NAME.ipynb ...]

Runs every cell (nbclient, kernel ``python3``), then removes what changes from run to
run or does not belong in the repository: execution timings, widget state, stray cell
metadata. Outputs stay, so the notebooks read well on GitHub and in the book, and nbval
compares the printed numbers against them.

The notebook's ``kernelspec`` is stored as the kernel's own spec says it
(``display_name`` "Python 3 (ipykernel)", not nbformat's "Python 3"): JupyterLab writes
the running kernel's spec into the notebook when it opens it, and a value that differs
marks every chapter "modified" the moment it is opened. (``language_info`` is the
kernel's reply, stored by nbclient; a reader's different Python version still changes
it on open.)
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
KEEP_CELL_META = {"tags"}


KERNEL = "python3"


def kernelspec(name: str = KERNEL) -> dict:
    """The notebook metadata JupyterLab writes for kernel ``name`` (its installed spec)."""
    from jupyter_client.kernelspec import KernelSpecManager

    ks = KernelSpecManager().get_kernel_spec(name)
    return {"display_name": ks.display_name, "language": ks.language, "name": name}


def clean(nb, kernel: str = KERNEL) -> None:
    nb.metadata.pop("widgets", None)
    nb.metadata = {k: v for k, v in nb.metadata.items() if k in ("kernelspec", "language_info")}
    nb.metadata["kernelspec"] = kernelspec(kernel)  # as JupyterLab would write it on open
    for i, c in enumerate(nb.cells):
        c.metadata = {k: v for k, v in c.metadata.items() if k in KEEP_CELL_META}
        c.id = f"c{i:02d}"  # stable ids: no churn in diffs


def execute(path: Path, timeout: int = 600) -> float:
    nb = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(
        nb, timeout=timeout, kernel_name=KERNEL, resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    dt = time.perf_counter() - t0
    clean(nb, KERNEL)
    nbformat.write(nb, path, version=4)
    return dt


def main(argv) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip())
        return 0
    paths = [Path(a) for a in argv] or sorted((ROOT / "notebooks").glob("*.ipynb"))
    for p in paths:
        if p.suffix != ".ipynb" or not p.is_file():
            print(
                f"execute_notebooks: error: {p}: not a notebook file (NAME.ipynb)", file=sys.stderr
            )
            return 2
    for p in paths:
        print(f"{p.name}: {execute(p):.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
