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
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from masc.core.io import atomic_write_json
from masc.tasking import mission as mission_mod
from masc.tasking.mission_instances import mission_instance, to_scenario

TARGETS = {0.0: 0.95, 0.3: 0.90}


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "tasking_mission.json")
    args = ap.parse_args()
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
