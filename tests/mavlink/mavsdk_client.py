"""MAVSDK-Python as an independent ground station: ``python mavsdk_client.py PORT TAKEOFF_M DN_1,DN_2,...``.

Connects over UDP to a vehicle on 127.0.0.1:PORT, arms, takes off, uploads a mission of waypoints DN_k metres
North of the take-off point, flies it, downloads it again and reads telemetry; prints one JSON object of what
it saw. Every wait is bounded; the test that runs this script bounds the whole process too.
"""

from __future__ import annotations

import json
import math
import sys
import time

from mavsdk import ComponentType, Configuration, Mavsdk
from mavsdk.plugins.action.action import Action
from mavsdk.plugins.mission.mission import Mission, MissionItem, MissionPlan
from mavsdk.plugins.telemetry.telemetry import Telemetry

M_PER_DEG_LAT = 111_200.0


def wait_for(pred, timeout_s: float, period_s: float = 0.05) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(period_s)
    return False


def main() -> None:
    port, takeoff_m = int(sys.argv[1]), float(sys.argv[2])
    north = [float(v) for v in sys.argv[3].split(",")]
    out: dict = {}
    sdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    try:
        out["connection"] = int(sdk.add_any_connection(f"udpout://127.0.0.1:{port}"))
        system = sdk.first_autopilot(10.0)
        out["found"] = system is not None
        if system is None:
            return
        out["autopilot"] = int(system.autopilot_type())
        tel, act, mis = Telemetry(system), Action(system), Mission(system)
        tel.set_rate_position(10.0)
        out["home_known"] = wait_for(lambda: math.isfinite(tel.position().latitude_deg), 5.0)
        p0 = tel.position()
        out["start"] = [p0.latitude_deg, p0.longitude_deg, p0.relative_altitude_m]
        act.arm()
        out["armed"] = wait_for(tel.armed, 5.0)
        act.set_takeoff_altitude(takeoff_m)
        act.takeoff()
        out["took_off"] = wait_for(lambda: tel.position().relative_altitude_m > takeoff_m - 1.0, 30.0)
        out["in_air"] = bool(tel.in_air())
        p = tel.position()
        items = [
            MissionItem(p.latitude_deg + dn / M_PER_DEG_LAT, p.longitude_deg, takeoff_m, 6.0, True,
                        acceptance_radius_m=2.0)
            for dn in north
        ]  # fmt: skip
        out["waypoints"] = [[i.latitude_deg, i.longitude_deg, takeoff_m] for i in items]
        mis.upload_mission(MissionPlan(items))
        out["downloaded"] = [
            [i.latitude_deg, i.longitude_deg, i.relative_altitude_m] for i in mis.download_mission().mission_items
        ]
        mis.start_mission()
        out["mode_in_mission"] = int(tel.flight_mode()) if wait_for(lambda: int(tel.flight_mode()) == 4, 5.0) else None
        out["finished"] = wait_for(mis.is_mission_finished, 60.0, 0.1)
        prog = mis.mission_progress()
        out["progress"] = [prog.current, prog.total]
        wait_for(lambda: False, 2.0)  # settle on the last waypoint
        p = tel.position()
        out["end"] = [p.latitude_deg, p.longitude_deg, p.relative_altitude_m]
        e = tel.attitude_euler()
        out["attitude_deg"] = [e.roll_deg, e.pitch_deg, e.yaw_deg]
        b = tel.battery()
        out["battery"] = [b.voltage_v, b.remaining_percent]
        v = tel.velocity_ned()
        out["velocity_ned"] = [v.north_m_s, v.east_m_s, v.down_m_s]
        out["health_gps"] = bool(tel.health().is_global_position_ok)
    except Exception as err:  # report what failed; the test prints it
        out["error"] = f"{type(err).__name__}: {err}"
    finally:
        print(json.dumps(out), flush=True)
        sdk.destroy()


if __name__ == "__main__":
    main()
