"""The package's layers: the import graph of ``brakelab/`` read from the source with
``ast`` (imports at module top and inside functions alike), checked against the floors
ARCHITECTURE.md names.

A module may import modules of its own floor or of a floor below it, never one above;
the graph has no cycle; the models (``numeric/``, ``symbolic/``) name no claim of the
papers (the claims' IDs belong to the experiments and the report).
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "brakelab"

#: the floors, lowest first: a module belongs to the floor of the longest prefix that
#: names it (``brakelab.numeric`` holds every ``brakelab.numeric.*``); each floor may
#: import its own and the floors before it (ARCHITECTURE.md, "Layers")
FLOORS = (
    (
        "base",
        (
            "brakelab",
            "brakelab.errors",
            "brakelab.jsonio",
            "brakelab.progress",
            "brakelab.output",
            "brakelab.cachedir",
        ),
    ),
    ("data", ("brakelab.units", "brakelab.params", "brakelab.data", "brakelab.targets")),
    ("caches", ("brakelab.cache",)),
    ("symbolic", ("brakelab.symbolic",)),
    ("codegen", ("brakelab.codegen",)),
    ("numeric", ("brakelab.numeric", "brakelab.simulate", "brakelab.validate")),
    ("reproduction", ("brakelab.reproduction", "brakelab.studies")),
    ("plots", ("brakelab.plots",)),
    ("report", ("brakelab.report",)),
    ("widgets", ("brakelab.widgets",)),
    (
        "top",
        (
            "brakelab.frames",
            "brakelab.book",
            "brakelab.classroom",
            "brakelab.exercises",
            "brakelab.cli",
        ),
    ),
)

#: imports the layering still allows, each with the reason: (importer, imported). None
#: left: the cycle cache -> data -> params -> units -> cache went with ``cachedir`` (units
#: reads the cache folder there), the cycle models -> simulate -> validate -> models with
#: each model's own check (``Model.check``; validate knows no model)
KNOWN: set[tuple[str, str]] = set()


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def import_graph() -> dict[str, set[str]]:
    """{module: the brakelab modules it imports}, every import statement counted (at the
    top, in functions, under ``if``); ``from a import b`` is ``a.b`` when that is a
    module, else ``a``."""
    mods = modules()

    def owner(name: str) -> str | None:
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph: dict[str, set[str]] = {}
    for m, path in mods.items():
        package = m if path.name == "__init__.py" else m.rpartition(".")[0]
        out = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                out |= {owner(a.name) for a in node.names if a.name.startswith("brakelab")}
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join([*up, base] if base else up)
                if base == "brakelab" or base.startswith("brakelab."):
                    for a in node.names:
                        full = f"{base}.{a.name}"
                        out.add(full if full in mods else owner(base))
        graph[m] = {x for x in out if x and x != m}
    return graph


def floor_of(module: str) -> int:
    best = None
    for i, (_name, prefixes) in enumerate(FLOORS):
        for p in prefixes:
            if (module == p or module.startswith(p + ".")) and (best is None or len(p) > best[1]):
                best = (i, len(p))
    if best is None:
        raise LookupError(module)
    return best[0]


def upward(graph) -> list[tuple[str, str]]:
    return sorted(
        (a, b)
        for a, bs in graph.items()
        for b in bs
        if floor_of(b) > floor_of(a) and (a, b) not in KNOWN
    )


def cycles(graph) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def without_known(graph):
    return {a: {b for b in bs if (a, b) not in KNOWN} for a, bs in graph.items()}


def test_every_module_has_a_floor():
    missing = []
    for m in modules():
        try:
            floor_of(m)
        except LookupError:
            missing.append(m)
    assert not missing, f"modules on no floor (declare them in FLOORS): {missing}"


def test_no_import_runs_up_the_floors():
    bad = [
        f"{a} ({FLOORS[floor_of(a)][0]}) imports {b} ({FLOORS[floor_of(b)][0]})"
        for a, b in upward(import_graph())
    ]
    assert not bad, "\n".join(bad)


def test_the_import_graph_has_no_cycle():
    assert cycles(without_known(import_graph())) == []


def test_known_exceptions_are_still_there():
    # an exception that is gone must leave KNOWN, or it would hide a new one
    graph = import_graph()
    gone = [e for e in KNOWN if e[1] not in graph.get(e[0], set())]
    assert not gone, f"remove from KNOWN: {gone}"


#: a claim's ID in the papers' targets (``B.fig8.Kd_magnet_lever``, ``A.text...``) or the
#: start of one built in an f-string (``f"B.{tab}..."``)
CLAIM_ID = re.compile(r"(?<![\w.])[AB]\.(eq|fig|table|text|drawing)\w*|^[AB]\.$")


@pytest.mark.parametrize("floor", ["numeric", "symbolic"])
def test_the_models_name_no_claim(floor):
    found = []
    for path in sorted((ROOT / floor).rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                if CLAIM_ID.search(node.value):
                    found.append(f"{path.name}:{node.lineno}: {node.value[:60]!r}")
    assert not found, "\n".join(found)


# --- the checks themselves, on small graphs ------------------------------------------
def test_the_checks_find_a_cycle_and_an_upward_import():
    g = {"brakelab.numeric.a": {"brakelab.report.b"}, "brakelab.report.b": {"brakelab.numeric.a"}}
    assert cycles(g) == [["brakelab.numeric.a", "brakelab.report.b"]]
    assert upward(g) == [("brakelab.numeric.a", "brakelab.report.b")]
    assert floor_of("brakelab.numeric.drum_brake") == floor_of("brakelab.simulate")
    assert floor_of("brakelab.report.claims.paper_A") > floor_of("brakelab.reproduction.x")


def test_the_graph_sees_imports_inside_functions():
    # report.claims.paper_B_closed_form imports Table 2's inventory inside a claim
    assert (
        "brakelab.reproduction.table2_dof"
        in import_graph()["brakelab.report.claims.paper_B_closed_form"]
    )
