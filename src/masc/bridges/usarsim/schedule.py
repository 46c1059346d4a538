"""Per-UAV schedules written by the tasking toolbox (``schedules/uav_<id>.mat`` / ``.json``), read and checked.

Fields (world frame: x East, y North, z up; metres, seconds from mission start):

==================  ========  ==========================================================
agent_id            int       UAV id
agent_type          str       e.g. ``quad``
nom_vel_m_s         float     cruise speed the plan assumed
avail_s             float     time the UAV becomes available
start_xyz_m         (3,)      start position
task_ids            (K,)      task ids in service order
task_types          K str     task types
task_xyz_m          (K, 3)    task positions
start_times_s       (K,)      planned service start
durations_s         (K,)      service durations
window_start_s      (K,)      earliest start
window_end_s        (K,)      latest start
path_xyz_m          (K+1, 3)  start, then the tasks in path order
==================  ========  ==========================================================

``.mat`` files come through :func:`scipy.io.loadmat`, which returns MATLAB's 2-D shapes (1xK rows, 1x1 scalars,
char arrays, cell arrays of strings); :func:`_as_vector` and friends flatten them. Any fault raises
:class:`masc.core.errors.InputFileError` naming the file and the field.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from masc.core.errors import InputFileError
from masc.tasking.schedules import SCHEDULE_FIELDS

FloatArray = NDArray[np.float64]

# The schedule file contract is defined once, by the tasking toolbox that writes the files.
_FIELDS = SCHEDULE_FIELDS


@dataclass(frozen=True)
class Schedule:
    """One UAV's schedule (see the module table for fields and units)."""

    agent_id: int
    agent_type: str
    nom_vel_m_s: float
    avail_s: float
    start_xyz_m: FloatArray
    task_ids: NDArray[np.int64]
    task_types: tuple[str, ...]
    task_xyz_m: FloatArray
    start_times_s: FloatArray
    durations_s: FloatArray
    window_start_s: FloatArray
    window_end_s: FloatArray
    path_xyz_m: FloatArray
    source: str = ""

    @property
    def n_tasks(self) -> int:
        return int(self.task_ids.size)

    @property
    def end_time_s(self) -> float:
        """Planned end of the last service (or ``avail_s`` when there are no tasks)."""
        if self.n_tasks == 0:
            return float(self.avail_s)
        return float(np.max(self.start_times_s + self.durations_s))

    def to_dict(self) -> dict[str, Any]:
        return {
            "agent_id": self.agent_id,
            "agent_type": self.agent_type,
            "nom_vel_m_s": self.nom_vel_m_s,
            "avail_s": self.avail_s,
            "start_xyz_m": self.start_xyz_m.tolist(),
            "task_ids": self.task_ids.tolist(),
            "task_types": list(self.task_types),
            "task_xyz_m": self.task_xyz_m.tolist(),
            "start_times_s": self.start_times_s.tolist(),
            "durations_s": self.durations_s.tolist(),
            "window_start_s": self.window_start_s.tolist(),
            "window_end_s": self.window_end_s.tolist(),
            "path_xyz_m": self.path_xyz_m.tolist(),
        }


def _err(source: str, field: str, reason: str) -> InputFileError:
    return InputFileError(f"{source}: {field}: {reason}")


def _unwrap(value: Any) -> Any:
    """Peel MATLAB wrappers: 1x1 object arrays and 1-element containers."""
    while isinstance(value, np.ndarray) and value.dtype == object and value.size == 1:
        value = value.reshape(-1)[0]
    return value


def _as_vector(value: Any, source: str, field: str) -> FloatArray:
    value = _unwrap(value)
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise _err(source, field, "must be numbers") from None
    if not np.all(np.isfinite(arr)):
        raise _err(source, field, "must be finite numbers")
    return arr


def _as_scalar(value: Any, source: str, field: str) -> float:
    arr = _as_vector(value, source, field)
    if arr.size != 1:
        raise _err(source, field, f"must be one number, got {arr.size}")
    return float(arr[0])


def _as_matrix3(value: Any, source: str, field: str, rows: int) -> FloatArray:
    arr = _as_vector(value, source, field)
    if arr.size != 3 * rows:
        raise _err(source, field, f"must be {rows}x3, got {arr.size} numbers")
    raw = np.asarray(_unwrap(value), dtype=float)
    if raw.ndim == 2 and raw.shape == (3, rows) and rows != 3:
        raw = raw.T  # stored column-wise
    return np.asarray(raw, dtype=float).reshape(rows, 3)


