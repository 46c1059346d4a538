"""The safety monitor reading a whole recorded track at once gives exactly what step-by-step recording gives."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from masc.runtime.geofence import Geofence
from masc.runtime.monitor import MAX_EVENTS, SafetyMonitor

FENCE = Geofence(box(0, 0, 400, 400))


def _track(seed: int, steps: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """A crowded random walk in and around the fence: losses of separation and fence exits both happen."""
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.1, 1.0, steps))
    p = np.cumsum(rng.normal(0.0, 8.0, (steps, n, 3)), axis=0) + rng.uniform(100, 300, (1, n, 3))
    p[:, 0, 0] += np.linspace(0.0, 600.0, steps)  # the first UAV leaves the fence
    return t, p


def _fields(m: SafetyMonitor) -> tuple:
    return (m.min_separation_m, m.separation_violations, m.geofence_violations, m.geofence_violation_s, m.events)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), steps=st.integers(1, 300), n=st.integers(1, 6), fenced=st.booleans())
def test_track_equals_step_by_step(seed: int, steps: int, n: int, fenced: bool) -> None:
    t, p = _track(seed, steps, n)
    one, whole = SafetyMonitor(40.0, FENCE if fenced else None), SafetyMonitor(40.0, FENCE if fenced else None)
    for k in range(steps):
        one.record(float(t[k]), p[k])
    whole.record_track(t, p)
    assert _fields(one) == _fields(whole)
    assert one.metrics() == whole.metrics()


def test_given_distances_are_used_and_checked() -> None:
    t, p = _track(3, 200, 4)
    i, j = np.triu_indices(4, 1)
    d = np.linalg.norm(p[:, i] - p[:, j], axis=2)
    one, whole = SafetyMonitor(60.0, FENCE), SafetyMonitor(60.0, FENCE)
    for k in range(len(t)):
        one.record(float(t[k]), p[k])
    whole.record_track(t, p, distances=d)
    assert _fields(one) == _fields(whole) and one.separation_violations > 0 and one.geofence_violations > 0
    with pytest.raises(ValueError, match="distances must be"):
        SafetyMonitor(60.0).record_track(t, p, distances=d[:, :2])


def test_a_track_after_steps_continues_the_count_and_keeps_the_event_cap() -> None:
    t, p = _track(11, 3000, 6)
    one, mixed = SafetyMonitor(500.0, FENCE), SafetyMonitor(500.0, FENCE)
    for k in range(len(t)):
        one.record(float(t[k]), p[k])
    for k in range(10):
        mixed.record(float(t[k]), p[k])
    mixed.record_track(t[10:], p[10:])
    assert len(one.events) == MAX_EVENTS
    assert _fields(one) == _fields(mixed)


def test_alive_masks_are_honoured() -> None:
    t, p = _track(5, 120, 4)
    alive = np.ones((120, 4), dtype=bool)
    alive[60:, 1] = False
    one, whole = SafetyMonitor(80.0, FENCE), SafetyMonitor(80.0, FENCE)
    for k in range(120):
        one.record(float(t[k]), p[k], alive[k])
    whole.record_track(t, p, alive=alive)
    assert _fields(one) == _fields(whole)
