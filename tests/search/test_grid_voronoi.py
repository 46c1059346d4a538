"""Grid, footprint, line of sight, geodesic Voronoi cells in non-convex regions."""

from __future__ import annotations

import numpy as np
import pytest

from masc.search.grid import SearchGrid
from masc.search.voronoi import GeodesicGraph, centroid_goal, max_uncertainty_goal

L_SHAPE = [(0, 0), (2000, 0), (2000, 1000), (1000, 1000), (1000, 2000), (0, 2000)]


def test_footprint_is_a_150m_square_of_36_cells() -> None:
    g = SearchGrid([(0, 0), (1000, 0), (1000, 1000), (0, 1000)], cell_m=25)
    win, seen = g.footprint(500.0, 500.0, 100.0, 0.0, 150.0)
    assert seen.sum() == 36
    rs, cs = win.slices
    xs, ys = g.xs[cs], g.ys[rs]
    inside = (np.abs(xs[None, :] - 500) <= 75) & (np.abs(ys[:, None] - 500) <= 75)
    assert np.array_equal(seen, inside)
    _, seen45 = g.footprint(500.0, 500.0, 100.0, np.pi / 4, 150.0)
    assert 28 <= seen45.sum() <= 44  # rotated with the yaw, same area


def test_building_hides_the_ground_behind_it() -> None:
    wall = [(540, 400), (560, 400), (560, 600), (540, 600)]
    g = SearchGrid([(0, 0), (1000, 0), (1000, 1000), (0, 1000)], buildings=[(wall, 80.0)], cell_m=20)
    win, seen = g.footprint(500.0, 500.0, 100.0, 0.0, 200.0)
    rs, cs = win.slices
    xs = g.xs[cs]
    # a ray from (500, 500, 100) to ground at x = 590 crosses x = 550 at height 100 * (1 - 50/90) = 44 m < 80 m
    assert not seen[:, np.flatnonzero(np.isclose(xs, 590))].any()
    assert seen[:, np.flatnonzero(np.isclose(xs, 450))].any()
    assert not g.free[g.cell_of(550, 500)]
    g_open = SearchGrid([(0, 0), (1000, 0), (1000, 1000), (0, 1000)], cell_m=20)
    _, seen_free = g_open.footprint(500.0, 500.0, 100.0, 0.0, 200.0)
    assert seen_free[:, np.flatnonzero(np.isclose(xs, 590))].sum() >= 9 and seen.sum() < seen_free.sum()


def test_l_shape_voronoi_partitions_free_cells_and_never_crosses_the_notch() -> None:
    g = SearchGrid(L_SHAPE, cell_m=50)
    graph = GeodesicGraph(g.free, g.cell_m)
    # UAV 0 in the north arm, UAV 1 in the east arm, equally far from the notch corner
    sources = [g.cell_of(500, 1800), g.cell_of(1800, 500)]
    label, dist, _ = graph.voronoi(sources)
    assert ((label >= 0) == g.free).all()  # a partition of the free cells
    assert set(np.unique(label[g.free]).tolist()) == {0, 1}
    # geodesic, not straight-line: the north-east quadrant is not free, distances go round the corner
    r, c = g.cell_of(1800, 1800)
    assert label[r, c] == -1
    # every cell of each Voronoi cell is connected to its UAV inside the cell (no jumps across walls)
    from scipy import ndimage

    for i in (0, 1):
        lab, n = ndimage.label(label == i)
        assert n == 1
    # a cell near the notch tip: its geodesic distance exceeds the straight line when the line crosses the notch
    r, c = g.cell_of(975, 1025)
    assert dist[r, c] >= np.hypot(975 - 500, 1025 - 1800) - 75


def test_voronoi_geodesic_distance_goes_round_a_wall() -> None:
    wall = [(480, 0), (520, 0), (520, 900), (480, 900)]
    g = SearchGrid([(0, 0), (1000, 0), (1000, 1000), (0, 1000)], holes=[], no_fly=[wall], cell_m=20)
    graph = GeodesicGraph(g.free, g.cell_m)
    label, dist, _ = graph.voronoi([g.cell_of(300, 100), g.cell_of(900, 900)])
    r, c = g.cell_of(700, 100)  # straight-line closer to UAV 0, but the wall is in between
    assert label[r, c] == 1
    assert dist[r, c] > 700


def test_goal_rules() -> None:
    xs = np.arange(4) * 10.0 + 5
    ys = np.arange(3) * 10.0 + 5
    own = np.ones((3, 4), dtype=bool)
    own[:, 0] = False
    eta = np.ones((3, 4))
    eta[2, 3] = 5.0
    assert centroid_goal(own, eta, xs, ys) is not None
    r, c = centroid_goal(own, eta, xs, ys)  # type: ignore[misc]
    assert own[r, c]
    assert max_uncertainty_goal(own, eta, np.zeros((3, 4))) == (2, 3)
    assert centroid_goal(np.zeros((3, 4), dtype=bool), eta, xs, ys) is None


def test_empty_region_rejected() -> None:
    with pytest.raises(ValueError):
        SearchGrid([(0, 0), (10, 0), (10, 10), (0, 10)], no_fly=[[(-5, -5), (20, -5), (20, 20), (-5, 20)]], cell_m=25)
