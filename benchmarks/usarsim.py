"""Benchmark: 20 UAVs at 10 Hz on loopback against the USARSim simulator.

Each UAV has its own TCP connection. A probe controller reacts to a GroundTruth by sending a DRIVE with a new,
distinct LinearVelocity and waits for the first GroundTruth whose displacement shows that velocity; the wall time
between the two is the command-to-state latency. Because the simulator applies a set-point at its next tick, a
controller that reacts to each state sees about one tick period (100 ms at 10 Hz) by construction; the transport
and dispatch part is measured separately as the round trip of a GETCONF request to its CONF reply.
The simulator runs in a subprocess (``masc usarsim serve``) so that its CPU is measured apart from the 20
clients, then in the clients' own event loop (as ``masc usarsim mission`` runs it).

**Stock sensors** (``--part mission``): per-UAV ``.mat`` schedules (4 UAVs x 3 tasks, planned at 2.5 m/s for an
AirRobot that flies 2 m/s, so lateness is real) flown over the shipped hilly map twice per seed, once with the
stock AirRobot sensors only (GPS, IMU, altitude, compass; no GroundTruth) and the control program's pose filter,
once with a GroundTruth sensor; the simulator's truth scores both. Targets: every task reached (by the true
position), pose error median <= 0.5 m, mean lateness within 10 % of the GroundTruth run's (or one sensor period).
Seeds 100-104 (the filter was developed on seeds 0-99).

    python benchmarks/usarsim.py [--part all|latency|mission] [--uavs 20] [--tick-hz 10] [--duration 15]
                                 [--mode both|subprocess|in-process] [--seeds 5]

Prints the figures and writes ``benchmarks/results/usarsim.json``.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from masc.bridges.usarsim.client import ClientConfig, UsarClient  # noqa: E402
from masc.bridges.usarsim.mission import MissionConfig, run_mission  # noqa: E402
from masc.bridges.usarsim.protocol import Conf, Drive, GetConf, GroundTruth, Init  # noqa: E402
from masc.bridges.usarsim.schedule import Schedule, load_schedules, write_schedule  # noqa: E402
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer  # noqa: E402
from masc.bridges.usarsim.world import HeightField, SensorSpec, load_map, shipped_map_path  # noqa: E402
from masc.core.io import atomic_write_json  # noqa: E402

GT_SENSORS = SensorSpec(ground_truth=True, gps=False, imu=False, altitude=False, compass=False, mission_time=False)
"""The latency probe reads GroundTruth only: the same two lines per tick (STA, SEN) as before the stock sensors."""

CLK_TCK = os.sysconf("SC_CLK_TCK")


def _proc_cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLK_TCK  # utime + stime


async def _probe(
    i: int, port: int, duration_s: float, latencies: list[float], rtts: list[float], counts: dict[str, int]
) -> None:
    c = UsarClient(ClientConfig(port=port), label=f"UAV{i}")
    await c.connect()
    await c.send(Init("USARBot.AirRobot", f"UAV{i}", (0.0, 3.0 * i, -10.0), (0.0, 0.0, 0.0)))
    prev: GroundTruth | None = None
    pending: tuple[float, float] | None = None  # (commanded speed, send wall time)
    k = 0
    conf_sent: float | None = None
    end = time.perf_counter() + duration_s
    try:
        while time.perf_counter() < end:
            m = await c.recv()
            if isinstance(m, Conf) and conf_sent is not None:
                rtts.append(time.perf_counter() - conf_sent)
                conf_sent = None
            if not isinstance(m, GroundTruth):
                continue
            counts["states"] += 1
            now = time.perf_counter()
            t, t_prev = m.time or 0.0, (prev.time or 0.0) if prev is not None else 0.0
            if prev is not None and t > t_prev and pending is not None:
                speed = (m.location[0] - prev.location[0]) / (t - t_prev)
                if abs(speed - pending[0]) < 0.02:
                    latencies.append(now - pending[1])
                    pending = None
                    if conf_sent is None and k % 3 == 0:
                        conf_sent = time.perf_counter()
                        await c.send(GetConf("Robot"))
            prev = m
            if pending is None:
                k += 1
                v = 0.1 + 0.1 * (k % 19)  # distinct from the previous command: 0.1 .. 1.9 m/s
                await c.send(Drive(linear_velocity=v))
                counts["drives"] += 1
                pending = (v, time.perf_counter())
    finally:
        await c.close()


async def _clients(port: int, n: int, duration_s: float) -> tuple[list[float], list[float], dict[str, int]]:
    latencies: list[float] = []
    rtts: list[float] = []
    counts = {"states": 0, "drives": 0}
    await asyncio.gather(*(_probe(i, port, duration_s, latencies, rtts, counts) for i in range(n)))
    return latencies, rtts, counts


def _start_server_process(tick_hz: float, map_file: Path) -> tuple[subprocess.Popen[str], int]:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "masc",
            "usarsim",
            "serve",
            "--port",
            "0",
            "--tick-hz",
            str(tick_hz),
            "--log-level",
            "warning",
            "--map",
            str(map_file),
        ],
        stdout=subprocess.PIPE,
        text=True,
        env=env,
        stdin=subprocess.DEVNULL,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if "listening on" not in line:
        proc.kill()
        raise SystemExit(f"simulator did not start: {line!r}")
    return proc, int(line.split("127.0.0.1:")[1].split()[0])


def measure(uavs: int, tick_hz: float, duration_s: float, in_process: bool) -> dict[str, Any]:
    """One measurement; returns the figures (and whether they meet the targets)."""
    load_before = os.getloadavg()[0]
    server_cpu_s: float | None = None
    if in_process:

        async def both() -> tuple[list[float], list[float], dict[str, int]]:
            async with SimulatorServer(ServerConfig(port=0, tick_hz=tick_hz, sensors=GT_SENSORS)) as srv:
                return await _clients(srv.port, uavs, duration_s)

        cpu0, wall0 = time.process_time(), time.perf_counter()
        latencies, rtts, counts = asyncio.run(both())
        wall = time.perf_counter() - wall0
    else:
        tmp = tempfile.TemporaryDirectory()
        map_file = Path(tmp.name) / "gt.yaml"
        map_file.write_text(  # the probe reads its pose from GroundTruth only
            "sensors: {ground_truth: true, gps: false, imu: false, altitude: false, compass: false,\n"
            "          mission_time: false}\n"
        )
        proc, port = _start_server_process(tick_hz, map_file)
        try:
            s_cpu0 = _proc_cpu_s(proc.pid)
            cpu0, wall0 = time.process_time(), time.perf_counter()
            latencies, rtts, counts = asyncio.run(_clients(port, uavs, duration_s))
            wall = time.perf_counter() - wall0
            server_cpu_s = _proc_cpu_s(proc.pid) - s_cpu0
        finally:
            proc.terminate()
            proc.wait(timeout=10)
            tmp.cleanup()
    client_cpu_s = time.process_time() - cpu0
    lat_ms = np.asarray(latencies) * 1000.0
    rtt_ms = np.asarray(rtts) * 1000.0
    period_ms = 1000.0 / tick_hz
    res: dict[str, Any] = {
        "server": "in-process" if in_process else "subprocess",
        "uavs": uavs,
        "tick_hz": tick_hz,
        "duration_s": wall,
        "samples": int(lat_ms.size),
        "latency_median_ms": float(np.median(lat_ms)) if lat_ms.size else None,
        "latency_p99_ms": float(np.percentile(lat_ms, 99)) if lat_ms.size else None,
        "latency_max_ms": float(np.max(lat_ms)) if lat_ms.size else None,
        "latency_within_one_period_percent": float(np.mean(lat_ms <= period_ms + 10) * 100) if lat_ms.size else None,
        "rtt_samples": int(rtt_ms.size),
        "request_rtt_median_ms": float(np.median(rtt_ms)) if rtt_ms.size else None,
        "request_rtt_p99_ms": float(np.percentile(rtt_ms, 99)) if rtt_ms.size else None,
        "state_rate_hz_per_uav": counts["states"] / wall / uavs,
        "drives": counts["drives"],
        "client_cpu_percent": 100.0 * client_cpu_s / wall,
        "server_cpu_percent": None if server_cpu_s is None else 100.0 * server_cpu_s / wall,
        "load_average_1min": [load_before, os.getloadavg()[0]],
    }
    res["met"] = bool(lat_ms.size and rtt_ms.size) and bool(
        res["latency_median_ms"] <= period_ms + 10
        and res["latency_p99_ms"] <= 2 * period_ms
        and res["request_rtt_median_ms"] <= 10
        and res["state_rate_hz_per_uav"] >= 0.98 * tick_hz
    )
    return res


# ------------------------------------------------------------------------------------------ stock sensors
def mission_schedules(seed: int, n_uavs: int = 4, n_tasks: int = 3) -> list[Schedule]:
    """Seeded schedules over the shipped map: starts on flat ground, tasks 3-10 m above the terrain."""
    rng = np.random.default_rng(seed)
    terrain = HeightField(load_map(shipped_map_path()).terrain)
    nom, out, task_id = 2.5, [], 0
    for a in range(n_uavs):
        while True:
            start = np.array([rng.uniform(-20, 90), rng.uniform(-20, 90), 0.0])
            if terrain.height(start[0], start[1]) == 0.0:
                break
        t, pos = 0.0, start
        xyz, starts, durs = [], [], []
        for _ in range(n_tasks):
            p = np.array([rng.uniform(-20, 90), rng.uniform(-20, 90), 0.0])
            p[2] = terrain.height(p[0], p[1]) + rng.uniform(3.0, 10.0)
            s = t + float(np.linalg.norm(p - pos)) / nom + 2.0
            d = float(rng.uniform(5.0, 15.0))
            xyz.append(p)
            starts.append(round(s, 3))
            durs.append(round(d, 3))
            t, pos = s + d, p
        k = np.arange(task_id, task_id + n_tasks)
        task_id += n_tasks
        st = np.array(starts)
        out.append(
            Schedule(
                agent_id=a + 1,
                agent_type="quad",
                nom_vel_m_s=nom,
                avail_s=0.0,
                start_xyz_m=start,
                task_ids=k,
                task_types=("track",) * n_tasks,
                task_xyz_m=np.array(xyz),
                start_times_s=st,
                durations_s=np.array(durs),
                window_start_s=np.maximum(0.0, st - 30.0),
                window_end_s=st + 120.0,
                path_xyz_m=np.vstack([start, np.array(xyz)]),
            )
        )
    return out


def fly(schedules: list[Schedule], seed: int, ground_truth: bool) -> dict[str, Any]:
    spec = load_map(shipped_map_path())
    spec = spec.model_copy(update={"sensors": spec.sensors.model_copy(update={"ground_truth": ground_truth})})
    cfg = MissionConfig(
        time_scale=10.0, tick_hz=20.0, map_spec=spec, use_ground_truth=ground_truth, seed=seed, ready_timeout_s=20.0
    )
    t0 = time.perf_counter()
    res = run_mission(schedules, cfg)
    m = res.metrics()
    late = [o.lateness_s for a in res.agents for o in a.outcomes if o.lateness_s is not None]
    return {
        "sensors": "GroundTruth" if ground_truth else "stock",
        "tasks_total": m["tasks_total"],
        "tasks_reached": m["tasks_reached"],
        "tasks_reached_true": m.get("tasks_reached_true"),
        "pose_error_median_m": m.get("pose_error_median_m"),
        "pose_error_p95_m": m.get("pose_error_p95_m"),
        "max_true_arrival_error_m": m.get("max_true_arrival_error_m"),
        "mean_lateness_s": float(np.mean(late)) if late else 0.0,
        "max_lateness_s": m["max_lateness_s"],
        "pose_sources": m["pose_sources"],
        "wall_s": time.perf_counter() - t0,
    }


def mission_part(seeds: list[int]) -> dict[str, Any]:
    rows = []
    period = 10.0 / 20.0
    for seed in seeds:
        with tempfile.TemporaryDirectory() as tmp:  # through per-UAV .mat files, as the tasking toolbox writes them
            for s in mission_schedules(seed):
                write_schedule(s, Path(tmp) / "schedules", fmt="mat")
            scheds = load_schedules(tmp)
        stock, gt = fly(scheds, seed, False), fly(scheds, seed, True)
        dl = abs(stock["mean_lateness_s"] - gt["mean_lateness_s"])
        met = bool(
            stock["tasks_reached_true"] == stock["tasks_total"]
            and (stock["pose_error_median_m"] or 1e9) <= 0.5
            and dl <= max(0.1 * gt["mean_lateness_s"], period)
            and stock["pose_sources"] == ["filter"]
        )
        rows.append({"seed": seed, "stock": stock, "ground_truth": gt, "lateness_difference_s": dl, "met": met})
    return {"rows": rows, "met": all(r["met"] for r in rows), "time_scale": 10.0, "tick_hz": 20.0}


def main() -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavs", type=int, default=20)
    ap.add_argument("--tick-hz", type=float, default=10.0)
    ap.add_argument("--duration", type=float, default=15.0, help="wall seconds of measurement per mode")
    ap.add_argument(
        "--mode",
        choices=("both", "subprocess", "in-process"),
        default="both",
        help="simulator in a subprocess, in the clients' event loop, or both one after the other",
    )
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "usarsim.json")
    ap.add_argument("--part", choices=("all", "latency", "mission"), default="all")
    ap.add_argument("--seeds", type=int, default=5, help="mission seeds, from 100")
    args = ap.parse_args()
    out: dict[str, Any] = {}
    if args.out.exists():
        try:
            out = json.loads(args.out.read_text())
        except (OSError, ValueError):
            out = {}
    if args.part in ("all", "latency"):
        latency_part(args, out)
    if args.part in ("all", "mission"):
        m = mission_part(list(range(100, 100 + args.seeds)))
        out["mission"] = m
        print("Stock AirRobot sensors vs GroundTruth: 4 UAVs x 3 tasks per seed, time scale 10, 20 Hz (0.5 s period)")
        print(
            f"  {'seed':>4} {'sensors':>11} {'reached':>8} {'pose med m':>10} {'pose p95 m':>10} {'arrival m':>9}"
            f" {'late mean s':>11} {'late max s':>10}"
        )
        for r in m["rows"]:
            for key in ("stock", "ground_truth"):
                x = r[key]
                pm = "-" if x["pose_error_median_m"] is None else f"{x['pose_error_median_m']:.3f}"
                pp = "-" if x["pose_error_p95_m"] is None else f"{x['pose_error_p95_m']:.3f}"
                ar = "-" if x["max_true_arrival_error_m"] is None else f"{x['max_true_arrival_error_m']:.2f}"
                print(
                    f"  {r['seed']:>4} {x['sensors']:>11} {x['tasks_reached_true']}/{x['tasks_total']:<6} {pm:>10}"
                    f" {pp:>10} {ar:>9} {x['mean_lateness_s']:11.2f} {x['max_lateness_s']:10.2f}"
                )
            print(f"       lateness difference {r['lateness_difference_s']:.2f} s; target met: {r['met']}")
        print("  targets: every task reached (true position within 1 m), pose error median <= 0.5 m, mean lateness")
        print(f"  within 10 % of GroundTruth's (or one sensor period); all met: {m['met']}")
    out["met"] = bool(out.get("latency_met", True) and out.get("mission", {}).get("met", True))
    atomic_write_json(args.out, out)
    print(f"  -> {args.out}")
    return out


def latency_part(args: argparse.Namespace, out: dict[str, Any]) -> None:
    modes = ["subprocess", "in-process"] if args.mode == "both" else [args.mode]
    period_ms = 1000.0 / args.tick_hz
    targets = {
        "latency_median_ms": f"<= {period_ms + 10:.0f} (one tick period + 10 ms)",
        "latency_p99_ms": f"<= {2 * period_ms:.0f} (never more than one tick missed)",
        "request_rtt_median_ms": "<= 10",
        "state_rate_hz_per_uav": f">= {0.98 * args.tick_hz:.1f}",
    }
    runs = [measure(args.uavs, args.tick_hz, args.duration, m == "in-process") for m in modes]
    out.update(
        {"runs": runs, "targets": targets, "cpu_count": os.cpu_count(), "latency_met": all(r["met"] for r in runs)}
    )

    def f(v: Any, fmt: str = ".1f") -> str:
        return "-" if v is None else format(v, fmt)

    rows = [
        ("UAVs x tick rate", lambda r: f"{r['uavs']} x {r['tick_hz']:g} Hz", ""),
        ("latency median (ms)", lambda r: f(r["latency_median_ms"]), targets["latency_median_ms"]),
        ("latency p99 (ms)", lambda r: f(r["latency_p99_ms"]), targets["latency_p99_ms"]),
        ("latency max (ms)", lambda r: f(r["latency_max_ms"]), ""),
        ("within one period (%)", lambda r: f(r["latency_within_one_period_percent"]), ""),
        ("latency samples", lambda r: str(r["samples"]), ""),
        (
            "GETCONF round trip median (ms)",
            lambda r: f(r["request_rtt_median_ms"], ".2f"),
            targets["request_rtt_median_ms"],
        ),
        ("GETCONF round trip p99 (ms)", lambda r: f(r["request_rtt_p99_ms"], ".2f"), ""),
        ("state rate per UAV (Hz)", lambda r: f(r["state_rate_hz_per_uav"], ".2f"), targets["state_rate_hz_per_uav"]),
        ("client CPU (% of one core)", lambda r: f(r["client_cpu_percent"]), ""),
        ("server CPU (% of one core)", lambda r: f(r["server_cpu_percent"]), ""),
        ("load average (1 min) before", lambda r: f(r["load_average_1min"][0], ".2f"), ""),
        ("targets met", lambda r: str(r["met"]), ""),
    ]
    print(f"USARSim benchmark: {args.uavs} UAVs at {args.tick_hz:g} Hz on loopback, {args.duration:g} s per mode")
    print(f"  {'':<31} " + " ".join(f"{r['server']:>12}" for r in runs) + "   target")
    for name, get, target in rows:
        print(f"  {name:<31} " + " ".join(f"{get(r):>12}" for r in runs) + f"   {target}")
    print(f"  all latency targets met: {out['latency_met']}")


if __name__ == "__main__":
    main()
