"""Imports point one way: down (docs/architecture.md states the same rules). Walk every module's imports, the
function-level ones, the ``TYPE_CHECKING`` ones and ``importlib.import_module("masc....")`` calls included, and
fail on an arrow that points up, on an import between two packages of one layer, and on any import circle."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src" / "masc"

# layer of each top-level package of masc, bottom = 0; a package imports only from lower layers (or itself)
LAYERS: dict[str, int] = {
    "core": 0,
    "vehicles": 1,
    "comms": 1,
    "runtime": 2,
    "scenario": 3,
    "sim": 4,
    "formation": 5,
    "tasking": 5,
    "search": 5,
    "coverage": 5,
    "vision": 5,
    "mission": 6,
    "bridges": 7,
    "transports": 7,
    "sweeps": 7,
    "testing": 7,
    "ui": 8,
    "cli": 9,  # `masc ui` starts the web app
    "__main__": 10,
    "__init__": 10,
}
TOOLBOXES = {name for name, layer in LAYERS.items() if layer == 5}
TOOLBOX_WIRING = {"toolbox", "plots", "cli", "runner"}


def _imported_names(tree: ast.AST) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            fn = node.func
            called = fn.attr if isinstance(fn, ast.Attribute) else fn.id if isinstance(fn, ast.Name) else ""
            if called in {"import_module", "__import__"} and isinstance(node.args[0].value, str):
                names.add(node.args[0].value)
    return names


def _modules() -> dict[str, tuple[tuple[str, ...], set[str]]]:
    """Dotted module name -> (path parts below masc, imported names)."""
    out = {}
    for path in SRC.rglob("*.py"):
        rel = path.relative_to(SRC).with_suffix("").parts
        dotted = ".".join(("masc", *rel)).removesuffix(".__init__")
        out[dotted] = (rel, _imported_names(ast.parse(path.read_text(encoding="utf-8"))))
    return out


def _top(name: str) -> str:
    return name.split(".")[0]


def _masc_package(name: str) -> str | None:
    parts = name.split(".")
    return parts[1] if parts[0] == "masc" and len(parts) > 1 else None


def test_modules_found_and_every_package_has_a_layer() -> None:
    mods = _modules()
    assert len(mods) > 10
    unknown = sorted({rel[0] for rel, _ in mods.values()} - set(LAYERS))
    assert not unknown, f"packages without a layer in this test and docs/architecture.md: {unknown}"


def test_imports_point_down() -> None:
    bad = []
    for rel, names in _modules().values():
        here = rel[0]
        for n in names:
            there = _masc_package(n)
            if there is None or there == here or there not in LAYERS:
                continue
            if LAYERS[there] >= LAYERS[here]:
                bad.append(f"{'/'.join(rel)} (layer {LAYERS[here]}) imports {n} (layer {LAYERS[there]})")
    assert not bad, bad


def test_algorithms_never_import_faces_sim_or_plotting() -> None:
    bad = []
    for rel, names in _modules().values():
        if rel[0] not in TOOLBOXES or (len(rel) > 1 and rel[-1] in TOOLBOX_WIRING):
            continue
        for n in names:
            if _masc_package(n) in {"sim", "cli", "ui"} or _top(n) in {"matplotlib", "typer", "rich"}:
                bad.append(f"{'/'.join(rel)} imports {n}")
    assert not bad, bad


def test_heavy_libraries_stay_in_their_place() -> None:
    bad = []
    for rel, names in _modules().values():
        for n in names:
            top = _top(n)
            if top == "matplotlib" and not (rel[-1] in {"plots", "plotting"} or rel[-1].endswith("_plots")):
                bad.append(f"{'/'.join(rel)} imports matplotlib")
            if top == "cv2" and rel[0] not in {"vision", "bridges", "ui"}:
                bad.append(f"{'/'.join(rel)} imports cv2")
            if top in {"typer", "rich"} and rel[0] not in {"cli", "ui"}:
                bad.append(f"{'/'.join(rel)} imports {top}")
    assert not bad, bad


def test_no_import_circles() -> None:
    mods = _modules()
    graph = {m: {n for n in names if n in mods and n != m} for m, (_, names) in mods.items()}
    cycles: list[list[str]] = []
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(u: str) -> None:
        state[u] = 1
        stack.append(u)
        for v in sorted(graph[u]):
            if state.get(v) == 1:
                cycles.append(stack[stack.index(v) :] + [v])
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not cycles, [" -> ".join(c) for c in cycles[:5]]


def test_the_layer_check_sees_every_kind_of_import() -> None:
    tree = ast.parse(
        "import masc.a\nfrom masc.b import c\ndef f():\n    from masc.d import e\n"
        "import importlib\nimportlib.import_module('masc.g')\n"
    )
    names = _imported_names(tree)
    assert {"masc.a", "masc.b", "masc.b.c", "masc.d", "masc.d.e", "masc.g"} <= names
