"""Coupled k-UAV requests are all or nothing; revisit chains respect intervals and durations; baseline plans too."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from mission_helpers import check_plan, line_fleet, setup, small_instance, sync_runner

from masc.comms.network import Message, Network, NetworkParams
from masc.tasking.baseline import sequential_greedy
from masc.tasking.coupled import MissionPlan, flood_reports, plan_coupled
from masc.tasking.requests import ExpansionParams, Request, visit_windows


@settings(max_examples=200, deadline=None)
@given(
    e=st.floats(0, 3000),
    width=st.floats(0, 2000),
    interval=st.floats(100, 1500),
    span=st.floats(0, 6000),
    frac=st.floats(0.05, 0.95),
    u=st.lists(st.floats(0, 1), min_size=60, max_size=60),
)
def test_visit_windows_guarantee_the_interval_for_any_starts(
    e: float, width: float, interval: float, span: float, frac: float, u: list[float]
) -> None:
    r = Request(
        1, (0, 0, 0), earliest_s=e, latest_s=e + width, duration_s=50.0, interval_s=interval, horizon_s=e + span
    )
    wins = visit_windows(r, ExpansionParams(first_window_fraction=frac, max_visits=60))
    starts = [a + ui * (b - a) for (a, b), ui in zip(wins, u, strict=False)]
    assert all(b >= a for a, b in wins) and wins[0][0] == e and wins[0][1] <= e + width + 1e-9
    assert all(t2 - t1 <= interval + 1e-6 for t1, t2 in zip(starts[:-1], starts[1:], strict=True))
    if len(wins) < 60:
        assert wins[-1][0] >= e + span - interval - 1e-6  # the chain lasts until the horizon


def test_k_uav_request_is_all_or_nothing() -> None:
    # four UAVs 1 km apart; request 1 needs 3 UAVs at x = 0 within 60 s (only UAV 1 can get there): nobody keeps it
    # request 2 needs 2 UAVs at x = 2500 m, reachable by UAVs 3 and 4: both hold it, together
    fleet = line_fleet(4)
    reqs = [
        Request(1, (0.0, 0.0, 200.0), k=3, earliest_s=0.0, latest_s=60.0, duration_s=100.0),
        Request(2, (2500.0, 0.0, 200.0), k=2, earliest_s=0.0, latest_s=600.0, duration_s=100.0),
    ]
    exp, compat, travel, params = setup(fleet, reqs)
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=4)
    check_plan(fleet, exp, travel, plan, params)
    assert plan.serviced == [1] and 0 in plan.banned
    agent_of = plan.agent_of(exp.n)
    assert (agent_of[exp.groups[0]] == -1).all()
    holders = sorted(agent_of[exp.groups[1]].tolist())
    assert len(set(holders)) == 2
    starts = plan.start_of(exp.n)[exp.groups[1]]
    assert abs(starts[0] - starts[1]) <= 0.5 * 100.0 + 1e-6  # visits overlap by at least half the duration


def test_single_uav_cannot_fly_both_slots_of_a_two_uav_visit() -> None:
    fleet = line_fleet(1)
    reqs = [Request(1, (500.0, 0.0, 200.0), k=2, earliest_s=0.0, latest_s=3000.0, duration_s=100.0)]
    exp, compat, travel, params = setup(fleet, reqs)
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=4)
    check_plan(fleet, exp, travel, plan, params)
    assert plan.serviced == [] and all(not p for p in plan.paths)


def test_revisit_chain_respects_intervals_and_durations() -> None:
    fleet = line_fleet(2, spacing_m=3000.0)
    reqs = [
        Request(
            1,
            (1000.0, 1000.0, 200.0),
            earliest_s=0.0,
            latest_s=900.0,
            duration_s=120.0,
            interval_s=500.0,
            horizon_s=3000.0,
        ),
        Request(2, (2500.0, 2000.0, 200.0), earliest_s=600.0, latest_s=1500.0, duration_s=90.0),
    ]
    exp, compat, travel, params = setup(fleet, reqs, mode="dubins")
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=12)
    check_plan(fleet, exp, travel, plan, params)
    assert plan.serviced == [0, 1]
    starts = np.sort(plan.start_of(exp.n)[exp.groups[0]])
    assert len(starts) == len(visit_windows(reqs[0], params)) >= 6
    assert np.diff(starts).max() <= 500.0 + 1e-6 and starts[-1] >= 3000.0 - 500.0
    # every visit lasts the minimum duration: a UAV flying two visits in a row starts the second after the first ends
    agent_of, start_of = plan.agent_of(exp.n), plan.start_of(exp.n)
    for i in set(agent_of[exp.groups[0]].tolist()):
        mine = np.sort(start_of[exp.groups[0]][agent_of[exp.groups[0]] == i])
        assert (np.diff(mine) >= 120.0 - 1e-6).all()


def _check_random(seed: int, loss: float, mode: str) -> MissionPlan:
    fleet, reqs = small_instance(seed)
    exp, compat, travel, params = setup(fleet, reqs, mode=mode)
    plan = plan_coupled(fleet, exp, compat, travel, sync_runner(loss, seed), max_depth=8)
    check_plan(fleet, exp, travel, plan, params)
    assert plan.conflicts == 0
    return plan


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10_000), loss=st.sampled_from([0.0, 0.3]), mode=st.sampled_from(["straight", "dubins"]))
def test_random_missions_satisfy_every_coupled_constraint(seed: int, loss: float, mode: str) -> None:
    _check_random(seed, loss, mode)


def test_baseline_plans_satisfy_the_same_constraints_and_cbba_is_close() -> None:
    got, base = 0, 0
    for seed in range(3):
        fleet, reqs = small_instance(seed, n_uav=6, n_req=12)
        exp, compat, travel, params = setup(fleet, reqs, mode="dubins")
        b = sequential_greedy(fleet, exp, compat, travel, 8)
        plan = MissionPlan(b.paths, b.times, b.serviced, [], exp.start, exp.end, 0, 0, 0, True, 0, 0.0)
        check_plan(fleet, exp, travel, plan, params)
        c = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=8)
        got += len(c.serviced)
        base += len(b.serviced)
    assert base > 0 and got >= 0.85 * base


def test_objective_requests_first_counts_before_value() -> None:
    # two UAVs that can each fly one visit: a valuable request needing both, or two cheap single-UAV requests
    fleet = line_fleet(2, spacing_m=10.0)
    reqs = [
        Request(1, (2000.0, 0.0, 200.0), k=2, earliest_s=100.0, latest_s=200.0, duration_s=500.0, value=1000.0),
        Request(2, (-2000.0, 0.0, 200.0), earliest_s=100.0, latest_s=200.0, duration_s=500.0, value=10.0),
        Request(3, (0.0, 2000.0, 200.0), earliest_s=100.0, latest_s=200.0, duration_s=500.0, value=10.0),
    ]
    for objective, expected in (("requests_first", [1, 2]), ("score", [0])):
        exp, compat, travel, params = setup(fleet, reqs, params=ExpansionParams(objective=objective))
        plan = plan_coupled(fleet, exp, compat, travel, sync_runner(), max_depth=3)
        check_plan(fleet, exp, travel, plan, params)
        assert plan.serviced == expected, objective


def test_report_flood_runs_through_the_loop_hop_by_hop_on_the_cbba_network() -> None:
    # a line of 4 UAVs: the reports need the diameter (3) rounds to reach both ends; each round every UAV
    # broadcasts once; a second component floods on its own; what CBBA left in flight is not delivered
    n = 6
    adj = np.zeros((n, n), bool)
    for a, b in [(0, 1), (1, 2), (2, 3), (4, 5)]:
        adj[a, b] = adj[b, a] = True
    net = Network(n, NetworkParams(), link_filter=lambda _p: adj)
    net.send(0, [[Message(sender=i, payload="stale CBBA bid")] for i in range(n)], np.zeros((n, 3)))
    before = net.stats.messages_sent
    rounds, messages = flood_reports(net, n, np.zeros((n, 3)))
    assert (rounds, messages) == (3, 3 * n)
    assert net.stats.messages_sent - before == messages
    assert net.in_flight(1), "the stale messages stay where CBBA left them"
    # with loss it takes longer, never fewer rounds
    lossy = Network(n, NetworkParams(loss_prob=0.5), rng=np.random.default_rng(3), link_filter=lambda _p: adj)
    assert flood_reports(lossy, n, np.zeros((n, 3)))[0] > 3
    # isolated UAVs have nothing to flood
    assert flood_reports(Network(3, link_filter=lambda _p: np.zeros((3, 3), bool)), 3, np.zeros((3, 3))) == (0, 0)
