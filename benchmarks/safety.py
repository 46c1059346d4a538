"""Benchmark of the safety layer on the search toolbox: separation, geofence and the price of both.

Every case runs on the same seeds with the layer on and off: the 3-UAV square, two no-fly polygons with
buildings, the L-shaped region and moving targets (the search benchmark's cases), then the square and the
no-fly case with 50 % packet loss plus 1 s delay, and with one UAV's radio silent all run (it still flies).
Targets: minimum separation >= Ra = 20 m and 0 geofence seconds in every run with the layer on; median time
to find every target at most 5 % above the same runs without it. Seeds 100-... (development used 0-99).

    PYTHONPATH=src python benchmarks/safety.py [--seeds 10] [--workers 2]
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from masc.core.io import atomic_write_json  # noqa: E402
from masc.scenario.search import SearchScenario  # noqa: E402
from masc.search.runner import simulate  # noqa: E402
from search import CASES as SEARCH_CASES  # noqa: E402  (the search benchmark's own case table)

BASE = ("square_3uav", "nofly_buildings_3uav", "lshape_3uav", "moving_2ms_3uav")
LOSSY = {"comms": {"loss_prob": 0.5, "delay_steps": 2}}  # dt 0.5 s: 2 steps = 1 s
SILENT = {"comms": {"silent_uavs": [1]}}
KEYS = (
    "t_all_found_s",
    "found",
    "min_separation_m",
    "separation_violations",
    "geofence_violation_s",
    "safety_interventions",
    "safety_band_fraction",
    "envelope_violations",
)


def _merge(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def _run(job: tuple[str, dict[str, Any], int, bool]) -> dict[str, Any]:
    name, spec, seed, on = job
    sc = SearchScenario.model_validate(_merge(spec, {"seed": seed, "safety": {"enabled": on}}))
    m = simulate(sc).metrics
    return {"case": name, "seed": seed, "safety": on, **{k: m[k] for k in KEYS}, "wall_s": m["wall_time_s"]}


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    found = [r["t_all_found_s"] for r in rows if r["t_all_found_s"] is not None]
    seps = [r["min_separation_m"] for r in rows if r["min_separation_m"] is not None]
    return {
        "runs": len(rows),
        "all_found_runs": len(found),
        "t_all_found_median_s": float(np.median(found)) if found else None,
        "min_separation_m": float(min(seps)) if seps else None,
        "separation_violations": int(sum(r["separation_violations"] for r in rows)),
        "geofence_violation_s": float(sum(r["geofence_violation_s"] for r in rows)),
        "interventions_mean": float(np.mean([r["safety_interventions"] for r in rows])),
        "band_fraction_mean": float(np.mean([r["safety_band_fraction"] for r in rows])),
        "envelope_violations": int(sum(r["envelope_violations"] for r in rows)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=100)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "safety.json")
    args = ap.parse_args()
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    cases: dict[str, tuple[dict[str, Any], tuple[bool, ...]]] = {c: (SEARCH_CASES[c], (True, False)) for c in BASE}
    for c in ("square_3uav", "nofly_buildings_3uav"):
        cases[f"{c}+loss50_delay1s"] = (_merge(SEARCH_CASES[c], LOSSY), (True, False))
        cases[f"{c}+silent_radio"] = (_merge(SEARCH_CASES[c], SILENT), (True, False))
    jobs = [(name, spec, s, on) for name, (spec, ons) in cases.items() for on in ons for s in seeds]
    started = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(_run, jobs))
    wall = time.perf_counter() - started
    summary: dict[str, Any] = {}
    print(f"safety layer, search, seeds {seeds.start}-{seeds.stop - 1}, {len(rows)} runs in {wall:.0f} s")
    head = f"{'case':38s} {'layer':5s} {'found':>5s} {'t_med s':>8s} {'min sep':>8s} {'LoS':>5s} {'fence s':>8s}"
    print(head + f" {'acts':>6s} {'band':>6s} {'price':>7s}")
    for name in cases:
        on = _summary([r for r in rows if r["case"] == name and r["safety"]])
        off = _summary([r for r in rows if r["case"] == name and not r["safety"]])
        price = None
        if on["t_all_found_median_s"] and off["t_all_found_median_s"]:
            price = on["t_all_found_median_s"] / off["t_all_found_median_s"] - 1.0
        summary[name] = {"on": on, "off": off, "t_all_found_price": price}
        for label, s in (("on", on), ("off", off)):
            t_med = s["t_all_found_median_s"]
            print(
                f"{name:38s} {label:5s} {s['all_found_runs']:2d}/{s['runs']:<2d} "
                f"{(f'{t_med:.1f}' if t_med else '-'):>8s} {s['min_separation_m']:8.1f} "
                f"{s['separation_violations']:5d} {s['geofence_violation_s']:8.1f} {s['interventions_mean']:6.3f} "
                f"{s['band_fraction_mean']:6.3f} " + (f"{price:+7.1%}" if label == "on" and price is not None else "")
            )
    with_layer = [r for r in rows if r["safety"]]
    checks = {
        "min_separation_ge_20m": all((r["min_separation_m"] or 1e9) >= 20.0 for r in with_layer),
        "zero_geofence_s": all(r["geofence_violation_s"] == 0.0 for r in with_layer),
        "price_le_5pct_nominal": all(
            (summary[c]["t_all_found_price"] or 0.0) <= 0.05
            for c in BASE
            if summary[c]["t_all_found_price"] is not None
        ),
    }
    for k, v in checks.items():
        print(f"  {k}: {'met' if v else 'NOT met'}")
    atomic_write_json(
        args.out,
        {
            "seeds": list(seeds),
            "wall_time_s": wall,
            "workers": args.workers,
            "summary": summary,
            "checks": checks,
            "runs": rows,
        },
    )
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
