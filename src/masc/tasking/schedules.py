"""Per-UAV schedules (the contract with the USARSim control program) and the assignment report.

``schedules/uav_<agent_id>.mat`` (scipy.io.savemat) and ``schedules/uav_<agent_id>.json`` hold the same
fields, K = number of tasks in the agent's path:

================  ===========  ==============================================================
field             shape        meaning
================  ===========  ==============================================================
agent_id          int          agent id of the scenario
agent_type        str          agent type name
nom_vel_m_s       float        cruise speed, m/s
avail_s           float        availability time, s
start_xyz_m       1 x 3        start position, m
task_ids          1 x K int    task ids in path (execution) order
task_types        K str        task type names
task_xyz_m        K x 3        task positions, m
start_times_s     1 x K        planned service start, s
durations_s       1 x K        service durations, s
window_start_s    1 x K        earliest start of each task, s
window_end_s      1 x K        latest start of each task, s
path_xyz_m        (K+1) x 3    start position, then the task positions in path order, m
================  ===========  ==============================================================

``schedules/index.json`` lists the files (one entry per agent) and the world bounds.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import scipy.io

from masc.core.errors import InputFileError
from masc.core.io import atomic_write_json
from masc.tasking.engine import CbbaResult
from masc.tasking.problem import Problem

SCHEDULE_FIELDS = (
    "agent_id",
    "agent_type",
    "nom_vel_m_s",
    "avail_s",
    "start_xyz_m",
    "task_ids",
    "task_types",
    "task_xyz_m",
    "start_times_s",
    "durations_s",
    "window_start_s",
    "window_end_s",
    "path_xyz_m",
)


def agent_schedule(prob: Problem, result: CbbaResult, i: int) -> dict[str, Any]:
    """The schedule of agent index ``i`` as arrays with the shapes of the table above."""
    path = np.asarray(result.plans[i].path, dtype=np.int64)
    k = path.size
    start = np.asarray(prob.agent_xyz[i], float).reshape(1, 3)
    txyz = np.asarray(prob.task_xyz[path], float).reshape(k, 3)
    return {
        "agent_id": int(prob.agent_ids[i]),
        "agent_type": str(prob.agent_types[i]),
        "nom_vel_m_s": float(prob.nom_vel[i]),
        "avail_s": float(prob.avail[i]),
        "start_xyz_m": start,
        "task_ids": np.asarray(prob.task_ids[path], dtype=np.int64).reshape(1, k),
        "task_types": [str(prob.task_types[j]) for j in path],
        "task_xyz_m": txyz,
        "start_times_s": np.asarray(result.plans[i].times, float).reshape(1, k),
        "durations_s": np.asarray(prob.duration[path], float).reshape(1, k),
        "window_start_s": np.asarray(prob.start[path], float).reshape(1, k),
        "window_end_s": np.asarray(prob.end[path], float).reshape(1, k),
        "path_xyz_m": np.vstack([start, txyz]),
    }


def write_schedules(folder: Path, prob: Problem, result: CbbaResult, world: dict[str, float]) -> list[Path]:
    """Write ``uav_<id>.mat`` and ``uav_<id>.json`` per agent and ``index.json`` into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    entries = []
    for i in range(prob.n_agents):
        sch = agent_schedule(prob, result, i)
        stem = f"uav_{sch['agent_id']}"
        mat = dict(sch)
        mat["task_types"] = np.array(sch["task_types"], dtype=object).reshape(1, -1)
        scipy.io.savemat(folder / f"{stem}.mat", mat, do_compression=False, oned_as="row")
        written.append(folder / f"{stem}.mat")
        written.append(atomic_write_json(folder / f"{stem}.json", sch))
        entries.append(
            {
                "agent_id": sch["agent_id"],
                "agent_type": sch["agent_type"],
                "mat": f"{stem}.mat",
                "json": f"{stem}.json",
                "n_tasks": len(sch["task_types"]),
            }
        )
    written.append(
        atomic_write_json(
            folder / "index.json", {"schedules": entries, "world": world, "fields": list(SCHEDULE_FIELDS)}
        )
    )
    return written


