"""Formation benchmark (issues 2 and 22): speed of the nominal run and of the CLI; accuracy on the nominal seed
scenario, 100 random starts, steady wind, OU gusts.

Run from a checkout::

    PYTHONPATH=src python benchmarks/formation.py [--quick] [--speed-only]

Prints a table of figures against the targets and writes ``benchmarks/results/formation.json``.
Speed targets (issue 22): the nominal 2800 s run of 3 UAVs >= 3000x real time by the CPU time of the
simulation (metrics and the safety monitor included; median of repeated runs in one process, after a short
warm-up run: the first run's one-off costs are in the CLI figure); ``masc formation run`` on the default
scenario, Python start-up, plots and run folder included, <= 3 s wall (median of repeated subprocess runs).
Accuracy targets (issue 2): straight-flight RMS <= 1.5 m; RMS in the 0.8 deg/s turn <= 3 m; min separation >= Ra
in every nominal and random-start run; zero limit violations; convergence after each shape switch within
1.2 ln(e0 / 5 m) / Kf. The default run's metrics must equal those recorded before the speed work
(``tests/formation/fixtures/default_run_metrics.json``).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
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
from masc.sim.registry import discover, is_timing_metric

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "formation.json"
RECORDED_METRICS = ROOT / "tests" / "formation" / "fixtures" / "default_run_metrics.json"
RTF_CPU_TARGET = 3000.0
CLI_WALL_TARGET_S = 3.0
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
        adj = (d <= base.comms.range_m) & (d < 1e8)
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


def nominal_speed(repeats: int) -> dict[str, Any]:
    """CPU and wall time of the whole :func:`simulate` of the shipped default (2800 s, 3 UAVs), ``repeats`` runs
    after a 50 s warm-up; and whether its metrics equal the recorded ones, bit for bit."""
    default = discover()["formation"].load_default()
    assert isinstance(default, FormationScenario)
    simulate(default.model_copy(update={"duration_s": 50.0}))
    cpus, walls, metrics = [], [], {}
    for _ in range(repeats):
        r = simulate(default)
        cpus.append(r.cpu_s)
        walls.append(r.metrics["wall_time_s"])
        metrics = {k: v for k, v in r.metrics.items() if not is_timing_metric(k)}
    recorded = json.loads(RECORDED_METRICS.read_text(encoding="utf-8"))
    return {
        "duration_s": default.duration_s,
        "cpu_s": cpus,
        "wall_s": walls,
        "cpu_median_s": statistics.median(cpus),
        "cpu_best_s": min(cpus),
        "realtime_factor_cpu_median": default.duration_s / statistics.median(cpus),
        "realtime_factor_cpu_best": default.duration_s / min(cpus),
        "metrics_identical_to_recorded": metrics == recorded,
    }


SIM_SNIPPET = """
import json, sys, time
from masc.formation.runner import simulate
from masc.sim.registry import discover
default = discover()["formation"].load_default()
simulate(default.model_copy(update={"duration_s": 50.0}))
cpus = []
for _ in range(int(sys.argv[1])):
    c = time.process_time()
    simulate(default)
    cpus.append(time.process_time() - c)
print(json.dumps(cpus))
"""


def side_by_side(reference: Path, repeats: int) -> dict[str, Any]:
    """This tree against another source tree (``--reference``, e.g. the main branch before the speed work),
    alternating run by run so both see the same machine load: the nominal simulation's CPU time (a fresh
    interpreter for each, ``repeats`` runs after a warm-up) and the CLI's wall time."""
    out: dict[str, Any] = {"reference": str(reference)}
    for label in ("ours", "reference"):
        out[label] = {"sim_cpu_s": [], "cli_wall_s": []}
    for _ in range(repeats):
        for label, src in (("ours", ROOT / "src"), ("reference", reference)):
            env = {**os.environ, "PYTHONPATH": str(src)}
            done = subprocess.run(
                [sys.executable, "-c", SIM_SNIPPET, "1"], env=env, capture_output=True, text=True, check=True
            )
            out[label]["sim_cpu_s"] += json.loads(done.stdout)
            out[label]["cli_wall_s"] += cli_speed(1, src=src)["wall_s"]
    for label in ("ours", "reference"):
        out[label]["sim_cpu_median_s"] = statistics.median(out[label]["sim_cpu_s"])
        out[label]["cli_wall_median_s"] = statistics.median(out[label]["cli_wall_s"])
    out["sim_speedup"] = out["reference"]["sim_cpu_median_s"] / out["ours"]["sim_cpu_median_s"]
    out["cli_speedup"] = out["reference"]["cli_wall_median_s"] / out["ours"]["cli_wall_median_s"]
    return out


