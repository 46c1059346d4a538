"""``masc usarsim``: the USARSim simulator server and the control program (seed Part III 3.2).

``masc usarsim serve`` runs the protocol-compatible simulator; ``masc usarsim mission SCHEDULE_DIR`` flies the
tasking toolbox's per-UAV schedules against it (or against a real USARSim with ``--host``), shows a live table
and writes a run folder.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
import sys
from pathlib import Path

import typer
from rich.live import Live
from rich.table import Table

from masc.bridges.usarsim.kinematics import AirRobotLimits
from masc.bridges.usarsim.mission import SUMMARY_KEYS, AgentSnapshot, MissionConfig, feasible_end_s, run_mission_async
from masc.bridges.usarsim.schedule import load_schedules
from masc.bridges.usarsim.server import DEFAULT_PORT, ServerConfig, SimulatorServer
from masc.bridges.usarsim.world import MapSpec, load_map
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

app = typer.Typer(help="USARSim bridge: simulator server and UAV control program.", no_args_is_help=True)


def _limits(speed: float, rotation: float) -> AirRobotLimits:
    try:
        return AirRobotLimits(speed, speed, speed, rotation)
    except ValueError as err:
        fail(f"--speed-limit/--rotation-limit: {err}")
        raise


def _map(path: Path | None) -> MapSpec:
    if path is None:
        return MapSpec()
    try:
        return load_map(path)
    except MascError as err:
        fail(err)
        raise


def _check_port(value: int | None) -> None:
    if value is not None and not 0 <= value <= 65535:
        fail(f"--port: must be 0..65535, got {value}")


MAX_TIME_SCALE = 1000.0
"""Simulated seconds per wall-clock second at most (the sensor period and control resolution follow it)."""
TICK_HZ_RANGE = (0.1, 1000.0)
"""STA/SEN messages per wall-clock second: below 0.1 Hz a UAV waits minutes for its state; above 1 kHz the
server spends its time serialising."""


def _check_rates(time_scale: float, tick_hz: float) -> None:
    check_range("--time-scale", time_scale, 0.0, MAX_TIME_SCALE, lo_open=True)
    check_range("--tick-hz", tick_hz, *TICK_HZ_RANGE)


@app.command()
def serve(
    port: int = typer.Option(DEFAULT_PORT, "--port", help="TCP port (0: any free port)"),
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on"),
    time_scale: float = typer.Option(1.0, "--time-scale", help="Simulated seconds per wall-clock second"),
    tick_hz: float = typer.Option(10.0, "--tick-hz", help="STA/SEN messages per wall-clock second"),
    speed_limit: float = typer.Option(
        2.0, "--speed-limit", help="AirRobot maximum speed: scales Normalized DRIVEs (m/s)"
    ),
    rotation_limit: float = typer.Option(
        100.0, "--rotation-limit", help="AirRobot maximum yaw rate: scales Normalized DRIVEs (deg/s)"
    ),
    log_level: str = typer.Option("info", "--log-level", help="debug, info, warning or error"),
    map_file: Path | None = typer.Option(None, "--map", help="Map YAML: terrain, player starts, sensors"),
) -> None:
    """Run the USARSim-compatible simulator (AirRobot kinematics) until interrupted."""
    setup_logging(log_level)
    _check_port(port)
    _check_rates(time_scale, tick_hz)
    check_range("--speed-limit", speed_limit, 0.0, 100.0, lo_open=True)
    check_range("--rotation-limit", rotation_limit, 0.0, 3600.0, lo_open=True)
    cfg = ServerConfig.from_map(
        _map(map_file),
        host=host,
        port=port,
        time_scale=time_scale,
        tick_hz=tick_hz,
        limits=_limits(speed_limit, rotation_limit),
    )

    async def main() -> None:
        server = SimulatorServer(cfg)
        await server.start()
        console.print(
            f"USARSim simulator listening on {host}:{server.port} (time scale {time_scale:g}); Ctrl-C stops",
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
        console.print(f"simulator stopped after {server.sim_time_s:.1f} s of simulated time", highlight=False)

    try:
        asyncio.run(main())
    except KeyboardInterrupt:
        console.print("simulator stopped")
    except MascError as err:
        fail(err)


def _table(rows: list[AgentSnapshot], title: str) -> Table:
    table = Table(
        title=title,
        header_style="bold",
        caption="x East, y North, z up, to go (m); t mission time, late max lateness (s)",
    )
    for col in ("UAV", "phase", "task", "x", "y", "z", "to go", "t", "late", "drops", "note"):
        table.add_column(col, overflow="fold")
    styles = {"failed": "red", "done": "green", "servicing": "cyan", "waiting": "yellow"}
    for r in rows:
        p = r.position_w
        xyz = [f"{v:.1f}" for v in p] if p else ["-", "-", "-"]
        table.add_row(
            r.name,
            f"[{styles.get(r.phase, 'white')}]{r.phase}[/]",
            f"{min(r.task_index + 1, r.n_tasks)}/{r.n_tasks}",
            *xyz,
            "-" if r.distance_m is None else f"{r.distance_m:.1f}",
            "-" if r.mission_time_s is None else f"{r.mission_time_s:.1f}",
            f"{r.max_lateness_s:.1f}",
            str(r.disconnects),
            r.note[:60],
        )
    return table


@app.command()
def mission(
    schedule_dir: Path = typer.Argument(..., help="schedules/ folder, or a tasking run folder holding it"),
    host: str | None = typer.Option(None, "--host", help="USARSim server (default: start the simulator here)"),
    port: int | None = typer.Option(None, "--port", help=f"Server port (default {DEFAULT_PORT} with --host)"),
    out: Path = typer.Option(Path("runs/usarsim"), "--out", "-o", help="Run folder to write"),
    time_scale: float = typer.Option(1.0, "--time-scale", help="Simulated s per wall s of the in-process simulator"),
    tick_hz: float = typer.Option(10.0, "--tick-hz", help="Sensor rate of the in-process simulator (wall Hz)"),
    speed_limit: float = typer.Option(
        2.0, "--speed-limit", help="Controller's own command limit, linear/lateral/vertical (m/s)"
    ),
    rotation_limit: float = typer.Option(100.0, "--rotation-limit", help="Controller's own yaw-rate limit (deg/s)"),
    tolerance: float = typer.Option(1.0, "--tolerance", help="Arrival error under which a task is reached (m)"),
    safety_radius: float = typer.Option(
        20.0, "--safety-radius", help="Ra: UAVs closer than this are a loss of separation, counted (m)"
    ),
    reconnects: int = typer.Option(3, "--reconnects", help="Reconnections a UAV may make after a lost connection"),
    animate: bool = typer.Option(False, "--animate", help="Also write mission.gif"),
    log_level: str = typer.Option("warning", "--log-level", help="debug, info, warning or error"),
    map_file: Path | None = typer.Option(None, "--map", help="Map YAML of the in-process simulator"),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Fly the per-UAV schedules over the USARSim protocol and write a run folder (the seed's start.bat)."""
    setup_logging(log_level)
    _check_port(port)
    _check_rates(time_scale, tick_hz)
    check_range("--tolerance", tolerance, 0.0, 1000.0, lo_open=True)
    check_range("--safety-radius", safety_radius, 0.0, 1000.0, lo_open=True)
    check_range("--reconnects", reconnects, 0, 100)
    check_range("--speed-limit", speed_limit, 0.0, 100.0, lo_open=True)
    check_range("--rotation-limit", rotation_limit, 0.0, 3600.0, lo_open=True)
    limits = _limits(speed_limit, rotation_limit)
    from masc.sim.runfolder import resolve_output

    try:
        out_final = resolve_output(out, force)  # refuse before flying, not after
    except MascError as err:
        fail(err)
    try:
        schedules = load_schedules(schedule_dir)
    except MascError as err:
        fail(err)
    for s in schedules:
        if s.nom_vel_m_s > limits.linear_m_s + 1e-9:
            logging.getLogger("masc").warning(
                "UAV%d: the schedule assumes %.2f m/s but the AirRobot limit is %.2f m/s; expect lateness",
                s.agent_id,
                s.nom_vel_m_s,
                limits.linear_m_s,
            )
    cfg = MissionConfig(
        host=host,
        port=port if port is not None else (DEFAULT_PORT if host else 0),
        time_scale=time_scale,
        tick_hz=tick_hz,
        limits=limits,
        tolerance_m=tolerance,
        reconnect_attempts=max(0, reconnects),
        map_spec=_map(map_file),
        safety_radius_m=safety_radius,
    )
    end = max((feasible_end_s(s, limits.linear_m_s) for s in schedules), default=0.0)
    where = f"{host}:{cfg.port}" if host else "the in-process simulator"
    err_console.print(
        f"{len(schedules)} UAVs, mission of about {end:.0f} s simulated "
        f"(~{end / time_scale:.0f} s wall at time scale {time_scale:g}) on {where}",
        highlight=False,
    )
    if host is None and time_scale / tick_hz > 2.0:
        err_console.print(
            f"note: the sensor period is {time_scale / tick_hz:g} s of simulated time; arrivals and "
            "lateness are resolved to it (raise --tick-hz for finer control)",
            highlight=False,
        )
    title = f"USARSim mission ({len(schedules)} UAVs)"
    live = Live(
        _table([], title), console=console, refresh_per_second=4, transient=False, auto_refresh=console.is_terminal
    )
    try:
        with interruptible(out), live if console.is_terminal else contextlib.nullcontext():

            def on_snapshot(rows: list[AgentSnapshot]) -> None:
                if console.is_terminal:
                    live.update(_table(rows, title))
                snapshot_rows[:] = rows

            snapshot_rows: list[AgentSnapshot] = []
            result = asyncio.run(run_mission_async(schedules, cfg, on_snapshot))
        if not console.is_terminal:
            console.print(_table(snapshot_rows, title))
    except MascError as err:
        fail(err)
        return
    if all(a.phase == "failed" for a in result.agents) and result.agents and not any(a.t_s.size for a in result.agents):
        fail(f"no UAV could fly on {where}: {result.agents[0].failure}")
    from masc.bridges.usarsim.report import write_run_folder

    try:
        with interruptible(out):
            folder, metrics = write_run_folder(
                result, out_final, animate=animate, server=where, source=str(schedule_dir)
            )
    except MascError as err:
        fail(err)
        return
    console.print(
        metrics_table(
            f"USARSim mission: {folder}",
            metrics,
            SUMMARY_KEYS,
        )
    )
