"""A simulator server speaking the USARSim protocol, with AirRobot kinematics (for tests, demos, benchmarks).

Semantics (those of USARSim for UDK, see :mod:`masc.bridges.usarsim.protocol`):

* TCP (default port 3000), at most ``max_connections`` (64); on accept the server sends
  ``NFO {Gametype ..} {Level ..} {TimeLimit ..}``.
* One connection is one robot: ``INIT`` binds a robot (``USARBot.AirRobot``) at ``Location``/``Rotation`` or at a
  ``Start`` pose; a second INIT on the same connection is ignored; closing the connection destroys the robot.
* ``GETSTARTPOSES`` -> ``NFO {StartPoses n} {...}``; ``GETCONF {Type Robot}`` -> ``CONF {Type AerialVehicle} ...``
  (this simulator's limits), ``GETCONF {Type GroundTruth}`` -> ``CONF {Type GroundTruth} {Name GndTruth}
  {ScanInterval dt}``; ``DRIVE`` per :func:`masc.bridges.usarsim.kinematics.apply_drive`; ``ACT`` tilts the camera.
* Every tick the robots move and each sends ``STA {Time t} {Battery b}`` and
  ``SEN {Time t} {Type GroundTruth} {Name GndTruth} {Location ..} {Orientation ..}``.
* Unknown commands are ignored without reply; malformed and oversized lines are logged and dropped.

Time: ticks come at ``tick_hz`` per wall-clock second (10 Hz); each advances simulated time by
``time_scale / tick_hz`` seconds, so with ``time_scale`` 1 the sensors run at 10 Hz of simulated time and with
``time_scale`` 20 a 3000 s schedule flies in 150 s. ``Time`` fields report simulated time. A tick that comes late
(more than half a period, on an overloaded machine) restarts the schedule instead of bursting to catch up, so
simulated time advances by exactly ``dt`` per tick and may fall behind the wall clock, never jump.

The server is silent: it logs through :mod:`logging` (logger ``masc.bridges.usarsim.server``).
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import math
import time
from dataclasses import dataclass, field

from masc.bridges.usarsim import kinematics as kin
from masc.bridges.usarsim.protocol import (
    MAX_LINE_BYTES,
    Act,
    Conf,
    Drive,
    GameInfo,
    GetConf,
    GetStartPoses,
    GroundTruth,
    Init,
    LineBuffer,
    Message,
    StartPose,
    StartPoses,
    Status,
    TypedMessage,
    encode,
    fmt_float,
    parse,
)
from masc.core.errors import DeviceError, ProtocolError

log = logging.getLogger(__name__)

DEFAULT_PORT = 3000


@dataclass(frozen=True)
class ServerConfig:
    """Settings of the simulator server.

    Attributes
    ----------
    host, port : listen address (port 0 picks a free one)
    time_scale : simulated seconds per wall-clock second (> 0)
    tick_hz : ticks per wall-clock second (STA and SEN GroundTruth of every robot each tick)
    limits : AirRobot set-point limits
    start_poses : the map's player starts (RightHand frame)
    max_connections : further connections are closed at once
    max_line_bytes : longer lines are dropped
    floor_z_m : ground level (z down): robots never go below it; None disables
    battery : value reported in STA
    max_write_buffer_bytes : a client that does not read is sent nothing more until its buffer drains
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
    max_connections: int = 64
    max_line_bytes: int = MAX_LINE_BYTES
    floor_z_m: float | None = 0.0
    battery: float = 99999.0
    level: str = "MASC-Sim"
    max_write_buffer_bytes: int = 1 << 20

    def __post_init__(self) -> None:
        if not (math.isfinite(self.time_scale) and self.time_scale > 0):
            raise ValueError(f"time_scale must be > 0, got {self.time_scale!r}")
        if not (math.isfinite(self.tick_hz) and self.tick_hz > 0):
            raise ValueError(f"tick_hz must be > 0, got {self.tick_hz!r}")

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
    setpoint: kin.SetPoint = field(default_factory=kin.SetPoint)
    camera_tilt_rad: float = 0.0
    drives: int = 0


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

    @property
    def label(self) -> str:
        return f"{self.peer} ({self.robot.name})" if self.robot else self.peer

    def send(self, msg: TypedMessage | Message) -> None:
        if self.writer.is_closing():
            return
        if self.writer.transport.get_write_buffer_size() > self.server.config.max_write_buffer_bytes:
            if not self.throttled:
                log.warning("client %s does not read; dropping its messages", self.label)
            self.throttled = True
            return
        self.throttled = False
        self.writer.write(encode(msg))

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
        self.connections: list[_Connection] = []
        self._server: asyncio.Server | None = None
        self._tick_task: asyncio.Task[None] | None = None
        self._handlers: set[asyncio.Task[None]] = set()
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
                log.warning("refusing %s: %d connections already", conn.peer, len(self.connections))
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
                    if line is None:
                        log.warning("%s: oversized line (> %d bytes) dropped", conn.label, self.config.max_line_bytes)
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
            msg = parse(line)
        except ProtocolError as err:
            log.warning("%s: malformed line ignored: %s", conn.label, err)
            return
        if isinstance(msg, Init):
            self._init(conn, msg)
        elif isinstance(msg, GetStartPoses):
            conn.send(StartPoses(self.config.start_poses))
        elif isinstance(msg, Drive):
            if conn.robot is None:
                log.debug("%s: DRIVE before INIT ignored", conn.label)
                return
            conn.robot.setpoint = kin.apply_drive(conn.robot.setpoint, msg, self.config.limits)
            conn.robot.drives += 1
        elif isinstance(msg, GetConf):
            self._getconf(conn, msg)
        elif isinstance(msg, Act):
            if conn.robot is not None:
                conn.robot.camera_tilt_rad = max(-math.pi / 2, min(0.0, msg.value))
        else:
            log.debug("%s: %s ignored", conn.label, msg.command if isinstance(msg, Message) else type(msg).__name__)

    def _init(self, conn: _Connection, msg: Init) -> None:
        if conn.robot is not None:
            log.warning("%s: second INIT on one connection ignored", conn.label)
            return
        if "airrobot" not in msg.class_name.lower():
            log.warning("%s: INIT of unsupported class %r ignored (only USARBot.AirRobot)", conn.label, msg.class_name)
            return
        if msg.location is not None:
            loc, rot = msg.location, msg.rotation or (0.0, 0.0, 0.0)
        elif msg.start is not None:
            pose = next((p for p in self.config.start_poses if p.name.lower() == msg.start.lower()), None)
            if pose is None:
                log.warning("%s: INIT at unknown start %r ignored", conn.label, msg.start)
                return
            loc, rot = pose.location, pose.rotation
        else:
            pose = self.config.start_poses[0] if self.config.start_poses else None
            loc, rot = (pose.location, pose.rotation) if pose else ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        name = msg.name or f"Robot{len(self.connections)}"
        conn.robot = Robot(
            name=name, class_name=msg.class_name, state=kin.RobotState(loc[0], loc[1], loc[2], yaw_rad=rot[2])
        )
        log.info("%s: %s spawned at %.2f,%.2f,%.2f", conn.peer, name, *loc)

    def _getconf(self, conn: _Connection, msg: GetConf) -> None:
        t = msg.type.lower()
        lim = self.config.limits
        if t in ("robot", "aerialvehicle"):
            name = conn.robot.name if conn.robot else ""
            conn.send(
                Conf(
                    "AerialVehicle",
                    name,
                    (
                        ("MaxLinearVelocity", fmt_float(lim.linear_m_s)),
                        ("MaxLateralVelocity", fmt_float(lim.lateral_m_s)),
                        ("MaxAltitudeVelocity", fmt_float(lim.altitude_m_s)),
                        ("MaxRotationalVelocity", fmt_float(lim.rotation_deg_s)),
                    ),
                )
            )
        elif t == "groundtruth":
            conn.send(Conf("GroundTruth", "GndTruth", (("ScanInterval", fmt_float(self.config.dt_s)),)))
        else:
            log.debug("%s: GETCONF of unknown type %r ignored", conn.label, msg.type)

    # ---------------------------------------------------------------------------------------------- time
    def tick(self) -> None:
        """One tick: advance simulated time, move every robot, send its STA and SEN GroundTruth."""
        dt = self.config.dt_s
        self.sim_time_s += dt
        self.ticks += 1
        t = self.sim_time_s
        for conn in list(self.connections):
            robot = conn.robot
            if robot is None:
                continue
            robot.state = kin.step(robot.state, robot.setpoint, dt, self.config.floor_z_m)
            conn.send(Status(t, self.config.battery))
            conn.send(GroundTruth(t, robot.state.location, robot.state.orientation))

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
