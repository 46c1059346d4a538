"""Invariants of converged CBBA over random instances and graphs (full, ring, line, star, random geometric)."""

from __future__ import annotations

import numpy as np
from helpers import graph, mit_instance
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.tasking import CbbaOptions, MitScore, graph_components, run_cbba
from masc.tasking.bundle import bundle_add

GRAPHS = ("full", "ring", "line", "star", "rgg")


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 6),
    m=st.integers(1, 10),
    depth=st.integers(1, 3),
    seed=st.integers(0, 10_000),
    kind=st.sampled_from(GRAPHS),
    spread=st.sampled_from([100.0, 1500.0]),
    mode=st.sampled_from(["default", "mit"]),
)
def test_converged_cbba_invariants(n: int, m: int, depth: int, seed: int, kind: str, spread: float, mode: str) -> None:
    prob = mit_instance(n, m, seed, depth, spread)
    adj = graph(kind, n, seed)
    res = run_cbba(prob, MitScore(), adj, options=CbbaOptions(mode=mode))
    assert res.converged and res.stopped
    z, y = res.winners, res.winner_bids
    # every agent agrees on winners and bids
    assert (z == z[0]).all() and (y == y[0]).all()
    owner = -np.ones(m, dtype=int)
    for i, plan in enumerate(res.plans):
        assert len(plan.bundle) <= depth
        assert sorted(plan.bundle) == sorted(plan.path)
        for j in plan.path:
            assert owner[j] == -1, "a task with two winners"
            owner[j] = i
            assert prob.compat[i, j]
        # bids never increase along the bundle (diminishing gains)
        assert all(a >= b - 1e-9 for a, b in zip(plan.bundle_bids, plan.bundle_bids[1:], strict=False))
        # recomputed time windows hold
        prev_end, prev = prob.avail[i], None
        for j, t in zip(plan.path, plan.times, strict=True):
            d = prob.dist_at[i, j] if prev is None else prob.dist_tt[prev, j]
            assert t >= prob.start[j] - 1e-9 and t <= prob.end[j] + 1e-9
            assert t >= prev_end + d / prob.nom_vel[i] - 1e-9
            prev_end, prev = t + prob.duration[j], j
        # no agent can still add a task
        trial = plan.copy()
        assert not bundle_add(prob, MitScore(), i, trial, z[i].copy(), y[i].copy())
    # winners match paths
    assert np.array_equal(z[0], owner)
    for j in np.flatnonzero(owner >= 0):
        i = owner[j]
        assert y[0, j] == res.plans[i].bundle_bids[res.plans[i].bundle.index(j)]
    # convergence bound of Choi et al. 2009: min(M, N L) * D rounds (+1: round 0 has no consensus)
    _, diam = graph_components(adj)
    assert res.settle_round <= min(m, n * depth) * max(diam, 1) + 1
    assert res.conflicts() == 0
