"""End-to-end missions over real TCP (accelerated simulated time): schedules -> controllers -> simulator."""

from __future__ import annotations

import asyncio
import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from usarsim_fixtures import make_schedules, write_run_folder

from masc.bridges.usarsim.mission import MissionConfig, MissionResult, feasible_end_s, run_mission_async
from masc.bridges.usarsim.schedule import Schedule
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer

SRC = Path(__file__).resolve().parents[2] / "src"
MascCli = Callable[..., subprocess.CompletedProcess[str]]  # the ``masc_cli`` fixture of tests/conftest.py
FAST = {"time_scale": 50.0, "tick_hz": 20.0}


def _fly_against(
    server_cfg: ServerConfig, schedules: list[Schedule], fault: Any = None, **mission_kw: Any
) -> MissionResult:
    async def main() -> MissionResult:
        async with SimulatorServer(server_cfg) as srv:
            cfg = MissionConfig(host="127.0.0.1", port=srv.port, time_scale=server_cfg.time_scale, **mission_kw)
            fault_task = asyncio.create_task(fault(srv)) if fault else None
            try:
                return await asyncio.wait_for(run_mission_async(schedules, cfg), 60.0)
            finally:
                if fault_task is not None:
                    fault_task.cancel()

    return asyncio.run(main())


def _reached_in_window_from_trajectory(t: np.ndarray, xyz: np.ndarray, s: Schedule, tol: float) -> list[bool]:
    """Independent check on the flown samples: at the task within ``tol`` at some time of its service window."""
    out = []
    for k in range(s.n_tasks):
        d = np.linalg.norm(xyz - s.task_xyz_m[k], axis=1)
        inside = (t >= s.window_start_s[k]) & (t <= s.window_end_s[k] + s.durations_s[k])
        out.append(bool(np.any(d[inside] <= tol)))
    return out


