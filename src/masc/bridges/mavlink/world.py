"""A :class:`~masc.runtime.world.World` of MAVLink vehicles: the loop's five calls over one link per UAV.

* ``own(i)`` is vehicle ``i``'s :class:`VehicleState` from its telemetry, in the scenario's ENU frame (all
  positions converted in one vectorised call per step, :mod:`.frames`);
* ``apply(commands, dt)`` sends each agent's :class:`GuidedTarget` (``SET_POSITION_TARGET_GLOBAL_INT`` to a
  copter; ``MAV_CMD_DO_REPOSITION`` as ``COMMAND_INT`` to a plane, ArduPlane's guided "fly to and loiter"),
  with ``MAV_CMD_DO_CHANGE_SPEED`` when the speed changes, then waits until every live vehicle's clock
  (``GLOBAL_POSITION_INT.time_boot_ms``) has advanced ``dt``, serving every link meanwhile;
* ``begin_step`` checks the links: no ``HEARTBEAT`` for ``link_timeout_s`` (wall clock) is a link loss,
  reported in :attr:`MavlinkWorld.lost` for the runner to fail the UAV's agent; a vehicle heard again rejoins.

:meth:`MavlinkWorld.prepare` does what a ground station does first, on every link at once: wait for the
heartbeat, set the telemetry rates (``MAV_CMD_SET_MESSAGE_INTERVAL``), switch to GUIDED, arm and take off
where needed, each command acknowledged (``COMMAND_ACK``) or retried ``retries`` times, and upload each UAV's
mission. A vehicle that never answers is reported, not waited for forever.
"""

from __future__ import annotations

import logging
import math
import selectors
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.frames import E7, Home
from masc.bridges.mavlink.link import VehicleLink

log = logging.getLogger(__name__)
mav = d.mavlink
TELEMETRY = (
    mav.MAVLINK_MSG_ID_GLOBAL_POSITION_INT,
    mav.MAVLINK_MSG_ID_ATTITUDE,
    mav.MAVLINK_MSG_ID_VFR_HUD,
    mav.MAVLINK_MSG_ID_SYS_STATUS,
)


@dataclass(frozen=True)
class GuidedTarget:
    """An agent's command: fly to (and hold or circle) ``xyz_m`` (ENU) at ``speed_m_s``."""

    xyz_m: tuple[float, float, float]
    speed_m_s: float


@dataclass(frozen=True)
class VehicleState:
    """What an agent knows of its own vehicle (ENU m, m/s; yaw clockwise from North; vehicle clock)."""

    t_s: float
    xyz_m: tuple[float, float, float]
    v_enu_m_s: tuple[float, float, float]
    yaw_rad: float
    airspeed_m_s: float
    armed: bool
    mode: str
    linked: bool


@dataclass(frozen=True)
class BridgeOptions:
    """Timeouts and rates of the bridge (seconds are wall-clock unless said otherwise)."""

    telemetry_hz: float = 10.0  # in the vehicle's time
    link_timeout_s: float = 3.0
    heartbeat_period_s: float = 1.0
    ack_timeout_s: float = 0.5
    retries: int = 3
    takeoff_alt_m: float = 30.0
    step_timeout_s: float = 5.0
    ready_timeout_s: float = 10.0


@dataclass
class LinkReport:
    """What happened on one link during a run."""

    label: str
    lost_at_s: list[float] = field(default_factory=list)
    rejoined_at_s: list[float] = field(default_factory=list)
    unacked: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)


class Links:
    """Every link's socket in one selector; :meth:`pump` serves them all, and sends the GCS heartbeats."""

    def __init__(self, links: Sequence[VehicleLink], heartbeat_period_s: float = 1.0) -> None:
        self.links = list(links)
        self.sel = selectors.DefaultSelector()
        for link in self.links:
            self.sel.register(link.sock, selectors.EVENT_READ, link)
        self.heartbeat_period_s = heartbeat_period_s
        self._next_hb = 0.0

    def pump(self, timeout_s: float) -> None:
        now = time.monotonic()
        if now >= self._next_hb:
            for link in self.links:
                link.heartbeat()
            self._next_hb = now + self.heartbeat_period_s
        for key, _ in self.sel.select(max(timeout_s, 0.0)):
            key.data.on_readable()
        now = time.monotonic()
        for link in self.links:
            link.poll_upload(now)

    def until(self, done: Callable[[], bool], timeout_s: float, slice_s: float = 0.005) -> bool:
        """Serve the links until ``done()`` or ``timeout_s``; always reads what is waiting at least once."""
        end = time.monotonic() + timeout_s
        self.pump(0.0)
        while not done():
            left = end - time.monotonic()
            if left <= 0:
                return False
            self.pump(min(slice_s, left))
        return True

    def close(self) -> None:
        self.sel.close()
        for link in self.links:
            link.close()


