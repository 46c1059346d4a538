"""``masc mavlink``: simulated MAVLink vehicles, and flying a scenario's plan on MAVLink vehicles.

``masc mavlink vehicle --port P [--count N] [--model sbiii|quad]`` runs N simulated vehicles (ArduPilot
dialect) on ports P..P+N-1, UDP and TCP; ``masc mavlink fly SCENARIO --connect udp:127.0.0.1:P ...`` flies the
scenario's plan over one connection per UAV.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import signal
import sys
from pathlib import Path

import typer

from masc.bridges.mavlink.autopilot import AutopilotConfig
from masc.bridges.mavlink.dialect import MODEL_KINDS
from masc.bridges.mavlink.frames import parse_home
from masc.bridges.mavlink.link import parse_endpoint
from masc.bridges.mavlink.server import ServerConfig, VehicleServer, VehicleSpec
from masc.cli.common import (
    FORCE_HELP,
    check_range,
    console,
    err_console,
    fail,
    interruptible,
    metrics_table,
    setup_logging,
)
from masc.core.errors import MascError

app = typer.Typer(
    help="MAVLink bridge: simulated ArduPilot vehicles and flying plans over MAVLink.", no_args_is_help=True
)


def _triple(name: str, text: str) -> tuple[float, float, float]:
    parts = text.split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) and abs(v) <= 1e6 for v in values):
        fail(f"{name}: must be three numbers X,Y,Z (m, |v| <= 1e6), got {text!r}")
    return values  # type: ignore[return-value]


@app.command()
def vehicle(
    port: int = typer.Option(..., "--port", help="UDP and TCP port of the first vehicle (0: any free port)"),
    count: int = typer.Option(1, "--count", help="Vehicles, on ports PORT..PORT+COUNT-1"),
    model: str = typer.Option("quad", "--model", help="quad (flies as ArduCopter) or sbiii (fixed wing, ArduPlane)"),
    sysid: int = typer.Option(1, "--sysid", help="System id of the first vehicle (then +1 each)"),
    home: str = typer.Option("47.397742,8.545594,488", "--home", help="Home LAT,LON,ALT (deg, deg, m MSL)"),
    start: str = typer.Option("0,0,0", "--start", help="First vehicle's start X,Y,Z (m East, North, up of home)"),
    spacing: float = typer.Option(10.0, "--spacing", help="East spacing of the vehicles' starts (m)"),
    heading: float = typer.Option(0.0, "--heading", help="Start heading (deg clockwise from North)"),
    airborne: bool = typer.Option(False, "--airborne", help="Start flying (armed, GUIDED) instead of on the ground"),
    speedup: float = typer.Option(1.0, "--speedup", help="Simulated seconds per wall-clock second"),
    tick_hz: float = typer.Option(50.0, "--tick-hz", help="Simulation steps per wall-clock second"),
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on"),
    log_level: str = typer.Option("info", "--log-level", help="debug, info, warning or error"),
) -> None:
    """Run simulated MAVLink vehicles (ArduPilot dialect) until interrupted."""
    setup_logging(log_level)
    if model not in MODEL_KINDS:
        fail(f"--model: must be one of {', '.join(MODEL_KINDS)}, got {model!r}")
    check_range("--count", count, 1, 254)
    check_range("--sysid", sysid, 1, 254)
    if sysid + count - 1 > 254:
        fail(f"--sysid/--count: system ids {sysid}..{sysid + count - 1} go past 254")
    check_range("--port", port, 0, 65535)
    if port and port + count - 1 > 65535:
        fail(f"--port/--count: ports {port}..{port + count - 1} go past 65535")
    check_range("--speedup", speedup, 0.0, 1000.0, lo_open=True)
    check_range("--tick-hz", tick_hz, 1.0, 1000.0)
    check_range("--spacing", spacing, -1e5, 1e5)
    check_range("--heading", heading, -360.0, 360.0)
    try:
        home_point = parse_home(home)
    except ValueError as err:
        fail(f"--home: {err}")
        raise
    x0, y0, z0 = _triple("--start", start)
    specs = [
        VehicleSpec(
            sysid + k,
            port + k if port else 0,
            AutopilotConfig(
                model=model,
                start_xyz_m=(x0 + spacing * k, y0, z0 if not airborne else max(z0, 10.0)),
                start_yaw_rad=math.radians(heading),
                airborne=airborne,
            ),
        )
        for k in range(count)
    ]
    cfg = ServerConfig(host=host, home=home_point, tick_hz=tick_hz, speedup=speedup)

    async def main() -> None:
        server = VehicleServer(specs, cfg)
        await server.start()
        ports = server.ports
        where = f"{host}:{ports[0]}" if count == 1 else f"{host}:{ports[0]}..{ports[-1]}"
        console.print(
            f"{count} {model} vehicle(s), system id(s) {sysid}..{sysid + count - 1}, on {where} (UDP and TCP); "
            "Ctrl-C stops",
            highlight=False,
        )
        sys.stdout.flush()
        stop = asyncio.Event()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGINT, signal.SIGTERM):
            with contextlib.suppress(NotImplementedError, RuntimeError):
                loop.add_signal_handler(sig, stop.set)
        try:
            await stop.wait()
        finally:
            await server.stop()
        st = server.stats()
        console.print(
            f"stopped: {st['datagrams']} datagrams in, {st['bad_datagrams']} undecodable, "
            f"faults {st['faults'] or 'none'}",
            highlight=False,
        )

    try:
        asyncio.run(main())
    except KeyboardInterrupt:
        console.print("vehicles stopped")
    except MascError as err:
        fail(err)


SUMMARY_KEYS = (
    "tasks_reached",
    "tasks_total",
    "max_lateness_s",
    "path_length_m",
    "uavs_lost",
    "min_separation_m",
    "separation_violations",
    "geofence_violation_s",
    "max_difference",
    "lateness_difference_s",
    "mission_duration_s",
    "wall_time_s",
)


@app.command()
def fly(
    scenario: Path = typer.Argument(..., help="A tasking scenario with requests (e.g. tasking-mission.yaml)"),
    connect: list[str] = typer.Option(
        [], "--connect", help="udp:HOST:PORT, udpin:HOST:PORT or tcp:HOST:PORT, one per UAV in the scenario's order"
    ),
    sysid: list[int] = typer.Option([], "--sysid", help="System id of each connection (default: the UAV ids)"),
    out: Path = typer.Option(Path("runs/mavlink"), "--out", "-o", help="Run folder to write"),
    home: str = typer.Option("47.397742,8.545594,488", "--home", help="Home LAT,LON,ALT of the scenario's origin"),
    speedup: float = typer.Option(50.0, "--speedup", help="Speed-up of the in-process simulated vehicles"),
    dt: float = typer.Option(1.0, "--dt", help="Control period (s of vehicle time)"),
    telemetry_hz: float = typer.Option(
        2.0, "--telemetry-hz", help="Rate asked for each telemetry stream (vehicle time)"
    ),
    link_timeout: float = typer.Option(
        3.0, "--link-timeout", help="Seconds without a heartbeat that count as link loss"
    ),
    reference: bool = typer.Option(True, "--reference/--no-reference", help="Also fly in-process and compare"),
    log_level: str = typer.Option("warning", "--log-level", help="debug, info, warning or error"),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Fly a tasking mission's per-UAV schedules over MAVLink (simulated vehicles here without --connect)."""
    setup_logging(log_level)
    check_range("--speedup", speedup, 0.0, 1000.0, lo_open=True)
    check_range("--dt", dt, 0.05, 10.0)
    check_range("--telemetry-hz", telemetry_hz, 0.1, 100.0)
    check_range("--link-timeout", link_timeout, 0.2, 600.0)
    try:
        home_point = parse_home(home)
        endpoints = [parse_endpoint(c) for c in connect]
    except ValueError as err:
        fail(f"--home/--connect: {err}")
        raise
    from masc.scenario.base import load_scenario_file
    from masc.scenario.tasking import TaskingScenario
    from masc.sim.runfolder import resolve_output

    try:
        out_final = resolve_output(out, force)
        sc = load_scenario_file(scenario, TaskingScenario)
    except MascError as err:
        fail(err)
        raise
    if not sc.requests:
        fail(f"{scenario}: has no requests: a tasking mission scenario (with requests) is needed")
    from masc.bridges.mavlink.fly import FlightSafety, MavlinkFlightConfig, flight_plan, fly_in_process, fly_mavlink
    from masc.bridges.mavlink.report import write_run_folder
    from masc.bridges.mavlink.world import BridgeOptions
    from masc.tasking import mission
    from masc.tasking.flight import fence_of

    err_console.print(f"planning {scenario} ...", highlight=False)
    plan = flight_plan(mission.run(sc))
    n = len(plan.uavs)
    if endpoints and len(endpoints) != n:
        fail(f"--connect: the scenario has {n} UAVs, got {len(endpoints)} connections")
    if sysid and len(sysid) != n:
        fail(f"--sysid: the scenario has {n} UAVs, got {len(sysid)} system ids")
    ids = list(sysid) if sysid else [u.uav_id for u in plan.uavs]
    bad_ids = [s for s in ids if not 1 <= s <= 254]
    if bad_ids or len(set(ids)) != len(ids):
        fail(f"--sysid: system ids must be distinct and within 1..254, got {ids}")
    where = ", ".join(str(e) for e in endpoints) if endpoints else f"{n} simulated vehicles (speed-up {speedup:g})"
    err_console.print(
        f"{n} UAVs, {sum(len(u.tasks) for u in plan.uavs)} tasks, {plan.horizon_s:.0f} s, on {where}", highlight=False
    )
    safety = FlightSafety(sc.safety.params(), fence_of(sc.world, sc.safety.fence_buffer_m))
    cfg = MavlinkFlightConfig(
        dt_s=dt,
        speedup=speedup,
        options=BridgeOptions(telemetry_hz=telemetry_hz, link_timeout_s=link_timeout),
        safety=safety,
    )
    try:
        with interruptible(out):
            with err_console.status("flying over MAVLink ...") as status:

                def on_step(k: int, t: float, _world: object) -> None:
                    if k % 20 == 0:
                        status.update(f"flying over MAVLink: t = {t:.0f} of {plan.horizon_s:.0f} s")

                flown = fly_mavlink(plan, home_point, cfg, endpoints or None, ids, on_step)
            if reference:
                err_console.print("flying the in-process reference ...", highlight=False)
            ref = fly_in_process(plan, home_point, dt, flown.initial, safety) if reference else None
            folder, metrics = write_run_folder(
                out_final,
                plan,
                flown,
                ref,
                dt,
                [str(e) for e in endpoints] or ["in-process"],
                str(scenario),
                sc.safety.radius_m,
            )
    except MascError as err:
        fail(err)
        return
    console.print(metrics_table(f"MAVLink mission: {folder}", metrics, SUMMARY_KEYS))
    if metrics["faults"]:
        err_console.print(f"link faults: {metrics['faults']}", highlight=False)
