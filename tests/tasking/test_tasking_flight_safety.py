"""Tasking flights through the safety layer: a head-on pair kept apart by the guard, counted without it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.bridges.mavlink.fly import FlightSafety, fly_in_process
from masc.bridges.mavlink.frames import Home
from masc.runtime.geofence import Geofence
from masc.runtime.monitor import SAFETY_METRIC_KEYS
from masc.runtime.safety import SafetyParams
from masc.tasking.flight import FlightPlan, Task, UavPlan, fleet_params, fly, shared_services

CRUISE_M_S = 25.0
YAW_RATE_DEG_S = 7.1


def head_on_plan(gap_m: float = 3000.0, altitude_m: float = 200.0) -> FlightPlan:
    """Two UAVs facing each other ``gap_m`` apart at one altitude, each tasked at the other's start: their
    legs (straight Dubins paths, start and end headings along the line) cross head-on half-way."""
    params = fleet_params(CRUISE_M_S, YAW_RATE_DEG_S)
    start_s = gap_m / CRUISE_M_S + 20.0
    uavs = []
    for uid, (x0, x1, yaw) in enumerate([(0.0, gap_m, math.pi / 2), (gap_m, 0.0, -math.pi / 2)], start=1):
        task = Task((x1, 0.0, altitude_m), start_s, 20.0, 0.0, start_s + 120.0, f"T{uid}")
        uavs.append(UavPlan(uid, (x0, 0.0, altitude_m), yaw, CRUISE_M_S, params, (task,)))
    return FlightPlan(tuple(uavs), start_s + 60.0)


def fence() -> Geofence:
    return Geofence.from_polygons([(0.0, -1500.0), (3000.0, -1500.0), (3000.0, 1500.0), (0.0, 1500.0)], 500.0)


@pytest.mark.parametrize("guard", [False, True])
def test_head_on_legs_are_kept_apart_by_the_guard_and_counted_without_it(guard: bool) -> None:
    plan = head_on_plan()
    f = fly(plan, SafetyParams(enabled=guard), fence())
    m = f.metrics
    assert SAFETY_METRIC_KEYS <= set(m)
    if guard:
        assert m["min_separation_m"] >= 20.0 and m["separation_violations"] == 0
        assert m["safety_interventions"] > 0.0 and len(f.separation_losses) == 0
    else:
        assert m["min_separation_m"] < 20.0 and m["separation_violations"] > 0
        assert m["safety_interventions"] == 0.0 and len(f.separation_losses) == m["separation_violations"]
        # each loss is ringed where it happened: half-way along the line
        assert np.all(np.abs(f.separation_losses[:, 1] - 1500.0) < 100.0)
    assert m["limit_violations"] == m["separation_violations"] + int(m["geofence_violation_s"] / 1.0)
    assert m["tasks_reached"] == m["tasks_total"] == 2  # the detour costs no task here


@pytest.mark.parametrize("guard", [False, True])
def test_the_bridge_agents_fly_through_the_guard_on_autopilots(guard: bool) -> None:
    """The MAVLink path's agents (guided targets on the simulated flight controllers, no sockets here)."""
    safety = FlightSafety(SafetyParams(enabled=guard), fence())
    r = fly_in_process(head_on_plan(), Home(), 1.0, safety=safety)
    s = r.safety
    if guard:
        assert s["min_separation_m"] >= 20.0 and s["separation_violations"] == 0 and s["safety_interventions"] > 0
    else:
        assert s["min_separation_m"] < 20.0 and s["separation_violations"] > 0
    assert r.metrics(1.0)["tasks_reached"] == 2


def test_shared_services_count_what_the_plan_puts_at_one_place_and_time() -> None:
    params = fleet_params(CRUISE_M_S, YAW_RATE_DEG_S)

    def uav(uid: int, start_s: float, x: float = 1000.0) -> UavPlan:
        task = Task((x, 0.0, 200.0), start_s, 100.0, 0.0, 1000.0)
        return UavPlan(uid, (0.0, 0.0, 200.0), 0.0, CRUISE_M_S, params, (task,))

    together = FlightPlan((uav(1, 100.0), uav(2, 150.0), uav(3, 400.0)), 600.0)
    assert shared_services(together, 20.0) == 1  # 1 and 2 overlap in time; 3 comes after both
    apart = FlightPlan((uav(1, 100.0), uav(2, 150.0, x=1500.0)), 600.0)
    assert shared_services(apart, 20.0) == 0
