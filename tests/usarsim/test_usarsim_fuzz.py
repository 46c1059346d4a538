"""Random protocol lines from several clients at once (a fast subset of benchmarks/usarsim_fuzz.py).

The server must log no traceback, count no internal error, keep ticking, and answer a well-behaved client
throughout; the UDK parser must never raise on any text.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from masc.bridges.usarsim.fuzzlines import random_lines
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer
from masc.bridges.usarsim.udk import parse_udk, udk_float, udk_vector


@given(st.text(max_size=300))
def test_udk_parser_and_conversions_never_raise(text: str) -> None:
    msg, warnings = parse_udk(text)
    assert isinstance(msg.command, str) and all(isinstance(w, str) for w in warnings)
    for _, value in msg.segments:
        x, _ = udk_float(value)
        v, _ = udk_vector(value)
        assert np.isfinite(x) and np.all(np.isfinite(v))


async def _fuzzer(port: int, lines: list[bytes], rng: np.random.Generator) -> None:
    _, writer = await asyncio.open_connection("127.0.0.1", port)
    blob = b"".join(lines)
    i = 0
    while i < len(blob):  # random chunking: lines split across reads
        n = int(rng.integers(1, 8192))
        writer.write(blob[i : i + n])
        await writer.drain()
        i += n
    writer.close()


async def _probe(port: int, until: asyncio.Event) -> list[float]:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    await reader.readline()
    writer.write(b"INIT {ClassName USARBot.AirRobot} {Name Probe} {Location 0,0,-2}\r\n")
    loop = asyncio.get_running_loop()
    rtts: list[float] = []
    while not until.is_set() or len(rtts) < 5:
        t0 = loop.time()
        writer.write(b"GETCONF {Type Robot}\r\n")
        await writer.drain()
        while True:
            line = await asyncio.wait_for(reader.readline(), 10.0)
            assert line, "the server closed the probe's connection"
            if line.startswith(b"CONF"):
                assert line == b"CONF {Name AirRobot}\r\n"
                break
        rtts.append(loop.time() - t0)
        await asyncio.sleep(0.02)
    writer.close()
    return rtts


def test_random_lines_from_several_clients_at_once(caplog: pytest.LogCaptureFixture) -> None:
    rng = np.random.default_rng(7)
    per_client = [random_lines(rng, 300, long_bytes=3000) for _ in range(4)]

    async def body() -> dict[str, Any]:
        async with SimulatorServer(ServerConfig(host="127.0.0.1", port=0, tick_hz=20.0, max_line_bytes=2048)) as srv:
            done = asyncio.Event()
            probe = asyncio.create_task(_probe(srv.port, done))
            await asyncio.gather(*(_fuzzer(srv.port, lines, rng) for lines in per_client))
            # The server still reads what the closed connections sent; on a loaded machine that takes a
            # while, so wait (bounded) for their robots to go rather than for a fixed pause.
            deadline = asyncio.get_running_loop().time() + 20.0
            while list(srv.robots) != ["Probe"] and asyncio.get_running_loop().time() < deadline:
                await asyncio.sleep(0.1)
            robots = list(srv.robots)
            done.set()
            rtts = await asyncio.wait_for(probe, 30.0)
            ticks = srv.ticks
            await asyncio.sleep(0.2)
            return {"rtts": rtts, "errors": srv.internal_errors, "ticking": srv.ticks > ticks, "robots": robots}

    with caplog.at_level(logging.DEBUG, logger="masc.bridges.usarsim"):
        res = asyncio.run(asyncio.wait_for(body(), 60.0))
    assert res["errors"] == 0
    assert not [r for r in caplog.records if r.exc_info or "Traceback" in r.getMessage()]
    assert res["ticking"] and len(res["rtts"]) >= 5  # served throughout, and still ticking
    assert res["robots"] == ["Probe"]  # the fuzzers' robots went with their connections
