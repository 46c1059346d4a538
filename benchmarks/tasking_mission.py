"""Benchmark of the mission planner (issue: tasking for the seed's full request model).

20 fixed-wing UAVs of 2 types, 60 requests (k in {1, 2, 3}, 30 % with revisits) in a 10 km area with 6
obstacles, links of 5 km with line of sight plus the CSG as a relay node, Dubins travel, the CSG window rule
(900 s) planned as a relay chain; packet loss 0 % and 30 %. For each seed and loss:

* requests serviced by the decentralised coupled CBBA against the centralised sequential-greedy baseline
  that sees everything (same request model, same travel model), CBBA rounds, messages, wall time;
* replanning after losing 2 UAVs at 900 s: requests still serviced, assignments changed against a plan
  from scratch of the same residual problem, under-way sub-tasks kept.

Targets: serviced >= 95 % of the baseline at 0 % loss and >= 90 % at 30 % loss (ratio of the totals over
the seeds). Run: ``PYTHONPATH=src python benchmarks/tasking_mission.py [--seeds 5]``; writes
``benchmarks/results/tasking_mission.json``.

Part ``safety`` (``--part safety``): the planned missions flown (:mod:`masc.tasking.flight`) with the safety
layer on and off, on the shipped ``tasking-mission.yaml`` (its seed replaced by each benchmark seed: packet
loss and so the plan change with it) and on the 20-UAV mission above; with ``--mavlink-seeds K`` also the
20-UAV mission of the first K seeds over MAVLink on simulated vehicles (``masc.bridges.mavlink.fly``). Per
case: minimum separation, losses of separation (pair-steps closer than Ra = 20 m), geofence seconds,
interventions, and the price: tasks reached within their windows and mean lateness, guard on against off;
``shared`` counts the services the plan itself puts at one place at one time. Targets with the guard: min
separation >= 20 m and 0 geofence seconds in every run. Seeds from 100 (the flights were developed on 0-99):

    PYTHONPATH=src python benchmarks/tasking_mission.py --part safety [--seeds 20] [--big-seeds 5] [--mavlink-seeds 1]
                                                        [--no-in-process] [--out FILE]

writes ``benchmarks/results/tasking_mission_safety.json``.
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from masc.core.io import atomic_write_json
from masc.tasking import mission as mission_mod
from masc.tasking.mission_instances import mission_instance, to_scenario

TARGETS = {0.0: 0.95, 0.3: 0.90}
SAFETY_KEYS = (
    "min_separation_m",
    "separation_violations",
    "geofence_violation_s",
    "safety_interventions",
    "safety_band_fraction",
    "tasks_total",
    "tasks_reached",
    "mean_lateness_s",
    "max_lateness_s",
    "shared_services",
)


def one(seed: int, loss: float) -> dict[str, Any]:
    inst = mission_instance(n_uav=20, n_req=60, seed=seed, area_m=10_000.0, revisit_fraction=0.3, n_obstacles=6)
    lost = [int(inst.fleet.ids[2]), int(inst.fleet.ids[15])]
    sc = to_scenario(inst, loss=loss, seed=seed, replan_events=[{"t_s": 900.0, "lose_uavs": lost}])
    t0 = time.perf_counter()
    o = mission_mod.run(sc)
    wall = time.perf_counter() - t0
    met = mission_mod.metrics(o)
    rep = o.replans[0]
    init = o.initial.plan
    return {
        "seed": seed,
        "loss": loss,
        "requests_total": met["requests_total"],
        "serviced": met["requests_serviced_initial"],
        "baseline": met["baseline_requests_serviced"],
        "rounds": int(init.rounds),
        "messages": int(init.messages),
        "outer_iterations": int(init.outer_iterations),
        "plan_wall_time_s": float(init.wall_time_s),
        "conflicts": int(init.conflicts),
        "converged": bool(met["converged"]),
        "components": int(o.stats.get("components", 0)),
        "replan_serviced_after": met["requests_serviced"],
        "replan_conflicts": int(o.final.plan.conflicts),
        "replan_changes": int(rep.changes),
        "replan_changes_from_scratch": int(rep.from_scratch_changes),
        "replan_serviced_from_scratch": int(rep.serviced_from_scratch),
        "replan_kept_under_way": int(rep.kept_under_way),
        "replan_under_way": int(rep.under_way_total),
        "replan_rounds": int(rep.rounds),
        "replan_messages": int(rep.messages),
        "csg_constraint_met": met["csg_constraint_met"],
        "variations": met["variations"],
        "total_wall_time_s": wall,
    }


def _scenario(case: str, seed: int) -> Any:
    from masc.scenario.base import load_scenario_file
    from masc.scenario.tasking import TaskingScenario
    from masc.sim.registry import scenario_resource

    if case == "shipped_mission":
        sc = load_scenario_file(scenario_resource("tasking-mission.yaml"), TaskingScenario)
        return sc.model_copy(update={"seed": seed})
    inst = mission_instance(n_uav=20, n_req=60, seed=seed, area_m=10_000.0, revisit_fraction=0.3, n_obstacles=6)
    return to_scenario(inst, seed=seed)


def fly_case(job: tuple[str, int]) -> list[dict[str, Any]]:
    """Plan once, fly with the guard off and on (in process); one row per flight."""
    from masc.tasking import flight

    case, seed = job
    sc = _scenario(case, seed)
    plan = flight.flight_plan(mission_mod.run(sc))
    fence = flight.fence_of(sc.world, sc.safety.fence_buffer_m)
    rows = []
    for on in (False, True):
        t0 = time.perf_counter()
        f = flight.fly(plan, sc.safety.model_copy(update={"enabled": on}).params(), fence)
        m = f.metrics
        rows.append({"case": case, "seed": seed, "path": "in-process", "guard": on, **{k: m[k] for k in SAFETY_KEYS}})
        rows[-1]["wall_s"] = time.perf_counter() - t0
    return rows


def fly_mavlink_case(seed: int, speedup: float) -> list[dict[str, Any]]:
    """The 20-UAV mission of ``seed`` over MAVLink on simulated vehicles, guard off and on."""
    from masc.bridges.mavlink.fly import FlightSafety, MavlinkFlightConfig, fly_mavlink
    from masc.bridges.mavlink.frames import Home
    from masc.tasking import flight

    sc = _scenario("mission_20uav", seed)
    plan = flight.flight_plan(mission_mod.run(sc))
    fence = flight.fence_of(sc.world, sc.safety.fence_buffer_m)
    rows = []
    for on in (False, True):
        safety = FlightSafety(sc.safety.model_copy(update={"enabled": on}).params(), fence)
        t0 = time.perf_counter()
        r = fly_mavlink(plan, Home(), MavlinkFlightConfig(speedup=speedup, safety=safety))
        m = r.metrics(1.0)
        m["shared_services"] = flight.shared_services(plan, sc.safety.radius_m)
        rows.append({"case": "mission_20uav", "seed": seed, "path": "mavlink", "guard": on})
        rows[-1].update({k: m[k] for k in SAFETY_KEYS})
        rows[-1]["wall_s"] = time.perf_counter() - t0
    return rows


def _print_row(r: dict[str, Any]) -> None:
    sep = r["min_separation_m"]
    print(
        f"{r['case']:>15} {r['seed']:4d} {r['path']:>10} {'on' if r['guard'] else 'off':>5} "
        f"{'-' if sep is None else f'{sep:8.1f}':>8} {r['separation_violations']:6d} "
        f"{r['geofence_violation_s']:7.0f} {r['safety_interventions']:6.3f} {r['safety_band_fraction']:5.2f} "
        f"{r['tasks_reached']:4d}/{r['tasks_total']:<4d} {r['mean_lateness_s']:7.2f} {r['max_lateness_s']:7.1f} "
        f"{r['shared_services']:6d} {r['wall_s']:7.1f}",
        flush=True,
    )


def safety_part(args: argparse.Namespace) -> None:
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    big = range(args.first_seed, args.first_seed + (args.seeds if args.big_seeds is None else args.big_seeds))
    jobs = [("mission_20uav", s) for s in big] + [("shipped_mission", s) for s in seeds]
    print(
        f"{'case':>15} {'seed':>4} {'path':>10} {'guard':>5} {'min sep':>8} {'losses':>6} {'fence s':>7} "
        f"{'interv':>6} {'band':>5} {'reached':>9} {'late s':>7} {'max s':>7} {'shared':>6} {'wall s':>7}"
    )
    rows: list[dict[str, Any]] = []
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        for out in pool.map(fly_case, jobs if args.in_process else []):
            for r in out:
                rows.append(r)
                _print_row(r)
    for seed in list(big)[: args.mavlink_seeds]:
        for r in fly_mavlink_case(seed, args.speedup):
            rows.append(r)
            _print_row(r)
    summary: dict[str, Any] = {}
    print("\nsummary (over the seeds)")
    for case, path in sorted({(r["case"], r["path"]) for r in rows}):
        s: dict[str, Any] = {}
        for on in (False, True):
            sel = [r for r in rows if r["case"] == case and r["path"] == path and r["guard"] == on]
            seps = [r["min_separation_m"] for r in sel if r["min_separation_m"] is not None]
            s["on" if on else "off"] = {
                "runs": len(sel),
                "min_separation_m": min(seps) if seps else None,
                "separation_violations": sum(r["separation_violations"] for r in sel),
                "runs_with_losses": sum(r["separation_violations"] > 0 for r in sel),
                "geofence_violation_s": sum(r["geofence_violation_s"] for r in sel),
                "mean_interventions": sum(r["safety_interventions"] for r in sel) / max(1, len(sel)),
                "tasks_reached": sum(r["tasks_reached"] for r in sel),
                "tasks_total": sum(r["tasks_total"] for r in sel),
                "mean_lateness_s": sum(r["mean_lateness_s"] for r in sel) / max(1, len(sel)),
                "max_lateness_s": max((r["max_lateness_s"] for r in sel), default=0.0),
                "shared_services": sum(r["shared_services"] for r in sel),
            }
        on, off = s["on"], s["off"]
        s["met"] = (
            bool(on["min_separation_m"] is not None and on["min_separation_m"] >= 20.0)
            and on["geofence_violation_s"] == 0
        )
        summary[f"{case}/{path}"] = s
        print(
            f"  {case} ({path}, {on['runs']} runs): guard on: min {on['min_separation_m']:.1f} m, "
            f"{on['separation_violations']} losses, {on['geofence_violation_s']:.0f} fence s, interventions "
            f"{on['mean_interventions']:.3f}; off: min {off['min_separation_m']:.1f} m, "
            f"{off['separation_violations']} losses in {off['runs_with_losses']} runs, "
            f"{off['geofence_violation_s']:.0f} fence s. Tasks reached {on['tasks_reached']}/{on['tasks_total']} "
            f"(off {off['tasks_reached']}/{off['tasks_total']}), mean lateness {on['mean_lateness_s']:.2f} s "
            f"(off {off['mean_lateness_s']:.2f} s), max {on['max_lateness_s']:.1f} s (off "
            f"{off['max_lateness_s']:.1f} s); plan's shared services {on['shared_services']}; target "
            f"{'met' if s['met'] else 'NOT met'}",
            flush=True,
        )
    out = args.out or Path(__file__).parent / "results" / "tasking_mission_safety.json"
    seeds_note = {
        "shipped_mission": f"{seeds.start}-{seeds.stop - 1}",
        "mission_20uav": f"{big.start}-{big.stop - 1}",
        "mavlink": f"{big.start}-{big.start + min(args.mavlink_seeds, len(big)) - 1}" if args.mavlink_seeds else None,
    }
    atomic_write_json(out, {"seeds": seeds_note, "rows": rows, "summary": summary})
    print(f"wrote {out}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=["plan", "safety"], default="plan")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--first-seed", type=int, default=100, help="first seed of --part safety")
    ap.add_argument("--workers", type=int, default=2, help="processes of --part safety")
    ap.add_argument("--big-seeds", type=int, default=None, help="seeds of the 20-UAV mission (default --seeds)")
    ap.add_argument("--mavlink-seeds", type=int, default=0, help="20-UAV seeds also flown over MAVLink")
    ap.add_argument("--speedup", type=float, default=20.0, help="speed-up of the simulated MAVLink vehicles")
    ap.add_argument(
        "--no-in-process", dest="in_process", action="store_false", help="--part safety: the MAVLink flights only"
    )
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    if args.part == "safety":
        safety_part(args)
        return
    args.out = args.out or Path(__file__).parent / "results" / "tasking_mission.json"
    rows = []
    hdr = (
        f"{'loss':>5} {'seed':>4} {'served':>6} {'base':>5} {'ratio':>6} {'rounds':>6} {'msgs':>7} {'wall s':>7} "
        f"{'conf':>4} {'comp':>4} | {'after':>5} {'chg':>4} {'scratch':>7} {'kept':>9} {'csg':>4}"
    )
    print(hdr)
    for loss in TARGETS:
        for seed in range(args.seeds):
            r = one(seed, loss)
            rows.append(r)
            print(
                f"{loss:5.0%} {seed:4d} {r['serviced']:6d} {r['baseline']:5d} {r['serviced'] / r['baseline']:6.3f} "
                f"{r['rounds']:6d} {r['messages']:7d} {r['plan_wall_time_s']:7.2f} {r['conflicts']:4d} "
                f"{r['components']:4d} | "
                f"{r['replan_serviced_after']:5d} {r['replan_changes']:4d} {r['replan_changes_from_scratch']:7d} "
                f"{r['replan_kept_under_way']:4d}/{r['replan_under_way']:<4d} {str(r['csg_constraint_met'])[:4]:>4}",
                flush=True,
            )
    summary = {}
    print("\nsummary (totals over seeds)")
    for loss, target in TARGETS.items():
        sel = [r for r in rows if r["loss"] == loss]
        got = sum(r["serviced"] for r in sel)
        base = sum(r["baseline"] for r in sel)
        ratio = got / base if base else 0.0
        s = {
            "serviced": got,
            "baseline": base,
            "ratio": ratio,
            "target_ratio": target,
            "met": ratio >= target,
            "mean_rounds": sum(r["rounds"] for r in sel) / len(sel),
            "mean_messages": sum(r["messages"] for r in sel) / len(sel),
            "mean_plan_wall_time_s": sum(r["plan_wall_time_s"] for r in sel) / len(sel),
            "replan_serviced_after": sum(r["replan_serviced_after"] for r in sel),
            "replan_changes": sum(r["replan_changes"] for r in sel),
            "replan_changes_from_scratch": sum(r["replan_changes_from_scratch"] for r in sel),
            "replan_kept_under_way": sum(r["replan_kept_under_way"] for r in sel),
            "replan_under_way": sum(r["replan_under_way"] for r in sel),
            "conflicts": sum(r["conflicts"] for r in sel),
        }
        summary[f"loss_{int(loss * 100)}"] = s
        print(
            f"  loss {loss:4.0%}: serviced {got}/{base} of the baseline = {ratio:.3f} (target >= {target:.2f}: "
            f"{'met' if s['met'] else 'NOT met'}); rounds {s['mean_rounds']:.0f}, messages {s['mean_messages']:.0f}, "
            f"plan {s['mean_plan_wall_time_s']:.2f} s; after losing 2 UAVs: {s['replan_serviced_after']} serviced, "
            f"{s['replan_changes']} assignments changed vs {s['replan_changes_from_scratch']} from scratch, "
            f"{s['replan_kept_under_way']}/{s['replan_under_way']} under way kept"
        )
    atomic_write_json(args.out, {"rows": rows, "summary": summary, "targets": {str(k): v for k, v in TARGETS.items()}})
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
