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
    assert (LIM.pitch_deg, LIM.roll_deg) == (25.0, 25.0)
    with pytest.raises(ValueError):
        AirRobotLimits(linear_m_s=0.0)


def _deg(sp: SetPoint) -> float:
    return math.degrees(sp.rotation_rad_s)


def test_only_present_fields_change() -> None:
    sp = apply_drive(SetPoint(), Drive(1.0, 1.5, -0.5, 30.0), LIM)
    assert (sp.altitude_m_s, sp.linear_m_s, sp.lateral_m_s) == (1.0, 1.5, -0.5)
    assert _deg(sp) == pytest.approx(30.0, abs=0.01)
    sp2 = apply_drive(sp, Drive(linear_velocity=0.2), LIM)
    assert (sp2.altitude_m_s, sp2.linear_m_s, sp2.lateral_m_s, sp2.rotation_rad_s) == (
        1.0,
        0.2,
        -0.5,
        sp.rotation_rad_s,
    )
    assert apply_drive(sp2, Drive(), LIM) == sp2


def test_raw_si_values_are_not_clamped_as_on_udk() -> None:
    sp = apply_drive(SetPoint(), Drive(5.0, -9.0, 3.0, 250.0), LIM)
    assert (sp.altitude_m_s, sp.linear_m_s, sp.lateral_m_s) == (5.0, -9.0, 3.0)
    assert _deg(sp) == pytest.approx(250.0, abs=0.01)


def test_normalized_is_percent_of_the_limit_beyond_100_the_limit() -> None:
    lim = AirRobotLimits(4.0, 3.0, 2.0, 90.0)
    sp = apply_drive(SetPoint(), Drive(50.0, 25.0, -150.0, 10.0, normalized=True), lim)
    assert sp.altitude_m_s == pytest.approx(1.0)
    assert sp.linear_m_s == pytest.approx(1.0)
    assert sp.lateral_m_s == pytest.approx(-3.0)
    assert _deg(sp) == pytest.approx(9.0, abs=0.01)
    # Normalized applies to its own DRIVE only
    assert apply_drive(sp, Drive(linear_velocity=0.5), lim).linear_m_s == pytest.approx(0.5)


def test_rotation_and_angles_are_truncated_to_whole_degrees_then_angle_units() -> None:
    assert _deg(apply_drive(SetPoint(), Drive(rotational_velocity=12.9), LIM)) == pytest.approx(12.0, abs=0.006)
    assert _deg(apply_drive(SetPoint(), Drive(rotational_velocity=-12.9), LIM)) == pytest.approx(-12.0, abs=0.006)
    sp = apply_drive(SetPoint(), Drive(pitch_angle=10.7, roll_angle=-3.2), LIM)
    assert sp.pitch_target_deg == pytest.approx(10.0, abs=0.006) and sp.roll_target_deg == pytest.approx(
        -3.0, abs=0.006
    )


def test_forward_and_sideways_motion_tilt_the_airrobot_up_to_25_degrees() -> None:
    sp = apply_drive(SetPoint(), Drive(linear_velocity=0.1), LIM)
    assert sp.pitch_target_deg == pytest.approx(-25.0, abs=0.006)  # any forward speed: full nose-down target
    sp = apply_drive(sp, Drive(lateral_velocity=-1.0), LIM)
    assert sp.roll_target_deg == pytest.approx(-25.0, abs=0.006)
    s = RobotState(0.0, 0.0, -5.0)
    s1 = step(s, sp, 0.2)  # 38.45 deg/s: 7.7 deg in 0.2 s
    assert math.degrees(s1.pitch_rad) == pytest.approx(-38.45 * 0.2, abs=0.05)
    s2 = step(s1, sp, 2.0)
    assert math.degrees(s2.pitch_rad) == pytest.approx(-25.0, abs=0.01)  # reached and held
    assert math.degrees(s2.roll_rad) == pytest.approx(-25.0, abs=0.01)
    level = step(s2, apply_drive(sp, Drive(linear_velocity=0.0, lateral_velocity=0.0), LIM), 2.0)
    assert (level.pitch_rad, level.roll_rad) == (0.0, 0.0)
    # normalized forward: the source passes Normalized on to the pitch call: 25 % of 25 deg, truncated to 6
    spn = apply_drive(SetPoint(), Drive(linear_velocity=50.0, normalized=True), LIM)
    assert spn.pitch_target_deg == pytest.approx(-6.0, abs=0.006)
    # an explicit PitchAngle in the same DRIVE wins over the velocity's
    assert apply_drive(SetPoint(), Drive(linear_velocity=1.0, pitch_angle=5.0), LIM).pitch_target_deg == pytest.approx(
        5.0, abs=0.006
    )


def test_first_drive_switches_the_propellers_on_then_spins_are_kept() -> None:
    sp = apply_drive(SetPoint(), Drive(spin1=3.0, spin2=4.0), LIM)
    assert sp.propellers_on and (sp.spin1, sp.spin2) == (7.0, 7.0)  # isOn is checked after the spins
    sp = apply_drive(sp, Drive(spin1=3.0), LIM)
    assert (sp.spin1, sp.spin2) == (3.0, 7.0)


def test_terrain_floor_function() -> None:
    s = step(RobotState(0.0, 10.0, -1.0), SetPoint(altitude_m_s=-1.0), 5.0, lambda x, y: -0.1 * y)
    assert s.z_m == pytest.approx(-1.0)  # ground at 1 m above the datum at y = 10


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
    sp = SetPoint(u, v, 0.0, math.radians(r))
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
    raw = [v if v is not None else 0.0 for v in last[:3]]
    assert sp.altitude_m_s == raw[0] and sp.linear_m_s == raw[1] and sp.lateral_m_s == raw[2]
    want = float(int(last[3])) if last[3] is not None else 0.0
    assert _deg(sp) == pytest.approx(want, abs=0.006)
