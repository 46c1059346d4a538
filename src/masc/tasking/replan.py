"""Replanning during the mission (seed 3.1.8, question 1): tasks or UAVs added or removed, the CSG back in reach.

At the event time ``t_r`` the current plan is split, per UAV, into what is *done* (service ended by
``t_r``), what is *under way* (the UAV has left for it, ``dep < t_r``, where ``dep`` is the end of its
previous service or its availability, and the service has not ended) and what has not started. Then:

* lost UAVs are removed: their done sub-tasks stay done, everything else they held is released;
* every surviving UAV keeps its done and under-way sub-tasks (*fixed*: they are not re-planned) and becomes
  available at the end of its under-way service, at that place and heading (or where it is idle, at
  ``max(t_r, a_i)``); added UAVs are available at ``t_r`` where they are;
* removed requests leave, added requests join (a restored CSG adds the relay chain from ``t_r``);
* the rest is planned again with :func:`masc.tasking.coupled.plan_coupled`, fixed sub-tasks counted by the
  coupled checks and with a stickiness bonus ``beta`` on every (UAV, sub-task) pair of the previous plan, so
  that UAVs keep what they can still do (fewer changes). All windows are clipped to start at ``t_r``;
* the coupled outer loop is not monotone in ``beta``, so the team plans with ``beta``, ``10 beta`` and
  without bonus (from scratch) and keeps, by a rule every UAV applies to the same agreed outcomes, the plan
  that services most requests, then changes fewest assignments (then in that order). Rounds and messages
  count all three.

Changes are counted over the sub-tasks that exist before and after and are not done: a sub-task whose holder
(a UAV id, or none) differs. The same residual problem planned without the bonus ("from scratch", fixed
sub-tasks still kept because they are physically under way) gives the figure to compare with; the kept plan
never changes more than it at an equal number of requests serviced.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from masc.runtime.loop import LoopFn, run_loop
from masc.tasking.coupled import MissionPlan, Runner, plan_coupled
from masc.tasking.requests import Expansion, ExpansionParams, Fleet, Request, TravelModel, compatibility, expand

LOST_BASE = 1_000_000
"""Holder values >= this mark sub-tasks done by UAVs that were lost later (``LOST_BASE + uav id``)."""


@dataclass
class ReplanEvent:
    """What changes at ``t_s``."""

    t_s: float
    lose_uavs: tuple[int, ...] = ()
    add_uavs: Fleet | None = None
    add_requests: tuple[Request, ...] = ()
    remove_requests: tuple[int, ...] = ()
    csg_restored: Request | None = None


@dataclass
class Mission:
    """The mission as it stands: fleet, requests, their expansion, the plan and the travel model."""

    fleet: Fleet
    requests: list[Request]
    exp: Expansion
    plan: MissionPlan
    travel: TravelModel
    t_s: float = 0.0
    lost: dict[int, float] = field(default_factory=dict)
    history: list[dict[str, object]] = field(default_factory=list)


@dataclass
class ReplanReport:
    t_s: float
    changes: int
    from_scratch_changes: int
    kept_under_way: int
    under_way_total: int
    serviced_before: int
    serviced_after: int
    serviced_from_scratch: int
    rounds: int
    messages: int


def holders_by_key(
    fleet: Fleet, exp: Expansion, plan: MissionPlan, lost_ids: dict[int, int] | None = None
) -> dict[tuple[int, int, int], int]:
    """Sub-task key -> holder UAV id (or ``LOST_BASE + id``) for every held sub-task of the plan."""
    out: dict[tuple[int, int, int], int] = {}
    for i, p in enumerate(plan.paths):
        for j in p:
            out[exp.key(j)] = int(fleet.ids[i])
    for j, (h, _t) in plan.fixed.items():
        out[exp.key(j)] = int(fleet.ids[h]) if 0 <= h < fleet.n else h
    return out


def split_state(
    fleet: Fleet, exp: Expansion, plan: MissionPlan, t_r: float
) -> tuple[
    dict[tuple[int, int, int], tuple[int, float]],
    dict[tuple[int, int, int], tuple[int, float]],
    dict[int, tuple[np.ndarray, float, float]],
]:
    """``(done, under_way, state)``: sub-task key -> (holder id, start) and UAV id -> (xyz, psi, avail)."""
    done: dict[tuple[int, int, int], tuple[int, float]] = {}
    under: dict[tuple[int, int, int], tuple[int, float]] = {}
    state: dict[int, tuple[np.ndarray, float, float]] = {}
    for j, (h, t) in plan.fixed.items():
        hid = int(fleet.ids[h]) if 0 <= h < fleet.n else h
        (done if t + exp.duration[j] <= t_r else under)[exp.key(j)] = (hid, t)
    for i, (p, ts) in enumerate(zip(plan.paths, plan.times, strict=True)):
        uid = int(fleet.ids[i])
        xyz, psi, avail = fleet.xyz[i].copy(), float(fleet.psi[i]), float(fleet.avail[i])
        dep = avail
        busy_until = max(t_r, avail)
        for j, t in zip(p, ts, strict=True):
            end = t + float(exp.duration[j])
            if end <= t_r:
                done[exp.key(j)] = (uid, t)
                xyz, psi = exp.xyz[j].copy(), float(exp.psi[j])
                busy_until = max(t_r, end)
            elif dep < t_r:
                under[exp.key(j)] = (uid, t)
                xyz, psi = exp.xyz[j].copy(), float(exp.psi[j])
                busy_until = end
            dep = end
        # a UAV keeps its previous fixed (under-way) work too
        for j, (h, t) in plan.fixed.items():
            if h == i and t + exp.duration[j] > t_r:
                busy_until = max(busy_until, t + float(exp.duration[j]))
                xyz, psi = exp.xyz[j].copy(), float(exp.psi[j])
        state[uid] = (xyz, psi, busy_until)
    return done, under, state


def _sticky_bonus(fleet: Fleet, exp: Expansion, previous: dict[tuple[int, int, int], int], beta: float) -> np.ndarray:
    bonus = np.zeros((fleet.n, exp.n))
    row = {int(u): i for i, u in enumerate(fleet.ids)}
    for j in range(exp.n):
        h = previous.get(exp.key(j))
        if h is not None and h in row:
            bonus[row[h], j] = beta
    return bonus


def replan(
    mission: Mission,
    event: ReplanEvent,
    runner: Runner,
    params: ExpansionParams,
    max_depth: int,
    travel_mode: str,
    centre: tuple[float, float],
    beta: float = 500.0,
    compare_from_scratch: bool = True,
    extra_beta: bool = True,
    loop: LoopFn = run_loop,
) -> tuple[Mission, ReplanReport]:
    """Apply ``event`` to ``mission`` and re-plan from the current state (see the module docstring)."""
    t_r = float(event.t_s)
    old = mission
    done, under, state = split_state(old.fleet, old.exp, old.plan, t_r)
    previous = holders_by_key(old.fleet, old.exp, old.plan)
    lost = set(int(u) for u in event.lose_uavs)
    # the fleet after the event
    keep_rows = [i for i, u in enumerate(old.fleet.ids) if int(u) not in lost]
    base = old.fleet.subset(keep_rows)
    xyz = np.array([state[int(u)][0] for u in base.ids]).reshape(-1, 3)
    psi = np.array([state[int(u)][1] for u in base.ids])
    avail = np.array([state[int(u)][2] for u in base.ids])
    fleet = Fleet(base.ids, base.types, xyz, psi, base.vel, base.fuel, avail, base.radius_m)
    if event.add_uavs is not None and event.add_uavs.n:
        add = event.add_uavs
        fleet = Fleet(
            np.r_[fleet.ids, add.ids],
            fleet.types + add.types,
            np.vstack([fleet.xyz, add.xyz]),
            np.r_[fleet.psi, add.psi],
            np.r_[fleet.vel, add.vel],
            np.r_[fleet.fuel, add.fuel],
            np.r_[fleet.avail, np.maximum(add.avail, t_r)],
            np.r_[fleet.radius_m, add.radius_m],
        )
    removed = set(int(r) for r in event.remove_requests)
    requests = [r for r in old.requests if r.id not in removed] + list(event.add_requests)
    if event.csg_restored is not None:
        requests = [r for r in requests if r.id != event.csg_restored.id] + [event.csg_restored]
    exp = expand(requests, params, centre)
    travel = TravelModel(fleet, exp, travel_mode)
    compat = compatibility(fleet, exp)
    row_of = {int(u): i for i, u in enumerate(fleet.ids)}
    fixed: dict[int, tuple[int, float]] = {}
    for j in range(exp.n):
        key = exp.key(j)
        if key in done:
            h, t = done[key]
            fixed[j] = (row_of[h] if h in row_of else LOST_BASE + (h % LOST_BASE), t)
        elif key in under and under[key][0] in row_of:
            h, t = under[key]
            fixed[j] = (row_of[h], t)
    start = np.maximum(exp.start, t_r)
    end = exp.end.copy()
    # a visit whose slots are partly fixed must overlap with the fixed ones
    f = params.overlap_fraction
    for r, vgs in enumerate(exp.visit_groups):
        del r
        for vg in vgs:
            fs = [fixed[j][1] for j in vg if j in fixed]
            if fs:
                d = float(exp.duration[vg[0]])
                start[vg] = np.maximum(start[vg], max(fs) - (1 - f) * d)
                end[vg] = np.minimum(end[vg], min(fs) + (1 - f) * d)
    counted = [exp.key(j) for j in range(exp.n) if exp.key(j) not in done]

    def n_changes(h_new: dict[tuple[int, int, int], int]) -> int:
        return sum(1 for key in counted if previous.get(key) != h_new.get(key))

    def plan_with(b: float) -> MissionPlan:
        bonus = _sticky_bonus(fleet, exp, previous, b) if b > 0 else None
        return plan_coupled(
            fleet,
            exp,
            compat,
            travel,
            runner,
            max_depth,
            params.overlap_fraction,
            start=start,
            end=end,
            bonus=bonus,
            fixed=fixed,
            loop=loop,
        )

    # candidate plans, each a decentralised CBBA outcome every UAV knows; the team keeps the best by the agreed
    # rule (more requests serviced, then fewer changes, then the order below)
    candidates = [plan_with(beta)] + [plan_with(10.0 * beta) for _ in range(1 if beta > 0 and extra_beta else 0)]
    scratch_changes = -1
    scratch_serviced = -1
    scratch = None
    if compare_from_scratch:
        scratch = plan_with(0.0)
        scratch_changes = n_changes(holders_by_key(fleet, exp, scratch))
        scratch_serviced = len(scratch.serviced)
        candidates.append(scratch)
    scored = [(-len(p.serviced), n_changes(holders_by_key(fleet, exp, p)), k) for k, p in enumerate(candidates)]
    best = min(scored)[2]
    new_plan = candidates[best]
    new_holders = holders_by_key(fleet, exp, new_plan)
    changes = n_changes(new_holders)
    rounds = sum(p.rounds for p in candidates)
    messages = sum(p.messages for p in candidates)
    kept = sum(1 for key, (h, _t) in under.items() if h not in lost and new_holders.get(key) == h)
    under_total = sum(1 for _key, (h, _t) in under.items() if h not in lost)
    new_mission = Mission(
        fleet, requests, exp, new_plan, travel, t_r, {**old.lost, **{u: t_r for u in lost}}, list(old.history)
    )
    rep = ReplanReport(
        t_s=t_r,
        changes=changes,
        from_scratch_changes=scratch_changes,
        kept_under_way=kept,
        under_way_total=under_total,
        serviced_before=len(old.plan.serviced),
        serviced_after=len(new_plan.serviced),
        serviced_from_scratch=scratch_serviced,
        rounds=rounds,
        messages=messages,
    )
    new_mission.history.append(rep.__dict__.copy())
    return new_mission, rep
