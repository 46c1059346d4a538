"""The team plan of lane passes: its objective, the orders it finds, and how an agent follows it."""

from __future__ import annotations

import numpy as np
import pytest

from masc.scenario.search import SearchScenario
from masc.search import belief
from masc.search.agent import AgentParams, SearchAgent
from masc.search.grid import SearchGrid
from masc.search.planner import make_segments
from masc.search.runner import simulate
from masc.search.teamplan import (
    _team_plan_cached,
    expected_time_all,
    lawnmower_plan,
    pass_table,
    schedule,
    team_plan,
)
from masc.search.voronoi import GeodesicGraph

R_TURN, V = 132.4, 16.4


def _square(side: float) -> SearchGrid:
    return SearchGrid([(0, 0), (side, 0), (side, side), (0, side)], cell_m=25)


@pytest.mark.parametrize("k", [1, 2, 5])
def test_expected_time_of_one_uniform_pass_is_t_k_over_k_plus_1(k: int) -> None:
    # F(t) = t / T on [0, T]: E[max of k uniform times] = T k / (k + 1)
    j = expected_time_all(np.array([0.0]), np.array([600.0]), np.array([1.0]), k)
    assert j == pytest.approx(600.0 * k / (k + 1), abs=2.5)


def test_schedule_chains_passes_with_dubins_turns_in_alternating_directions() -> None:
    segs = make_segments(_square(1000.0), 150.0)
    table = pass_table(segs, R_TURN, V)
    start = table.start_s((segs[0].x, -300.0, 0.0))
    starts, ends, dirs = schedule((0, 2, 4), start, table)
    assert dirs == [0, 1, 0]  # north, south, north: every pass ends where the next turn starts
    assert np.all(starts[1:] > ends[:-1])  # a turn between passes takes time
    assert np.allclose(ends - starts, table.pass_s[[0, 2, 4]])


def test_two_uavs_interleave_lanes_instead_of_flying_adjacent_ones() -> None:
    # lanes 150 m apart are nearer than 2 R: a turn onto the next lane is a slow bulb, onto the lane after it a
    # half circle; the plan gives each UAV every other lane
    segs = make_segments(_square(600.0), 150.0)
    assert len(segs) == 4
    table = pass_table(segs, R_TURN, V)
    poses = ((100.0, -350.0, 0.0), (200.0, -350.0, 0.0))
    plan = team_plan(table, poses, (0, 1, 2, 3), tuple(float(s.cells.size) for s in segs), 3)
    assert sorted(tuple(sorted(p)) for p in plan) == [(0, 2), (1, 3)]


def test_team_plan_covers_every_segment_once_and_is_deterministic() -> None:
    segs = make_segments(_square(1000.0), 150.0)
    table = pass_table(segs, R_TURN, V)
    poses = tuple((50.0 + 100.0 * i, -350.0, 0.0) for i in range(3))
    weight = tuple(float(s.cells.size) for s in segs)
    plan = team_plan(table, poses, tuple(range(len(segs))), weight, 5)
    flat = sorted(k for seq in plan for k in seq)
    assert flat == list(range(len(segs)))
    # recomputed from scratch (not the cached answer), the same inputs give the same plan
    again = _team_plan_cached.__wrapped__(table, poses, tuple(range(len(segs))), weight, 5)
    assert again == plan


def test_lawnmower_blocks_are_contiguous_and_cover_every_segment() -> None:
    plan = lawnmower_plan(14, 3)
    assert [list(p) for p in plan] == [list(range(0, 5)), list(range(5, 10)), list(range(10, 14))]


def _agent(grid: SearchGrid, me: int, n: int) -> SearchAgent:
    segs = make_segments(grid, 150.0)
    q0 = float(belief.logit(3 / grid.n_free))
    params = AgentParams(
        n=n,
        me=me,
        pd=0.9,
        pf=0.1,
        q0=q0,
        p_declare=0.9,
        p_clear=0.1,
        airspeed_m_s=V,
        altitude_m=120.0,
        turn_radius_m=R_TURN,
        planner="sweep",
        fusion="increments",
        eta_k=0.3,
        replan_period_s=2.0,
        dt_s=0.5,
        targets=3,
    )
    return SearchAgent(params, grid, GeodesicGraph(grid.free, grid.cell_m), segs)


def test_an_agent_skips_a_planned_lane_that_its_map_has_already_cleared() -> None:
    grid = _square(600.0)
    ag = _agent(grid, 0, 1)
    ag.first_pose[0] = (75.0, -350.0, 0.0)
    assert ag._make_plan(0.0)
    assert ag.plan is not None
    first = ag.plan[0][0]
    # the lane the plan starts with was cleared (by a teammate's looks), every other one is unexplored
    ag.q.ravel()[ag.segments[first].cells] = ag.p.q0 + 4 * ag.neg_l
    ag._choose(0.0, 75.0, -350.0, 0.0)
    assert ag.task is not None and ag.task.seg is not None
    assert ag.task.key != first
    assert ag._seg_unresolved()[ag.task.key] == ag.segments[ag.task.key].cells.size


def test_a_settled_pass_ends_but_one_look_is_not_enough() -> None:
    grid = _square(600.0)
    ag = _agent(grid, 0, 1)
    ag.first_pose[0] = (75.0, -350.0, 0.0)
    ag._make_plan(0.0)
    ag._choose(0.0, 75.0, -350.0, 0.0)
    assert ag.task is not None and ag.task.seg is not None
    cells = ag.task.seg.cells
    ag.q.ravel()[cells] = ag.p.q0 + ag.neg_l  # one missed look: a target there would still be missed 1 in 10
    assert not ag._task_done()
    ag.q.ravel()[cells] = ag.p.q0 + 3 * ag.neg_l
    assert ag._task_done()


def test_runs_with_the_team_plan_are_reproducible_per_seed() -> None:
    region = [(0.0, 0.0), (600.0, 0.0), (600.0, 600.0), (0.0, 600.0)]
    base = {"kind": "search", "region": {"outer": region}, "targets": {"count": 2}, "uavs": {"count": 2}}
    a = simulate(SearchScenario.model_validate({**base, "seed": 7, "duration_s": 400.0})).metrics
    b = simulate(SearchScenario.model_validate({**base, "seed": 7, "duration_s": 400.0})).metrics
    assert a["found_times_s"] == b["found_times_s"] and a["found"] == 2
    assert a["min_separation_m"] == b["min_separation_m"]