def command_all(
    links: Links,
    which: Sequence[int],
    command: int,
    send: Callable[[VehicleLink, int], None],
    timeout_s: float,
    retries: int,
) -> dict[int, int | None]:
    """Send a command on the links ``which`` at once; each link's COMMAND_ACK result, None if never acked.

    ``send(link, confirmation)`` sends it once; a link without an ack within ``timeout_s`` gets it again
    (``confirmation`` counting up, as MAVLink asks) until ``retries`` retransmissions are spent.
    """
    result: dict[int, int | None] = {}
    sent: dict[int, tuple[float, int]] = {}
    for i in which:
        send(links.links[i], 0)
        sent[i] = (time.monotonic(), 0)
    while len(result) < len(which):
        links.pump(0.002)
        now = time.monotonic()
        for i in which:
            if i in result:
                continue
            link = links.links[i]
            t0, tries = sent[i]
            ack = link.acks.get(command)
            if ack is not None and ack[1] >= t0 - 1e-9:
                result[i] = ack[0]
                if tries == 0:
                    link.rtt_s = ack[1] - t0
            elif now - t0 > timeout_s:
                if tries >= retries:
                    result[i] = None
                    link.fault("vehicle never acknowledged", f"command {command} after {tries + 1} sends")
                else:
                    send(link, tries + 1)
                    sent[i] = (now, tries + 1)
    return result


def _interval_sender(msg_id: int, interval_us: float) -> Callable[[VehicleLink, int], None]:
    def send(link: VehicleLink, confirmation: int) -> None:
        link.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, (msg_id, interval_us), confirmation)

    return send


