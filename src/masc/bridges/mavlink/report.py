"""The run folder of a mission flown over MAVLink, written atomically with :class:`masc.sim.runfolder.RunFolder`.

Contents::

    meta.json        toolbox "mavlink", package version, the connections flown on
    metrics.json     the MAVLink flight's metrics (FlightResult.metrics), the in-process reference's under
                     "reference", their relative differences under "difference", link reports and faults
    tasks.json       one row per task: UAV, label, window, planned start, arrival, service start/end, reached
    timeseries.npz   t_s (N,), xyz_m (N, n_uavs, 3) flown; uav_ids (n_uavs,)
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from masc.bridges.mavlink.fly import FlightPlan, FlightResult, compare, lateness_difference_s
from masc.sim.runfolder import RunFolder


def task_rows(plan: FlightPlan, result: FlightResult, late_tolerance_s: float) -> list[dict[str, Any]]:
    rows = []
    for u, rep in zip(plan.uavs, result.reports, strict=True):
        for o in rep.outcomes:
            rows.append(
                {
                    "uav_id": u.uav_id,
                    "label": o.task.label,
                    "window_s": [o.task.earliest_s, o.task.latest_s],
                    "planned_start_s": o.task.start_s,
                    "duration_s": o.task.duration_s,
                    "arrival_s": o.arrival_s,
                    "service_start_s": o.service_start_s,
                    "service_end_s": o.service_end_s,
                    "lateness_s": o.lateness_s,
                    "reached": o.reached(late_tolerance_s),
                }
            )
    return rows


def write_run_folder(
    out_dir: str | Path,
    plan: FlightPlan,
    flown: FlightResult,
    reference: FlightResult | None,
    late_tolerance_s: float,
    connections: list[str],
    scenario: str,
) -> tuple[Path, dict[str, Any]]:
    """Write ``out_dir`` and return (folder, metrics)."""
    metrics = flown.metrics(late_tolerance_s)
    if reference is not None:
        ref = reference.metrics(late_tolerance_s)
        metrics["reference"] = ref
        metrics["difference"] = compare(ref, metrics)
        metrics["max_difference"] = max(metrics["difference"].values())
        metrics["lateness_difference_s"] = lateness_difference_s(ref, metrics)
    metrics["links"] = [asdict(r) for r in flown.links]
    metrics["faults"] = flown.faults
    with RunFolder(out_dir) as folder:
        folder.write_meta("mavlink", None, connections=connections, scenario=scenario)
        folder.write_json("tasks.json", task_rows(plan, flown, late_tolerance_s))
        folder.save_timeseries(
            {"t_s": flown.t_s, "xyz_m": flown.xyz_m, "uav_ids": np.array([u.uav_id for u in plan.uavs], dtype=np.int64)}
        )
        folder.write_json("metrics.json", metrics)
        return folder.commit(), metrics
