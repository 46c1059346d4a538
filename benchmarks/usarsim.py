"""Benchmark: 20 UAVs at 10 Hz on loopback against the USARSim simulator.

Each UAV has its own TCP connection. A probe controller reacts to a GroundTruth by sending a DRIVE with a new,
distinct LinearVelocity and waits for the first GroundTruth whose displacement shows that velocity; the wall time
between the two is the command-to-state latency. Because the simulator applies a set-point at its next tick, a
controller that reacts to each state sees about one tick period (100 ms at 10 Hz) by construction; the transport
and dispatch part is measured separately as the round trip of a GETCONF request to its CONF reply.
The simulator runs in a subprocess (``masc usarsim serve``) so that its CPU is measured apart from the 20
clients, then in the clients' own event loop (as ``masc usarsim mission`` runs it).

    python benchmarks/usarsim.py [--uavs 20] [--tick-hz 10] [--duration 15] [--mode both|subprocess|in-process]

Prints the figures and writes ``benchmarks/results/usarsim.json``.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from masc.bridges.usarsim.client import ClientConfig, UsarClient  # noqa: E402
from masc.bridges.usarsim.protocol import Conf, Drive, GetConf, GroundTruth, Init  # noqa: E402
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer  # noqa: E402
from masc.core.io import atomic_write_json  # noqa: E402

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
                        await c.send(GetConf("GroundTruth"))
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


def _start_server_process(tick_hz: float) -> tuple[subprocess.Popen[str], int]:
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
            async with SimulatorServer(ServerConfig(port=0, tick_hz=tick_hz)) as srv:
                return await _clients(srv.port, uavs, duration_s)

        cpu0, wall0 = time.process_time(), time.perf_counter()
        latencies, rtts, counts = asyncio.run(both())
        wall = time.perf_counter() - wall0
    else:
        proc, port = _start_server_process(tick_hz)
        try:
            s_cpu0 = _proc_cpu_s(proc.pid)
            cpu0, wall0 = time.process_time(), time.perf_counter()
            latencies, rtts, counts = asyncio.run(_clients(port, uavs, duration_s))
            wall = time.perf_counter() - wall0
            server_cpu_s = _proc_cpu_s(proc.pid) - s_cpu0
        finally:
            proc.terminate()
            proc.wait(timeout=10)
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
    args = ap.parse_args()
    modes = ["subprocess", "in-process"] if args.mode == "both" else [args.mode]
    period_ms = 1000.0 / args.tick_hz
    targets = {
        "latency_median_ms": f"<= {period_ms + 10:.0f} (one tick period + 10 ms)",
        "latency_p99_ms": f"<= {2 * period_ms:.0f} (never more than one tick missed)",
        "request_rtt_median_ms": "<= 10",
        "state_rate_hz_per_uav": f">= {0.98 * args.tick_hz:.1f}",
    }
    runs = [measure(args.uavs, args.tick_hz, args.duration, m == "in-process") for m in modes]
    out = {"runs": runs, "targets": targets, "cpu_count": os.cpu_count(), "met": all(r["met"] for r in runs)}
    atomic_write_json(args.out, out)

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
    print(f"  all targets met: {out['met']}   -> {args.out}")
    return out


if __name__ == "__main__":
    main()
