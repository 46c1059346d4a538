"""Fly a tasking mission's per-UAV schedules over MAVLink, and the same agents in-process to compare with.

:func:`flight_plan` turns a tasking scenario's planned mission (:func:`masc.tasking.mission.run`) into one
:class:`~masc.bridges.mavlink.schedule.Task` list per UAV, with each sub-task's window. Both flights run the
same :class:`~masc.bridges.mavlink.schedule.ScheduleAgent` per UAV on :func:`masc.runtime.loop.run_loop`:

* :func:`fly_in_process` on an :class:`AutopilotWorld`: each UAV's simulated flight controller stepped
  directly (no MAVLink), the reference;
* :func:`fly_mavlink` on a :class:`~masc.bridges.mavlink.world.MavlinkWorld`: one connection per UAV, to the
  vehicles at ``endpoints`` or to simulated vehicles started in-process on free ports.

Tasks are flown at the UAV's own altitude (a request's point is on the ground; the plan's UAVs survey it from
their cruise height). A link lost (no heartbeat for ``link_timeout_s``) fails that UAV's agent, as any
failure does in the runtime; the vehicle heard again rejoins and goes on with its schedule.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.bridges.mavlink.autopilot import Autopilot, AutopilotConfig, step_together
from masc.bridges.mavlink.frames import Home
from masc.bridges.mavlink.guided import loiter_radius_m
from masc.bridges.mavlink.link import Endpoint, LossModel, VehicleLink
from masc.bridges.mavlink.schedule import ScheduleAgent, ScheduleReport, Task
from masc.bridges.mavlink.server import BackgroundVehicles, ServerConfig, VehicleSpec
from masc.bridges.mavlink.world import BridgeOptions, GuidedTarget, LinkReport, MavlinkWorld, VehicleState
from masc.comms.network import Network, NetworkParams
from masc.core.errors import DeviceError
from masc.runtime.loop import Hooks, run_loop
from masc.vehicles.guidance import GuidanceParams
from masc.vehicles.limits import FixedWingLimits

ARRIVE_MARGIN_M = 20.0
SIM_TICK_S = 0.2
"""Simulated seconds per tick of in-process simulated vehicles: a fifth of the default control period."""


@dataclass(frozen=True)
class UavPlan:
    uav_id: int
    start_xyz_m: tuple[float, float, float]
    start_yaw_rad: float
    cruise_m_s: float
    params: GuidanceParams
    tasks: tuple[Task, ...]

    @property
    def arrive_radius_m(self) -> float:
        return loiter_radius_m(self.params, self.cruise_m_s) + ARRIVE_MARGIN_M


@dataclass(frozen=True)
class FlightPlan:
    uavs: tuple[UavPlan, ...]
    horizon_s: float


def fleet_params(cruise_m_s: float, yaw_rate_deg_s: float) -> GuidanceParams:
    """Envelope of a plan's fixed-wing type: airspeed 0.7-1.3 x cruise, its yaw-rate limit, 30 deg of bank."""
    lim = FixedWingLimits(0.7 * cruise_m_s, 1.3 * cruise_m_s, 3.0, yaw_rate_deg_s, 30.0, 13.0)
    return GuidanceParams(limits=lim)


def flight_plan(outcome: Any, slack_s: float = 120.0) -> FlightPlan:
    """Per-UAV tasks (with windows) of a planned tasking mission (a :class:`masc.tasking.mission.Outcome`)."""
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
        uavs.append(UavPlan(uid, start, float(fleet.psi[k]), v, fleet_params(v, yaw_rate), tuple(tasks)))
    ends = [t.start_s + t.duration_s for u in uavs for t in u.tasks]
    return FlightPlan(tuple(uavs), (max(ends) if ends else 0.0) + slack_s)


def agents_of(plan: FlightPlan) -> list[ScheduleAgent]:
    return [
        ScheduleAgent(
            list(u.tasks), u.cruise_m_s, u.params.limits.v_min_m_s, u.params.limits.v_max_m_s, u.arrive_radius_m
        )
        for u in plan.uavs
    ]


def autopilot_configs(
    plan: FlightPlan, home: Home, initial: Sequence[VehicleState | None] | None = None
) -> list[AutopilotConfig]:
    """The UAVs' flight controllers at the plan's starts, or at the states ``initial`` (a flight's first step)."""
    out = []
    for k, u in enumerate(plan.uavs):
        s = initial[k] if initial is not None else None
        out.append(
            AutopilotConfig(
                model="sbiii",
                home=home,
                start_xyz_m=u.start_xyz_m if s is None else s.xyz_m,
                start_yaw_rad=u.start_yaw_rad if s is None else s.yaw_rad,
                airborne=True,
                cruise_m_s=u.cruise_m_s,
                start_airspeed_m_s=None if s is None else s.airspeed_m_s,
                guidance_params=u.params,
            )
        )
    return out


