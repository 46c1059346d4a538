"""Nominal fixed-wing run from the default start: the planned station set, coverage and connectivity."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from masc.coverage.runner import CoverageResult, simulate
from masc.coverage.stations import assign, contract_to_reach, mst_longest, phase_coverage
from masc.coverage.toolbox import TOOLBOX
from masc.coverage.voronoi import coverage_grid


@pytest.fixture(scope="module")
def nominal() -> CoverageResult:
    sc = TOOLBOX.load_default().model_copy(update={"seed": 0, "grid_cell_m": 20.0})
    return simulate(sc)


def test_planned_stations_are_connected_and_cover_in_every_phase(nominal: CoverageResult) -> None:
    stations = nominal.station[-1]
    assert mst_longest(stations) <= 370.0 + 1e-6  # link range 380 m minus the 10 m margin
    grid = coverage_grid(Polygon([(0, 0), (1000, 0), (1000, 1000), (0, 1000)]), 10.0)
    ang = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    offsets = 110.0 * np.column_stack([np.cos(ang), np.sin(ang)])  # the loiter radius 1.15 v / omega
    assert phase_coverage(stations, grid, 380.0, offsets) >= 0.992


def test_nominal_run_covers_992_percent_once_in_phase(nominal: CoverageResult) -> None:
    m = nominal.metrics
    assert m["mean_coverage_300_600"] >= 0.992
    # 67 s: the plan keeps the UAVs apart (60.5 s when two of them passed within 4.2 m on the way out)
    assert m["t95_held_s"] is not None and m["t95_held_s"] <= 70.0
    assert m["separation_violations"] == 0 and m["min_separation_m"] >= 20.0
    late = nominal.t >= 300.0
    assert nominal.connected[late].all()  # the phase-synchronised loiter keeps the station links
    assert m["envelope_violations"] == 0


def test_nominal_run_is_connected_at_every_step(nominal: CoverageResult) -> None:
    # the planned deployment keeps the cluster connected during the transit as well
    assert nominal.metrics["connected_fraction"] == 1.0
    assert nominal.metrics["max_bottleneck_link_m"] <= 380.0


def test_fixed_wing_loiter_respects_the_turn_rate(nominal: CoverageResult) -> None:
    res = nominal
    assert res.metrics["envelope_violations"] == 0
    yaw_rate = np.abs(np.angle(np.exp(1j * np.diff(res.psi, axis=0)))) / np.diff(res.t)[:, None]
    assert yaw_rate.max() <= np.radians(6.0) * 1.001
    # loitering UAVs circle their stations at a radius no tighter than the turn radius v / omega = 95.5 m
    d = np.hypot(*(res.pos[-60:] - res.station[-60:]).transpose(2, 0, 1))  # (60, n) over the last 30 s
    settled = d.std(axis=0) < 5.0
    assert settled.sum() >= 4
    assert (d[:, settled] > 95.5 * 0.99).all()
    # they fly at the seed's 10 m/s: 10 m per second of track
    step = np.hypot(*np.diff(res.pos, axis=0).transpose(2, 0, 1)) / np.diff(res.t)[:, None]
    assert np.allclose(step, 10.0, atol=0.05)


@settings(max_examples=20, deadline=None)
@given(st.permutations(list(range(6))), st.integers(0, 1000))
def test_assignment_recovers_a_permutation(perm: list[int], seed: int) -> None:
    pts = np.random.default_rng(seed).uniform(0, 1000, (6, 2))
    got = assign(pts, pts[perm])
    assert np.allclose(pts[perm][got], pts)


def test_survivors_replan_is_connected_after_two_failures(nominal: CoverageResult) -> None:
    from dataclasses import replace

    from masc.coverage.agent import CoverageParams
    from masc.coverage.plan import replan_survivors

    area = Polygon([(0, 0), (1000, 0), (1000, 1000), (0, 1000)])
    p = CoverageParams(area, 380.0, 380.0, 10.0, 10.0, np.radians(6.0), 95.5, 0.5, 20.0, 0.25)
    p = replace(p, replan_whole=True)
    current = {i: nominal.station[-1][i] for i in range(2, 6)}  # UAVs 0 and 1 failed
    new = replan_survivors(p, current)
    assert sorted(new) == [2, 3, 4, 5]
    assert mst_longest(np.array(list(new.values()))) <= 370.0 + 1e-6
    grid = coverage_grid(area, 25.0)
    ang = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    offsets = 110.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    # the survivors' current stations lost their relays; pulled together until connected they cover less
    old = contract_to_reach(np.array(list(current.values())), 370.0)
    assert phase_coverage(np.array(list(new.values())), grid, 380.0, offsets) > (
        phase_coverage(old, grid, 380.0, offsets) + 0.01
    )
