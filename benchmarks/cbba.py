"""CBBA benchmark: wall time, rounds, messages and score by size, and the ratio to the exact optimum.

Run from the repository root::

    PYTHONPATH=src python benchmarks/cbba.py            # full table, writes benchmarks/results/cbba.json
    PYTHONPATH=src python benchmarks/cbba.py --quick    # smaller sizes and fewer seeds

Families (``masc.tasking.instances``): ``mit`` is MainTestScript.m's generator in the seed's unit world,
``uav`` a 10 km box with fixed-wing and multirotor UAVs at tens of m/s and windows of minutes. Times are of
the vectorised engine in the default mode (best of 3 below 10 000 agent-task pairs); the rounds of the MIT
stop rule (no new bid for N rounds) are given beside. Targets (issue 3): 40x120 <= 0.25 s, 100x1000 <= 10 s,
mean ratio to the optimum >= 0.98 with the MIT scoring (2x6 and 3x7, MIT family). Ratios are also given for
the path-fuel score with bid warping (optimum under the same score).
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.io import atomic_write_json
from masc.tasking import CbbaOptions, MitScore, PathFuelScore, real_score, run_cbba
from masc.tasking.exact import optimum
from masc.tasking.instances import mit_like, uav_scale

SIZES = [(5, 10), (10, 30), (20, 60), (40, 120), (100, 500), (100, 1000)]
QUICK_SIZES = [(5, 10), (10, 30), (20, 60), (40, 120)]
FAMILIES = {"mit": mit_like, "uav": uav_scale}
TARGETS = {"40x120_s": 0.25, "100x1000_s": 10.0, "mean_ratio": 0.98}


def bench_size(family: str, n: int, m: int, seed: int = 0) -> dict[str, Any]:
    prob = FAMILIES[family](n, m, seed)
    score = MitScore()
    reps = 3 if n * m < 10_000 else 1
    best = float("inf")
    res = None
    for _ in range(reps):
        t0 = time.perf_counter()
        res = run_cbba(prob, score, options=CbbaOptions(mode="default"), engine="fast")
        best = min(best, time.perf_counter() - t0)
    assert res is not None
    t0 = time.perf_counter()
    mit = run_cbba(prob, score, options=CbbaOptions(mode="mit"), engine="fast")
    mit_time = time.perf_counter() - t0
    same = [p.path for p in mit.plans] == [p.path for p in res.plans]
    row: dict[str, Any] = {
        "family": family,
        "agents": n,
        "tasks": m,
        "wall_time_s": best,
        "rounds": res.rounds,
        "settle_round": res.settle_round,
        "messages": res.messages,
        "deliveries": res.deliveries,
        "total_score": res.total_score,
        "real_score": real_score(prob, score, res.paths, res.times)[0],
        "assigned_tasks": len(res.assignment()),
        "conflicts": res.conflicts(),
        "converged": res.converged,
        "mit_mode_rounds": mit.rounds,
        "mit_mode_wall_time_s": mit_time,
        "mit_mode_same_assignment": same,
    }
    if n * m <= 5000:
        t0 = time.perf_counter()
        nodes = run_cbba(prob, score, options=CbbaOptions(mode="default"), engine="nodes")
        row["nodes_wall_time_s"] = time.perf_counter() - t0
        row["nodes_identical"] = [p.path for p in nodes.plans] == [p.path for p in res.plans]
    return row


def bench_ratio(family: str, n: int, m: int, seeds: int, scoring: str = "mit") -> dict[str, Any]:
    """Mean / min CBBA score over the exact optimum; ``path_fuel`` runs CBBA with bid warping."""
    score = MitScore() if scoring == "mit" else PathFuelScore()
    ratios = []
    for seed in range(seeds):
        prob = FAMILIES[family](n, m, 1000 + seed)
        opt, _ = optimum(prob, score)
        res = run_cbba(prob, score, options=CbbaOptions(bid_warping=scoring != "mit"))
        ratios.append(res.total_score / opt if opt > 0 else 1.0)
    r = np.asarray(ratios)
    return {
        "family": family,
        "scoring": scoring,
        "agents": n,
        "tasks": m,
        "instances": seeds,
        "mean_ratio": float(r.mean()),
        "min_ratio": float(r.min()),
        "optimal_share": float((r >= 1 - 1e-9).mean()),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="sizes up to 40x120 and 20 seeds for the ratios")
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "cbba.json")
    args = ap.parse_args(argv)
    sizes = QUICK_SIZES if args.quick else SIZES
    seeds = 20 if args.quick else 100
    rows = [bench_size(f, n, m) for f in FAMILIES for n, m in sizes]
    ratios = [
        bench_ratio(f, n, m, seeds, sc) for sc in ("mit", "path_fuel") for f in FAMILIES for n, m in [(2, 6), (3, 7)]
    ]

    print(
        f"{'family':<6} {'N x M':>9} {'time s':>8} {'rounds':>6} {'settle':>6} {'msgs':>6} {'score':>10} "
        f"{'real':>10} {'tasks':>5} {'conv':>4} {'MIT rounds':>10} {'MIT s':>7} {'nodes s':>8}"
    )
    for r in rows:
        nodes = f"{r['nodes_wall_time_s']:8.3f}" if "nodes_wall_time_s" in r else f"{'-':>8}"
        print(
            f"{r['family']:<6} {r['agents']:>4}x{r['tasks']:<4} {r['wall_time_s']:8.3f} {r['rounds']:6d} "
            f"{r['settle_round']:6d} {r['messages']:6d} {r['total_score']:10.1f} {r['real_score']:10.1f} "
            f"{r['assigned_tasks']:5d} {'yes' if r['converged'] else 'NO':>4} {r['mit_mode_rounds']:10d} "
            f"{r['mit_mode_wall_time_s']:7.3f} {nodes}"
        )
    print()
    print(
        f"{'family':<6} {'scoring':<18} {'N x M':>6} {'instances':>9} {'mean ratio':>10} {'min ratio':>9} "
        f"{'optimal':>8}"
    )
    for r in ratios:
        label = "mit" if r["scoring"] == "mit" else "path_fuel+warping"
        print(
            f"{r['family']:<6} {label:<18} {r['agents']:>2}x{r['tasks']:<3} {r['instances']:9d} "
            f"{r['mean_ratio']:10.4f} {r['min_ratio']:9.4f} {r['optimal_share']:8.2%}"
        )

    def time_of(n: int, m: int) -> float | None:
        vals = [r["wall_time_s"] for r in rows if (r["agents"], r["tasks"]) == (n, m)]
        return max(vals) if vals else None

    mit_mean = float(np.mean([r["mean_ratio"] for r in ratios if r["family"] == "mit" and r["scoring"] == "mit"]))
    checks = {
        "40x120 <= 0.25 s": (time_of(40, 120), TARGETS["40x120_s"], "<="),
        "100x1000 <= 10 s": (time_of(100, 1000), TARGETS["100x1000_s"], "<="),
        "mean ratio (MIT scoring) >= 0.98": (mit_mean, TARGETS["mean_ratio"], ">="),
    }
    print()
    verdicts = {}
    for name, (val, target, op) in checks.items():
        ok = None if val is None else (val <= target if op == "<=" else val >= target)
        verdicts[name] = {"value": val, "target": target, "met": ok}
        shown = "not run" if val is None else f"{val:.4f}"
        print(f"target {name:<34} value {shown:>8}  {'MET' if ok else ('-' if ok is None else 'NOT MET')}")
    atomic_write_json(
        args.out,
        {
            "sizes": rows,
            "ratios": ratios,
            "targets": verdicts,
            "quick": args.quick,
            "machine": {"python": platform.python_version(), "numpy": np.__version__, "platform": platform.platform()},
        },
    )
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
