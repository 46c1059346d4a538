"""Formation control law, avoidance function and a side swap whose straight paths cross."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.formation.control import (
    SAT_ACCEL,
    SAT_AIRSPEED,
    SAT_YAW_RATE,
    AvoidParams,
    LawParams,
    apply_gain,
    avoidance_velocity,
    limit_track,
    slot_terms,
    to_commands,
)
from masc.formation.metrics import _connected
from masc.formation.runner import simulate
from masc.scenario.formation import AvoidanceModel, FormationScenario, ShapeSegment, UAVInit, UAVState, YawSegment

PRM = AvoidParams()


def _avoid(d: float, closing: float = 0.0, own: int = 0, other: int = 1) -> np.ndarray:
    p_i, v_i = np.array([0.0, 0.0, 300.0]), np.array([0.0, 14.4, 0.0])
    p = np.array([[0.0, d, 300.0]])
    v = np.array([[0.0, 14.4 - closing, 0.0]])
    return avoidance_velocity(own, p_i, v_i, np.array([other]), p, v, PRM)


def test_avoidance_is_zero_beyond_activation_and_grows_toward_rho() -> None:
    assert np.all(_avoid(PRM.activation + 1.0) == 0.0)
    mags = [float(np.linalg.norm(_avoid(d))) for d in (55.0, 45.0, 35.0, 25.0)]
    assert all(a < b for a, b in zip(mags, mags[1:], strict=False))
    assert mags[0] > 0.0
    assert float(np.linalg.norm(_avoid(PRM.rho + 0.01))) == pytest.approx(PRM.max_speed)
    # It pushes away (south: the other UAV is north), to the right and, as the lower id, up.
    u = _avoid(40.0)
    assert u[1] < 0 and u[2] > 0


def test_avoidance_acts_early_on_a_predicted_head_on_conflict() -> None:
    """300 m apart but closing at 28.8 m/s: the predicted miss distance is 0, so it acts now."""
    assert np.linalg.norm(_avoid(300.0, closing=28.8)) > 1.0
    assert np.all(_avoid(300.0, closing=0.0) == 0.0)


def test_head_on_deadlock_is_broken_both_veer_right_and_split_vertically() -> None:
    p = np.array([[0.0, 0.0, 300.0], [0.0, 200.0, 300.0]])
    v = np.array([[0.0, 14.0, 0.0], [0.0, -14.0, 0.0]])
    u0 = avoidance_velocity(0, p[0], v[0], np.array([1]), p[1:], v[1:], PRM)
    u1 = avoidance_velocity(1, p[1], v[1], np.array([0]), p[:1], v[:1], PRM)
    assert u0[0] > 0 and u1[0] < 0  # right of a north-flyer is East, of a south-flyer West
    assert u0[2] > 0 > u1[2]


def test_slot_terms_rotate_with_the_leader_track() -> None:
    d, dd, ddd = slot_terms(math.pi / 2, 0.01, np.array([100.0, 0.0, 0.0]), fixed=False)
    assert np.allclose(d, [0.0, -100.0, 0.0], atol=1e-9)  # right of an eastbound leader is South
    assert np.allclose(dd, [-1.0, 0.0, 0.0], atol=1e-9)  # turning clockwise: the right slot moves West
    assert np.allclose(ddd, [0.0, 0.01, 0.0], atol=1e-9)  # centripetal, toward the leader
    d2, dd2, _ = slot_terms(math.pi / 2, 0.01, np.array([100.0, 0.0, 0.0]), fixed=True)
    assert np.allclose(d2, [100.0, 0.0, 0.0]) and np.all(dd2 == 0)


def test_track_limit_keeps_desired_velocity_flyable() -> None:
    v = limit_track(np.array([0.0, -5.0, 0.0]), 0.0, math.pi / 3)
    assert math.isclose(math.hypot(v[0], v[1]), 5.0)
    assert math.isclose(abs(math.atan2(v[0], v[1])), math.pi / 3)


def test_commands_are_clipped_to_the_limits_and_flagged() -> None:
    law = LawParams(kv=-np.eye(3), kf=0.012 * np.eye(3))
    cmd, flags = to_commands(np.array([0.0, 10.0, 0.0]), 16.0, 0.0, 0.0, 300.0, 0.0, np.zeros(2), law)
    assert flags[SAT_ACCEL] and flags[SAT_AIRSPEED] and cmd[0] == law.v_max
    cmd, flags = to_commands(np.array([10.0, 0.0, 0.0]), 14.0, 0.0, 0.0, 300.0, 0.0, np.zeros(2), law)
    assert flags[SAT_YAW_RATE] and 0 < cmd[2] < 0.5
    cmd, flags = to_commands(np.zeros(3), 14.0, 0.3, 0.0, 300.0, 0.0, np.zeros(2), law)
    assert not flags.any() and np.allclose(cmd, [14.0, 300.0, 0.3])


def _side_swap(avoid: bool) -> FormationScenario:
    """UAV1 and UAV3 swap sides through the leader: their straight paths cross at the leader's position."""
    return FormationScenario(
        duration_s=700,
        formation_start_s=10,
        uavs=[
            UAVInit(state=UAVState(x_m=100.0, y_m=0.0)),
            UAVInit(state=UAVState()),
            UAVInit(state=UAVState(x_m=-100.0, y_m=0.0)),
        ],
        shapes=[
            ShapeSegment(start_s=0, name="alongside", offsets=[(1, 0, 0), (0, 0, 0), (-1, 0, 0)]),
            ShapeSegment(start_s=100, name="swapped", offsets=[(-1, 0, 0), (0, 0, 0), (1, 0, 0)]),
        ],
        leader_yaw=[YawSegment()],
        avoidance=AvoidanceModel(enabled=avoid),
    )


