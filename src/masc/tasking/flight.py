"""A planned tasking mission flown: each UAV's timed schedule on the fixed-wing model, through the safety layer.

Each task ``k`` of a UAV is a point ``p_k`` (ENU), a planned service start ``s_k`` inside its window
``[e_k, l_k]`` and a duration ``d_k``. At mission time ``t``, with ``D`` the horizontal distance to ``p_k``
and ``r`` the arrival radius (a plane circles its target at its loiter radius, so ``r`` is that radius plus a
margin)::

    v = clip(max(v_cruise, (D - r) / (s_k - t)), v_min, v_max)       (v_max once s_k has passed)

so the UAV flies at the planned speed and hurries when that would make it late. Arrived (``D <= r``) before
``s_k`` it circles until ``s_k``; the service starts at ``max(arrival, s_k)``, lasts ``d_k`` at the point,
and the next task follows. A task is *reached* when the service starts no later than ``l_k`` (plus
``late_tolerance_s``, the control period: arrivals are resolved to it). The point is turned into the
autopilot's (airspeed, altitude, yaw) command by the guided law of :func:`masc.vehicles.guidance.plane_command`.

:func:`fly` runs one :class:`PlaneScheduleAgent` per UAV on :func:`masc.runtime.loop.run_loop` over an
:class:`~masc.runtime.world.ArrayWorld` of the guidance model, each wrapped in its
:class:`~masc.runtime.safety.SeparationGuard` (:func:`~masc.runtime.safety.guard_agents`) when the scenario's
``safety.enabled`` is on, and counts separation and geofence time with the
:class:`~masc.runtime.monitor.SafetyMonitor` either way. The MAVLink bridge flies the same
:class:`ScheduleFollower` on real or simulated autopilots.

A plan can itself put two UAVs at one place at one time (a request that needs ``k >= 2`` UAVs together, or
two requests close by): :func:`shared_services` counts the pairs of services by different UAVs whose points
are within ``Ra`` and whose planned service intervals overlap. Those are the plan's own losses of separation
waiting to happen; the guard resolves them in flight (one UAV circles the point apart from the other).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from masc.comms.network import Message, Network, NetworkParams
from masc.runtime.geofence import Geofence
from masc.runtime.loop import Hooks, run_loop
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.predict import Envelope
from masc.runtime.safety import SafetyParams, guard_agents
from masc.runtime.world import ArrayWorld
from masc.vehicles import guidance
from masc.vehicles.guidance import GuidanceParams, loiter_radius_m, plane_command
from masc.vehicles.limits import FixedWingLimits

ARRIVE_MARGIN_M = 20.0
SUBSTEP_S = 0.5  # the model's integration step (the guidance model asks for dt <= 0.5 s)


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
class ScheduleFollower:
    """The schedule's timing (module docstring): from the time and the own position, the point to fly to and
    the speed; every vehicle's agent turns that into its own command."""

    tasks: list[Task]
    cruise_m_s: float
    v_min_m_s: float
    v_max_m_s: float
    arrive_radius_m: float
    index: int = 0
    outcomes: list[TaskOutcome] = field(default_factory=list)
    phase: str = "transit"
    last_xyz: tuple[float, float, float] | None = None
    first_xyz: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        self.outcomes = [TaskOutcome(t) for t in self.tasks]

    @property
    def done(self) -> bool:
        return self.index >= len(self.tasks)

    def target(self, t: float, p: tuple[float, float, float]) -> tuple[tuple[float, float, float], float]:
        """The point (ENU m) to fly to or circle at time ``t`` (s) from ``p``, and the airspeed (m/s)."""
        self.last_xyz = p
        if self.first_xyz is None:
            self.first_xyz = p
        while True:
            if self.index >= len(self.tasks):
                # circle the last task, or where it started when it has none (a target at its own position
                # would send it straight on, out of the area)
                self.phase = "done"
                return (self.tasks[-1].xyz_m if self.tasks else self.first_xyz), self.cruise_m_s
            task = self.tasks[self.index]
            out = self.outcomes[self.index]
            dist = math.hypot(task.xyz_m[0] - p[0], task.xyz_m[1] - p[1])
            if out.arrival_s is None and dist <= self.arrive_radius_m:
                out.arrival_s = t
            if out.arrival_s is None:
                self.phase = "transit"
                left = task.start_s - t
                need = (dist - self.arrive_radius_m) / left if left > 0 else math.inf
                return task.xyz_m, min(max(self.cruise_m_s, need, self.v_min_m_s), self.v_max_m_s)
            if out.service_start_s is None and t >= task.start_s:
                out.service_start_s = max(out.arrival_s, task.start_s)
            if out.service_start_s is not None and t >= out.service_start_s + task.duration_s:
                out.service_end_s = t
                self.index += 1
                continue
            self.phase = "servicing" if out.service_start_s is not None else "waiting"
            return task.xyz_m, self.cruise_m_s

    def report(self) -> ScheduleReport:
        return ScheduleReport(self.index, len(self.tasks), self.phase, tuple(replace(o) for o in self.outcomes))