def cli_speed(repeats: int, animate: bool = False, src: Path = ROOT / "src") -> dict[str, Any]:
    """Wall (and CPU) time of ``python -m masc formation run`` on the default, start-up included: a fresh
    interpreter per run, each into a new folder; median of ``repeats``."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    walls, cpus = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            cmd = [sys.executable, "-m", "masc", "formation", "run", "--out", str(Path(tmp) / f"run{k}")]
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            started = time.perf_counter()
            done = subprocess.run(cmd + (["--animate"] if animate else []), env=env, capture_output=True, text=True)
            walls.append(time.perf_counter() - started)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
            if done.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}): {done.stderr[-2000:]}")
            written = sorted(p.name for p in (Path(tmp) / f"run{k}").iterdir())
    return {
        "command": "masc formation run" + (" --animate" if animate else ""),
        "wall_s": walls,
        "cpu_s": cpus,
        "wall_median_s": statistics.median(walls),
        "cpu_median_s": statistics.median(cpus),
        "files": written,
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


def _host() -> dict[str, Any]:
    return {
        "node": platform.node(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "load_avg": os.getloadavg(),
    }


def _print_checks(checks: list[tuple[str, Any, str, bool]]) -> None:
    print(f"\nFormation benchmark  ({platform.node()}, {os.cpu_count()} cpus, python {platform.python_version()})")
    print(f"{'figure':<52} {'value':>10}  {'target':<12} met")
    print("-" * 82)
    for name, value, target, ok in checks:
        print(f"{name:<52} {_fmt(value):>10}  {target:<12} {'yes' if ok else 'NO'}")
    print("-" * 82)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="10 random starts, fewer wind cases (smoke run)")
    ap.add_argument("--speed-only", action="store_true", help="only the speed figures (nominal run and CLI)")
    ap.add_argument("--repeats", type=int, default=5, help="runs of the nominal simulation and of the CLI")
    ap.add_argument(
        "--reference", type=Path, default=None, help="another source tree (its src/) to time side by side with this"
    )
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args(argv)
    started = time.perf_counter()

    # Speed first, before any pool starts: the nominal simulation in this process, then the CLI in subprocesses.
    load_before = os.getloadavg()
    speed = nominal_speed(args.repeats)
    cli = cli_speed(args.repeats)
    cli_animate = cli_speed(max(1, args.repeats // 2), animate=True)
    speed_checks = [
        (
            "nominal real-time factor on CPU time (median)",
            speed["realtime_factor_cpu_median"],
            f">= {RTF_CPU_TARGET:.0f}",
            speed["realtime_factor_cpu_median"] >= RTF_CPU_TARGET,
        ),
        (
            f"masc formation run, wall (median of {args.repeats}), s",
            cli["wall_median_s"],
            f"<= {CLI_WALL_TARGET_S:g}",
            cli["wall_median_s"] <= CLI_WALL_TARGET_S,
        ),
        (
            "default-run metrics identical to recorded",
            speed["metrics_identical_to_recorded"],
            "yes",
            speed["metrics_identical_to_recorded"],
        ),
    ]
    speed_line = (
        f"nominal simulation CPU time median {speed['cpu_median_s']:.3f} s (best {speed['cpu_best_s']:.3f} s), "
        f"real-time factor {speed['realtime_factor_cpu_median']:.0f} (best {speed['realtime_factor_cpu_best']:.0f}); "
        f"CLI wall median {cli['wall_median_s']:.2f} s (CPU {cli['cpu_median_s']:.2f} s), with --animate "
        f"{cli_animate['wall_median_s']:.2f} s; load average {load_before[0]:.1f} -> {os.getloadavg()[0]:.1f} "
        f"on {os.cpu_count()} cpus"
    )
    speed_result = {"nominal": speed, "cli": cli, "cli_animate": cli_animate, "load_avg_before": load_before}
    if args.reference is not None:
        if (args.reference / "masc").is_dir():
            pair = side_by_side(args.reference, args.repeats)
            speed_result["side_by_side"] = pair
            speed_line += (
                f"\nside by side with {args.reference} (alternating, median of {args.repeats}): simulation CPU "
                f"{pair['ours']['sim_cpu_median_s']:.3f} s vs {pair['reference']['sim_cpu_median_s']:.3f} s "
                f"({pair['sim_speedup']:.2f}x), CLI wall {pair['ours']['cli_wall_median_s']:.2f} s vs "
                f"{pair['reference']['cli_wall_median_s']:.2f} s ({pair['cli_speedup']:.2f}x)"
            )
        else:
            speed_line += f"\n--reference {args.reference}: no masc package there, side-by-side timing skipped"
    if args.speed_only:
        _print_checks(speed_checks)
        print(speed_line)
        result = {
            "targets_met": all(ok for *_, ok in speed_checks),
            "checks": [{"figure": n, "value": v, "target": t, "met": ok} for n, v, t, ok in speed_checks],
            "speed": speed_result,
            "host": _host(),
            "benchmark_wall_s": time.perf_counter() - started,
            "speed_only": True,
        }
        atomic_write_json(args.out, result)
        print(f"wrote {args.out}")
        return 0

    nominal_runs = [summarise(nominal()) for _ in range(2)]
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
        *speed_checks,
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

    _print_checks(checks)
    print(speed_line + f"; guidance model best wall {min(guidance_walls):.3f} s")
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
        "speed": speed_result,
        "nominal": {**nom, "guidance_wall_times_s": guidance_walls},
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
        "host": _host(),
        "benchmark_wall_s": total,
        "quick": args.quick,
    }
    atomic_write_json(args.out, result)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