def read_schedule_json(path: str | Path) -> dict[str, Any]:
    """Read a ``uav_<id>.json`` schedule back into arrays of the documented shapes."""
    p = Path(path)
    try:
        raw = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise InputFileError(f"{p}: cannot read schedule ({err})") from None
    missing = [f for f in SCHEDULE_FIELDS if f not in raw]
    if missing:
        raise InputFileError(f"{p}: schedule lacks fields {missing}")
    k = len(raw["task_types"])
    out = dict(raw)
    out["start_xyz_m"] = np.asarray(raw["start_xyz_m"], float).reshape(1, 3)
    out["task_xyz_m"] = np.asarray(raw["task_xyz_m"], float).reshape(k, 3)
    out["path_xyz_m"] = np.asarray(raw["path_xyz_m"], float).reshape(k + 1, 3)
    out["task_ids"] = np.asarray(raw["task_ids"], np.int64).reshape(1, k)
    for f in ("start_times_s", "durations_s", "window_start_s", "window_end_s"):
        out[f] = np.asarray(raw[f], float).reshape(1, k)
    return out


def assignment_report(prob: Problem, result: CbbaResult) -> dict[str, Any]:
    """Assignment (task -> agent, start), per-agent paths, and what each connected component decided."""
    tasks = []
    for i, plan in enumerate(result.plans):
        for j, t in zip(plan.path, plan.times, strict=True):
            tasks.append(
                {
                    "task_id": int(prob.task_ids[j]),
                    "agent_id": int(prob.agent_ids[i]),
                    "start_s": t,
                    "end_service_s": t + float(prob.duration[j]),
                }
            )
    tasks.sort(key=lambda e: e["task_id"])
    agents = [
        {
            "agent_id": int(prob.agent_ids[i]),
            "bundle": [int(prob.task_ids[j]) for j in p.bundle],
            "path": [int(prob.task_ids[j]) for j in p.path],
            "start_times_s": list(p.times),
            "scores": list(p.scores),
        }
        for i, p in enumerate(result.plans)
    ]
    comps: list[dict[str, Any]] = []
    for c in result.components:
        taken = sorted({int(prob.task_ids[j]) for i in c for j in result.plans[i].path})
        comps.append(
            {
                "agent_ids": [int(prob.agent_ids[i]) for i in c],
                "tasks": taken,
                "score": float(sum(sum(result.plans[i].scores) for i in c)),
                "agree": bool((result.winners[c] == result.winners[c[0]]).all()),
            }
        )
    claimed: dict[int, list[int]] = {}
    for ci, comp in enumerate(comps):
        for tid in comp["tasks"]:
            claimed.setdefault(tid, []).append(ci)
    return {
        "assignment": tasks,
        "agents": agents,
        "unassigned_task_ids": sorted(set(int(x) for x in prob.task_ids) - {e["task_id"] for e in tasks}),
        "components": comps,
        "tasks_claimed_by_several_components": sorted(t for t, cs in claimed.items() if len(cs) > 1),
    }


def planned_positions(prob: Problem, result: CbbaResult, t_s: np.ndarray) -> np.ndarray:
    """Where each agent is at times ``t_s`` (T,) when it flies its schedule: (T, N, 3), m.

    An agent waits at its start until ``avail_s``; it leaves for its next task when the previous service ends
    (or at ``avail_s``), flies straight at ``nom_vel`` and waits at the task until the planned start.
    """
    t_s = np.asarray(t_s, float)
    out = np.repeat(np.asarray(prob.agent_xyz, float)[None], t_s.size, axis=0)
    for i, plan in enumerate(result.plans):
        pos = np.asarray(prob.agent_xyz[i], float)
        free = float(prob.avail[i])
        for j, start in zip(plan.path, plan.times, strict=True):
            target = np.asarray(prob.task_xyz[j], float)
            fly = float(np.linalg.norm(target - pos)) / float(prob.nom_vel[i])
            frac = np.clip((t_s - free) / fly, 0.0, 1.0) if fly > 0 else (t_s >= free).astype(float)
            moving = t_s >= free
            out[moving, i] = pos + frac[moving, None] * (target - pos)
            pos = target
            free = start + float(prob.duration[j])
    return out
