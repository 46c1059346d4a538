"""Run folders: the interface between a run and everything that reads it.

A run writes one folder::

    scenario.yaml      the resolved scenario (every default filled in)
    meta.json          toolbox, seed, package version, start time, host facts
    metrics.json       the toolbox's metrics
    timeseries.npz     columnar time series (arrays named by quantity)
    *.png, *.gif       plots and the animation
    ...                toolbox artefacts (per-UAV .mat schedules, CSV tracks, annotated video)

The folder is built under a hidden staging name beside the target and renamed into place only when complete,
so a reader never sees a half-written run; a failed run leaves nothing behind.
"""

from __future__ import annotations

import datetime as dt
import os
import platform
import shutil
import uuid
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from masc import __version__
from masc.core.io import atomic_write_json, to_jsonable


class RunFolder:
    """A run folder being written. Use as a context manager; ``commit()`` publishes it."""

    def __init__(self, target: str | Path) -> None:
        self.target = Path(target).resolve()
        self.target.parent.mkdir(parents=True, exist_ok=True)
        self.staging = self.target.parent / f".{self.target.name}.staging-{uuid.uuid4().hex[:8]}"
        self.staging.mkdir()
        self.committed = False

    def path(self, name: str) -> Path:
        """Path of an artefact inside the run folder (sub-folders are created)."""
        p = self.staging / name
        p.parent.mkdir(parents=True, exist_ok=True)
        return p

    def write_json(self, name: str, obj: Any) -> Path:
        return atomic_write_json(self.path(name), obj)

    def write_yaml(self, name: str, obj: Any) -> Path:
        p = self.path(name)
        p.write_text(yaml.safe_dump(to_jsonable(obj), sort_keys=False), encoding="utf-8")
        return p

    def save_timeseries(self, arrays: dict[str, np.ndarray], name: str = "timeseries.npz") -> Path:
        p = self.path(name)
        with p.open("wb") as fh:
            np.savez_compressed(fh, **arrays)  # type: ignore[arg-type]
        return p

    def write_meta(self, toolbox: str, seed: int | None, **extra: Any) -> Path:
        meta = {
            "toolbox": toolbox,
            "seed": seed,
            "masc_version": __version__,
            "created_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
            "python": platform.python_version(),
            "numpy": np.__version__,
            **extra,
        }
        return self.write_json("meta.json", meta)

    def commit(self) -> Path:
        """Rename the staging folder to the target, replacing an older run there."""
        old: Path | None = None
        if self.target.exists():
            old = self.target.parent / f".{self.target.name}.old-{uuid.uuid4().hex[:8]}"
            os.replace(self.target, old)
        os.replace(self.staging, self.target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        self.committed = True
        return self.target

    def discard(self) -> None:
        shutil.rmtree(self.staging, ignore_errors=True)

    def __enter__(self) -> RunFolder:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        if exc_type is not None or not self.committed:
            self.discard()


def read_metrics(run_dir: str | Path) -> dict[str, Any]:
    import json

    return dict(json.loads((Path(run_dir) / "metrics.json").read_text(encoding="utf-8")))
