"""Benchmark of the distributed air-net coverage (issue 7).

1000 m x 1000 m, 6 fixed-wing UAVs at 10 m/s and 6 deg/s, disks and links of 380 m, 600 s; starts near the
centre and near a corner, seeds 0-19; failure runs (centre start) with UAV 0 failing at 200 s and UAV 1 at
300 s; the Matlab mode over seeds 0-19. Two worker processes. Prints a table against the targets and writes
benchmarks/results/coverage.json. A recovery is a settling time: from the failure until coverage is back at
95 % and held until the next failure (``masc.coverage.metrics.recovery_time``).

    PYTHONPATH=src python benchmarks/coverage.py [--seeds 20] [--first-seed 100] [--deployment planned|direct]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.io import atomic_write_json
from masc.coverage.runner import simulate
from masc.scenario.coverage import CoverageScenario, Failure
from masc.sim.registry import load_packaged_scenario

OUT = Path(__file__).resolve().parent / "results" / "coverage.json"


def scenario(case: str, seed: int, deployment: str = "planned") -> CoverageScenario:
    file = {
        "centre": "coverage.yaml",
        "corner": "coverage-corner.yaml",
        "failures": "coverage.yaml",
        "matlab": "coverage-matlab.yaml",
    }[case]
    sc = load_packaged_scenario(file, CoverageScenario)
    assert isinstance(sc, CoverageScenario)
    upd: dict[str, Any] = {"seed": seed, "deployment": deployment}
    if case == "failures":
        upd["failures"] = [Failure(uav=0, t_s=200.0), Failure(uav=1, t_s=300.0)]
    return sc.model_copy(update=upd)


def one(args: tuple[str, int, str]) -> dict[str, Any]:
    case, seed, deployment = args
    m = simulate(scenario(case, seed, deployment)).metrics
    m.pop("coverage_vs_time")
    return {"case": case, "seed": seed, **m}


def _stats(xs: list[float | None]) -> dict[str, Any]:
    vals = [x for x in xs if x is not None]
    if not vals:
        return {"n": 0, "missing": len(xs)}
    a = np.asarray(vals, float)
    return {
        "mean": float(a.mean()),
        "min": float(a.min()),
        "max": float(a.max()),
        "n": len(vals),
        "missing": len(xs) - len(vals),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=100, help="seeds first .. first + seeds - 1")
    ap.add_argument("--deployment", choices=("planned", "direct"), default="planned", help="how the cluster flies out")
    args = ap.parse_args()
    out = OUT if args.deployment == "planned" else OUT.with_name("coverage-direct.json")
    jobs = [
        (c, s, args.deployment)
        for c in ("centre", "corner", "failures", "matlab")
        for s in range(args.first_seed, args.first_seed + args.seeds)
    ]
    started = time.perf_counter()
    with ProcessPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(one, jobs))
    wall = time.perf_counter() - started
    by = {c: [r for r in rows if r["case"] == c] for c in ("centre", "corner", "failures", "matlab")}
    nominal = by["centre"] + by["corner"]
    first_fail = [r["recovery_time_s"][0]["recovery_s"] for r in by["failures"]]
    second_fail = [r["recovery_time_s"][1]["recovery_s"] for r in by["failures"]]
    summary = {
        "connected_every_step_nominal": sum(r["connected_fraction"] == 1.0 for r in nominal),
        "connected_fraction_nominal": _stats([r["connected_fraction"] for r in nominal]),
        "max_bottleneck_link_nominal_m": _stats([r["max_bottleneck_link_m"] for r in nominal]),
        "connected_fraction_failures": _stats([r["connected_fraction"] for r in by["failures"]]),
        "mean_coverage_300_600_centre": _stats([r["mean_coverage_300_600"] for r in by["centre"]]),
        "mean_coverage_300_600_corner": _stats([r["mean_coverage_300_600"] for r in by["corner"]]),
        "mean_coverage_300_600_failures": _stats([r["mean_coverage_300_600"] for r in by["failures"]]),
        "t95_centre_s": _stats([r["t95_s"] for r in by["centre"]]),
        "t95_corner_s": _stats([r["t95_s"] for r in by["corner"]]),
        "t99_centre_s": _stats([r["t99_s"] for r in by["centre"]]),
        "t95_held_centre_s": _stats([r["t95_held_s"] for r in by["centre"]]),
        "t95_held_corner_s": _stats([r["t95_held_s"] for r in by["corner"]]),
        "t99_held_centre_s": _stats([r["t99_held_s"] for r in by["centre"]]),
        "held_within_1_5x_first_touch": sum(
            r["t95_held_s"] is not None and r["t95_s"] is not None and r["t95_held_s"] <= 1.5 * r["t95_s"]
            for r in nominal
        ),
        "connected_between_failures": _stats([r["connected_by_phase"]["between_failures"] for r in by["failures"]]),
        "connected_after_failures": _stats([r["connected_by_phase"]["after_failures"] for r in by["failures"]]),
        "recovery_first_failure_s": _stats(first_fail),
        "recovery_within_60s_first_failure": sum(x is not None and x <= 60 for x in first_fail),
        "recovery_second_failure_s": _stats(second_fail),
        "lowest_coverage_first_failure": _stats([r["recovery_time_s"][0]["lowest_coverage"] for r in by["failures"]]),
        "false_failures_total": int(sum(r.get("false_failures", 0) for r in rows)),
        "matlab_final_coverage": _stats([r["final_coverage"] for r in by["matlab"]]),
        "matlab_connected_every_step": sum(r["connected_fraction"] == 1.0 for r in by["matlab"]),
        "limit_violations_total": int(sum(r["limit_violations"] for r in rows)),
        "min_separation_m": float(min(r["min_separation_m"] for r in nominal)),
        "runs": len(rows),
        "seeds": args.seeds,
        "deployment": args.deployment,
        "wall_time_s": wall,
    }
    n = args.seeds
    table = [
        (
            "connected at every step (nominal runs)",
            f"{summary['connected_every_step_nominal']}/{2 * n}",
            f"{2 * n}/{2 * n}",
        ),
        ("mean connected fraction (nominal)", f"{summary['connected_fraction_nominal']['mean']:.3f}", "1.000"),
        (
            "longest needed link over a run, m (mean/max)",
            _mm(summary["max_bottleneck_link_nominal_m"]),
            "<= 380",
        ),
        (
            "mean coverage 300-600 s, centre (mean/min)",
            f"{summary['mean_coverage_300_600_centre']['mean']:.4f}/{summary['mean_coverage_300_600_centre']['min']:.4f}",
            ">= 0.998",
        ),
        (
            "mean coverage 300-600 s, corner (mean/min)",
            f"{summary['mean_coverage_300_600_corner']['mean']:.4f}/{summary['mean_coverage_300_600_corner']['min']:.4f}",
            ">= 0.992",
        ),
        ("t95 first touch from the centre, s (mean/max)", _mm(summary["t95_centre_s"]), ""),
        ("t95 held from the centre, s (mean/max)", _mm(summary["t95_held_centre_s"]), "<= 30"),
        ("t95 first touch from a corner, s (mean/max)", _mm(summary["t95_corner_s"]), ""),
        ("t95 held from a corner, s (mean/max)", _mm(summary["t95_held_corner_s"]), "<= 80"),
        ("t99 held from the centre, s (mean/max)", _mm(summary["t99_held_centre_s"]), ""),
        (
            "held within 1.5x the first touch (nominal runs)",
            f"{summary['held_within_1_5x_first_touch']}/{2 * n}",
            f"{2 * n}/{2 * n}",
        ),
        ("back to 95 % within 60 s of one failure", f"{summary['recovery_within_60s_first_failure']}/{n}", f"{n}/{n}"),
        ("recovery after the first failure, s (mean/max)", _mm(summary["recovery_first_failure_s"]), "<= 60"),
        ("lowest coverage before the second failure (mean/min)", _frac(summary["lowest_coverage_first_failure"]), ""),
        ("connected fraction, failure runs (mean/min)", _frac(summary["connected_fraction_failures"]), ""),
        ("connected between the failures (mean/min)", _frac(summary["connected_between_failures"]), ">= 0.99"),
        ("connected after the second failure (mean/min)", _frac(summary["connected_after_failures"]), ""),
        ("failures declared of UAVs that had not failed", str(summary["false_failures_total"]), "0"),
        (
            "matlab mode final coverage (mean/min)",
            f"{summary['matlab_final_coverage']['mean']:.4f}/{summary['matlab_final_coverage']['min']:.4f}",
            ">= 0.995",
        ),
        ("matlab mode connected at every step", f"{summary['matlab_connected_every_step']}/{n}", f"{n}/{n}"),
        ("limit violations (all runs)", str(summary["limit_violations_total"]), "0"),
    ]
    print(f"coverage benchmark, {args.deployment} deployment: {len(rows)} runs in {wall:.0f} s (2 workers)")
    print(f"{'figure':52s} {'measured':>20s} {'target':>10s}")
    for name, got, target in table:
        print(f"{name:52s} {got:>20s} {target:>10s}")
    atomic_write_json(out, {"summary": summary, "table": table, "runs": rows})
    print(f"written {out}")


def _frac(s: dict[str, Any]) -> str:
    return f"{s['mean']:.3f}/{s['min']:.3f}" if s.get("n") else "none"


def _mm(s: dict[str, Any]) -> str:
    if not s.get("n"):
        return "never"
    miss = f" ({s['missing']} never)" if s.get("missing") else ""
    return f"{s['mean']:.1f}/{s['max']:.1f}{miss}"


if __name__ == "__main__":
    main()
