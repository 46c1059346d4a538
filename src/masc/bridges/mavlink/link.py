"""The bridge's side of one MAVLink connection: a socket, the vehicle's latest telemetry, acks and missions.

Connection strings (one per UAV, as ``masc mavlink fly --connect``)::

    udp:HOST:PORT     send to a vehicle listening on HOST:PORT (SITL's UDP ports, ``masc mavlink vehicle``)
    udpin:HOST:PORT   listen on HOST:PORT for a vehicle that sends to us (SITL's ``--out``, a radio's UDP bridge)
    tcp:HOST:PORT     connect to a vehicle's TCP port

A :class:`VehicleLink` holds the vehicle's state as its messages tell it (``HEARTBEAT`` mode and arming,
``GLOBAL_POSITION_INT``, ``ATTITUDE``, ``VFR_HUD``, ``SYS_STATUS``), the last ``COMMAND_ACK`` of each command,
and the mission upload in flight (:class:`MissionUpload`). It is driven from outside (:mod:`.world` selects on
every link's socket and calls :meth:`VehicleLink.on_readable`); nothing here blocks.

A message from another system id than the link's, undecodable bytes, a mission request out of range: counted
in ``faults`` and logged once per kind, never raised.
"""

from __future__ import annotations

import logging
import math
import socket
import time
from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.core.errors import DeviceError

log = logging.getLogger(__name__)
mav = d.mavlink
SCHEMES = ("udp", "udpin", "tcp")
MAX_READS = 256


@dataclass(frozen=True)
class Endpoint:
    scheme: str
    host: str
    port: int

    def __str__(self) -> str:
        return f"{self.scheme}:{self.host}:{self.port}"


def parse_endpoint(text: str) -> Endpoint:
    """``udp:HOST:PORT``, ``udpin:HOST:PORT`` or ``tcp:HOST:PORT``; ValueError naming the part at fault."""
    parts = text.strip().split(":")
    if len(parts) != 3 or parts[0] not in SCHEMES or not parts[1]:
        raise ValueError(f"{text!r}: expected udp:HOST:PORT, udpin:HOST:PORT or tcp:HOST:PORT")
    try:
        port = int(parts[2])
    except ValueError:
        raise ValueError(f"{text!r}: port {parts[2]!r} is not a number") from None
    if not 1 <= port <= 65535:
        raise ValueError(f"{text!r}: port must be 1..65535")
    return Endpoint(parts[0], parts[1], port)


class LossModel:
    """Drops each datagram (either way) with probability ``p``: a lossy radio, for tests and benchmarks."""

    def __init__(self, p: float, rng: np.random.Generator) -> None:
        if not 0.0 <= p < 1.0:
            raise ValueError(f"loss probability must be in [0, 1), got {p}")
        self.p = p
        self.rng = rng

    def drop(self) -> bool:
        return self.p > 0 and bool(self.rng.random() < self.p)


@dataclass
class Telemetry:
    """The vehicle's state as its last messages said (wire units converted to SI; None: not heard yet)."""

    time_boot_s: float | None = None
    lat_e7: int = 0
    lon_e7: int = 0
    rel_alt_m: float = 0.0
    v_ned_m_s: tuple[float, float, float] = (0.0, 0.0, 0.0)
    roll_rad: float = 0.0
    pitch_rad: float = 0.0
    yaw_rad: float = 0.0
    airspeed_m_s: float = 0.0
    groundspeed_m_s: float = 0.0
    battery_pct: int = -1
    custom_mode: int | None = None
    armed: bool = False
    mav_type: int | None = None
    heartbeat_wall_s: float | None = None
    position_wall_s: float | None = None
    positions: int = 0


class MissionUpload:
    """One mission upload (MISSION_COUNT, then each MISSION_ITEM_INT the vehicle requests, until MISSION_ACK).

    The vehicle drives the transfer; we answer each ``MISSION_REQUEST_INT`` with the item it names (in whatever
    order it asks). When nothing comes back within the retransmission timeout, the last thing sent is sent again
    (the count, or the last item). The timeout adapts to the link as TCP's does (RFC 6298): ``rto = srtt + 4
    rttvar``, within ``[min_rto_s, max_rto_s]`` (5 ms .. 0.25 s: one delayed answer must not make every later
    loss cost seconds); a lossy link then costs a few round trips per lost packet, not a fixed second. The
    vehicle re-requests on its own timer too, so a timeout shorter than a slow link's round trip costs a
    duplicate, not the upload.
    """

    def __init__(
        self,
        items: list[Any],
        min_rto_s: float = 0.005,
        max_rto_s: float = 0.25,
        max_tries: int = 30,
        initial_rto_s: float | None = None,
    ) -> None:
        self.items = items
        self.result: int | None = None
        self.sent_at = 0.0
        self.last_sent: Any = None
        self.tries = 0
        self.max_tries = max_tries
        self.min_rto_s = min_rto_s
        self.max_rto_s = max_rto_s
        self.initial_rto_s = max_rto_s if initial_rto_s is None else min(max(initial_rto_s, min_rto_s), max_rto_s)
        self.srtt: float | None = None
        self.rttvar = 0.0
        self.requests = 0
        self.resends = 0
        self.started = time.monotonic()
        self.finished: float | None = None

    @property
    def rto_s(self) -> float:
        if self.srtt is None:
            return self.initial_rto_s
        return min(max(self.srtt + 4.0 * self.rttvar, self.min_rto_s), self.max_rto_s)

    def sample(self, now: float) -> None:
        rtt = now - self.sent_at
        if self.srtt is None:
            self.srtt, self.rttvar = rtt, rtt / 2
        else:
            self.rttvar = 0.75 * self.rttvar + 0.25 * abs(self.srtt - rtt)
            self.srtt = 0.875 * self.srtt + 0.125 * rtt


