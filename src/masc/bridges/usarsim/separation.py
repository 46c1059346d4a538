"""Separation in a flown USARSim mission: every UAV's track on one time grid, counted by the safety monitor.

Each controller samples its own robot at its own sensor times, so the tracks are put on one grid first:
``t_k = k step_s`` over the mission, each UAV's position linearly interpolated between its own samples and
counted only inside the span it was flying (from its first to its last sample). The simulator's ground truth
is used where the run has it (the in-process simulator), else the controller's pose. The monitor
(:class:`masc.runtime.monitor.SafetyMonitor`) then gives the figures every run reports. The schedules carry
no operations area, so there is no geofence here: ``geofence_violation_s`` counts nothing.

The control program flies the seed's schedules as given; no safety layer changes its DRIVE commands (the
AirRobot is a rotorcraft, which the fixed-wing guard of :mod:`masc.runtime.safety` does not model).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from masc.runtime.monitor import SafetyMonitor, add_to_metrics

GRID_STEP_S = 0.5


def common_grid(
    tracks: Sequence[tuple[np.ndarray, np.ndarray]], step_s: float = GRID_STEP_S
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times (T,), positions (T, n, 3) and flying masks (T, n) of ``tracks`` ((t (N,), xyz (N, 3)) each)."""
    spans = [(float(t[0]), float(t[-1])) for t, _ in tracks if t.size]
    end = max((b for _, b in spans), default=0.0)
    grid = np.arange(0.0, end + 0.5 * step_s, step_s) if spans else np.zeros(0)
    n = len(tracks)
    pos = np.zeros((grid.size, n, 3))
    alive = np.zeros((grid.size, n), dtype=bool)
    for i, (t, xyz) in enumerate(tracks):
        if not t.size:
            continue
        for ax in range(3):
            pos[:, i, ax] = np.interp(grid, t, xyz[:, ax])
        alive[:, i] = (grid >= t[0]) & (grid <= t[-1])
    return grid, pos, alive


def separation_metrics(
    tracks: Sequence[tuple[np.ndarray, np.ndarray]], radius_m: float, step_s: float = GRID_STEP_S
) -> tuple[dict[str, Any], np.ndarray]:
    """The safety figures (``min_separation_m``, ``separation_violations``, ...) and the losses (L, 3) rows
    (t, x, y) of the tracks, pairs closer than ``radius_m`` counted per grid step."""
    grid, pos, alive = common_grid(tracks, step_s)
    monitor = SafetyMonitor(radius_m)
    if grid.size:
        monitor.record_track(grid, pos, alive=alive)
    out: dict[str, Any] = {}
    add_to_metrics(out, monitor)
    return out, np.asarray(monitor.events, dtype=float).reshape(-1, 3)
