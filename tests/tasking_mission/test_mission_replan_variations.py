"""Replanning keeps started tasks and changes less than from scratch; suggested variations service the request."""

from __future__ import annotations

import numpy as np
import pytest
from mission_helpers import check_plan, setup, small_instance, sync_runner

from masc.tasking.coupled import plan_coupled
from masc.tasking.mission_instances import fleet_from
from masc.tasking.replan import Mission, ReplanEvent, replan, split_state
from masc.tasking.requests import Request
from masc.tasking.variations import suggest_variations


def _mission(seed: int, n_uav: int = 8, n_req: int = 14) -> Mission:
    fleet, reqs = small_instance(seed, n_uav, n_req)
    exp, compat, travel, _params = setup(fleet, reqs, mode="dubins")
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=8)
    return Mission(fleet, reqs, exp, plan, travel)


@pytest.mark.parametrize("seed", [1, 2])
def test_replanning_after_losing_two_uavs_keeps_started_tasks_and_changes_less(seed: int) -> None:
    m0 = _mission(seed)
    _exp, _c, _t, params = setup(m0.fleet, m0.requests, mode="dubins")
    t_r = 700.0
    _done, under, _state = split_state(m0.fleet, m0.exp, m0.plan, t_r)
    lost = (int(m0.fleet.ids[0]), int(m0.fleet.ids[3]))
    m1, rep = replan(m0, ReplanEvent(t_r, lose_uavs=lost), sync_runner(), params, 8, "dubins", (2500.0, 2500.0))
    check_plan(m1.fleet, m1.exp, m1.travel, m1.plan, params)
    assert m1.fleet.n == m0.fleet.n - 2 and not set(lost) & set(m1.fleet.ids.tolist())
    # every sub-task under way on a surviving UAV stays with it, at the same start
    kept = 0
    for key, (uid, t) in under.items():
        if uid in lost:
            continue
        j = next(j for j in range(m1.exp.n) if m1.exp.key(j) == key)
        h, t1 = m1.plan.fixed[j]
        assert int(m1.fleet.ids[h]) == uid and t1 == t
        kept += 1
    assert rep.kept_under_way == kept == rep.under_way_total and kept > 0
    # no new visit starts before the event
    assert all(t >= t_r - 1e-6 for ts in m1.plan.times for t in ts)
    assert rep.changes < rep.from_scratch_changes
    assert rep.serviced_after >= rep.serviced_from_scratch  # the kept plan is never worse in requests serviced


def test_replanning_adds_uavs_and_requests_and_removes_requests() -> None:
    m0 = _mission(3, n_uav=5, n_req=8)
    _e, _c, _t, params = setup(m0.fleet, m0.requests)
    new = fleet_from(
        [99],
        ["FAST"],
        np.array([[2500.0, 2500.0, 200.0]]),
        np.zeros(1),
        np.array([25.0]),
        np.array([0.004]),
        np.zeros(1),
    )
    extra = Request(500, (2600.0, 2400.0, 200.0), k=2, earliest_s=900.0, latest_s=1800.0, duration_s=60.0)
    gone = m0.requests[m0.plan.serviced[0]].id
    ev = ReplanEvent(600.0, add_uavs=new, add_requests=(extra,), remove_requests=(gone,))
    m1, rep = replan(m0, ev, sync_runner(), params, 8, "dubins", (2500.0, 2500.0))
    check_plan(m1.fleet, m1.exp, m1.travel, m1.plan, params)
    ids = [r.id for r in m1.requests]
    assert 99 in m1.fleet.ids.tolist() and 500 in ids and gone not in ids
    assert m1.fleet.avail[list(m1.fleet.ids).index(99)] == 600.0
    assert any(m1.requests[r].id == 500 for r in m1.plan.serviced)


def test_suggested_variations_are_feasible_when_applied_and_rerun() -> None:
    checked = 0
    for seed in (4, 5, 6):
        fleet, reqs = small_instance(seed, n_uav=4, n_req=12)
        exp, compat, travel, params = setup(fleet, reqs, mode="dubins")
        plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=6)
        unserviced = [r for r in range(len(reqs)) if r not in plan.serviced]

        def rerun(var, reqs=reqs, fleet=fleet):  # type: ignore[no-untyped-def]
            new = [var.apply(r) if r.id == var.request_id else r for r in reqs]
            e2, c2, t2, _p = setup(fleet, new, mode="dubins")
            p2 = plan_coupled(fleet, e2, c2, t2, sync_runner(), max_depth=6)
            return any(new[r].id == var.request_id for r in p2.serviced)

        reports = suggest_variations(unserviced, exp, fleet, travel, plan.paths, plan.times, params, 6, verify=rerun)
        assert len(reports) == len(unserviced)
        for rep in reports:
            assert rep.reason
            assert [a.change for a in rep.alternatives] == sorted(a.change for a in rep.alternatives)
            if rep.suggested is None:
                continue
            assert rep.suggested.verified is True
            assert all(a.verified is False for a in rep.alternatives[: rep.alternatives.index(rep.suggested)])
            # re-run from scratch with the variation applied: the request is serviced
            new_reqs = [rep.suggested.apply(r) if r.id == rep.request_id else r for r in reqs]
            exp2, compat2, travel2, _p = setup(fleet, new_reqs, mode="dubins")
            plan2 = plan_coupled(fleet, exp2, compat2, travel2, sync_runner(), max_depth=6)
            check_plan(fleet, exp2, travel2, plan2, params)
            serviced_ids = {new_reqs[r].id for r in plan2.serviced}
            assert rep.request_id in serviced_ids, (rep.request_id, rep.suggested.description)
            checked += 1
    assert checked >= 3


def test_unreachable_request_gets_the_reason_and_a_later_window() -> None:
    fleet, _ = small_instance(0, n_uav=3, n_req=1)
    far = Request(7, (4900.0, 4900.0, 200.0), k=1, earliest_s=0.0, latest_s=5.0, duration_s=60.0)
    exp, compat, travel, params = setup(fleet, [far], mode="dubins")
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=4)
    assert plan.serviced == []
    (rep,) = suggest_variations([0], exp, fleet, travel, plan.paths, plan.times, params, 4)
    assert "can arrive before the latest first visit" in rep.reason
    assert rep.suggested is not None and rep.suggested.kind == "later_latest" and rep.suggested.new > 5.0
