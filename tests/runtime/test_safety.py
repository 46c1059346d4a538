"""The safety layer on its own: encounters at the envelope's edges, crowded boxes with lossy links, the
prediction it rests on, the geofence raster, the monitor's counts and the scenario block."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon, box

from masc.comms.network import Network, NetworkParams
from masc.runtime import ArrayWorld, Hooks, run_loop
from masc.runtime.geofence import Geofence
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.predict import Envelope, predict
from masc.runtime.safety import SafetyParams, altitude_bands, guard_agents
from masc.vehicles import guidance
from masc.vehicles.envelope import envelope_violations
from masc.vehicles.limits import FixedWingLimits

LIM = FixedWingLimits()
GP = guidance.GuidanceParams(limits=LIM)
RA = SafetyParams().radius_m


class Straight:
    """A planner that holds one command whatever happens (the worst neighbour a guard can have)."""

    def __init__(self, v: float, yaw: float) -> None:
        self.c = np.array([v, 100.0, yaw])

    def act(self, t: float, own: np.ndarray, sensed: object, inbox: list) -> tuple[np.ndarray, list]:
        return self.c.copy(), []


class Wander:
    """Flies to random waypoints in the middle of a box, ignoring everybody."""

    def __init__(self, rng: np.random.Generator, side: float) -> None:
        self.rng, self.side = rng, side
        self.wp = rng.uniform(0.25 * side, 0.75 * side, 2)

    def act(self, t: float, own: np.ndarray, sensed: object, inbox: list) -> tuple[np.ndarray, list]:
        if np.hypot(*(self.wp - own[:2])) < 80.0:
            self.wp = self.rng.uniform(0.2 * self.side, 0.8 * self.side, 2)
        d = self.wp - own[:2]
        return np.array([14.0, 100.0, np.arctan2(d[0], d[1])]), []


def _fly(
    planners: list, state: np.ndarray, fence: Geofence | None, seconds: float, loss: float = 0.0, delay: int = 0
) -> tuple[SafetyMonitor, np.ndarray, list]:
    n = len(planners)
    agents = guard_agents(planners, Envelope(LIM), SafetyParams(), 100.0, fence)
    net = Network(n, NetworkParams(loss_prob=loss, delay_steps=delay), rng=np.random.default_rng(5))
    world = ArrayWorld(state, lambda s, c, h, r: guidance.step(s, c, h, GP), guidance.positions, None, substeps=5)
    mon = SafetyMonitor(RA, fence)
    states = [state.copy()]

    def record(k: int, t: float, cmds: list) -> None:
        mon.record(t, guidance.positions(world.state))
        states.append(world.state.copy())

    run_loop(world, agents, net, 0.5, int(seconds / 0.5), Hooks(record=record))
    return mon, np.stack(states), agents


def _envelope_ok(states: np.ndarray) -> bool:
    t = 0.5 * np.arange(len(states))
    v = envelope_violations(t, states[:, :, guidance.V], states[:, :, guidance.PSI], LIM, states[:, :, guidance.PHI])
    return sum(v.values()) == 0


ENCOUNTERS = {
    "head-on": ([(0.0, -400.0), (0.0, 400.0)], [0.0, np.pi]),
    "crossing": ([(-400.0, 0.0), (0.0, -400.0)], [np.pi / 2, 0.0]),
    "overtaking": ([(0.0, -120.0), (0.0, 0.0)], [0.0, 0.0]),
}


@pytest.mark.parametrize("speed", [LIM.v_min_m_s, LIM.v_max_m_s])
@pytest.mark.parametrize("kind", sorted(ENCOUNTERS))
def test_pairs_never_come_within_ra(kind: str, speed: float) -> None:
    starts, yaws = ENCOUNTERS[kind]
    xy = np.asarray(starts)
    speeds = [LIM.v_max_m_s, LIM.v_min_m_s] if kind == "overtaking" else [speed, speed]
    state = guidance.initial_state(xy[:, 0], xy[:, 1], 100.0, np.asarray(speeds), np.asarray(yaws))
    mon, states, agents = _fly([Straight(v, y) for v, y in zip(speeds, yaws, strict=True)], state, None, 120.0)
    assert mon.separation_violations == 0 and mon.min_separation_m >= RA + 10.0
    assert _envelope_ok(states)
    assert sum(a.guard.stats.interventions for a in agents) > 0  # the pair was on collision course: it acted


def test_without_the_layer_the_same_head_on_pair_collides() -> None:
    state = guidance.initial_state(np.zeros(2), np.array([-400.0, 400.0]), 100.0, 12.4, np.array([0.0, np.pi]))
    world = ArrayWorld(state, lambda s, c, h, r: guidance.step(s, c, h, GP), guidance.positions, None, substeps=5)
    mon = SafetyMonitor(RA)
    run_loop(
        world,
        [Straight(12.4, 0.0), Straight(12.4, np.pi)],
        Network(2),
        0.5,
        120,
        Hooks(record=lambda k, t, c: mon.record(t, guidance.positions(world.state))),
    )
    assert mon.separation_violations > 0 and mon.min_separation_m < 10.0  # sampled every 0.5 s at 25 m/s closing


@settings(max_examples=4, deadline=None)
@given(
    n=st.integers(2, 6),
    seed=st.integers(0, 10_000),
    lossy=st.booleans(),
)
def test_crowded_box_with_lossy_links_keeps_ra_and_the_fence(n: int, seed: int, lossy: bool) -> None:
    side = 1500.0
    rng = np.random.default_rng(seed)
    pts: list[np.ndarray] = []
    while len(pts) < n:
        p = rng.uniform(0.3 * side, 0.7 * side, 2)
        if all(np.hypot(*(p - q)) >= 60.0 for q in pts):
            pts.append(p)
    xy = np.asarray(pts)
    state = guidance.initial_state(xy[:, 0], xy[:, 1], 100.0, 14.0, rng.uniform(-np.pi, np.pi, n))
    fence = Geofence(box(0.0, 0.0, side, side))
    planners = [Wander(np.random.default_rng(seed * 31 + i), side) for i in range(n)]
    mon, states, _ = _fly(planners, state, fence, 200.0, loss=0.5 if lossy else 0.0, delay=2 if lossy else 0)
    assert mon.separation_violations == 0, f"min separation {mon.min_separation_m:.1f} m"
    assert mon.geofence_violations == 0
    assert _envelope_ok(states)


def test_a_silent_teammate_sends_everyone_to_their_own_band() -> None:
    xy = np.array([[0.0, -400.0], [0.0, 400.0]])
    state = guidance.initial_state(xy[:, 0], xy[:, 1], 100.0, 12.4, np.array([0.0, np.pi]))
    agents = guard_agents([Straight(12.4, 0.0), Straight(12.4, np.pi)], Envelope(LIM), SafetyParams(), 100.0, None)
    net = Network(2)
    net.silence(1)  # nobody hears anybody: each flies its band
    world = ArrayWorld(state, lambda s, c, h, r: guidance.step(s, c, h, GP), guidance.positions, None, substeps=5)
    mon = SafetyMonitor(RA)
    run_loop(world, agents, net, 0.5, 240, Hooks(record=lambda k, t, c: mon.record(t, guidance.positions(world.state))))
    assert mon.separation_violations == 0
    assert all(a.guard.stats.band_steps > 0 for a in agents)
    assert abs(world.state[0, guidance.H] - world.state[1, guidance.H]) >= 0.9 * SafetyParams().band_spacing_m


def test_bands_are_distinct_spaced_and_above_the_floor() -> None:
    p = SafetyParams()
    bands = altitude_bands(7, 40.0, p)
    assert np.allclose(np.diff(bands), p.band_spacing_m) and bands.min() >= p.min_altitude_m


def test_prediction_follows_the_autopilot() -> None:
    """The closed-form response stays within a few metres of the guidance model over 20 s of turning."""
    state = guidance.initial_state(np.zeros(1), np.zeros(1), 100.0, 13.0, np.zeros(1))
    cmd = np.array([[16.0, 130.0, np.radians(120.0)]])
    s, true = state, []
    for _ in range(40):
        for _ in range(5):
            s = guidance.step(s, cmd, 0.1, GP)
        true.append(guidance.positions(s)[0])
    st6 = np.array([0.0, 0.0, 100.0, 13.0, 0.0, 0.0])
    pred = predict(st6, cmd, 0.5 * np.arange(1, 41), Envelope(LIM, tau_h_s=GP.tau_h_s))[0]
    err = np.linalg.norm(pred - np.asarray(true), axis=1)
    assert err.max() < 12.0  # within the layer's buffer (15 m)


def test_geofence_clearance_never_overstates_the_room() -> None:
    area = Polygon([(0, 0), (1000, 0), (1000, 600), (400, 600), (400, 1000), (0, 1000)])
    zone = Polygon([(100, 100), (300, 100), (300, 300), (100, 300)])
    fence = Geofence(area, [zone])
    allowed = area.difference(zone)
    rng = np.random.default_rng(3)
    x, y = rng.uniform(-100, 1100, 400), rng.uniform(-100, 1100, 400)
    room = np.array([allowed.boundary.distance(Point(a, b)) for a, b in zip(x, y, strict=True)])
    inside = ~fence.outside(x, y)
    c = fence.clearance(x, y)
    assert np.all(c[inside] <= room[inside] + 1e-9)
    assert np.all(c[~inside] <= 0.0)
    assert np.all(c[inside] >= room[inside] - 2 * 1.42 * 5.0)  # and it is not uselessly timid


def test_monitor_counts_pairs_fence_time_and_adds_them_to_limit_violations() -> None:
    fence = Geofence(box(0, 0, 100, 100))
    mon = SafetyMonitor(20.0, fence)
    mon.record(0.0, np.array([[10.0, 10.0, 0.0], [15.0, 10.0, 0.0], [50.0, 50.0, 0.0]]))
    mon.record(0.5, np.array([[10.0, 10.0, 0.0], [15.0, 10.0, 0.0], [150.0, 50.0, 0.0]]))
    metrics = {"limit_violations": 3}
    add_to_metrics(metrics, mon)
    assert metrics["separation_violations"] == 2 and metrics["min_separation_m"] == 5.0
    assert metrics["geofence_violation_s"] == 0.5
    assert metrics["envelope_violations"] == 3 and metrics["limit_violations"] == 3 + 2 + 1
    assert len(mon.events) == 2


def test_the_old_search_radius_names_its_new_home() -> None:
    from pydantic import ValidationError

    from masc.scenario.search import SearchScenario

    with pytest.raises(ValidationError, match=r"safety\.radius_m"):
        SearchScenario.model_validate({"uavs": {"safety_radius_m": 30}})
