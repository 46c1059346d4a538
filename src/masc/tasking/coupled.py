"""Coupled k-UAV requests, all or nothing, on top of CBBA (in the spirit of CCBBA, Whitten et al. 2011).

Each request is expanded into sub-tasks (:mod:`masc.tasking.requests`); CBBA assigns them as independent
tasks. Its outcome is then checked against the coupled constraints of the request, and CBBA runs again on
a changed problem until the assignment satisfies them (an outer loop of at most ``max_outer`` CBBA runs):

1. **all or nothing**: a request counts as serviced only when *every* one of its sub-tasks (k slots x V
   visits) has a winner. A request that ends an iteration partly assigned is released by every UAV that
   holds a part of it and is excluded from later iterations (CCBBA's rule that an agent drops a coupled
   task whose partners never show up), so its UAVs are freed for other requests;
2. **overlap**: the k slots of one visit must be held by k distinct UAVs whose service intervals overlap by
   at least ``f d`` (``max_s t_s - min_s t_s <= (1 - f) d``). A visit that violates it gets the common window
   ``[T*, T* + (1 - f) d]`` for all its slots, ``T* = max_s t_s`` (the latest partner: the others wait),
   inside which any start times satisfy the overlap and no UAV can hold two slots (it would need ``d``
   between them);
3. **revisit intervals** hold by construction of the visit windows.

Every decision of the outer loop is a deterministic function of the agreed CBBA state (winners) and of the
planned start times of the winners; those are flooded over the same network after each CBBA run
(:func:`flood_reports`, counted in the messages), so every UAV takes the same decision without a central
planner. Windows only shrink and requests only leave, so the loop terminates.

Reference: L. Whitten, H.-L. Choi, L. Johnson, J. P. How, "Decentralized task allocation with coupled
constraints in complex missions", American Control Conference 2011.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Message, Network, StepShifted
from masc.runtime.loop import Hooks, LoopFn, run_loop
from masc.runtime.world import StaticWorld
from masc.tasking.engine import CbbaResult
from masc.tasking.problem import Problem
from masc.tasking.requests import Expansion, Fleet, MissionScore, TravelModel, build_problem
from masc.tasking.scoring import ScoreFunction

Runner = Callable[[Problem, ScoreFunction], tuple[CbbaResult, Network | None]]
"""``(problem, score) -> (CBBA result, the network it ran over)``; the network also carries the report flood."""

TOL = 1e-6


@dataclass
class MissionPlan:
    """A coupled-feasible plan: each UAV's sub-task path and start times, and what was serviced."""

    paths: list[list[int]]
    times: list[list[float]]
    serviced: list[int]
    banned: list[int]
    start: np.ndarray
    end: np.ndarray
    rounds: int
    messages: int
    outer_iterations: int
    converged: bool
    conflicts: int
    wall_time_s: float
    total_score: float = 0.0
    fixed: dict[int, tuple[int, float]] = field(default_factory=dict)

    def agent_of(self, n_sub: int) -> np.ndarray:
        """(K,) fleet row holding each sub-task (-1: none)."""
        out = np.full(n_sub, -1, dtype=np.int64)
        for i, p in enumerate(self.paths):
            out[p] = i
        for j, (i, _t) in self.fixed.items():
            out[j] = i
        return out

    def start_of(self, n_sub: int) -> np.ndarray:
        out = np.full(n_sub, np.nan)
        for p, ts in zip(self.paths, self.times, strict=True):
            out[p] = ts
        for j, (_i, t) in self.fixed.items():
            out[j] = t
        return out


REPORT_BYTES = 16
"""One schedule report on the wire: a (sub-task, start time) pair per path entry, counted as 16 bytes a UAV."""

FLOOD_FIRST_STEP = 10_000_000
"""The flood runs on the CBBA run's own network from this step on, clear of what CBBA left in flight and of
the partitions of its early rounds."""


@dataclass(frozen=True, eq=False)
class HeldReports:
    """What a UAV rebroadcasts in a flood: which UAVs' schedule reports it holds, ``known`` (N,) bool."""

    known: np.ndarray

    @property
    def size_bytes(self) -> int:
        return REPORT_BYTES * int(self.known.sum())


class FloodNode:
    """One UAV of the report flood: it merges what its neighbours hold and broadcasts all it holds."""

    def __init__(self, agent: int, n: int) -> None:
        self.agent = int(agent)
        self.known = np.zeros(n, dtype=bool)
        self.known[self.agent] = True

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[None, list[Message]]:
        for msg in inbox:
            self.known |= msg.payload.known
        held = HeldReports(self.known.copy())
        return None, [Message(sender=self.agent, payload=held, t_sent=t, size_bytes=held.size_bytes)]

    def report(self) -> HeldReports:
        return HeldReports(self.known.copy())


