"""Explicit random generators.

All randomness flows from a :class:`numpy.random.Generator` built from a scenario's seed, so that a run is
reproducible from its scenario and seed. Independent streams (one per agent, one for the network, one for the
wind) are spawned from one :class:`numpy.random.SeedSequence`, so adding a consumer does not shift the others.
"""

from __future__ import annotations

import numpy as np

Generator = np.random.Generator


def make_rng(seed: int | np.random.SeedSequence) -> Generator:
    """A PCG64 generator for ``seed``."""
    if isinstance(seed, np.random.SeedSequence):
        return np.random.Generator(np.random.PCG64(seed))
    if not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return np.random.Generator(np.random.PCG64(int(seed)))


def streams(seed: int, names: list[str] | tuple[str, ...]) -> dict[str, Generator]:
    """Named independent generators derived from one seed.

    The i-th name always gets the i-th child of ``SeedSequence(seed)``; keep the order of names stable.
    """
    children = np.random.SeedSequence(int(seed)).spawn(len(names))
    return {name: make_rng(child) for name, child in zip(names, children, strict=True)}
