"""Centralised sequential-greedy baseline for requests: one planner that sees every UAV and every request.

The baseline the distributed planner is measured against. It holds every UAV's schedule and inserts whole
requests, one at a time (lazy greedy):

1. for a request, plan its visits in order; for visit v (window ``[a_v, b_v]``, duration d, k slots) and every
   compatible UAV i and every insertion slot of i's schedule, the start times that keep i's schedule
   feasible form an interval::

       lo = max(a_v, t_prev + d_prev + L(prev, j) / v_i)       (prev = UAV start, at a_i, in the first slot)
       hi = min(b_v, t_next - d - L(j, next) / v_i)             (hi = b_v in the last slot)

   the visit is scheduled at the earliest common start ``T`` that k distinct UAVs can all make (synchronised
   starts, so their visits overlap completely), choosing the k with the smallest detour
   ``L(prev, j) + L(j, next) - L(prev, next)``; a request is feasible when all its visits are;
2. among the feasible requests pick the one with the smallest fuel of its detours (count first: every
   request counts one), insert it, and repeat until no request fits. Costs are kept in a heap and
   re-evaluated lazily (a cost is re-computed when it reaches the top of the heap).

Leg lengths ``L`` come from the same :class:`~masc.tasking.requests.TravelModel` (straight or Dubins), and
bundles are limited to ``max_depth`` sub-tasks, as for CBBA.
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass

import numpy as np

from masc.tasking.requests import Expansion, Fleet, TravelModel


@dataclass
class BaselinePlan:
    """Schedules of the baseline: per UAV the sub-task path and start times; the serviced requests."""

    paths: list[list[int]]
    times: list[list[float]]
    serviced: list[int]
    wall_time_s: float


def slot_intervals(
    travel: TravelModel,
    fleet: Fleet,
    duration: np.ndarray,
    row: int,
    path: list[int],
    times: list[float],
    j: int,
    a: float,
    b: float,
    d: float,
) -> list[tuple[float, float, float, int]]:
    """Feasible ``(lo, hi, detour_m, slot)`` of inserting a visit of duration ``d`` at sub-task ``j``'s place.

    ``duration`` (K,) are the durations of the sub-tasks already in ``path``; ``[a, b]`` the visit window.
    """
    out = []
    v = float(fleet.vel[row])
    tt = travel.tt(row)
    for s in range(len(path) + 1):
        if s == 0:
            leg_in = float(travel.at[row, j])
            t_ready = float(fleet.avail[row]) + leg_in / v
        else:
            p = path[s - 1]
            leg_in = float(tt[p, j])
            t_ready = times[s - 1] + float(duration[p]) + leg_in / v
        lo = max(a, t_ready)
        if s < len(path):
            n_ = path[s]
            leg_out = float(tt[j, n_])
            hi = min(b, times[s] - d - leg_out / v)
            old = float(travel.at[row, n_]) if s == 0 else float(tt[path[s - 1], n_])
            detour = leg_in + leg_out - old
        else:
            hi = b
            detour = leg_in
        if lo <= hi + 1e-9:
            out.append((lo, hi, detour, s))
    return out


def plan_visits(
    visits: list[tuple[float, float, int, float]],
    proxy: int,
    allowed: np.ndarray,
    travel: TravelModel,
    fleet: Fleet,
    duration: np.ndarray,
    paths: list[list[int]],
    times: list[list[float]],
    max_depth: int,
    ids: list[list[int]] | None = None,
) -> tuple[float, list[tuple[int, int, int, float]]] | None:
    """Insert visits ``[(a, b, k, d)]`` at sub-task ``proxy``'s place into the schedules; None when infeasible.

    ``allowed`` (N,) are the UAVs that may fly them; ``ids[v][s]`` the sub-task index recorded for slot s of
    visit v (default ``proxy``). Returns the fuel cost and the insertions ``[(row, slot, sub-task, start)]`` in
    the order they must be applied.
    """
    tp = {i: list(p) for i, p in enumerate(paths)}
    tt_ = {i: list(t) for i, t in enumerate(times)}
    plan: list[tuple[int, int, int, float]] = []
    cost = 0.0
    for vi, (a, b, k, d) in enumerate(visits):
        cands: list[tuple[float, float, float, int, int]] = []
        for i in (int(x) for x in np.flatnonzero(allowed)):
            if len(tp[i]) >= max_depth:
                continue
            for lo, hi, det, s in slot_intervals(travel, fleet, duration, int(i), tp[i], tt_[i], proxy, a, b, d):
                cands.append((lo, hi, det * float(fleet.fuel[i]) + 1e-9 * det, i, s))
        if len({c[3] for c in cands}) < k:
            return None
        best: tuple[float, float, list[tuple[int, int]]] | None = None
        for t_cand in sorted({c[0] for c in cands}):
            per_uav: dict[int, tuple[float, int]] = {}
            for lo, hi, c, i, s in cands:
                if lo <= t_cand + 1e-9 and t_cand <= hi + 1e-9 and (i not in per_uav or c < per_uav[i][0]):
                    per_uav[i] = (c, s)
            if len(per_uav) < k:
                continue
            chosen = sorted(per_uav.items(), key=lambda kv: (kv[1][0], kv[0]))[:k]
            c_sum = sum(v[0] for _i, v in chosen)
            if best is None or c_sum < best[0] - 1e-12:
                best = (c_sum, t_cand, [(i, v[1]) for i, v in chosen])
        if best is None:
            return None
        c_sum, t_v, chosen_slots = best
        cost += c_sum
        for slot_no, (i, s) in enumerate(chosen_slots):
            j = proxy if ids is None else ids[vi][slot_no]
            tp[i].insert(s, int(j))
            tt_[i].insert(s, t_v)
            plan.append((i, s, int(j), t_v))
    return cost, plan


def _plan_request(
    r: int,
    travel: TravelModel,
    fleet: Fleet,
    exp: Expansion,
    compat: np.ndarray,
    paths: list[list[int]],
    times: list[list[float]],
    max_depth: int,
    start: np.ndarray,
    end: np.ndarray,
) -> tuple[float, list[tuple[int, int, int, float]]] | None:
    vgs = exp.visit_groups[r]
    visits = [(float(start[vg[0]]), float(end[vg[0]]), int(vg.size), float(exp.duration[vg[0]])) for vg in vgs]
    ids = [[int(j) for j in vg] for vg in vgs]
    j0 = int(exp.groups[r][0])
    return plan_visits(visits, j0, compat[:, j0], travel, fleet, exp.duration, paths, times, max_depth, ids)


def sequential_greedy(
    fleet: Fleet,
    exp: Expansion,
    compat: np.ndarray,
    travel: TravelModel,
    max_depth: int,
    start: np.ndarray | None = None,
    end: np.ndarray | None = None,
) -> BaselinePlan:
    """The centralised lazy sequential greedy of the module docstring."""
    t0 = time.perf_counter()
    lo = exp.start if start is None else start
    hi = exp.end if end is None else end
    paths: list[list[int]] = [[] for _ in range(fleet.n)]
    times: list[list[float]] = [[] for _ in range(fleet.n)]
    heap: list[tuple[float, int]] = []
    for r in range(len(exp.requests)):
        got = _plan_request(r, travel, fleet, exp, compat, paths, times, max_depth, lo, hi)
        if got is not None:
            heap.append((got[0], r))
    heapq.heapify(heap)
    serviced: list[int] = []
    while heap:
        _c, r = heapq.heappop(heap)
        got = _plan_request(r, travel, fleet, exp, compat, paths, times, max_depth, lo, hi)
        if got is None:
            continue
        cost, plan = got
        if heap and cost > heap[0][0] + 1e-12:
            heapq.heappush(heap, (cost, r))
            continue
        # insert in the order they were planned (slots refer to the schedule at that moment)
        for i, s, j, t in plan:
            paths[i].insert(s, j)
            times[i].insert(s, t)
        serviced.append(r)
    return BaselinePlan(paths, times, sorted(serviced), time.perf_counter() - t0)
