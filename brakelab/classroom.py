"""Giving the workbook to a class: a student workspace, JupyterLab in it, checked inputs.

``brakelab lab [--dir WORKSPACE] [--reset] [--port N] [--no-browser] [--dry-run]``
copies the chapters (``notebooks/*.ipynb``) into a workspace and starts JupyterLab
there, on 127.0.0.1 only.
A student's edits are never overwritten: new chapters are added, existing ones kept.
``--reset`` restores the pristine copies (the student's changed files are moved to
``.brakelab-backup/<time>/`` first, never deleted).

``brakelab check-params FILE [--model NAME]`` (and :func:`check_file`, callable from a
notebook) validates a student's parameter file with exactly the loading the CLI uses:
the same one-line errors naming the parameter, the value, the unit and what is allowed.
"""

from __future__ import annotations

import filecmp
import os
import shutil
import sys
import time
from pathlib import Path

from brakelab.errors import BrakelabError, DataFileError

#: the repository (an editable install) holding notebooks/ and data/
SOURCE = Path(__file__).resolve().parents[1]
#: the chapters inside an installed wheel (``pyproject.toml``: notebooks/ force-included
#: as ``brakelab/_notebooks``), so ``pip install .`` carries them as a clone does
PACKAGED = Path(__file__).resolve().parent / "_notebooks"
DEFAULT_WORKSPACE = "brakelab-workspace"
BACKUP = ".brakelab-backup"


def notebooks_dir() -> Path:
    """Where the pristine chapters are: packaged with an installed wheel
    (:data:`PACKAGED`), else ``notebooks/`` of the repository (an editable install)."""
    for d in (PACKAGED, SOURCE / "notebooks"):
        if d.is_dir() and any(d.glob("*.ipynb")):
            return d
    raise DataFileError(
        f"the chapters are not found at {PACKAGED} nor at "
        f"{SOURCE / 'notebooks'}: reinstall brakelab (pip install brakelab "
        "from its repository or wheel)"
    )


def _pristine(notebooks: Path | None) -> list[tuple[Path, str]]:
    """(source file, path inside the workspace) of everything a workspace holds."""
    nbs = Path(notebooks) if notebooks else notebooks_dir()
    return [(p, p.name) for p in sorted(nbs.glob("*.ipynb"))]


def prepare_workspace(dest, notebooks=None, reset: bool = False, log=lambda m: None) -> dict:
    """Copy the chapters into ``dest``; return what was done.

    Without ``reset`` only missing files are copied (a student's work is kept). With
    ``reset`` every file that differs from its pristine copy is moved to
    ``dest/.brakelab-backup/<time>/`` and the pristine copy put back.
    """
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    done = {"copied": [], "kept": [], "restored": [], "backup": None}
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for src, rel in _pristine(notebooks):
        target = dest / rel
        if target.exists():
            same = filecmp.cmp(src, target, shallow=False)
            if not reset or same:
                if same:
                    trust(target)  # a pristine copy made before copies were signed
                done["kept"].append(rel)
                continue
            backup = dest / BACKUP / stamp / rel
            backup.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(target, backup)
            done["backup"] = str(dest / BACKUP / stamp)
            done["restored"].append(rel)
        else:
            done["copied"].append(rel)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, target)
        trust(target)
    for k in ("copied", "restored"):
        if done[k]:
            log(f"{k} {len(done[k])}: {', '.join(done[k])}")
    if done["backup"]:
        log(f"the changed files were moved to {done['backup']}")
    return done


def trust(path) -> None:
    """Mark a pristine chapter trusted, as ``jupyter trust PATH`` does.

    JupyterLab renders the HTML and JavaScript outputs of a notebook only if its
    signature is in the user's Jupyter trust database (``nbformat.sign``); otherwise a
    stored animation (the drum chapter's mechanism) stays inert until the cell is re-run.
    The chapters' outputs are brakelab's own, so the copies made into a workspace are
    signed; a student's edited files are left as they are (JupyterLab signs what a
    student runs and saves).
    """
    import nbformat
    from nbformat.sign import NotebookNotary

    nb = nbformat.read(str(path), as_version=4)
    NotebookNotary().sign(nb)


def is_trusted(path) -> bool:
    """Whether JupyterLab would open ``path`` trusted (its signature is known)."""
    import nbformat
    from nbformat.sign import NotebookNotary

    return bool(NotebookNotary().check_signature(nbformat.read(str(path), as_version=4)))


#: JupyterLab's application settings for ``brakelab lab`` (shipped with the package):
#: ``page_config.json`` disables the announcements plugin (the "Would you like to get
#: notified about official Jupyter news?" pop-up, the news feed and the update check);
#: ``overrides.json`` sets the notification defaults to never fetch news nor check for
#: updates, should a student enable the plugin again.
LAB_SETTINGS = Path(__file__).resolve().parent / "lab_settings"


