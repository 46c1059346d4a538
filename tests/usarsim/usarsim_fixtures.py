"""Fixture schedules in the tasking toolbox's per-UAV format (a small deterministic generator)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from masc.bridges.usarsim.schedule import Schedule, write_schedule


def make_schedules(
    n_uavs: int = 3,
    n_tasks: int = 3,
    seed: int = 1,
    area_m: float = 60.0,
    nom_vel_m_s: float = 1.5,
    duration_s: tuple[float, float] = (5.0, 15.0),
    slack_s: float = 5.0,
) -> list[Schedule]:
    """Feasible schedules: each task's planned start leaves ``slack_s`` after travel at ``nom_vel_m_s``."""
    rng = np.random.default_rng(seed)
    out = []
    task_id = 0
    for a in range(n_uavs):
        start = np.array([rng.uniform(0, area_m), rng.uniform(0, area_m), 0.0])
        avail = float(rng.uniform(0.0, 3.0))
        t, pos = avail, start
        xyz, starts, durs, ws, we, ids = [], [], [], [], [], []
        for _ in range(n_tasks):
            p = np.array([rng.uniform(0, area_m), rng.uniform(0, area_m), rng.uniform(3.0, 12.0)])
            s = t + float(np.linalg.norm(p - pos)) / nom_vel_m_s + slack_s
            d = float(rng.uniform(*duration_s))
            xyz.append(p)
            starts.append(round(s, 3))
            durs.append(round(d, 3))
            ws.append(round(max(0.0, s - 20.0), 3))
            we.append(round(s + 20.0, 3))
            ids.append(task_id)
            task_id += 1
            t, pos = s + d, p
        xyz_a = np.array(xyz)
        out.append(
            Schedule(
                agent_id=a + 1,
                agent_type="quad",
                nom_vel_m_s=nom_vel_m_s,
                avail_s=avail,
                start_xyz_m=start,
                task_ids=np.array(ids, dtype=np.int64),
                task_types=tuple("track" if i % 2 else "rescue" for i in ids),
                task_xyz_m=xyz_a,
                start_times_s=np.array(starts),
                durations_s=np.array(durs),
                window_start_s=np.array(ws),
                window_end_s=np.array(we),
                path_xyz_m=np.vstack([start, xyz_a]),
            )
        )
    return out


def write_run_folder(root: Path, schedules: list[Schedule], fmt: str = "both") -> Path:
    """A tasking-like run folder: ``root/schedules/uav_<id>.{mat,json}`` plus ``index.json``."""
    folder = root / "schedules"
    files: list[str] = []
    for s in schedules:
        files += [p.name for p in write_schedule(s, folder, fmt)]
    (folder / "index.json").write_text(
        json.dumps({"files": files, "world": {"xmin": 0, "xmax": 60, "ymin": 0, "ymax": 60, "zmin": 0, "zmax": 15}})
    )
    return root