class AutopilotWorld:
    """The in-process reference: each UAV's simulated flight controller, stepped directly (no MAVLink)."""

    def __init__(self, configs: Sequence[AutopilotConfig]) -> None:
        self.aps = [Autopilot(c) for c in configs]
        self.n = len(self.aps)
        self.t_s = 0.0

    def begin_step(self, k: int, t: float) -> None:
        self.t_s = t

    def own(self, i: int) -> VehicleState:
        ap = self.aps[i]
        k = ap.kinematics()
        return VehicleState(ap.time_s, k.xyz_m, k.v_enu_m_s, k.yaw_rad, k.airspeed_m_s, ap.armed, ap.mode_name, True)

    def sense(self, t: float, i: int) -> Any:
        return None

    def positions(self) -> np.ndarray:
        return np.array([ap.position for ap in self.aps]).reshape(self.n, 3)

    def apply(self, commands: list[Any], dt: float) -> None:
        for ap, cmd in zip(self.aps, commands, strict=True):
            if isinstance(cmd, GuidedTarget):
                ap.change_speed(cmd.speed_m_s)
                ap.guided_target(np.array(cmd.xyz_m))
        step_together(self.aps, dt)


@dataclass
class FlightResult:
    """What a flight did: each UAV's schedule report at the end, its track, and (over MAVLink) the links."""

    reports: list[ScheduleReport]
    t_s: np.ndarray
    xyz_m: np.ndarray
    wall_time_s: float
    links: list[LinkReport] = field(default_factory=list)
    faults: dict[str, dict[str, int]] = field(default_factory=dict)
    steps: int = 0
    initial: list[VehicleState] = field(default_factory=list)

    def metrics(self, late_tolerance_s: float) -> dict[str, Any]:
        outs = [o for r in self.reports for o in r.outcomes]
        late = [o.lateness_s for o in outs if o.lateness_s is not None]
        starts = [o.service_start_s for o in outs if o.service_start_s is not None]
        steps = (
            np.linalg.norm(np.diff(self.xyz_m[:, :, :2], axis=0), axis=2) if self.xyz_m.shape[0] > 1 else np.zeros(0)
        )
        return {
            "tasks_total": len(outs),
            "tasks_reached": sum(o.reached(late_tolerance_s) for o in outs),
            "tasks_started": len(starts),
            "max_lateness_s": max(late) if late else 0.0,
            "mean_lateness_s": float(np.mean(late)) if late else 0.0,
            "mean_service_start_s": float(np.mean(starts)) if starts else 0.0,
            "path_length_m": float(np.sum(steps)),
            "uavs_lost": sum(bool(rep.lost_at_s) for rep in self.links),
            "mission_duration_s": float(self.t_s[-1]) if self.t_s.size else 0.0,
            "wall_time_s": self.wall_time_s,
        }


def _fly(
    world: Any,
    agents: list[ScheduleAgent],
    dt: float,
    horizon_s: float,
    on_step: Callable[[int, float, Any], None] | None = None,
) -> FlightResult:
    n = len(agents)
    net = Network(n, NetworkParams(), rng=np.random.default_rng(0))
    t_rec: list[float] = []
    xyz: list[np.ndarray] = []
    lost_before = np.zeros(n, dtype=bool)

    def record(k: int, t: float, _commands: list[Any]) -> None:
        t_rec.append(t)
        xyz.append(world.positions())
        lost = getattr(world, "lost", None)
        if lost is not None:
            for i in np.flatnonzero(lost & ~lost_before):
                net.fail(int(i))  # a lost link is a UAV failure for the agents
            for i in np.flatnonzero(~lost & lost_before):
                net.alive[int(i)] = True  # heard again: it rejoins
            lost_before[:] = lost
        if on_step is not None:
            on_step(k, t, world)

    def stop(_k: int, _t: float) -> bool:
        return all(a.index >= len(a.tasks) for a in agents)

    t0 = time.perf_counter()
    res = run_loop(world, agents, net, dt, int(math.ceil(horizon_s / dt)), Hooks(record=record, stop=stop))
    return FlightResult(
        [a.report() for a in agents],
        np.asarray(t_rec),
        np.asarray(xyz).reshape(-1, n, 3),
        time.perf_counter() - t0,
        steps=res.steps,
    )


