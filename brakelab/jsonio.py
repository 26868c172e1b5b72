"""Output of brakelab (CLI, report, studies, caches): JSON text, atomic file writes and
output paths checked before the long work starts.

JSON: numpy values as numbers, non-finite floats as ``null`` (JSON has no inf or
nan; a metric shown to a user is checked finite before, see
:func:`brakelab.simulate.check_metrics`).

Atomic writes: :func:`atomic_write_text` / :func:`atomic_write_bytes` write a
temporary file in the target's own folder and ``os.replace`` it onto the target, so a
reader sees the old file or the new one, never a half-written one (a rename within one
file system is atomic on POSIX and Windows).
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

from brakelab.errors import OutputPathError


def clean(x):
    """``x`` with every non-finite float replaced by ``None``, recursively."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [clean(v) for v in x]
    return x


def _default(x):
    try:
        import numpy as np

        if isinstance(x, np.generic):
            return clean(x.item())
        if isinstance(x, np.ndarray):
            return clean(x.tolist())
    except ImportError:  # pragma: no cover
        pass
    return str(x)


def dumps(obj, indent: int = 2) -> str:
    """``obj`` as JSON text (see the module docstring).

    >>> import numpy as np
    >>> dumps({"a": float("nan"), "b": np.float64(1.5)}, indent=None)
    '{"a": null, "b": 1.5}'
    """
    return json.dumps(clean(obj), indent=indent, default=_default, allow_nan=False)


# --- atomic writes -----------------------------------------------------------------------
def _umask() -> int:
    old = os.umask(0o022)
    os.umask(old)
    return old


_MODE = 0o666 & ~_umask()  # what open(path, "w") would give a new file


def atomic_write_bytes(path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, then
    ``os.replace``). Raises :class:`~brakelab.errors.OutputPathError` (one line) if the
    folder is missing or not writable, or the disk is full.

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.txt"
    >>> _ = atomic_write_bytes(f, b"one")
    >>> f.read_bytes(), sorted(p.name for p in f.parent.iterdir())
    (b'one', ['x.txt'])
    """
    p = Path(path)
    if p.exists() and not p.is_file():  # never replace /dev/null or a folder
        raise OutputPathError(f"cannot write {p}: it exists and is not a regular file")
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, _MODE)
        os.replace(tmp, p)
        tmp = None
    except OSError as e:
        raise OutputPathError(f"cannot write {p}: {e.strerror or e}") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
    return p


def atomic_write_text(path, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically (see :func:`atomic_write_bytes`)."""
    return atomic_write_bytes(path, text.encode(encoding))


# --- output paths checked before the work -------------------------------------------------
def check_output_file(path, flag: str) -> Path:
    """Check that a file can be written at ``path`` (given with option ``flag``).

    Refused with one line: a directory at ``path``, a missing folder, a file where a
    folder should be, a folder or file without write permission.
    """
    p = Path(path)
    where = f"{flag} {p}"
    if str(path).strip() == "":
        raise OutputPathError(f"{flag}: an empty path is not allowed: give a file name")
    if p.is_dir():
        raise OutputPathError(f"{where}: is a directory; give a file name")
    if str(path).endswith(("/", os.sep)):
        raise OutputPathError(f"{flag} {path}: ends with '/', a folder; give a file name")
    if p.exists() and not p.is_file():
        raise OutputPathError(
            f"{where}: exists and is not a regular file (a device or a pipe); give a file name"
        )
    parent = p.parent
    if not parent.exists():
        _refuse_ancestors(parent, where)
        raise OutputPathError(f"{where}: the folder {parent} does not exist; create it first")
    if not parent.is_dir():
        raise OutputPathError(f"{where}: {parent} is a file, not a folder")
    if p.exists() and not os.access(p, os.W_OK):
        raise OutputPathError(f"{where}: the file is not writable")
    _probe(parent, where)
    return p


def check_output_dir(path, flag: str) -> Path:
    """Check that ``path`` is, or can be made, a writable folder (option ``flag``)."""
    p = Path(path)
    where = f"{flag} {p}"
    if str(path).strip() == "":
        raise OutputPathError(f"{flag}: an empty path is not allowed: give a folder")
    if p.exists():
        if not p.is_dir():
            raise OutputPathError(f"{where}: is a file, not a folder")
        _probe(p, where)
        return p
    _refuse_ancestors(p, where)
    return p


def _refuse_ancestors(p: Path, where: str) -> None:
    """The nearest existing ancestor of ``p`` must be a writable folder."""
    a = p.absolute()
    for anc in a.parents:
        if anc.exists():
            if not anc.is_dir():
                raise OutputPathError(f"{where}: {anc} is a file, not a folder")
            _probe(anc, where)
            return


def _probe(folder: Path, where: str) -> None:
    """Create and remove a temporary file in ``folder``: the one test of writability that
    also holds for root, read-only mounts and special file systems."""
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".brakelab-probe.", suffix=".tmp")
        os.close(fd)
        os.unlink(tmp)
    except OSError as e:
        raise OutputPathError(
            f"{where}: cannot write in {folder} ({e.strerror or type(e).__name__})"
        ) from None