def test_side_swap_keeps_separation_above_the_hard_radius() -> None:
    run = simulate(_side_swap(True))
    m = run.metrics
    assert m["min_separation_m"] > 2 * 20.0  # well above Ra = 20 m
    assert m["time_inside_Ra_s"] == 0.0
    assert m["limit_violations"] == 0
    assert m["convergence_time_s"]["switch_100s_swapped"] is not None  # the swap completes
    # Without avoidance the same manoeuvre collides: the test can fail.
    assert simulate(_side_swap(False)).metrics["min_separation_m"] < 5.0


def test_connectivity_of_a_stack_of_graphs() -> None:
    chain = np.zeros((4, 4), dtype=bool)
    for i in range(3):
        chain[i, i + 1] = True  # 0-1-2-3, one direction only
    split = chain.copy()
    split[1, 2] = False
    assert _connected(np.stack([chain, split, np.ones((4, 4), dtype=bool)])).tolist() == [True, False, True]


def test_a_diagonal_gain_multiplies_like_the_matrix_and_others_use_the_matrix() -> None:
    rng = np.random.default_rng(4)
    diag = LawParams(kv=np.diag([-1.0, -0.5, -2.0]), kf=0.012 * np.eye(3))
    full = LawParams(kv=np.array([[-1.0, 0.2, 0.0], [0.1, -0.5, 0.0], [0.0, 0.0, -2.0]]), kf=0.012 * np.eye(3))
    assert diag.kv_diagonal == (-1.0, -0.5, -2.0) and diag.kf_diagonal == (0.012, 0.012, 0.012)
    assert full.kv_diagonal is None
    for _ in range(200):
        x = rng.normal(0.0, 30.0, 3)
        assert apply_gain(diag.kv, diag.kv_diagonal, x.tolist()) == tuple((diag.kv @ x).tolist())
        assert apply_gain(full.kv, full.kv_diagonal, x.tolist()) == tuple((full.kv @ x).tolist())
