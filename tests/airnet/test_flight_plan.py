"""The connectivity-verified deployment plan: on-time legs, flyable tracks, connectivity counting."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.coverage.deploy import (
    DeployParams,
    LoiterClock,
    Track,
    disconnected_steps,
    plan_deployment,
    plan_score,
    rendezvous_leg,
)

V, R_TURN, R_LOITER = 10.0, 105.0, 109.8
CLOCK = LoiterClock(0.4, V / R_LOITER, R_LOITER)


@settings(max_examples=25, deadline=None)
@given(
    st.floats(-400, 400),
    st.floats(-400, 400),
    st.floats(-np.pi, np.pi),
    st.floats(0.0, 60.0),
)
def test_legs_are_on_time_and_flyable(x: float, y: float, yaw: float, t0: float) -> None:
    station = np.array([100.0, -50.0])
    leg = rendezvous_leg(np.array([x, y]), yaw, t0, station, CLOCK, V, R_TURN, 0.5)
    assert leg.on_time
    step = np.hypot(*np.diff(leg.xy, axis=0).T)
    assert np.all(step <= V * 0.5 + 1e-6)  # never faster than the airspeed (chords of the arcs)
    assert np.all(step[:-1] >= V * 0.5 - 1e-2)  # and never waiting: a fixed wing cannot stop
    assert step[-1] >= V * 0.5 - 1.6  # the arrival is on time within the 1.5 m tolerance
    turn = np.abs(np.angle(np.exp(1j * np.diff(leg.yaw))))
    assert np.all(turn <= V / R_TURN * 0.5 + 1e-6)  # the turn-rate limit with its margin
    # the track hands over to the synchronised loiter point, in position and heading
    tr = Track((leg,), CLOCK)
    end = leg.xy[-1] + V * (leg.t_arrive - (t0 + 0.5 * (len(leg.xy) - 1))) * np.array(
        [np.sin(leg.yaw[-1]), np.cos(leg.yaw[-1])]
    )
    arrive, _ = tr.pose(np.array([leg.t_arrive]))
    assert np.hypot(*(arrive[0] - end)) <= 3.0 * V * 0.5
    assert np.hypot(*(arrive[0] - station)) == np.float64(np.hypot(*(CLOCK.point(station, leg.t_arrive) - station)))


def test_disconnected_steps_counts_broken_chains() -> None:
    k = 5
    line = np.zeros((1, 3, k, 2))
    line[0, 1, :, 0] = 300.0
    line[0, 2, :, 0] = np.array([600.0, 600.0, 700.0, 700.0, 600.0])  # 300 m, then 400 m from its neighbour
    assert disconnected_steps(line, 350.0).tolist() == [2]
    assert disconnected_steps(line, 420.0).tolist() == [0]


def test_centre_start_plan_is_connected_and_covers_early() -> None:
    rng = np.random.default_rng(3)
    pos = 500.0 + rng.uniform(-125, 125, (6, 2))
    away = pos - pos.mean(axis=0)
    yaws = np.arctan2(away[:, 0], away[:, 1])
    ring = 500.0 + 300.0 * np.column_stack([np.cos(np.arange(5) * 2 * np.pi / 5), np.sin(np.arange(5) * 2 * np.pi / 5)])
    stations = {i: s for i, s in enumerate(np.vstack([ring, [[500.0, 500.0]]]))}
    poses = {i: (pos[i], float(yaws[i])) for i in range(6)}
    prm = DeployParams(v=V, r_turn=R_TURN, loiter_radius=R_LOITER, check_range=374.0, dt=0.5, clocks=8)
    plan = plan_deployment(poses, stations, 0.0, prm)
    bad, _, last = plan_score(plan, 0.0, prm)
    assert bad == 0
    assert last < 200.0
    # every station is still held by exactly one UAV
    got = sorted(tuple(np.round(tr.station, 6)) for tr in plan.tracks.values())
    assert got == sorted(tuple(np.round(s, 6)) for s in stations.values())


def test_fallback_planner_adds_each_uav_within_range_of_the_planned_ones() -> None:
    from masc.coverage.deploy import _plan_from_root

    rng = np.random.default_rng(5)
    pos = 500.0 + rng.uniform(-125, 125, (4, 2))
    yaws = rng.uniform(-np.pi, np.pi, 4)
    stations = {
        0: np.array([500.0, 500.0]),
        1: np.array([800.0, 500.0]),
        2: np.array([500.0, 800.0]),
        3: np.array([800.0, 800.0]),
    }
    poses = {i: (pos[i], float(yaws[i])) for i in range(4)}
    prm = DeployParams(v=V, r_turn=R_TURN, loiter_radius=R_LOITER, check_range=374.0, dt=0.5, depart_max_s=60.0)
    plan = _plan_from_root(0, poses, stations, 0.0, prm)
    assert set(plan.tracks) == {0, 1, 2, 3} and all(tr.on_time for tr in plan.tracks.values())
    assert {tuple(tr.station) for tr in plan.tracks.values()} == {tuple(s) for s in stations.values()}
    # the induction: every UAV, in the order it was added, stays within R' of one added before it
    times = np.arange(0.0, 400.0, 0.5)
    order = list(plan.tracks)
    xy = {i: plan.tracks[i].pose(times)[0] for i in order}
    for k, i in enumerate(order[1:], 1):
        d = np.min([np.hypot(*(xy[i] - xy[j]).T) for j in order[:k]], axis=0)
        assert d.max() <= 374.0 + 1e-6
    assert plan_score(plan, 0.0, prm)[0] == 0
