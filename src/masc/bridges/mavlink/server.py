"""The vehicle simulator's sockets: each simulated vehicle on its own port, UDP and TCP, one clock for all.

``masc mavlink vehicle --port P --count N`` runs vehicles with system ids ``sysid .. sysid + N - 1`` on ports
``P .. P + N - 1``. Each listens for UDP datagrams and TCP connections on its port (as ArduPilot SITL's serial
ports do): a client sends first (its heartbeat) and from then on gets the vehicle's telemetry. Up to
``MAX_PEERS`` UDP peers and as many TCP clients per vehicle are served; a UDP peer silent for ``peer_timeout_s``
is dropped, and a new peer beyond the limit replaces the longest-silent one, so no client can lock others out.

A tick every ``1 / tick_hz`` wall seconds advances every vehicle by ``speedup / tick_hz`` simulated seconds,
converts all positions to WGS84 in one vectorised call, and sends each vehicle's due telemetry (stream rates are
in simulated time, as SITL's scheduler runs on simulated time). Commands are answered when they arrive, not at
the next tick.

A datagram is decoded on its own (:func:`masc.bridges.mavlink.dialect.decode`); garbage, truncated packets
and bad CRCs are counted per vehicle (``bad_datagrams``), the first logged; the vehicle keeps flying.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.autopilot import Autopilot, AutopilotConfig, step_together
from masc.bridges.mavlink.frames import Home
from masc.bridges.mavlink.vehicle import SimulatedVehicle
from masc.core.errors import DeviceError

log = logging.getLogger(__name__)
MAX_PEERS = 8
MAX_TCP_BUFFER = 1 << 16


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle of a simulator: its system id, port and flight-controller set-up."""

    sysid: int
    port: int
    autopilot: AutopilotConfig = field(default_factory=AutopilotConfig)


@dataclass(frozen=True)
class ServerConfig:
    host: str = "127.0.0.1"
    home: Home = field(default_factory=Home)
    tick_hz: float = 50.0
    speedup: float = 1.0
    peer_timeout_s: float = 10.0
    request_timeout_s: float = 0.5

    def __post_init__(self) -> None:
        if not 1.0 <= self.tick_hz <= 1000.0:
            raise ValueError(f"tick_hz must be within 1..1000, got {self.tick_hz}")
        if not 0.0 < self.speedup <= 1000.0:
            raise ValueError(f"speedup must be within (0, 1000], got {self.speedup}")


class _Udp(asyncio.DatagramProtocol):
    def __init__(self, endpoint: _Endpoint) -> None:
        self.ep = endpoint

    def connection_made(self, transport: Any) -> None:
        self.ep.udp = transport

    def datagram_received(self, data: bytes, addr: Any) -> None:
        self.ep.on_datagram(data, ("udp", addr))

    def error_received(self, exc: Exception) -> None:  # ICMP port unreachable from a peer that went away
        self.ep.vehicle.fault("socket error", repr(exc))


def _protocol_factory(ep: _Endpoint) -> Callable[[], _Udp]:
    return lambda: _Udp(ep)


