"""Benchmark: the MAVLink bridge with 20 simulated vehicles on loopback.

The vehicles run in a subprocess (``masc mavlink vehicle --count 20``, real time) so that the bridge's CPU is
measured apart from theirs. Three parts:

* **cpu**: the bridge (:class:`masc.bridges.mavlink.world.MavlinkWorld` on :func:`masc.runtime.loop.run_loop`)
  flies 20 copters at a 10 Hz control period with GLOBAL_POSITION_INT, ATTITUDE, VFR_HUD and SYS_STATUS at
  10 Hz each, every agent sending a new guided target each step; the bridge process's CPU time over the wall
  time is its share of one core. Target <= 20 %.
* **latency**: command-to-telemetry latency: a mode change (``MAV_CMD_DO_SET_MODE``, GUIDED <-> LOITER) sent
  to each vehicle in turn at a random phase of its streams (seed 100), timed from the send to the first
  ``HEARTBEAT`` (streamed at 10 Hz here) that shows the new mode; the ``COMMAND_ACK`` round trip (the
  transport and dispatch part) is reported beside it. Target: median <= one control period
  (100 ms).
* **upload**: 100-item missions uploaded to each of the 20 vehicles with 10 % of the datagrams dropped each
  way (seeded loss on the bridge's side), one upload at a time; time from MISSION_COUNT to MISSION_ACK.
  Target <= 1 s. Seeds 100-119 (the retransmission timeout was developed on seeds 0-99).
* **mission**: the 20-UAV tasking mission (:func:`masc.tasking.mission_instances.mission_instance`, 20
  fixed-wing UAVs, 60 requests, 6 obstacles, as ``benchmarks/tasking_mission.py``; seed 100) planned, then its
  schedules flown over MAVLink on 20 simulated vehicles (in-process, ``--speedup``) and in-process from the
  same starting states. Targets: every task reached within its window; metrics within 1 % of the in-process
  flight's.

    python benchmarks/mavlink.py [--part all|cpu|latency|upload|mission] [--vehicles 20] [--duration 15]
                                 [--mission-seed 100] [--speedup 20]

Prints the figures and writes ``benchmarks/results/mavlink.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from masc.bridges.mavlink import dialect as d  # noqa: E402
from masc.bridges.mavlink.frames import Home  # noqa: E402
from masc.bridges.mavlink.link import Endpoint, LossModel, VehicleLink  # noqa: E402
from masc.bridges.mavlink.world import BridgeOptions, GuidedTarget, MavlinkWorld, VehicleState  # noqa: E402
from masc.comms.network import Network, NetworkParams  # noqa: E402
from masc.core.io import atomic_write_json  # noqa: E402
from masc.runtime.loop import run_loop  # noqa: E402

mav = d.mavlink
RESULTS = ROOT / "benchmarks" / "results" / "mavlink.json"
HOME = Home()


def free_port_block(n: int, start: int = 24000) -> int:
    """A first port p such that p..p+n-1 are free for UDP and TCP on 127.0.0.1."""
    for base in range(start, 60000, n + 7):
        socks = []
        try:
            for p in range(base, base + n):
                for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
                    s = socket.socket(socket.AF_INET, kind)
                    socks.append(s)
                    s.bind(("127.0.0.1", p))
            return base
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    raise RuntimeError("no free block of ports")


class Vehicles:
    """``masc mavlink vehicle --count N`` in a subprocess, ended (SIGTERM, then SIGKILL) on exit."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.port = free_port_block(n)
        env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
        args = [
            sys.executable,
            "-m",
            "masc",
            "mavlink",
            "vehicle",
            "--port",
            str(self.port),
            "--count",
            str(n),
            "--model",
            "quad",
            "--airborne",
            "--start",
            "0,0,20",
            "--spacing",
            "15",
            "--log-level",
            "error",
        ]
        self.proc = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline() if self.proc.stdout else ""
        if "vehicle" not in line:
            self.stop()
            raise RuntimeError(f"vehicles did not start: {line} {self.proc.stderr.read() if self.proc.stderr else ''}")

    def cpu_s(self) -> float:
        with open(f"/proc/{self.proc.pid}/stat") as fh:
            fields = fh.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def links(self, loss: list[LossModel | None] | None = None) -> list[VehicleLink]:
        return [
            VehicleLink(Endpoint("udp", "127.0.0.1", self.port + k), k + 1, loss=None if loss is None else loss[k])
            for k in range(self.n)
        ]

    def stop(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(10)


class Circler:
    """Each step, a new guided target on a circle of 30 m around the start (every command is new)."""

    def __init__(self, centre: tuple[float, float, float]) -> None:
        self.c = centre

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Any]) -> tuple[Any, list[Any]]:
        s: VehicleState = own
        a = 0.2 * s.t_s
        return GuidedTarget((self.c[0] + 30 * np.cos(a), self.c[1] + 30 * np.sin(a), 20.0), 5.0), []


