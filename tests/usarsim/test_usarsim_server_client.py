"""The client against the simulator server over real TCP on 127.0.0.1 (ephemeral ports, bounded in time)."""

from __future__ import annotations

import asyncio
import math
import socket
from collections.abc import Awaitable, Callable
from typing import Any

import pytest

from masc.bridges.usarsim.client import ClientConfig, ConnectionLost, ServerRefused, UsarClient
from masc.bridges.usarsim.kinematics import AirRobotLimits
from masc.bridges.usarsim.protocol import (
    Conf,
    Drive,
    GameInfo,
    GetConf,
    GroundTruth,
    Init,
    Message,
    StartPoses,
    Status,
    TypedMessage,
)
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer
from masc.bridges.usarsim.world import SensorSpec
from masc.core.errors import DeviceError


def run(coro_fn: Callable[[], Awaitable[Any]], timeout_s: float = 20.0) -> Any:
    async def main() -> Any:
        return await asyncio.wait_for(coro_fn(), timeout_s)

    return asyncio.run(main())


def server_cfg(**kw: Any) -> ServerConfig:
    """A server whose robots carry a GroundTruth sensor (these tests read poses from it)."""
    kw.setdefault("sensors", SensorSpec(ground_truth=True))
    return ServerConfig(host="127.0.0.1", port=0, **kw)


async def next_of(client: UsarClient, kind: type, timeout_s: float = 3.0) -> TypedMessage:
    async def wait() -> TypedMessage:
        while True:
            m = await client.recv()
            if isinstance(m, kind):
                return m

    return await asyncio.wait_for(wait(), timeout_s)


def test_nfo_on_connect_start_poses_and_conf() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg(time_scale=2.0)) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                assert isinstance(c.game_info, GameInfo) and c.game_info.level == "MASC-Sim"
                poses = await c.start_poses()
                assert [p.name for p in poses.poses] == ["PlayerStart_0", "PlayerStart_1"]
                with pytest.raises(DeviceError, match="no Conf"):  # UDK ignores GETCONF before INIT
                    await c.conf("Robot", timeout_s=0.4)
                await c.send(Init("USARBot.AirRobot", "UAV1", (0.0, 0.0, -1.0)))
                robot_conf = await c.conf("Robot")
                assert robot_conf.type == "" and robot_conf.name == "AirRobot" and robot_conf.fields == ()

    run(body)


def test_init_binds_one_robot_and_state_streams_in_simulated_time() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg(time_scale=5.0, tick_hz=20.0)) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                await c.send(Init("USARBot.AirRobot", "UAV1", (4.5, 1.9, -1.8), (0.0, 0.0, 1.5708)))
                sta = await next_of(c, Status)
                gt = await next_of(c, GroundTruth)
                assert isinstance(sta, Status) and isinstance(gt, GroundTruth)
                assert gt.location == pytest.approx((4.5, 1.9, -1.8))
                assert gt.orientation[2] == pytest.approx(1.5708)
                times = []
                for _ in range(5):
                    m = await next_of(c, GroundTruth)
                    assert isinstance(m, GroundTruth)
                    times.append(m.time)
                steps = [b - a for a, b in zip(times, times[1:], strict=False)]
                assert steps == pytest.approx([0.25] * 4)  # time_scale / tick_hz of simulated time
                await c.send(Init("USARBot.AirRobot", "Other", (0.0, 0.0, 0.0)))  # second INIT ignored
                await next_of(c, GroundTruth)
                assert list(srv.robots) == ["UAV1"]
            await asyncio.sleep(0.2)
            assert srv.robots == {}  # closing the connection destroys the robot

    run(body)


def test_init_at_a_start_pose_and_unknown_class_or_start_ignored() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg()) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                await c.send(Init("USARBot.P3AT", "Car"))
                await asyncio.sleep(0.25)
                assert srv.robots == {}
                # Start wins over Location; the tag is matched exactly
                await c.send(Init("USARBot.AirRobot", "A", (9.0, 9.0, -9.0), start="PlayerStart_1"))
                gt = await next_of(c, GroundTruth)
                assert isinstance(gt, GroundTruth) and gt.location == pytest.approx((2.0, 0.0, -1.0))
            async with UsarClient(ClientConfig(port=srv.port)) as c:  # an unknown start spawns at the origin
                await c.send(Init("USARBot.AirRobot", "B", (9.0, 9.0, -9.0), start="playerstart_1"))
                gt = await next_of(c, GroundTruth)
                assert isinstance(gt, GroundTruth) and gt.location == pytest.approx((0.0, 0.0, 0.0))

    run(body)


