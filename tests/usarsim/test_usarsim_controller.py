"""The controller against the kinematics in lock-step (no sockets): timing, holding, limits, lateness."""

from __future__ import annotations

import math

import numpy as np
import pytest
from usarsim_fixtures import make_schedules

from masc.bridges.usarsim.controller import Phase, ScheduleFollower, TaskOutcome
from masc.bridges.usarsim.frames import usar_to_world, world_to_usar
from masc.bridges.usarsim.kinematics import AirRobotLimits, RobotState, SetPoint, apply_drive, step
from masc.bridges.usarsim.schedule import Schedule


def _fly(s: Schedule, dt: float, limits: AirRobotLimits | None = None, t_end: float | None = None):
    lim = limits or AirRobotLimits()
    outcomes = [
        TaskOutcome(
            int(s.task_ids[k]),
            s.task_types[k],
            float(s.start_times_s[k]),
            float(s.durations_s[k]),
            float(s.window_start_s[k]),
            float(s.window_end_s[k]),
        )
        for k in range(s.n_tasks)
    ]
    f = ScheduleFollower(world_to_usar(s.task_xyz_m), outcomes, s.nom_vel_m_s, s.avail_s, lim)
    p0 = world_to_usar(s.start_xyz_m)
    state, sp, t = RobotState(*p0), SetPoint(), 0.0
    track, sps = [], []
    end = t_end or s.end_time_s + 60.0
    while t <= end:
        d = f.command(t, state.location, state.yaw_rad, dt)  # the state at t -> a DRIVE held over [t, t + dt]
        sp = apply_drive(sp, d, lim)
        sps.append(sp)
        track.append((t, *usar_to_world(state.location)))
        state = step(state, sp, dt)
        t += dt
    return f, np.array(track), sps


@pytest.mark.parametrize("dt", [0.1, 1.0, 2.5])
def test_feasible_schedule_is_flown_on_time_and_held(dt: float) -> None:
    s = make_schedules(1, 4, seed=11)[0]
    f, track, sps = _fly(s, dt)
    assert f.phase == Phase.DONE
    for k, o in enumerate(f.outcomes):
        assert o.lateness_s == 0.0 and o.service_start_s == pytest.approx(o.planned_start_s)
        assert o.arrival_s is not None and o.arrival_s <= o.planned_start_s
        assert o.arrival_error_m is not None and o.arrival_error_m < 0.01
        assert o.max_hold_error_m < 0.01
        assert o.reached(1.0)
        # the UAV stays at the task for the whole service
        t = track[:, 0]
        during = (t >= o.planned_start_s) & (t <= o.planned_start_s + o.duration_s)
        assert np.all(np.linalg.norm(track[during, 1:] - s.task_xyz_m[k], axis=1) < 0.01)
    assert all(
        abs(p.linear_m_s) <= 2.0
        and abs(p.lateral_m_s) <= 2.0
        and abs(p.altitude_m_s) <= 2.0
        and abs(math.degrees(p.rotation_rad_s)) <= 100 + 1e-9
        for p in sps
    )


def test_waits_for_availability() -> None:
    s = make_schedules(1, 1, seed=12)[0]
    s = Schedule(
        **{**s.__dict__, "avail_s": 8.0, "start_times_s": s.start_times_s + 8.0, "window_end_s": s.window_end_s + 8.0}
    )
    _, track, _ = _fly(s, 0.5)
    before = track[track[:, 0] < 8.0]
    assert np.allclose(before[:, 1:], s.start_xyz_m, atol=1e-9)


def test_infeasible_plan_is_late_by_the_speed_deficit() -> None:
    s = make_schedules(1, 1, seed=13, nom_vel_m_s=4.0, slack_s=0.0)[0]
    f, _, _ = _fly(s, 0.1)
    o = f.outcomes[0]
    dist = float(np.linalg.norm(s.task_xyz_m[0] - s.start_xyz_m))
    expect = s.avail_s + dist / 2.0 - s.start_times_s[0]  # flown at the 2 m/s limit instead of 4
    assert o.lateness_s == pytest.approx(expect, abs=0.2)


def test_lower_limits_are_respected_and_make_the_uav_late() -> None:
    s = make_schedules(1, 2, seed=14, nom_vel_m_s=1.5, slack_s=1.0)[0]
    lim = AirRobotLimits(0.5, 0.5, 0.5, 30.0)
    f, track, sps = _fly(s, 0.5, lim, t_end=s.end_time_s * 4 + 200)
    assert all(abs(p.linear_m_s) <= 0.5 and abs(math.degrees(p.rotation_rad_s)) <= 30 + 1e-9 for p in sps)
    assert max(o.lateness_s or 0.0 for o in f.outcomes) > 10.0
    speeds = np.linalg.norm(np.diff(track[:, 1:], axis=0), axis=1) / 0.5
    assert np.max(speeds) <= 0.5 * np.sqrt(3) + 1e-6