def part_cpu(v: Vehicles, duration_s: float, dt: float = 0.1) -> dict[str, Any]:
    world = MavlinkWorld(v.links(), HOME, BridgeOptions(telemetry_hz=10.0))
    try:
        ready = world.prepare()
        world.begin_step(0, 0.0)
        agents = [Circler(world.own(i).xyz_m) for i in range(v.n)]
        net = Network(v.n, NetworkParams(), rng=np.random.default_rng(0))
        world.links.until(lambda: False, 1.0)  # let the streams settle to 10 Hz
        positions_before = sum(lk.tel.positions for lk in world.links.links)
        c0, w0, vc0 = time.process_time(), time.perf_counter(), v.cpu_s()
        res = run_loop(world, agents, net, dt, int(duration_s / dt))
        wall = time.perf_counter() - w0
        cpu = time.process_time() - c0
        vcpu = v.cpu_s() - vc0
        positions = sum(lk.tel.positions for lk in world.links.links) - positions_before
        return {
            "vehicles": v.n,
            "ready": len(ready),
            "steps": res.steps,
            "control_hz": 1 / dt,
            "telemetry_hz": 10.0,
            "wall_s": wall,
            "bridge_cpu_pct_of_core": 100.0 * cpu / wall,
            "vehicles_cpu_pct_of_core": 100.0 * vcpu / wall,
            "positions_per_s": positions / wall,
            "messages_received": sum(lk.received for lk in world.links.links),
            "faults": world.faults(),
        }
    finally:
        world.close()


def part_latency(v: Vehicles, rounds: int = 10, seed: int = 100) -> dict[str, Any]:
    world = MavlinkWorld(v.links(), HOME, BridgeOptions(telemetry_hz=10.0))
    rng = np.random.default_rng(seed)
    lat: list[float] = []
    ack: list[float] = []
    missed = 0
    try:
        world.prepare()
        links = world.links.links
        for lk in links:  # heartbeats at 10 Hz, so that the mode shows within one control period
            lk.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, (mav.MAVLINK_MSG_ID_HEARTBEAT, 100_000))
        world.links.until(lambda: False, 1.0)
        modes = [d.COPTER_MODES["LOITER"], d.COPTER_MODES["GUIDED"]]
        for r in range(rounds):
            want = modes[r % 2]
            for lk in links:
                # at a random phase of the 10 Hz streams (a command sent right after a heartbeat would always
                # wait a whole period for the next one; one sent right before, almost none)
                world.links.until(lambda: False, float(rng.uniform(0.0, 0.1)))
                t0 = time.monotonic()
                lk.acks.pop(mav.MAV_CMD_DO_SET_MODE, None)
                lk.command_long(mav.MAV_CMD_DO_SET_MODE, (mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, want))
                seen = world.links.until(lambda lk=lk, want=want: lk.tel.custom_mode == want, 2.0, slice_s=0.0005)
                if not seen:
                    missed += 1
                    continue
                lat.append((lk.tel.heartbeat_wall_s or t0) - t0)
                a = lk.acks.get(mav.MAV_CMD_DO_SET_MODE)
                if a is not None:
                    ack.append(a[1] - t0)
                world.links.pump(0.0)
    finally:
        world.close()
    la, aa = np.array(lat), np.array(ack)
    return {
        "samples": int(la.size),
        "missed": missed,
        "command_to_telemetry_median_ms": float(np.median(la) * 1e3),
        "command_to_telemetry_p95_ms": float(np.percentile(la, 95) * 1e3),
        "command_ack_median_ms": float(np.median(aa) * 1e3) if aa.size else None,
        "control_period_ms": 100.0,
        "heartbeat_period_ms": 100.0,
    }


def mission(link: VehicleLink, n_items: int) -> list[Any]:
    enc = link.enc
    items = []
    for k in range(n_items):
        lat = round((HOME.lat_deg + 1e-4 * k) * 1e7)
        items.append(enc.mission_item_int_encode(link.sysid, 1, k, 6, 16, 0, 1, 0, 2, 0, 0, lat, 85455940, 20.0))
    return items


def part_upload(v: Vehicles, n_items: int = 100, loss_p: float = 0.1, first_seed: int = 100) -> dict[str, Any]:
    losses: list[LossModel | None] = [LossModel(0.0, np.random.default_rng(first_seed + k)) for k in range(v.n)]
    world = MavlinkWorld(v.links(losses), HOME, BridgeOptions(telemetry_hz=2.0))
    times, resends, results = [], [], []
    try:
        world.prepare()
        for k, lk in enumerate(world.links.links):
            assert lk.loss is not None
            lk.loss.p = loss_p
            t0 = time.perf_counter()
            out = world.upload([mission(lk, n_items) if i == k else None for i in range(v.n)], [k], timeout_s=30.0)
            times.append(time.perf_counter() - t0)
            up = lk.upload
            resends.append(up.resends if up else 0)
            results.append(out[k])
            lk.loss.p = 0.0
    finally:
        world.close()
    t = np.array(times)
    return {
        "items": n_items,
        "loss_prob": loss_p,
        "seeds": [first_seed, first_seed + v.n - 1],
        "uploads": len(times),
        "accepted": sum(r == d.MISSION_ACCEPTED for r in results),
        "upload_median_s": float(np.median(t)),
        "upload_max_s": float(t.max()),
        "retransmissions_mean": float(np.mean(resends)),
        "upload_times_s": [round(float(x), 3) for x in t],
        "retransmissions": resends,
    }


