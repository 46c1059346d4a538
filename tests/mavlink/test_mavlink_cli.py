"""``masc mavlink``: bad input is one clear error (exit 2); a small mission flies end to end."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from masc.bridges.mavlink import dialect as d
from masc.runtime.monitor import SAFETY_METRIC_KEYS

TINY = Path(__file__).with_name("tiny_mission.yaml")
SRC = Path(__file__).resolve().parents[2] / "src"
MascCli = Callable[..., subprocess.CompletedProcess[str]]  # the ``masc_cli`` fixture of tests/conftest.py


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["vehicle", "--port", "14999", "--model", "plane"], "--model"),
        (["vehicle", "--port", "70000"], "--port"),
        (["vehicle", "--port", "14999", "--count", "0"], "--count"),
        (["vehicle", "--port", "14999", "--sysid", "250", "--count", "10"], "--sysid"),
        (["vehicle", "--port", "14999", "--home", "95,0,0"], "--home"),
        (["vehicle", "--port", "14999", "--start", "1,2"], "--start"),
        (["vehicle", "--port", "14999", "--speedup", "0"], "--speedup"),
        (["fly", str(TINY), "--connect", "serial:/dev/x:1"], "--connect"),
        (["fly", str(TINY), "--connect", "udp:127.0.0.1:14550"], "2 UAVs"),
        (["fly", str(TINY), "--sysid", "0", "--sysid", "1"], "--sysid"),
        (["fly", "no-such-file.yaml"], "no-such-file.yaml"),
        (
            [
                "fly",
                str(TINY),
                "--connect",
                "udp:127.0.0.1:9",
                "--connect",
                "udp:127.0.0.1:9",
                "--sysid",
                "1",
                "--sysid",
                "2",
            ],
            "no vehicle is ready",
        ),
    ],
)
def test_bad_input_is_one_error(masc_cli: MascCli, tmp_path: Path, args: list[str], needle: str) -> None:
    r = masc_cli("mavlink", *args, "--out", str(tmp_path / "run")) if args[0] == "fly" else masc_cli("mavlink", *args)
    assert r.returncode == 2, r.stdout + r.stderr
    assert needle in r.stderr and "Traceback" not in r.stderr


def test_fly_writes_a_run_folder(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    r = masc_cli("mavlink", "fly", str(TINY), "--out", str(out), "--speedup", "50", timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["tasks_reached"] == m["tasks_total"] == 3
    assert m["max_difference"] < 0.01 and m["uavs_lost"] == 0 and not m["faults"]
    tasks = json.loads((out / "tasks.json").read_text())
    assert all(t["reached"] and t["service_start_s"] >= t["planned_start_s"] - 1e-6 for t in tasks)
    assert {"meta.json", "timeseries.npz", "paths.png"} <= {p.name for p in out.iterdir()}
    # flown through the safety layer: the figures every run reports, for the reference flight too
    for keys in (m, m["reference"]):
        assert SAFETY_METRIC_KEYS <= set(keys)
        assert keys["min_separation_m"] >= 20.0 and keys["geofence_violation_s"] == 0


def test_vehicle_command_serves_and_stops_on_sigterm() -> None:
    env = {**os.environ, "PYTHONPATH": str(SRC)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "masc", "mavlink", "vehicle", "--port", "0", "--count", "2", "--model", "sbiii"],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
    )
    try:
        line = proc.stdout.readline() if proc.stdout else ""
        assert "2 sbiii vehicle(s)" in line
        port = int(line.split("127.0.0.1:")[1].split("..")[0].split(" ")[0])
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.settimeout(0.5)
        enc = d.MAVLink(None, 255, 190)
        sock.sendto(bytes(enc.heartbeat_encode(6, 8, 0, 0, 4).pack(enc)), ("127.0.0.1", port))
        got: set[str] = set()
        end = time.monotonic() + 5.0
        while time.monotonic() < end and "HEARTBEAT" not in got:
            try:
                got |= {m.get_type() for m in d.decode(sock.recv(4096))[0]}
            except TimeoutError:
                pass
        sock.close()
        assert "HEARTBEAT" in got
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            rc = proc.wait(10)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait(5)
    assert rc == 0
