"""The simulated vehicles checked by a client nobody here wrote: MAVSDK (its own C++ MAVLink stack).

The vehicle runs in this process (on a background event loop); MAVSDK runs in a child process with a bounded
time, so a hang or a crash of the client can neither hang nor take down the test run.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mavsdk")

from masc.bridges.mavlink import dialect as d  # noqa: E402
from masc.bridges.mavlink.autopilot import AutopilotConfig  # noqa: E402
from masc.bridges.mavlink.server import BackgroundVehicles, ServerConfig, VehicleSpec  # noqa: E402

CLIENT = Path(__file__).with_name("mavsdk_client.py")
M_PER_DEG_LAT = 111_200.0


def fly_with_mavsdk(
    model: str, speedup: float, takeoff_m: float, north_m: list[float]
) -> tuple[dict, BackgroundVehicles]:
    bg = BackgroundVehicles([VehicleSpec(1, 0, AutopilotConfig(model=model))], ServerConfig(speedup=speedup))
    with bg:
        proc = subprocess.run(
            [sys.executable, str(CLIENT), str(bg.ports[0]), str(takeoff_m), ",".join(str(v) for v in north_m)],
            capture_output=True,
            text=True,
            timeout=150,
            stdin=subprocess.DEVNULL,
        )
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    assert lines, f"MAVSDK client printed no result (rc {proc.returncode}): {proc.stderr[-2000:]}"
    return json.loads(lines[-1]), bg


def test_mavsdk_flies_a_quad_mission() -> None:
    out, bg = fly_with_mavsdk("quad", 4.0, 10.0, [20.0, 40.0, 60.0])
    assert "error" not in out, out
    assert out["found"] and out["autopilot"] == 2  # MAVSDK's Autopilot.ARDUPILOT
    assert out["home_known"] and out["armed"] and out["took_off"] and out["in_air"]
    assert out["mode_in_mission"] == 4  # FlightMode.MISSION: MAVSDK read AUTO from the heartbeat
    assert out["finished"] and out["progress"] == [3, 3]
    # the mission came back as it went up (1e-7 deg is 1.1 cm)
    for up, down in zip(out["waypoints"], out["downloaded"], strict=True):
        assert abs(up[0] - down[0]) < 2e-7 and abs(up[1] - down[1]) < 2e-7 and down[2] == pytest.approx(10.0)
    last = out["waypoints"][-1]
    end = out["end"]
    assert abs(end[0] - last[0]) * M_PER_DEG_LAT < 2.5 and end[2] == pytest.approx(10.0, abs=0.5)
    assert out["battery"][0] == pytest.approx(12.6, abs=0.01) and out["health_gps"]
    assert all(math.isfinite(v) for v in out["attitude_deg"] + out["velocity_ned"])
    v = bg.server.vehicles[0]
    # MAVSDK asked for 10 Hz positions through MAV_CMD_SET_MESSAGE_INTERVAL, and the vehicle took it
    assert v.intervals_s[d.mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT] == pytest.approx(0.1)
    assert v.ap.mode_name == "AUTO" and v.ap.complete
    assert [it.command for it in v.ap.mission].count(d.mavlink.MAV_CMD_NAV_WAYPOINT) == 3
    assert not v.faults, v.faults


def test_mavsdk_flies_a_fixed_wing_mission() -> None:
    out, bg = fly_with_mavsdk("sbiii", 10.0, 40.0, [500.0, 1000.0])
    assert "error" not in out, out
    assert out["armed"] and out["took_off"] and out["mode_in_mission"] == 4
    assert out["finished"] and out["progress"] == [2, 2]
    v = bg.server.vehicles[0]
    assert v.ap.is_plane and v.ap.mode_name == "AUTO"
    # a plane circles its last waypoint: within about its loiter radius of it
    last = out["waypoints"][-1]
    dist = math.hypot((out["end"][0] - last[0]) * M_PER_DEG_LAT, (out["end"][1] - last[1]) * M_PER_DEG_LAT * 0.677)
    assert dist < 1.6 * v.ap.loiter_radius_m()
    assert out["attitude_deg"][0] != 0.0 or out["velocity_ned"] != [0.0, 0.0, 0.0]