def _as_string(value: Any, source: str, field: str) -> str:
    value = _unwrap(value)
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "US":
            return "".join(str(x) for x in value.reshape(-1)).strip()
        if value.size == 0:
            return ""
    if isinstance(value, str | int | float | np.integer | np.floating | np.str_):
        return str(value).strip()
    raise _err(source, field, "must be text")


def _as_strings(value: Any, source: str, field: str, k: int) -> tuple[str, ...]:
    if isinstance(value, str):
        items: list[Any] = [value]
    elif isinstance(value, np.ndarray):
        items = [str(x) for x in value.reshape(-1)] if value.dtype.kind in "US" else list(value.reshape(-1))
    elif isinstance(value, list | tuple):
        items = list(value)
    else:
        raise _err(source, field, f"must be a list of {k} strings")
    out = tuple(_as_string(x, source, field) for x in items)
    if len(out) != k:
        raise _err(source, field, f"must hold {k} strings (one per task), got {len(out)}")
    return out


def schedule_from_mapping(data: dict[str, Any], source: str) -> Schedule:
    """Build and check a :class:`Schedule` from loaded fields (JSON dict or ``loadmat`` result)."""
    missing = [f for f in _FIELDS if f not in data]
    if missing:
        raise _err(source, missing[0], "required field is missing")
    agent_id_f = _as_scalar(data["agent_id"], source, "agent_id")
    if agent_id_f != int(agent_id_f):
        raise _err(source, "agent_id", "must be an integer")
    ids = _as_vector(data["task_ids"], source, "task_ids")
    k = int(ids.size)
    if np.any(ids != np.round(ids)):
        raise _err(source, "task_ids", "must be integers")
    vectors = {}
    for f in ("start_times_s", "durations_s", "window_start_s", "window_end_s"):
        v = _as_vector(data[f], source, f)
        if v.size != k:
            raise _err(source, f, f"must hold {k} values (one per task), got {v.size}")
        vectors[f] = v
    for f in ("durations_s", "start_times_s", "window_start_s"):
        if np.any(vectors[f] < 0):
            raise _err(source, f, "must be >= 0 (seconds from the mission start)")
    if np.any(vectors["window_end_s"] < vectors["window_start_s"]):
        raise _err(source, "window_end_s", "must not be before window_start_s")
    avail = _as_scalar(data["avail_s"], source, "avail_s")
    if avail < 0:
        raise _err(source, "avail_s", "must be >= 0")
    agent_type = _as_string(data["agent_type"], source, "agent_type")
    if not agent_type.strip():
        raise _err(source, "agent_type", "must not be empty")
    nom = _as_scalar(data["nom_vel_m_s"], source, "nom_vel_m_s")
    if nom <= 0:
        raise _err(source, "nom_vel_m_s", "must be > 0")
    start = _as_vector(data["start_xyz_m"], source, "start_xyz_m")
    if start.size != 3:
        raise _err(source, "start_xyz_m", f"must be 3 numbers, got {start.size}")
    task_xyz = _as_matrix3(data["task_xyz_m"], source, "task_xyz_m", k) if k else np.zeros((0, 3))
    path = _as_matrix3(data["path_xyz_m"], source, "path_xyz_m", k + 1)
    return Schedule(
        agent_id=int(agent_id_f),
        agent_type=agent_type,
        nom_vel_m_s=nom,
        avail_s=avail,
        start_xyz_m=start,
        task_ids=ids.astype(np.int64),
        task_types=_as_strings(data["task_types"], source, "task_types", k) if k else (),
        task_xyz_m=task_xyz,
        path_xyz_m=path,
        source=source,
        **vectors,
    )


def load_schedule(path: str | Path) -> Schedule:
    """Read one schedule file (``.mat`` or ``.json``).

    Raises
    ------
    InputFileError
        Missing, unreadable or malformed file; a field missing or of the wrong shape.
    """
    p = Path(path)
    source = str(p)
    if not p.is_file():
        raise InputFileError(f"{source}: schedule file not found")
    if p.suffix.lower() == ".json":
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise InputFileError(f"{source}: not a readable JSON file ({err})") from None
        if not isinstance(data, dict):
            raise InputFileError(f"{source}: must hold a JSON object of schedule fields")
        return schedule_from_mapping(data, source)
    if p.suffix.lower() == ".mat":
        mat = _loadmat_isolated(p)
        data = {k: v for k, v in mat.items() if not k.startswith("__")}
        return schedule_from_mapping(data, source)
    raise InputFileError(f"{source}: unsupported schedule format (expected .mat or .json)")


MAX_MAT_BYTES = 64 * 1024 * 1024
MAT_READ_TIMEOUT_S = 30.0


