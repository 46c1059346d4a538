"""Fuzz: over 10,000 random datagrams at the vehicle simulator and at the bridge; both keep working."""

from __future__ import annotations

import logging
import math
import socket
import time

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.autopilot import AutopilotConfig
from masc.bridges.mavlink.link import Endpoint, VehicleLink
from masc.bridges.mavlink.server import BackgroundVehicles, ServerConfig, VehicleSpec
from masc.bridges.mavlink.world import Links

mav = d.mavlink
N_DATAGRAMS = 12_000
SPECIAL = [math.nan, math.inf, -math.inf, 0.0, -1.0, 1e30, 2.0**31, 21196.0]


def random_value(rng: np.random.Generator) -> float:
    return float(rng.choice(SPECIAL)) if rng.random() < 0.3 else float(rng.uniform(-1e4, 1e4))


def random_message(enc: d.MAVLink, rng: np.random.Generator, target: int):
    """A well-formed message with hostile field values, of a kind the receiver acts on."""
    f = [random_value(rng) for _ in range(7)]
    i32 = int(rng.integers(-(2**31), 2**31))
    seq = int(rng.integers(0, 70))
    kind = int(rng.integers(0, 9))
    tgt = target if rng.random() < 0.8 else int(rng.integers(0, 256))
    cmd = int(
        rng.choice([16, 20, 21, 22, 176, 178, 192, 224, 300, 400, 510, 511, 512, 520, int(rng.integers(0, 65536))])
    )
    if kind == 0:
        return enc.command_long_encode(tgt, 1, cmd, int(rng.integers(0, 256)), *f)
    if kind == 1:
        return enc.command_int_encode(tgt, 1, int(rng.integers(0, 20)), cmd, 0, 0, *f[:4], i32, i32 // 3, f[6])
    if kind == 2:
        return enc.set_mode_encode(tgt, int(rng.integers(0, 256)), int(rng.integers(0, 30)))
    if kind == 3:
        return enc.mission_count_encode(tgt, 1, int(rng.integers(0, 1 << 16)), int(rng.integers(0, 4)))
    if kind == 4:
        return enc.mission_item_int_encode(tgt, 1, seq, int(rng.integers(0, 12)), cmd, 0, 1, *f[:4], i32, i32, f[6])
    if kind == 5:
        return enc.set_position_target_global_int_encode(
            0,
            tgt,
            1,
            int(rng.integers(0, 12)),
            int(rng.integers(0, 1 << 16)),
            i32,
            i32,
            f[0],
            *f[1:4],
            0,
            0,
            0,
            f[4],
            f[5],
        )
    if kind == 6:
        return enc.mission_request_int_encode(tgt, 1, seq)
    if kind == 7:
        return enc.mission_ack_encode(tgt, 1, int(rng.integers(0, 20)))
    return enc.global_position_int_encode(int(rng.integers(0, 2**32)), i32, i32, i32, i32, 0, 0, 0, 0)


def hostile_datagram(enc: d.MAVLink, rng: np.random.Generator, target: int) -> bytes:
    """Garbage, a truncated packet, a bad CRC, several packets glued together, or a hostile valid message."""
    kind = rng.random()
    if kind < 0.2:
        return rng.bytes(int(rng.integers(0, 300)))
    packet = bytes(random_message(enc, rng, target).pack(enc))
    if kind < 0.35:
        return packet[: int(rng.integers(0, len(packet)))]
    if kind < 0.5:
        b = bytearray(packet)
        b[int(rng.integers(0, len(b)))] ^= int(rng.integers(1, 256))
        return bytes(b)
    if kind < 0.6:
        return packet + rng.bytes(int(rng.integers(1, 40))) + packet
    return packet


def test_vehicle_simulator_survives_random_datagrams(caplog) -> None:
    rng = np.random.default_rng(20261217)
    with BackgroundVehicles([VehicleSpec(1, 0, AutopilotConfig(model="quad"))], ServerConfig(speedup=2.0)) as bg:
        port = bg.ports[0]
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        enc = d.MAVLink(None, 200, 190)
        try:
            with caplog.at_level(logging.WARNING, logger="masc"):
                for k in range(N_DATAGRAMS):
                    sock.sendto(hostile_datagram(enc, rng, 1), ("127.0.0.1", port))
                    if k % 500 == 0:
                        time.sleep(0.01)  # let the server drain its socket (the kernel buffer is finite)
                time.sleep(0.3)
            stats = bg.call(bg.server.stats)
            assert stats["datagrams"] > 0.9 * N_DATAGRAMS  # loopback may drop a few under load, not most
            assert stats["bad_datagrams"] > 1000
            faults = stats["faults"].get("1", {})
            assert "handler error" not in faults, faults  # every hostile value was refused by a check, not a crash
            # each kind of fault logged once
            texts = [r.getMessage() for r in caplog.records]
            for kind in faults:
                assert sum(kind in t for t in texts) == 1, kind
            state = bg.call(lambda: bg.server.vehicles[0].ap.state.copy())
            assert np.all(np.isfinite(state))
            # still a vehicle: a clean client gets telemetry and its command acknowledged
            clean = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            clean.settimeout(0.2)
            c = d.MAVLink(None, 255, 190)
            clean.sendto(
                bytes(c.command_long_encode(1, 1, 511, 0, 33, 100000, 0, 0, 0, 0, 0).pack(c)), ("127.0.0.1", port)
            )
            seen: set[str] = set()
            end = time.monotonic() + 3.0
            while time.monotonic() < end and not {"COMMAND_ACK", "HEARTBEAT", "GLOBAL_POSITION_INT"} <= seen:
                try:
                    data = clean.recv(4096)
                except TimeoutError:
                    continue
                seen |= {m.get_type() for m in d.decode(data)[0]}
            clean.close()
            assert {"COMMAND_ACK", "HEARTBEAT", "GLOBAL_POSITION_INT"} <= seen
        finally:
            sock.close()


def test_bridge_link_survives_random_datagrams(caplog) -> None:
    rng = np.random.default_rng(1217)
    fake = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    fake.bind(("127.0.0.1", 0))
    fake.settimeout(1.0)
    link = VehicleLink(Endpoint("udp", "127.0.0.1", fake.getsockname()[1]), 1)
    links = Links([link])
    enc = d.MAVLink(None, 1, 1)
    try:
        links.pump(0.0)
        _, peer = fake.recvfrom(4096)  # the bridge's heartbeat: now we know its address
        with caplog.at_level(logging.WARNING, logger="masc"):
            for k in range(N_DATAGRAMS):
                fake.sendto(hostile_datagram(enc, rng, 255), peer)
                if k % 200 == 0:
                    links.pump(0.001)
            links.until(lambda: False, 0.3)
        assert link.faults["undecodable bytes (garbage, truncated packet or bad CRC)"] > 1000
        texts = [r.getMessage() for r in caplog.records]
        for kind in link.faults:
            assert sum(kind in t for t in texts) == 1, kind
        # a valid position after all that is read as it is
        fake.sendto(
            bytes(enc.global_position_int_encode(123456, 473977420, 85455940, 500000, 12000, 0, 0, 0, 0).pack(enc)),
            peer,
        )
        links.until(lambda: link.tel.time_boot_s == 123.456, 2.0)
        assert link.tel.time_boot_s == 123.456 and link.tel.rel_alt_m == 12.0
    finally:
        links.close()
        fake.close()
