"""Benchmark of the distributed target search (issue 6).

2000 m x 2000 m, 5 static targets, launch from the south-west corner, seeds 0-19 (median and 90th percentile):
3 and 6 UAVs in the square; an L-shaped region; two no-fly polygons with buildings; moving targets at 2 m/s;
comm range 3000 m and 500 m; the full-map broadcast baseline; the seed's reference method (Voronoi centroid
planner with Metropolis consensus) for comparison.

Targets: median t_all_found_s <= 11 min (3 UAVs) and <= 7 min (6 UAVs); zero false declarations; bytes per UAV
per second at least 10x below the full-map broadcast with t_all_found_s within 5 % of it; simulation faster than
20x real time for 6 UAVs. The reference cases (the seed's planners) run on the first ``--ref-seeds`` seeds.

    PYTHONPATH=src python benchmarks/search.py [--seeds 20] [--workers 2] [--quick]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.io import atomic_write_json
from masc.scenario.search import SearchScenario
from masc.search.runner import simulate

L_SHAPE = [(0, 0), (2000, 0), (2000, 1000), (1000, 1000), (1000, 2000), (0, 2000)]
NO_FLY = {
    "no_fly": [
        [(500, 600), (800, 600), (800, 900), (500, 900)],
        [(1300, 1200), (1600, 1250), (1550, 1600), (1250, 1500)],
    ],
    "buildings": [
        {"polygon": [(1000, 300), (1075, 300), (1075, 375), (1000, 375)], "height_m": 40},
        {"polygon": [(1200, 400), (1250, 400), (1250, 500), (1200, 500)], "height_m": 60},
        {"polygon": [(300, 1400), (400, 1400), (400, 1450), (300, 1450)], "height_m": 30},
        {"polygon": [(1700, 700), (1750, 700), (1750, 800), (1700, 800)], "height_m": 50},
    ],
}

CASES: dict[str, dict[str, Any]] = {
    "square_3uav": {},
    "square_6uav": {"uavs": {"count": 6}},
    "lshape_3uav": {"region": {"outer": L_SHAPE}},
    "nofly_buildings_3uav": {"region": NO_FLY},
    "moving_2ms_3uav": {"targets": {"motion": "moving", "speed_m_s": 2.0}},
    "range500_3uav": {"comms": {"range_m": 500.0}},
    "range500_6uav": {"uavs": {"count": 6}, "comms": {"range_m": 500.0}},
    "fullmap_3uav": {"planning": {"fusion": "full_map"}},
    "fullmap_6uav": {"uavs": {"count": 6}, "planning": {"fusion": "full_map"}},
    "seed_centroid_consensus_3uav": {"planning": {"planner": "centroid", "fusion": "consensus"}},
    "seed_maxunc_consensus_3uav": {"planning": {"planner": "max_uncertainty", "fusion": "consensus"}},
    "seed_maxunc_consensus_6uav": {
        "uavs": {"count": 6},
        "planning": {"planner": "max_uncertainty", "fusion": "consensus"},
    },
    "maxunc_increments_3uav": {"planning": {"planner": "max_uncertainty"}},
}


def _one(args: tuple[str, int]) -> dict[str, Any]:
    name, seed = args
    sc = SearchScenario.model_validate({"kind": "search", "seed": seed, **CASES[name]})
    m = simulate(sc).metrics
    keys = (
        "t_all_found_s",
        "found",
        "targets",
        "false_declarations",
        "bytes_per_uav_per_s",
        "min_separation_m",
        "limit_violations",
        "speedup_vs_real_time",
        "wall_time_s",
        "t_sim_s",
        "nofly_time_s",
    )
    return {"case": name, "seed": seed, **{k: m[k] for k in keys}}


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    t = np.array([r["t_all_found_s"] if r["t_all_found_s"] is not None else np.inf for r in rows], dtype=float)
    done = np.isfinite(t)
    med = float(np.median(t))
    p90 = float(np.percentile(t, 90)) if done.mean() >= 0.9 else float("inf")
    return {
        "runs": len(rows),
        "all_found_runs": int(done.sum()),
        "t_all_found_median_min": med / 60 if np.isfinite(med) else None,
        "t_all_found_p90_min": p90 / 60 if np.isfinite(p90) else None,
        "found_fraction": float(sum(r["found"] for r in rows) / max(1, sum(r["targets"] for r in rows))),
        "false_declarations_total": int(sum(r["false_declarations"] for r in rows)),
        "false_declarations_median": float(np.median([r["false_declarations"] for r in rows])),
        "bytes_per_uav_per_s_median": float(np.median([r["bytes_per_uav_per_s"] for r in rows])),
        "min_separation_m": float(min(r["min_separation_m"] for r in rows)),
        "limit_violations_total": int(sum(r["limit_violations"] for r in rows)),
        "nofly_time_s_total": float(sum(r["nofly_time_s"] for r in rows)),
        "speedup_median": float(np.median([r["speedup_vs_real_time"] for r in rows])),
        "speedup_min": float(min(r["speedup_vs_real_time"] for r in rows)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--ref-seeds", type=int, default=10, help="seeds of the reference (seed-method) cases")
    ap.add_argument("--cases", nargs="*", default=list(CASES))
    ap.add_argument("--out", type=Path, default=Path(__file__).with_name("results") / "search.json")
    ap.add_argument("--merge", action="store_true", help="keep the other cases' runs already in --out")
    args = ap.parse_args()

    def n_seeds(case: str) -> int:
        return min(args.seeds, args.ref_seeds) if case.startswith(("seed_", "maxunc_")) else args.seeds

    jobs = [(c, s) for c in args.cases for s in range(n_seeds(c))]
    started = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.workers) as ex:
        rows = list(ex.map(_one, jobs))
    cases = list(args.cases)
    if args.merge and args.out.exists():
        import json

        old = json.loads(args.out.read_text())
        kept = [r for r in old["runs"] if r["case"] not in cases]
        rows = kept + rows
        cases = [c for c in CASES if any(r["case"] == c for r in rows)]
    summary = {c: _summary([r for r in rows if r["case"] == c]) for c in cases}
    sq3, sq6 = summary.get("square_3uav"), summary.get("square_6uav")
    checks: dict[str, Any] = {}

    def ratio(a: str, b: str) -> tuple[float | None, float | None]:
        if a not in summary or b not in summary:
            return None, None
        sa, sb = summary[a], summary[b]
        bytes_ratio = sb["bytes_per_uav_per_s_median"] / max(sa["bytes_per_uav_per_s_median"], 1e-9)
        ta, tb = sa["t_all_found_median_min"], sb["t_all_found_median_min"]
        rel = (ta - tb) / tb if ta is not None and tb else None
        return bytes_ratio, rel

    if sq3:
        checks["median_3uav_le_11min"] = (
            sq3["t_all_found_median_min"] is not None and sq3["t_all_found_median_min"] <= 11.0
        )
    if sq6:
        checks["median_6uav_le_7min"] = (
            sq6["t_all_found_median_min"] is not None and sq6["t_all_found_median_min"] <= 7.0
        )
        checks["speedup_6uav_gt_20x"] = sq6["speedup_min"] > 20.0
    default_cases = [c for c in summary if not c.startswith(("seed_", "maxunc_"))]
    checks["zero_false_declarations"] = all(summary[c]["false_declarations_total"] == 0 for c in default_cases)
    for n in (3, 6):
        br, rel = ratio(f"square_{n}uav", f"fullmap_{n}uav")
        if br is not None:
            checks[f"bytes_ratio_vs_full_map_{n}uav"] = br
            checks[f"t_all_found_rel_diff_vs_full_map_{n}uav"] = rel
            checks[f"bytes_10x_and_time_within_5pct_{n}uav"] = br >= 10 and rel is not None and abs(rel) <= 0.05
    out = {
        "seeds": args.seeds,
        "workers": args.workers,
        "wall_time_s": time.perf_counter() - started,
        "summary": summary,
        "checks": checks,
        "runs": rows,
    }
    atomic_write_json(args.out, out)

    print(
        f"{'case':32s} {'med min':>8s} {'p90 min':>8s} {'found':>6s} {'false':>6s} {'B/UAV/s':>9s} "
        f"{'minsep m':>9s} {'viol':>5s} {'speed x':>8s}"
    )
    for c, s in summary.items():

        def f(v: float | None) -> str:
            return f"{v:8.2f}" if v is not None else "     n/a"

        print(
            f"{c:32s} {f(s['t_all_found_median_min'])} {f(s['t_all_found_p90_min'])} {s['found_fraction']:6.2f} "
            f"{s['false_declarations_total']:6d} {s['bytes_per_uav_per_s_median']:9.0f} {s['min_separation_m']:9.1f} "
            f"{s['limit_violations_total']:5d} {s['speedup_min']:8.0f}"
        )
    print(
        "targets: median 3 UAVs <= 11 min, 6 UAVs <= 7 min; zero false; bytes >= 10x below full map with time "
        "within 5 %; > 20x real time (6 UAVs)"
    )
    for k, v in checks.items():
        print(f"  {k}: {v}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
