"""Model and controller of the control program (the seed's model-view-controller shape; the view is in the CLI).

*Model* (:class:`UavModel`): the UAV's state as its sensor messages tell it: the GroundTruth pose when the
robot carries one and the mission allows it, else a Kalman filter over the stock AirRobot sensors
(:mod:`masc.bridges.usarsim.estimator`); RightHand frame.

*Controller* (:class:`ScheduleFollower`): flies the schedule's timed waypoints. For task ``k`` at ``p_k`` with
planned start ``s_k`` and duration ``d_k``, at mission time ``t`` and position ``p`` (distance ``D = |p_k - p|``)::

    v_need = D / (s_k - m - t)                (m: a margin of two sensor periods; v_need = v_max once late)
    v      = min(v_max, max(v_cruise, v_need), D / dt)      v_cruise = min(nom_vel, v_max), dt: sensor period
    v_world = v (p_k - p) / D                  scaled down uniformly until every DRIVE field is inside its limit

so the UAV cruises at the planned speed, speeds up when that would make it late, and never overshoots within
one sensor period. Arrived (``D <= arrive_tol_m``) before ``s_k`` it holds position until ``s_k``; the service
starts at ``max(arrival, s_k)`` and lasts ``d_k`` while the position is held; lateness is
``service_start - s_k`` and the task counts as reached when the arrival error is within tolerance and the service
starts no later than the window's latest start.

The limits are the control program's own (``limits``, the AirRobot's spec by default): a UDK server does not
clamp raw SI values, so the controller never sends more than it means to fly.

DRIVE fields follow the USARSim conventions: linear/lateral in the yaw frame, altitude positive up, rotation in
integer deg/s. While turning at yaw rate ``r`` for ``dt``, the displacement of a body-frame velocity is the
world velocity rotated by ``psi + r dt / 2`` and scaled by ``sinc(r dt / 2)``; the body command is the inverse of
that map, and ``|r dt|`` is kept below 45 degrees so the inverse stays well conditioned.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np

from masc.bridges.usarsim.estimator import FilterParams, PoseFilter
from masc.bridges.usarsim.frames import wrap_angle
from masc.bridges.usarsim.kinematics import AirRobotLimits
from masc.bridges.usarsim.protocol import Drive, GroundTruth, Message, Sensor, Status, TypedMessage, Vec3, parse_float


@dataclass
class UavModel:
    """A UAV's pose from its sensor messages (RightHand frame, simulated seconds).

    With a GroundTruth sensor that the mission allows (``use_ground_truth``) the pose is that sensor's. Otherwise
    it is the estimate of a :class:`~masc.bridges.usarsim.estimator.PoseFilter` over the stock sensors (GPS, IMU,
    compass, altitude), started at the spawn pose. The clock is the ``Time`` of the time-stamped SEN lines
    (UDK's STA carries no time; ours does and is used only before any SEN time). A new pose is announced on
    each GroundTruth (when used), else on each IMU line (the last sensor of a simulator tick), else on each
    AltitudeSensor or compass line.
    """

    name: str
    time_s: float | None = None
    location: Vec3 | None = None
    orientation: Vec3 = (0.0, 0.0, 0.0)
    battery: float | None = None
    updates: int = 0
    period_s: float = 0.1
    use_ground_truth: bool = True
    filter: PoseFilter | None = None
    source: str = ""
    _last_pose_time: float | None = None
    _sen_clock: bool = False
    _pending_gps: Message | None = None
    _seen: set[str] = field(default_factory=set)

    def start_filter(self, spawn_xyz: Vec3, spawn_yaw_rad: float, params: FilterParams | None = None) -> None:
        """(Re)start the stock-sensor filter at a known spawn pose (the INIT location)."""
        self.filter = PoseFilter(spawn_xyz, spawn_yaw_rad, params)
        self._pending_gps = None

    def on_message(self, msg: TypedMessage) -> bool:
        """Update from one message; True when it gave a new pose."""
        if isinstance(msg, Status):
            if not self._sen_clock:
                self.time_s = msg.time
            self.battery = msg.battery
            return False
        if isinstance(msg, GroundTruth):
            self._seen.add("groundtruth")
            if not self.use_ground_truth:
                return False
            t = self._clock(msg.time)
            if t is None:
                return False  # no clock yet (neither SEN Time nor an STA): wait for one
            self.location = msg.location
            self.orientation = msg.orientation
            self.source = "ground truth"
            return self._announce(t)
        if isinstance(msg, Sensor):
            return self._on_stock(msg)
        return False

    def _clock(self, t: float | None) -> float | None:
        if t is not None:
            self._sen_clock = True
            self.time_s = t
        return self.time_s

    def _announce(self, t: float) -> bool:
        if self._last_pose_time is not None and t > self._last_pose_time:
            self.period_s = t - self._last_pose_time
        self._last_pose_time = t
        self.updates += 1
        return True

    def _on_stock(self, msg: Sensor) -> bool:
        kind = msg.type.lower()
        self._seen.add(kind)
        if self.filter is None or (self.use_ground_truth and "groundtruth" in self._seen):
            return False
        f = self.filter
        if kind == "gps":
            self._pending_gps = msg.message  # no time stamp: fused at the next time-stamped line
            return False
        raw_t = msg.message.get("Time")
        t = self._clock(parse_float(raw_t, "SEN Time") if raw_t is not None else None)
        if t is None:
            return False
        f.predict(t)
        if self._pending_gps is not None:
            f.on_gps(self._pending_gps)
            self._pending_gps = None
        if kind == "imu":
            f.on_imu(msg.message, t)
        elif kind == "altitudesensor":
            f.on_altitude(msg.message)
        elif kind == "magneticcompass":
            f.on_compass(msg.message)
        else:
            return False
        trigger = "imu" if "imu" in self._seen else ("altitudesensor" if "altitudesensor" in self._seen else kind)
        if kind != trigger:
            return False
        self.location = f.location
        self.orientation = f.rpy
        self.source = "filter"
        return self._announce(t)

    def commanded(self, drive: Drive) -> None:
        """Tell the filter the velocity just commanded (a pseudo-measurement, see the estimator).

        While turning at ``r`` over the period ``dt`` the mean world velocity of a body velocity is the body
        velocity rotated by ``psi + r dt / 2`` and scaled by ``sinc(r dt / 2)`` (the exact integration of the
        kinematics), which is what is fused.
        """
        if self.filter is None or self.source != "filter":
            return
        half = math.radians(drive.rotational_velocity or 0.0) * self.period_s / 2.0
        sinc = math.sin(half) / half if abs(half) > 1e-9 else 1.0
        psi = self.orientation[2] + half
        lin, lat = drive.linear_velocity or 0.0, drive.lateral_velocity or 0.0
        c, s = math.cos(psi), math.sin(psi)
        self.filter.update_command(sinc * (lin * c - lat * s), sinc * (lin * s + lat * c))

    @property
    def yaw_rad(self) -> float:
        return self.orientation[2]


class Phase(enum.StrEnum):
    CONNECTING = "connecting"
    READY = "ready"
    TRANSIT = "transit"
    WAITING = "waiting"
    SERVICING = "servicing"
    DONE = "done"
    FAILED = "failed"


@dataclass
class TaskOutcome:
    """What happened at one task (times in mission seconds, distances in m)."""

    task_id: int
    task_type: str
    planned_start_s: float
    duration_s: float
    window_start_s: float
    window_end_s: float
    arrival_s: float | None = None
    service_start_s: float | None = None
    service_end_s: float | None = None
    arrival_error_m: float | None = None
    max_hold_error_m: float = 0.0
    true_arrival_error_m: float | None = None

    @property
    def lateness_s(self) -> float | None:
        if self.service_start_s is None:
            return None
        return max(0.0, self.service_start_s - self.planned_start_s)

    def reached(self, tolerance_m: float) -> bool:
        return (
            self.arrival_error_m is not None
            and self.arrival_error_m <= tolerance_m
            and self.service_start_s is not None
            and self.service_start_s <= self.window_end_s + 1e-6
        )


@dataclass
class ScheduleFollower:
    """Follows a list of timed waypoints with DRIVE set-points (see module doc).

    Parameters
    ----------
    targets : ndarray, shape (K, 3)
        Task positions in the RightHand frame (m).
    outcomes : list of TaskOutcome
        One per task, filled in as the mission goes.
    cruise_m_s : float
        Planned speed (the schedule's ``nom_vel_m_s``), capped by the limits.
    avail_s : float
        Mission time at which the UAV may leave.
    limits : AirRobotLimits
        The DRIVE limits the commands stay within.
    arrive_tol_m : float
        Distance under which a task location counts as reached.
    """

    targets: np.ndarray
    outcomes: list[TaskOutcome]
    cruise_m_s: float
    avail_s: float = 0.0
    limits: AirRobotLimits = field(default_factory=AirRobotLimits)
    arrive_tol_m: float = 0.5
    index: int = 0
    phase: Phase = Phase.READY
    hold_point: np.ndarray | None = None

    @property
    def done(self) -> bool:
        return self.index >= len(self.outcomes)

    @property
    def current(self) -> TaskOutcome | None:
        return None if self.done else self.outcomes[self.index]

    def command(self, t: float, pos: Vec3, yaw_rad: float, dt_s: float) -> Drive:
        """The DRIVE for mission time ``t`` (s), pose ``pos`` (m, RightHand) and ``yaw_rad``; ``dt_s``: period."""
        p = np.asarray(pos, dtype=float)
        dt = max(dt_s, 1e-3)
        if self.hold_point is None:
            self.hold_point = p.copy()
        if t < self.avail_s:
            return self._toward(self.hold_point, p, yaw_rad, dt, speed=None)
        while not self.done:
            out = self.outcomes[self.index]
            target = self.targets[self.index]
            dist = float(np.linalg.norm(target - p))
            if out.service_start_s is None:
                if dist <= self.arrive_tol_m:
                    if out.arrival_s is None:
                        out.arrival_s = t
                    if t + 1e-9 >= out.planned_start_s:
                        out.service_start_s = max(out.arrival_s, out.planned_start_s)
                        out.arrival_error_m = dist
                        out.service_end_s = out.service_start_s + out.duration_s
                        self.phase = Phase.SERVICING
                    else:
                        self.phase = Phase.WAITING
                        return self._toward(target, p, yaw_rad, dt, speed=None)
                else:
                    self.phase = Phase.TRANSIT
                    return self._toward(target, p, yaw_rad, dt, speed=self._speed(out, t, dist, dt))
            assert out.service_end_s is not None
            if t + 1e-9 < out.service_end_s:
                out.max_hold_error_m = max(out.max_hold_error_m, dist)
                self.phase = Phase.SERVICING
                return self._toward(target, p, yaw_rad, dt, speed=None)
            out.max_hold_error_m = max(out.max_hold_error_m, dist)
            self.hold_point = target.copy()
            self.index += 1
        self.phase = Phase.DONE
        assert self.hold_point is not None
        return self._toward(self.hold_point, p, yaw_rad, dt, speed=None)

    def _speed(self, out: TaskOutcome, t: float, dist: float, dt: float) -> float:
        vmax = self.limits.linear_m_s
        slack = out.planned_start_s - 2.0 * dt - t
        need = dist / slack if slack > 0 else math.inf
        return min(vmax, max(min(self.cruise_m_s, vmax), need))

    def _toward(self, target: np.ndarray, p: np.ndarray, yaw: float, dt: float, speed: float | None) -> Drive:
        """Drive towards ``target`` at ``speed`` (None: just hold, i.e. close the error within one period)."""
        err = target - p
        dist = float(np.linalg.norm(err))
        lim = self.limits
        if dist < 1e-6:
            v_world = np.zeros(3)
        else:
            v = dist / dt if speed is None else min(speed, dist / dt)
            v_world = err / dist * v
        # yaw: face the direction of travel while in transit, else keep the heading
        r_deg = 0
        horiz = math.hypot(err[0], err[1])
        if speed is not None and horiz > max(2.0, 2 * self.arrive_tol_m):
            want = math.atan2(err[1], err[0])
            yaw_err = math.degrees(wrap_angle(want - yaw))
            r_cap = min(lim.rotation_deg_s, 45.0 / dt)
            r_deg = int(max(-r_cap, min(r_cap, yaw_err / dt)))
        half = math.radians(r_deg) * dt / 2.0
        sinc = math.sin(half) / half if abs(half) > 1e-9 else 1.0
        psi = yaw + half
        c, s = math.cos(psi), math.sin(psi)
        lin = (v_world[0] * c + v_world[1] * s) / sinc
        lat = (-v_world[0] * s + v_world[1] * c) / sinc
        alt = -v_world[2]
        scale = max(abs(lin) / lim.linear_m_s, abs(lat) / lim.lateral_m_s, abs(alt) / lim.altitude_m_s, 1.0)
        return Drive(
            altitude_velocity=alt / scale,
            linear_velocity=lin / scale,
            lateral_velocity=lat / scale,
            rotational_velocity=float(r_deg),
            normalized=False,
        )