class MavlinkWorld:
    """The loop's world over MAVLink links (see the module docstring)."""

    def __init__(self, links: Sequence[VehicleLink], home: Home, options: BridgeOptions | None = None) -> None:
        self.opts = options or BridgeOptions()
        self.links = Links(links, self.opts.heartbeat_period_s)
        self.n = len(links)
        self.home = home
        self.reports = [LinkReport(link.label) for link in links]
        self.lost = np.zeros(self.n, dtype=bool)
        self._enu = np.zeros((self.n, 3))
        self._t0 = np.zeros(self.n)
        self._k = 0
        self._sent: list[tuple[GuidedTarget, float] | None] = [None] * self.n
        self._speed: list[float | None] = [None] * self.n
        self.steps = 0

    # ------------------------------------------------------------------------------------------ set-up
    def _note(self, results: dict[int, int | None], what: str) -> list[int]:
        ok = []
        for i, r in results.items():
            if r is None:
                self.reports[i].unacked.append(what)
            elif r != d.ACCEPTED:
                self.reports[i].refused.append(f"{what}: {d.RESULT_NAMES.get(r, r)}")
                log.warning("%s: %s refused (%s)", self.links.links[i].label, what, d.RESULT_NAMES.get(r, r))
            else:
                ok.append(i)
        return ok

    def prepare(self, missions: Sequence[list[Any] | None] | None = None) -> list[int]:
        """Heartbeats, rates, GUIDED, arm, take-off, missions (module docstring); the links ready to fly."""
        o = self.opts
        links = self.links.links
        self.links.until(lambda: all(lk.tel.heartbeat_wall_s is not None for lk in links), o.ready_timeout_s)
        alive = [i for i, lk in enumerate(links) if lk.tel.heartbeat_wall_s is not None]
        for i in set(range(self.n)) - set(alive):
            self.reports[i].unacked.append("heartbeat")
            links[i].fault("no heartbeat", f"within {o.ready_timeout_s:g} s")
        interval_us = 1e6 / o.telemetry_hz
        for msg_id in TELEMETRY:
            res = command_all(
                self.links,
                alive,
                mav.MAV_CMD_SET_MESSAGE_INTERVAL,
                _interval_sender(msg_id, interval_us),
                o.ack_timeout_s,
                o.retries,
            )
            self._note(res, f"SET_MESSAGE_INTERVAL {msg_id}")
        modes = {i: d.modes_of("quad" if links[i].tel.mav_type == mav.MAV_TYPE_QUADROTOR else "sbiii") for i in alive}
        ready = self._note(
            command_all(
                self.links,
                alive,
                mav.MAV_CMD_DO_SET_MODE,
                lambda lk, c: lk.command_long(
                    mav.MAV_CMD_DO_SET_MODE,
                    (mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, modes[links.index(lk)]["GUIDED"]),
                    c,
                ),
                o.ack_timeout_s,
                o.retries,
            ),
            "mode GUIDED",
        )
        unarmed = [i for i in ready if not links[i].tel.armed]
        armed = self._note(
            command_all(
                self.links,
                unarmed,
                mav.MAV_CMD_COMPONENT_ARM_DISARM,
                lambda lk, c: lk.command_long(mav.MAV_CMD_COMPONENT_ARM_DISARM, (1.0,), c),
                o.ack_timeout_s,
                o.retries,
            ),
            "arm",
        )
        on_ground = [i for i in armed if links[i].tel.rel_alt_m < 1.0]
        self._note(
            command_all(
                self.links,
                on_ground,
                mav.MAV_CMD_NAV_TAKEOFF,
                lambda lk, c: lk.command_long(mav.MAV_CMD_NAV_TAKEOFF, (0, 0, 0, 0, 0, 0, o.takeoff_alt_m), c),
                o.ack_timeout_s,
                o.retries,
            ),
            "takeoff",
        )
        ready = [i for i in ready if i in armed or i not in unarmed]  # in GUIDED and armed
        if missions is not None:
            self.upload(missions, ready)
        self.links.until(lambda: all(links[i].tel.time_boot_s is not None for i in ready), o.ready_timeout_s)
        for i in range(self.n):
            t = links[i].tel.time_boot_s
            self._t0[i] = t if t is not None else 0.0
        return sorted(i for i in ready if links[i].tel.time_boot_s is not None)

    def upload(
        self, missions: Sequence[list[Any] | None], which: Sequence[int], timeout_s: float = 30.0
    ) -> dict[int, int | None]:
        """Upload each link's mission (MISSION_ITEM_INT lists) concurrently; each MISSION_ACK type, None on timeout."""
        links = self.links.links
        todo = [i for i in which if missions[i]]
        for i in todo:
            links[i].start_upload(list(missions[i] or []))

        def done() -> bool:
            return all(links[i].upload is not None and links[i].upload.result is not None for i in todo)  # type: ignore[union-attr]

        self.links.until(done, timeout_s)
        out: dict[int, int | None] = {}
        for i in todo:
            up = links[i].upload
            out[i] = None if up is None else up.result
            if out[i] is None:
                self.reports[i].unacked.append("mission upload")
            elif out[i] != d.MISSION_ACCEPTED:
                self.reports[i].refused.append(f"mission upload: MISSION_ACK {out[i]}")
        return out

    def mission_items(self, i: int, points: Sequence[tuple[float, float, float, float]]) -> list[Any]:
        """A mission of ``(x, y, z, loiter_s)`` points (ENU) as MISSION_ITEM_INT: item 0 home, then one item each."""
        enc = self.links.links[i].enc
        sysid = self.links.links[i].sysid
        wire = self.home.to_wire(np.array([p[:3] for p in points]).reshape(-1, 3))
        rel = mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
        home = (round(self.home.lat_deg * E7), round(self.home.lon_deg * E7))
        items = [
            enc.mission_item_int_encode(
                sysid, 1, 0, mav.MAV_FRAME_GLOBAL_INT, 16, 0, 1, 0, 0, 0, 0, *home, self.home.alt_m
            )
        ]
        for k, (p, w) in enumerate(zip(points, wire, strict=True)):
            cmd = mav.MAV_CMD_NAV_LOITER_TIME if p[3] > 0 else mav.MAV_CMD_NAV_WAYPOINT
            items.append(
                enc.mission_item_int_encode(
                    sysid, 1, k + 1, rel, cmd, 0, 1, float(p[3]), 0, 0, 0, int(w[0]), int(w[1]), float(p[2])
                )
            )
        return items

    # ------------------------------------------------------------------------------------------ the loop's calls
    def begin_step(self, k: int, t: float) -> None:
        self._k = k
        self.links.pump(0.0)  # read the heartbeats that are waiting before judging any link lost
        now = time.monotonic()
        for i, link in enumerate(self.links.links):
            hb = link.tel.heartbeat_wall_s
            silent = hb is None or now - hb > self.opts.link_timeout_s
            if silent and not self.lost[i]:
                self.lost[i] = True
                self.reports[i].lost_at_s.append(t)
                link.fault("link lost", f"no heartbeat for {self.opts.link_timeout_s:g} s at t = {t:.1f} s")
            elif not silent and self.lost[i]:
                self.lost[i] = False
                self.reports[i].rejoined_at_s.append(t)
                log.warning("%s: link back at t = %.1f s; the UAV rejoins", link.label, t)
        tel = [lk.tel for lk in self.links.links]
        self._enu = self.home.from_wire(
            np.array([x.lat_e7 if x.time_boot_s is not None else round(self.home.lat_deg * E7) for x in tel]),
            np.array([x.lon_e7 if x.time_boot_s is not None else round(self.home.lon_deg * E7) for x in tel]),
            np.array([x.rel_alt_m for x in tel]),
        ).reshape(self.n, 3)

    def own(self, i: int) -> VehicleState:
        link = self.links.links[i]
        x = link.tel
        vn, ve, vd = x.v_ned_m_s
        p = self._enu[i]
        mode = (
            "?"
            if x.custom_mode is None
            else d.mode_name("quad" if x.mav_type == mav.MAV_TYPE_QUADROTOR else "sbiii", x.custom_mode)
        )
        t = (x.time_boot_s or 0.0) - self._t0[i]
        return VehicleState(
            t,
            (float(p[0]), float(p[1]), float(p[2])),
            (ve, vn, -vd),
            x.yaw_rad,
            x.airspeed_m_s,
            x.armed,
            mode,
            not self.lost[i],
        )

    def sense(self, t: float, i: int) -> Any:
        return None

    def positions(self) -> np.ndarray:
        return self._enu.copy()

    def apply(self, commands: list[Any], dt: float) -> None:
        links = self.links.links
        now = time.monotonic()
        due = [i for i, cmd in enumerate(commands) if self._due(i, cmd, now)]
        if due:  # every target to WGS84 in one vectorised call
            wire = self.home.to_wire(np.array([commands[i].xyz_m for i in due], dtype=float).reshape(-1, 3))
            for i, w in zip(due, wire, strict=True):
                self._command(i, commands[i], (int(w[0]), int(w[1])), now)
        target = self._t0 + (self._k + 1) * dt
        live = [i for i in range(self.n) if not self.lost[i] and links[i].tel.time_boot_s is not None]

        timeout = self.opts.link_timeout_s

        def caught_up() -> bool:
            now = time.monotonic()
            return all(
                (links[i].tel.time_boot_s or 0.0) >= target[i] - 1e-6
                or now - (links[i].tel.heartbeat_wall_s or 0.0) > timeout  # going silent: not waited for
                for i in live
            )

        self.links.until(caught_up, self.opts.step_timeout_s, slice_s=0.002)
        self.steps += 1

    def _due(self, i: int, cmd: Any, now: float) -> bool:
        """Whether agent i's command goes out now: a live link, and a new target (else a refresh once a second)."""
        if not isinstance(cmd, GuidedTarget) or self.lost[i] or self.links.links[i].tel.time_boot_s is None:
            return False
        last = self._sent[i]
        return last is None or math.dist(last[0].xyz_m, cmd.xyz_m) > 0.5 or now - last[1] >= 1.0

    def _command(self, i: int, cmd: GuidedTarget, wire: tuple[int, int], now: float) -> None:
        link = self.links.links[i]
        plane = link.tel.mav_type != mav.MAV_TYPE_QUADROTOR
        if self._speed[i] is None or abs(cmd.speed_m_s - (self._speed[i] or 0.0)) > 0.2:
            link.command_long(mav.MAV_CMD_DO_CHANGE_SPEED, (0.0 if plane else 1.0, cmd.speed_m_s, -1.0))
            self._speed[i] = cmd.speed_m_s
        if plane:
            link.command_int(
                mav.MAV_CMD_DO_REPOSITION,
                mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                (-1.0, float(mav.MAV_DO_REPOSITION_FLAGS_CHANGE_MODE), 0.0, math.nan),
                int(wire[0]),
                int(wire[1]),
                float(cmd.xyz_m[2]),
            )
        else:
            mask = 0b110111111000  # position only
            link.send(
                link.enc.set_position_target_global_int_encode(
                    0,
                    link.sysid,
                    1,
                    mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                    mask,
                    int(wire[0]),
                    int(wire[1]),
                    float(cmd.xyz_m[2]),
                    0,
                    0,
                    0,
                    0,
                    0,
                    0,
                    0,
                    0,
                )
            )
        self._sent[i] = (cmd, now)

    def close(self) -> None:
        self.links.close()

    def faults(self) -> dict[str, dict[str, int]]:
        return {lk.label: dict(lk.faults) for lk in self.links.links if lk.faults}