class _Endpoint:
    """One vehicle's sockets and peers."""

    def __init__(self, vehicle: SimulatedVehicle, peer_timeout_s: float) -> None:
        self.vehicle = vehicle
        self.udp: Any = None
        self.udp_peers: dict[Any, float] = {}
        self.tcp_peers: dict[Any, asyncio.StreamWriter] = {}
        self.peer_timeout_s = peer_timeout_s
        self.bad_datagrams = 0
        self.datagrams = 0

    def reply_to(self, peer: Any) -> Any:
        kind, addr = peer
        if kind == "udp":
            return lambda data: self.udp.sendto(data, addr) if self.udp is not None else None
        writer = self.tcp_peers.get(addr)
        return (lambda data: writer.write(data)) if writer is not None else (lambda data: None)

    def on_datagram(self, data: bytes, peer: Any, parser: d.MAVLink | None = None) -> None:
        self.datagrams += 1
        if peer[0] == "udp":
            self._remember(peer[1])
        msgs, bad = d.decode(data, parser)
        if bad:
            self.bad_datagrams += bad
            self.vehicle.fault("undecodable bytes (garbage, truncated packet or bad CRC)", f"{len(data)} bytes")
        reply = self.reply_to(peer)
        for m in msgs:
            self.vehicle.handle(m, peer, reply)

    def _remember(self, addr: Any) -> None:
        now = time.monotonic()
        if addr not in self.udp_peers and len(self.udp_peers) >= MAX_PEERS:
            oldest = min(self.udp_peers, key=self.udp_peers.__getitem__)
            del self.udp_peers[oldest]
        self.udp_peers[addr] = now

    def broadcast(self, packets: list[bytes]) -> None:
        if not packets:
            return
        now = time.monotonic()
        for addr, seen in list(self.udp_peers.items()):
            if now - seen > self.peer_timeout_s:
                del self.udp_peers[addr]
                continue
            for p in packets:
                self.udp.sendto(p, addr)
        blob = b"".join(packets)
        for w in list(self.tcp_peers.values()):
            if w.transport.get_write_buffer_size() < MAX_TCP_BUFFER:  # a stalled client loses telemetry, not us
                w.write(blob)

    async def serve_tcp(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        addr = writer.get_extra_info("peername")
        if len(self.tcp_peers) >= MAX_PEERS:
            writer.close()
            return
        self.tcp_peers[addr] = writer
        parser = d.MAVLink(None)
        try:
            while True:
                data = await reader.read(4096)
                if not data:
                    break
                self.on_datagram(data, ("tcp", addr), parser)
        except (ConnectionError, OSError):
            pass
        finally:
            self.tcp_peers.pop(addr, None)
            writer.close()


class VehicleServer:
    """Simulated vehicles on their ports (see the module docstring). ``await start()``, ``await stop()``."""

    def __init__(self, specs: list[VehicleSpec], cfg: ServerConfig | None = None) -> None:
        self.cfg = cfg or ServerConfig()
        ids = [s.sysid for s in specs]
        if len(set(ids)) != len(ids):
            raise ValueError("vehicles need distinct system ids")
        self.specs = specs
        self.vehicles = [
            SimulatedVehicle(
                Autopilot(replace(s.autopilot, home=self.cfg.home)),
                s.sysid,
                request_timeout_s=self.cfg.request_timeout_s,
            )
            for s in specs
        ]
        self.endpoints = [_Endpoint(v, self.cfg.peer_timeout_s) for v in self.vehicles]
        self.ports: list[int] = []
        self._servers: list[asyncio.Server] = []
        self._tick: asyncio.Task[None] | None = None
        self.ticks = 0
        self.tick_errors = 0

    async def start(self) -> VehicleServer:
        loop = asyncio.get_running_loop()
        try:
            for spec, ep in zip(self.specs, self.endpoints, strict=True):
                udp, _ = await loop.create_datagram_endpoint(
                    _protocol_factory(ep), local_addr=(self.cfg.host, spec.port)
                )
                port = int(udp.get_extra_info("sockname")[1])
                self._servers.append(await asyncio.start_server(ep.serve_tcp, self.cfg.host, port))
                self.ports.append(port)
        except OSError as err:
            await self.stop()
            raise DeviceError(f"cannot listen on {self.cfg.host}:{spec.port}: {err.strerror or err}") from None
        self._update_positions()
        self._tick = asyncio.create_task(self._run(), name="mavlink-vehicles")
        return self

    def _update_positions(self) -> None:
        pos = np.array([v.ap.position for v in self.vehicles]).reshape(-1, 3)
        wire = self.cfg.home.to_wire(pos)
        for v, w in zip(self.vehicles, wire, strict=True):
            v.lla_wire = w

    async def _run(self) -> None:
        period = 1.0 / self.cfg.tick_hz
        dt_sim = self.cfg.speedup * period
        next_t = time.monotonic()
        while True:
            try:
                self._tick_once(dt_sim)
            except Exception:  # a bug in one tick must not stop the vehicles' clock for every client
                self.tick_errors += 1
                if self.tick_errors == 1:
                    log.exception("vehicle simulator: error in a tick; further ones are counted, not logged")
            self.ticks += 1
            next_t += period
            delay = next_t - time.monotonic()
            if delay < -1.0:  # far behind (a loaded machine): skip ahead rather than burst
                next_t = time.monotonic()
            await asyncio.sleep(max(delay, 0.0))

    def _tick_once(self, dt_sim: float) -> None:
        step_together([v.ap for v in self.vehicles], dt_sim)
        for v in self.vehicles:
            v.after_step()
            v.check_upload()
        self._update_positions()
        for v, ep in zip(self.vehicles, self.endpoints, strict=True):
            ep.broadcast(v.due_telemetry(0.5 * dt_sim))

    async def stop(self) -> None:
        if self._tick is not None:
            self._tick.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._tick
            self._tick = None
        for ep in self.endpoints:
            for w in list(ep.tcp_peers.values()):
                w.close()
            if ep.udp is not None:
                ep.udp.close()
                ep.udp = None
        for s in self._servers:
            s.close()
            with contextlib.suppress(Exception):
                await s.wait_closed()
        self._servers = []

    def stats(self) -> dict[str, Any]:
        return {
            "datagrams": sum(e.datagrams for e in self.endpoints),
            "bad_datagrams": sum(e.bad_datagrams for e in self.endpoints),
            "faults": {f"{v.sysid}": dict(v.faults) for v in self.vehicles if v.faults},
            "ticks": self.ticks,
            "tick_errors": self.tick_errors,
        }


class BackgroundVehicles:
    """A :class:`VehicleServer` on its own event loop in a daemon thread: ``with BackgroundVehicles(specs) as s``.

    For the in-process simulated vehicles of ``masc mavlink fly`` and for tests; ``stop`` (or leaving the
    ``with``) closes every socket and ends the thread.
    """

    def __init__(self, specs: list[VehicleSpec], cfg: ServerConfig | None = None) -> None:
        self.server = VehicleServer(specs, cfg)
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._loop.run_forever, name="mavlink-vehicles", daemon=True)

    @property
    def ports(self) -> list[int]:
        return self.server.ports

    def call(self, fn: Any, *args: Any) -> Any:
        """Run ``fn(*args)`` on the server's loop (the vehicles' state is only touched there) and return its result."""

        async def run() -> Any:
            return fn(*args)

        return asyncio.run_coroutine_threadsafe(run(), self._loop).result(timeout=10.0)

    def start(self) -> BackgroundVehicles:
        self._thread.start()
        try:
            asyncio.run_coroutine_threadsafe(self.server.start(), self._loop).result(timeout=10.0)
        except BaseException:
            self.stop()
            raise
        return self

    def stop(self) -> None:
        if self._thread.is_alive():
            with contextlib.suppress(Exception):
                asyncio.run_coroutine_threadsafe(self.server.stop(), self._loop).result(timeout=10.0)
            self._loop.call_soon_threadsafe(self._loop.stop)
            self._thread.join(timeout=10.0)
        if not self._loop.is_running():
            self._loop.close()

    def __enter__(self) -> BackgroundVehicles:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