def test_drive_over_the_wire_moves_the_robot_in_its_yaw_frame() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg(time_scale=10.0, tick_hz=20.0)) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                await c.send(Init("USARBot.AirRobot", "UAV1", (0.0, 0.0, -10.0), (0.0, 0.0, math.pi / 2)))
                await next_of(c, GroundTruth)
                # 5 m/s asked: applied unclamped, as on UDK (and warned about); AltitudeVelocity positive up
                await c.send(Drive(altitude_velocity=1.0, linear_velocity=5.0, normalized=False))
                await asyncio.sleep(0.3)
                robot = srv.robots["UAV1"]
                assert robot.setpoint.linear_m_s == 5.0 and robot.setpoint.altitude_m_s == 1.0
                before = await next_of(c, GroundTruth)
                after = await next_of(c, GroundTruth)
                assert isinstance(before, GroundTruth) and isinstance(after, GroundTruth)
                dt = after.time - before.time
                assert dt == pytest.approx(0.5)
                assert after.location[0] - before.location[0] == pytest.approx(0.0, abs=1e-3)  # not North
                assert after.location[1] - before.location[1] == pytest.approx(5.0 * dt, abs=1e-3)  # East
                assert after.location[2] - before.location[2] == pytest.approx(-1.0 * dt, abs=1e-3)  # up
                # only the present field changes: stop forward motion, keep climbing
                await c.send(Drive(linear_velocity=0.0))
                await asyncio.sleep(0.3)
                assert robot.setpoint.linear_m_s == 0.0 and robot.setpoint.altitude_m_s == 1.0
                await c.send(Drive(rotational_velocity=-45.7))
                await asyncio.sleep(0.3)
                assert math.degrees(robot.setpoint.rotation_rad_s) == pytest.approx(-45.0, abs=0.006)

    run(body)


def test_unknown_commands_malformed_and_oversized_lines_do_not_break_the_connection() -> None:
    async def body() -> None:
        cfg = server_cfg(max_line_bytes=256)
        async with SimulatorServer(cfg) as srv:
            reader, writer = await asyncio.open_connection("127.0.0.1", srv.port)
            first = await asyncio.wait_for(reader.readline(), 2.0)
            assert first.startswith(b"NFO {Gametype") and first.endswith(b"\r\n")
            writer.write(b"FOO {Bar 1}\r\n{broken\r\nDRIVE {LinearVelocity abc}\n" + b"X" * 2000 + b"\r\n")
            writer.write(b"GETSTARTPOSES\r\r\n")
            line = await asyncio.wait_for(reader.readline(), 2.0)
            assert line.startswith(b"NFO {StartPoses 2}")  # the only reply: unknown/malformed lines got none
            writer.write(b"INIT {ClassName USARBot.AirRobot} {Name U} {Location 1,2,-3}\n")
            line = await asyncio.wait_for(reader.readline(), 2.0)
            assert line.startswith(b"STA {Time ")
            writer.close()

    run(body)


def test_connection_limit() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg(max_connections=1)) as srv:
            async with UsarClient(ClientConfig(port=srv.port)):
                c2 = UsarClient(ClientConfig(port=srv.port, greeting_timeout_s=1.0))
                with pytest.raises(ServerRefused, match="limit of 1 connections"):  # told why, then closed
                    await c2.connect()
                await c2.close()

    run(body)


def test_connect_refused_and_timeout_are_device_errors() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        free_port = s.getsockname()[1]

    async def refused() -> None:
        c = UsarClient(ClientConfig(port=free_port, connect_attempts=2, retry_delay_s=0.01))
        with pytest.raises(DeviceError, match="cannot connect"):
            await c.connect()

    run(refused)

    async def no_greeting() -> None:  # a listener that never speaks: connect works, greeting times out
        async def silent(r: asyncio.StreamReader, w: asyncio.StreamWriter) -> None:
            await asyncio.sleep(5)

        srv = await asyncio.start_server(silent, "127.0.0.1", 0)
        port = srv.sockets[0].getsockname()[1]
        c = UsarClient(ClientConfig(port=port, greeting_timeout_s=0.3))
        assert await c.connect() is None
        await c.close()
        srv.close()

    run(no_greeting)


