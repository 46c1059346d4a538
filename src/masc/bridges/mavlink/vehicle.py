"""A simulated vehicle's MAVLink side: what it answers to each message, and the telemetry it streams.

One :class:`SimulatedVehicle` is one MAVLink system (``sysid``, component 1) around an
:class:`~masc.bridges.mavlink.autopilot.Autopilot`. The sockets are :mod:`masc.bridges.mavlink.server`'s;
here a decoded message comes in with the peer it came from, and packed bytes go out through ``reply``
(that peer) or into :meth:`SimulatedVehicle.due_telemetry` (every peer).

Protocols, as ArduPilot answers them:

* commands (``COMMAND_LONG`` and ``COMMAND_INT``) get one ``COMMAND_ACK`` each, repeated for a retransmission;
  ``SET_MODE`` is acknowledged with ``command = 11`` (its message id), as ArduPilot does;
* ``MAV_CMD_SET_MESSAGE_INTERVAL`` sets a stream's interval (``-1`` off, ``0`` default), in simulated time;
  ``MAV_CMD_REQUEST_MESSAGE`` sends one message once;
* mission upload: ``MISSION_COUNT`` -> ``MISSION_REQUEST_INT`` (seq 0..n-1, re-requested after
  ``request_timeout_s`` without the item, at most ``request_retries`` times) -> ``MISSION_ITEM_INT`` -> ...
  -> ``MISSION_ACK``. An item out of order is not stored and the expected one is requested again; a repeat of
  the last item after the ACK gets the ACK again (the first was lost). One upload at a time: another peer's
  ``MISSION_COUNT`` meanwhile is denied. Download (``MISSION_REQUEST_LIST``) and ``MISSION_CLEAR_ALL`` too.

Faults (a message for another system, a guided target outside GUIDED, an unknown command, an item out of
order) are counted in :attr:`SimulatedVehicle.faults` and logged once per kind; nothing raises.
"""

from __future__ import annotations

import logging
import math
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.autopilot import FORCE_MAGIC, NAV_COMMANDS, Autopilot, MissionItem
from masc.bridges.mavlink.frames import E7

log = logging.getLogger(__name__)
mav = d.mavlink
Reply = Callable[[bytes], None]
MAX_MISSION_ITEMS = 1000
STREAMED = tuple(d.TELEMETRY_DEFAULT_US)


@dataclass
class _Upload:
    peer: Any
    count: int
    items: list[MissionItem] = field(default_factory=list)
    last_request_wall_s: float = 0.0
    retries: int = 0


