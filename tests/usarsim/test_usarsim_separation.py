"""Separation of a flown USARSim mission: tracks sampled at their own times, counted on one grid."""

from __future__ import annotations

import numpy as np

from masc.bridges.usarsim.separation import common_grid, separation_metrics


def test_tracks_on_their_own_clocks_are_counted_on_one_grid() -> None:
    # UAV 0 flies East along y = 0 sampled every 0.3 s; UAV 1 flies West along y = 5 m sampled every 0.7 s,
    # starting 2 s late: they pass 5 m apart at t = 6 s, at x = 50 m
    t0 = np.arange(0.0, 12.0, 0.3)
    a = np.column_stack([10.0 * t0 - 10.0, np.zeros_like(t0), np.full_like(t0, 3.0)])
    t1 = np.arange(2.0, 12.0, 0.7)
    b = np.column_stack([110.0 - 10.0 * t1, np.full_like(t1, 5.0), np.full_like(t1, 3.0)])
    grid, pos, alive = common_grid([(t0, a), (t1, b)], step_s=0.5)
    assert not alive[grid < 2.0, 1].any() and alive[(grid >= 2.0) & (grid <= t1[-1]), 1].all()
    m, losses = separation_metrics([(t0, a), (t1, b)], radius_m=20.0, step_s=0.5)
    assert abs(m["min_separation_m"] - 5.0) < 1e-6
    # closer than 20 m while |20 t - 120| < sqrt(20^2 - 5^2) = 19.4 m: t in (5.03, 6.97): 5.5, 6 and 6.5 s
    assert m["separation_violations"] == 3 == len(losses)
    assert np.all(np.abs(losses[:, 1] - 50.0) < 20.0) and m["limit_violations"] == 3
    assert separation_metrics([(t0, a), (t1, b)], radius_m=4.0)[0]["separation_violations"] == 0
