"""The run folder of a mission flown over MAVLink, written atomically with :class:`masc.sim.runfolder.RunFolder`.

Contents::

    meta.json        toolbox "mavlink", package version, the connections flown on
    metrics.json     the MAVLink flight's metrics (FlightResult.metrics), the in-process reference's under
                     "reference", their relative differences under "difference", link reports and faults
    tasks.json       one row per task: UAV, label, window, planned start, arrival, service start/end, reached
    timeseries.npz   t_s (N,), xyz_m (N, n_uavs, 3) flown; uav_ids (n_uavs,); separation_losses (L, 3)
                     rows (t, x, y)
    paths.png        the tracks flown, each task point, each loss of separation ringed

The metrics carry the safety figures of every run (``min_separation_m``, ``separation_violations``,
``geofence_violation_s``, ``safety_interventions``, ``limit_violations``), the reference's too.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from masc.bridges.mavlink.fly import FlightPlan, FlightResult, compare, lateness_difference_s
from masc.sim.runfolder import RunFolder
from masc.tasking.flight import task_rows


def write_run_folder(
    out_dir: str | Path,
    plan: FlightPlan,
    flown: FlightResult,
    reference: FlightResult | None,
    late_tolerance_s: float,
    connections: list[str],
    scenario: str,
    radius_m: float = 20.0,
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
        folder.write_json("tasks.json", task_rows(plan, flown.reports, late_tolerance_s))
        folder.save_timeseries(
            {
                "t_s": flown.t_s,
                "xyz_m": flown.xyz_m,
                "uav_ids": np.array([u.uav_id for u in plan.uavs], dtype=np.int64),
                "separation_losses": flown.separation_losses,
            }
        )
        from masc.bridges.mavlink.plots import plot_paths

        plot_paths(folder.path("paths.png"), plan, flown, radius_m, late_tolerance_s)
        folder.write_json("metrics.json", metrics)
        return folder.commit(), metrics
