"""Running a search scenario: build the world and the agents, run the one loop, measure.

On :func:`masc.runtime.loop.run_loop`, per control step k (t = k dt): the targets move (world event); the
network delivers the inboxes; each UAV's camera looks (sense) and the UAV acts; the runner checks the cells
the UAVs report as declared against the ground truth; the network queues the outboxes; the guidance model
advances every UAV by ``substeps`` vehicle steps; record. The run ends as soon as every true target has been
declared (``stop_when_all_found``, the loop's stop hook).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Network
from masc.core.rng import streams
from masc.core.units import G0_M_S2
from masc.runtime import ArrayWorld, Hooks, ProgressFn
from masc.runtime.geofence import Geofence
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.predict import Envelope
from masc.runtime.safety import guard_agents
from masc.runtime.transport import transport_loop
from masc.scenario.search import SearchScenario
from masc.search import belief
from masc.search.agent import AgentParams, SearchAgent, SearchReport
from masc.search.grid import SearchGrid
from masc.search.planner import Segment, make_segments
from masc.search.voronoi import GeodesicGraph
from masc.search.world import Camera, Targets, move_targets, place_targets
from masc.vehicles import guidance
from masc.vehicles.envelope import envelope_violations


@dataclass
class SearchResult:
    """What a run produced: metrics, time series and snapshots for the plots."""

    metrics: dict[str, Any]
    series: dict[str, np.ndarray]
    grid: SearchGrid
    segments: list[Segment]
    targets0: np.ndarray
    targets_end: np.ndarray
    found_t: np.ndarray
    snap_t: list[float] = field(default_factory=list)
    snap_p: list[np.ndarray] = field(default_factory=list)
    snap_pos: list[np.ndarray] = field(default_factory=list)
    snap_targets: list[np.ndarray] = field(default_factory=list)
    false_cells: list[tuple[int, int]] = field(default_factory=list)
    safety_radius_m: float = 20.0


def build_grid(sc: SearchScenario) -> SearchGrid:
    reg = sc.region
    try:
        return SearchGrid(
            reg.outer, reg.holes, reg.no_fly, [(b.polygon, b.height_m) for b in reg.buildings], reg.cell_m
        )
    except ValueError as err:
        from masc.core.errors import ScenarioError

        raise ScenarioError.single(sc.name or "<scenario>", "region", str(err)) from None


def search_geofence(sc: SearchScenario) -> Geofence:
    """The operations area: the region's outer ring grown by ``safety.fence_buffer_m``, minus the no-fly zones."""
    reg = sc.region
    return Geofence.from_polygons(reg.outer, sc.safety.fence_buffer_m, reg.no_fly)


def _footprints(sc: SearchScenario) -> list[float]:
    cams = sc.uavs.cameras or [sc.uavs.camera] * sc.uavs.count
    out = []
    for cam in cams:
        if cam.fov_deg is not None:
            out.append(2.0 * sc.uavs.altitude_m * np.tan(np.radians(cam.fov_deg) / 2))
        else:
            out.append(cam.footprint_m)
    return out