class VehicleLink:
    """One UAV's connection (see the module docstring)."""

    def __init__(
        self,
        endpoint: Endpoint,
        sysid: int,
        label: str = "",
        loss: LossModel | None = None,
        connect_timeout_s: float = 5.0,
    ) -> None:
        self.endpoint = endpoint
        self.sysid = sysid
        self.label = label or f"UAV{sysid}"
        self.loss = loss
        self.enc = d.MAVLink(None, srcSystem=d.GCS_SYSTEM_ID, srcComponent=d.GCS_COMPONENT_ID)
        self.parser: d.MAVLink | None = None
        self.tel = Telemetry()
        self.acks: dict[int, tuple[int, float]] = {}
        self.upload: MissionUpload | None = None
        self.rtt_s: float | None = None  # the last command round trip without a retransmission
        self.faults: Counter[str] = Counter()
        self.received = 0
        self.sent = 0
        self._peer: Any = None
        self.sock = self._open(connect_timeout_s)

    def _open(self, timeout_s: float) -> socket.socket:
        ep = self.endpoint
        try:
            if ep.scheme == "tcp":
                s = socket.create_connection((ep.host, ep.port), timeout=timeout_s)
                s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                self.parser = d.MAVLink(None)
            else:
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                if ep.scheme == "udpin":
                    s.bind((ep.host, ep.port))
                else:
                    s.connect((ep.host, ep.port))  # datagrams from anyone else are not ours
                    self._peer = (ep.host, ep.port)
        except OSError as err:
            raise DeviceError(f"{self.label}: cannot open {ep}: {err.strerror or err}") from None
        s.setblocking(False)
        return s

    def fileno(self) -> int:
        return self.sock.fileno()

    def close(self) -> None:
        self.sock.close()

    def fault(self, kind: str, detail: str) -> None:
        self.faults[kind] += 1
        if self.faults[kind] == 1:
            log.warning("%s: %s (%s); further ones are counted, not logged", self.label, kind, detail)

    # ------------------------------------------------------------------------------------------ output
    def send(self, msg: Any) -> None:
        data = bytes(msg.pack(self.enc))
        if self.loss is not None and self.loss.drop():
            return
        try:
            if self.endpoint.scheme == "tcp":
                self.sock.sendall(data)
            elif self.endpoint.scheme == "udp":
                self.sock.send(data)
            elif self._peer is not None:
                self.sock.sendto(data, self._peer)
            self.sent += 1
        except (BlockingIOError, ConnectionRefusedError, InterruptedError):
            self.fault("send failed", "vehicle not listening or socket full")
        except OSError as err:
            self.fault("send failed", err.strerror or str(err))

    def heartbeat(self) -> None:
        self.send(self.enc.heartbeat_encode(mav.MAV_TYPE_GCS, mav.MAV_AUTOPILOT_INVALID, 0, 0, mav.MAV_STATE_ACTIVE))

    def command_long(self, command: int, params: tuple[float, ...], confirmation: int = 0) -> None:
        p = tuple(params) + (0.0,) * (7 - len(params))
        self.send(self.enc.command_long_encode(self.sysid, 1, command, confirmation, *p))

    def command_int(
        self, command: int, frame: int, params: tuple[float, float, float, float], x: int, y: int, z: float
    ) -> None:
        self.send(self.enc.command_int_encode(self.sysid, 1, frame, command, 0, 0, *params, x, y, z))

    # ------------------------------------------------------------------------------------------ input
    def on_readable(self) -> None:
        """Read what is waiting (bounded, so one flooding vehicle cannot starve the others) and dispatch it."""
        for _ in range(MAX_READS):
            try:
                if self.endpoint.scheme == "udpin":
                    data, addr = self.sock.recvfrom(65536)
                    if self._peer is None:
                        self._peer = addr
                    elif addr != self._peer:
                        self.fault("datagram from an unknown address", str(addr))
                        continue
                else:
                    data = self.sock.recv(65536)
            except (BlockingIOError, InterruptedError):
                return
            except ConnectionRefusedError:
                self.fault("vehicle port closed", str(self.endpoint))
                return
            except OSError as err:
                self.fault("receive failed", err.strerror or str(err))
                return
            if self.endpoint.scheme == "tcp" and not data:
                self.fault("vehicle closed the TCP connection", str(self.endpoint))
                return
            if self.loss is not None and self.loss.drop():
                continue
            msgs, bad = d.decode(data, self.parser)
            if bad:
                self.fault("undecodable bytes (garbage, truncated packet or bad CRC)", f"{len(data)} bytes")
            for m in msgs:
                self._dispatch(m)

    def _dispatch(self, m: Any) -> None:
        if m.get_srcSystem() != self.sysid:
            self.fault("message from another system id", f"{m.get_type()} from system {m.get_srcSystem()}")
            return
        target = getattr(m, "target_system", 0)
        if target not in (0, d.GCS_SYSTEM_ID):
            return  # for another ground station on the same link
        self.received += 1
        kind = m.get_type()
        now = time.monotonic()
        t = self.tel
        try:
            if kind == "HEARTBEAT":
                if m.get_srcComponent() != d.AUTOPILOT_COMPONENT_ID or m.type == mav.MAV_TYPE_GCS:
                    return
                t.heartbeat_wall_s = now
                t.custom_mode = int(m.custom_mode)
                t.armed = bool(m.base_mode & mav.MAV_MODE_FLAG_SAFETY_ARMED)
                t.mav_type = int(m.type)
            elif kind == "GLOBAL_POSITION_INT":
                if not (abs(m.lat) <= 90e7 and abs(m.lon) <= 180e7):
                    self.fault("position out of range", f"{m.lat}, {m.lon}")
                    return
                t.time_boot_s = m.time_boot_ms / 1000.0
                t.lat_e7, t.lon_e7, t.rel_alt_m = int(m.lat), int(m.lon), m.relative_alt / 1000.0
                t.v_ned_m_s = (m.vx / 100.0, m.vy / 100.0, m.vz / 100.0)
                t.position_wall_s = now
                t.positions += 1
            elif kind == "ATTITUDE":
                if all(math.isfinite(v) for v in (m.roll, m.pitch, m.yaw)):
                    t.roll_rad, t.pitch_rad, t.yaw_rad = m.roll, m.pitch, m.yaw
            elif kind == "VFR_HUD":
                if math.isfinite(m.airspeed) and math.isfinite(m.groundspeed):
                    t.airspeed_m_s, t.groundspeed_m_s = m.airspeed, m.groundspeed
            elif kind == "SYS_STATUS":
                t.battery_pct = int(m.battery_remaining)
            elif kind == "COMMAND_ACK":
                self.acks[int(m.command)] = (int(m.result), now)
            elif kind in ("MISSION_REQUEST_INT", "MISSION_REQUEST"):
                self._on_mission_request(int(m.seq), now)
            elif kind == "MISSION_ACK":
                self._on_mission_ack(int(m.type), now)
        except (AttributeError, TypeError, ValueError) as err:
            self.fault("malformed message", f"{kind}: {err}")

    # ------------------------------------------------------------------------------------------ missions
    def start_upload(self, items: list[Any]) -> MissionUpload:
        """Begin uploading ``items`` (MISSION_ITEM_INT messages, seq 0..n-1); progress through :meth:`poll_upload`."""
        # before the first sample, three times a command's round trip on this link (RFC 6298's 1 s is for paths
        # nothing is known of)
        up = MissionUpload(items, initial_rto_s=None if self.rtt_s is None else 3.0 * self.rtt_s)
        self.upload = up
        self._send_upload(self.enc.mission_count_encode(self.sysid, 1, len(items)), time.monotonic())
        return up

    def _send_upload(self, msg: Any, now: float) -> None:
        up = self.upload
        assert up is not None
        up.last_sent, up.sent_at = msg, now
        self.send(msg)

    def _on_mission_request(self, seq: int, now: float) -> None:
        up = self.upload
        if up is None or up.result is not None:
            self.fault("mission request without an upload", f"seq {seq}")
            return
        if not 0 <= seq < len(up.items):
            self.fault("mission request out of range", f"seq {seq} of {len(up.items)}")
            return
        if up.tries == 0:
            up.sample(now)
        up.tries = 0
        up.requests += 1
        self._send_upload(up.items[seq], now)

    def _on_mission_ack(self, result: int, now: float) -> None:
        up = self.upload
        if up is None or up.result is not None:
            return  # a repeated ACK
        up.result = result
        up.finished = now
        if result != d.MISSION_ACCEPTED:
            self.fault("mission refused", f"MISSION_ACK type {result}")

    def poll_upload(self, now: float) -> None:
        """Retransmit after the timeout; give up (result ERROR) after ``max_tries`` silent timeouts."""
        up = self.upload
        if up is None or up.result is not None or now - up.sent_at < up.rto_s:
            return
        if up.tries >= up.max_tries:
            up.result = d.MISSION_ERROR
            up.finished = now
            self.fault("mission upload timed out", f"no answer after {up.tries} retransmissions")
            return
        up.tries += 1
        up.resends += 1
        self._send_upload(up.last_sent, now)
