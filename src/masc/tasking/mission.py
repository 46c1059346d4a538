"""A whole mission from a tasking scenario with requests: plan, suggest variations, replan on events, check links.

Pipeline (every planning step is the decentralised coupled CBBA of :mod:`masc.tasking.coupled`):

1. the fleet (agents with their start heading and minimum turn radius ``v / yaw_rate_max``), the requests
   and, when the scenario has a CSG with a window W, the relay chain over the CSG (a request with one UAV,
   interval W, visits of ``min_link_s``) so that the "some UAV linked to the CSG in every window" rule is
   planned for (with a value above every request's, so it is planned first); the CSG itself joins the
   consensus as a relay node that never bids (``links.csg_relays``);
2. links for the consensus from the current positions: range and line of sight over the obstacles
   (:mod:`masc.tasking.links`); loss from ``network.loss_prob``; with delays or partitions the asynchronous
   nodes of :mod:`masc.tasking.asynchronous`, else the synchronous engine of :mod:`masc.tasking.engine`;
3. the initial plan, the centralised sequential-greedy baseline for comparison, and minimal variations of
   the requests left unserviced (:mod:`masc.tasking.variations`), each confirmed by re-running the planner
   from scratch with the variation applied;
4. each replanning event in time order (:mod:`masc.tasking.replan`);
5. the flown trajectories (:mod:`masc.tasking.trajectories`) and the CSG window check.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from masc.runtime.loop import LoopFn, run_loop
from masc.runtime.transport import transport_loop
from masc.scenario.tasking import TaskingScenario
from masc.scenario.tasking_mission import RequestSpec
from masc.tasking.asynchronous import Partition, run_async_cbba
from masc.tasking.baseline import sequential_greedy
from masc.tasking.coupled import Runner, plan_coupled
from masc.tasking.engine import CbbaOptions, graph_components, resolve_engine, run_cbba
from masc.tasking.links import CsgReport, LineOfSight, Obstacle, csg_windows
from masc.tasking.mission_instances import fleet_from
from masc.tasking.problem import Problem
from masc.tasking.replan import LOST_BASE, Mission, ReplanEvent, ReplanReport, replan
from masc.tasking.requests import (
    STATION_TYPE,
    ExpansionParams,
    Fleet,
    Request,
    TravelModel,
    compatibility,
    expand,
)
from masc.tasking.scoring import ScoreFunction
from masc.tasking.trajectories import Visit, flown_path, positions
from masc.tasking.variations import VariationReport, suggest_variations

RELAY_ID = -1
RELAY_VALUE = 1.0e4
"""Value of the relay chain over the CSG: a constraint, so it outbids every request (values are ~100)."""
STATION_ID = -1


def to_request(r: RequestSpec) -> Request:
    return Request(
        id=r.id,
        xyz=(r.x_m, r.y_m, r.z_m),
        k=r.uavs_required,
        earliest_s=r.earliest_first_visit_s,
        latest_s=r.latest_first_visit_s,
        duration_s=r.min_duration_s,
        interval_s=r.max_interval_s,
        horizon_s=r.revisit_until_s,
        value=r.value,
        lam=r.lambda_per_s,
        uav_types=None if r.uav_types is None else tuple(r.uav_types),
        heading_rad=None if r.heading_deg is None else math.radians(r.heading_deg),
    )


@dataclass
class Setup:
    """Everything the planner needs, from the scenario."""

    sc: TaskingScenario
    fleet: Fleet
    requests: list[Request]
    params: ExpansionParams
    los: LineOfSight
    centre: tuple[float, float]
    horizon_s: float
    csg_from_s: float
    max_depth: int
    travel: str
    rng: np.random.Generator
    station: Fleet | None = None
    loop: LoopFn = run_loop
    """The loop the CBBA agent nodes and the report flood run in (the scenario's ``runtime.transport``)."""

    def relay(self, t0: float) -> Request | None:
        c = self.sc.csg
        if c is None or c.window_s is None or not c.plan_relay:
            return None
        return Request(
            id=RELAY_ID,
            xyz=(c.x_m, c.y_m, c.relay_altitude_m),
            k=1,
            earliest_s=t0,
            latest_s=t0 + c.window_s,
            duration_s=c.min_link_s,
            interval_s=c.window_s,
            horizon_s=self.horizon_s,
            value=RELAY_VALUE,
            kind="csg_relay",
        )


def _yaw(sc: TaskingScenario, ty: str) -> float:
    v = sc.mission.vehicles.get(ty)
    return v.yaw_rate_max_deg_s if v is not None else 7.1


def setup(sc: TaskingScenario) -> Setup:
    """Fleet, requests, links and options of a mission scenario."""
    agents = [sc.resolved_agent(a) for a in sc.agents]
    fleet = fleet_from(
        [a["id"] for a in agents],
        [a["type"] for a in agents],
        np.array([[a["x_m"], a["y_m"], a["z_m"]] for a in agents], float).reshape(-1, 3),
        np.array([math.radians(sc.mission.headings_deg.get(a["id"], 0.0)) for a in agents]),
        np.array([a["nom_vel_m_s"] for a in agents]),
        np.array([a["fuel_per_m"] for a in agents]),
        np.array([a["avail_s"] for a in agents]),
        np.array([_yaw(sc, a["type"]) for a in agents]),
    )
    reqs = [to_request(r) for r in sc.requests]
    w = sc.world
    centre = ((w.x_min_m + w.x_max_m) / 2, (w.y_min_m + w.y_max_m) / 2)
    params = ExpansionParams(
        overlap_fraction=sc.mission.overlap_fraction,
        first_window_fraction=sc.mission.first_window_fraction,
        objective=sc.mission.objective,
    )
    horizon = sc.mission.horizon_s
    if horizon is None:
        ends = [max(r.latest_s, r.horizon_s or 0.0) + r.duration_s for r in reqs]
        ends += [e.t_s for e in sc.replan_events]
        for e in sc.replan_events:
            ends += [max(r.latest_first_visit_s, r.revisit_until_s or 0.0) + r.min_duration_s for r in e.add_requests]
        horizon = max(ends) if ends else 3600.0
    restore = [e.t_s for e in sc.replan_events if e.csg_restored]
    obstacles = [Obstacle(tuple((float(x), float(y)) for x, y in o.polygon_m), o.height_m) for o in sc.obstacles]
    los = LineOfSight(obstacles if sc.links.line_of_sight else [])
    station = None
    if sc.csg is not None and sc.links.csg_relays:
        c = sc.csg
        station = Fleet(
            np.array([STATION_ID]),
            (STATION_TYPE,),
            np.array([[c.x_m, c.y_m, c.z_m]]),
            np.zeros(1),
            np.ones(1),
            np.zeros(1),
            np.zeros(1),
            np.ones(1),
        )
    from masc.core.rng import streams

    return Setup(
        sc=sc,
        fleet=fleet,
        requests=reqs,
        params=params,
        los=los,
        centre=centre,
        horizon_s=float(horizon),
        csg_from_s=min(restore) if restore else 0.0,
        max_depth=sc.mission.max_depth,
        travel=sc.mission.travel,
        rng=streams(sc.seed, ["network"])["network"],
        station=station,
        loop=transport_loop(sc.runtime.transport, sc.runtime.settings()),
    )


def join(a: Fleet, b: Fleet | None) -> Fleet:
    if b is None or b.n == 0:
        return a
    return Fleet(
        np.r_[a.ids, b.ids],
        a.types + b.types,
        np.vstack([a.xyz, b.xyz]),
        np.r_[a.psi, b.psi],
        np.r_[a.vel, b.vel],
        np.r_[a.fuel, b.fuel],
        np.r_[a.avail, b.avail],
        np.r_[a.radius_m, b.radius_m],
    )


def adjacency(s: Setup, prob: Problem) -> np.ndarray:
    """Links among the problem's agents (UAVs and possibly the CSG) at their current positions."""
    pos = np.asarray(prob.agent_xyz, float)
    is_st = np.array([t == STATION_TYPE for t in prob.agent_types])
    adj = s.los.link_matrix(pos, s.sc.links.range_m)
    if is_st.any() and s.sc.csg is not None:
        st = int(np.flatnonzero(is_st)[0])
        linked = s.los.linked_to(pos, pos[st], s.sc.csg.range_m)
        adj[st, :] = linked
        adj[:, st] = linked
        adj[st, st] = False
    return adj


def make_runner(s: Setup, stats: dict[str, Any]) -> Runner:
    """The CBBA runner of the scenario (sync engine, or async nodes with delays/partitions)."""
    from masc.comms.network import Network, NetworkParams

    sc = s.sc
    loss = sc.network.loss_prob
    asynchronous = sc.links.delay_max_rounds > 0 or bool(sc.links.partitions)

    def runner(prob: Problem, score: ScoreFunction) -> tuple[Any, Any]:
        net: Network
        adj = adjacency(s, prob)
        _c, diam = graph_components(adj)
        index = {int(a): i for i, a in enumerate(prob.agent_ids)}
        if asynchronous:
            parts = [
                Partition(p.start_round, p.end_round, tuple(tuple(index[a] for a in g if a in index) for g in p.groups))
                for p in sc.links.partitions
            ]
            res, net = run_async_cbba(
                prob,
                score,
                adj,
                loss,
                sc.links.delay_max_rounds,
                parts,
                s.rng,
                quiet_rounds=sc.cbba.quiet_rounds,
                loop=s.loop,
            )
        else:
            fixed = adj.copy()
            net = Network(prob.n_agents, NetworkParams(loss_prob=loss), rng=s.rng, link_filter=lambda _p: fixed)
            quiet = sc.cbba.quiet_rounds
            if quiet is None and loss > 0:
                quiet = (max(diam, 1) + 1) * math.ceil(3.0 / (1.0 - loss))
            opts = CbbaOptions(max_rounds=sc.cbba.max_rounds, quiet_rounds=quiet)
            res = run_cbba(
                prob, score, adj, net, opts, engine=resolve_engine(sc.cbba.engine, sc.runtime.transport), loop=s.loop
            )
        stats["cbba_runs"] = stats.get("cbba_runs", 0) + 1
        stats["converged"] = stats.get("converged", True) and bool(res.converged)
        stats["components"] = max(stats.get("components", 0), len(res.components))
        return res, net

    return runner


@dataclass
class Outcome:
    """What a mission run produced."""

    setup: Setup
    initial: Mission
    final: Mission
    baseline_serviced: int
    variations: list[VariationReport]
    replans: list[ReplanReport]
    csg: CsgReport | None
    t_s: np.ndarray
    pos: np.ndarray
    alive: np.ndarray
    uav_ids: list[int]
    schedules: dict[int, list[Visit]]
    legs: dict[int, list[np.ndarray]]
    stats: dict[str, Any] = field(default_factory=dict)
    wall_time_s: float = 0.0


def plan_initial(s: Setup, runner: Runner) -> Mission:
    fleet = join(s.fleet, s.station) if s.csg_from_s <= 0 else s.fleet
    reqs = list(s.requests)
    relay = s.relay(0.0) if s.csg_from_s <= 0 else None
    if relay is not None:
        reqs.append(relay)
    exp = expand(reqs, s.params, s.centre)
    travel = TravelModel(fleet, exp, s.travel)
    plan = plan_coupled(
        fleet,
        exp,
        compatibility(fleet, exp),
        travel,
        runner,
        s.max_depth,
        s.params.overlap_fraction,
        max_outer=s.sc.mission.max_outer,
        retries=s.sc.mission.retries,
        loop=s.loop,
    )
    return Mission(fleet, reqs, exp, plan, travel)


def _event(s: Setup, spec: Any) -> ReplanEvent:
    add = None
    if spec.add_uavs:
        add = fleet_from(
            [u.id for u in spec.add_uavs],
            [u.type for u in spec.add_uavs],
            np.array([[u.x_m, u.y_m, u.z_m] for u in spec.add_uavs]),
            np.array([math.radians(u.heading_deg) for u in spec.add_uavs]),
            np.array([s.sc.agent_types[u.type].nom_vel_m_s for u in spec.add_uavs]),
            np.array([s.sc.agent_types[u.type].fuel_per_m for u in spec.add_uavs]),
            np.full(len(spec.add_uavs), spec.t_s),
            np.array([_yaw(s.sc, u.type) for u in spec.add_uavs]),
        )
    relay = None
    if spec.csg_restored:
        relay = s.relay(spec.t_s)
        add = join(add, s.station) if add is not None else s.station
    return ReplanEvent(
        spec.t_s,
        tuple(spec.lose_uavs),
        add,
        tuple(to_request(r) for r in spec.add_requests),
        tuple(spec.remove_requests),
        relay,
    )


def schedules_of(m: Mission, uav_ids: list[int]) -> dict[int, list[Visit]]:
    """Every visit each UAV flew or will fly (done ones of lost UAVs included), in time order."""
    out: dict[int, list[Visit]] = {u: [] for u in uav_ids}
    exp = m.exp

    def add(uid: int, j: int, t: float) -> None:
        r = exp.requests[int(exp.req[j])]
        label = "CSG" if r.kind == "csg_relay" else f"R{r.id}"
        out.setdefault(uid, []).append(Visit(tuple(exp.xyz[j]), float(exp.psi[j]), t, float(exp.duration[j]), label))

    for j, (h, t) in m.plan.fixed.items():
        add(h - LOST_BASE if h >= LOST_BASE else int(m.fleet.ids[h]), j, t)
    for i, (p, ts) in enumerate(zip(m.plan.paths, m.plan.times, strict=True)):
        for j, t in zip(p, ts, strict=True):
            add(int(m.fleet.ids[i]), j, t)
    for u in out:
        out[u].sort(key=lambda v: v.start_s)
    return out


def run(sc: TaskingScenario, progress: Any = None) -> Outcome:
    """The pipeline of the module docstring."""
    t0 = time.perf_counter()
    prog = progress or (lambda _f: None)
    s = setup(sc)
    stats: dict[str, Any] = {}
    runner = make_runner(s, stats)
    m0 = plan_initial(s, runner)
    prog(0.3)
    base = sequential_greedy(m0.fleet, m0.exp, compatibility(m0.fleet, m0.exp), m0.travel, s.max_depth)
    real_idx = [r for r, q in enumerate(m0.requests) if q.kind != "csg_relay"]
    unserviced = [r for r in real_idx if r not in m0.plan.serviced]
    reports: list[VariationReport] = []
    if sc.mission.variations and unserviced:

        def verify(var: Any) -> bool:
            """Re-run the planner from scratch with the variation applied; is the request serviced?"""
            reqs = [var.apply(q) if q.id == var.request_id else q for q in s.requests]
            m1 = plan_initial(replace(s, requests=reqs), runner)
            return any(m1.requests[r].id == var.request_id for r in m1.plan.serviced)

        reports = suggest_variations(
            unserviced,
            m0.exp,
            m0.fleet,
            m0.travel,
            m0.plan.paths,
            m0.plan.times,
            s.params,
            s.max_depth,
            verify if sc.mission.verify_variations else None,
        )
    prog(0.5)
    m = m0
    reps: list[ReplanReport] = []
    for spec in sc.replan_events:
        m, rep = replan(
            m, _event(s, spec), runner, s.params, s.max_depth, s.travel, s.centre, sc.mission.replan_beta, loop=s.loop
        )
        reps.append(rep)
    prog(0.7)
    # flown trajectories of every UAV that ever flew
    info: dict[int, tuple[np.ndarray, float, float, float, float]] = {}
    for f in [s.fleet] + [e.add_uavs for e in (_event(s, sp) for sp in sc.replan_events) if e.add_uavs is not None]:
        for i, u in enumerate(f.ids):
            if f.types[i] != STATION_TYPE:
                info.setdefault(
                    int(u), (f.xyz[i], float(f.psi[i]), float(f.avail[i]), float(f.vel[i]), float(f.radius_m[i]))
                )
    uav_ids = list(info)
    sched = schedules_of(m, uav_ids)
    t_end = max([s.horizon_s] + [v.start_s + v.duration_s for vs in sched.values() for v in vs])
    t_s = np.arange(0.0, t_end + 10.0, 10.0)
    pos = np.zeros((t_s.size, len(uav_ids), 3))
    alive = np.zeros((t_s.size, len(uav_ids)), bool)
    legs: dict[int, list[np.ndarray]] = {}
    for k, u in enumerate(uav_ids):
        xyz, psi, avail, vel, rad = info[u]
        pos[:, k], alive[:, k] = positions(t_s, xyz, psi, avail, vel, sched[u], rad, s.travel, m.lost.get(u))
        legs[u] = flown_path(xyz, psi, sched[u], rad, s.travel)
    csg = None
    c = sc.csg
    window = None if c is None else c.window_s
    if c is not None and window is not None:
        station = np.array([c.x_m, c.y_m, c.z_m])
        csg = csg_windows(t_s, pos, alive, station, c.range_m, window, s.los, s.horizon_s, s.csg_from_s)
    prog(0.8)
    return Outcome(
        s,
        m0,
        m,
        len([r for r in base.serviced if m0.requests[r].kind != "csg_relay"]),
        reports,
        reps,
        csg,
        t_s,
        pos,
        alive,
        uav_ids,
        sched,
        legs,
        stats,
        time.perf_counter() - t0,
    )


def metrics(o: Outcome) -> dict[str, Any]:
    """metrics.json of a mission run: the CBBA keys plus the request-model keys."""
    m = o.final
    real = [r for r, q in enumerate(m.requests) if q.kind != "csg_relay"]
    serviced = [r for r in m.plan.serviced if r in real]
    assigned = sum(len(p) for p in m.plan.paths) + len(m.plan.fixed)
    values = sum(m.requests[r].value for r in serviced)
    length = sum(float(np.linalg.norm(np.diff(leg, axis=0), axis=1).sum()) for ls in o.legs.values() for leg in ls)
    fuel = {int(u): float(f) for u, f in zip(o.setup.fleet.ids, o.setup.fleet.fuel, strict=True)}
    fuel_cost = sum(
        fuel.get(u, 0.0) * float(np.linalg.norm(np.diff(leg, axis=0), axis=1).sum())
        for u, ls in o.legs.items()
        for leg in ls
    )
    init_real = [r for r, q in enumerate(o.initial.requests) if q.kind != "csg_relay"]
    return {
        "total_score": float(o.initial.plan.total_score),
        "real_score": float(values - fuel_cost),
        "rounds": int(o.initial.plan.rounds + sum(r.rounds for r in o.replans)),
        "converged": bool(o.stats.get("converged", True)),
        "assigned_tasks": int(assigned),
        "conflicts": int(m.plan.conflicts),
        "messages": int(o.initial.plan.messages + sum(r.messages for r in o.replans)),
        "requests_serviced": len(serviced),
        "requests_total": len(real),
        "requests_serviced_initial": len([r for r in o.initial.plan.serviced if r in init_real]),
        "baseline_requests_serviced": int(o.baseline_serviced),
        "variations": sum(1 for v in o.variations if v.suggested is not None),
        "variations_verified": sum(1 for v in o.variations if v.suggested is not None and v.suggested.verified),
        "replan_changes": int(sum(r.changes for r in o.replans)),
        "replan_changes_from_scratch": int(sum(r.from_scratch_changes for r in o.replans)),
        "replan_kept_under_way": int(sum(r.kept_under_way for r in o.replans)),
        "csg_constraint_met": None if o.csg is None else bool(o.csg.met),
        "csg_windows": None if o.csg is None else o.csg.windows,
        "csg_windows_linked": None if o.csg is None else o.csg.windows_linked,
        "outer_iterations": int(o.initial.plan.outer_iterations),
        "cbba_runs": int(o.stats.get("cbba_runs", 0)),
        "components": int(o.stats.get("components", 0)),
        "path_length_m": float(length),
        "n_agents": len(o.uav_ids),
        "travel": o.setup.travel,
        "wall_time_s": float(o.wall_time_s),
    }
