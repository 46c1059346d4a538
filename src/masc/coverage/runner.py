"""Simulation of one coverage scenario on the one run loop; returns time series and metrics.

The order is the loop's (events -> deliver -> sense -> act -> send -> step -> record,
:mod:`masc.runtime.loop`). World events (failures) happen before a step: the network stops carrying the failed
UAV's messages (``Network.fail``) and it leaves the coverage and connectivity figures. Coverage, connectivity
and ``lambda_2`` are measured on the alive UAVs after every step; the stations come from the UAVs' reports.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from masc.comms.network import Network, algebraic_connectivity, is_connected
from masc.core.geometry import yaw_of
from masc.core.rng import streams
from masc.core.units import DEG, G0_M_S2
from masc.coverage.agent import CoverageParams, CoverageReport, FixedWingCoverageAgent
from masc.coverage.integrator import IntegratorCoverageAgent, integrator_step
from masc.coverage.liveness import silence_threshold
from masc.coverage.metrics import (
    downsample,
    first_time_at_least,
    held_from,
    lowest_after,
    mean_over,
    phase_fractions,
    recovery_time,
)
from masc.coverage.stations import mst_longest
from masc.coverage.voronoi import coverage_grid, covered_fraction
from masc.runtime import ArrayWorld, Hooks
from masc.runtime.geofence import Geofence
from masc.runtime.loop import AgentFault
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.predict import Envelope
from masc.runtime.safety import guard_agents
from masc.runtime.transport import transport_loop
from masc.scenario.coverage import CoverageScenario
from masc.sim.registry import StageProgressFn
from masc.vehicles import guidance
from masc.vehicles.envelope import envelope_violations
from masc.vehicles.limits import FixedWingLimits


@dataclass
class CoverageResult:
    """What a run produced: time series (T = steps + 1 samples), snapshots of the plans, and metrics."""

    t: np.ndarray  # (T,)
    pos: np.ndarray  # (T, n, 2)
    station: np.ndarray  # (T, n, 2)
    alive: np.ndarray  # (T, n) bool
    coverage: np.ndarray  # (T,)
    connected: np.ndarray  # (T,) bool
    lambda2: np.ndarray  # (T,)
    psi: np.ndarray  # (T, n)
    metrics: dict[str, Any] = field(default_factory=dict)
    separation_losses: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (t, x, y) rows

    def arrays(self) -> dict[str, np.ndarray]:
        return {
            "t": self.t,
            "pos": self.pos,
            "station": self.station,
            "alive": self.alive,
            "coverage": self.coverage,
            "connected": self.connected,
            "lambda2": self.lambda2,
            "psi": self.psi,
        }


def start_positions(sc: CoverageScenario, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Start positions (n, 2) and yaws (n,) from the start cluster (the Matlab ``rand(n,2)*w - w/2``)."""
    area = Polygon(sc.area_m)
    if sc.start.positions_m is not None:
        pos = np.asarray(sc.start.positions_m, float)
    else:
        c = np.asarray(sc.start.centre_m if sc.start.centre_m is not None else area.centroid.coords[0], float)
        w = sc.start.width_m
        pos = c + rng.random((sc.n_uavs, 2)) * w - w / 2
        if sc.mode == "fixed_wing":  # (the Matlab excerpt's single integrators are points in abstract units)
            pos = _spread_apart(pos, lambda: c + rng.random(2) * w - w / 2, sc.safety.radius_m)
    if sc.start.heading == "random":
        psi = rng.uniform(-np.pi, np.pi, sc.n_uavs)
    elif sc.start.heading == "north":
        psi = np.zeros(sc.n_uavs)
    else:
        away = pos - pos.mean(axis=0)
        away[np.hypot(away[:, 0], away[:, 1]) < 1e-9] = (0.0, 1.0)
        psi = np.asarray(yaw_of(away))
    return pos, psi


START_DRAWS = 1000
"""Draws of a start position before the box is declared too small for the team at the safety radius."""