@dataclass
class PlaneScheduleAgent:
    """Flies a :class:`ScheduleFollower` on the guidance model: ``own`` is its state row, the command
    (airspeed, altitude, yaw) the guided law toward (and around) the follower's point."""

    follower: ScheduleFollower
    params: GuidanceParams

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        row = np.asarray(own, dtype=float)
        point, speed = self.follower.target(t, (float(row[0]), float(row[1]), float(row[2])))
        radius = loiter_radius_m(self.params, speed)
        return np.array(plane_command(row, np.asarray(point), speed, radius)), []

    def report(self) -> ScheduleReport:
        return self.follower.report()


# --------------------------------------------------------------------------------------------- the plan
@dataclass(frozen=True)
class UavPlan:
    uav_id: int
    start_xyz_m: tuple[float, float, float]
    start_yaw_rad: float
    cruise_m_s: float
    params: GuidanceParams
    tasks: tuple[Task, ...]
    lost_at_s: float | None = None

    @property
    def arrive_radius_m(self) -> float:
        return loiter_radius_m(self.params, self.cruise_m_s) + ARRIVE_MARGIN_M

    def follower(self) -> ScheduleFollower:
        lim = self.params.limits
        return ScheduleFollower(list(self.tasks), self.cruise_m_s, lim.v_min_m_s, lim.v_max_m_s, self.arrive_radius_m)


@dataclass(frozen=True)
class FlightPlan:
    uavs: tuple[UavPlan, ...]
    horizon_s: float


def fleet_params(cruise_m_s: float, yaw_rate_deg_s: float) -> GuidanceParams:
    """Envelope of a plan's fixed-wing type: airspeed 0.7-1.3 x cruise, its yaw-rate limit, 30 deg of bank."""
    lim = FixedWingLimits(0.7 * cruise_m_s, 1.3 * cruise_m_s, 3.0, yaw_rate_deg_s, 30.0, 13.0)
    return GuidanceParams(limits=lim)


def flight_plan(outcome: Any, slack_s: float = 120.0) -> FlightPlan:
    """Per-UAV tasks (with windows) of a planned tasking mission (a :class:`masc.tasking.mission.Outcome`).

    Tasks are flown at the UAV's own altitude (a request's point is on the ground; the plan's UAVs survey it
    from their cruise height). A UAV the mission lost keeps the tasks it did before and ``lost_at_s``."""
    from masc.tasking.replan import LOST_BASE

    m = outcome.final
    exp = m.exp
    per: dict[int, list[tuple[int, float]]] = {}
    for j, (h, t) in m.plan.fixed.items():
        uid = h - LOST_BASE if h >= LOST_BASE else int(m.fleet.ids[h])
        per.setdefault(uid, []).append((j, t))
    for i, (path, times) in enumerate(zip(m.plan.paths, m.plan.times, strict=True)):
        for j, t in zip(path, times, strict=True):
            per.setdefault(int(m.fleet.ids[i]), []).append((j, t))
    fleet = outcome.setup.fleet
    uavs = []
    for k, uid in enumerate(int(u) for u in fleet.ids):
        z = float(fleet.xyz[k, 2])
        tasks = sorted(
            (
                Task(
                    (float(exp.xyz[j, 0]), float(exp.xyz[j, 1]), z),
                    float(t),
                    float(exp.duration[j]),
                    float(exp.start[j]),
                    float(exp.end[j]),
                    f"R{exp.requests[int(exp.req[j])].id}",
                )
                for j, t in per.get(uid, [])
            ),
            key=lambda task: task.start_s,
        )
        v = float(fleet.vel[k])
        yaw_rate = math.degrees(v / float(fleet.radius_m[k]))
        start = (float(fleet.xyz[k, 0]), float(fleet.xyz[k, 1]), z)
        lost = m.lost.get(uid)
        uavs.append(
            UavPlan(
                uid,
                start,
                float(fleet.psi[k]),
                v,
                fleet_params(v, yaw_rate),
                tuple(tasks),
                None if lost is None else float(lost),
            )
        )
    ends = [t.start_s + t.duration_s for u in uavs for t in u.tasks]
    return FlightPlan(tuple(uavs), (max(ends) if ends else 0.0) + slack_s)


