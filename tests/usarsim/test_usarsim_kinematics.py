"""DRIVE semantics and AirRobot kinematics; the world <-> RightHand frame mapping."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from masc.bridges.usarsim.frames import heading_world_to_usar, usar_to_world, world_to_usar, wrap_angle
from masc.bridges.usarsim.kinematics import AirRobotLimits, RobotState, SetPoint, apply_drive, step
from masc.bridges.usarsim.protocol import Drive

LIM = AirRobotLimits()


def test_udk_limits_are_the_defaults() -> None:
    assert (LIM.linear_m_s, LIM.lateral_m_s, LIM.altitude_m_s, LIM.rotation_deg_s) == (2.0, 2.0, 2.0, 100.0)
    with pytest.raises(ValueError):
        AirRobotLimits(linear_m_s=0.0)


def test_only_present_fields_change() -> None:
    sp = apply_drive(SetPoint(), Drive(1.0, 1.5, -0.5, 30.0), LIM)
    assert sp == SetPoint(1.5, -0.5, 1.0, 30)
    sp2 = apply_drive(sp, Drive(linear_velocity=0.2), LIM)
    assert sp2 == SetPoint(0.2, -0.5, 1.0, 30)
    assert apply_drive(sp2, Drive(), LIM) == sp2


def test_si_values_are_clamped_to_the_limits() -> None:
    sp = apply_drive(SetPoint(), Drive(5.0, -9.0, 3.0, 250.0), LIM)
    assert sp == SetPoint(-2.0, 2.0, 2.0, 100)


def test_normalized_is_percent_of_the_limit_clamped_to_100() -> None:
    lim = AirRobotLimits(4.0, 3.0, 2.0, 90.0)
    sp = apply_drive(SetPoint(), Drive(50.0, 25.0, -150.0, 10.0, normalized=True), lim)
    assert sp.altitude_m_s == pytest.approx(1.0)
    assert sp.linear_m_s == pytest.approx(1.0)
    assert sp.lateral_m_s == pytest.approx(-3.0)
    assert sp.rotation_deg_s == 9
    # Normalized applies to its own DRIVE only
    assert apply_drive(sp, Drive(linear_velocity=0.5), lim).linear_m_s == pytest.approx(0.5)


def test_rotational_velocity_is_truncated_to_an_integer() -> None:
    assert apply_drive(SetPoint(), Drive(rotational_velocity=12.9), LIM).rotation_deg_s == 12
    assert apply_drive(SetPoint(), Drive(rotational_velocity=-12.9), LIM).rotation_deg_s == -12


def test_linear_and_lateral_are_in_the_yaw_frame() -> None:
    s0 = RobotState(0.0, 0.0, -5.0, yaw_rad=math.pi / 2)  # facing East (+y in RightHand)
    s1 = step(s0, SetPoint(linear_m_s=2.0), 1.0)
    assert (s1.x_m, s1.y_m) == pytest.approx((0.0, 2.0), abs=1e-12)
    s2 = step(s0, SetPoint(lateral_m_s=1.0), 1.0)  # lateral positive to the right: South
    assert (s2.x_m, s2.y_m) == pytest.approx((-1.0, 0.0), abs=1e-12)


def test_altitude_velocity_positive_up_means_falling_z() -> None:
    s = step(RobotState(0.0, 0.0, -1.0), SetPoint(altitude_m_s=1.5), 2.0)
    assert s.z_m == pytest.approx(-4.0)
    ground = step(RobotState(0.0, 0.0, -1.0), SetPoint(altitude_m_s=-2.0), 5.0)
    assert ground.z_m == 0.0  # the floor


@given(st.floats(-2, 2), st.floats(-2, 2), st.integers(-100, 100), st.floats(-math.pi, math.pi), st.floats(0.01, 5))
def test_exact_integration_matches_fine_euler(u: float, v: float, r: int, yaw: float, dt: float) -> None:
    sp = SetPoint(u, v, 0.0, r)
    exact = step(RobotState(0.0, 0.0, -10.0, yaw), sp, dt)
    s = RobotState(0.0, 0.0, -10.0, yaw)
    n = 2000
    for _ in range(n):
        s = step(s, SetPoint(u, v, 0.0, 0), dt / n)
        s = RobotState(s.x_m, s.y_m, s.z_m, s.yaw_rad + math.radians(r) * dt / n)
    assert exact.x_m == pytest.approx(s.x_m, abs=5e-3 * max(1.0, dt))
    assert exact.y_m == pytest.approx(s.y_m, abs=5e-3 * max(1.0, dt))
    assert wrap_angle(exact.yaw_rad - s.yaw_rad) == pytest.approx(0.0, abs=1e-6)


def test_world_to_usar_is_north_east_down_and_its_own_inverse() -> None:
    w = np.array([[1.0, 2.0, 3.0], [-4.0, 5.0, 0.0]])
    u = world_to_usar(w)
    assert u.tolist() == [[2.0, 1.0, -3.0], [5.0, -4.0, -0.0]]
    assert np.array_equal(usar_to_world(u), w)
    assert world_to_usar([0.0, 0.0, 10.0])[2] == -10.0  # climbing means falling z
    assert heading_world_to_usar(0.0) == pytest.approx(math.pi / 2)  # East in ENU is yaw +90 deg in NED
    assert heading_world_to_usar(math.pi / 2) == pytest.approx(0.0)  # North


_field = st.one_of(st.none(), st.floats(-300, 300))


@given(st.lists(st.tuples(_field, _field, _field, _field), min_size=1, max_size=8))
def test_a_sequence_of_drives_keeps_the_last_present_value_of_each_field(drives: list[tuple]) -> None:
    sp = SetPoint()
    last: list[float | None] = [None, None, None, None]
    for alt, lin, lat, rot in drives:
        sp = apply_drive(sp, Drive(alt, lin, lat, rot), LIM)
        for i, v in enumerate((alt, lin, lat, rot)):
            if v is not None:
                last[i] = v
    clamp = [max(-2.0, min(2.0, v)) if v is not None else 0.0 for v in last[:3]]
    assert sp.altitude_m_s == clamp[0] and sp.linear_m_s == clamp[1] and sp.lateral_m_s == clamp[2]
    assert sp.rotation_deg_s == (int(max(-100.0, min(100.0, last[3]))) if last[3] is not None else 0)
    assert abs(sp.rotation_deg_s) <= 100 and isinstance(sp.rotation_deg_s, int)
