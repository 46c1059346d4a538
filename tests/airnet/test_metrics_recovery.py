"""Recovery after a failure is a settling time: back at the level and held until the next failure."""

from __future__ import annotations

import numpy as np

from masc.coverage.metrics import lowest_after, recovery_time

T = np.arange(0.0, 100.0, 1.0)


def curve(points: list[tuple[float, float]]) -> np.ndarray:
    xs, ys = zip(*points, strict=True)
    return np.interp(T, xs, ys)


def test_a_dip_that_never_happens_is_zero() -> None:
    assert recovery_time(T, np.full(len(T), 0.99), 20.0) == 0.0


def test_back_and_held_is_the_settling_time() -> None:
    cov = curve([(0, 1.0), (20, 1.0), (21, 0.8), (50, 0.8), (60, 0.97), (99, 0.97)])
    back = recovery_time(T, cov, 20.0)
    assert back is not None
    assert 38.0 <= back <= 40.0  # 0.95 is crossed between t = 58 and 59 s
    assert lowest_after(T, cov, 20.0) == 0.8


def test_a_first_return_followed_by_a_new_dip_is_not_a_recovery() -> None:
    # still above the level just after the failure, then the survivors leave their stations: a dip
    cov = curve([(0, 1.0), (25, 0.99), (40, 0.7), (70, 0.96), (99, 0.96)])
    back = recovery_time(T, cov, 20.0)
    assert back is not None and back > 45.0


def test_still_below_at_the_next_failure_is_none() -> None:
    cov = curve([(0, 1.0), (20, 0.8), (99, 0.99)])  # crosses 0.95 at about t = 89 s
    assert recovery_time(T, cov, 20.0, until=60.0) is None
    assert recovery_time(T, cov, 20.0) is not None