def flood_reports(
    network: Network | None, n: int, positions: np.ndarray, max_rounds: int = 200, loop: LoopFn = run_loop
) -> tuple[int, int]:
    """Flood one report per UAV over ``network`` until every UAV holds every report of its component.

    Returns ``(rounds, messages)``. Each round every UAV broadcasts the reports it holds; losses are the
    network's. The reports are the (sub-task, start time) pairs of each UAV's path; their content is not
    needed here (the decision uses the same values), only the cost and the time to spread them. The flood runs
    through the one loop; it ends after the round whose messages, once landed, leave every UAV holding its
    whole component's reports.
    """
    if network is None or n == 0:
        return 0, 0
    adj = network.links(positions)
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    _nc, labels = connected_components(csr_matrix(adj.astype(np.int8)), directed=False)
    target = labels[:, None] == labels[None, :]
    if (np.eye(n, dtype=bool) >= target).all():
        return 0, 0
    links = StepShifted(network, FLOOD_FIRST_STEP)
    start_msgs = network.stats.messages_sent
    held = np.eye(n, dtype=bool)
    complete = False

    def reports(_k: int, _t: float, reps: list[HeldReports | None]) -> None:
        for i, r in enumerate(reps):
            if r is not None:
                held[i] = r.known

    def landed(k: int, _t: float) -> bool:
        nonlocal complete
        after = held.copy()
        for receiver, msg in links.in_flight(k + 1):
            if links.alive[receiver]:
                after[receiver] |= msg.payload.known
        complete = bool((after >= target).all())
        return complete

    nodes = [FloodNode(i, n) for i in range(n)]
    hooks = Hooks(reports=reports, stop=landed)
    result = loop(StaticWorld(positions), nodes, links, 1.0, max_rounds, hooks)
    return result.steps, network.stats.messages_sent - start_msgs


def check_coupling(
    exp: Expansion, agent_of: np.ndarray, start_of: np.ndarray, active: np.ndarray, overlap_fraction: float
) -> tuple[list[int], list[int], list[tuple[np.ndarray, float, float]]]:
    """Classify the active requests: ``(serviced, partial, tightenings)``.

    ``tightenings`` lists ``(sub-task indices of a visit, T*, T* + (1 - f) d)`` for visits that are fully
    assigned but violate the overlap or the distinct-UAV rule.
    """
    serviced: list[int] = []
    partial: list[int] = []
    tight: list[tuple[np.ndarray, float, float]] = []
    for r in (int(x) for x in np.flatnonzero(active)):
        cols = exp.groups[r]
        held = agent_of[cols] >= 0
        if not held.all():
            if held.any():
                partial.append(int(r))
            continue
        ok = True
        for vg in exp.visit_groups[r]:
            if vg.size < 2:
                continue
            starts = start_of[vg]
            d = float(exp.duration[vg[0]])
            distinct = np.unique(agent_of[vg]).size == vg.size
            if not distinct or float(starts.max() - starts.min()) > (1.0 - overlap_fraction) * d + TOL:
                ok = False
                t_star = float(starts.max())
                tight.append((vg, t_star, t_star + (1.0 - overlap_fraction) * d))
        if ok:
            serviced.append(int(r))
    return serviced, partial, tight


