"""A simulator server speaking the USARSim protocol as the UDK server does, with AirRobot kinematics and sensors.

Semantics follow the UDK server's UnrealScript sources point by point (``docs/usarsim.md`` has the table):

* TCP (default port 3000), at most ``max_connections`` (64, ``DefaultUSAR.ini``); a connection over the cap is
  told why (``ERR {Reason ...}``) and closed. On accept: ``NFO {Gametype ..} {Level ..} {TimeLimit ..}``.
* Lines are read with :mod:`masc.bridges.usarsim.udk` (the UDK parser and number rules; it never fails).
  ``INIT`` and ``GETSTARTPOSES`` work at any time; ``DRIVE``, ``GETCONF``, ``GETGEO`` and ``MISPKG`` only once the
  connection has a robot (before INIT UDK ignores them). Unknown commands are ignored.
* ``INIT``: ``{Start name}`` (exact tag) wins over ``{Location}``/``{Rotation}``; an unknown start spawns at the
  origin. Only ``USARBot.AirRobot`` is simulated; a second INIT on one connection is ignored with a warning.
* ``GETCONF {Type Robot}`` -> ``CONF {Name AirRobot}``; ``GETGEO {Type Robot}`` -> ``GEO {Name AirRobot}``;
  ``{Type MisPkg}`` -> ``CONF {Type MisPkg}`` / ``GEO {Type MisPkg}``; ``{Type Sensor}`` or ``{Type Gripper}``
  -> an empty line (UDK matches no item of type "Sensor"); the type is case-sensitive; others get no reply.
* ``DRIVE`` per :func:`masc.bridges.usarsim.kinematics.apply_drive` (raw SI values are not clamped; values
  beyond the AirRobot's maxima are applied and logged as a warning).
* Every tick each robot moves and sends ``STA {Time t} {Battery b}`` and the SEN lines of its sensors that are
  due (:mod:`masc.bridges.usarsim.sensors`).

Fairness: each connection may have at most ``max_lines_per_tick`` lines handled per tick; past that its reader
waits for the next tick (TCP holds the rest), so one client flooding the server cannot delay the others.
Warnings about one connection's bad lines are rate-limited (``log_burst`` per ``log_window_s``, then a count).

Time: ticks come at ``tick_hz`` per wall second; each advances simulated time by ``time_scale / tick_hz``
seconds. A late tick restarts the schedule instead of bursting, so simulated time never jumps.

The server is silent: it logs through :mod:`logging` (logger ``masc.bridges.usarsim.server``).
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import math
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from masc.bridges.usarsim import kinematics as kin
from masc.bridges.usarsim.protocol import (
    MAX_LINE_BYTES,
    GameInfo,
    LineBuffer,
    Message,
    StartPose,
    StartPoses,
    Status,
    TypedMessage,
    encode,
)
from masc.bridges.usarsim.sensors import SensorSuite
from masc.bridges.usarsim.udk import parse_udk, udk_command, udk_float, udk_vector
from masc.bridges.usarsim.world import HeightField, MapSpec, SensorSpec, TerrainSpec, start_poses
from masc.core.errors import DeviceError

log = logging.getLogger(__name__)

DEFAULT_PORT = 3000


@dataclass(frozen=True)
class ServerConfig:
    """Settings of the simulator server.

    Attributes
    ----------
    host, port : listen address (port 0 picks a free one)
    time_scale : simulated seconds per wall-clock second (> 0)
    tick_hz : ticks per wall-clock second
    limits : the AirRobot's maxima (scale normalized DRIVE values; raw values beyond them are warned about)
    start_poses : the map's player starts (RightHand frame)
    sensors : the sensors of each robot (stock AirRobot by default: no GroundTruth)
    terrain : ground height field (world frame); None: flat ground at ``floor_z_m``
    max_connections : further connections are told why and closed
    max_line_bytes : longer lines are dropped
    floor_z_m : flat ground level (z down) without a terrain; None disables the ground
    max_lines_per_tick : lines of one connection handled per tick (fairness)
    log_burst, log_window_s : at most ``log_burst`` warnings per connection per window, then a count
    seed : seeds each robot's sensor noise (with its spawn order)
    """

    host: str = "127.0.0.1"
    port: int = DEFAULT_PORT
    time_scale: float = 1.0
    tick_hz: float = 10.0
    limits: kin.AirRobotLimits = field(default_factory=kin.AirRobotLimits)
    start_poses: tuple[StartPose, ...] = (
        StartPose("PlayerStart_0", (0.0, 0.0, -1.0), (0.0, 0.0, 0.0)),
        StartPose("PlayerStart_1", (2.0, 0.0, -1.0), (0.0, 0.0, 0.0)),
    )
    sensors: SensorSpec = field(default_factory=SensorSpec)
    terrain: TerrainSpec | None = None
    max_connections: int = 64
    max_line_bytes: int = MAX_LINE_BYTES
    floor_z_m: float | None = 0.0
    battery: float = 99999.0
    level: str = "MASC-Sim"
    max_write_buffer_bytes: int = 1 << 20
    max_lines_per_tick: int = 200
    log_burst: int = 5
    log_window_s: float = 10.0
    seed: int = 0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.time_scale) and self.time_scale > 0):
            raise ValueError(f"time_scale must be > 0, got {self.time_scale!r}")
        if not (math.isfinite(self.tick_hz) and self.tick_hz > 0):
            raise ValueError(f"tick_hz must be > 0, got {self.tick_hz!r}")
        if self.max_lines_per_tick < 1:
            raise ValueError(f"max_lines_per_tick must be >= 1, got {self.max_lines_per_tick!r}")

    @classmethod
    def from_map(cls, spec: MapSpec, **kw: object) -> ServerConfig:
        """Settings with the level, starts, terrain and sensors of a map file."""
        return cls(level=spec.level, start_poses=start_poses(spec), terrain=spec.terrain, sensors=spec.sensors, **kw)  # type: ignore[arg-type]

    @property
    def dt_s(self) -> float:
        """Simulated seconds per tick."""
        return self.time_scale / self.tick_hz


@dataclass
class Robot:
    """A robot bound to one connection."""

    name: str
    class_name: str
    state: kin.RobotState
    sensors: SensorSuite
    setpoint: kin.SetPoint = field(default_factory=kin.SetPoint)
    camera_tilt_rad: float = 0.0
    drives: int = 0
    history: deque[tuple[float, tuple[float, float, float]]] = field(default_factory=lambda: deque(maxlen=256))

    def location_at(self, t_s: float) -> tuple[float, float, float]:
        """The true location at the tick of simulated time ``t_s`` (the nearest kept; for scoring a controller)."""
        if not self.history:
            return self.state.location
        return min(self.history, key=lambda h: abs(h[0] - t_s))[1]


class _RateLimitedLog:
    """At most ``burst`` warnings per ``window_s``; the rest are counted and reported once the window ends."""

    def __init__(self, burst: int, window_s: float) -> None:
        self.burst, self.window_s = burst, window_s
        self.start = time.monotonic()
        self.count = 0
        self.suppressed = 0

    def warning(self, fmt: str, *args: object) -> None:
        now = time.monotonic()
        if now - self.start > self.window_s:
            if self.suppressed:
                log.warning(
                    "%s: %d more warnings suppressed in %.0f s", args[0] if args else "", self.suppressed, self.window_s
                )
            self.start, self.count, self.suppressed = now, 0, 0
        if self.count < self.burst:
            self.count += 1
            log.warning(fmt, *args)
        else:
            self.suppressed += 1


class _Connection:
    def __init__(self, server: SimulatorServer, reader: asyncio.StreamReader, writer: asyncio.StreamWriter):
        self.server = server
        self.reader = reader
        self.writer = writer
        self.robot: Robot | None = None
        peer = writer.get_extra_info("peername")
        self.peer = f"{peer[0]}:{peer[1]}" if isinstance(peer, tuple) else str(peer)
        self.buffer = LineBuffer(server.config.max_line_bytes)
        self.throttled = False
        self.budget = server.config.max_lines_per_tick
        self.lines = 0
        self.warnings = _RateLimitedLog(server.config.log_burst, server.config.log_window_s)
        self.act_warned = False

    @property
    def label(self) -> str:
        return f"{self.peer} ({self.robot.name})" if self.robot else self.peer

    def send(self, msg: TypedMessage | Message) -> None:
        self.send_raw(encode(msg))

    def send_raw(self, data: bytes) -> None:
        if self.writer.is_closing():
            return
        if self.writer.transport.get_write_buffer_size() > self.server.config.max_write_buffer_bytes:
            if not self.throttled:
                log.warning("client %s does not read; dropping its messages", self.label)
            self.throttled = True
            return
        self.throttled = False
        self.writer.write(data)

    def close(self) -> None:
        if not self.writer.is_closing():
            self.writer.close()


class SimulatorServer:
    """The simulator. ``await start()``, ``await stop()``; or ``async with SimulatorServer(cfg) as srv``."""

    def __init__(self, config: ServerConfig | None = None) -> None:
        self.config = config or ServerConfig()
        self.sim_time_s = 0.0
        self.ticks = 0
        self.late_ticks = 0
        self.internal_errors = 0
        self.refused = 0
        self.spawned = 0
        self.connections: list[_Connection] = []
        self.height = HeightField(self.config.terrain) if self.config.terrain is not None else None
        self._server: asyncio.Server | None = None
        self._tick_task: asyncio.Task[None] | None = None
        self._handlers: set[asyncio.Task[None]] = set()
        self._tick_event = asyncio.Event()
        self.port: int = self.config.port

    # ---------------------------------------------------------------------------------------------- lifecycle
    async def start(self) -> SimulatorServer:
        """Bind and start ticking; ``port`` holds the bound port afterwards.

        Raises
        ------
        DeviceError
            The address cannot be bound (in use, not permitted).
        """
        try:
            self._server = await asyncio.start_server(
                self._handle, self.config.host, self.config.port, limit=self.config.max_line_bytes * 2
            )
        except OSError as err:
            where = f"{self.config.host}:{self.config.port}"
            raise DeviceError(f"cannot listen on {where}: {err.strerror or err}") from None
        sock = self._server.sockets[0]
        self.port = int(sock.getsockname()[1])
        self._tick_task = asyncio.create_task(self._tick_loop(), name="usarsim-ticks")
        log.info(
            "USARSim simulator listening on %s:%d (time scale %g, %g Hz)",
            self.config.host,
            self.port,
            self.config.time_scale,
            self.config.tick_hz,
        )
        return self

    async def stop(self) -> None:
        """Close every connection and the listening socket; cancel the tick loop."""
        if self._tick_task is not None:
            self._tick_task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._tick_task
            self._tick_task = None
        if self._server is not None:
            self._server.close()
        for c in list(self.connections):
            c.close()
        for t in list(self._handlers):
            t.cancel()
        if self._handlers:
            await asyncio.gather(*self._handlers, return_exceptions=True)
        if self._server is not None:
            with contextlib.suppress(Exception):
                await asyncio.wait_for(self._server.wait_closed(), 2.0)
            self._server = None

    async def __aenter__(self) -> SimulatorServer:
        return await self.start()

    async def __aexit__(self, *exc: object) -> None:
        await self.stop()

    async def serve_forever(self) -> None:
        if self._server is None:
            await self.start()
        assert self._tick_task is not None
        await self._tick_task

    # ---------------------------------------------------------------------------------------------- inspection
    @property
    def robots(self) -> dict[str, Robot]:
        return {c.robot.name: c.robot for c in self.connections if c.robot is not None}

    def drop_robot(self, name: str) -> bool:
        """Close the connection of robot ``name`` (fault injection); True if it existed."""
        for c in self.connections:
            if c.robot is not None and c.robot.name == name:
                log.info("dropping connection of %s", c.label)
                c.close()
                return True
        return False

    def inject_raw(self, name: str, data: bytes) -> bool:
        """Send raw bytes to robot ``name`` (fault injection: garbage lines); True if it existed."""
        for c in self.connections:
            if c.robot is not None and c.robot.name == name and not c.writer.is_closing():
                c.writer.write(data)
                return True
        return False

    # ---------------------------------------------------------------------------------------------- connections
    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        task = asyncio.current_task()
        if task is not None:
            self._handlers.add(task)
        conn = _Connection(self, reader, writer)
        try:
            if len(self.connections) >= self.config.max_connections:
                self.refused += 1
                if self.refused <= self.config.log_burst or self.refused % 100 == 0:
                    log.warning(
                        "refusing %s: %d connections already (%d refused)",
                        conn.peer,
                        len(self.connections),
                        self.refused,
                    )
                reason = (
                    f"connection refused: the server's limit of {self.config.max_connections} connections is reached"
                )
                conn.send(Message("ERR", (("Reason", reason),)))
                with contextlib.suppress(Exception):
                    await asyncio.wait_for(writer.drain(), 1.0)
                conn.close()
                return
            self.connections.append(conn)
            log.info("connection from %s", conn.peer)
            conn.send(GameInfo(level=self.config.level))
            while True:
                data = await reader.read(65536)
                if not data:
                    break
                for line in conn.buffer.feed(data):
                    if conn.budget <= 0:  # this connection's share of the tick is used: wait for the next one
                        await self._tick_event.wait()
                    conn.budget -= 1
                    conn.lines += 1
                    if conn.lines % 32 == 0:
                        await asyncio.sleep(0)  # let the other connections' lines interleave
                    if line is None:
                        conn.warnings.warning(
                            "%s: oversized line (> %d bytes) dropped", conn.label, self.config.max_line_bytes
                        )
                        continue
                    self._dispatch(conn, line)
        except (ConnectionError, OSError) as err:
            log.info("%s: connection error: %s", conn.label, err)
        except asyncio.CancelledError:
            pass
        finally:
            if conn in self.connections:
                self.connections.remove(conn)
            if conn.robot is not None:
                log.info("robot %s destroyed (connection closed)", conn.robot.name)
            conn.close()
            if task is not None:
                self._handlers.discard(task)

    def _dispatch(self, conn: _Connection, line: str) -> None:
        try:
            self._process(conn, line)
        except Exception as err:  # a bug must never take the server or another client down
            self.internal_errors += 1
            log.error("%s: internal error on a line (ignored): %r", conn.label, err)
            log.debug("internal error detail", exc_info=True)

    def _process(self, conn: _Connection, line: str) -> None:
        msg, warnings = parse_udk(line)
        cmd = udk_command(msg)
        for w in warnings:
            conn.warnings.warning("%s: %s: %s", conn.label, cmd[:20] or "line", w)
        if cmd == "INIT":
            self._init(conn, msg)
        elif cmd == "GETSTARTPOSES":
            conn.send(StartPoses(self.config.start_poses))
        elif conn.robot is None:
            if cmd in ("DRIVE", "GETCONF", "GETGEO", "MISPKG"):
                log.debug("%s: %s before INIT ignored (as UDK does)", conn.label, cmd)
        elif cmd == "DRIVE":
            self._drive(conn, conn.robot, msg)
        elif cmd in ("GETCONF", "GETGEO"):
            self._get_conf_geo(conn, cmd, msg)
        elif cmd == "MISPKG":
            self._mispkg(conn, conn.robot, msg)
        elif cmd == "ACT":
            if not conn.act_warned:
                conn.act_warned = True
                conn.warnings.warning(
                    "%s: ACT is not a UDK command (UDK ignores it); applied here; UDK moves the "
                    "camera with MISPKG {Name cam} {Link 1} {Value v} {Order 0}",
                    conn.label,
                )
            value = self._number(conn, msg, "Value") or 0.0
            conn.robot.camera_tilt_rad = max(-math.pi / 2, min(0.0, value))

    def _number(self, conn: _Connection, msg: Message, key: str) -> float | None:
        raw = msg.get(key)
        if raw is None or raw == "":
            return None
        x, w = udk_float(raw)
        if w:
            conn.warnings.warning("%s: %s {%s}: %s", conn.label, udk_command(msg), key, w)
        return x

    def _vector(self, conn: _Connection, msg: Message, key: str) -> tuple[float, float, float]:
        v, ws = udk_vector(msg.get(key) or "")
        for w in ws:
            conn.warnings.warning("%s: INIT {%s}: %s", conn.label, key, w)
        return v

    def _init(self, conn: _Connection, msg: Message) -> None:
        if conn.robot is not None:
            conn.warnings.warning("%s: second INIT on one connection ignored", conn.label)
            return
        class_name = msg.get("ClassName") or ""
        if "airrobot" not in class_name.lower():
            conn.warnings.warning(
                "%s: INIT of class %r ignored (this simulator has only USARBot.AirRobot)", conn.label, class_name
            )
            return
        start = msg.get("Start") or ""
        if start:
            pose = next((p for p in self.config.start_poses if p.name == start), None)
            if pose is None:
                conn.warnings.warning(
                    "%s: INIT at unknown start %r: spawned at the origin, as UDK does", conn.label, start
                )
                loc, rot = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
            else:
                loc, rot = pose.location, pose.rotation
        else:
            loc, rot = self._vector(conn, msg, "Location"), self._vector(conn, msg, "Rotation")
        if self.height is not None:
            ground = self.height.floor_z_usar(loc[0], loc[1])
            if loc[2] > ground + 1e-9:
                conn.warnings.warning(
                    "%s: INIT below the terrain (z %.2f, ground %.2f): spawned on the ground; its AltitudeSensor "
                    "counts from there",
                    conn.label,
                    loc[2],
                    ground,
                )
                loc = (loc[0], loc[1], ground)
        name = msg.get("Name") or f"Robot{self.spawned}"
        rng = np.random.default_rng([self.config.seed, self.spawned])
        self.spawned += 1
        conn.robot = Robot(
            name=name,
            class_name=class_name,
            state=kin.RobotState(loc[0], loc[1], loc[2], yaw_rad=rot[2]),
            sensors=SensorSuite(self.config.sensors, loc, rng, t0_s=self.sim_time_s),
        )
        log.info("%s: %s spawned at %.2f,%.2f,%.2f", conn.peer, name, *loc)

    def _drive(self, conn: _Connection, robot: Robot, msg: Message) -> None:
        def num(key: str) -> float | None:
            return self._number(conn, msg, key)

        cmd = kin.DriveCommand(
            altitude_velocity=num("AltitudeVelocity"),
            linear_velocity=num("LinearVelocity"),
            lateral_velocity=num("LateralVelocity"),
            rotational_velocity=num("RotationalVelocity"),
            pitch_angle=num("PitchAngle"),
            roll_angle=num("RollAngle"),
            spin1=num("Spin1"),
            spin2=num("Spin2"),
            normalized=(msg.get("Normalized") or "") == "true",
        )
        if (msg.get("Normalized") or "").lower() == "true" and not cmd.normalized:
            conn.warnings.warning(
                "%s: DRIVE {Normalized %s} is not 'true' (case-sensitive): values taken as SI",
                conn.label,
                msg.get("Normalized"),
            )
        robot.setpoint = kin.apply_drive(robot.setpoint, cmd, self.config.limits)
        robot.drives += 1
        if not cmd.normalized:
            self._warn_beyond_limits(conn, robot.setpoint)

    def _warn_beyond_limits(self, conn: _Connection, sp: kin.SetPoint) -> None:
        lim = self.config.limits
        over = [
            f"{name} {abs(v):g} > {m:g}"
            for name, v, m in (
                ("linear", sp.linear_m_s, lim.linear_m_s),
                ("lateral", sp.lateral_m_s, lim.lateral_m_s),
                ("altitude", sp.altitude_m_s, lim.altitude_m_s),
                ("rotation deg/s", math.degrees(sp.rotation_rad_s), lim.rotation_deg_s + 1e-6),
            )
            if abs(v) > m + 1e-9
        ]
        if over:
            conn.warnings.warning(
                "%s: DRIVE beyond the AirRobot's maxima (%s): applied unclamped, as UDK does",
                conn.label,
                ", ".join(over),
            )

    def _get_conf_geo(self, conn: _Connection, cmd: str, msg: Message) -> None:
        head = "CONF" if cmd == "GETCONF" else "GEO"
        kind = msg.get("Type") or ""
        if kind == "Robot":
            conn.send(Message(head, (("Name", "AirRobot"),)))
        elif kind == "MisPkg":
            conn.send(Message(head, (("Type", "MisPkg"),)))
        elif kind in ("Sensor", "Gripper"):
            conn.send_raw(b"\r\n")  # UDK finds no item of that type and sends an empty line
        else:
            log.debug("%s: %s of type %r: no reply (as UDK)", conn.label, cmd, kind)

    def _mispkg(self, conn: _Connection, robot: Robot, msg: Message) -> None:
        if (msg.get("Name") or "").lower() != "cam":
            log.debug("%s: MISPKG for an unknown package ignored", conn.label)
            return
        segs = [(k.upper(), v) for k, v in msg.segments]
        for i in range(len(segs) - 2):
            if segs[i][0] == "LINK" and segs[i + 1][0] == "VALUE" and segs[i + 2][0] == "ORDER":
                value, w = udk_float(segs[i + 1][1])
                if w:
                    conn.warnings.warning("%s: MISPKG {Value}: %s", conn.label, w)
                robot.camera_tilt_rad = max(-math.pi / 2, min(0.0, value))

    # ---------------------------------------------------------------------------------------------- time
    def tick(self) -> None:
        """One tick: advance simulated time, move every robot, send its STA and due SEN lines."""
        dt = self.config.dt_s
        self.sim_time_s += dt
        self.ticks += 1
        t = self.sim_time_s
        floor: kin.FloorFn | float | None = (
            self.height.floor_z_usar if self.height is not None else self.config.floor_z_m
        )
        for conn in list(self.connections):
            conn.budget = self.config.max_lines_per_tick
            robot = conn.robot
            if robot is None:
                continue
            robot.state = kin.step(robot.state, robot.setpoint, dt, floor)
            robot.history.append((t, robot.state.location))
            conn.send(Status(t, self.config.battery))
            vel = np.asarray(kin.world_velocity(robot.state, robot.setpoint))
            for m in robot.sensors.readings(t, robot.state.location, robot.state.orientation, vel):
                conn.send(m)
        event, self._tick_event = self._tick_event, asyncio.Event()
        event.set()

    async def _tick_loop(self) -> None:
        period = 1.0 / self.config.tick_hz
        next_at = time.perf_counter() + period
        while True:
            delay = next_at - time.perf_counter()
            if delay > 0:
                await asyncio.sleep(delay)
            self.tick()
            next_at += period
            behind = time.perf_counter() - next_at
            if behind > 0.5 * period:  # late (an overloaded machine): restart the schedule rather than burst
                self.late_ticks += 1
                log.debug("simulator tick %.3f s late; not catching up", behind)
                next_at = time.perf_counter() + period
