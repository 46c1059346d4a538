"""Fly a tasking mission's per-UAV schedules over MAVLink, and the same agents in-process to compare with.

:func:`flight_plan` turns a tasking scenario's planned mission (:func:`masc.tasking.mission.run`) into one
:class:`~masc.bridges.mavlink.schedule.Task` list per UAV, with each sub-task's window. Both flights run the
same :class:`~masc.bridges.mavlink.schedule.ScheduleAgent` per UAV on :func:`masc.runtime.loop.run_loop`,
each behind its safety guard (:class:`~masc.bridges.mavlink.schedule.GuidedGuard`) unless the flight's
:class:`FlightSafety` turns it off, and counted by the :class:`~masc.runtime.monitor.SafetyMonitor` either way:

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
from masc.bridges.mavlink.link import Endpoint, LossModel, VehicleLink
from masc.bridges.mavlink.schedule import GuidedGuard, ScheduleAgent, ScheduleReport
from masc.bridges.mavlink.server import BackgroundVehicles, ServerConfig, VehicleSpec
from masc.bridges.mavlink.world import BridgeOptions, GuidedTarget, LinkReport, MavlinkWorld, VehicleState
from masc.comms.network import Network, NetworkParams
from masc.core.errors import DeviceError
from masc.runtime.geofence import Geofence
from masc.runtime.loop import Hooks, run_loop
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.predict import Envelope
from masc.runtime.safety import SafetyParams, guard_agents
from masc.tasking.flight import FlightPlan, UavPlan, fleet_params, flight_plan, task_metrics

__all__ = [
    "FlightPlan",
    "FlightResult",
    "FlightSafety",
    "MavlinkFlightConfig",
    "UavPlan",
    "fleet_params",
    "flight_plan",
    "fly_in_process",
    "fly_mavlink",
]

SIM_TICK_S = 0.2
"""Simulated seconds per tick of in-process simulated vehicles: a fifth of the default control period."""


def agents_of(plan: FlightPlan) -> list[ScheduleAgent]:
    return [
        ScheduleAgent(
            list(u.tasks), u.cruise_m_s, u.params.limits.v_min_m_s, u.params.limits.v_max_m_s, u.arrive_radius_m
        )
        for u in plan.uavs
    ]


def guarded(plan: FlightPlan, safety: SafetyParams, fence: Geofence | None) -> tuple[list[ScheduleAgent], list[Any]]:
    """The schedule agents, and what the loop runs: each behind its guard (:class:`GuidedGuard`) when
    ``safety.enabled``, else the agents themselves."""
    inner = agents_of(plan)
    if not plan.uavs:
        return inner, list(inner)
    env = [Envelope(u.params.limits, tau_h_s=u.params.tau_h_s) for u in plan.uavs]  # each UAV's own type
    altitude = float(np.mean([u.start_xyz_m[2] for u in plan.uavs]))
    adapters = [GuidedGuard(u.params) for u in plan.uavs]
    return inner, guard_agents(inner, env, safety, altitude, fence, adapters)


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
    """What a flight did: each UAV's schedule report at the end, its track, and (over MAVLink) the links;
    ``safety`` the monitor's figures (:func:`masc.runtime.monitor.add_to_metrics`), ``separation_losses``
    (L, 3) rows (t, x, y)."""

    reports: list[ScheduleReport]
    t_s: np.ndarray
    xyz_m: np.ndarray
    wall_time_s: float
    links: list[LinkReport] = field(default_factory=list)
    faults: dict[str, dict[str, int]] = field(default_factory=dict)
    steps: int = 0
    initial: list[VehicleState] = field(default_factory=list)
    safety: dict[str, Any] = field(default_factory=dict)
    separation_losses: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    def metrics(self, late_tolerance_s: float) -> dict[str, Any]:
        steps = (
            np.linalg.norm(np.diff(self.xyz_m[:, :, :2], axis=0), axis=2) if self.xyz_m.shape[0] > 1 else np.zeros(0)
        )
        return {
            **task_metrics(self.reports, late_tolerance_s),
            "path_length_m": float(np.sum(steps)),
            "uavs_lost": sum(bool(rep.lost_at_s) for rep in self.links),
            "mission_duration_s": float(self.t_s[-1]) if self.t_s.size else 0.0,
            "wall_time_s": self.wall_time_s,
            **self.safety,
        }


@dataclass(frozen=True)
class FlightSafety:
    """The safety layer of a flight (on unless ``params.enabled`` is off) and the geofence it keeps to."""

    params: SafetyParams = field(default_factory=SafetyParams)
    fence: Geofence | None = None


def _fly(
    world: Any,
    plan: FlightPlan,
    dt: float,
    safety: FlightSafety,
    on_step: Callable[[int, float, Any], None] | None = None,
) -> FlightResult:
    inner, agents = guarded(plan, safety.params, safety.fence)
    n = len(agents)
    net = Network(n, NetworkParams(), rng=np.random.default_rng(0))
    monitor = SafetyMonitor(safety.params.radius_m, safety.fence)
    lost_at = np.array([math.inf if u.lost_at_s is None else u.lost_at_s for u in plan.uavs])
    t_rec: list[float] = []
    xyz: list[np.ndarray] = []
    lost_before = np.zeros(n, dtype=bool)

    def record(k: int, t: float, _commands: list[Any]) -> None:
        t_rec.append(t)
        p = world.positions()
        xyz.append(p)
        monitor.record(t, p, t < lost_at)  # a UAV the mission lost leaves the count
        lost = getattr(world, "lost", None)
        if lost is not None:
            for i in np.flatnonzero(lost & ~lost_before):
                net.fail(int(i))  # a lost link is a UAV failure for the agents
            for i in np.flatnonzero(~lost & lost_before):
                net.alive[int(i)] = True  # heard again: it rejoins
            lost_before[:] = lost
        if on_step is not None:
            on_step(k, t, world)

    def stop(_k: int, t: float) -> bool:
        return all(a.done or t >= lost_at[i] for i, a in enumerate(inner))

    t0 = time.perf_counter()
    res = run_loop(world, agents, net, dt, int(math.ceil(plan.horizon_s / dt)), Hooks(record=record, stop=stop))
    metrics: dict[str, Any] = {}
    add_to_metrics(metrics, monitor, agents)
    return FlightResult(
        [a.report() for a in inner],
        np.asarray(t_rec),
        np.asarray(xyz).reshape(-1, n, 3),
        time.perf_counter() - t0,
        steps=res.steps,
        safety=metrics,
        separation_losses=np.asarray(monitor.events, dtype=float).reshape(-1, 3),
    )


def fly_in_process(
    plan: FlightPlan,
    home: Home,
    dt: float = 1.0,
    initial: Sequence[VehicleState | None] | None = None,
    safety: FlightSafety | None = None,
) -> FlightResult:
    """The reference flight; from ``initial`` (e.g. a MAVLink flight's :attr:`FlightResult.initial`) if given.

    Real vehicles are wherever they are when the bridge has them ready (circling their start while the links
    came up), so the flight that a MAVLink flight is compared with starts from the same states.
    """
    world = AutopilotWorld(autopilot_configs(plan, home, initial))
    return _fly(world, plan, dt, safety or FlightSafety())


@dataclass(frozen=True)
class MavlinkFlightConfig:
    """How to fly over MAVLink: control period (vehicle time), the simulated vehicles' speed-up, link options,
    the safety layer between each schedule agent and its vehicle."""

    dt_s: float = 1.0
    speedup: float = 50.0
    options: BridgeOptions = field(default_factory=lambda: BridgeOptions(telemetry_hz=2.0))
    loss_prob: float = 0.0
    seed: int = 0
    safety: FlightSafety = field(default_factory=FlightSafety)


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
        result = _fly(world, plan, cfg.dt_s, cfg.safety, on_step)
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