def lab_command(
    root, port: int | None = None, token: str | None = None, open_browser: bool = True
) -> list[str]:
    """The JupyterLab command line for a workspace: loopback only, no calls home.

    The server neither fetches news nor checks for updates (``news_url=None``,
    ``NeverCheckForUpdate``), and the page neither asks about news nor shows any
    (:data:`LAB_SETTINGS` as the application settings directory).
    """
    cmd = [
        sys.executable,
        "-m",
        "jupyterlab",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.root_dir={Path(root).resolve()}",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        f"--LabApp.app_settings_dir={LAB_SETTINGS}",
        "--LabApp.extension_manager=readonly",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--ServerApp.allow_root=True")  # a CI container
    if port is not None:
        cmd += [f"--ServerApp.port={port}", "--ServerApp.port_retries=0"]
    if token is not None:
        cmd.append(f"--IdentityProvider.token={token}")
    if not open_browser:
        cmd.append("--no-browser")
    return cmd


# --- parameter files ------------------------------------------------------------------------
def _models() -> dict:
    """Name -> (specs, defaults, check by physics) of everything a parameter file can
    be for."""
    from brakelab.numeric import closed_form_case
    from brakelab.simulate import models

    out = {
        "closed-form": (
            closed_form_case.SPECS,
            lambda: closed_form_case.defaults(),
            closed_form_case.check,
        )
    }
    for name, m in models().items():
        out[name] = (m.specs, m.defaults, m.check)
    return out


def validate_file(path, model: str | None = None):
    """Load ``path`` as the CLI's ``--params`` does; return ``(model name, Params)``.

    Without ``model``, the file is tried against every model; it must fit one. The file's
    values, put over the model's defaults, must pass the same physical checks as a run
    (each model's own check, :attr:`brakelab.simulate.Model.check`: R_i < R_o, J_drum <=
    J, whole counts, a brake that can press its shoes, ...). A file without parameters is
    refused. Raises :class:`~brakelab.errors.BrakelabError` with the CLI's one-line
    message otherwise.
    """
    from brakelab.params import Params, load_params, parameter_table, read_toml

    ms = _models()
    if model is not None and model not in ms:
        raise DataFileError(f"unknown model '{model}'; known: {', '.join(sorted(ms))}")
    raw = read_toml(path)
    table = parameter_table(raw, path)
    keys = set(table) - {"description", "source", "note"}
    if not keys:
        raise DataFileError(
            f"{path}: no parameters found; write them as NAME = value lines "
            "under [parameters] (see 'brakelab models')"
        )

    def one(name):
        specs, defaults, physics = ms[name]
        p = load_params(specs, Params(), path, [])
        _physics(name, defaults, physics, p)
        return name, p

    if model is not None:
        return one(model)
    first_error = None
    # the model that knows most of the file's keys first: its error is the helpful one
    for name, _entry in sorted(ms.items(), key=lambda kv: -len(keys & set(kv[1][0]))):
        try:
            return one(name)
        except BrakelabError as e:
            first_error = first_error or e
    raise first_error


def _physics(model: str, defaults, physics, p) -> None:
    """The checks of a run on the model's defaults changed by the file's values ``p``."""
    from brakelab.validate import check

    check(model, defaults().replace(**p.values), physics)


def check_file(path, model: str | None = None, specs=None, echo: bool = True) -> bool:
    """Check a parameter file; print one line (``ok ...`` or ``error: ...``); True if ok.

    ``specs`` (a mapping name -> ParamSpec) checks against those instead of a model's.

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.toml"
    >>> _ = f.write_text('[parameters]\\nmu = 1.5\\n')
    >>> check_file(f, "closed-form")            # doctest: +ELLIPSIS
    p.toml: error: parameter mu = 1.5 ... must be 0 < mu <= 1...
    False
    """
    from brakelab.params import Params, load_params

    bad = _bad_arguments(path, model, specs)
    if bad is not None:
        if echo:
            print(f"error: {bad}")
        return False
    name = Path(path).name
    try:
        if specs is not None:
            model, p = "given specs", load_params(specs, Params(), path, [])
            if not p:
                raise DataFileError(f"{path}: no parameters found")
        else:
            model, p = validate_file(path, model)
    except BrakelabError as e:
        if echo:
            print(f"{name}: error: {e}")
        return False
    if echo:
        print(f"{name}: ok for {model}: {len(p)} parameter(s) ({', '.join(sorted(p)) or 'none'})")
    return True


def _bad_arguments(path, model, specs) -> str | None:
    """What is wrong with the arguments of :func:`check_file` (one line), or None."""
    import os
    from collections.abc import Mapping

    def shown(x):
        r = repr(x)
        return f"{type(x).__name__} {r if len(r) <= 40 else r[:40] + '...'}"

    if not isinstance(path, str | os.PathLike):
        return (
            "check_file expects the path of a parameter file as text or a "
            f"pathlib.Path, e.g. check_file('my_hoist.toml'); got {shown(path)}"
        )
    if model is not None and not isinstance(model, str):
        return (
            "model must be the name of a model as text (closed-form or one of "
            f"'brakelab models'), or None; got {shown(model)}"
        )
    if specs is not None and not isinstance(specs, Mapping):
        return f"specs must be a mapping name -> ParamSpec, or None; got {shown(specs)}"
    return None
