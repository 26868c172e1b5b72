"""Cache keys that cover what they depend on: which of brakelab's modules a function's
module reads, and one hash of those sources, the data files and the libraries.

Every on-disk cache of something brakelab computes keys its entries with :func:`key`:
the derivations (:func:`brakelab.cache.derivation`), the heavy results
(:func:`brakelab.cache.results`), the generated code (:func:`brakelab.codegen.generated`)
and the claims (:mod:`brakelab.report.claim_cache`). What a key covers is derived, not
listed by hand: :meth:`Package.sources` is the set of brakelab modules a module imports,
transitively, read with :mod:`ast` from the package's source files:

- every ``import`` and ``from ... import``, at the top of a module or inside a function,
  relative or absolute, with the packages they run (``a/__init__.py`` of ``a.b``);
- the imports made by name at run time, where the name is written in the module: a
  string that is a module's name (``"brakelab.report.claims.paper_B_disc"`` in
  ``report.prewarm.HEAVY``; ``"brakelab.reproduction.disc_mbs_evidence.evidence"``: its
  module), an f-string starting with
  a package's name (``f"brakelab.numeric.{name}"``, ``f"{claims.__name__}.{m.name}"``):
  every module of that package.

A module that imports by a name the rules cannot read (``import_module(x)`` with no
module name written anywhere in it) is taken to read the whole package, and is listed in
:attr:`Package.unresolved` (the tests keep that list empty, so the keys stay narrow).

An edit to any module in a key's sources recomputes; an edit to a module outside them
leaves the key alone, so a warm run keeps loading what it computed. The data files
(``data/``, and the package's own files that are not Python) are in the key whole: which of
them a function reads is decided at run time (a model's parameter file, a case by name).

The graph is built once per process. Parsing the whole package costs about a second, so
each file's imports are kept on disk by the hash of its text
(``$BRAKELAB_CACHE/fingerprint/imports.pkl``): a warm process reads and hashes the files
(tens of milliseconds) and parses only those that changed.

This module imports nothing from brakelab but :mod:`brakelab.cachedir` (where the
caches live): the caches below every floor use it.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import os
import pickle
import re
import sys
from pathlib import Path

from brakelab.cachedir import cache_dir

#: the package this module belongs to
ROOT = Path(__file__).resolve().parent
#: a string that names a brakelab module (or something in one: ``pkg.mod.function``)
_NAME = re.compile(r"brakelab(?:\.[A-Za-z_]\w*)*")
_IMPORTERS = {"import_module", "__import__"}
#: bump when the rules of :func:`_edges` change (the kept imports are parsed again)
_RULES = "fingerprint-imports-2"


def _cache_file() -> Path | None:
    """Where the parsed imports are kept (under :func:`brakelab.cachedir.cache_dir`)."""
    base = cache_dir()
    return None if base is None else base / "fingerprint" / "imports.pkl"


def _edges(text: bytes, module: str, is_package: bool) -> tuple[tuple[str, ...], bool]:
    """The names ``module`` (source ``text``) imports: ``(names, unresolved)``. A name
    ending in ``.*`` stands for every module of that package; ``unresolved`` is True when
    it imports by a name it does not write down."""
    tree = ast.parse(text)
    here = module.split(".") if is_package else module.split(".")[:-1]
    alias: dict[str, str] = {}  # local name -> the module it is bound to
    static: set[str] = set()  # the import statements' names
    written: set[str] = set()  # module names written as strings
    dynamic = False  # an import by a computed name
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                static.add(a.name)
                alias[a.asname or a.name.split(".")[0]] = (
                    a.name if a.asname else a.name.split(".")[0]
                )
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(here[: len(here) - node.level + 1] + ([base] if base else []))
            static.add(base)
            for a in node.names:
                static.add(f"{base}.{a.name}")
                alias[a.asname or a.name] = f"{base}.{a.name}"
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            if name in _IMPORTERS and node.args and not isinstance(node.args[0], ast.Constant):
                dynamic = True
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            if _NAME.fullmatch(node.value):
                written.add(node.value)
        elif isinstance(node, ast.JoinedStr) and len(node.values) > 1:
            first, second = node.values[0], node.values[1]
            prefix = None
            if isinstance(first, ast.Constant) and isinstance(first.value, str):
                m = _NAME.match(first.value)
                if m and first.value[m.end() :] == ".":  # f"brakelab.numeric.{x}"
                    prefix = m.group()
            elif (
                isinstance(first, ast.FormattedValue)  # f"{pkg.__name__}.{x}"
                and isinstance(first.value, ast.Attribute)
                and first.value.attr == "__name__"
                and isinstance(first.value.value, ast.Name)
                and isinstance(second, ast.Constant)
                and str(second.value).startswith(".")
            ):
                prefix = alias.get(first.value.value.id)
            if prefix is not None:
                written.add(prefix + ".*")
    names = {n for n in static | written if n == "brakelab" or n.startswith("brakelab.")}
    # resolved when the module writes down a module's name (the bare package's name, the
    # command's name too, does not count)
    return tuple(sorted(names)), dynamic and not (written - {"brakelab"})


class Package:
    """The modules of the package at ``root`` (named ``brakelab``), their texts and their
    imports, read once (see the module docstring)."""

    def __init__(self, root: Path, store: Path | None = None):
        self.root = Path(root)
        self.store = store
        self.files: dict[str, Path] = {}
        for f in sorted(self.root.rglob("*.py")):
            rel = f.relative_to(self.root).with_suffix("")
            if "__pycache__" in rel.parts:
                continue
            parts = ["brakelab", *rel.parts]
            if parts[-1] == "__init__":
                parts = parts[:-1]
            self.files[".".join(parts)] = f
        self.texts = {m: f.read_bytes() for m, f in self.files.items()}
        self.digests = {m: hashlib.sha256(t).hexdigest() for m, t in self.texts.items()}
        self._imports = self._read_imports()
        self._sources: dict = {}
        self._direct: dict[str, list[str]] = {}
        #: modules that import by a name the rules cannot read (taken to read everything)
        self.unresolved = sorted(m for m, (_, u) in self._imports.items() if u)

    def _read_imports(self) -> dict[str, tuple[tuple[str, ...], bool]]:
        kept: dict = {}
        if self.store is not None and self.store.is_file():
            try:
                with self.store.open("rb") as fh:
                    env = pickle.load(fh)
                if isinstance(env, tuple) and len(env) == 2 and env[0] == _RULES:
                    kept = env[1]
            except Exception:  # noqa: BLE001 - an unreadable file: parse again
                kept = {}
        out, changed = {}, False
        for m, text in self.texts.items():
            k = (m, m in self.files and self.files[m].name == "__init__.py", self.digests[m])
            if k not in kept:
                kept[k] = _edges(text, m, k[1])
                changed = True
            out[m] = kept[k]
        if changed and self.store is not None:
            live = {k: v for k, v in kept.items() if self.digests.get(k[0]) == k[2]}
            try:
                self.store.parent.mkdir(parents=True, exist_ok=True)
                tmp = self.store.with_name(f"{self.store.name}.tmp{os.getpid()}")
                tmp.write_bytes(pickle.dumps((_RULES, live), protocol=pickle.HIGHEST_PROTOCOL))
                tmp.replace(self.store)
            except OSError:
                pass  # a cache that cannot be written costs time only
        return out

    def _targets(self, module: str) -> list[str]:
        """The modules ``module`` imports directly (every one when it is unresolved)."""
        if module not in self._direct:
            names, unresolved = self._imports[module]
            self._direct[module] = (
                list(self.files)
                if unresolved
                else sorted({r for n in names for r in self._resolve(n)})
            )
        return self._direct[module]

    def _resolve(self, name: str) -> list[str]:
        """The modules ``name`` stands for: itself or its longest prefix that is a module
        (``pkg.mod.function`` -> ``pkg.mod``), every module under ``pkg`` for ``pkg.*``;
        with the packages that importing them runs."""
        if name.endswith(".*"):
            pkg = name[:-2]
            found = [m for m in self.files if m == pkg or m.startswith(pkg + ".")]
        else:
            parts = name.split(".")
            while parts and ".".join(parts) not in self.files:
                parts.pop()
            found = [".".join(parts)] if parts else []
        out = []
        for m in found:
            parts = m.split(".")
            out.extend(".".join(parts[:i]) for i in range(1, len(parts) + 1))
        return [m for m in out if m in self.files]

    def sources(self, module: str, leave_out: frozenset = frozenset()) -> frozenset:
        """The brakelab modules ``module`` reads, transitively, itself included (empty for a
        module outside the package). ``leave_out``: modules not followed (nor counted)."""
        if (module, leave_out) not in self._sources:
            self._sources[module, leave_out] = self._walk(module, leave_out)
        return self._sources[module, leave_out]

    def _walk(self, module: str, leave_out: frozenset) -> frozenset:
        if module not in self.files:
            return frozenset()
        seen = {m for m in self._resolve(module) if m not in leave_out} | {module}
        todo = list(seen)  # the module, and the packages importing it runs
        while todo:
            for r in self._targets(todo.pop()):
                if r not in seen and r not in leave_out:
                    seen.add(r)
                    todo.append(r)
        return frozenset(seen)

    def code_hash(self, modules) -> str:
        """The hash of the given modules' names and texts."""
        h = hashlib.sha256()
        for m in sorted(modules):
            h.update(f"{m}:{self.digests[m]}\n".encode())
        return h.hexdigest()