def _spread_apart(pos: np.ndarray, draw: Callable[[], np.ndarray], radius: float) -> np.ndarray:
    """The start positions (n, 2) with every UAV at least ``radius`` from the ones before it.

    A team is not launched inside each other's safety radius. A UAV closer than ``radius`` to an earlier one
    is drawn again (dart throwing), so a draw that is already spread out is kept as it is. ValueError when a
    UAV cannot be placed in :data:`START_DRAWS` draws (validation refuses such boxes first)."""
    out = pos.copy()
    for i in range(1, len(out)):
        draws = 0
        while np.hypot(*(out[:i] - out[i]).T).min() < radius:
            if draws == START_DRAWS:
                raise ValueError(f"start.width_m: {len(out)} UAVs do not fit {radius:g} m apart in the start box")
            out[i] = draw()
            draws += 1
    return out


def fixed_wing_limits(sc: CoverageScenario) -> FixedWingLimits:
    """Envelope for the scenario: airspeed fixed at ``speed``, the scenario's turn rate, enough bank for it."""
    bank_needed = float(np.degrees(np.arctan(sc.speed_m_s * sc.turn_rate_max_deg_s * DEG / G0_M_S2)))
    return FixedWingLimits(
        v_min_m_s=sc.speed_m_s,
        v_max_m_s=sc.speed_m_s,
        a_max_m_s2=3.0,
        yaw_rate_max_deg_s=sc.turn_rate_max_deg_s,
        bank_max_deg=max(12.0, 1.5 * bank_needed),
    )