def test_client_skips_garbage_from_the_server_and_reports_a_closed_connection() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg(time_scale=1.0, tick_hz=20.0)) as srv:
            c = UsarClient(ClientConfig(port=srv.port, max_line_bytes=512))
            await c.connect()
            await c.send(Init("USARBot.AirRobot", "UAV1", (0.0, 0.0, -1.0)))
            await next_of(c, GroundTruth)
            srv.inject_raw("UAV1", b"STA {Time nope}\r\n{garbage\r\n" + b"Z" * 3000 + b"\r\nWHAT {x 1}\r\n")
            m = await next_of(c, GroundTruth)
            assert isinstance(m, GroundTruth)
            assert c.malformed >= 3
            assert srv.drop_robot("UAV1")
            with pytest.raises(ConnectionLost):
                for _ in range(100):
                    await c.recv()
            with pytest.raises(ConnectionLost):
                await c.send(Drive(linear_velocity=1.0))
            # reconnect: a new connection is a new robot
            await c.connect()
            await c.send(Init("USARBot.AirRobot", "UAV1", (5.0, 0.0, -1.0)))
            gt = await next_of(c, GroundTruth)
            assert isinstance(gt, GroundTruth) and gt.location[0] == pytest.approx(5.0)
            assert c.connects == 2
            await c.close()
            await c.close()  # idempotent

    run(body)


def test_getconf_before_init_and_unknown_type() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg()) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                with pytest.raises(DeviceError, match="no Conf"):
                    await c.request(GetConf("Robot"), Conf, timeout_s=0.4)
                await c.send(Init("USARBot.AirRobot", "U", (0.0, 0.0, -1.0)))
                with pytest.raises(DeviceError, match="no Conf"):
                    await c.request(GetConf("Sonar"), Conf, timeout_s=0.4)
                with pytest.raises(DeviceError, match="no Conf"):  # the type is case-sensitive on UDK
                    await c.request(GetConf("robot"), Conf, timeout_s=0.4)
                await c.send(Message("GETCONF", (("Type", "Robot"),)))
                conf = await next_of(c, Conf)
                assert isinstance(conf, Conf) and conf.name == "AirRobot"
                poses = await c.start_poses()
                assert isinstance(poses, StartPoses)

    run(body)


def test_limits_are_configurable() -> None:
    async def body() -> None:
        lim = AirRobotLimits(5.0, 5.0, 5.0, 90.0)
        async with SimulatorServer(server_cfg(limits=lim)) as srv:
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                await c.send(Init("USARBot.AirRobot", "U", (0.0, 0.0, -1.0)))
                await next_of(c, GroundTruth)
                await c.send(Drive(linear_velocity=100.0, rotational_velocity=100.0, normalized=True))
                await asyncio.sleep(0.3)
                sp = srv.robots["U"].setpoint
                assert sp.linear_m_s == 5.0 and math.degrees(sp.rotation_rad_s) == pytest.approx(90.0, abs=0.006)

    run(body)


def test_bind_failure_is_a_device_error() -> None:
    async def body() -> None:
        async with SimulatorServer(server_cfg()) as srv:
            with pytest.raises(DeviceError, match="cannot listen"):
                await SimulatorServer(ServerConfig(host="127.0.0.1", port=srv.port)).start()

    run(body)


def test_random_bytes_from_a_client_never_stop_the_server() -> None:
    import numpy as np

    rng = np.random.default_rng(0)
    pieces = [b"DRIVE {", b"}", b"{", b"INIT", b"\r\n", b"\n", b"\xff\xfe", b" ", b"GETCONF {Type", b"nan", b"1,2,3"]

    async def body() -> None:
        async with SimulatorServer(server_cfg(max_line_bytes=512)) as srv:
            for _ in range(5):
                _, writer = await asyncio.open_connection("127.0.0.1", srv.port)
                blob = b"".join(pieces[int(i)] for i in rng.integers(0, len(pieces), 400))
                writer.write(blob + rng.bytes(3000))
                await writer.drain()
                writer.close()
            async with UsarClient(ClientConfig(port=srv.port)) as c:
                await c.send(Init("USARBot.AirRobot", "OK", (0.0, 0.0, -1.0)))
                gt = await next_of(c, GroundTruth)
                assert isinstance(gt, GroundTruth)

    run(body)
