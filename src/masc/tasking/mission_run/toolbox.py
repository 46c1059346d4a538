"""Wiring of a tasking scenario with requests (a mission) into ``masc tasking run``.

The tasking toolbox's ``run`` hands a scenario with a non-empty ``requests`` list to :func:`run_mission`,
which runs :func:`masc.tasking.mission.run` and writes the run folder:

* ``mission.json``: per request whether it was serviced, by which UAVs, its visit start times; replanning
  reports; the baseline figure;
* ``variations.json``: for each unserviced request the reason and the alternatives (the suggested one first);
* ``mission_schedules.json``: each UAV's visits (request, position, heading, start, duration);
* ``flight_tasks.json``: the plan flown (:mod:`masc.tasking.flight`, through the safety layer unless
  ``safety.enabled`` is off): per task its window, planned and actual service start, lateness, reached;
* ``timeseries.npz``: ``t_s``, ``uavs_alive``, ``uavs_linked_to_csg``, ``uav_xyz_m`` (T, N, 3) as planned;
  ``flight_t_s`` (F,), ``flight_xyz_m`` (F, n, 3), ``flight_alive`` (F, n) as flown, ``separation_losses``
  (L, 3) rows (t, x, y);
* ``map.png`` (planned paths, flown tracks, each loss of separation ringed), ``gantt.png`` and, with a CSG
  window, ``csg_link.png``; ``animation.gif`` with ``--animate``.

The metrics add the flight's: ``tasks_reached`` of ``tasks_total`` within their windows, lateness,
``shared_services`` (services the plan puts at one place at one time) and the safety figures every run
reports (``min_separation_m``, ``separation_violations``, ``geofence_violation_s``, ``safety_interventions``,
``limit_violations``).
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np

import masc.tasking.flight as flight_mod
import masc.tasking.mission as mission_mod
from masc.scenario.tasking import TaskingScenario
from masc.sim.registry import RunOptions
from masc.sim.runfolder import RunFolder


def run_mission(scenario: TaskingScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    """Plan, replan, check and record a mission; returns the metrics."""
    from masc.tasking.mission_run import plots

    options.report("simulate", 0.0)
    o = mission_mod.run(scenario, options.stage("simulate"))
    options.report("flight", 0.0)
    plan = flight_mod.flight_plan(o)
    fence = flight_mod.fence_of(scenario.world, scenario.safety.fence_buffer_m)
    flown = flight_mod.fly(plan, scenario.safety.params(), fence, progress=options.stage("flight"))
    options.report("metrics", None)
    met = mission_mod.metrics(o)
    met.update(flown.metrics)
    folder.write_json("flight_tasks.json", flight_mod.task_rows(plan, flown.reports, 1.0))
    m = o.final
    holders: dict[int, list[int]] = {}
    starts: dict[int, list[float]] = {}
    agent_of = m.plan.agent_of(m.exp.n)
    start_of = m.plan.start_of(m.exp.n)
    for j in range(m.exp.n):
        r = m.requests[int(m.exp.req[j])]
        h = int(agent_of[j])
        if h >= 0:
            uid = h - mission_mod.LOST_BASE if h >= mission_mod.LOST_BASE else int(m.fleet.ids[h])
            holders.setdefault(r.id, []).append(uid)
            starts.setdefault(r.id, []).append(float(start_of[j]))
    serviced = {m.requests[r].id for r in m.plan.serviced}
    folder.write_json(
        "mission.json",
        {
            "requests": [
                {
                    "id": r.id,
                    "kind": r.kind,
                    "k": r.k,
                    "serviced": r.id in serviced,
                    "uavs": sorted(set(holders.get(r.id, []))) if r.id in serviced else [],
                    "visit_starts_s": sorted(starts.get(r.id, [])) if r.id in serviced else [],
                }
                for r in m.requests
            ],
            "replans": [asdict(rep) for rep in o.replans],
            "baseline_requests_serviced": o.baseline_serviced,
            "csg": None if o.csg is None else asdict(o.csg),
        },
    )
    folder.write_json("variations.json", {"variations": [v.to_dict() for v in o.variations]})
    folder.write_json(
        "mission_schedules.json",
        {
            str(u): [
                {
                    "label": v.label,
                    "xyz_m": list(v.xyz),
                    "heading_rad": v.psi,
                    "start_s": v.start_s,
                    "duration_s": v.duration_s,
                }
                for v in vs
            ]
            for u, vs in o.schedules.items()
        },
    )
    linked = np.zeros(o.t_s.size, dtype=np.int64)
    c = scenario.csg
    if c is not None:
        st = np.array([c.x_m, c.y_m, c.z_m])
        for k in range(o.t_s.size):
            if o.alive[k].any():
                linked[k] = int(o.setup.los.linked_to(o.pos[k, o.alive[k]], st, c.range_m).sum())
    folder.save_timeseries(
        {
            "t_s": o.t_s,
            "uavs_alive": o.alive.sum(axis=1).astype(np.int64),
            "uavs_linked_to_csg": linked,
            "uav_xyz_m": o.pos,
            "flight_t_s": flown.t_s,
            "flight_xyz_m": flown.xyz_m,
            "flight_alive": flown.alive,
            "separation_losses": flown.separation_losses,
        }
    )
    title = (
        f"Mission: {met['requests_serviced']}/{met['requests_total']} requests serviced "
        f"(baseline {met['baseline_requests_serviced']}), travel {met['travel']}"
    )
    if options.plots:
        done = options.steps("plots", 3)
        done(0)
        plots.plot_mission_map(folder.path("map.png"), o, title, flown, scenario.safety.radius_m)
        done(1)
        plots.plot_mission_gantt(folder.path("gantt.png"), o, "Visits per UAV; revisit chains dashed")
        done(2)
        if c is not None and c.window_s is not None:
            plots.plot_csg_link(folder.path("csg_link.png"), o)
        done(3)
    if options.animate:
        options.report("animation", 0.0)
        plots.animate_mission(folder.path("animation.gif"), o, progress=options.stage("animation"))
    return met