def simulate(sc: CoverageScenario, progress: StageProgressFn | None = None) -> CoverageResult:
    """Run the scenario; metrics include everything except files.

    ``progress(stage, fraction)`` hears ``planning`` (the on-board deployment plan, made during the first
    control step: its share is unknown), ``simulate`` (the loop) and ``metrics``."""
    started = time.perf_counter()
    rngs = streams(sc.seed, ["start", "network", "vehicles"])
    area = Polygon(sc.area_m)
    grid = coverage_grid(area, sc.grid_cell_m)
    pos0, psi0 = start_positions(sc, rngs["start"])
    n = sc.n_uavs
    matlab = sc.mode == "matlab"
    omega = 0.0 if matlab else sc.turn_rate_max_deg_s * DEG
    fail_after = silence_threshold(sc.comms.loss_prob, sc.dt_s, sc.horizon_s, n, CoverageParams.fail_after_s)
    params = CoverageParams(
        area=area,
        coverage_radius=sc.coverage_radius_m,
        link_range=sc.comms.range_m,
        link_margin=sc.link_margin_m,
        speed=sc.speed_m_s,
        omega=omega,
        loiter_radius=sc.loiter_radius,
        dt=sc.dt_s,
        plan_speed=sc.speed_m_s if matlab else sc.plan_speed_m_s,
        travel_weight=sc.travel_weight,
        altitude=sc.altitude_m,
        planned_deployment=sc.deployment == "planned",
        fail_after_s=fail_after,
        team_size=n,
        # the plan keeps the tracks apart by the safety radius plus what tracking a plan may cost
        plan_separation_m=sc.safety.radius_m + CoverageParams.track_margin_m,
        # the recovery's deadline stays as far from the failure as with lossless links
        recovery_deadline_s=max(20.0, CoverageParams.recovery_deadline_s - (fail_after - CoverageParams.fail_after_s)),
    )
    agents: list[Any]
    if matlab:
        agents = [IntegratorCoverageAgent(i, pos0[i], params) for i in range(n)]
        state = pos0.copy()

        def vehicle_step(s: np.ndarray, c: np.ndarray, h: float, rng: np.random.Generator) -> np.ndarray:
            return integrator_step(s, c, h)

        def positions(s: np.ndarray) -> np.ndarray:
            return s[:, :2]

        substeps = 1
        last_cmd = np.zeros((n, 2))
    else:
        gp = guidance.GuidanceParams(limits=fixed_wing_limits(sc))
        state = guidance.initial_state(pos0[:, 0], pos0[:, 1], sc.altitude_m, sc.speed_m_s, psi0)
        agents = [FixedWingCoverageAgent(i, pos0[i], params) for i in range(n)]

        def vehicle_step(s: np.ndarray, c: np.ndarray, h: float, rng: np.random.Generator) -> np.ndarray:
            return guidance.step(s, c, h, gp)

        def positions(s: np.ndarray) -> np.ndarray:
            return s[:, [guidance.X, guidance.Y]]

        substeps = max(1, int(round(sc.dt_s / 0.1)))
        last_cmd = np.column_stack([np.full(n, sc.speed_m_s), np.full(n, sc.altitude_m), psi0])

    fence = Geofence.from_polygons(sc.area_m, sc.safety.fence_buffer_m)
    monitor = SafetyMonitor(sc.safety.radius_m, fence)
    flying = agents
    if not matlab:  # the seed's single integrators are not fixed-wing vehicles: the monitor counts, no guard
        env = Envelope(fixed_wing_limits(sc), tau_h_s=gp.tau_h_s)
        flying = guard_agents(agents, env, sc.safety.params(), sc.altitude_m, fence)
    network = sc.comms.silence(Network(n, sc.comms.network_params(), rng=rngs["network"]))
    n_steps = int(round(sc.horizon_s / sc.dt_s))
    fail_step = {f.uav: int(np.ceil(f.t_s / sc.dt_s - 1e-9)) for f in sc.failures}

    ts: list[float] = []
    P: list[np.ndarray] = []
    S: list[np.ndarray] = []
    A: list[np.ndarray] = []
    C: list[float] = []
    K: list[bool] = []
    L2: list[float] = []
    PSIs: list[np.ndarray] = []
    bottleneck = [0.0]

    # what the runner knows of each agent: its latest typed report (a dead UAV's last one stays)
    latest: list[CoverageReport] = [agent.report() for agent in agents]

    def keep_reports(k: int, t: float, reps: list[Any]) -> None:
        for i, rep in enumerate(reps):
            if rep is not None:
                latest[i] = rep

    def measure(t: float, s: np.ndarray) -> None:
        xy = positions(s)
        alive = network.alive.copy()
        ts.append(t)
        P.append(xy.copy())
        S.append(np.array([rep.station for rep in latest]))
        A.append(alive)
        C.append(covered_fraction(grid, xy[alive], sc.coverage_radius_m))
        adj = network.links(xy)[np.ix_(alive, alive)]
        K.append(is_connected(adj))
        L2.append(algebraic_connectivity(adj) if alive.sum() > 1 else 0.0)
        PSIs.append(np.zeros(n) if matlab else s[:, guidance.PSI].copy())
        monitor.record(t, xy if matlab else guidance.positions(s), alive)
        bottleneck[0] = max(bottleneck[0], mst_longest(xy[alive]))

    def before_step(k: int, t: float, s: np.ndarray) -> np.ndarray:
        for uav, ks in fail_step.items():
            if ks == k:
                network.fail(uav)
        return s

    def stack(cmds: list[Any]) -> np.ndarray:
        for i, c in enumerate(cmds):
            if c is not None:
                last_cmd[i] = c
            elif matlab:
                last_cmd[i] = 0.0
        return last_cmd.copy()

    world = ArrayWorld(
        state, vehicle_step, positions, rngs["vehicles"], stack_commands=stack, events=before_step, substeps=substeps
    )
    planning = [not matlab]  # fixed-wing agents plan the deployment on board once they hear the cluster

    def loop_progress(fraction: float) -> None:
        if progress is None:
            return
        if planning[0]:  # the on-board plan is done once an agent reports that it has deployed
            if not any(rep.deployed for rep in latest) and fraction < 1.0:
                progress("planning", None)
                return
            progress("planning", 1.0)
            planning[0] = False
        progress("simulate", fraction)

    if progress is not None:
        progress("planning" if planning[0] else "simulate", None if planning[0] else 0.0)
    measure(0.0, world.state)
    hooks = Hooks(reports=keep_reports, record=lambda k, t, c: measure(t, world.state), progress=loop_progress)
    loop = transport_loop(sc.runtime.transport, sc.runtime.settings())
    lost = loop(world, flying, network, sc.dt_s, n_steps, hooks).faults
    if progress is not None:
        progress("metrics", None)
    res = CoverageResult(
        t=np.asarray(ts),
        pos=np.asarray(P),
        station=np.asarray(S),
        alive=np.asarray(A),
        coverage=np.asarray(C),
        connected=np.asarray(K),
        lambda2=np.asarray(L2),
        psi=np.asarray(PSIs),
    )
    res.metrics = compute_metrics(sc, res, time.perf_counter() - started, lost)
    add_to_metrics(res.metrics, monitor, flying)
    res.separation_losses = np.asarray(monitor.events, dtype=float).reshape(-1, 3)
    # the shortest link range that would have kept the alive UAVs connected at every step
    res.metrics["max_bottleneck_link_m"] = bottleneck[0]
    # failures a surviving UAV declared of a UAV that had not failed (the detector's false alarms)
    really = {f.uav for f in sc.failures} | {x.agent for x in lost}
    res.metrics["false_failures"] = sum(
        len(set(rep.declared_failed) - really) for i, rep in enumerate(latest) if network.alive[i]
    )
    return res


