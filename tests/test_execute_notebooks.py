"""``tools/execute_notebooks.py`` stores a notebook that JupyterLab opens unmodified.

JupyterLab writes the running kernel's spec (name, display name, language) into a
notebook it opens and the kernel's ``language_info`` when the kernel starts; a stored
value that differs marks the notebook "modified" at once (seen in a real JupyterLab 4:
nbformat's ``display_name`` "Python 3" against the kernel's "Python 3 (ipykernel)")."""

import importlib.util
import json
import platform
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location(
        "execute_notebooks", ROOT / "tools" / "execute_notebooks.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_stored_notebook_carries_the_kernels_own_spec(tmp_path):
    import nbformat
    from jupyter_client.kernelspec import KernelSpecManager

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("print(1 + 1)")])
    nb.metadata["kernelspec"] = {
        "display_name": "Python 3",
        "language": "python",
        "name": "python3",
    }  # what the chapters stored before
    nb.metadata["widgets"] = {"state": {}}
    path = tmp_path / "t.ipynb"
    nbformat.write(nb, str(path))
    _tool().execute(path)
    stored = json.loads(path.read_text(encoding="utf-8"))
    ks = KernelSpecManager().get_kernel_spec("python3")  # what JupyterLab reads
    assert stored["metadata"]["kernelspec"] == {
        "display_name": ks.display_name,
        "language": ks.language,
        "name": "python3",
    }
    assert stored["metadata"]["language_info"]["version"] == platform.python_version()
    assert set(stored["metadata"]) == {"kernelspec", "language_info"}  # no widget state
    out = stored["cells"][0]["outputs"][0]
    assert "".join(out["text"]) == "2\n"
    assert stored["cells"][0]["id"] == "c00" and "execution" not in stored["cells"][0]["metadata"]