def _loadmat_child(path: str, conn: Any) -> None:
    import scipy.io

    try:
        conn.send(("ok", scipy.io.loadmat(path)))
    except Exception as err:  # scipy raises many types (ValueError, MatReadError, OSError, ...)
        conn.send(("error", f"{type(err).__name__}: {err}"))
    finally:
        conn.close()


def _loadmat_isolated(p: Path) -> dict[str, Any]:
    """``scipy.io.loadmat`` in a forked child process.

    scipy's MAT-5 reader is compiled code that can crash the whole process (a segmentation fault) on a
    damaged file, and a huge length field can make it allocate without bound; in a child, a crash or a hang
    is one clear :class:`InputFileError` instead.
    """
    import multiprocessing

    source = str(p)
    try:
        size = p.stat().st_size
    except OSError as err:
        raise InputFileError(f"{source}: cannot be read ({err.strerror})") from None
    if size > MAX_MAT_BYTES:
        raise InputFileError(f"{source}: is {size:,} bytes, over the limit of {MAX_MAT_BYTES:,} for a schedule")
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_loadmat_child, args=(source, child), daemon=True)
    proc.start()
    child.close()
    try:
        if not parent.poll(MAT_READ_TIMEOUT_S):
            raise InputFileError(f"{source}: reading the .mat file did not finish in {MAT_READ_TIMEOUT_S:g} s")
        status, payload = parent.recv()
    except EOFError:
        proc.join()
        raise InputFileError(f"{source}: not a readable .mat file (the reader crashed on it)") from None
    finally:
        if proc.is_alive():
            proc.kill()
        proc.join()
        parent.close()
    if status != "ok":
        raise InputFileError(f"{source}: not a readable .mat file ({payload})")
    return dict(payload)


def find_schedule_files(folder: str | Path) -> list[Path]:
    """The per-UAV schedule files in ``folder`` or in its ``schedules/`` sub-folder (``.mat`` preferred).

    Raises
    ------
    InputFileError
        The folder does not exist or holds no ``uav_*.mat`` / ``uav_*.json``.
    """
    root = Path(folder)
    if not root.is_dir():
        raise InputFileError(f"{root}: schedule folder not found")
    for cand in (root, root / "schedules"):
        if not cand.is_dir():
            continue
        mats = sorted(cand.glob("uav_*.mat"))
        jsons = sorted(cand.glob("uav_*.json"))
        by_stem: dict[str, Path] = {p.stem: p for p in jsons}
        by_stem.update({p.stem: p for p in mats})
        if by_stem:
            return [by_stem[s] for s in sorted(by_stem, key=_uav_sort_key)]
    raise InputFileError(f"{root}: no uav_<id>.mat or uav_<id>.json schedules here or in {root / 'schedules'}")


def _uav_sort_key(stem: str) -> tuple[int, str]:
    tail = stem.removeprefix("uav_")
    return (int(tail), stem) if tail.isdigit() else (1 << 30, stem)


def load_schedules(folder: str | Path) -> list[Schedule]:
    """All schedules of a schedules folder (or of a tasking run folder holding ``schedules/``)."""
    scheds = [load_schedule(p) for p in find_schedule_files(folder)]
    ids = [s.agent_id for s in scheds]
    if len(set(ids)) != len(ids):
        dup = next(i for i in ids if ids.count(i) > 1)
        raise InputFileError(f"{folder}: two schedules for agent_id {dup}")
    return scheds


def write_schedule(s: Schedule, folder: str | Path, fmt: str = "both") -> list[Path]:
    """Write ``uav_<id>.mat`` and/or ``.json`` (the tasking toolbox's format; used by tests and examples)."""
    out: list[Path] = []
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    d = s.to_dict()
    if fmt in ("both", "json"):
        p = folder / f"uav_{s.agent_id}.json"
        p.write_text(json.dumps(d, indent=1), encoding="utf-8")
        out.append(p)
    if fmt in ("both", "mat"):
        import scipy.io

        p = folder / f"uav_{s.agent_id}.mat"
        mat = {
            k: (
                np.asarray(v, dtype=float).reshape(1, -1)
                if k in ("task_ids", "start_times_s", "durations_s", "window_start_s", "window_end_s", "start_xyz_m")
                else v
            )
            for k, v in d.items()
        }
        mat["task_types"] = np.array(list(s.task_types), dtype=object).reshape(1, -1)
        mat["task_xyz_m"] = np.asarray(s.task_xyz_m, dtype=float).reshape(-1, 3)
        mat["path_xyz_m"] = np.asarray(s.path_xyz_m, dtype=float).reshape(-1, 3)
        scipy.io.savemat(str(p), mat)
        out.append(p)
    return out