def _violations(sc: CoverageScenario, res: CoverageResult) -> int:
    if sc.mode == "matlab":
        step = np.hypot(*np.moveaxis(np.diff(res.pos, axis=0), -1, 0))
        return int((step > sc.speed_m_s * sc.dt_s * (1 + 1e-6)).sum())
    total = 0
    lim = fixed_wing_limits(sc)
    for i in range(res.pos.shape[1]):
        alive = res.alive[:, i]
        v = np.full((int(alive.sum()), 1), sc.speed_m_s)
        counts = envelope_violations(res.t[alive], v, res.psi[alive, i : i + 1], lim)
        total += sum(counts.values())
    return total


def compute_metrics(
    sc: CoverageScenario, res: CoverageResult, wall: float, lost: Sequence[AgentFault] = ()
) -> dict[str, Any]:
    """The run's figures; ``lost`` are the agents whose process stopped answering (failures like the scheduled
    ones: each gets its recovery figures in ``recovery_time_s`` and is listed in ``lost_agents``)."""
    t, cov = res.t, res.coverage
    every = max(sc.dt_s, 5.0 if sc.mode == "fixed_wing" else 5 * sc.dt_s)
    failures = [(f.t_s, f.uav) for f in sc.failures] + [(x.t_s, x.agent) for x in lost]
    times = sorted(tf for tf, _ in failures)

    def next_failure(tf: float) -> float | None:
        later = [x for x in times if x > tf + 1e-9]
        return later[0] if later else None

    recovery = [
        {
            "uav": uav,
            "t_s": tf,
            "recovery_s": recovery_time(t, cov, tf, 0.95, next_failure(tf)),
            "lowest_coverage": lowest_after(t, cov, tf, next_failure(tf)),
            "coverage_after_s": {str(d): _at(t, cov, tf + d) for d in (30, 60)},
        }
        for tf, uav in failures
    ]
    first_failure = times[0] if times else None
    return {
        "coverage_vs_time": downsample(t, cov, every),
        "final_coverage": float(cov[-1]),
        "t95_s": first_time_at_least(t, cov, 0.95),
        "t95_held_s": held_from(t, cov, 0.95, until=first_failure),
        "t99_s": first_time_at_least(t, cov, 0.99),
        "t99_held_s": held_from(t, cov, 0.99, until=first_failure),
        "mean_coverage_300_600": mean_over(t, cov, 300.0, 600.0),
        "connected_fraction": float(res.connected.mean()),
        "connected_by_phase": phase_fractions(t, res.connected, times),
        "min_lambda2": float(res.lambda2.min()),
        "recovery_time_s": recovery,
        "limit_violations": _violations(sc, res),
        "lost_agents": [{"uav": x.agent, "t_s": x.t_s, "reason": x.reason.splitlines()[0]} for x in lost],
        "wall_time_s": wall,
    }


def _at(t: np.ndarray, values: np.ndarray, when: float) -> float | None:
    if when > t[-1] + 1e-9:
        return None
    return float(values[int(np.searchsorted(t, when - 1e-9))])
