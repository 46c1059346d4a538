"""Benchmark of the distributed target search (issues 6 and 22).

The issue-22 figures (the default run): 2000 m x 2000 m, 5 static targets, launch from the south-west corner,
3 and 6 UAVs (``search.yaml``, ``search-6uav.yaml``), each seed flown twice on identical targets: by our
planner (``sweep``: the team plan, then the auction) and by the lawnmower baseline (``lawnmower``: one block
of adjacent lanes per UAV, boustrophedon, the same UAVs, camera, belief, Dubins turns, mop-up and safety
layer). Seeds 100-199 are for reporting only (the planner was developed on 0-99). Printed and written to
``benchmarks/results/search.json``: per seed the time to find all targets, the false declarations and the
smallest separation; per case median and worst; the ratio ours / lawnmower of the medians and the median of
the per-seed ratios. Targets: median <= 10.0 min (3 UAVs) and <= 5.6 min (6 UAVs), 0 false declarations,
ratio <= 0.95. Then the scale run: 100 UAVs over 10 km x 10 km (50 m cells, 25 targets) for ``--scale-s``
simulated seconds; its real-time factor is simulated time over the process CPU time (one core), >= 10x.

The issue-6 cases (L-shape, no-fly zones and buildings, moving targets, range 500 m, the full-map broadcast,
the seed's reference methods) run with ``--cases`` on the development seeds 0-19.

    PYTHONPATH=src python benchmarks/search.py [--seed0 100] [--seeds 100] [--workers 2] [--deadline-s S]
    PYTHONPATH=src python benchmarks/search.py --cases lshape_3uav nofly_buildings_3uav --seed0 0 --seeds 20

Runs that do not finish before ``--deadline-s`` are left out; the output says how many seeds each case holds.
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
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

ISSUE22 = ["square_3uav", "lawnmower_3uav", "square_6uav", "lawnmower_6uav"]
PAIRS = {"square_3uav": "lawnmower_3uav", "square_6uav": "lawnmower_6uav"}
TARGET_MEDIAN_MIN = {"square_3uav": 10.0, "square_6uav": 5.6}
SCALE_SIDE_M = 10_000.0

CASES: dict[str, dict[str, Any]] = {
    "square_3uav": {},
    "lawnmower_3uav": {"planning": {"planner": "lawnmower"}},
    "square_6uav": {"uavs": {"count": 6}},
    "lawnmower_6uav": {"uavs": {"count": 6}, "planning": {"planner": "lawnmower"}},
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
KEYS = (
    "t_all_found_s",
    "found",
    "targets",
    "false_declarations",
    "bytes_per_uav_per_s",
    "min_separation_m",
    "separation_violations",
    "limit_violations",
    "speedup_vs_real_time",
    "wall_time_s",
    "t_sim_s",
    "nofly_time_s",
)


def _one(args: tuple[str, int]) -> dict[str, Any]:
    name, seed = args
    sc = SearchScenario.model_validate({"kind": "search", "seed": seed, **CASES[name]})
    cpu0 = time.process_time()
    m = simulate(sc).metrics
    return {"case": name, "seed": seed, **{k: m.get(k) for k in KEYS}, "cpu_s": time.process_time() - cpu0}


def scale_scenario(n: int, duration_s: float, seed: int) -> SearchScenario:
    """100 UAVs over 10 km x 10 km: two rows of 50, 100 m apart, south of the region, heading north."""
    starts = [(100.0 + 200.0 * (i % 50), -350.0 - 150.0 * (i // 50)) for i in range(n)]
    side = SCALE_SIDE_M
    return SearchScenario.model_validate(
        {
            "kind": "search",
            "seed": seed,
            "region": {"outer": [(0, 0), (side, 0), (side, side), (0, side)], "cell_m": 50.0},
            "targets": {"count": 25},
            "uavs": {"count": n, "starts": starts},
            "duration_s": duration_s,
        }
    )


def _scale(args: tuple[int, float, int]) -> dict[str, Any]:
    n, duration_s, seed = args
    sc = scale_scenario(n, duration_s, seed)
    cpu0 = time.process_time()
    m = simulate(sc).metrics
    cpu = time.process_time() - cpu0
    return {
        "uavs": n,
        "region_m": [SCALE_SIDE_M, SCALE_SIDE_M],
        "cell_m": 50.0,
        "seed": seed,
        "t_sim_s": m["t_sim_s"],
        "cpu_s": cpu,
        "real_time_factor_cpu": m["t_sim_s"] / cpu if cpu > 0 else None,
        "found": m["found"],
        "targets": m["targets"],
        "false_declarations": m["false_declarations"],
        "min_separation_m": m["min_separation_m"],
        "separation_violations": m["separation_violations"],
    }


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    t = np.array([r["t_all_found_s"] if r["t_all_found_s"] is not None else np.inf for r in rows], dtype=float)
    done = np.isfinite(t)
    med = float(np.median(t))
    p90 = float(np.percentile(t, 90)) if done.mean() >= 0.9 else float("inf")
    worst = float(t.max())
    seps = [r["min_separation_m"] for r in rows if r["min_separation_m"] is not None]
    return {
        "runs": len(rows),
        "seeds": sorted(r["seed"] for r in rows),
        "all_found_runs": int(done.sum()),
        "t_all_found_median_min": med / 60 if np.isfinite(med) else None,
        "t_all_found_p90_min": p90 / 60 if np.isfinite(p90) else None,
        "t_all_found_worst_min": worst / 60 if np.isfinite(worst) else None,
        "found_fraction": float(sum(r["found"] for r in rows) / max(1, sum(r["targets"] for r in rows))),
        "false_declarations_total": int(sum(r["false_declarations"] for r in rows)),
        "bytes_per_uav_per_s_median": float(np.median([r["bytes_per_uav_per_s"] for r in rows])),
        "min_separation_m": float(min(seps)) if seps else None,
        "separation_violations_total": int(sum(r["separation_violations"] or 0 for r in rows)),
        "limit_violations_total": int(sum(r["limit_violations"] for r in rows)),
        "nofly_time_s_total": float(sum(r["nofly_time_s"] or 0.0 for r in rows)),
        "speedup_median": float(np.median([r["speedup_vs_real_time"] for r in rows])),
        "speedup_min": float(min(r["speedup_vs_real_time"] for r in rows)),
    }


def _pair(rows: list[dict[str, Any]], ours: str, base: str) -> dict[str, Any] | None:
    """Ours against the lawnmower on the seeds both finished: ratio of medians, median of per-seed ratios."""
    a = {r["seed"]: r["t_all_found_s"] for r in rows if r["case"] == ours}
    b = {r["seed"]: r["t_all_found_s"] for r in rows if r["case"] == base}
    seeds = sorted(set(a) & set(b))
    if not seeds:
        return None
    ta = np.array([a[s] if a[s] is not None else np.inf for s in seeds])
    tb = np.array([b[s] if b[s] is not None else np.inf for s in seeds])
    per = ta / tb
    per = per[np.isfinite(per)]
    return {
        "seeds": len(seeds),
        "ours_median_min": float(np.median(ta)) / 60,
        "lawnmower_median_min": float(np.median(tb)) / 60,
        "ratio_of_medians": float(np.median(ta) / np.median(tb)),
        "median_per_seed_ratio": float(np.median(per)) if per.size else None,
        "seeds_ours_faster": int((ta < tb).sum()),
    }


def _report(rows: list[dict[str, Any]], cases: list[str], scale: dict[str, Any] | None, args: Any) -> dict[str, Any]:
    summary = {c: _summary([r for r in rows if r["case"] == c]) for c in cases if any(r["case"] == c for r in rows)}
    pairs = {o: p for o, b in PAIRS.items() if (p := _pair(rows, o, b)) is not None}
    checks: dict[str, Any] = {}
    for c, limit in TARGET_MEDIAN_MIN.items():
        if c in summary:
            med = summary[c]["t_all_found_median_min"]
            checks[f"{c}_median_le_{limit}min"] = med is not None and med <= limit
    for o, p in pairs.items():
        checks[f"{o}_ratio_vs_lawnmower_le_0.95"] = p["ratio_of_medians"] <= 0.95
    mine = [c for c in summary if not c.startswith(("seed_", "maxunc_"))]
    checks["zero_false_declarations"] = all(summary[c]["false_declarations_total"] == 0 for c in mine)
    if scale is not None:
        checks["scale_100uav_ge_10x_real_time"] = (scale["real_time_factor_cpu"] or 0.0) >= 10.0
    return {
        "seed0": args.seed0,
        "seeds_asked": args.seeds,
        "workers": args.workers,
        "summary": summary,
        "ours_vs_lawnmower": pairs,
        "scale": scale,
        "checks": checks,
        "runs": sorted(rows, key=lambda r: (r["case"], r["seed"])),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed0", type=int, default=100, help="first seed (100-199: reporting; 0-99: development)")
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--cases", nargs="*", default=ISSUE22)
    ap.add_argument("--scale-uavs", type=int, default=100)
    ap.add_argument("--scale-s", type=float, default=300.0, help="simulated seconds of the scale run (0: skip)")
    ap.add_argument("--deadline-s", type=float, default=None, help="stop waiting for runs after this wall time")
    ap.add_argument("--out", type=Path, default=Path(__file__).with_name("results") / "search.json")
    args = ap.parse_args()
    unknown = [c for c in args.cases if c not in CASES]
    if unknown:
        ap.error(f"--cases: unknown case {unknown[0]!r} (known: {', '.join(CASES)})")

    started = time.perf_counter()
    # seed-major order, so that a deadline leaves whole seeds of every case (ours and the lawnmower alike)
    jobs = [(c, s) for s in range(args.seed0, args.seed0 + args.seeds) for c in args.cases]
    rows: list[dict[str, Any]] = []
    scale: dict[str, Any] | None = None
    ex = ProcessPoolExecutor(max_workers=args.workers)
    scale_future = ex.submit(_scale, (args.scale_uavs, args.scale_s, args.seed0)) if args.scale_s > 0 else None
    futures = [ex.submit(_one, j) for j in jobs]
    pending = set(futures) | ({scale_future} if scale_future is not None else set())
    last_write = time.perf_counter()
    try:
        while pending:
            left = None if args.deadline_s is None else args.deadline_s - (time.perf_counter() - started)
            if left is not None and left <= 0:
                break
            done, pending = wait(
                pending, timeout=min(60.0, left) if left is not None else 60.0, return_when=FIRST_COMPLETED
            )
            for f in done:
                if f is scale_future:
                    scale = f.result()
                else:
                    rows.append(f.result())
            if time.perf_counter() - last_write > 60.0:  # partial results survive an interrupted run
                atomic_write_json(args.out, _report(rows, list(args.cases), scale, args))
                last_write = time.perf_counter()
    finally:
        for f in pending:
            f.cancel()
        ex.shutdown(wait=False, cancel_futures=True)
    out = _report(rows, list(args.cases), scale, args)
    out["wall_time_s"] = time.perf_counter() - started
    out["complete"] = not pending
    atomic_write_json(args.out, out)
    _print(out)
    print(f"wrote {args.out}")


def _print(out: dict[str, Any]) -> None:
    def f(v: float | None) -> str:
        return f"{v:8.2f}" if v is not None else "     n/a"

    print(
        f"{'case':28s} {'seeds':>5s} {'med min':>8s} {'worst':>8s} {'found':>6s} {'false':>6s} {'minsep m':>9s} "
        f"{'sep<Ra':>6s} {'B/UAV/s':>8s}"
    )
    for c, s in out["summary"].items():
        sep = s["min_separation_m"] if s["min_separation_m"] is not None else float("nan")
        print(
            f"{c:28s} {s['runs']:5d} {f(s['t_all_found_median_min'])} {f(s['t_all_found_worst_min'])} "
            f"{s['found_fraction']:6.2f} {s['false_declarations_total']:6d} {sep:9.1f} "
            f"{s['separation_violations_total']:6d} {s['bytes_per_uav_per_s_median']:8.0f}"
        )
    for c in out["summary"]:
        per = [r for r in out["runs"] if r["case"] == c]
        mins = " ".join(
            f"{r['seed']}:{r['t_all_found_s'] / 60:.2f}" if r["t_all_found_s"] else f"{r['seed']}:-" for r in per
        )
        print(f"  {c} per seed (min): {mins}")
    for o, p in out["ours_vs_lawnmower"].items():
        print(
            f"{o} vs lawnmower on {p['seeds']} identical seeds: {p['ours_median_min']:.2f} / "
            f"{p['lawnmower_median_min']:.2f} min = {p['ratio_of_medians']:.3f} (median per-seed ratio "
            f"{p['median_per_seed_ratio']:.3f}; ours faster on {p['seeds_ours_faster']})"
        )
    sc = out["scale"]
    if sc is not None:
        print(
            f"scale: {sc['uavs']} UAVs over 10 km x 10 km, {sc['t_sim_s']:.0f} s simulated in {sc['cpu_s']:.1f} s CPU: "
            f"{sc['real_time_factor_cpu']:.1f}x real time; min separation {sc['min_separation_m']:.1f} m, "
            f"{sc['found']}/{sc['targets']} targets found, {sc['false_declarations']} false"
        )
    for k, v in out["checks"].items():
        print(f"  {k}: {v}")
    if not out.get("complete", True):
        print("  (deadline reached: only the seeds listed above finished)")


if __name__ == "__main__":
    main()