def fly_in_process(
    plan: FlightPlan, home: Home, dt: float = 1.0, initial: Sequence[VehicleState | None] | None = None
) -> FlightResult:
    """The reference flight; from ``initial`` (e.g. a MAVLink flight's :attr:`FlightResult.initial`) if given.

    Real vehicles are wherever they are when the bridge has them ready (circling their start while the links
    came up), so the flight that a MAVLink flight is compared with starts from the same states.
    """
    return _fly(AutopilotWorld(autopilot_configs(plan, home, initial)), agents_of(plan), dt, plan.horizon_s)


@dataclass(frozen=True)
class MavlinkFlightConfig:
    """How to fly over MAVLink: control period (vehicle time), the simulated vehicles' speed-up, link options."""

    dt_s: float = 1.0
    speedup: float = 50.0
    options: BridgeOptions = field(default_factory=lambda: BridgeOptions(telemetry_hz=2.0))
    loss_prob: float = 0.0
    seed: int = 0


def fly_mavlink(
    plan: FlightPlan,
    home: Home,
    cfg: MavlinkFlightConfig,
    endpoints: Sequence[Endpoint] | None = None,
    sysids: Sequence[int] | None = None,
    on_step: Callable[[int, float, Any], None] | None = None,
) -> FlightResult:
    """Fly ``plan`` over one MAVLink connection per UAV (simulated vehicles in-process when ``endpoints`` is None).

    ``on_step(k, t, world)`` is called after each control step (a view, or a test that cuts a link).
    """
    ids = list(sysids) if sysids is not None else [u.uav_id for u in plan.uavs]
    vehicles: BackgroundVehicles | None = None
    if endpoints is None:
        specs = [VehicleSpec(s, 0, c) for s, c in zip(ids, autopilot_configs(plan, home), strict=True)]
        tick_hz = min(max(cfg.speedup / SIM_TICK_S, 50.0), 500.0)  # a simulator step of at most SIM_TICK_S
        vehicles = BackgroundVehicles(specs, ServerConfig(home=home, speedup=cfg.speedup, tick_hz=tick_hz)).start()
        endpoints = [Endpoint("udp", "127.0.0.1", p) for p in vehicles.ports]
    rng = np.random.default_rng(cfg.seed)
    links: list[VehicleLink] = []
    world: MavlinkWorld | None = None
    try:
        for ep, s, u in zip(endpoints, ids, plan.uavs, strict=True):
            links.append(VehicleLink(ep, s, f"UAV{u.uav_id}", LossModel(cfg.loss_prob, rng)))
        world = MavlinkWorld(links, home, cfg.options)
        ready = world.prepare(
            [world.mission_items(i, [(*t.xyz_m, t.duration_s) for t in u.tasks]) for i, u in enumerate(plan.uavs)]
        )
        if not ready:
            why = "; ".join(f"{r.label}: {', '.join(r.unacked + r.refused) or 'no telemetry'}" for r in world.reports)
            raise DeviceError(f"no vehicle is ready to fly on {', '.join(str(e) for e in endpoints)} ({why})")
        world.begin_step(0, 0.0)
        initial = [world.own(i) for i in range(world.n)]
        result = _fly(world, agents_of(plan), cfg.dt_s, plan.horizon_s, on_step)
        result.initial = initial
        result.links = world.reports
        result.faults = world.faults()
        return result
    finally:
        if world is not None:
            world.close()
        else:
            for link in links:
                link.close()
        if vehicles is not None:
            vehicles.stop()


RELATIVE_KEYS = ("tasks_reached", "tasks_started", "mean_service_start_s", "path_length_m", "mission_duration_s")


def compare(reference: dict[str, Any], flown: dict[str, Any]) -> dict[str, float]:
    """Relative differences ``|b - a| / |a|`` of the flights' comparable metrics (0 when both are 0).

    Lateness is compared apart (``lateness_difference_s``, absolute): both flights resolve arrivals to the
    control period, so sub-second lateness has no meaningful ratio.
    """
    out = {}
    for k in RELATIVE_KEYS:
        a, b = float(reference[k]), float(flown[k])
        out[k] = 0.0 if a == b else abs(b - a) / max(abs(a), 1e-9)
    return out


def lateness_difference_s(reference: dict[str, Any], flown: dict[str, Any]) -> float:
    return abs(float(flown["mean_lateness_s"]) - float(reference["mean_lateness_s"]))
