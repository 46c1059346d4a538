"""CBBA benchmark: speed against an independent implementation on identical instances, large instances,
wall time, rounds, messages and score by size, and the ratio to the exact optimum.

Run from the repository root::

    PYTHONPATH=src python benchmarks/cbba.py            # full table, writes benchmarks/results/cbba.json
    PYTHONPATH=src python benchmarks/cbba.py --quick    # smaller sizes and fewer seeds

Side by side (issue 22; :mod:`cbba_anchor`): a pure-Python port of MIT's CBBA runs the same instances at
bundle depth M (the number of tasks) and must give exactly our paths, start times, path scores and
winners; the ratio is its CPU time over ours, one instance after the other in this process, on seeds
100 and up (the engine was tuned on seeds 0-99). numba's import and kernel load are paid once before
these timings (as in any process that runs CBBA more than once); the fresh-process table gives the
40 x 120 runs with them counted. Families: ``mit`` (MainTestScript.m with its fuel
penalty 1 /m), ``uav`` without fuel (the reference's own scoring) and ``uav+fuel``. Targets: 40 x 120 at
least 30x in the MIT stop rule and 50x in the default one; 100 x 1000 uav + fuel at depth M <= 3 s and
200 x 2000 at depth 3 <= 5 s (CPU, each in a fresh process, numba's import and cached kernel counted;
the first-ever compile is timed separately); 1,000 agents converge.

Families (``masc.tasking.instances``): ``mit`` is MainTestScript.m's generator in the seed's unit world,
``uav`` a 10 km box with fixed-wing and multirotor UAVs at tens of m/s and windows of minutes. Times are of
the vectorised engine in the default mode (best of 3 below 10 000 agent-task pairs); the rounds of the MIT
stop rule (no new bid for N rounds) are given beside. Times are CPU times (``time.process_time``; the machine
is shared, and its load inflates wall times several-fold); the ``wall_time_s`` keys keep their old names.
Targets (issue 3): 40x120 <= 0.25 s, 100x1000 <= 10 s, mean ratio to the optimum >= 0.98 with the MIT
scoring (2x6 and 3x7, MIT family). Ratios are also given for
the path-fuel score with bid warping (optimum under the same score).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.io import atomic_write_json
from masc.tasking import CbbaOptions, MitScore, PathFuelScore, real_score, run_cbba
from masc.tasking.exact import optimum
from masc.tasking.instances import mit_like, uav_scale

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cbba_anchor import agreement, load_anchor, run_anchor, run_ours  # noqa: E402

SIZES = [(5, 10), (10, 30), (20, 60), (40, 120), (100, 500), (100, 1000)]
ANCHOR_SIZES = [(10, 30), (20, 60), (40, 120)]
ANCHOR_FAMILIES = ("mit", "uav", "uav+fuel")
REPORT_SEED0 = 100
LARGE = [
    ("mit", 40, 120, "depth M"),
    ("uav", 40, 120, "depth M"),
    ("uav+fuel", 100, 1000, "depth M"),
    ("uav+fuel", 200, 2000, 3),
    ("uav+fuel", 1000, 1000, 3),
]
RATIO_TARGETS = {"mit": 30.0, "default": 50.0}
LARGE_TARGETS = {(100, 1000): 3.0, (200, 2000): 5.0}
QUICK_SIZES = [(5, 10), (10, 30), (20, 60), (40, 120)]
FAMILIES = {"mit": mit_like, "uav": uav_scale}
TARGETS = {"40x120_s": 0.25, "100x1000_s": 10.0, "mean_ratio": 0.98}


def anchor_instance(family: str, n: int, m: int, seed: int, depth: int | None = None) -> Any:
    """An instance of a side-by-side family at bundle depth ``depth`` (default M)."""
    d = m if depth is None else depth
    if family == "mit":
        return mit_like(n, m, seed, depth=d)
    return uav_scale(n, m, seed, depth=d, fuel=family == "uav+fuel")


def bench_anchor(anchor: dict[str, Any], family: str, n: int, m: int, seeds: range) -> dict[str, Any]:
    """Reference and ours (both stop rules) on the same instances: CPU times and exact agreement."""
    rows = []
    for seed in seeds:
        prob = anchor_instance(family, n, m, seed)
        ref = run_anchor(prob, anchor)
        row: dict[str, Any] = {"seed": seed, "anchor_cpu_s": ref["cpu_s"]}
        for mode in ("mit", "default"):
            ours = run_ours(prob, mode)
            agree = agreement(ours, ref)
            row[f"{mode}_cpu_s"] = ours["cpu_s"]
            row[f"{mode}_agree"] = all(agree.values())
            row[f"{mode}_agree_fields"] = agree
            row[f"{mode}_converged"] = ours["converged"]
        row["tasks_assigned"] = sum(len(p) for p in ref["paths"])
        rows.append(row)
    anchor_total = sum(r["anchor_cpu_s"] for r in rows)
    out: dict[str, Any] = {"family": family, "agents": n, "tasks": m, "depth": m, "instances": rows}
    for mode in ("mit", "default"):
        ours_total = sum(r[f"{mode}_cpu_s"] for r in rows)
        out[f"{mode}_ratio"] = anchor_total / ours_total
        out[f"{mode}_min_ratio"] = min(r["anchor_cpu_s"] / r[f"{mode}_cpu_s"] for r in rows)
        out[f"{mode}_all_agree"] = all(r[f"{mode}_agree"] for r in rows)
    out["anchor_cpu_s"] = anchor_total / len(rows)
    out["mit_cpu_s"] = sum(r["mit_cpu_s"] for r in rows) / len(rows)
    out["default_cpu_s"] = sum(r["default_cpu_s"] for r in rows) / len(rows)
    return out


_ONE_RUN = """
import json, sys, time
t0 = time.process_time()
sys.path.append({bench!r})
from cbba import anchor_instance
from masc.tasking import CbbaOptions, MitScore, run_cbba
from masc.tasking import bundle_kernel, consensus_kernel
prob = anchor_instance({family!r}, {n}, {m}, {seed}, {depth})
t1 = time.process_time()
res = run_cbba(prob, MitScore(), options=CbbaOptions(mode={mode!r}))
t2 = time.process_time()
print(json.dumps({{"cpu_s": t2 - t1, "import_and_instance_cpu_s": t1 - t0, "rounds": res.rounds,
    "converged": res.converged, "total_score": res.total_score, "assigned": len(res.assignment()),
    "compiled": consensus_kernel.warm() or bundle_kernel.warm()}}))
