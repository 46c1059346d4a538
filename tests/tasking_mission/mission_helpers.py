"""Small mission instances and a checker of every constraint of a plan (shared by the mission tests)."""

from __future__ import annotations

import numpy as np

from masc.comms.network import Network, NetworkParams
from masc.tasking.coupled import MissionPlan, Runner
from masc.tasking.engine import CbbaOptions, adjacency_for, run_cbba
from masc.tasking.mission_instances import fleet_from, mission_instance
from masc.tasking.problem import Problem
from masc.tasking.requests import (
    Expansion,
    ExpansionParams,
    Fleet,
    Request,
    TravelModel,
    compatibility,
    expand,
)
from masc.tasking.scoring import ScoreFunction


def sync_runner(loss: float = 0.0, seed: int = 0) -> Runner:
    """CBBA on a full graph (lossy when asked) with the fast engine."""
    rng = np.random.default_rng(seed)

    def runner(prob: Problem, score: ScoreFunction):  # type: ignore[no-untyped-def]
        n = prob.n_agents
        adj = adjacency_for("full", n)
        net = Network(n, NetworkParams(loss_prob=loss), rng=rng, link_filter=lambda _p: adj)
        quiet = None if loss == 0 else 2 * int(np.ceil(3 / (1 - loss)))
        return run_cbba(prob, score, adj, net, CbbaOptions(quiet_rounds=quiet), engine="fast"), net

    return runner


def line_fleet(n: int, spacing_m: float = 1000.0, vel: float = 20.0, types: list[str] | None = None) -> Fleet:
    """``n`` UAVs on the x axis, heading North, at 200 m."""
    xyz = np.c_[np.arange(n) * spacing_m, np.zeros(n), np.full(n, 200.0)]
    return fleet_from(
        list(range(1, n + 1)), types or ["A"] * n, xyz, np.zeros(n), np.full(n, vel), np.full(n, 0.001), np.zeros(n)
    )


def small_instance(seed: int, n_uav: int = 6, n_req: int = 10) -> tuple[Fleet, list[Request]]:
    inst = mission_instance(n_uav=n_uav, n_req=n_req, seed=seed, area_m=5000.0, n_obstacles=0)
    return inst.fleet, inst.requests


def setup(fleet: Fleet, reqs: list[Request], mode: str = "straight", params: ExpansionParams | None = None):  # type: ignore[no-untyped-def]
    p = params or ExpansionParams()
    exp = expand(reqs, p, (2500.0, 2500.0))
    return exp, compatibility(fleet, exp), TravelModel(fleet, exp, mode), p


def check_plan(fleet: Fleet, exp: Expansion, travel: TravelModel, plan: MissionPlan, params: ExpansionParams) -> None:
    """Assert every constraint: all or nothing, k distinct overlapping UAVs, windows, chains, flyable schedules."""
    agent_of = plan.agent_of(exp.n)
    start_of = plan.start_of(exp.n)
    serviced = set(plan.serviced)
    for r, req in enumerate(exp.requests):
        held = agent_of[exp.groups[r]] >= 0
        planned = held & ~np.isin(exp.groups[r], list(plan.fixed))
        if r in serviced:
            assert held.all(), f"request {req.id} serviced but not every sub-task held"
        else:
            # all or nothing: nothing of it is planned (what was done or under way before a replan stays done)
            assert not planned.any(), f"request {req.id} not serviced but {int(planned.sum())} sub-tasks planned"
            continue
        prev_start = None
        for vg in exp.visit_groups[r]:
            ts = start_of[vg]
            assert np.unique(agent_of[vg]).size == vg.size, f"request {req.id}: a UAV holds two slots of one visit"
            assert ts.max() - ts.min() <= (1 - params.overlap_fraction) * req.duration_s + 1e-6
            assert (ts >= exp.start[vg] - 1e-6).all() and (ts <= exp.end[vg] + 1e-6).all()
            if prev_start is not None and req.interval_s is not None:
                assert ts.max() - prev_start <= req.interval_s + 1e-6, f"request {req.id}: interval exceeded"
            prev_start = float(ts.min())
        if req.interval_s is not None and req.horizon_s is not None:
            assert prev_start is not None and prev_start >= req.horizon_s - req.interval_s - 1e-6
        if req.interval_s is None:
            first = start_of[exp.visit_groups[r][0]]
            assert (first >= req.earliest_s - 1e-6).all() and (first <= req.latest_s + 1e-6).all()
    for i, (p, ts) in enumerate(zip(plan.paths, plan.times, strict=True)):
        tt = travel.tt(i)
        free = float(fleet.avail[i])
        prev = -1
        for j, t in zip(p, ts, strict=True):
            leg = travel.at[i, j] if prev < 0 else tt[prev, j]
            assert t >= free + leg / fleet.vel[i] - 1e-6, f"UAV {fleet.ids[i]} cannot reach sub-task {j} in time"
            assert t >= plan.start[j] - 1e-6 and t <= plan.end[j] + 1e-6
            free = t + float(exp.duration[j])
            prev = j
