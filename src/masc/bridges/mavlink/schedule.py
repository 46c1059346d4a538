"""A UAV's timed schedule, flown as guided targets: the agent that both the MAVLink and the in-process flight run.

Each task ``k`` is a point ``p_k`` (ENU), a planned service start ``s_k`` inside its window
``[e_k, l_k]`` and a duration ``d_k``. At mission time ``t``, with ``D`` the horizontal distance to ``p_k``
and ``r`` the arrival radius (a plane circles its target at its loiter radius, so ``r`` is that radius plus a
margin; a copter stops on it)::

    v = clip(max(v_cruise, (D - r) / (s_k - t)), v_min, v_max)       (v_max once s_k has passed)

so the UAV flies at the planned speed and hurries when that would make it late. Arrived (``D <= r``) before
``s_k`` it holds (circles) until ``s_k``; the service starts at ``max(arrival, s_k)``, lasts ``d_k`` at the
point, and the next task follows. A task is *reached* when the service starts no later than ``l_k`` (plus
``late_tolerance_s``, the control period: arrivals are resolved to it).

The agent acts only on its own telemetry (:class:`~masc.bridges.mavlink.world.VehicleState`); what a runner
needs comes through :meth:`ScheduleAgent.report`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

from masc.bridges.mavlink.world import GuidedTarget, VehicleState
from masc.comms.network import Message


@dataclass(frozen=True)
class Task:
    """One service of a schedule (ENU m, s of mission time)."""

    xyz_m: tuple[float, float, float]
    start_s: float
    duration_s: float
    earliest_s: float
    latest_s: float
    label: str = ""


@dataclass
class TaskOutcome:
    task: Task
    arrival_s: float | None = None
    service_start_s: float | None = None
    service_end_s: float | None = None

    @property
    def lateness_s(self) -> float | None:
        return None if self.service_start_s is None else max(0.0, self.service_start_s - self.task.start_s)

    def reached(self, late_tolerance_s: float) -> bool:
        return self.service_start_s is not None and self.service_start_s <= self.task.latest_s + late_tolerance_s


@dataclass(frozen=True)
class ScheduleReport:
    """What a runner may see of a schedule agent: where it is in its schedule and what it did."""

    index: int
    n_tasks: int
    phase: str
    outcomes: tuple[TaskOutcome, ...]


@dataclass
class ScheduleAgent:
    """Flies ``tasks`` in order (module docstring)."""

    tasks: list[Task]
    cruise_m_s: float
    v_min_m_s: float
    v_max_m_s: float
    arrive_radius_m: float
    index: int = 0
    outcomes: list[TaskOutcome] = field(default_factory=list)
    phase: str = "transit"
    last_xyz: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        self.outcomes = [TaskOutcome(t) for t in self.tasks]

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        state: VehicleState = own
        t = state.t_s  # the vehicle's clock: a free-running autopilot is the time that matters
        p = state.xyz_m
        self.last_xyz = p
        if self.index >= len(self.tasks):
            self.phase = "done"
            hold = self.tasks[-1].xyz_m if self.tasks else p
            return GuidedTarget(hold, self.cruise_m_s), []
        task = self.tasks[self.index]
        out = self.outcomes[self.index]
        dist = math.hypot(task.xyz_m[0] - p[0], task.xyz_m[1] - p[1])
        if out.arrival_s is None and dist <= self.arrive_radius_m:
            out.arrival_s = t
        if out.arrival_s is not None:
            if out.service_start_s is None and t >= task.start_s:
                out.service_start_s = max(out.arrival_s, task.start_s)
            if out.service_start_s is not None and t >= out.service_start_s + task.duration_s:
                out.service_end_s = t
                self.index += 1
                return self.act(t, own, sensed, inbox)
            self.phase = "servicing" if out.service_start_s is not None else "waiting"
            return GuidedTarget(task.xyz_m, self.cruise_m_s), []
        self.phase = "transit"
        left = task.start_s - t
        need = (dist - self.arrive_radius_m) / left if left > 0 else math.inf
        speed = min(max(self.cruise_m_s, need, self.v_min_m_s), self.v_max_m_s)
        return GuidedTarget(task.xyz_m, speed), []

    def report(self) -> ScheduleReport:
        return ScheduleReport(self.index, len(self.tasks), self.phase, tuple(replace(o) for o in self.outcomes))
