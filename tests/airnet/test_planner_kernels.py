"""The coverage planner's fast kernels give exactly what their plain definitions give.

The compiled connectivity check (:mod:`masc.coverage._connectivity_jit`) against the numpy reference, and the
all-offsets-at-once phase coverage against the definition, one offset at a time: bit for bit, so the planned
deployments (and every coverage figure) do not depend on which one ran.
"""

from __future__ import annotations

import numpy as np
import pytest

from masc.coverage.deploy import disconnected_mask, disconnected_mask_numpy
from masc.coverage.stations import phase_coverage


def _phase_coverage_definition(
    stations: np.ndarray, grid: np.ndarray, radius: float, offsets: np.ndarray, soft: float | None
) -> float:
    """Mean over offsets o_k of the covered share of the grid by disks (s_i + o_k, radius); logistic if soft."""
    total = 0.0
    for o in offsets:
        c = stations + o
        d = np.sqrt(((grid[:, None, :] - c[None, :, :]) ** 2).sum(axis=2).min(axis=1))
        if soft is None:
            total += float((d <= radius).mean())
        else:
            with np.errstate(over="ignore"):
                total += float((1 / (1 + np.exp((d - radius) / soft))).mean())
    return total / len(offsets)


@pytest.mark.parametrize("soft", [None, 8.0])
def test_phase_coverage_is_the_per_offset_definition(soft: float | None) -> None:
    rng = np.random.default_rng(5)
    for _ in range(300):
        n, m, k = (int(v) for v in rng.integers(1, [9, 1500, 9]))
        stations = rng.uniform(-100, 1100, (n, 2))
        grid = rng.uniform(0, 1000, (m, 2))
        offsets = rng.uniform(-110, 110, (k, 2))
        got = phase_coverage(stations, grid, 380.0, offsets, soft)
        assert got == pytest.approx(_phase_coverage_definition(stations, grid, 380.0, offsets, soft), abs=1e-12)


def test_phase_coverage_counts_a_known_case() -> None:
    grid = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0], [30.0, 0.0]])
    offsets = np.array([[0.0, 0.0], [20.0, 0.0]])
    # a disk of radius 5 at x = 0 covers 1 of 4 points unshifted and 1 of 4 (x = 20) shifted
    assert phase_coverage(np.array([[0.0, 0.0]]), grid, 5.0, offsets) == 0.25


def test_compiled_connectivity_equals_the_numpy_reference() -> None:
    rng = np.random.default_rng(11)
    for n in (1, 2, 3, 6, 9):
        # clusters of every spread: connected, split and on the edge of the range
        centre = rng.uniform(0, 1000, (40, 1, 1, 2))
        xy = centre + rng.normal(0, 1, (40, n, 60, 2)) * rng.uniform(50, 600, (40, 1, 1, 1))
        assert np.array_equal(disconnected_mask(xy, 370.0), disconnected_mask_numpy(xy, 370.0))


def test_a_chain_is_connected_until_one_link_is_too_long() -> None:
    xs = np.array([0.0, 300.0, 600.0, 900.0])
    xy = np.zeros((1, 4, 2, 2))
    xy[0, :, 0, 0] = xs
    xy[0, :, 1, 0] = xs * np.array([1.0, 1.0, 1.0, 1.1])  # the last link grows to 390 m
    assert disconnected_mask(xy, 370.0).tolist() == [[False, True]]
