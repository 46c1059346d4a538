"""A UAV's timed schedule, flown as guided targets: the agent that both the MAVLink and the in-process flight run.

The schedule's timing (hurry when late, circle until the planned start, serve for the duration, a task
*reached* when its service starts within its window) is :class:`masc.tasking.flight.ScheduleFollower`, the
same as the tasking toolbox's own flight; here it is flown by guided targets: :class:`ScheduleAgent` acts only
on its own telemetry (:class:`~masc.bridges.mavlink.world.VehicleState`) and sends the follower's point and
speed as a :class:`~masc.bridges.mavlink.world.GuidedTarget`.

The safety layer sits between this agent and the vehicle command (:class:`GuidedGuard`, an adapter of
:class:`masc.runtime.safety.GuardedAgent`): the guard reads the own telemetry as a guidance-model row (bank
from the yaw rate between two telemetry samples, ``phi = atan(r v / g)``), the guided target as the
(airspeed, altitude, yaw) that the autopilot's guided law flies for it
(:func:`masc.vehicles.guidance.plane_command`), and, when it changes the command, sends a guided target
``L`` ahead along the yaw it chose, at its altitude and speed; ``L = 4 R`` is beyond the ``1.5 R`` from which
the guided law points straight at the target, so the autopilot flies that yaw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.bridges.mavlink.world import GuidedTarget, VehicleState
from masc.comms.network import Message
from masc.core.geometry import wrap_pi
from masc.core.units import G0_M_S2
from masc.tasking.flight import ScheduleFollower, ScheduleReport, Task, TaskOutcome
from masc.vehicles.guidance import GuidanceParams, loiter_radius_m, plane_command

__all__ = ["GuidedGuard", "ScheduleAgent", "ScheduleReport", "Task", "TaskOutcome"]

AHEAD_RADII = 4.0  # L / R of the guard's guided target


class ScheduleAgent(ScheduleFollower):
    """Flies ``tasks`` in order by guided targets (module docstring)."""

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        state: VehicleState = own
        # the vehicle's clock: a free-running autopilot is the time that matters
        point, speed = self.target(state.t_s, state.xyz_m)
        return GuidedTarget(point, speed), []


@dataclass
class GuidedGuard:
    """The guard's view of a fixed-wing autopilot flown by guided targets (module docstring)."""

    params: GuidanceParams
    _last: tuple[float, float] | None = None  # (vehicle time, yaw) of the previous telemetry sample
    _rate: float = 0.0  # the turn rate between the last two samples, rad/s

    def clock(self, t: float, own: Any) -> float:
        s: VehicleState = own
        return s.t_s  # mission time on the vehicle's clock, as the schedule agent's

    def state_row(self, t: float, own: Any) -> np.ndarray:
        s: VehicleState = own
        if self._last is None or s.t_s > self._last[0]:  # a new sample (else the rate found last time holds)
            if self._last is not None:
                self._rate = float(wrap_pi(s.yaw_rad - self._last[1])) / (s.t_s - self._last[0])
            self._last = (s.t_s, s.yaw_rad)
        rate = self._rate
        v = max(float(s.airspeed_m_s), 1e-3)
        phi = math.atan(rate * v / G0_M_S2)
        x, y, z = s.xyz_m
        return np.array([x, y, z, v, s.yaw_rad, phi, 0.0])

    def nominal(self, row: np.ndarray, command: Any) -> np.ndarray:
        cmd: GuidedTarget = command
        radius = loiter_radius_m(self.params, cmd.speed_m_s)
        return np.array(plane_command(row, np.asarray(cmd.xyz_m), cmd.speed_m_s, radius))

    def command(self, row: np.ndarray, flown: np.ndarray, planned: Any, changed: bool) -> Any:
        cmd: GuidedTarget = planned
        if not changed:
            return cmd
        v, h, yaw = (float(c) for c in flown)
        nominal = self.nominal(row, cmd)
        if abs(v - nominal[0]) < 1e-9 and abs(float(wrap_pi(yaw - nominal[2]))) < 1e-9:
            return GuidedTarget((cmd.xyz_m[0], cmd.xyz_m[1], h), cmd.speed_m_s)  # only the altitude band
        ahead = AHEAD_RADII * loiter_radius_m(self.params, v)
        return GuidedTarget((float(row[0]) + ahead * math.sin(yaw), float(row[1]) + ahead * math.cos(yaw), h), v)
