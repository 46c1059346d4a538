"""Recovery flights with a clock per UAV: the phase window of a link, the tree DP, and the planned flights."""

from __future__ import annotations

from itertools import product

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.core.geometry import wrap_pi
from masc.coverage.deploy import DeployParams, LoiterClock, disconnected_mask
from masc.coverage.phasing import best_phasing, desynchronised_plans, phase_window, tree_edges

R_N = 95.5 * 1.15
PRM = DeployParams(v=10.0, r_turn=95.5 * 1.1, loiter_radius=R_N, check_range=374.0, dt=0.5)


def loiter_distances(d: float, delta: float) -> np.ndarray:
    """Distances over one loiter period of two UAVs on stations ``d`` apart with clocks ``delta`` apart."""
    a = LoiterClock(0.0, PRM.v / R_N, R_N)
    b = LoiterClock(delta, PRM.v / R_N, R_N)
    t = np.linspace(0.0, 2 * np.pi * R_N / PRM.v, 400)
    pa = a.point(np.zeros(2), t)
    pb = b.point(np.array([d, 0.0]), t)
    return np.asarray(np.hypot(*(pa - pb).T))


@given(st.floats(100.0, 373.0))
def test_the_phase_window_is_the_largest_clock_difference_that_keeps_the_link(d: float) -> None:
    w = float(phase_window(d, PRM.check_range, R_N))
    assert loiter_distances(d, w).max() <= PRM.check_range + 1e-6
    assert loiter_distances(d, w + 0.05).max() > PRM.check_range - 1e-6 or w >= np.pi - 0.05


def test_a_link_longer_than_the_range_has_no_window() -> None:
    assert float(phase_window(380.0, PRM.check_range, R_N)) < 0
    assert float(phase_window(PRM.check_range, PRM.check_range, R_N)) == 0.0


def test_tree_edges_span_the_stations_parents_first() -> None:
    s = np.array([[0.0, 0.0], [300.0, 0.0], [600.0, 0.0], [300.0, 300.0], [900.0, 50.0]])
    edges = tree_edges(s)
    assert len(edges) == len(s) - 1
    seen = {0}
    for p, k in edges:
        assert p in seen and k not in seen
        seen.add(k)
    assert seen == set(range(len(s)))
    assert {tuple(sorted(e)) for e in edges} == {(0, 1), (1, 2), (1, 3), (2, 4)}


@settings(max_examples=40)
@given(st.integers(0, 10_000))
def test_the_tree_dp_finds_the_least_latest_arrival_of_all_clock_choices(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n, c = 4, 5
    times = rng.uniform(10.0, 80.0, (n, c))
    times[rng.random((n, c)) < 0.2] = np.inf
    clocks = rng.uniform(-np.pi, np.pi, (n, c))
    edges = [(0, 1), (0, 2), (2, 3)]
    windows = {e: float(rng.uniform(0.2, 2.0)) for e in edges}
    worst, pick = best_phasing(times, clocks, edges, windows)
    brute = np.inf
    for combo in product(range(c), repeat=n):
        if all(abs(float(wrap_pi(clocks[p][combo[p]] - clocks[k][combo[k]]))) <= windows[(p, k)] for p, k in edges):
            brute = min(brute, max(times[j][combo[j]] for j in range(n)))
    assert worst == brute
    if np.isfinite(worst):
        assert max(times[j][pick[j]] for j in range(n)) == worst
        for p, k in edges:
            assert abs(float(wrap_pi(clocks[p][pick[p]] - clocks[k][pick[k]]))) <= windows[(p, k)] + 1e-9


def on_station(stations: np.ndarray, psi0: dict[int, float], t: float) -> dict[int, tuple[np.ndarray, float]]:
    poses = {}
    for i, s in enumerate(stations):
        clock = LoiterClock(psi0[i], PRM.v / R_N, R_N)
        poses[i] = (clock.point(s, t), float(clock.yaw(t)))
    return poses


def test_survivors_that_keep_their_stations_and_clocks_fly_no_leg() -> None:
    stations = np.array([[200.0, 200.0], [500.0, 200.0], [800.0, 250.0]])
    psi0 = {0: 0.3, 1: 0.5, 2: 0.1}  # already out of phase, within the links' slack
    poses = on_station(stations, psi0, 100.0)
    plans = desynchronised_plans(poses, psi0, [stations], 100.0, PRM, clocks=12)
    assert plans
    stay = plans[0]
    assert all(tr.t_end == 100.0 for tr in stay.tracks.values())
    assert {i: tr.clock.psi0 for i, tr in stay.tracks.items()} == psi0


def test_out_of_phase_arrivals_keep_the_tree_links_in_every_phase() -> None:
    start = np.array([[200.0, 200.0], [480.0, 260.0], [760.0, 200.0], [480.0, 560.0]])
    target = np.array([[260.0, 320.0], [500.0, 380.0], [740.0, 320.0], [500.0, 640.0]])
    poses = on_station(start, dict.fromkeys(range(4), 0.0), 0.0)
    plans = desynchronised_plans(poses, dict.fromkeys(range(4), 0.0), [target], 0.0, PRM, clocks=24, keep=2)
    assert plans
    for plan in plans:
        assert all(tr.on_time for tr in plan.tracks.values())
        last = max(tr.t_end for tr in plan.tracks.values())
        times = last + np.arange(0.0, 2 * np.pi * R_N / PRM.v, PRM.dt)
        xy = np.stack([plan.tracks[i].pose(times)[0] for i in sorted(plan.tracks)])
        assert not disconnected_mask(xy[None], PRM.check_range).any()