def shared_services(plan: FlightPlan, radius_m: float) -> int:
    """Pairs of services by two different UAVs at points within ``radius_m`` (3-D) with overlapping planned
    service intervals ``[s_k, s_k + d_k]``: where the plan itself puts two UAVs at one place at one time."""
    rows = [(i, t) for i, u in enumerate(plan.uavs) for t in u.tasks]
    count = 0
    for a in range(len(rows)):
        i, ta = rows[a]
        for b in range(a + 1, len(rows)):
            j, tb = rows[b]
            if i == j or math.dist(ta.xyz_m, tb.xyz_m) >= radius_m:
                continue
            if ta.start_s < tb.start_s + tb.duration_s and tb.start_s < ta.start_s + ta.duration_s:
                count += 1
    return count


def task_metrics(reports: list[ScheduleReport], late_tolerance_s: float) -> dict[str, Any]:
    """Tasks reached within their windows and the lateness of the service starts against the plan."""
    outs = [o for r in reports for o in r.outcomes]
    late = [o.lateness_s for o in outs if o.lateness_s is not None]
    starts = [o.service_start_s for o in outs if o.service_start_s is not None]
    return {
        "tasks_total": len(outs),
        "tasks_reached": sum(o.reached(late_tolerance_s) for o in outs),
        "tasks_started": len(starts),
        "max_lateness_s": max(late) if late else 0.0,
        "mean_lateness_s": float(np.mean(late)) if late else 0.0,
        "mean_service_start_s": float(np.mean(starts)) if starts else 0.0,
    }


def task_rows(plan: FlightPlan, reports: list[ScheduleReport], late_tolerance_s: float) -> list[dict[str, Any]]:
    """One row per task flown: UAV, label, window, planned start, arrival, service start/end, reached."""
    rows = []
    for u, rep in zip(plan.uavs, reports, strict=True):
        for o in rep.outcomes:
            rows.append(
                {
                    "uav_id": u.uav_id,
                    "label": o.task.label,
                    "window_s": [o.task.earliest_s, o.task.latest_s],
                    "planned_start_s": o.task.start_s,
                    "duration_s": o.task.duration_s,
                    "arrival_s": o.arrival_s,
                    "service_start_s": o.service_start_s,
                    "service_end_s": o.service_end_s,
                    "lateness_s": o.lateness_s,
                    "reached": o.reached(late_tolerance_s),
                }
            )
    return rows


# --------------------------------------------------------------------------------------------- the flight
@dataclass
class Flight:
    """A flown plan: the schedule reports, the track (T, n, 3) at ``t_s`` (T,), which UAVs were flying, the
    metrics (tasks and safety) and the losses of separation as (t, x, y) rows."""

    reports: list[ScheduleReport]
    t_s: np.ndarray
    xyz_m: np.ndarray
    alive: np.ndarray
    metrics: dict[str, Any]
    separation_losses: np.ndarray


def _grouped_step(params: list[GuidanceParams]) -> Any:
    """The guidance model for a fleet of mixed types: one vectorised step per type."""
    groups: dict[GuidanceParams, np.ndarray] = {}
    for p in dict.fromkeys(params):
        groups[p] = np.flatnonzero([q == p for q in params])

    def step(state: np.ndarray, cmd: np.ndarray, h: float, _rng: Any) -> np.ndarray:
        out = state.copy()
        for p, rows in groups.items():
            out[rows] = guidance.step(state[rows], cmd[rows], h, p)
        return out

    return step


