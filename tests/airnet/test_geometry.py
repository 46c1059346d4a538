"""Voronoi partition, minimax centre and the link-preserving step."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from masc.comms.network import is_connected
from masc.core.geometry import pairwise_distances
from masc.coverage.connectivity import constrained_step, rng_keep
from masc.coverage.voronoi import all_cells, coverage_grid, covered_fraction, minimax_centre, smallest_enclosing_circle

SQUARE = Polygon([(0, 0), (1000, 0), (1000, 1000), (0, 1000)])
L_SHAPE = Polygon([(0, 0), (1000, 0), (1000, 400), (400, 400), (400, 1000), (0, 1000)])

points = st.lists(st.tuples(st.floats(5, 995), st.floats(5, 995)), min_size=2, max_size=7, unique=True)


@settings(max_examples=25, deadline=None)
@given(points, st.sampled_from([SQUARE, L_SHAPE]))
def test_voronoi_cells_partition_the_area(pts: list[tuple[float, float]], area: Polygon) -> None:
    stations = np.asarray(pts)
    if pairwise_distances(stations)[np.triu_indices(len(pts), 1)].min() < 1e-3:
        return
    cells = all_cells(area, stations)
    assert abs(sum(c.area for c in cells) - area.area) < 1e-6 * area.area
    # every sample point of the area lies in exactly one cell: the one of its nearest station
    rng = np.random.default_rng(0)
    q = rng.uniform(0, 1000, (400, 2))
    q = q[shapely.covers(area, shapely.points(q))]
    owner = np.argmin(pairwise_distances(np.vstack([q, stations]))[: len(q), len(q) :], axis=1)
    inside = np.array([shapely.covers(c, shapely.points(q)) for c in cells])  # (cells, points)
    d = np.sort(pairwise_distances(np.vstack([q, stations]))[: len(q), len(q) :], axis=1)
    clear = d[:, 1] - d[:, 0] > 1e-6  # not on a bisector
    assert (inside.sum(axis=0)[clear] == 1).all()
    assert inside[owner[clear], np.flatnonzero(clear)].all()


def test_minimax_centre_of_a_rectangle_is_its_centre() -> None:
    c, r = minimax_centre(Polygon([(0, 0), (500, 0), (500, 300), (0, 300)]))
    assert np.allclose(c, [250, 150]) and abs(r - np.hypot(250, 150)) < 1e-9


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=1, max_size=12))
def test_smallest_enclosing_circle_encloses_and_touches(pts: list[tuple[float, float]]) -> None:
    p = np.asarray(pts)
    c, r = smallest_enclosing_circle(p)
    d = np.hypot(*(p - c).T)
    assert d.max() <= r + 1e-6
    assert len(p) == 1 or np.isclose(d.max(), r, atol=1e-6)


def test_coverage_grid_counts_disks() -> None:
    grid = coverage_grid(SQUARE, 10.0)
    assert len(grid) == 10000
    assert covered_fraction(grid, np.array([[500.0, 500.0]]), 2000.0) == 1.0
    frac = covered_fraction(grid, np.array([[500.0, 500.0]]), 300.0)
    assert abs(frac - np.pi * 300**2 / 1e6) < 0.01


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000), st.integers(3, 8))
def test_link_preserving_steps_keep_the_graph_connected(seed: int, n: int) -> None:
    """Random connected start, random wanted moves: after each synchronous step the graph is connected."""
    rng = np.random.default_rng(seed)
    reach = 100.0
    pos = np.cumsum(rng.uniform(-60, 60, (n, 2)), axis=0)  # a random walk: consecutive points linked
    adj = pairwise_distances(pos) <= reach
    if not is_connected(adj):
        return
    for _ in range(15):
        heard = {i: frozenset(np.flatnonzero(adj[i] & (np.arange(n) != i)).tolist()) for i in range(n)}
        new = pos.copy()
        for i in range(n):
            neigh = {j: pos[j] for j in heard[i]}
            kept = rng_keep(i, pos[i], neigh, heard, reach)
            desired = pos[i] + rng.uniform(-80, 80, 2)
            new[i] = constrained_step(pos[i], desired, np.array([pos[j] for j in kept]).reshape(-1, 2), reach)
        pos = new
        adj = pairwise_distances(pos) <= reach
        assert is_connected(adj)