"""


def bench_large(family: str, n: int, m: int, depth: Any, mode: str, seed: int, env: dict[str, str]) -> dict[str, Any]:
    """One large instance in a fresh process: CPU time of ``run_cbba`` (numba's import and cache load counted)."""
    d = m if depth == "depth M" else int(depth)
    code = _ONE_RUN.format(
        bench=str(Path(__file__).resolve().parent), family=family, n=n, m=m, seed=seed, depth=d, mode=mode
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    out: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    return {"family": family, "agents": n, "tasks": m, "depth": d, "mode": mode, "seed": seed, **out}


def bench_size(family: str, n: int, m: int, seed: int = 0) -> dict[str, Any]:
    prob = FAMILIES[family](n, m, seed)
    score = MitScore()
    reps = 3 if n * m < 10_000 else 1
    best = float("inf")
    res = None
    for _ in range(reps):
        t0 = time.process_time()
        res = run_cbba(prob, score, options=CbbaOptions(mode="default"), engine="fast")
        best = min(best, time.process_time() - t0)
    assert res is not None
    t0 = time.process_time()
    mit = run_cbba(prob, score, options=CbbaOptions(mode="mit"), engine="fast")
    mit_time = time.process_time() - t0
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
        t0 = time.process_time()
        nodes = run_cbba(prob, score, options=CbbaOptions(mode="default"), engine="nodes")
        row["nodes_wall_time_s"] = time.process_time() - t0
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
    ap.add_argument("--anchor-seeds", type=int, default=None, help="instances per family and size (default 5)")
    ap.add_argument("--only-anchor", action="store_true", help="only the side-by-side and large-instance parts")
    args = ap.parse_args(argv)
    sizes = QUICK_SIZES if args.quick else SIZES
    seeds = 20 if args.quick else 100
    n_anchor = args.anchor_seeds if args.anchor_seeds is not None else (2 if args.quick else 5)
    anchor_seeds = range(REPORT_SEED0, REPORT_SEED0 + n_anchor)

    # numba's import and the loading of its cached kernels are a one-off cost of a process (0.5-1 s): paid
    # here, before any timing; the large-instance rows below run each in a fresh process and count it
    run_cbba(anchor_instance("uav", 4, 8, 0), MitScore(), options=CbbaOptions(compiled=True))
    anchor = load_anchor()
    side: list[dict[str, Any]] = []
    if anchor is None:
        print("reference CBBA (../shared/anchors/CBBA-Python or MASC_CBBA_ANCHOR) not found: no side-by-side ratios")
    else:
        print(
            "side by side with the reference port of MIT CBBA, depth M, "
            f"seeds {anchor_seeds.start}-{anchor_seeds.stop - 1}"
        )
        print(
            f"{'family':<9} {'N x M':>8} {'ref s':>7} {'mit s':>7} {'ratio':>7} {'min':>6} {'default s':>9} "
            f"{'ratio':>7} {'min':>6} {'exact':>6}"
        )
        for n, m in ANCHOR_SIZES:
            for fam in ANCHOR_FAMILIES:
                r = bench_anchor(anchor, fam, n, m, anchor_seeds)
                side.append(r)
                exact = f"{sum(x['mit_agree'] and x['default_agree'] for x in r['instances'])}/{len(r['instances'])}"
                print(
                    f"{fam:<9} {n:>3}x{m:<4} {r['anchor_cpu_s']:7.3f} {r['mit_cpu_s']:7.3f} {r['mit_ratio']:6.1f}x "
                    f"{r['mit_min_ratio']:5.1f}x {r['default_cpu_s']:9.3f} {r['default_ratio']:6.1f}x "
                    f"{r['default_min_ratio']:5.1f}x {exact:>6}"
                )

    # large instances, each in a fresh process (numba import + cached kernel counted); one first-ever compile
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(__file__).resolve().parents[1] / "src")])}
    large: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as cache:
        cold = bench_large("uav+fuel", 100, 1000, "depth M", "default", REPORT_SEED0, {**env, "NUMBA_CACHE_DIR": cache})
    cold["note"] = "first run with an empty numba cache (compile counted)"
    print()
    print("each in a fresh process (numba's import and cache load counted when the engine chooses the kernels)")
    print(
        f"{'family':<9} {'N x M':>10} {'depth':>5} {'mode':>8} {'cpu s':>7} {'rounds':>6} {'conv':>4} {'compiled':>8}"
    )
    large_list = [x for x in LARGE if not (args.quick and x[1] >= 1000)]
    for fam, n, m, depth in large_list:
        for mode in ("default", "mit") if n < 1000 else ("default",):
            large.append(bench_large(fam, n, m, depth, mode, REPORT_SEED0, env))
    for r in [*large, cold]:
        print(
            f"{r['family']:<9} {r['agents']:>4}x{r['tasks']:<5} {r['depth']:>5} {r['mode']:>8} {r['cpu_s']:7.2f} "
            f"{r['rounds']:6d} {'yes' if r['converged'] else 'NO':>4} {'yes' if r['compiled'] else 'no':>8}"
            + ("  (empty numba cache: compile counted)" if r is cold else "")
        )

    if args.only_anchor:
        rows: list[dict[str, Any]] = []
        ratios: list[dict[str, Any]] = []
    else:
        rows = [bench_size(f, n, m) for f in FAMILIES for n, m in sizes]
        ratios = [
            bench_ratio(f, n, m, seeds, sc)
            for sc in ("mit", "path_fuel")
            for f in FAMILIES
            for n, m in [(2, 6), (3, 7)]
        ]

    if rows:
        print()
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

    mit_ratios = [r["mean_ratio"] for r in ratios if r["family"] == "mit" and r["scoring"] == "mit"]
    mit_mean = float(np.mean(mit_ratios)) if mit_ratios else None
    checks: dict[str, tuple[Any, float, str]] = {
        "40x120 <= 0.25 s": (time_of(40, 120), TARGETS["40x120_s"], "<="),
        "100x1000 <= 10 s": (time_of(100, 1000), TARGETS["100x1000_s"], "<="),
        "mean ratio (MIT scoring) >= 0.98": (mit_mean, TARGETS["mean_ratio"], ">="),
    }
    at40 = [r for r in side if (r["agents"], r["tasks"]) == (40, 120)]
    for mode, target in RATIO_TARGETS.items():
        worst = min((r[f"{mode}_ratio"] for r in at40), default=None)
        checks[f"40x120 {mode} rule vs reference >= {target:.0f}x"] = (worst, target, ">=")
    checks["exact agreement, every instance"] = (
        float(all(r["mit_all_agree"] and r["default_all_agree"] for r in side)) if side else None,
        1.0,
        ">=",
    )
    for (n, m), target in LARGE_TARGETS.items():
        vals = [r["cpu_s"] for r in large if (r["agents"], r["tasks"]) == (n, m)]
        checks[f"{n}x{m} (all modes) <= {target:.0f} s"] = (max(vals) if vals else None, target, "<=")
    big = [r for r in large if r["agents"] >= 1000]
    checks["1000 agents converge"] = (float(all(r["converged"] for r in big)) if big else None, 1.0, ">=")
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
            "side_by_side": side,
            "large": large,
            "first_compile": cold,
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