def fence_of(world: Any, buffer_m: float) -> Geofence:
    """The operations area: the scenario's world box grown by ``buffer_m``."""
    box = [
        (world.x_min_m, world.y_min_m),
        (world.x_max_m, world.y_min_m),
        (world.x_max_m, world.y_max_m),
        (world.x_min_m, world.y_max_m),
    ]
    return Geofence.from_polygons(box, buffer_m)


def fly(
    plan: FlightPlan,
    safety: SafetyParams,
    fence: Geofence | None,
    dt_s: float = 1.0,
    progress: Any = None,
) -> Flight:
    """Fly ``plan`` in process (module docstring); the guard flies when ``safety.enabled``."""
    n = len(plan.uavs)
    if n == 0:
        empty: dict[str, Any] = {**task_metrics([], dt_s), "shared_services": 0}
        add_to_metrics(empty, SafetyMonitor(safety.radius_m, fence))
        return Flight([], np.zeros(1), np.zeros((1, 0, 3)), np.zeros((1, 0), dtype=bool), empty, np.zeros((0, 3)))
    params = [u.params for u in plan.uavs]
    state = np.vstack(
        [
            guidance.initial_state(
                np.array([u.start_xyz_m[0]]),
                np.array([u.start_xyz_m[1]]),
                u.start_xyz_m[2],
                u.cruise_m_s,
                u.start_yaw_rad,
            )
            for u in plan.uavs
        ]
    ).reshape(n, 7)
    last = np.column_stack([state[:, guidance.V], state[:, guidance.H], state[:, guidance.PSI]])

    def stack(commands: list[Any]) -> np.ndarray:
        for i, c in enumerate(commands):
            if c is not None:  # a lost UAV holds what it last flew (the monitor no longer counts it)
                last[i] = c
        return last.copy()

    world = ArrayWorld(
        state,
        _grouped_step(params),
        guidance.positions,
        None,
        stack_commands=stack,
        substeps=max(1, math.ceil(dt_s / SUBSTEP_S - 1e-9)),
    )
    inner = [PlaneScheduleAgent(u.follower(), u.params) for u in plan.uavs]
    env = [Envelope(p.limits, tau_h_s=p.tau_h_s) for p in params]  # each UAV's own type
    altitude = float(np.mean([u.start_xyz_m[2] for u in plan.uavs])) if n else 0.0
    agents = guard_agents(inner, env, safety, altitude, fence)
    net = Network(n, NetworkParams(), rng=np.random.default_rng(0))
    monitor = SafetyMonitor(safety.radius_m, fence)
    lost_at = np.array([math.inf if u.lost_at_s is None else u.lost_at_s for u in plan.uavs])
    t_rec, xyz, alive_rec = [0.0], [guidance.positions(state)], [np.ones(n, dtype=bool)]
    monitor.record(0.0, xyz[0])

    def record(k: int, t: float, _commands: list[Any]) -> None:
        alive = t < lost_at
        for i in np.flatnonzero(~alive & net.alive):
            net.fail(int(i))
        p = guidance.positions(world.state)
        t_rec.append(t)
        xyz.append(p)
        alive_rec.append(alive)
        monitor.record(t, p, alive)

    def stop(_k: int, t: float) -> bool:
        return all(a.follower.done or t >= lost_at[i] for i, a in enumerate(inner))

    n_steps = int(math.ceil(plan.horizon_s / dt_s))
    run_loop(world, agents, net, dt_s, n_steps, Hooks(record=record, stop=stop, progress=progress))
    reports = [a.report() for a in inner]
    metrics = task_metrics(reports, dt_s)
    metrics["shared_services"] = shared_services(plan, safety.radius_m)
    add_to_metrics(metrics, monitor, agents)
    return Flight(
        reports,
        np.asarray(t_rec),
        np.asarray(xyz).reshape(-1, n, 3),
        np.asarray(alive_rec).reshape(-1, n),
        metrics,
        np.asarray(monitor.events, dtype=float).reshape(-1, 3),
    )
