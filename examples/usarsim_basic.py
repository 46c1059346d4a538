"""Fly two AirRobots over the USARSim protocol against the in-process simulator and write a run folder.

Two hand-written schedules in the tasking toolbox's format (``schedules/uav_<id>.mat``) are written, read back,
flown with one controller connection each at ``time_scale`` times real time, and recorded.

    python examples/usarsim_basic.py            # writes runs/usarsim-basic
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from masc.bridges.usarsim.mission import MissionConfig, run_mission  # noqa: E402
from masc.bridges.usarsim.report import write_run_folder  # noqa: E402
from masc.bridges.usarsim.schedule import Schedule, load_schedules, write_schedule  # noqa: E402


def _schedule(agent_id: int, start: list[float], tasks: list[list[float]], starts: list[float]) -> Schedule:
    k = len(tasks)
    xyz = np.asarray(tasks, dtype=float)
    return Schedule(
        agent_id=agent_id,
        agent_type="quad",
        nom_vel_m_s=2.0,
        avail_s=0.0,
        start_xyz_m=np.asarray(start, float),
        task_ids=np.arange(agent_id * 10, agent_id * 10 + k),
        task_types=("track",) * k,
        task_xyz_m=xyz,
        start_times_s=np.asarray(starts, float),
        durations_s=np.full(k, 10.0),
        window_start_s=np.asarray(starts, float) - 10.0,
        window_end_s=np.asarray(starts, float) + 30.0,
        path_xyz_m=np.vstack([start, xyz]),
    )


def run(out: str | Path = "runs/usarsim-basic", time_scale: float = 25.0, animate: bool = False) -> dict[str, Any]:
    """Fly the example mission; returns the metrics (``tasks_reached``, ``tasks_total``, ``max_lateness_s``, ...)."""
    schedules = [
        _schedule(1, [0, 0, 0], [[20, 10, 5], [40, 30, 8]], [20.0, 50.0]),
        _schedule(2, [5, 40, 0], [[25, 45, 6], [10, 20, 4]], [20.0, 55.0]),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for s in schedules:
            write_schedule(s, Path(tmp) / "schedules", fmt="mat")
        loaded = load_schedules(tmp)
    # a sensor reading at least every 2 s of simulated time keeps the stock-sensor pose filter accurate
    result = run_mission(loaded, MissionConfig(time_scale=time_scale, tick_hz=max(10.0, time_scale / 2.0)))
    _, metrics = write_run_folder(result, out, animate=animate, server="in-process")
    return metrics


if __name__ == "__main__":
    m = run()
    print({k: m[k] for k in ("tasks_reached", "tasks_total", "max_lateness_s", "max_arrival_error_m")})
