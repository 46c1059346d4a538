"""The air-net keeps its UAVs apart: starts a safety radius apart, deployment plans ranked against lost
separation like a cut group (:func:`masc.coverage.deploy.conflict_mask`)."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from masc.core.rng import streams
from masc.coverage.deploy import conflict_mask, conflict_mask_numpy
from masc.coverage.runner import start_positions
from masc.coverage.toolbox import TOOLBOX


def _pair(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """One candidate set of two tracks (K, 2) each -> (1, 2, K, 2)."""
    return np.stack([a, b])[None]


def test_a_crossing_pair_loses_separation_where_it_comes_close() -> None:
    t = np.arange(0.0, 40.0, 0.5)
    a = np.column_stack([10.0 * t - 200.0, np.zeros_like(t)])  # East along y = 0
    b = np.column_stack([np.zeros_like(t), 200.0 - 10.0 * t])  # South along x = 0, both there at t = 20 s
    mask = conflict_mask(_pair(a, b), 26.0)[0]
    close = np.hypot(*(a - b).T) < 26.0 - 0.5
    assert mask.any() and np.array_equal(mask, close)


def test_a_pair_launched_close_may_part_but_not_close_in() -> None:
    t = np.arange(0.0, 30.0, 0.5)
    a = np.column_stack([np.zeros_like(t), 10.0 * t])
    parting = np.column_stack([15.0 + 0.5 * t, 10.0 * t])  # 15 m apart at launch, opening up
    assert not conflict_mask(_pair(a, parting), 26.0).any()
    closing = np.column_stack([15.0 - 0.4 * t, 10.0 * t])  # 15 m apart at launch, closing in
    assert conflict_mask(_pair(a, closing), 26.0)[0, 5:].all()


def test_no_separation_checks_nothing() -> None:
    xy = np.zeros((3, 4, 10, 2))
    assert not conflict_mask(xy, 0.0).any()


def test_compiled_conflicts_equal_the_numpy_reference() -> None:
    rng = np.random.default_rng(3)
    for n in (2, 3, 6):
        start = rng.uniform(0, 200, (30, n, 1, 2))
        xy = start + np.cumsum(rng.normal(0, 4, (30, n, 120, 2)), axis=2)
        assert np.array_equal(conflict_mask(xy, 26.0), conflict_mask_numpy(xy, 26.0))


def test_random_starts_are_a_safety_radius_apart() -> None:
    sc = TOOLBOX.load_default()
    for seed in range(40):
        pos, _ = start_positions(sc.model_copy(update={"seed": seed}), streams(seed, ["start"])["start"])
        d = np.hypot(*(pos[:, None] - pos[None]).transpose(2, 0, 1))
        assert d[np.triu_indices(len(pos), 1)].min() >= sc.safety.radius_m


def test_a_start_box_too_small_for_the_team_is_refused_by_name() -> None:
    data = TOOLBOX.load_default().model_dump()
    data.update(n_uavs=40, start={"width_m": 100.0})
    with pytest.raises(ValidationError, match=r"start\.width_m: 100 m is too small for 40 UAVs 20 m apart"):
        type(TOOLBOX.load_default()).model_validate(data)


def test_a_uav_that_cannot_be_placed_apart_is_an_error_naming_the_box() -> None:
    from masc.coverage.runner import START_DRAWS, _spread_apart

    calls = []

    def same_spot() -> np.ndarray:
        calls.append(1)
        return np.zeros(2)

    with pytest.raises(ValueError, match=r"start\.width_m: 2 UAVs do not fit 20 m apart"):
        _spread_apart(np.zeros((2, 2)), same_spot, 20.0)
    assert len(calls) == START_DRAWS
    # a draw that lands apart on the last try is kept
    tries = iter([np.zeros(2)] * (START_DRAWS - 1) + [np.array([30.0, 0.0])])
    out = _spread_apart(np.zeros((2, 2)), lambda: next(tries), 20.0)
    assert out[1].tolist() == [30.0, 0.0]
