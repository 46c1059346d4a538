"""Conformance with the UDK USARSim server: every row of the protocol table of docs/usarsim.md, over real TCP.

Each test names the rows (``R01`` ...) it checks; the last test reads the table from the docs and fails when a
row is not tested here. Three independent clients are replayed from the strings their documentation shows
(not from their code): a Java controller (space-separated vectors, ``Normalized False``), NIST's usarsim_inf
(GETGEO / GETCONF before flying, comma vectors), and the AUT Matlab toolbox (``Start`` poses, normalized
percentages, LF-only lines, no space after the command).
"""

from __future__ import annotations

import asyncio
import logging
import math
import re
from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

import pytest

from masc.bridges.usarsim.protocol import parse_line
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer
from masc.bridges.usarsim.world import SensorSpec, TerrainSpec

DOCS = Path(__file__).resolve().parents[2] / "docs" / "usarsim.md"
TESTED: set[str] = set()


def rows(*ids: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    TESTED.update(ids)
    return lambda fn: fn


def run(coro_fn: Callable[[], Awaitable[Any]], timeout_s: float = 20.0) -> Any:
    async def main() -> Any:
        return await asyncio.wait_for(coro_fn(), timeout_s)

    return asyncio.run(main())


class Raw:
    """A bare socket client: sends text, reads the lines that are not the STA/SEN stream."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.reader, self.writer = reader, writer
        self.stream: list[str] = []

    @classmethod
    async def open(cls, port: int) -> Raw:
        r, w = await asyncio.open_connection("127.0.0.1", port)
        return cls(r, w)

    async def send(self, text: str) -> None:
        self.writer.write(text.encode())
        await self.writer.drain()

    async def raw_line(self, timeout_s: float = 2.0) -> str:
        data = await asyncio.wait_for(self.reader.readline(), timeout_s)
        if not data:
            raise ConnectionError("closed")
        assert data.endswith(b"\r\n"), data  # the server ends every line with CR LF
        return data[:-2].decode()

    async def reply(self, timeout_s: float = 2.0) -> str:
        """The next line that is not STA or SEN (an empty line counts)."""
        loop = asyncio.get_running_loop()
        end = loop.time() + timeout_s
        while True:
            line = await self.raw_line(max(0.01, end - loop.time()))
            if line.startswith(("STA", "SEN")):
                self.stream.append(line)
                continue
            return line

    async def no_reply(self, wait_s: float = 0.4) -> None:
        with pytest.raises(TimeoutError):
            line = await self.reply(wait_s)
            pytest.fail(f"unexpected reply {line!r}")

    async def sen(self, kind: str, timeout_s: float = 3.0) -> str:
        loop = asyncio.get_running_loop()
        end = loop.time() + timeout_s
        while True:
            line = await self.raw_line(max(0.01, end - loop.time()))
            if line.startswith("SEN") and f"{{Type {kind}}}" in line:
                return line

    async def sen_at(self, kind: str, t_s: float) -> str:
        """The first SEN of ``kind`` stamped at or after simulated time ``t_s`` (older queued ones skipped)."""
        while True:
            line = await self.sen(kind)
            if float(parse_line(line).get("Time") or "-1") >= t_s - 1e-6:
                return line

    def close(self) -> None:
        self.writer.close()


def cfg(**kw: Any) -> ServerConfig:
    kw.setdefault("sensors", SensorSpec(ground_truth=True))
    return ServerConfig(host="127.0.0.1", port=0, **kw)


async def settle(srv: SimulatorServer, ticks: int = 2) -> None:
    start = srv.ticks
    while srv.ticks < start + ticks:
        await asyncio.sleep(0.01)


# ------------------------------------------------------------------------------------------ the three clients
@rows("R01", "R02", "R03", "R09", "R16", "R17", "R18", "R29")
def test_java_controller_sequence() -> None:
    """INIT with space-separated vectors (UDK reads "4.5 1.9 1.8" as (0, 0, 4.5)), DRIVE with Normalized False."""

    async def body() -> None:
        async with SimulatorServer(cfg(floor_z_m=None)) as srv:
            c = await Raw.open(srv.port)
            nfo = await c.reply()
            assert nfo == "NFO {Gametype BotDeathMatch} {Level MASC-Sim} {TimeLimit 0}"
            await c.send("GETSTARTPOSES\r\n")
            assert await c.reply() == (
                "NFO {StartPoses 2} {PlayerStart_0 0.0000,0.0000,-1.0000 0.0000,0.0000,0.0000 "
                "PlayerStart_1 2.0000,0.0000,-1.0000 0.0000,0.0000,0.0000}"
            )
            await c.send("INIT {ClassName USARBot.AirRobot} {Name Java1} {Location 4.5 1.9 1.8} {Rotation 0 0 0}\r\n")
            gt = parse_line(await c.sen("GroundTruth"))
            assert gt.get("Location") == "0.0000,0.0000,4.5000"  # a robot, where UDK puts it
            await c.send(
                "DRIVE {AltitudeVelocity 1.0} {LinearVelocity 3.5} {LateralVelocity 0} {RotationalVelocity 0} "
                "{Normalized False}\r\n"
            )
            await settle(srv)
            sp = srv.robots["Java1"].setpoint
            assert (sp.altitude_m_s, sp.linear_m_s, sp.lateral_m_s) == (1.0, 3.5, 0.0)  # SI, not clamped
            await c.send("DRIVE {LinearVelocity 0.5}\r\n")
            await settle(srv)
            sp = srv.robots["Java1"].setpoint
            assert (sp.altitude_m_s, sp.linear_m_s) == (1.0, 0.5)  # only the present field changed
            await c.no_reply()
            c.close()

    run(body)


@rows("R01", "R03", "R23", "R24", "R25", "R15", "R28", "R29")
def test_nist_usarsim_inf_sequence() -> None:
    """usarsim_inf: GETCONF early (ignored), INIT, then GETGEO/GETCONF for the robot, sensors and packages."""

    async def body() -> None:
        async with SimulatorServer(cfg()) as srv:
            c = await Raw.open(srv.port)
            assert (await c.reply()).startswith("NFO {Gametype BotDeathMatch}")
            await c.send("GETCONF {Type Robot}\r\nGETGEO {Type Robot}\r\nDRIVE {LinearVelocity 1}\r\n")
            await c.no_reply()  # before INIT UDK ignores them
            assert srv.robots == {}
            await c.send(
                "INIT {ClassName USARBot.AirRobot} {Name AirRobot} {Location 1.0,2.0,-2.0} {Rotation 0,0,1.5708}\r\n"
            )
            await c.send("GETGEO {Type Robot}\r\n")
            assert await c.reply() == "GEO {Name AirRobot}"
            await c.send("GETCONF {Type Robot}\r\n")
            assert await c.reply() == "CONF {Name AirRobot}"
            await c.send("GETGEO {Type Sensor} {Name GPS}\r\n")
            assert await c.reply() == ""  # UDK matches no item of type "Sensor": an empty line
            await c.send("GETCONF {Type MisPkg}\r\n")
            assert await c.reply() == "CONF {Type MisPkg}"
            await c.send("GETGEO {Type MisPkg}\r\n")
            assert await c.reply() == "GEO {Type MisPkg}"
            await c.send("GETCONF {Type Gripper}\r\n")
            assert await c.reply() == ""
            await c.send("GETCONF {Type robot}\r\nGETCONF {Type Camera}\r\n")
            await c.no_reply()  # the type is case-sensitive; unknown types get nothing
            await c.send(
                "DRIVE {AltitudeVelocity 0.5} {LinearVelocity 1} {LateralVelocity 0} {RotationalVelocity 0} "
                "{Normalized false}\r\n"
            )
            await settle(srv)
            assert srv.robots["AirRobot"].setpoint.linear_m_s == 1.0
            await settle(srv, 3)
            stas = [line for line in c.stream if line.startswith("STA")]
            assert stas and all(parse_line(s).has("Time") for s in stas)
            c.close()

    run(body)


@rows("R04", "R05", "R10", "R11", "R17", "R20", "R21", "R22", "R31")
def test_aut_matlab_toolbox_sequence() -> None:
    """The AUT toolbox: Start poses, normalized percentages, LF-only lines, DRIVE{...} without a space."""

    async def body() -> None:
        async with SimulatorServer(cfg()) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Location 9,9,-9} {Name R1} {Start PlayerStart_1}\n")
            gt = parse_line(await c.sen("GroundTruth"))
            assert gt.get("Location") == "2.0000,0.0000,-1.0000"  # Start wins over Location
            await c.send("DRIVE{LinearVelocity 50} {RotationalVelocity -30.9} {Normalized true}\n")
            await settle(srv)
            sp = srv.robots["R1"].setpoint
            assert sp.linear_m_s == pytest.approx(1.0)  # 50 % of 2 m/s
            assert math.degrees(sp.rotation_rad_s) == pytest.approx(-30.0, abs=0.006)  # 30.9 % of 100 deg/s, truncated
            await c.send("drive {LinearVelocity 150} {Normalized true}\r\r\n")
            await settle(srv)
            assert srv.robots["R1"].setpoint.linear_m_s == 2.0  # beyond 100: the maximum
            await c.send("DRIVE {PitchAngle 10} {RollAngle -5} {Spin1 3} {Spin2 4}\n")
            await settle(srv)
            sp = srv.robots["R1"].setpoint
            assert sp.pitch_target_deg == pytest.approx(10.0, abs=0.006) and sp.roll_target_deg == pytest.approx(
                -5.0, abs=0.006
            )
            assert (sp.spin1, sp.spin2) == (3.0, 4.0)
            await c.send("DRIVE {LateralVelocity 0.7} {Normalized true\n")  # unterminated: Normalized dropped
            await settle(srv)
            assert srv.robots["R1"].setpoint.lateral_m_s == 0.7  # SI
            c2 = await Raw.open(srv.port)
            await c2.reply()
            await c2.send("INIT {ClassName USARBot.AirRobot} {Name R2} {Start NoSuchStart} {Location 5,5,-5}\n")
            gt2 = parse_line(await c2.sen("GroundTruth"))
            assert gt2.get("Location") == "0.0000,0.0000,0.0000"  # an unknown start: the origin
            c.close()
            c2.close()

    run(body)


# ------------------------------------------------------------------------------------------ single rows
@rows("R06", "R07", "R08", "R32")
def test_init_defaults_second_init_other_class_and_close() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg()) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.P3AT} {Name Car}\r\n")
            await settle(srv)
            assert srv.robots == {}  # only the AirRobot is simulated (warned)
            await c.send("INIT {ClassName USARBot.AirRobot} {Name A}\r\n")
            gt = parse_line(await c.sen("GroundTruth"))
            assert gt.get("Location") == "0.0000,0.0000,0.0000"  # no Location: ParseVector("") = the origin
            await c.send("INIT {ClassName USARBot.AirRobot} {Name B} {Location 1,1,-1}\r\n")
            await settle(srv)
            assert list(srv.robots) == ["A"]  # a second INIT on one connection is ignored (warned)
            c.close()
            await asyncio.sleep(0.2)
            assert srv.robots == {}  # closing the connection destroys the robot

    run(body)


@rows("R09")
def test_vector_parser_never_fails() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg(floor_z_m=None)) as srv:
            for text, want in (
                ("1,2", "1.0000,0.0000,2.0000"),
                ("1,2,3,4", "1.0000,2.0000,3.0000"),
                ("a,b,c", "0.0000,0.0000,0.0000"),
            ):
                c = await Raw.open(srv.port)
                await c.reply()
                await c.send(f"INIT {{ClassName USARBot.AirRobot}} {{Name V}} {{Location {text}}}\r\n")
                assert parse_line(await c.sen("GroundTruth")).get("Location") == want, text
                c.close()
                await asyncio.sleep(0.1)

    run(body)


@rows("R12", "R13", "R14")
def test_keys_values_and_numbers_as_udk_reads_them() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg()) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name K}\r\n")
            await c.sen("GroundTruth")
            await c.send("DRIVE {linearvelocity 1.5} {LINEARVELOCITY 2} {AltitudeVelocity 0.25}\r\n")
            await settle(srv)
            sp = srv.robots["K"].setpoint
            assert (sp.linear_m_s, sp.altitude_m_s) == (1.5, 0.25)  # case-insensitive keys, the first wins
            await c.send("DRIVE {LateralVelocity 0.5} {Normalized} {AltitudeVelocity 9}\r\n")
            await settle(srv)
            sp = srv.robots["K"].setpoint
            assert (sp.lateral_m_s, sp.altitude_m_s) == (0.5, 0.25)  # a value-less segment hides later keys
            await c.send("DRIVE {LinearVelocity abc} {LateralVelocity 1.25m/s}\r\n")
            await settle(srv)
            sp = srv.robots["K"].setpoint
            assert (sp.linear_m_s, sp.lateral_m_s) == (0.0, 1.25)  # float(): the leading number, else 0
            c.close()

    run(body)


@rows("R19")
def test_moving_forward_pitches_the_airrobot() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg(time_scale=5.0, tick_hz=20.0)) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name P} {Location 0,0,-5}\r\n")
            await c.sen("GroundTruth")
            await c.send("DRIVE {LinearVelocity 1} {LateralVelocity -1}\r\n")
            await settle(srv)
            t_late = srv.sim_time_s + 1.5  # 1.5 s of simulated time: more than 25 deg at 38.45 deg/s
            r, p, _ = (
                float(v) for v in parse_line(await c.sen_at("GroundTruth", t_late)).get("Orientation", "").split(",")
            )
            assert math.degrees(p) == pytest.approx(-25.0, abs=0.01) and math.degrees(r) == pytest.approx(
                -25.0, abs=0.01
            )
            imu = parse_line(await c.sen_at("IMU", t_late))
            assert math.degrees(float(imu.get("Rotation", "").split(",")[1])) == pytest.approx(-25.0, abs=0.01)
            c.close()

    run(body)


@rows("R26", "R27")
def test_camera_through_mispkg_act_is_ours_and_unknown_commands_get_nothing() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg()) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name C}\r\n")
            await c.sen("GroundTruth")
            await c.send("MISPKG {Name cam} {Link 1} {Value -0.5} {Order 0}\r\n")
            await settle(srv)
            assert srv.robots["C"].camera_tilt_rad == -0.5
            await c.send("ACT {Name cam} {Link 0} {Value -0.25}\r\nFOO {Bar 1}\r\nTRACE {x}\r\nSET {Type x}\r\n")
            await settle(srv)
            assert srv.robots["C"].camera_tilt_rad == -0.25  # ours; UDK has no ACT (warned)
            await c.no_reply()
            c.close()

    run(body)


@rows("R29", "R30")
def test_stock_sensors_rates_and_formats() -> None:
    async def body() -> None:
        async with SimulatorServer(ServerConfig(host="127.0.0.1", port=0, time_scale=1.0, tick_hz=20.0)) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name S} {Location 10,20,-3}\r\n")
            await settle(srv, 21)  # 1.05 s of simulated time at 20 Hz
            await c.send("GETSTARTPOSES\r\n")
            await c.reply()
            kinds: dict[str, int] = {}
            for line in c.stream:
                m = parse_line(line)
                if m.command == "SEN":
                    kinds[m.get("Type") or ""] = kinds.get(m.get("Type") or "", 0) + 1
            assert "GroundTruth" not in kinds  # the stock AirRobot has none
            for k in ("GPS", "IMU", "AltitudeSensor", "MagneticCompass", "MissionTime"):
                assert 4 <= kinds.get(k, 0) <= 6, (k, kinds)  # every 0.2 s
            gps = parse_line(next(s for s in c.stream if "{Type GPS}" in s))
            assert not gps.has("Time") and gps.get("Fix") == "1" and gps.get("Satellites") == "8"
            assert re.fullmatch(r"39,8\.\d{4},N", gps.get("Latitude") or "")
            assert re.fullmatch(r"77,12\.\d{4},W", gps.get("Longitude") or "")
            alt = parse_line(next(s for s in c.stream if "{Type AltitudeSensor}" in s))
            assert alt.get("Name") == "GPS" and alt.has("Time")
            assert (
                float(alt.get("relativeAltitude") or "nan") == 0.0
                and float(alt.get("absoluteAltitude") or "0") == 111.0
            )
            c.close()
        blind = ServerConfig(host="127.0.0.1", port=0, tick_hz=20.0, sensors=SensorSpec(gps_satellites=3))
        async with SimulatorServer(blind) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name S}\r\n")
            gps = parse_line(await c.sen("GPS"))
            assert gps.get("Fix") == "0" and not gps.has("Latitude")  # fewer than 4 satellites: no fix
            c.close()

    run(body)


@rows("R31")
def test_any_run_of_cr_lf_ends_a_line_and_oversized_lines_are_dropped() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg(max_line_bytes=256)) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("\r\n\n" + "X" * 1000 + "\rGETSTARTPOSES\r\r\n\nGETSTARTPOSES\n")
            assert (await c.reply()).startswith("NFO {StartPoses 2}")
            assert (await c.reply()).startswith("NFO {StartPoses 2}")
            c.close()

    run(body)


@rows("R33")
def test_a_connection_over_the_cap_is_told_why() -> None:
    async def body() -> None:
        async with SimulatorServer(cfg(max_connections=2)) as srv:
            a, b = await Raw.open(srv.port), await Raw.open(srv.port)
            await a.reply()
            await b.reply()
            c = await Raw.open(srv.port)
            line = await c.reply()
            assert line.startswith("ERR {Reason connection refused") and "64" not in line and "2 connections" in line
            with pytest.raises(ConnectionError):
                await c.reply(1.0)
            for x in (a, b, c):
                x.close()

    run(body)


@rows("R34")
def test_a_flooding_client_gets_a_bounded_share_and_the_others_are_served(caplog: pytest.LogCaptureFixture) -> None:
    async def body() -> None:
        async with SimulatorServer(cfg(tick_hz=20.0, max_lines_per_tick=50, log_burst=3)) as srv:
            flood = await Raw.open(srv.port)
            await flood.reply()
            good = await Raw.open(srv.port)
            await good.reply()
            await good.send("GETSTARTPOSES\r\n")
            await good.reply()
            await flood.send("DRIVE {x\r\n" * 2000 + "}}}{ junk\r\n" * 2000)
            await settle(srv, 1)
            flooder = max(srv.connections, key=lambda c: c.lines)
            for _ in range(5):
                await good.send("GETSTARTPOSES\r\n")
                assert (await good.reply(5.0)).startswith("NFO {StartPoses")
            # served while the flood was still being worked off at 50 lines per tick
            assert flooder.lines < 4000
            flood.close()
            good.close()

    with caplog.at_level(logging.WARNING, logger="masc.bridges.usarsim.server"):
        run(body)
    bad = [r for r in caplog.records if "unterminated" in r.getMessage()]
    assert 1 <= len(bad) <= 3  # rate-limited: 4,000 bad lines, 3 warnings


@rows("R35")
def test_terrain_is_a_floor() -> None:
    async def body() -> None:
        terrain = TerrainSpec(origin_m=(0.0, 0.0), cell_m=10.0, heights_m=[[5.0, 5.0], [5.0, 5.0]])
        async with SimulatorServer(cfg(terrain=terrain, time_scale=5.0, tick_hz=20.0)) as srv:
            c = await Raw.open(srv.port)
            await c.reply()
            await c.send("INIT {ClassName USARBot.AirRobot} {Name T} {Location 5,5,-8}\r\n")
            await c.sen("GroundTruth")
            await c.send("DRIVE {AltitudeVelocity -2}\r\n")
            await settle(srv)
            t_late = srv.sim_time_s + 3.0  # 3 s down at 2 m/s: stopped by the 5 m high ground
            z = float(parse_line(await c.sen_at("GroundTruth", t_late)).get("Location", "").split(",")[2])
            assert z == pytest.approx(-5.0)
            c.close()

    run(body)


def test_every_row_of_the_protocol_table_is_tested() -> None:
    table = re.findall(r"^\| (R\d\d) \|", DOCS.read_text(encoding="utf-8"), flags=re.M)
    assert table, "docs/usarsim.md has no protocol table"
    assert len(table) == len(set(table))
    assert set(table) == TESTED, (sorted(set(table) - TESTED), sorted(TESTED - set(table)))
