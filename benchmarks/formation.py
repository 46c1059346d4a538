"""Formation benchmark (issue 2): nominal seed scenario, 100 random starts, steady wind, OU gusts.

Run from a checkout::

    PYTHONPATH=src python benchmarks/formation.py [--quick]

Prints a table of figures against the targets and writes ``benchmarks/results/formation.json``.
Targets: nominal 2800 s run of 3 UAVs <= 1.4 s wall (>= 2000x real time); straight-flight RMS <= 1.5 m; RMS in
the 0.8 deg/s turn <= 3 m; min separation >= Ra in every nominal and random-start run; zero limit violations;
convergence after each shape switch within 1.2 ln(e0 / 5 m) / Kf.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from masc.comms.network import is_connected
from masc.core.io import atomic_write_json
from masc.formation.metrics import convergence_bounds
from masc.formation.runner import simulate
from masc.scenario.formation import FormationScenario

RESULTS = Path(__file__).resolve().parent / "results" / "formation.json"
WALL_TARGET_S = 1.4
RMS_STRAIGHT_TARGET_M = 1.5
RMS_TURN_TARGET_M = 3.0


def nominal() -> FormationScenario:
    return FormationScenario()


def random_start(seed: int, min_start_sep_m: float = 50.0) -> FormationScenario:
    """Every UAV moved by U(-500, 500) m East and North from its seed start, yaw U(-45, 45) deg.

    Draws are redrawn when two UAVs start closer than ``min_start_sep_m`` (a start inside the protected radius
    is a collision before any controller acts, not a test of the avoidance) or when the communication graph
    (links within Rc) is not connected (a UAV that hears nobody cannot join a formation).
    """
    base = nominal()
    rng = np.random.default_rng(1_000_003 + seed)
    n = base.num_uav
    home = np.array([[u.state.x_m, u.state.y_m] for u in base.uavs])
    while True:
        xy = home + rng.uniform(-500.0, 500.0, (n, 2))
        d = np.linalg.norm(xy[:, None] - xy[None], axis=2) + np.eye(n) * 1e9
        adj = (d <= base.r_c_m) & (d < 1e8)
        if d.min() >= min_start_sep_m and is_connected(adj):
            break
    psi = rng.uniform(-45.0, 45.0, n)
    uavs = [
        u.model_copy(
            update={
                "state": u.state.model_copy(
                    update={"x_m": float(xy[i, 0]), "y_m": float(xy[i, 1]), "psi_deg": float(psi[i])}
                )
            }
        )
        for i, u in enumerate(base.uavs)
    ]
    return base.model_copy(update={"uavs": uavs, "seed": seed, "name": f"random start {seed}"})


def steady_wind(speed: float, from_deg: float) -> FormationScenario:
    """Steady wind of ``speed`` blowing *from* ``from_deg`` (clockwise from North), ground-referenced leader."""
    to = math.radians(from_deg + 180.0)
    return FormationScenario.model_validate(
        {
            **nominal().model_dump(),
            "name": f"wind {speed} m/s from {from_deg:g} deg",
            "leader_path": "ground",
            "wind": {"steady_m_s": [speed * math.sin(to), speed * math.cos(to)]},
        }
    )


def gusts(sigma: float, seed: int, leader_path: str = "air") -> FormationScenario:
    return FormationScenario.model_validate(
        {
            **nominal().model_dump(),
            "name": f"OU gusts {sigma} m/s seed {seed} {leader_path}",
            "seed": seed,
            "leader_path": leader_path,
            "wind": {"gusts": {"sigma_m_s": sigma, "tau_s": 20.0}},
        }
    )


def summarise(s: FormationScenario) -> dict[str, Any]:
    """Run one scenario and keep the figures the benchmark needs."""
    r = simulate(s)
    m = r.metrics
    kf = float(np.asarray(s.kf)[0][0])
    conv = convergence_bounds(r.arrays["t"], r.arrays["worst_error_m"], r.shapes, s.formation_start_s, s.duration_s, kf)
    switches = [c for c in conv if c["event"] != "start"]
    err = r.arrays["error_m"][:, [i for i in range(s.num_uav) if i != s.leader_index]]
    turning = r.arrays["turning"]
    cpu = r.cpu_s
    return {
        "name": s.name,
        "rms_straight_m": m["rms_error_m"]["straight"],
        "rms_turn_m": m["rms_error_m"]["turn"],
        "rms_turn_whole_m": float(np.sqrt(np.mean(err[turning] ** 2))) if turning.any() else None,
        "max_error_in_turn_m": float(err[turning].max()) if turning.any() else None,
        "cpu_time_s": cpu,
        "rms_error_m": m["rms_error_m"],
        "min_separation_m": m["min_separation_m"],
        "time_inside_Ra_s": m["time_inside_Ra_s"],
        "limit_violations": m["limit_violations"],
        "saturation_fraction": m["saturation_fraction"],
        "connected_fraction": m["connected_fraction"],
        "convergence": conv,
        "switches_within_bound": all(
            c["convergence_s"] is not None and c["convergence_s"] <= c["bound_s"] for c in switches
        ),
        "sim_wall_s": r.sim_wall_s,
        "wall_time_s": m["wall_time_s"],
    }


def _compact(r: dict[str, Any]) -> dict[str, Any]:
    """One random-start run in a line: the figures the targets look at."""
    keys = ("name", "rms_straight_m", "rms_turn_m", "min_separation_m", "limit_violations", "switches_within_bound")
    out = {k: r[k] for k in keys}
    out["convergence_s"] = {c["event"]: c["convergence_s"] for c in r["convergence"]}
    return out


def _pool_map(scenarios: list[FormationScenario], workers: int) -> list[dict[str, Any]]:
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(summarise, scenarios, chunksize=2))


def _stats(values: list[float | None]) -> dict[str, float | int | None]:
    vals = [v for v in values if v is not None]
    if not vals:
        return {"n": 0, "min": None, "median": None, "max": None}
    return {"n": len(vals), "min": min(vals), "median": statistics.median(vals), "max": max(vals)}


def _fmt(x: Any) -> str:
    if x is None:
        return "n/a"
    if isinstance(x, float):
        return f"{x:.3g}"
    return str(x)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="10 random starts, fewer wind cases (smoke run)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args(argv)
    started = time.perf_counter()

    # Nominal: timing from repeated runs in this process (best and median), before any pool starts.
    simulate(FormationScenario(duration_s=50.0))  # warm caches and imports
    nominal_runs = [summarise(nominal()) for _ in range(5)]
    walls = [r["wall_time_s"] for r in nominal_runs]
    nom = nominal_runs[0]
    guidance_walls = [
        simulate(nominal().model_copy(update={"model": "guidance"})).metrics["wall_time_s"] for _ in range(3)
    ]

    n_random = 10 if args.quick else 100
    rand = _pool_map([random_start(k) for k in range(n_random)], args.workers)
    speeds = [3.0, 6.0] if args.quick else [0.0, 1.5, 3.0, 4.5, 6.0]
    winds = [(0.0, 0.0)] if 0.0 in speeds else []
    winds += [(sp, d) for sp in speeds if sp > 0 for d in range(0, 360, 45)]
    wind_res = _pool_map([steady_wind(sp, d) for sp, d in winds], args.workers)
    gust_seeds = range(2) if args.quick else range(5)
    gust_res = _pool_map(
        [gusts(sg, k, lp) for lp in ("air", "ground") for sg in (0.5, 1.0) for k in gust_seeds], args.workers
    )

    rand_min_sep = min(r["min_separation_m"] for r in rand)
    rand_viol = sum(r["limit_violations"] for r in rand)
    nom_switches = [c for c in nom["convergence"] if c["event"] != "start"]
    checks = [
        ("nominal wall time (best of 5), s", min(walls), f"<= {WALL_TARGET_S}", min(walls) <= WALL_TARGET_S),
        ("nominal real-time factor (best)", 2800.0 / min(walls), ">= 2000", 2800.0 / min(walls) >= 2000),
        (
            "nominal straight-flight RMS, m",
            nom["rms_straight_m"],
            f"<= {RMS_STRAIGHT_TARGET_M}",
            nom["rms_straight_m"] is not None and nom["rms_straight_m"] <= RMS_STRAIGHT_TARGET_M,
        ),
        (
            "nominal RMS in the turn, m",
            nom["rms_turn_m"],
            f"<= {RMS_TURN_TARGET_M}",
            nom["rms_turn_m"] is not None and nom["rms_turn_m"] <= RMS_TURN_TARGET_M,
        ),
        ("nominal min separation, m", nom["min_separation_m"], ">= Ra = 20", nom["min_separation_m"] >= 20.0),
        (f"random starts ({n_random}) min separation, m", rand_min_sep, ">= Ra = 20", rand_min_sep >= 20.0),
        (
            "limit violations nominal + random",
            nom["limit_violations"] + rand_viol,
            "0",
            nom["limit_violations"] + rand_viol == 0,
        ),
    ]
    for c in nom_switches:
        checks.append(
            (
                f"convergence after {c['event']} (e0 {c['e0_m']:.0f} m), s",
                c["convergence_s"],
                f"<= {c['bound_s']:.0f}",
                c["convergence_s"] is not None and c["convergence_s"] <= c["bound_s"],
            )
        )

    print(f"\nFormation benchmark  ({platform.node()}, {os.cpu_count()} cpus, python {platform.python_version()})")
    print(f"{'figure':<52} {'value':>10}  {'target':<12} met")
    print("-" * 82)
    for name, value, target, ok in checks:
        print(f"{name:<52} {_fmt(value):>10}  {target:<12} {'yes' if ok else 'NO'}")
    print("-" * 82)
    cpus = [r["cpu_time_s"] for r in nominal_runs]
    print(
        f"nominal wall time median of 5: {statistics.median(walls):.3f} s; CPU time best {min(cpus):.3f} s "
        f"(real-time factor on CPU time {2800.0 / min(cpus):.0f}); guidance model best wall "
        f"{min(guidance_walls):.3f} s; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cpus"
    )
    rs = _stats([r["rms_straight_m"] for r in rand])
    print(
        f"random starts: min sep {rand_min_sep:.1f} m, violations {rand_viol}, straight RMS median "
        f"{_fmt(rs['median'])} m (n={rs['n']}), switches within bound in "
        f"{sum(r['switches_within_bound'] for r in rand)}/{len(rand)}"
    )
    for label, res in (("steady wind", wind_res), ("OU gusts", gust_res)):
        for r in res:
            print(
                f"  {label:<11} {r['name']:<34} straight {_fmt(r['rms_straight_m']):>6} m  turn (whole) "
                f"{_fmt(r['rms_turn_whole_m']):>6} m  min sep {_fmt(r['min_separation_m']):>6} m  violations "
                f"{r['limit_violations']}  switches in bound {'yes' if r['switches_within_bound'] else 'no'}"
            )
    total = time.perf_counter() - started
    print(f"benchmark wall time {total:.0f} s")

    result = {
        "targets_met": all(ok for *_, ok in checks),
        "checks": [{"figure": n, "value": v, "target": t, "met": ok} for n, v, t, ok in checks],
        "nominal": {**nom, "wall_times_s": walls, "guidance_wall_times_s": guidance_walls},
        "random_starts": {
            "n": len(rand),
            "min_separation_m": rand_min_sep,
            "limit_violations": rand_viol,
            "rms_straight_m": rs,
            "rms_turn_m": _stats([r["rms_turn_m"] for r in rand]),
            "switches_within_bound": sum(r["switches_within_bound"] for r in rand),
            "runs": [_compact(r) for r in rand],
        },
        "steady_wind": wind_res,
        "gusts": gust_res,
        "host": {
            "node": platform.node(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_avg": os.getloadavg(),
        },
        "benchmark_wall_s": total,
        "quick": args.quick,
    }
    atomic_write_json(args.out, result)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