@functools.cache
def package() -> Package:
    """brakelab's own package, read once per process."""
    return Package(ROOT, _cache_file())


def module_file_hash(module: str) -> str:
    """The hash of the text of an imported module outside the package (read each time: a
    test's probe module changes under the same name)."""
    mod = sys.modules.get(module)
    path = getattr(mod, "__file__", None)
    if path is None or not Path(path).is_file():
        return hashlib.sha256(module.encode()).hexdigest()
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@functools.cache
def data_hash(*folders: Path) -> str:
    """The hash of every file under ``folders`` (names relative to each), Python sources
    and byte code left out; read once per process."""
    h = hashlib.sha256()
    for folder in folders:
        folder = Path(folder)
        for f in sorted(folder.rglob("*")) if folder.is_dir() else []:
            if f.is_file() and f.suffix not in (".py", ".pyc") and "__pycache__" not in f.parts:
                h.update(f"{f.relative_to(folder).as_posix()}\n".encode())
                h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


@functools.cache
def _version(lib: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(lib)
    except PackageNotFoundError:
        return "-"


def libraries(names: tuple[str, ...]) -> str:
    """``name=version`` of each distribution (``-`` when it is not installed) and Python's
    version, as one line (each version read once per process)."""
    return ",".join(
        [f"{lib}={_version(lib)}" for lib in names] + [f"python={sys.version.split()[0]}"]
    )


def key(
    module: str | None = None,
    *,
    modules=(),
    leave_out=(),
    data=(),
    libs=(),
    env=(),
    extra=(),
    pkg: Package | None = None,
    versions: bool = True,
) -> str:
    """The key of something computed by ``module``'s code: the hash of the texts of
    ``module``'s sources (:meth:`Package.sources`; a module outside the package: its own
    file), of the sources of ``modules`` too, of the files under the folders ``data``
    (with the package's own files that are not Python: settings, templates), of the
    versions of ``libs`` and Python, of the environment variables ``env`` and of ``extra``
    (strings). ``leave_out``: modules not followed. ``pkg``: another copy of the package
    (the tests). ``versions=False``: no library or Python version (the key of code that
    is committed with the package, :data:`brakelab.codegen.SHIPPED`)."""
    p = pkg or package()
    lo = frozenset(leave_out)
    mods: set[str] = set()
    h = hashlib.sha256()
    for m in ([module] if module else []) + list(modules):
        if m in p.files:
            mods |= p.sources(m, lo)
        else:
            h.update(f"outside:{m}:{module_file_hash(m)}\n".encode())
    h.update(p.code_hash(mods).encode())
    if data:
        h.update(data_hash(*(Path(d) for d in data), p.root).encode())
    if versions:
        h.update(libraries(tuple(libs)).encode())
    for e in env:
        h.update(f"{e}={os.environ.get(e, '')}\n".encode())
    for x in extra:
        h.update(f"|{x}".encode())
    return h.hexdigest()
