"""The stock-sensor pose filter and the sensor formats it reads (no sockets: sensors -> lines -> model)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from usarsim_fixtures import make_schedules

from masc.bridges.usarsim import kinematics as kin
from masc.bridges.usarsim.controller import ScheduleFollower, TaskOutcome, UavModel
from masc.bridges.usarsim.estimator import FilterParams, PoseFilter
from masc.bridges.usarsim.frames import world_to_usar
from masc.bridges.usarsim.protocol import Status, encode, parse
from masc.bridges.usarsim.sensors import GpsDatum, SensorSuite, format_lat_lon, gps_sigma_m, parse_lat_lon
from masc.bridges.usarsim.world import SensorSpec


def test_gps_noise_of_defaultusar_ini_and_datum_round_trip() -> None:
    assert gps_sigma_m(4) == pytest.approx(2.5 / 3) and gps_sigma_m(12) == pytest.approx(0.75 / 3)
    assert gps_sigma_m(8) == pytest.approx(1.625 / 3)
    d = GpsDatum()
    lat, lon = d.to_degrees(0.0, 0.0)
    assert format_lat_lon(lat, lon) == ("39,8.0273,N", "77,12.9980,W")
    for x, y in ((123.4, -56.7), (-1000.0, 2500.0)):
        la, lo = d.to_degrees(x, y)
        lat_s, lon_s = format_lat_lon(la, lo)
        back = d.to_local(parse_lat_lon(lat_s) or 0.0, parse_lat_lon(lon_s) or 0.0)
        assert back == pytest.approx((x, y), abs=0.2)  # 4 decimals of a minute: 0.19 m / 0.12 m
    assert parse_lat_lon("39,8.0,X") is None and parse_lat_lon("a,b,N") is None and parse_lat_lon("1,2") is None


def test_a_standing_robot_averages_the_gps_noise() -> None:
    rng = np.random.default_rng(3)
    f = PoseFilter((10.0, 20.0, -5.0), params=FilterParams(initial_sigma_m=5.0))
    f.x[:2] += (3.0, -2.0)  # a poor prior
    for k in range(200):
        f.predict(0.2 * k)
        f.update_command(0.0, 0.0)
        f.update_gps(10.0 + rng.normal(0, 0.54), 20.0 + rng.normal(0, 0.54))
    assert math.hypot(f.x[0] - 10.0, f.x[1] - 20.0) < 0.2
    assert f.sigma_m < 0.3  # both axes: sqrt(P_NN + P_EE)


def test_an_outlier_fix_is_rejected_until_too_many_in_a_row() -> None:
    f = PoseFilter((0.0, 0.0, 0.0))
    f.predict(0.0)
    for k in range(1, 4):
        f.predict(0.2 * k)
        assert not f.update_gps(100.0, 0.0)
    f.predict(0.8)
    assert f.update_gps(100.0, 0.0)  # the fourth in a row: the filter has lost track, take it
    assert f.x[0] > 10.0


def test_commanded_velocity_carries_the_pose_between_fixes() -> None:
    f = PoseFilter((0.0, 0.0, 0.0))
    f.predict(0.0)
    f.update_command(1.0, -0.5)
    f.predict(4.0)  # no GPS for 4 s
    assert (f.x[0], f.x[1]) == pytest.approx((4.0, -2.0))


@pytest.mark.parametrize("dt", [0.5, 2.0])
def test_lock_step_flight_on_stock_sensors(dt: float) -> None:
    """Simulator sensors -> wire lines -> UavModel -> controller -> DRIVE -> kinematics, with the truth kept."""
    s = make_schedules(1, 3, seed=21)[0]
    outs = [
        TaskOutcome(
            int(s.task_ids[k]),
            "x",
            float(s.start_times_s[k]),
            float(s.durations_s[k]),
            float(s.window_start_s[k]),
            float(s.window_end_s[k]),
        )
        for k in range(s.n_tasks)
    ]
    follower = ScheduleFollower(world_to_usar(s.task_xyz_m), outs, s.nom_vel_m_s, s.avail_s)
    p0 = tuple(float(v) for v in world_to_usar(s.start_xyz_m))
    state, sp = kin.RobotState(*p0), kin.SetPoint()
    suite = SensorSuite(SensorSpec(), p0, np.random.default_rng(0))  # type: ignore[arg-type]
    model = UavModel("U", use_ground_truth=False)
    model.start_filter(p0, 0.0)  # type: ignore[arg-type]
    t, errs = 0.0, []
    while t < s.end_time_s + 30.0:
        t += dt
        state = kin.step(state, sp, dt, 0.0)
        vel = np.asarray(kin.world_velocity(state, sp))
        for msg in [Status(t, 1.0), *suite.readings(t, state.location, state.orientation, vel)]:
            m = parse(encode(msg).decode())
            if model.on_message(m) and model.updates >= 2:  # type: ignore[arg-type]
                assert model.location is not None
                errs.append(float(np.linalg.norm(np.subtract(model.location, state.location))))
                d = follower.command(t, model.location, model.yaw_rad, model.period_s)
                sp = kin.apply_drive(sp, d, kin.AirRobotLimits())
                model.commanded(d)
    assert model.source == "filter"
    assert float(np.median(errs)) < (0.2 if dt < 1 else 0.4)
    assert all(o.reached(1.0) and o.lateness_s == 0.0 for o in outs)
