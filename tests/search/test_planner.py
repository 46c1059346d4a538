"""Lanes and line following."""

from __future__ import annotations

import numpy as np

from masc.search.grid import SearchGrid
from masc.search.planner import lane_width_cells, line_follow_yaw, make_segments


def test_lanes_cover_every_free_cell_once_within_the_footprint() -> None:
    g = SearchGrid([(0, 0), (2000, 0), (2000, 2000), (0, 2000)], cell_m=25)
    segs = make_segments(g, 150.0)
    assert len(segs) == 14
    cells = np.concatenate([s.cells for s in segs])
    assert cells.size == g.n_free and np.unique(cells).size == g.n_free
    for s in segs:
        cx = g.centres.reshape(-1, 2)[s.cells, 0]
        assert np.abs(cx - s.x).max() <= 75 - 10 + 1e-9
    assert lane_width_cells(150, 25) == 6


def test_segments_split_at_no_fly_zones() -> None:
    nf = [(900, 800), (1200, 800), (1200, 1100), (900, 1100)]
    g = SearchGrid([(0, 0), (2000, 0), (2000, 2000), (0, 2000)], no_fly=[nf], cell_m=25)
    segs = make_segments(g, 150.0)
    assert len(segs) > 14
    for s in segs:
        ys = np.linspace(s.y_lo, s.y_hi, 200)
        assert not g.in_no_fly(np.column_stack([np.full_like(ys, s.x), ys])).any()


def test_line_follow_turns_toward_the_line() -> None:
    # line x = 0 flown north; a UAV west of it steers east (positive yaw), east of it steers west
    assert line_follow_yaw(-50, 0, 0, 0, 0.0) > 0
    assert line_follow_yaw(50, 0, 0, 0, 0.0) < 0
    assert np.isclose(line_follow_yaw(0, 0, 0, 0, 0.0), 0.0)