def part_mission(seed: int, speedup: float, n_uav: int = 20) -> dict[str, Any]:
    from masc.bridges.mavlink.fly import (
        MavlinkFlightConfig,
        compare,
        flight_plan,
        fly_in_process,
        fly_mavlink,
        lateness_difference_s,
    )
    from masc.tasking import mission as mission_mod
    from masc.tasking.mission_instances import mission_instance, to_scenario

    inst = mission_instance(n_uav=n_uav, n_req=60, seed=seed, area_m=10_000.0, revisit_fraction=0.3, n_obstacles=6)
    t0 = time.perf_counter()
    plan = flight_plan(mission_mod.run(to_scenario(inst, seed=seed)))
    plan_s = time.perf_counter() - t0
    c0 = time.process_time()
    flown = fly_mavlink(plan, HOME, MavlinkFlightConfig(speedup=speedup))
    cpu = time.process_time() - c0
    ref = fly_in_process(plan, HOME, initial=flown.initial)
    a, b = ref.metrics(1.0), flown.metrics(1.0)
    diff = compare(a, b)
    return {
        "seed": seed,
        "uavs": len(plan.uavs),
        "tasks_total": b["tasks_total"],
        "tasks_reached": b["tasks_reached"],
        "reference_tasks_reached": a["tasks_reached"],
        "max_lateness_s": b["max_lateness_s"],
        "difference": diff,
        "max_difference": max(diff.values()),
        "lateness_difference_s": lateness_difference_s(a, b),
        "mission_duration_s": b["mission_duration_s"],
        "plan_wall_s": plan_s,
        "mavlink_flight_wall_s": b["wall_time_s"],
        "mavlink_flight_cpu_s_with_vehicles": cpu,
        "reference_wall_s": a["wall_time_s"],
        "speedup": speedup,
        "faults": flown.faults,
        "unacked": [r.unacked for r in flown.links if r.unacked],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--part", default="all", choices=["all", "cpu", "latency", "upload", "mission"])
    ap.add_argument("--vehicles", type=int, default=20)
    ap.add_argument("--duration", type=float, default=15.0)
    ap.add_argument("--mission-seed", type=int, default=100)
    ap.add_argument("--upload-seed", type=int, default=100, help="first of the uploads' loss seeds (develop on 0-99)")
    ap.add_argument("--speedup", type=float, default=20.0)
    args = ap.parse_args()
    out: dict[str, Any] = {"benchmark": "mavlink", "cpu_count": os.cpu_count()}
    if RESULTS.exists():  # a part run alone keeps the other parts' last figures
        out = {**json.loads(RESULTS.read_text()), **out}
    v = Vehicles(args.vehicles) if args.part != "mission" else None
    try:
        assert v is not None or args.part == "mission"
        if args.part in ("all", "cpu") and v is not None:
            out["cpu"] = r = part_cpu(v, args.duration)
            print(
                f"cpu: {r['vehicles']} vehicles, {r['control_hz']:.0f} Hz control, 4 streams at 10 Hz: bridge "
                f"{r['bridge_cpu_pct_of_core']:.1f} % of a core (target <= 20 %), vehicles "
                f"{r['vehicles_cpu_pct_of_core']:.1f} %, {r['positions_per_s']:.0f} positions/s"
            )
        if args.part in ("all", "latency") and v is not None:
            out["latency"] = r = part_latency(v)
            print(
                f"latency: command to telemetry median {r['command_to_telemetry_median_ms']:.1f} ms, p95 "
                f"{r['command_to_telemetry_p95_ms']:.1f} ms (target <= 100 ms), COMMAND_ACK median "
                f"{r['command_ack_median_ms']:.2f} ms, {r['samples']} samples, {r['missed']} missed"
            )
        if args.part in ("all", "upload") and v is not None:
            out["upload"] = r = part_upload(v, first_seed=args.upload_seed)
            print(
                f"upload: {r['items']} items at {r['loss_prob']:.0%} loss: median {r['upload_median_s']:.3f} s, "
                f"max {r['upload_max_s']:.3f} s (target <= 1 s), {r['accepted']}/{r['uploads']} accepted, "
                f"{r['retransmissions_mean']:.1f} retransmissions per upload"
            )
        if args.part in ("all", "mission"):
            if v is not None:
                v.stop()
                v = None
            out["mission"] = r = part_mission(args.mission_seed, args.speedup)
            print(
                f"mission: {r['uavs']} UAVs, {r['tasks_reached']}/{r['tasks_total']} tasks reached in their windows "
                f"(in-process {r['reference_tasks_reached']}), max difference {100 * r['max_difference']:.2f} % "
                f"(target <= 1 %), lateness difference {r['lateness_difference_s']:.2f} s, "
                f"{r['mavlink_flight_wall_s']:.0f} s wall for {r['mission_duration_s']:.0f} s"
            )
    finally:
        if v is not None:
            v.stop()
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_json(RESULTS, out)
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
