"""Log-odds maps: agreement with Bayes' rule, bounds, the moving-target model."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.search import belief


@settings(max_examples=60, deadline=None)
@given(
    p0=st.floats(1e-4, 1 - 1e-4),
    pd=st.floats(0.55, 0.99),
    pf=st.floats(0.01, 0.45),
    looks=st.lists(st.booleans(), min_size=1, max_size=25),
)
def test_log_odds_sum_equals_sequential_bayes(p0: float, pd: float, pf: float, looks: list[bool]) -> None:
    p = np.array([p0])
    q = np.array([belief.logit(p0)])
    pos, neg = belief.look_increments(pd, pf)
    for z in looks:
        p = belief.bayes_update(p, np.array([z]), pd, pf)
        q = q + (pos if z else neg)
    assert np.allclose(belief.prob(q), p, rtol=1e-9, atol=1e-12)
    assert 0.0 <= float(belief.prob(q)[0]) <= 1.0


def test_increments_are_the_seed_values() -> None:
    pos, neg = belief.look_increments(0.9, 0.1)
    assert np.isclose(pos, np.log(9.0)) and np.isclose(neg, -np.log(9.0))


def test_observation_delta_only_where_seen() -> None:
    seen = np.array([[True, False], [True, True]])
    det = np.array([[True, True], [False, False]])
    d = belief.observation_delta(seen, det, 0.9, 0.1)
    assert d[0, 0] > 0 and d[0, 1] == 0 and d[1, 0] < 0 and d[1, 1] < 0


@settings(max_examples=30, deadline=None)
@given(q=st.lists(st.floats(-300, 300), min_size=4, max_size=4))
def test_belief_stays_in_unit_interval(q: list[float]) -> None:
    arr = belief.clip_q(np.array(q, dtype=float).reshape(2, 2))
    p = np.asarray(belief.prob(arr))
    assert np.all(p > 0) and np.all(p < 1)
    free = np.ones((2, 2), dtype=bool)
    out = np.asarray(belief.prob(belief.relax(arr, -5.0, free, 0.2, 0.05)))
    assert np.all(out > 0) and np.all(out < 1)


def test_relax_spreads_mass_and_decays_to_prior() -> None:
    q0 = float(belief.logit(0.01))
    q = np.full((5, 5), q0)
    q[2, 2] = belief.logit(0.9)
    free = np.ones((5, 5), dtype=bool)
    out = belief.relax(q, q0, free, 0.2, 0.0)
    p_in, p_out = np.asarray(belief.prob(q)), np.asarray(belief.prob(out))
    assert p_out[2, 2] < p_in[2, 2] and p_out[2, 1] > p_in[2, 1]
    assert np.isclose(p_out.sum(), p_in.sum(), rtol=1e-6)  # diffusion conserves the expected target count
    far = np.full((3, 3), q0 - 20.0)
    for _ in range(300):
        far = belief.relax(far, q0, np.ones((3, 3), dtype=bool), 0.0, 0.05)
    assert np.allclose(far, q0, atol=1e-3)


def test_resolved_needs_evidence_not_only_the_prior() -> None:
    q0 = float(belief.logit(1e-3))  # below p_clear already
    neg = belief.look_increments(0.9, 0.1)[1]
    q = np.array([q0, q0 + neg, belief.logit(0.95)])
    declared, cleared = belief.resolved(q, q0, 0.9, 0.1, neg)
    assert declared.tolist() == [False, False, True]
    assert cleared.tolist() == [False, True, False]
