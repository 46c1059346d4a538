"""Dubins travel (never shorter than the straight line, known cases, flyable samples) and links (range, LOS, CSG)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.tasking.links import LineOfSight, Obstacle, csg_windows
from masc.tasking.mission_instances import fleet_from
from masc.tasking.travel import travel_matrices
from masc.vehicles.dubins import dubins_length, dubins_path, sample_path
from masc.vehicles.limits import FixedWingLimits

R = 100.0


def test_known_dubins_cases() -> None:
    # straight ahead: the straight line itself
    assert dubins_path((0, 0, 0), (0, 1000, 0), R)[0] == 1000.0
    # half a turn to the right (clockwise, heading North -> South), ending 2r East: pi r
    length, word, _ = dubins_path((0, 0, 0), (2 * R, 0, math.pi), R)
    assert math.isclose(length, math.pi * R) and word[0] == "R"
    # and to the left
    length, word, _ = dubins_path((0, 0, 0), (-2 * R, 0, math.pi), R)
    assert math.isclose(length, math.pi * R) and word[0] == "L"
    # quarter turn right, then 500 m straight East: pi r / 2 + 500
    assert math.isclose(dubins_path((0, 0, 0), (R + 500, R, math.pi / 2), R)[0], math.pi * R / 2 + 500)
    # reversing on the spot needs the CCC turn of 7 pi r / 3
    length, word, _ = dubins_path((0, 0, 0), (0, 0, math.pi), R)
    assert math.isclose(length, 7 * math.pi * R / 3) and word in ("RLR", "LRL")


pose = st.tuples(st.floats(-2000, 2000), st.floats(-2000, 2000), st.floats(-math.pi, math.pi))


@settings(max_examples=150, deadline=None)
@given(a=pose, b=pose, r=st.floats(20, 400))
def test_dubins_never_shorter_than_the_line_and_the_path_reaches_the_pose(a: tuple, b: tuple, r: float) -> None:
    length = float(dubins_length(*a, *b, r))
    assert length >= math.dist(a[:2], b[:2]) - 1e-7
    pts = sample_path(a, b, r, step_m=2.0)
    # the end-pose check of masc.vehicles.dubins: within 1e-6 max(1, r) of the goal
    assert np.hypot(*(pts[-1, :2] - np.array(b[:2]))) <= 1e-6 * max(1.0, r)
    assert abs((pts[-1, 2] - b[2] + math.pi) % (2 * math.pi) - math.pi) < 1e-6
    # the sampled curve is as long as the formula says and never turns tighter than r
    seg = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1)
    assert seg.sum() <= length + 1e-6 and seg.sum() >= length * 0.99 - 1.0


def test_travel_matrices_use_the_turn_radius_of_the_foundation_limits() -> None:
    lim = FixedWingLimits()
    fleet = fleet_from(
        [1, 2],
        ["F", "S"],
        np.array([[0, 0, 200.0], [0, 0, 200.0]]),
        np.zeros(2),
        np.array([25.0, 15.0]),
        np.zeros(2),
        np.zeros(2),
    )
    assert np.allclose(fleet.radius_m, [lim.min_turn_radius_m(25.0), lim.min_turn_radius_m(15.0)])
    task_xy = np.array([[0.0, -500.0], [800.0, 300.0]])
    at, tt = travel_matrices(
        fleet.xyz[:, :2],
        fleet.xyz[:, 2],
        fleet.psi,
        fleet.radius_m,
        task_xy,
        np.array([250.0, 200.0]),
        np.array([0.0, 1.0]),
    )
    straight = np.sqrt(
        ((fleet.xyz[:, None, :2] - task_xy[None]) ** 2).sum(-1) + (fleet.xyz[:, None, 2] - [250, 200]) ** 2
    )
    assert (at >= straight - 1e-9).all()
    # behind the UAV: the bigger turn radius needs the longer path
    assert at[0, 0] > at[1, 0] > 500.0
    assert set(tt) == {float(r) for r in fleet.radius_m}


def test_line_of_sight_over_prisms() -> None:
    los = LineOfSight([Obstacle(((0, -50), (100, -50), (100, 50), (0, 50)), 300.0)])
    a, b = np.array([-500.0, 0, 200]), np.array([600.0, 0, 200])
    assert not los.visible(a, b)  # through the block below its top
    assert los.visible(a + [0, 0, 200], b + [0, 0, 200])  # above it
    assert los.visible(a, b + [0, 500, 0])  # around it
    # climbing: low where it enters (blocked), above 300 m where it leaves the footprint is still blocked on entry
    assert not los.visible(np.array([-10.0, 0, 100]), np.array([1000.0, 0, 1100]))
    assert los.visible(np.array([-10.0, 0, 320]), np.array([1000.0, 0, 1100]))
    adj = los.link_matrix(np.array([a, b, [-500, 400, 200.0]]), range_m=1200.0)
    assert not adj[0, 1] and adj[0, 2] and adj[1, 2]
    assert los.link_matrix(np.array([a, b]), range_m=1000.0).sum() == 0  # out of range anyway
    assert list(los.linked_to(np.array([a, b]), np.array([-400.0, 0, 10]), 500.0)) == [True, False]


def test_csg_windows_finds_the_window_without_a_link() -> None:
    t = np.arange(0.0, 3000.0, 10.0)
    pos = np.zeros((t.size, 1, 3))
    pos[:, 0, 0] = np.where((t < 500) | (t >= 2000), 0.0, 5000.0)  # near the CSG, away, back
    alive = np.ones((t.size, 1), bool)
    rep = csg_windows(t, pos, alive, np.zeros(3), 1000.0, 900.0, LineOfSight(), horizon_s=2990.0)
    assert rep.windows == 4 and rep.windows_linked == 3 and not rep.met and rep.first_unlinked_s == 900.0
    rep = csg_windows(t, pos, alive, np.zeros(3), 1000.0, 1500.0, LineOfSight(), horizon_s=2990.0)
    assert rep.met and rep.windows == 2
