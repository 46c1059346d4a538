"""Benchmark: is the USARSim simulator fair to its clients whatever one client sends?

The simulator runs as ``masc usarsim serve`` (a subprocess, default log level ``info``, its log to a file) and a
well-behaved *probe* client flies a robot and sends ``GETCONF {Type Robot}`` every 20 ms, timing each reply, and
records the gaps between its STA lines (a gap above one tick period is a stall). Meanwhile:

* ``malformed``: one client sends 2,000 malformed lines at once (about 125 KB), then GETSTARTPOSES as an end mark;
* ``startposes``: one client sends 20,000 GETSTARTPOSES at once and reads the replies;
* ``fuzz``: 4 clients send 2,500 random protocol lines each at once (``masc.bridges.usarsim.fuzzlines``,
  seed 101), 10,000 in all.

Figures per scenario: probe reply latency (median, p99, max), longest STA gap, probe replies missing, server
tracebacks (in its log) and whether it still greets a new client. ``--src DIR`` runs the server of another
source tree (e.g. an older commit exported with ``git archive``), for a before/after comparison.

    python benchmarks/usarsim_fuzz.py [--src DIR] [--label after] [--out benchmarks/results/usarsim_fuzz.json]

Target (issue: servers stay fair): 0 tracebacks, every probe request answered, the probe's latency p99 and the
longest STA gap under one second in every scenario.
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

from masc.bridges.usarsim.fuzzlines import random_lines  # noqa: E402
from masc.core.io import atomic_write_json  # noqa: E402


def start_server(src: Path, log_path: Path) -> tuple[subprocess.Popen[str], int, Any]:
    env = {**os.environ, "PYTHONPATH": str(src), "COLUMNS": "120"}
    log = open(log_path, "w")  # noqa: SIM115 - closed by the caller
    proc = subprocess.Popen(
        [sys.executable, "-m", "masc", "usarsim", "serve", "--port", "0", "--tick-hz", "10"],
        stdout=subprocess.PIPE,
        stderr=log,
        text=True,
        env=env,
        stdin=subprocess.DEVNULL,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if "listening on" not in line:
        proc.kill()
        raise SystemExit(f"simulator did not start: {line!r}")
    return proc, int(line.split("127.0.0.1:")[1].split()[0]), log


class Probe:
    def __init__(self) -> None:
        self.rtts: list[float] = []
        self.sta_times: list[float] = []
        self.missing = 0
        self.stop = asyncio.Event()

    async def run(self, port: int) -> None:
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        await reader.readline()
        writer.write(b"INIT {ClassName USARBot.AirRobot} {Name Probe} {Location 0,0,-2}\r\n")
        loop = asyncio.get_running_loop()
        pending: float | None = None
        next_send = loop.time()

        async def reader_task() -> None:
            nonlocal pending
            while True:
                line = await reader.readline()
                if not line:
                    return
                now = loop.time()
                if line.startswith(b"STA"):
                    self.sta_times.append(now)
                elif line.startswith(b"CONF") and pending is not None:
                    self.rtts.append(now - pending)
                    pending = None

        rt = asyncio.create_task(reader_task())
        await asyncio.sleep(0.3)
        while not self.stop.is_set():
            now = loop.time()
            if pending is not None and now - pending > 5.0:
                self.missing += 1
                pending = None
            if pending is None and now >= next_send:
                pending = now
                writer.write(b"GETCONF {Type Robot}\r\n")
                await writer.drain()
                next_send = now + 0.02
            await asyncio.sleep(0.005)
        if pending is not None:
            await asyncio.sleep(1.0)
            if pending is not None:
                self.missing += 1
        rt.cancel()
        writer.close()


async def malformed(port: int) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    await reader.readline()
    line = b"DRIVE {LinearVelocity abc} {Normalized TRUE} {Broken segment "  # 62 bytes with CR LF
    writer.write((line + b"\r\n") * 2000 + b"GETSTARTPOSES\r\n")
    await writer.drain()
    while not (await asyncio.wait_for(reader.readline(), 60.0)).startswith(b"NFO {StartPoses"):
        pass
    writer.close()


async def startposes(port: int) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    await reader.readline()
    writer.write(b"GETSTARTPOSES\r\n" * 20000)
    await writer.drain()
    got = 0
    deadline = time.perf_counter() + 60.0
    while got < 20000 and time.perf_counter() < deadline:
        line = await asyncio.wait_for(reader.readline(), 10.0)
        got += line.startswith(b"NFO {StartPoses")
    writer.close()


FUZZ_RNG = np.random.default_rng(101)
FUZZ_LINES = [random_lines(FUZZ_RNG, 2500) for _ in range(4)]  # made before any timing starts


async def fuzz(port: int) -> None:
    async def one(lines: list[bytes]) -> None:
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        await reader.readline()

        async def drain_replies() -> None:
            while await reader.read(65536):
                pass

        dr = asyncio.create_task(drain_replies())
        blob = b"".join(lines)
        for i in range(0, len(blob), 4096):
            writer.write(blob[i : i + 4096])
            await writer.drain()
        await asyncio.sleep(2.0)
        writer.close()
        dr.cancel()

    await asyncio.gather(*(one(lines) for lines in FUZZ_LINES))


SCENARIOS = {"malformed": malformed, "startposes": startposes, "fuzz": fuzz}


async def scenario(name: str, port: int) -> dict[str, Any]:
    probe = Probe()
    pt = asyncio.create_task(probe.run(port))
    await asyncio.sleep(1.0)
    t0 = time.perf_counter()
    await SCENARIOS[name](port)
    attack_s = time.perf_counter() - t0
    await asyncio.sleep(1.0)
    probe.stop.set()
    await pt
    rtt = np.asarray(probe.rtts) * 1000.0
    gaps = np.diff(np.asarray(probe.sta_times)) if len(probe.sta_times) > 1 else np.zeros(1)
    return {
        "scenario": name,
        "attack_s": attack_s,
        "probe_requests": int(rtt.size + probe.missing),
        "probe_missing": probe.missing,
        "latency_median_ms": float(np.median(rtt)) if rtt.size else None,
        "latency_p99_ms": float(np.percentile(rtt, 99)) if rtt.size else None,
        "latency_max_ms": float(np.max(rtt)) if rtt.size else None,
        "longest_sta_gap_s": float(np.max(gaps)),
    }


async def still_greets(port: int) -> bool:
    try:
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        line = await asyncio.wait_for(reader.readline(), 5.0)
        writer.close()
        return line.startswith(b"NFO {Gametype")
    except (OSError, TimeoutError):
        return False


def main() -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--src", type=Path, default=ROOT / "src", help="source tree of the server to run")
    ap.add_argument("--label", default="after")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "usarsim_fuzz.json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        log_path = Path(tmp) / "server.log"
        proc, port, log = start_server(args.src, log_path)
        try:
            runs = [asyncio.run(scenario(name, port)) for name in SCENARIOS]
            alive = asyncio.run(still_greets(port))
        finally:
            proc.terminate()
            proc.wait(timeout=10)
            log.close()
        text = log_path.read_text(errors="replace")
    tracebacks = text.count("Traceback")
    internal = text.count("internal error")
    ok = (
        tracebacks == 0
        and internal == 0
        and alive
        and all(
            r["probe_missing"] == 0 and (r["latency_p99_ms"] or 1e9) < 1000 and r["longest_sta_gap_s"] < 1.0
            for r in runs
        )
    )
    result = {
        "label": args.label,
        "src": str(args.src),
        "runs": runs,
        "server_tracebacks": tracebacks,
        "server_internal_errors": internal,
        "server_log_lines": text.count("\n"),
        "server_alive_after": alive,
        "fuzz_lines": 10000,
        "met": ok,
        "load_average_1min": os.getloadavg()[0],
    }
    out: dict[str, Any] = {}
    if args.out.exists():
        try:
            out = json.loads(args.out.read_text())
        except (OSError, ValueError):
            out = {}
    out[args.label] = result
    atomic_write_json(args.out, out)
    print(f"USARSim fairness ({args.label}: {args.src}); probe GETCONF every 20 ms at 10 Hz ticks")
    print(
        f"  {'scenario':<11} {'attack s':>8} {'requests':>8} {'missing':>7} {'median ms':>9} {'p99 ms':>8}"
        f" {'max ms':>8} {'STA gap s':>9}"
    )
    for r in runs:
        print(
            f"  {r['scenario']:<11} {r['attack_s']:8.2f} {r['probe_requests']:8d} {r['probe_missing']:7d}"
            f" {r['latency_median_ms'] or float('nan'):9.2f} {r['latency_p99_ms'] or float('nan'):8.1f}"
            f" {r['latency_max_ms'] or float('nan'):8.1f} {r['longest_sta_gap_s']:9.2f}"
        )
    print(
        f"  server tracebacks {tracebacks}, internal errors {internal}, log lines {result['server_log_lines']},"
        f" alive after: {alive}; target met: {ok}   -> {args.out}"
    )
    return result


if __name__ == "__main__":
    main()