def simulate(sc: SearchScenario, progress: ProgressFn | None = None, keep_frames: bool = False) -> SearchResult:
    """Run the scenario; returns metrics and recordings."""
    started = time.perf_counter()
    u = sc.uavs
    n = u.count
    grid = build_grid(sc)
    graph = GeodesicGraph(grid.free, grid.cell_m)
    fly_graph = None
    if grid.no_fly.any():
        from scipy import ndimage

        near = ndimage.binary_dilation(grid.no_fly, iterations=max(1, int(np.ceil(50.0 / grid.cell_m))))
        fly_graph = GeodesicGraph(~near, grid.cell_m)
    rng = streams(sc.seed, ["targets", "motion", "network", *[f"camera{i}" for i in range(n)]])
    from masc.core.errors import ScenarioError

    try:
        tpos = place_targets(grid, sc.targets.count, rng["targets"], sc.targets.min_spacing_m, sc.targets.positions)
    except ValueError as err:
        raise ScenarioError.single(sc.name or "<scenario>", "targets.positions", str(err)) from None
    moving = sc.targets.motion == "moving" and sc.targets.speed_m_s > 0
    tg = Targets(tpos.copy(), sc.targets.speed_m_s if moving else 0.0)
    targets0 = tpos.copy()

    limits = sc.envelope.limits()
    gparams = guidance.GuidanceParams(limits=limits)
    speeds = u.airspeed_m_s if isinstance(u.airspeed_m_s, list) else [u.airspeed_m_s] * n
    starts = u.starts or [(50.0 + 100.0 * i, -350.0) for i in range(n)]
    st = np.asarray(starts, dtype=float)
    state = guidance.initial_state(st[:, 0], st[:, 1], u.altitude_m, np.asarray(speeds), np.radians(u.start_yaw_deg))

    feet = _footprints(sc)
    s = sc.sensing
    prior = s.prior_p if s.prior_p is not None else min(0.5, max(sc.targets.count, 1) / grid.n_free)
    q0 = float(belief.logit(prior))
    spread, decay = belief.moving_target_rates(sc.targets.speed_m_s, sc.dt_s, grid.cell_m) if moving else (0.0, 0.0)
    seg_cache: dict[float, list[Segment]] = {}
    agents: list[SearchAgent] = []
    cams: list[Camera] = []
    for i in range(n):
        v = float(speeds[i])
        r_turn = max(v / limits.yaw_rate_max_rad_s, v * v / (G0_M_S2 * np.tan(limits.bank_max_rad)))
        if not seg_cache:  # one lane set for the whole team (claims name its segments): the narrowest camera's
            seg_cache[0.0] = make_segments(grid, min(feet), sc.planning.lane_overlap)
        ap = AgentParams(
            n=n,
            me=i,
            pd=s.pd,
            pf=s.pf,
            q0=q0,
            p_declare=s.p_declare,
            p_clear=s.p_clear,
            airspeed_m_s=v,
            altitude_m=u.altitude_m,
            turn_radius_m=float(r_turn),
            planner=sc.planning.planner,
            fusion=sc.planning.fusion,
            eta_k=sc.planning.eta_k,
            replan_period_s=sc.planning.replan_period_s,
            dt_s=sc.dt_s,
            spread=spread,
            decay=decay,
            delay_steps=sc.comms.delay_steps,
            settle_s=2.0 * s.sensor_period_s,
            targets=max(1, int(round(prior * grid.n_free))),
        )
        agents.append(SearchAgent(ap, grid, graph, seg_cache[0.0], fly_graph))
        cams.append(Camera(grid, feet[i], s.pd, s.pf, s.sensor_period_s, s.look_model, rng[f"camera{i}"]))
    fence = search_geofence(sc)
    flying = guard_agents(agents, Envelope(limits, tau_h_s=gparams.tau_h_s), sc.safety.params(), u.altitude_m, fence)
    monitor = SafetyMonitor(sc.safety.radius_m, fence)
    monitor.record(0.0, guidance.positions(state))
    net = sc.comms.silence(Network(n, sc.comms.network_params(), rng=rng["network"]))

    dt = sc.dt_s
    n_steps = int(np.ceil(sc.duration_s / dt))
    found_t = np.full(len(tpos), np.nan)
    false_cells: set[tuple[int, int]] = set()
    rec_t, rec_state = [0.0], [state.copy()]
    res_t: list[float] = []
    res_f: list[float] = []
    ent: list[float] = []
    found_curve: list[tuple[float, int]] = []
    snap_every = max(1, int(round(10.0 / dt)))
    result = SearchResult({}, {}, grid, seg_cache[0.0], targets0, tpos, found_t, safety_radius_m=sc.safety.radius_m)
    neg = belief.look_increments(s.pd, s.pf)[1]
    truth = [np.zeros(grid.free.shape, dtype=bool)]  # the cells that hold a target now
    target_cells: list[np.ndarray] = []
    maps: list[np.ndarray] = [ag.report().log_odds for ag in agents]

    def move(k: int, t: float, st: np.ndarray) -> np.ndarray:
        move_targets(tg, grid, dt, rng["motion"])
        tr, tc = grid.cells_of(tg.pos)
        here = np.zeros(grid.free.shape, dtype=bool)
        here[tr, tc] = True
        truth[0] = here
        target_cells[:] = [tr, tc]
        return st

    def look(t: float, st: np.ndarray, i: int) -> Any:
        return cams[i].look(t, st[i, 0], st[i, 1], st[i, 2], st[i, 4], truth[0])

    def check_declarations(k: int, t: float, reports: list[Any]) -> None:
        tr, tc = target_cells
        reach = 1 if moving else 0
        for i, rep in enumerate(reports):
            if not isinstance(rep, SearchReport):
                continue
            maps[i] = rep.log_odds
            for r, c in rep.declared:
                near = (np.abs(tr - r) <= reach) & (np.abs(tc - c) <= reach)
                if near.any():
                    found_t[near & np.isnan(found_t)] = t
                else:
                    false_cells.add((r, c))

    def record(k: int, t_after: float, commands: list[Any]) -> None:
        st = world.state
        rec_t.append(t_after)
        rec_state.append(st.copy())
        monitor.record(t_after, guidance.positions(st))
        if k % snap_every == 0 or k == n_steps - 1:
            fr, en = [], []
            for q in maps:
                dec, clr = belief.resolved(q, q0, s.p_declare, s.p_clear, neg)
                fr.append(float(((dec | clr) & grid.free).sum() / grid.n_free))
                en.append(belief.entropy_bits(q, grid.free))
            res_t.append(t_after)
            res_f.append(float(np.mean(fr)))
            ent.append(float(np.mean(en)))
            found_curve.append((t_after, int(np.isfinite(found_t).sum())))
            if keep_frames or k % (snap_every * 6) == 0:
                result.snap_t.append(t_after)
                result.snap_p.append(np.asarray(belief.prob(maps[0])).astype(np.float32))
                result.snap_pos.append(st[:, :2].copy())
                result.snap_targets.append(tg.pos.copy())

    def every_target_found(k: int, t_after: float) -> bool:
        return bool(sc.stop_when_all_found and len(tpos) and np.isfinite(found_t).all())

    def vehicle_step(st: np.ndarray, cmd: np.ndarray, h: float, _rng: Any) -> np.ndarray:
        return guidance.step(st, cmd, h, gparams)  # deterministic: no generator

    # a UAV whose agent is lost (its process died) flies on with its last command, as an autopilot holds
    # airspeed, altitude and heading when its mission computer goes quiet
    held = np.column_stack([state[:, guidance.V], state[:, guidance.H], state[:, guidance.PSI]])

    def stack(cmds: list[Any]) -> np.ndarray:
        for i, c in enumerate(cmds):
            if c is not None:
                held[i] = c
        return held.copy()

    world = ArrayWorld(
        state,
        vehicle_step,
        guidance.positions,
        None,
        sense=look,
        stack_commands=stack,
        events=move,
        substeps=sc.vehicle_substeps,
    )
    hooks = Hooks(reports=check_declarations, record=record, stop=every_target_found, progress=progress)
    loop = transport_loop(sc.runtime.transport, sc.runtime.settings())
    outcome = loop(world, flying, net, dt, n_steps, hooks)
    k_end = outcome.steps
    state = world.state
    # final snapshot
    result.snap_t.append(k_end * dt)
    result.snap_p.append(np.asarray(belief.prob(maps[0])).astype(np.float32))
    result.snap_pos.append(state[:, :2].copy())
    result.snap_targets.append(tg.pos.copy())
    found_curve.append((k_end * dt, int(np.isfinite(found_t).sum())))

    t_arr = np.asarray(rec_t)
    S = np.stack(rec_state)  # (T, n, 7)
    viol = envelope_violations(
        t_arr, S[:, :, guidance.V], S[:, :, guidance.PSI], limits, S[:, :, guidance.PHI], S[:, :, guidance.GAMMA]
    )
    t_sim = k_end * dt
    wall = time.perf_counter() - started
    all_found = len(tpos) > 0 and bool(np.isfinite(found_t).all())
    metrics: dict[str, Any] = {
        "t_all_found_s": float(np.nanmax(found_t)) if all_found else None,
        "found": int(np.isfinite(found_t).sum()),
        "targets": int(len(tpos)),
        "false_declarations": len(false_cells),
        "resolved_fraction_vs_time": [[round(a, 2), round(b, 5)] for a, b in zip(res_t, res_f, strict=True)],
        "entropy_vs_time": [[round(a, 2), round(b, 6)] for a, b in zip(res_t, ent, strict=True)],
        "found_vs_time": [[round(a, 2), b] for a, b in found_curve],
        "limit_violations": int(sum(viol.values())),
        "limit_violations_by_channel": viol,
        "bytes_per_uav_per_s": float(net.stats.bytes_sent / n / max(t_sim, dt)),
        "messages_sent": int(net.stats.messages_sent),
        "t_sim_s": float(t_sim),
        "found_times_s": [None if np.isnan(x) else float(x) for x in found_t],
        "planner": sc.planning.planner,
        "fusion": sc.planning.fusion,
        "prior_p": float(prior),
        "wall_time_s": wall,
        "speedup_vs_real_time": float(t_sim / wall) if wall > 0 else None,
        "lost_agents": [{"uav": x.agent, "t_s": x.t_s, "reason": x.reason.splitlines()[0]} for x in outcome.faults],
    }
    add_to_metrics(metrics, monitor, flying)
    result.metrics = metrics
    result.series = {
        "t": t_arr,
        "x": S[:, :, guidance.X],
        "y": S[:, :, guidance.Y],
        "h": S[:, :, guidance.H],
        "v": S[:, :, guidance.V],
        "psi": S[:, :, guidance.PSI],
        "phi": S[:, :, guidance.PHI],
        "resolved_t": np.asarray(res_t),
        "resolved_fraction": np.asarray(res_f),
        "entropy_bits": np.asarray(ent),
        "targets_start": targets0,
        "targets_end": tg.pos.copy(),
        "found_t": found_t,
        "separation_losses": np.asarray(monitor.events, dtype=float).reshape(-1, 3),  # (t, x, y) rows
    }
    result.targets_end = tg.pos.copy()
    result.false_cells = sorted(false_cells)
    return result
