"""Which files the web UI may serve, and the run folders it lists.

The UI serves files from exactly two roots: the runs root (run folders written by
:func:`masc.sim.registry.execute`) and the package data shipped with ``masc`` (``masc/scenarios``,
``masc/data``). :func:`resolve_inside` is the only gate: a relative path that resolves (after following
symbolic links) outside its root, or to something that is not a regular file, is refused and the route
answers 404. Nothing here imports NiceGUI, so the rules are unit-tested without a server.
"""

from __future__ import annotations

import importlib.resources
import io
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

PACKAGE_DATA_DIRS = ("scenarios", "data")
"""Sub-folders of the ``masc`` package the UI may serve (read-only)."""

MAX_PATH_CHARS = 4096
"""Longest relative path the file routes look up (Linux's PATH_MAX); longer ones are refused (HTTP 414)."""


def package_root() -> Path:
    """Folder of the installed ``masc`` package."""
    return Path(str(importlib.resources.files("masc"))).resolve()


def resolve_inside(root: Path, relative: str) -> Path | None:
    """``root / relative`` if it is a file inside ``root`` (after resolving links and ``..``), else None."""
    if not relative or "\x00" in relative or len(relative) > MAX_PATH_CHARS:
        return None
    rel = Path(relative)
    if rel.is_absolute() or rel.drive:
        return None
    base = root.resolve()
    try:  # a component longer than the file system allows (ENAMETOOLONG) is an OSError: not found
        target = (base / rel).resolve()
        if not target.is_relative_to(base) or not target.is_file():
            return None
    except (OSError, RuntimeError, ValueError):
        return None
    return target


def resolve_package_data(relative: str) -> Path | None:
    """A shipped data file (``scenarios/...`` or ``data/...``), or None."""
    parts = Path(relative).parts if relative else ()
    if len(parts) < 2 or parts[0] not in PACKAGE_DATA_DIRS:
        return None
    return resolve_inside(package_root() / parts[0], Path(*parts[1:]).as_posix())


def resolve_run_dir(runs_root: Path, relative: str) -> Path | None:
    """A run folder (a directory holding ``meta.json``) inside ``runs_root``, or None."""
    meta = resolve_inside(runs_root, f"{relative.rstrip('/')}/meta.json") if relative else None
    return meta.parent if meta is not None else None


@dataclass
class RunInfo:
    """One run folder as the Runs page shows it."""

    path: Path
    relative: str
    toolbox: str
    seed: int | None
    created_utc: str
    metrics: dict[str, Any] = field(default_factory=dict)

    @property
    def pngs(self) -> list[str]:
        return sorted(p.name for p in self.path.glob("*.png"))

    @property
    def gifs(self) -> list[str]:
        return sorted(p.name for p in self.path.glob("*.gif"))


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def read_run(runs_root: Path, run_dir: Path) -> RunInfo:
    """Meta and metrics of one run folder (missing or corrupt files give empty values)."""
    meta = _read_json(run_dir / "meta.json")
    seed = meta.get("seed")
    return RunInfo(
        path=run_dir,
        relative=run_dir.resolve().relative_to(runs_root.resolve()).as_posix(),
        toolbox=str(meta.get("toolbox", "?")),
        seed=int(seed) if isinstance(seed, int) else None,
        created_utc=str(meta.get("created_utc", "")),
        metrics=_read_json(run_dir / "metrics.json"),
    )


def list_runs(runs_root: Path, max_depth: int = 4) -> list[RunInfo]:
    """Every published run folder under ``runs_root`` (newest first); staging folders are skipped."""
    root = runs_root.resolve()
    if not root.is_dir():
        return []
    found: list[RunInfo] = []

    def walk(folder: Path, depth: int) -> None:
        try:
            children = sorted(folder.iterdir())
        except OSError:
            return
        if (folder / "meta.json").is_file() and folder != root:
            found.append(read_run(root, folder))
            return
        if depth >= max_depth:
            return
        for child in children:
            if child.is_dir() and not child.name.startswith(".") and not child.is_symlink():
                walk(child, depth + 1)

    walk(root, 0)
    found.sort(key=lambda r: (r.created_utc, r.relative), reverse=True)
    return found


def zip_run(run_dir: Path) -> bytes:
    """The run folder as a zip archive (paths relative to the folder's parent, so it unpacks into one folder)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for p in sorted(run_dir.rglob("*")):
            if p.is_file() and not p.is_symlink():
                zf.write(p, arcname=(Path(run_dir.name) / p.relative_to(run_dir)).as_posix())
    return buf.getvalue()


CACHE_DIR = ".cache"
"""Hidden folder of the runs root holding frames extracted from run animations (safe to delete)."""

TIME_KEYS = ("t_s", "time_s", "t", "time")


def animation_frames(runs_root: Path, run_dir: Path, gif_name: str) -> list[Path]:
    """The frames of a run's GIF as PNG files (extracted once into ``<runs_root>/.cache``), in order."""
    from PIL import Image, ImageSequence

    gif = run_dir / gif_name
    rel = run_dir.resolve().relative_to(runs_root.resolve())
    stamp = int(gif.stat().st_mtime)
    cache = runs_root.resolve() / CACHE_DIR / rel / f"{Path(gif_name).stem}-{stamp}"
    done = cache / "complete"
    if done.is_file():
        return sorted(cache.glob("frame-*.png"))
    cache.mkdir(parents=True, exist_ok=True)
    out = []
    with Image.open(gif) as im:
        for k, frame in enumerate(ImageSequence.Iterator(im)):
            p = cache / f"frame-{k:05d}.png"
            frame.convert("RGB").save(p, compress_level=1)
            out.append(p)
    done.write_text(str(len(out)))
    return out


def frame_times(run_dir: Path, n_frames: int) -> list[float] | None:
    """Simulated time of each animation frame, from the run's ``timeseries.npz`` when it records a time axis.

    The frames are assumed evenly spread over the recorded time axis (first frame at its start, last at its
    end), which is how the toolboxes subsample their recordings for the animation.
    """
    import numpy as np

    path = run_dir / "timeseries.npz"
    if n_frames < 1 or not path.is_file():
        return None
    try:
        with np.load(path) as data:
            key = next((k for k in TIME_KEYS if k in data.files), None)
            if key is None:
                return None
            t = np.asarray(data[key], dtype=float).ravel()
    except (OSError, ValueError):
        return None
    if t.size == 0:
        return None
    idx = np.round(np.linspace(0, t.size - 1, n_frames)).astype(int)
    return [float(t[i]) for i in idx]