def plan_coupled(
    fleet: Fleet,
    exp: Expansion,
    compat: np.ndarray,
    travel: TravelModel,
    runner: Runner,
    max_depth: int,
    overlap_fraction: float = 0.5,
    max_outer: int = 12,
    start: np.ndarray | None = None,
    end: np.ndarray | None = None,
    exclude: list[int] | None = None,
    bonus: np.ndarray | None = None,
    retries: int = 2,
    hold_bonus: float = 1.0e5,
    tier_bonus: float = 1.0e4,
    release_fraction: float = 0.5,
    patience: int = 3,
    fixed: dict[int, tuple[int, float]] | None = None,
    loop: LoopFn = run_loop,
) -> MissionPlan:
    """Run CBBA in the outer loop of the module docstring until the plan satisfies every coupled constraint.

    Parameters
    ----------
    fleet, exp, compat : UAVs, sub-tasks, (N, K) compatibility
    travel : leg lengths (the score is :class:`masc.tasking.requests.MissionScore` over it)
    runner : runs one CBBA to convergence (agent nodes or the fast engine, lossy or not)
    max_depth : bundle length
    overlap_fraction : f of the overlap rule
    max_outer : CBBA runs at most; partly assigned requests left after the last one are dropped
    start, end : initial sub-task windows (default the expansion's)
    exclude : requests (indices) not to plan
    bonus : (N, K) stickiness bonus of the score (replanning)
    retries : repair phases: once the loop is coupled-feasible, the released requests are offered again while
        the holders of the serviced ones bid ``hold_bonus`` more for what they hold (so they keep it);
        requests partly assigned again are released again
    hold_bonus : that extra bid
    release_fraction, patience : of the partly assigned requests, the least complete ``release_fraction`` are
        released per iteration (all of them after ``patience`` iterations)
    loop : the loop that floods the schedule reports after each CBBA run (the runner's own, e.g. a transport's)
    fixed : sub-task -> (holder, start) already done or under way (replanning): not offered to CBBA, counted
        by the coupled checks
    tier_bonus : extra bid of the released requests offered again, in tiers (see the code)
    """
    t0 = time.perf_counter()
    lo = (exp.start if start is None else start).astype(float).copy()
    hi = (exp.end if end is None else end).astype(float).copy()
    n_req = len(exp.requests)
    active = np.ones(n_req, dtype=bool)
    for r in exclude or []:
        active[r] = False
    banned: list[int] = []
    rounds = messages = conflicts = 0
    converged = True
    paths: list[list[int]] = [[] for _ in range(fleet.n)]
    times: list[list[float]] = [[] for _ in range(fleet.n)]
    serviced: list[int] = []
    n_iter = done_iter = 0
    base_bonus = np.zeros((fleet.n, exp.n)) if bonus is None else np.asarray(bonus, float)
    score = MissionScore(travel, base_bonus)
    retry_left = retries
    fixed = dict(fixed or {})
    fixed_ix = np.array(sorted(fixed), dtype=np.int64)
    stalls = 0
    for n_iter in range(1, max_outer + 1):
        done_iter = n_iter
        cm = compat.copy()
        if fixed_ix.size:
            cm[:, fixed_ix] = False
        for r_off in np.flatnonzero(~active):
            cm[:, exp.groups[int(r_off)]] = False
        prob = build_problem(fleet, exp, cm, max_depth, lo, hi)
        res, net = runner(prob, score)
        rounds += res.rounds
        messages += res.messages
        converged &= res.converged
        conflicts = res.conflicts()
        paths, times = res.paths, res.times
        fr, fm = flood_reports(net, fleet.n, fleet.xyz, loop=loop)
        rounds += fr
        messages += fm
        plan = MissionPlan(paths, times, [], [], lo, hi, 0, 0, 0, True, 0, 0.0, fixed=fixed)
        agent_of, start_of = plan.agent_of(exp.n), plan.start_of(exp.n)
        serviced, partial, tight = check_coupling(exp, agent_of, start_of, active, overlap_fraction)
        if partial and release_fraction < 1.0:
            # release the least complete part of the partly assigned requests first; the others may complete
            # with the UAVs freed (after ``patience`` iterations everything still partial is released)
            frac = {r: float((agent_of[exp.groups[r]] >= 0).mean()) for r in partial}
            ranked = sorted(partial, key=lambda r: (frac[r], exp.requests[r].id))
            n_rel = len(ranked) if stalls >= patience else max(1, int(np.ceil(release_fraction * len(ranked))))
            partial = ranked[:n_rel]
            stalls += 1
        for r in partial:
            active[r] = False
            banned.append(r)
        for vg, a, b in tight:
            lo[vg] = np.maximum(lo[vg], a)
            hi[vg] = np.minimum(hi[vg], b)
        if not partial and not tight:
            if retry_left <= 0 or not banned:
                break
            retry_left -= 1
            stalls = 0
            hold = np.zeros_like(base_bonus)
            for r in serviced:
                cols = exp.groups[r]
                cols = cols[(agent_of[cols] >= 0) & (agent_of[cols] < fleet.n)]
                hold[agent_of[cols], cols] = hold_bonus
            # the released requests are offered in tiers (fewest sub-tasks first): the top tier is planned
            # before the next one can take its UAVs, as a sequential greedy would
            order = sorted(banned, key=lambda q: (exp.groups[q].size, exp.requests[q].id))
            for rank, r in enumerate(order):
                hold[:, exp.groups[r]] += tier_bonus * (len(order) - rank) / len(order)
            score = MissionScore(travel, base_bonus + hold)
            for r in banned:
                active[r] = True
                lo[exp.groups[r]] = (exp.start if start is None else start)[exp.groups[r]]
                hi[exp.groups[r]] = (exp.end if end is None else end)[exp.groups[r]]
            banned = []
    total = 0.0  # the MIT-style score of the kept sub-tasks, without stickiness or repair bonuses
    plain = MissionScore(travel)
    prob = build_problem(fleet, exp, compat, max_depth, lo, hi)
    keep = np.zeros(exp.n, dtype=bool)
    for r in serviced:
        keep[exp.groups[r]] = True
    final_paths = [[j for j in p if keep[j]] for p in paths]
    final_times = [[t for j, t in zip(p, ts, strict=True) if keep[j]] for p, ts in zip(paths, times, strict=True)]
    for i, (p, ts) in enumerate(zip(final_paths, final_times, strict=True)):
        if p:
            idx = np.asarray(p, dtype=np.int64)
            rew = plain.reward(prob, idx, np.asarray(ts, float))
            total += float((rew - fleet.fuel[i] * travel.at[i, idx]).sum())
    return MissionPlan(
        paths=final_paths,
        times=final_times,
        serviced=sorted(serviced),
        banned=sorted(banned),
        start=lo,
        end=hi,
        rounds=rounds,
        messages=messages,
        outer_iterations=done_iter,
        converged=converged,
        conflicts=conflicts,
        wall_time_s=time.perf_counter() - t0,
        total_score=total,
        fixed=fixed,
    )
