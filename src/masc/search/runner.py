"""Running a search scenario: build the world and the agents, loop, measure.

The loop follows the order of :func:`masc.sim.loop.run_loop` (sense -> act -> deliver -> step -> record) with
two additions that ``run_loop`` has no hook for: the run ends as soon as every true target has been declared
(``stop_when_all_found``), and the ground truth of the declarations is checked after each act. Per control
step k (t = k dt): move targets; deliver inboxes; for each UAV, camera look (sense) and ``act``; the network
queues the outboxes; the guidance model advances every UAV by ``substeps`` vehicle steps; record.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Network, NetworkParams
from masc.core.geometry import pairwise_distances
from masc.core.rng import streams
from masc.core.units import G0_M_S2
from masc.scenario.search import SearchScenario
from masc.search import belief
from masc.search.agent import AgentParams, SearchAgent
from masc.search.grid import SearchGrid
from masc.search.planner import Segment, make_segments
from masc.search.voronoi import GeodesicGraph
from masc.search.world import Camera, Targets, move_targets, place_targets
from masc.sim.registry import ProgressFn
from masc.vehicles import guidance
from masc.vehicles.envelope import envelope_violations
from masc.vehicles.limits import FixedWingLimits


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


def build_grid(sc: SearchScenario) -> SearchGrid:
    reg = sc.region
    try:
        return SearchGrid(
            reg.outer, reg.holes, reg.no_fly, [(b.polygon, b.height_m) for b in reg.buildings], reg.cell_m
        )
    except ValueError as err:
        from masc.core.errors import ScenarioError

        raise ScenarioError.single(sc.name or "<scenario>", "region", str(err)) from None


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

    limits = FixedWingLimits(
        v_min_m_s=u.v_min_m_s,
        v_max_m_s=u.v_max_m_s,
        a_max_m_s2=u.a_max_m_s2,
        yaw_rate_max_deg_s=u.turn_rate_max_deg_s,
        bank_max_deg=u.bank_max_deg,
    )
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
            safety_radius_m=u.safety_radius_m,
            planner=sc.planning.planner,
            fusion=sc.planning.fusion,
            eta_k=sc.planning.eta_k,
            replan_period_s=sc.planning.replan_period_s,
            dt_s=sc.dt_s,
            spread=spread,
            decay=decay,
            delay_steps=sc.comms.delay_steps,
            settle_s=2.0 * s.sensor_period_s,
        )
        agents.append(SearchAgent(ap, grid, graph, seg_cache[0.0], fly_graph))
        cams.append(Camera(grid, feet[i], s.pd, s.pf, s.sensor_period_s, s.look_model, rng[f"camera{i}"]))
    net = Network(
        n,
        NetworkParams(range_m=sc.comms.range_m, loss_prob=sc.comms.loss_prob, delay_steps=sc.comms.delay_steps),
        rng=rng["network"],
    )

    dt = sc.dt_s
    n_steps = int(np.ceil(sc.duration_s / dt))
    h = dt / sc.vehicle_substeps
    found_t = np.full(len(tpos), np.nan)
    false_cells: set[tuple[int, int]] = set()
    rec_t, rec_state = [0.0], [state.copy()]
    res_t: list[float] = []
    res_f: list[float] = []
    ent: list[float] = []
    found_curve: list[tuple[float, int]] = []
    snap_every = max(1, int(round(10.0 / dt)))
    result = SearchResult({}, {}, grid, seg_cache[0.0], targets0, tpos, found_t)
    neg = belief.look_increments(s.pd, s.pf)[1]
    min_sep = np.inf
    report_every = max(1, n_steps // 100)
    k_end = n_steps
    for k in range(n_steps):
        t = k * dt
        move_targets(tg, grid, dt, rng["motion"])
        tr, tc = grid.cells_of(tg.pos)
        truth = np.zeros(grid.free.shape, dtype=bool)
        truth[tr, tc] = True
        inboxes = net.deliver(k)
        commands = np.empty((n, 3))
        outboxes = []
        for i, ag in enumerate(agents):
            look = cams[i].look(t, state[i, 0], state[i, 1], state[i, 2], state[i, 4], truth)
            cmd, out = ag.act(t, state[i].copy(), look, inboxes[i])
            commands[i] = cmd
            outboxes.append(out)
            for r, c in ag.new_declarations:
                near = (np.abs(tr - r) <= (1 if moving else 0)) & (np.abs(tc - c) <= (1 if moving else 0))
                if near.any():
                    hit = near & np.isnan(found_t)
                    found_t[hit] = t
                else:
                    false_cells.add((r, c))
        net.send(k, outboxes, guidance.positions(state))
        for _ in range(sc.vehicle_substeps):
            state = guidance.step(state, commands, h, gparams)
        rec_t.append(t + dt)
        rec_state.append(state.copy())
        if n > 1:
            d = pairwise_distances(state[:, :2])
            min_sep = min(min_sep, float(d[np.triu_indices(n, 1)].min()))
        if k % snap_every == 0 or k == n_steps - 1:
            fr, en = [], []
            for ag in agents:
                dec, clr = belief.resolved(ag.q, q0, s.p_declare, s.p_clear, neg)
                fr.append(float(((dec | clr) & grid.free).sum() / grid.n_free))
                en.append(belief.entropy_bits(ag.q, grid.free))
            res_t.append(t + dt)
            res_f.append(float(np.mean(fr)))
            ent.append(float(np.mean(en)))
            found_curve.append((t + dt, int(np.isfinite(found_t).sum())))
            if keep_frames or k % (snap_every * 6) == 0:
                result.snap_t.append(t + dt)
                result.snap_p.append(np.asarray(belief.prob(agents[0].q)).astype(np.float32))
                result.snap_pos.append(state[:, :2].copy())
                result.snap_targets.append(tg.pos.copy())
        if progress is not None and (k % report_every == 0):
            progress(min(1.0, (k + 1) / n_steps))
        if sc.stop_when_all_found and len(tpos) and np.isfinite(found_t).all():
            k_end = k + 1
            break
    # final snapshot
    result.snap_t.append(k_end * dt)
    result.snap_p.append(np.asarray(belief.prob(agents[0].q)).astype(np.float32))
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
    nofly = grid.in_no_fly(S[:, :, :2].reshape(-1, 2)).reshape(S.shape[0], n) if grid.no_fly.any() else None
    all_found = len(tpos) > 0 and bool(np.isfinite(found_t).all())
    metrics: dict[str, Any] = {
        "t_all_found_s": float(np.nanmax(found_t)) if all_found else None,
        "found": int(np.isfinite(found_t).sum()),
        "targets": int(len(tpos)),
        "false_declarations": len(false_cells),
        "resolved_fraction_vs_time": [[round(a, 2), round(b, 5)] for a, b in zip(res_t, res_f, strict=True)],
        "entropy_vs_time": [[round(a, 2), round(b, 6)] for a, b in zip(res_t, ent, strict=True)],
        "found_vs_time": [[round(a, 2), b] for a, b in found_curve],
        "min_separation_m": float(min_sep) if np.isfinite(min_sep) else None,
        "limit_violations": int(sum(viol.values())),
        "limit_violations_by_channel": viol,
        "nofly_time_s": float(nofly.sum() * dt) if nofly is not None else 0.0,
        "bytes_per_uav_per_s": float(net.stats.bytes_sent / n / max(t_sim, dt)),
        "messages_sent": int(net.stats.messages_sent),
        "t_sim_s": float(t_sim),
        "found_times_s": [None if np.isnan(x) else float(x) for x in found_t],
        "planner": sc.planning.planner,
        "fusion": sc.planning.fusion,
        "prior_p": float(prior),
        "wall_time_s": wall,
        "speedup_vs_real_time": float(t_sim / wall) if wall > 0 else None,
    }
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
    }
    result.targets_end = tg.pos.copy()
    result.false_cells = sorted(false_cells)
    return result
