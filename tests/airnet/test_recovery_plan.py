"""The recovery after a failure: one-mover repairs, and plans ranked by when coverage settles."""

from __future__ import annotations

import numpy as np
from shapely.geometry import box

from masc.coverage.agent import CoverageParams
from masc.coverage.deploy import DeployParams, planned_settle
from masc.coverage.plan import loiter_offsets, repair_sets
from masc.coverage.stations import mst_longest, phase_coverage
from masc.coverage.voronoi import coverage_grid

AREA = box(0.0, 0.0, 1000.0, 1000.0)
PARAMS = CoverageParams(AREA, 380.0, 380.0, 10.0, 10.0, np.radians(6.0), 95.5, 0.5, 20.0, 0.25)


def worst_phase(stations: np.ndarray) -> float:
    grid = coverage_grid(AREA, 30.0)
    offsets = loiter_offsets(PARAMS.loiter_radius * PARAMS.loiter_slack)
    return min(phase_coverage(stations, grid, PARAMS.coverage_radius, o[None, :]) for o in offsets)


def test_repairs_of_a_cut_move_one_survivor_and_join_the_group() -> None:
    # the centre UAV of a centre-plus-four-diagonals set failed: the four corners are 560 m apart
    current = {1: np.array([250.0, 250.0]), 2: np.array([750.0, 250.0]), 3: np.array([750.0, 750.0])}
    current[4] = np.array([250.0, 750.0])
    current[5] = np.array([500.0, 120.0])
    vacated = [np.array([500.0, 500.0])]
    assert mst_longest(np.array(list(current.values()))) > PARAMS.reach
    sets = repair_sets(PARAMS, current, vacated)
    assert sets
    worst = []
    for s in sets:
        moved = [i for i in current if not np.allclose(s[i], current[i])]
        assert len(moved) == 1
        stations = np.array([s[i] for i in sorted(s)])
        assert mst_longest(stations) <= PARAMS.reach + 1e-9
        worst.append(worst_phase(stations))
    assert worst == sorted(worst, reverse=True)
    # UAV 5 (nearest the gap) taking the vacated station is among the repairs
    assert any(np.allclose(s[5], vacated[0]) for s in sets)


def test_settling_is_when_the_planned_coverage_holds() -> None:
    grid = coverage_grid(AREA, 50.0)
    prm = DeployParams(10.0, 105.0, 109.8, 374.0, 1.0, grid=grid, coverage_radius=380.0, objective="settle")
    times = np.arange(0.0, 60.0, 1.0)
    full = np.array([[250.0, 250.0], [750.0, 250.0], [750.0, 750.0], [250.0, 750.0], [500.0, 500.0]])
    xy = np.repeat(full[:, None, :], len(times), axis=1)  # (5, K, 2): everybody on station
    assert planned_settle(xy, times, prm)[0] == 0.0
    away = xy.copy()
    away[4, 10:30] = [500.0, 2000.0]  # the centre UAV leaves for 20 s: the corners alone miss the middle
    away[0, 10:30] = [-2000.0, -2000.0]
    settle, shortfall = planned_settle(away, times, prm)
    assert settle == 30.0
    assert shortfall > 0.0
    never = xy.copy()
    never[0, 40:] = [-2000.0, -2000.0]  # still away at the end: never settles
    assert planned_settle(never, times, prm)[0] is None
