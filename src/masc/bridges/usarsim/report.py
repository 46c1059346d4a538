"""The run folder of a flown mission, written atomically with :class:`masc.sim.runfolder.RunFolder`.

Contents::

    meta.json          toolbox "usarsim", package version, server, time scale
    metrics.json       tasks_reached, tasks_total, max_lateness_s, ... (see MissionResult.metrics)
    tasks.json         one row per task: planned/actual start, lateness, arrival error, reached
    schedules.json     the schedules flown (world frame)
    timeseries.npz     uav<id>_t_s (N,), uav<id>_xyz_m (N, 3) flown, uav<id>_truth_xyz_m (N, 3) the simulator's
                       truth at the same samples (in-process); uav<id>_planned_xyz_m (K+1, 3);
                       task_agent_id, task_id, task_planned_start_s, task_service_start_s, task_lateness_s,
                       task_arrival_error_m (T,); separation_losses (L, 3) rows (t, x, y) of pairs closer
                       than the safety radius (the metrics count them: min_separation_m, separation_violations)
    paths.png, altitude.png, lateness.png (and mission.gif with animate)
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from masc.bridges.usarsim import plots
from masc.bridges.usarsim.mission import MissionResult, lateness_summary
from masc.sim.runfolder import RunFolder


def _nan(x: float | None) -> float:
    return float("nan") if x is None else float(x)


def write_run_folder(
    result: MissionResult, out_dir: str | Path, *, animate: bool = False, server: str = "in-process", source: str = ""
) -> tuple[Path, dict[str, Any]]:
    """Write ``out_dir`` (replacing an older run there) and return (folder, metrics)."""
    t0 = time.perf_counter()
    metrics = result.metrics()
    with RunFolder(out_dir) as folder:
        folder.write_meta("usarsim", None, server=server, schedules=source, time_scale=result.time_scale)
        rows = lateness_summary(result)
        folder.write_json("tasks.json", rows)
        folder.write_json("schedules.json", [a.schedule.to_dict() for a in result.agents])
        arrays: dict[str, np.ndarray] = {}
        for a in result.agents:
            k = a.schedule.agent_id
            arrays[f"uav{k}_t_s"] = a.t_s
            arrays[f"uav{k}_xyz_m"] = a.xyz_w
            arrays[f"uav{k}_planned_xyz_m"] = a.schedule.path_xyz_m
            if a.truth_xyz_w.shape == a.xyz_w.shape:  # what the separation figures were counted on
                arrays[f"uav{k}_truth_xyz_m"] = a.truth_xyz_w
        arrays["task_agent_id"] = np.array([r["agent_id"] for r in rows], dtype=np.int64)
        arrays["task_id"] = np.array([r["task_id"] for r in rows], dtype=np.int64)
        for key in ("planned_start_s", "service_start_s", "lateness_s", "arrival_error_m"):
            arrays[f"task_{key}"] = np.array([_nan(r[key]) for r in rows], dtype=float)
        arrays["separation_losses"] = result.separation()[1]
        folder.save_timeseries(arrays)
        plots.plot_paths(result, folder.path("paths.png"))
        plots.plot_altitude(result, folder.path("altitude.png"))
        plots.plot_lateness(result, folder.path("lateness.png"))
        if animate:
            plots.animate(result, folder.path("mission.gif"))
        metrics["wall_time_s"] = result.wall_time_s + (time.perf_counter() - t0)
        folder.write_json("metrics.json", metrics)
        return folder.commit(), metrics
