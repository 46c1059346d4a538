"""Imports point one way: down. Walk every module's imports and fail on an arrow that points up."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src" / "masc"
TOOLBOX_WIRING = {"toolbox", "plots", "cli", "runner"}
FOUNDATION = {"core", "vehicles", "comms"}
ABOVE_ALGORITHMS = {"sim", "scenario", "cli", "ui", "bridges", "runtime", "testing", "__init__", "__main__"}


def _modules() -> list[tuple[tuple[str, ...], set[str]]]:
    out = []
    for path in SRC.rglob("*.py"):
        rel = path.relative_to(SRC).with_suffix("").parts
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names: set[str] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names.add(node.module)
        out.append((rel, names))
    return out


def _top(name: str) -> str:
    return name.split(".")[0]


def _masc_layer(name: str) -> str | None:
    parts = name.split(".")
    return parts[1] if parts[0] == "masc" and len(parts) > 1 else None


def test_modules_found() -> None:
    assert len(_modules()) > 10


def test_foundation_layers_import_only_below() -> None:
    allowed = {"core": set(), "vehicles": {"core", "vehicles"}, "comms": {"core", "comms"}}
    bad = []
    for rel, names in _modules():
        pkg = rel[0]
        if pkg not in allowed:
            continue
        for n in names:
            layer = _masc_layer(n)
            if layer is not None and layer not in allowed[pkg] | {pkg} and layer != "__init__":
                bad.append(f"{'/'.join(rel)} imports {n}")
    assert not bad, bad


def test_algorithms_never_import_faces_sim_or_plotting() -> None:
    bad = []
    for rel, names in _modules():
        pkg = rel[0]
        if pkg in FOUNDATION | ABOVE_ALGORITHMS:
            continue
        if len(rel) > 1 and rel[-1] in TOOLBOX_WIRING:
            continue
        for n in names:
            if _masc_layer(n) in {"sim", "cli", "ui"} or _top(n) in {"matplotlib", "typer", "rich"}:
                bad.append(f"{'/'.join(rel)} imports {n}")
    assert not bad, bad


def test_heavy_libraries_stay_in_their_place() -> None:
    bad = []
    for rel, names in _modules():
        for n in names:
            top = _top(n)
            if top == "matplotlib" and not (rel[-1] in {"plots", "plotting"} or rel[-1].endswith("_plots")):
                bad.append(f"{'/'.join(rel)} imports matplotlib")
            if top == "cv2" and rel[0] not in {"vision", "bridges", "ui"}:
                bad.append(f"{'/'.join(rel)} imports cv2")
            if top in {"typer", "rich"} and rel[0] not in {"cli", "ui"}:
                bad.append(f"{'/'.join(rel)} imports {top}")
    assert not bad, bad


def test_lower_layers_never_import_faces() -> None:
    bad = []
    for rel, names in _modules():
        if rel[0] in {"cli", "ui", "__main__"}:
            continue
        for n in names:
            if _masc_layer(n) in {"cli", "ui"}:
                bad.append(f"{'/'.join(rel)} imports {n}")
    assert not bad, bad


def test_scenario_layer_does_not_import_sim() -> None:
    bad = [
        f"{'/'.join(r)} imports {n}"
        for r, ns in _modules()
        if r[0] == "scenario"
        for n in ns
        if _masc_layer(n) in {"sim", "cli", "ui"}
    ]
    assert not bad, bad
