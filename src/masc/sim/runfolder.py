"""Run folders: the interface between a run and everything that reads it.

A run writes one folder::

    scenario.yaml      the resolved scenario (every default filled in)
    meta.json          toolbox, seed, package version, start time, host facts, and ``files``: every file the
                       run wrote (the marker that makes the folder one of ours)
    metrics.json       the toolbox's metrics
    timeseries.npz     columnar time series (arrays named by quantity)
    *.png, *.gif       plots and the animation
    ...                toolbox artefacts (per-UAV .mat schedules, CSV tracks, annotated video)

The folder is built under a hidden staging name beside the target and renamed into place only when complete,
so a reader never sees a half-written run; a failed or interrupted run leaves nothing behind.

A run never deletes or moves anything it did not write. The target may be absent, an empty folder, or one of
our run folders (a ``meta.json`` with ``masc_version``, holding no file outside its ``files`` list); that one
is replaced atomically. Anything else (a file, a folder with the user's files) is refused with an
:class:`~masc.core.errors.OutputError`, or, with ``force=True``, the run is written to a fresh sibling
``<target>-<YYYYmmdd-HHMMSS>`` instead, leaving the target untouched.

Staging folders of runs that were killed (SIGKILL, power loss) are removed by the next run into the same
parent folder, but only ours: a hidden folder named ``.<name>.staging-<pid>-<hex>`` holding the marker file
``.masc-staging`` written by this host, whose process is gone.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import json
import os
import platform
import re
import shutil
import signal
import socket
import threading
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import yaml

from masc import __version__
from masc.core.errors import OutputError
from masc.core.io import atomic_write_json, to_jsonable

STAGING_MARKER = ".masc-staging"
_HIDDEN_RE = re.compile(r"^\..+\.(staging|old)-(\d+)-[0-9a-f]{8}$")


def _read_meta(folder: Path) -> dict[str, Any] | None:
    try:
        meta = json.loads((folder / "meta.json").read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    return meta if isinstance(meta, dict) and "masc_version" in meta else None


def _files_under(folder: Path) -> list[str]:
    """Relative paths of every file and symlink under ``folder`` (not following symlinks)."""
    out = []
    for root, dirs, files in os.walk(folder, followlinks=False):
        base = Path(root)
        for name in files + [d for d in dirs if (base / d).is_symlink()]:
            out.append((base / name).relative_to(folder).as_posix())
    return sorted(out)


def foreign_content(folder: Path) -> str | None:
    """Why ``folder`` is not ours to replace (None when it is empty or one of our run folders)."""
    try:
        if not any(folder.iterdir()):
            return None
    except OSError as err:
        return f"cannot be read ({err.strerror})"
    meta = _read_meta(folder)
    if meta is None:
        return "is a folder that is not a MASC run folder (no meta.json of a run)"
    listed = meta.get("files")
    if listed is None:  # a run folder of an older version, written before the file list: its meta marks it
        return None
    written = {str(x) for x in listed} | {"meta.json"}
    extra = [f for f in _files_under(folder) if f not in written]
    if extra:
        more = f" and {len(extra) - 1} more" if len(extra) > 1 else ""
        return f"is a MASC run folder that now also holds files the run did not write ({extra[0]}{more})"
    return None


def output_problem(target: Path) -> str | None:
    """Why a run may not be published at ``target`` (None when it may: absent, empty, or one of ours)."""
    if not target.exists():
        return None
    if not target.is_dir():
        return "is a file, not a folder"
    return foreign_content(target)


def _timestamped_sibling(target: Path) -> Path:
    stamp = dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    candidate = target.with_name(f"{target.name}-{stamp}")
    k = 2
    while candidate.exists() or candidate.is_symlink():
        candidate = target.with_name(f"{target.name}-{stamp}-{k}")
        k += 1
    return candidate


def resolve_output(target: str | Path, force: bool = False) -> Path:
    """The folder a run into ``target`` will be published at, or an :class:`OutputError` saying why not.

    ``force``: when ``target`` is not ours to replace, use a fresh timestamped sibling instead (nothing of the
    user's is touched); without it, refuse.
    """
    given = Path(target).absolute()
    if given.is_symlink() and not given.exists():
        raise OutputError(f"{given}: is a dangling symbolic link; choose another --out folder")
    path = given.resolve()  # a link to one of our run folders: the folder it points to is replaced
    why = output_problem(path)
    if why is None:
        return path
    if force:
        return _timestamped_sibling(path)
    raise OutputError(
        f"{path}: {why}; a run never replaces what it did not write. Choose a fresh --out folder, or add "
        "--force to write the run into a new timestamped folder beside it"
    )


def _process_gone(pid: int) -> bool:
    if pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:  # exists, but owned by someone else
        return False
    return False


def clear_stale_staging(parent: Path) -> list[Path]:
    """Remove staging (and half-replaced ``.old``) folders of our killed runs in ``parent``; returns them.

    Only folders named like ours whose marker says they were made on this host by a process that is gone.
    """
    removed: list[Path] = []
    try:
        children = list(parent.iterdir())
    except OSError:
        return removed
    host = socket.gethostname()
    for child in children:
        m = _HIDDEN_RE.match(child.name)
        if m is None or child.is_symlink() or not child.is_dir():
            continue
        try:
            marker = json.loads((child / STAGING_MARKER).read_text(encoding="utf-8"))
        except (OSError, ValueError, UnicodeDecodeError):
            continue
        if not isinstance(marker, dict) or marker.get("host") != host or marker.get("pid") != int(m.group(2)):
            continue
        if _process_gone(int(m.group(2))):
            shutil.rmtree(child, ignore_errors=True)
            removed.append(child)
    return removed


@contextlib.contextmanager
def _signals_deferred() -> Iterator[None]:
    """Hold SIGINT and SIGTERM back (delivered on exit) in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held = {signal.SIGINT, signal.SIGTERM}
    before = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


class RunFolder:
    """A run folder being written. Use as a context manager; ``commit()`` publishes it.

    ``force``: see :func:`resolve_output` (the published path is ``self.target``). ``RunFolder.active`` holds
    the folders being written, so that an interrupt handler can remove their staging.
    """

    active: ClassVar[set[RunFolder]] = set()

    def __init__(self, target: str | Path, *, force: bool = False) -> None:
        self.target = resolve_output(target, force)
        self.target.parent.mkdir(parents=True, exist_ok=True)
        clear_stale_staging(self.target.parent)
        self._tag = f"{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.staging = self.target.parent / f".{self.target.name}.staging-{self._tag}"
        self.staging.mkdir()
        self._marker = json.dumps({"pid": os.getpid(), "host": socket.gethostname()})
        (self.staging / STAGING_MARKER).write_text(self._marker, encoding="utf-8")
        self.committed = False
        RunFolder.active.add(self)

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

    def _seal(self) -> None:
        """Record every file the run wrote in meta.json: the mark that the folder is ours to replace later."""
        (self.staging / STAGING_MARKER).unlink(missing_ok=True)
        meta = _read_meta(self.staging) or {"toolbox": None, "seed": None, "masc_version": __version__}
        meta["files"] = [f for f in _files_under(self.staging) if f != "meta.json"]
        atomic_write_json(self.staging / "meta.json", meta)

    def commit(self) -> Path:
        """Rename the staging folder to the target, replacing an older run (only one of ours) there."""
        self._seal()
        why = output_problem(self.target)  # again: the user may have put files there while the run ran
        if why is not None:
            raise OutputError(f"{self.target}: {why}; the run was not written (nothing of yours was touched)")
        old: Path | None = None
        with _signals_deferred():  # an interrupt between the two renames would leave no run at the target
            if self.target.exists():
                old = self.target.parent / f".{self.target.name}.old-{self._tag}"
                os.replace(self.target, old)
                with contextlib.suppress(OSError):
                    (old / STAGING_MARKER).write_text(self._marker, encoding="utf-8")
            os.replace(self.staging, self.target)
            self.committed = True
            RunFolder.active.discard(self)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        return self.target

    def discard(self) -> None:
        RunFolder.active.discard(self)
        if not self.committed:
            shutil.rmtree(self.staging, ignore_errors=True)

    def __enter__(self) -> RunFolder:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        if exc_type is not None or not self.committed:
            self.discard()


def read_metrics(run_dir: str | Path) -> dict[str, Any]:
    return dict(json.loads((Path(run_dir) / "metrics.json").read_text(encoding="utf-8")))