class SimulatedVehicle:
    """One MAVLink system (see the module docstring)."""

    def __init__(
        self,
        autopilot: Autopilot,
        sysid: int,
        request_timeout_s: float = 0.5,
        request_retries: int = 10,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        if not 1 <= sysid <= 254:
            raise ValueError(f"system id must be 1..254, got {sysid}")
        self.ap = autopilot
        self.sysid = sysid
        self.enc = d.MAVLink(None, srcSystem=sysid, srcComponent=d.AUTOPILOT_COMPONENT_ID)
        self.enc.robust_parsing = True
        self.request_timeout_s = request_timeout_s
        self.request_retries = request_retries
        self.clock = clock
        self.intervals_s: dict[int, float | None] = {m: us / 1e6 for m, us in d.TELEMETRY_DEFAULT_US.items()}
        self.next_due_s: dict[int, float] = dict.fromkeys(STREAMED, 0.0)
        self.upload: _Upload | None = None
        self.completed: tuple[Any, int, float] | None = None  # (peer, count, wall time) of the last upload
        self.faults: Counter[str] = Counter()
        self.handled: Counter[str] = Counter()
        self.lla_wire = np.zeros(3, dtype=np.int64)  # lat, lon (1e-7 deg), height above home (mm); set per tick
        self.pending: list[bytes] = []  # one-off messages for every peer (MISSION_ITEM_REACHED, ...)
        self._upload_reply: Reply = lambda _b: None
        self._upload_src: tuple[int, int] = (0, 0)

    # ------------------------------------------------------------------------------------------ faults
    def fault(self, kind: str, detail: str) -> None:
        """Count a fault; log the first of each kind (a flood of bad input must not flood the log)."""
        self.faults[kind] += 1
        if self.faults[kind] == 1:
            log.warning("vehicle %d: %s (%s); further ones are counted, not logged", self.sysid, kind, detail)

    def _pack(self, msg: Any) -> bytes:
        return bytes(msg.pack(self.enc))

    def _ack(self, reply: Reply, command: int, result: int, src: Any) -> None:
        reply(
            self._pack(self.enc.command_ack_encode(command, result, 0, 0, src.get_srcSystem(), src.get_srcComponent()))
        )

    # ------------------------------------------------------------------------------------------ input
    def handle(self, msg: Any, peer: Any, reply: Reply) -> None:
        """React to one decoded message from ``peer``; never raises."""
        try:
            self._handle(msg, peer, reply)
        except Exception as err:  # a bug on one message must not take the vehicle down
            log.exception("vehicle %d: error handling %s", self.sysid, msg.get_type())
            self.fault("handler error", repr(err))

    def _handle(self, msg: Any, peer: Any, reply: Reply) -> None:
        kind = msg.get_type()
        if msg.get_srcSystem() == self.sysid:
            self.fault("message from our own system id", kind)
            return
        target = getattr(msg, "target_system", None)
        if target is not None and target not in (0, self.sysid):
            self.fault("message for another system", f"{kind} for system {target}")
            return
        self.handled[kind] += 1
        handler = _HANDLERS.get(kind)
        if handler is not None:
            handler(self, msg, peer, reply)

    def _on_heartbeat(self, msg: Any, peer: Any, reply: Reply) -> None:
        pass  # the server records the peer; a GCS heartbeat needs no answer

    def _on_command_long(self, msg: Any, peer: Any, reply: Reply) -> None:
        p = (msg.param1, msg.param2, msg.param3, msg.param4, msg.param5, msg.param6, msg.param7)
        result = self.command(msg.command, p, None, reply, msg)
        self._ack(reply, msg.command, result, msg)

    def _on_command_int(self, msg: Any, peer: Any, reply: Reply) -> None:
        p = (msg.param1, msg.param2, msg.param3, msg.param4, float(msg.x), float(msg.y), msg.z)
        result = self.command(msg.command, p, msg.frame, reply, msg)
        self._ack(reply, msg.command, result, msg)

    def _on_set_mode(self, msg: Any, peer: Any, reply: Reply) -> None:
        if not msg.base_mode & mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
            result = d.UNSUPPORTED
        else:
            result = self.ap.set_mode(int(msg.custom_mode))
        self._ack(reply, mav.MAVLINK_MSG_ID_SET_MODE, result, msg)

    def _on_set_position_target_global_int(self, msg: Any, peer: Any, reply: Reply) -> None:
        if msg.type_mask & 0b111:
            self.fault("guided target without a position", f"type_mask {msg.type_mask:#x}")
            return
        xyz = self._to_enu(msg.lat_int, msg.lon_int, msg.alt, msg.coordinate_frame)
        if xyz is None:
            return
        if self.ap.guided_target(xyz) != d.ACCEPTED:
            self.fault("guided target refused", f"mode {self.ap.mode_name}, landed {self.ap.landed}")

    def _to_enu(self, lat_e7: float, lon_e7: float, alt_m: float, frame: int | None) -> np.ndarray | None:
        if not (abs(lat_e7) <= 90 * E7 and abs(lon_e7) <= 180 * E7 and math.isfinite(alt_m)):
            self.fault("position out of range", f"{lat_e7}, {lon_e7}, {alt_m}")
            return None
        rel = alt_m - self.ap.cfg.home.alt_m if frame in d.MSL_FRAMES else alt_m
        return np.asarray(self.ap.cfg.home.from_wire(np.array(lat_e7), np.array(lon_e7), np.array(rel)))

    def command(self, command: int, p: tuple[float, ...], frame: int | None, reply: Reply, src: Any) -> int:
        """Execute one command; the MAV_RESULT of its COMMAND_ACK."""
        ap = self.ap
        if command == mav.MAV_CMD_COMPONENT_ARM_DISARM:
            return ap.arm(p[0] >= 0.5, abs(p[1] - FORCE_MAGIC) < 0.5)
        if command == mav.MAV_CMD_DO_SET_MODE:
            if not _i(p[0]) & mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
                return d.UNSUPPORTED
            return ap.set_mode(_i(p[1]))
        if command == mav.MAV_CMD_NAV_TAKEOFF:
            if ap.mode_name not in ("GUIDED", "TAKEOFF", "AUTO"):
                return d.TEMPORARILY_REJECTED
            return ap.takeoff(float(p[6]))
        if command == mav.MAV_CMD_SET_MESSAGE_INTERVAL:
            return self._set_interval(_i(p[0]), p[1])
        if command == mav.MAV_CMD_GET_MESSAGE_INTERVAL:
            if _i(p[0]) not in STREAMED:
                return d.DENIED
            iv = self.intervals_s[_i(p[0])]
            reply(self._pack(self.enc.message_interval_encode(_i(p[0]), -1 if iv is None else round(iv * 1e6))))
            return d.ACCEPTED
        if command in (mav.MAV_CMD_REQUEST_MESSAGE, mav.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES):
            msg_id = _i(p[0]) if command == mav.MAV_CMD_REQUEST_MESSAGE else mav.MAVLINK_MSG_ID_AUTOPILOT_VERSION
            out = self.message(msg_id)
            if out is None:
                return d.DENIED
            reply(out)
            return d.ACCEPTED
        if command == mav.MAV_CMD_DO_REPOSITION:
            lat, lon = (p[4], p[5]) if frame is not None else (p[4] * E7, p[5] * E7)
            xyz = self._to_enu(lat, lon, p[6], frame if frame is not None else mav.MAV_FRAME_GLOBAL_RELATIVE_ALT)
            if xyz is None:
                return d.DENIED
            if p[0] > 0:
                ap.change_speed(float(p[0]))
            return ap.guided_target(xyz, change_mode=bool(_i(p[1]) & mav.MAV_DO_REPOSITION_FLAGS_CHANGE_MODE))
        if command == mav.MAV_CMD_DO_CHANGE_SPEED:
            return ap.change_speed(float(p[1]))
        if command == mav.MAV_CMD_MISSION_START:
            if len(ap.mission) <= 1:
                return d.FAILED
            ap.set_current(max(_i(p[0]), 1))
            return ap.set_mode(ap.modes["AUTO"])
        if command == mav.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            return ap.set_mode(ap.modes["RTL"])
        if command == mav.MAV_CMD_NAV_LAND and not ap.is_plane:
            return ap.set_mode(ap.modes["LAND"])
        if command == mav.MAV_CMD_DO_SET_MISSION_CURRENT:
            return d.ACCEPTED if ap.set_current(_i(p[0])) else d.DENIED
        self.fault("unsupported command", str(command))
        return d.UNSUPPORTED

    def _set_interval(self, msg_id: int, interval_us: float) -> int:
        if msg_id not in STREAMED or not math.isfinite(interval_us):
            return d.DENIED
        if interval_us < 0:
            self.intervals_s[msg_id] = None
        elif interval_us == 0:
            self.intervals_s[msg_id] = d.TELEMETRY_DEFAULT_US[msg_id] / 1e6
        else:
            self.intervals_s[msg_id] = max(interval_us, d.MIN_INTERVAL_US) / 1e6
        self.next_due_s[msg_id] = self.ap.time_s
        return d.ACCEPTED

    # ------------------------------------------------------------------------------------------ missions
    def _on_mission_count(self, msg: Any, peer: Any, reply: Reply) -> None:
        mtype = getattr(msg, "mission_type", 0)
        if mtype != d.MISSION_TYPE_MISSION:
            reply(self._mission_ack(msg, d.MISSION_UNSUPPORTED, mtype))
            return
        now = self.clock()
        up = self.upload
        if up is not None and up.peer != peer and now - up.last_request_wall_s < 3 * self.request_timeout_s:
            reply(self._mission_ack(msg, mav.MAV_MISSION_DENIED))
            return
        if msg.count > MAX_MISSION_ITEMS:
            reply(self._mission_ack(msg, d.MISSION_NO_SPACE))
            return
        if msg.count == 0:
            self.upload = None
            self.ap.set_mission([])
            reply(self._mission_ack(msg, d.MISSION_ACCEPTED))
            return
        self.upload = _Upload(peer, int(msg.count))
        self.completed = None
        self._request_next(reply, msg)

    def _request_next(self, reply: Reply, src: Any) -> None:
        up = self.upload
        assert up is not None
        up.last_request_wall_s = self.clock()
        seq = len(up.items)
        reply(self._pack(self.enc.mission_request_int_encode(src.get_srcSystem(), src.get_srcComponent(), seq)))
        self._upload_reply = reply
        self._upload_src = (src.get_srcSystem(), src.get_srcComponent())

    def _mission_ack(self, src: Any, result: int, mission_type: int = 0) -> bytes:
        return self._pack(
            self.enc.mission_ack_encode(src.get_srcSystem(), src.get_srcComponent(), result, mission_type)
        )

    def _on_mission_item_int(self, msg: Any, peer: Any, reply: Reply) -> None:
        up = self.upload
        if up is None or up.peer != peer:
            done = self.completed
            if done is not None and done[0] == peer and msg.seq == done[1] - 1:
                reply(self._mission_ack(msg, d.MISSION_ACCEPTED))  # our ACK was lost: say it again
            else:
                self.fault("mission item without an upload", f"seq {msg.seq}")
            return
        expected = len(up.items)
        if msg.seq != expected:
            if msg.seq > expected:
                self.fault("mission item out of order", f"got {msg.seq}, expected {expected}")
            self._request_next(reply, msg)
            return
        x, y, z = _item_position(msg)
        if msg.command in NAV_COMMANDS and not (abs(x) <= 90 * E7 and abs(y) <= 180 * E7 and math.isfinite(z)):
            self.upload = None
            reply(self._mission_ack(msg, mav.MAV_MISSION_INVALID))
            self.fault("mission item out of range", f"seq {msg.seq}")
            return
        up.items.append(
            MissionItem(
                msg.seq,
                msg.frame,
                msg.command,
                msg.param1,
                msg.param2,
                msg.param3,
                msg.param4,
                x,
                y,
                z,
                msg.autocontinue,
            )
        )
        up.retries = 0
        if len(up.items) < up.count:
            self._request_next(reply, msg)
            return
        self.ap.set_mission(up.items)
        self.upload = None
        self.completed = (peer, up.count, self.clock())
        reply(self._mission_ack(msg, d.MISSION_ACCEPTED))
        self.pending.append(self._mission_current())

    def _on_mission_request_list(self, msg: Any, peer: Any, reply: Reply) -> None:
        if getattr(msg, "mission_type", 0) != d.MISSION_TYPE_MISSION:
            reply(self._mission_ack(msg, d.MISSION_UNSUPPORTED, msg.mission_type))
            return
        reply(
            self._pack(self.enc.mission_count_encode(msg.get_srcSystem(), msg.get_srcComponent(), len(self.ap.mission)))
        )

    def _on_mission_request_int(self, msg: Any, peer: Any, reply: Reply) -> None:
        if not 0 <= msg.seq < len(self.ap.mission):
            reply(self._mission_ack(msg, d.MISSION_INVALID_SEQUENCE))
            return
        it = self.ap.mission[msg.seq]
        reply(
            self._pack(
                self.enc.mission_item_int_encode(
                    msg.get_srcSystem(),
                    msg.get_srcComponent(),
                    it.seq,
                    it.frame,
                    it.command,
                    int(it.seq == self.ap.current_seq),
                    it.autocontinue,
                    it.param1,
                    it.param2,
                    it.param3,
                    it.param4,
                    it.x,
                    it.y,
                    it.z,
                )
            )
        )

    def _on_mission_clear_all(self, msg: Any, peer: Any, reply: Reply) -> None:
        self.ap.set_mission([])
        reply(self._mission_ack(msg, d.MISSION_ACCEPTED))

    def _on_mission_set_current(self, msg: Any, peer: Any, reply: Reply) -> None:
        if self.ap.set_current(int(msg.seq)):
            reply(self._mission_current())

    def check_upload(self) -> None:
        """Re-request a mission item that did not come; cancel the upload after ``request_retries``."""
        up = self.upload
        if up is None or self.clock() - up.last_request_wall_s < self.request_timeout_s:
            return
        if up.retries >= self.request_retries:
            self.upload = None
            self.fault("mission upload timed out", f"{len(up.items)} of {up.count} items")
            self._upload_reply(
                self._pack(self.enc.mission_ack_encode(*self._upload_src, d.MISSION_OPERATION_CANCELLED))
            )
            return
        up.retries += 1
        up.last_request_wall_s = self.clock()
        self._upload_reply(self._pack(self.enc.mission_request_int_encode(*self._upload_src, len(up.items))))

    # ------------------------------------------------------------------------------------------ telemetry
    def step(self, dt: float) -> None:
        self.ap.step(dt)
        self.after_step()

    def after_step(self) -> None:
        """Queue MISSION_ITEM_REACHED and MISSION_CURRENT for the items the last step completed."""
        for seq in self.ap.take_reached():
            self.pending.append(self._pack(self.enc.mission_item_reached_encode(seq)))
            self.pending.append(self._mission_current())

    def due_telemetry(self, slack_s: float = 1e-9) -> list[bytes]:
        """The streamed messages due now (simulated time) and the one-off messages queued since the last call.

        ``slack_s`` (half the caller's tick) sends a message due before the next tick now: ticks of 20 ms
        summed in floating point would otherwise fall just short of a 100 ms interval and send at 120 ms.
        """
        out, self.pending = self.pending, []
        t = self.ap.time_s
        for msg_id in STREAMED:
            iv = self.intervals_s[msg_id]
            if iv is None or t + slack_s < self.next_due_s[msg_id]:
                continue
            self.next_due_s[msg_id] = max(self.next_due_s[msg_id] + iv, t)
            packed = self.message(msg_id)
            if packed is not None:
                out.append(packed)
        return out

    def _mission_current(self) -> bytes:
        n = len(self.ap.mission)
        return self._pack(self.enc.mission_current_encode(self.ap.current_seq, n, 0, 0))

    def message(self, msg_id: int) -> bytes | None:
        """One telemetry message, packed; None for a message this vehicle does not send."""
        ap, k = self.ap, self.ap.kinematics()
        boot_ms = int(ap.time_s * 1000) & 0xFFFFFFFF
        lat, lon, rel_mm = (int(v) for v in self.lla_wire)
        home = ap.cfg.home
        alt_mm = rel_mm + round(home.alt_m * 1000)
        e = self.enc
        if msg_id == mav.MAVLINK_MSG_ID_HEARTBEAT:
            base = mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mav.MAV_MODE_FLAG_STABILIZE_ENABLED
            if ap.mode_name in ("GUIDED", "AUTO", "RTL", "LOITER", "LAND", "TAKEOFF"):
                base |= mav.MAV_MODE_FLAG_GUIDED_ENABLED
            if ap.armed:
                base |= mav.MAV_MODE_FLAG_SAFETY_ARMED
            status = mav.MAV_STATE_ACTIVE if ap.armed else mav.MAV_STATE_STANDBY
            m = e.heartbeat_encode(d.mav_type_of(ap.model), mav.MAV_AUTOPILOT_ARDUPILOTMEGA, base, ap.mode, status)
        elif msg_id == mav.MAVLINK_MSG_ID_GLOBAL_POSITION_INT:
            ve, vn, vu = k.v_enu_m_s
            hdg = round(math.degrees(k.yaw_rad) % 360.0 * 100) % 36000
            m = e.global_position_int_encode(boot_ms, lat, lon, alt_mm, rel_mm, _cm(vn), _cm(ve), _cm(-vu), hdg)
        elif msg_id == mav.MAVLINK_MSG_ID_ATTITUDE:
            m = e.attitude_encode(boot_ms, k.roll_rad, k.pitch_rad, k.yaw_rad, 0.0, 0.0, k.yaw_rate_rad_s)
        elif msg_id == mav.MAVLINK_MSG_ID_VFR_HUD:
            ground = math.hypot(k.v_enu_m_s[0], k.v_enu_m_s[1])
            hdg = round(math.degrees(k.yaw_rad)) % 360
            m = e.vfr_hud_encode(k.airspeed_m_s, ground, hdg, 50 if ap.armed else 0, alt_mm / 1000.0, k.v_enu_m_s[2])
        elif msg_id == mav.MAVLINK_MSG_ID_SYS_STATUS:
            sensors = (
                mav.MAV_SYS_STATUS_SENSOR_3D_GYRO
                | mav.MAV_SYS_STATUS_SENSOR_3D_ACCEL
                | mav.MAV_SYS_STATUS_SENSOR_3D_MAG
                | mav.MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE
                | mav.MAV_SYS_STATUS_SENSOR_GPS
            )
            m = e.sys_status_encode(sensors, sensors, sensors, 200, 12600, 500, 90, 0, 0, 0, 0, 0, 0)
        elif msg_id == mav.MAVLINK_MSG_ID_GPS_RAW_INT:
            ground = math.hypot(k.v_enu_m_s[0], k.v_enu_m_s[1])
            m = e.gps_raw_int_encode(boot_ms * 1000, 3, lat, lon, alt_mm, 80, 120, _cm(ground), 0, 12)
        elif msg_id == mav.MAVLINK_MSG_ID_EXTENDED_SYS_STATE:
            landed = mav.MAV_LANDED_STATE_ON_GROUND if ap.landed else mav.MAV_LANDED_STATE_IN_AIR
            m = e.extended_sys_state_encode(mav.MAV_VTOL_STATE_UNDEFINED, landed)
        elif msg_id == mav.MAVLINK_MSG_ID_MISSION_CURRENT:
            return self._mission_current()
        elif msg_id == mav.MAVLINK_MSG_ID_HOME_POSITION:
            m = e.home_position_encode(
                round(home.lat_deg * E7),
                round(home.lon_deg * E7),
                round(home.alt_m * 1000),
                0.0,
                0.0,
                0.0,
                [1.0, 0.0, 0.0, 0.0],
                0.0,
                0.0,
                0.0,
            )
        elif msg_id == mav.MAVLINK_MSG_ID_SYSTEM_TIME:
            m = e.system_time_encode(0, boot_ms)
        elif msg_id == mav.MAVLINK_MSG_ID_AUTOPILOT_VERSION:
            caps = (
                mav.MAV_PROTOCOL_CAPABILITY_MISSION_INT
                | mav.MAV_PROTOCOL_CAPABILITY_COMMAND_INT
                | mav.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_GLOBAL_INT
                | mav.MAV_PROTOCOL_CAPABILITY_MAVLINK2
            )
            m = e.autopilot_version_encode(
                caps, 0x04050000 | 0xFF, 0, 0, 0, [0] * 8, [0] * 8, [0] * 8, 0, 0, self.sysid
            )
        else:
            return None
        return self._pack(m)


def _i(value: float) -> int:
    """A float parameter that carries an integer (an id, a mode, a flag set); -1 when it is not one."""
    return int(value) if math.isfinite(value) and abs(value) < 2**31 else -1


def _item_position(msg: Any) -> tuple[int, int, float]:
    """An item's x, y (1e-7 deg) and z (m): integers from MISSION_ITEM_INT, degrees from MISSION_ITEM; NaN kept."""
    x, y, z = msg.x, msg.y, float(msg.z)
    if msg.get_type() != "MISSION_ITEM_INT":
        x = round(x * E7) if math.isfinite(x) else 0
        y = round(y * E7) if math.isfinite(y) else 0
    return int(x), int(y), z


def _cm(v_m_s: float) -> int:
    return max(-32768, min(32767, round(v_m_s * 100.0)))


_HANDLERS: dict[str, Callable[[SimulatedVehicle, Any, Any, Reply], None]] = {
    "HEARTBEAT": SimulatedVehicle._on_heartbeat,
    "COMMAND_LONG": SimulatedVehicle._on_command_long,
    "COMMAND_INT": SimulatedVehicle._on_command_int,
    "SET_MODE": SimulatedVehicle._on_set_mode,
    "SET_POSITION_TARGET_GLOBAL_INT": SimulatedVehicle._on_set_position_target_global_int,
    "MISSION_COUNT": SimulatedVehicle._on_mission_count,
    "MISSION_ITEM_INT": SimulatedVehicle._on_mission_item_int,
    "MISSION_ITEM": SimulatedVehicle._on_mission_item_int,
    "MISSION_REQUEST_LIST": SimulatedVehicle._on_mission_request_list,
    "MISSION_REQUEST_INT": SimulatedVehicle._on_mission_request_int,
    "MISSION_REQUEST": SimulatedVehicle._on_mission_request_int,
    "MISSION_CLEAR_ALL": SimulatedVehicle._on_mission_clear_all,
    "MISSION_SET_CURRENT": SimulatedVehicle._on_mission_set_current,
}