def test_cli_mission_from_mat_schedules_reaches_every_task_in_its_window(masc_cli: MascCli, tmp_path: Path) -> None:
    scheds = make_schedules(3, 3, seed=2)
    write_run_folder(tmp_path / "tasking-run", scheds, fmt="mat")
    out = tmp_path / "mission"
    r = masc_cli(
        "usarsim",
        "mission",
        str(tmp_path / "tasking-run"),
        "--time-scale",
        "50",
        "--tick-hz",
        "20",
        "--out",
        str(out),
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["tasks_total"] == 9 and metrics["tasks_reached"] == 9
    # on time (0 s) unless an overloaded machine makes a DRIVE miss a tick: at most one sensor period (2.5 s)
    assert metrics["max_lateness_s"] <= 2.5
    assert metrics["max_arrival_error_m"] < 0.5 and metrics["uavs_failed"] == 0
    for name in ("paths.png", "altitude.png", "lateness.png", "timeseries.npz", "tasks.json", "meta.json"):
        assert (out / name).stat().st_size > 0, name
    ts = np.load(out / "timeseries.npz")
    for s in scheds:
        t, xyz = ts[f"uav{s.agent_id}_t_s"], ts[f"uav{s.agent_id}_xyz_m"]
        assert xyz.shape == (t.size, 3) and t.size > 20
        assert all(_reached_in_window_from_trajectory(t, xyz, s, tol=1.0))
        assert np.all(xyz[:, 2] >= -1e-9)  # never below ground in the world frame (z up)
        step = np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.maximum(np.diff(t), 1e-9)
        assert np.max(step) <= 2.0 * np.sqrt(3) + 1e-6  # within the limits (each axis <= 2 m/s)
    tasks = json.loads((out / "tasks.json").read_text())
    assert len(tasks) == 9 and all(row["reached"] for row in tasks)
    assert "UAV1" in r.stdout and "tasks_reached" in r.stdout


def test_lateness_is_reported_when_the_plan_assumes_more_than_the_limit() -> None:
    scheds = make_schedules(1, 2, seed=3, nom_vel_m_s=4.0, slack_s=0.0)
    res = _fly_against(ServerConfig(host="127.0.0.1", port=0, **FAST), scheds)
    s = scheds[0]
    first = res.agents[0].outcomes[0]
    expect = s.avail_s + float(np.linalg.norm(s.task_xyz_m[0] - s.start_xyz_m)) / 2.0 - s.start_times_s[0]
    assert first.lateness_s is not None and first.lateness_s > 1.0
    assert first.lateness_s == pytest.approx(expect, abs=2 * 2.5 + 0.1)  # within two sensor periods
    assert res.metrics()["max_lateness_s"] >= first.lateness_s
    assert feasible_end_s(s, 2.0) > s.end_time_s


def test_server_dropping_a_connection_mid_mission_reconnects_and_carries_on() -> None:
    scheds = make_schedules(3, 2, seed=5)

    async def drop(srv: SimulatorServer) -> None:
        while srv.sim_time_s < 30.0:
            await asyncio.sleep(0.02)
        assert srv.drop_robot("UAV2")

    res = _fly_against(ServerConfig(host="127.0.0.1", port=0, **FAST), scheds, fault=drop)
    m = res.metrics()
    assert m["disconnects"] == 1 and m["uavs_failed"] == 0
    assert m["tasks_reached"] == m["tasks_total"] == 6
    uav2 = next(a for a in res.agents if a.name == "UAV2")
    assert uav2.disconnects == 1 and uav2.phase == "done"
    # the robot came back where it was: no jump in the flown track
    jumps = np.linalg.norm(np.diff(uav2.xyz_w, axis=0), axis=1)
    assert np.max(jumps) <= 2.0 * 2.5 * np.sqrt(3) + 1e-6


def test_a_uav_that_cannot_reconnect_fails_and_the_others_finish() -> None:
    scheds = make_schedules(3, 2, seed=5)

    async def drop(srv: SimulatorServer) -> None:
        while srv.sim_time_s < 20.0:
            await asyncio.sleep(0.02)
        srv.drop_robot("UAV3")

    res = _fly_against(ServerConfig(host="127.0.0.1", port=0, **FAST), scheds, fault=drop, reconnect_attempts=0)
    by_name = {a.name: a for a in res.agents}
    assert by_name["UAV3"].phase == "failed" and "connection lost" in by_name["UAV3"].failure
    for name in ("UAV1", "UAV2"):
        assert by_name[name].phase == "done"
        assert all(o.reached(1.0) for o in by_name[name].outcomes)
    assert res.metrics()["uavs_failed"] == 1


def test_garbage_lines_mid_mission_are_skipped() -> None:
    scheds = make_schedules(2, 2, seed=6)

    async def garbage(srv: SimulatorServer) -> None:
        while srv.sim_time_s < 15.0:
            await asyncio.sleep(0.02)
        srv.inject_raw("UAV1", b"SEN {Type GroundTruth} {Location x,y}\r\n}}}{{{\r\n" + b"\x00\xff" * 40000 + b"\n")

    res = _fly_against(ServerConfig(host="127.0.0.1", port=0, **FAST), scheds, fault=garbage)
    m = res.metrics()
    assert m["malformed_lines"] >= 3 and m["tasks_reached"] == m["tasks_total"]


def test_cli_bad_inputs_exit_2_without_traceback(masc_cli: MascCli, tmp_path: Path) -> None:
    r = masc_cli("usarsim", "mission", str(tmp_path / "nowhere"))
    assert r.returncode == 2 and "schedule folder not found" in r.stderr and "Traceback" not in r.stderr
    bad = tmp_path / "bad" / "schedules"
    bad.mkdir(parents=True)
    (bad / "uav_1.mat").write_bytes(b"garbage")
    r = masc_cli("usarsim", "mission", str(tmp_path / "bad"))
    assert r.returncode == 2 and "uav_1.mat" in r.stderr and "Traceback" not in r.stderr
    d = make_schedules(1, 2)[0].to_dict()
    d["window_end_s"] = [1.0]
    (bad / "uav_1.mat").unlink()
    (bad / "uav_1.json").write_text(json.dumps(d))
    r = masc_cli("usarsim", "mission", str(tmp_path / "bad"))
    assert r.returncode == 2 and "window_end_s" in r.stderr and "Traceback" not in r.stderr
    good = write_run_folder(tmp_path / "good", make_schedules(1, 1))
    r = masc_cli("usarsim", "mission", str(good), "--time-scale", "0")
    assert r.returncode == 2 and "--time-scale" in r.stderr
    r = masc_cli("usarsim", "serve", "--port", "70000")
    assert r.returncode == 2 and "--port" in r.stderr and "Traceback" not in r.stderr
    bad_map = tmp_path / "map.yaml"
    bad_map.write_text("terrain: {cell_m: 10, heights_m: [[0, 1], [2]]}\nsensors: {gps_satellites: 40}\n")
    for cmd in (("serve", "--port", "0"), ("mission", str(good))):
        r = masc_cli("usarsim", *cmd, "--map", str(bad_map))
        assert r.returncode == 2 and "Traceback" not in r.stderr
        assert "map.yaml" in r.stderr and "heights_m" in r.stderr and "gps_satellites" in r.stderr
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    r = masc_cli("usarsim", "mission", str(good), "--host", "127.0.0.1", "--port", str(port), timeout=60)
    assert r.returncode == 2 and "cannot connect" in r.stderr and "Traceback" not in r.stderr


def test_cli_serve_speaks_the_protocol(tmp_path: Path) -> None:
    import os

    env = {**os.environ, "PYTHONPATH": str(SRC)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "masc", "usarsim", "serve", "--port", "0", "--time-scale", "20"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        assert "listening on 127.0.0.1:" in line, line
        port = int(line.split("127.0.0.1:")[1].split()[0])

        async def talk() -> tuple[bytes, bytes]:
            reader, writer = await asyncio.open_connection("127.0.0.1", port)
            nfo = await asyncio.wait_for(reader.readline(), 5)
            writer.write(b"INIT {ClassName USARBot.AirRobot} {Name UAV1} {Location 0,0,-2}\r\n")
            await writer.drain()
            sta = await asyncio.wait_for(reader.readline(), 5)
            writer.close()
            return nfo, sta

        nfo, sta = asyncio.run(talk())
        assert nfo.startswith(b"NFO {Gametype") and sta.startswith(b"STA {Time ")
    finally:
        proc.terminate()
        out, _ = proc.communicate(timeout=10)
    assert proc.returncode == 0 and "simulator stopped" in out  # SIGTERM: a clean shutdown


def test_mission_over_the_shipped_hilly_map_with_stock_sensors(tmp_path: Path) -> None:
    """The stock AirRobot (no GroundTruth) over terrain: the filter flies every task; its pose is scored by truth."""
    from masc.bridges.usarsim.world import load_map, shipped_map_path

    spec = load_map(shipped_map_path())
    assert not spec.sensors.ground_truth and spec.terrain.heights_m != [[0.0]]
    scheds = make_schedules(2, 2, seed=5)
    res = _fly_against(ServerConfig.from_map(spec, host="127.0.0.1", port=0, time_scale=10.0, tick_hz=20.0), scheds)
    m = res.metrics()
    assert m["pose_sources"] == ["filter"]
    assert m["tasks_reached"] == m["tasks_total"] == 4


def test_ground_truth_is_used_only_when_present_and_allowed() -> None:
    from masc.bridges.usarsim.world import SensorSpec

    scheds = make_schedules(1, 1, seed=6)
    cfg = ServerConfig(host="127.0.0.1", port=0, sensors=SensorSpec(ground_truth=True), **FAST)
    assert _fly_against(cfg, scheds).metrics()["pose_sources"] == ["ground truth"]
    assert _fly_against(cfg, scheds, use_ground_truth=False).metrics()["pose_sources"] == ["filter"]


def test_example_runs_headless(tmp_path: Path) -> None:
    import importlib.util

    path = SRC.parent / "examples" / "usarsim_basic.py"
    spec = importlib.util.spec_from_file_location("usarsim_basic", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    m = mod.run(out=tmp_path / "basic", time_scale=50.0)
    assert m["tasks_reached"] == m["tasks_total"] == 4
    assert (tmp_path / "basic" / "paths.png").exists()


def test_tasking_run_folder_end_to_end(masc_cli: MascCli, tmp_path: Path) -> None:
    """tasking scenario -> per-UAV .mat -> masc usarsim mission (runs where the tasking toolbox is installed)."""
    pytest.importorskip("masc.tasking.toolbox")
    r = masc_cli("tasking", "run", "--out", str(tmp_path / "tasking"), timeout=300)
    assert r.returncode == 0, r.stderr
    assert list((tmp_path / "tasking" / "schedules").glob("uav_*.mat"))
    out = tmp_path / "mission"
    r = masc_cli(
        "usarsim",
        "mission",
        str(tmp_path / "tasking"),
        "--time-scale",
        "100",
        "--tick-hz",
        "20",
        "--out",
        str(out),
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["tasks_total"] > 0 and m["tasks_reached"] == m["tasks_total"] and m["uavs_failed"] == 0
