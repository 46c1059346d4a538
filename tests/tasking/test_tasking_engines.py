"""Agent nodes over the network model and the vectorised engine give identical results; stop rules; warping."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from helpers import graph, mit_instance
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.comms.network import Network, NetworkParams
from masc.tasking import CbbaOptions, MitScore, PathFuelScore, run_cbba
from masc.tasking.exact import optimum, sequential_greedy
from masc.tasking.instances import uav_scale
from masc.tasking.node import BidMessage, CbbaNode
from masc.tasking.scoring import real_score
from masc.testing import check_agent_node


def _net(adj: np.ndarray, loss: float, seed: int) -> Network:
    fixed = adj.copy()
    return Network(adj.shape[0], NetworkParams(loss_prob=loss), np.random.default_rng(seed), lambda _p: fixed)


def _same(a, b) -> None:  # type: ignore[no-untyped-def]
    assert np.array_equal(a.winners, b.winners) and np.array_equal(a.winner_bids, b.winner_bids)
    assert [p.path for p in a.plans] == [p.path for p in b.plans]
    assert [p.times for p in a.plans] == [p.times for p in b.plans]
    assert [p.bundle_bids for p in a.plans] == [p.bundle_bids for p in b.plans]
    assert (a.rounds, a.settle_round, a.converged) == (b.rounds, b.settle_round, b.converged)
    assert (a.messages, a.deliveries, a.bytes_sent) == (b.messages, b.deliveries, b.bytes_sent)
    assert a.changes_per_round == b.changes_per_round


@settings(max_examples=25, deadline=None)
@given(
    n=st.integers(1, 7),
    m=st.integers(1, 14),
    seed=st.integers(0, 10_000),
    kind=st.sampled_from(["full", "ring", "line", "star", "rgg"]),
    loss=st.sampled_from([0.0, 0.3]),
    mode=st.sampled_from(["default", "mit"]),
    warp=st.booleans(),
)
def test_node_path_equals_fast_path(n: int, m: int, seed: int, kind: str, loss: float, mode: str, warp: bool) -> None:
    prob = mit_instance(n, m, seed, 3, 1500.0)
    adj = graph(kind, n, seed)
    score = PathFuelScore() if warp else MitScore()
    opts = CbbaOptions(mode=mode, bid_warping=warp, max_rounds=300)
    a = run_cbba(prob, score, adj, _net(adj, loss, seed), opts, engine="nodes")
    b = run_cbba(prob, score, adj, _net(adj, loss, seed), opts, engine="fast")
    _same(a, b)


def test_mit_mode_stops_n_rounds_after_the_last_bid() -> None:
    prob = mit_instance(6, 12, 5, 3, 1500.0)
    res = run_cbba(prob, options=CbbaOptions(mode="mit"), engine="nodes")
    default = run_cbba(prob, options=CbbaOptions(mode="default"), engine="nodes")
    assert res.converged and default.converged
    assert [p.path for p in res.plans] == [p.path for p in default.plans]
    # CBBA_Main.m: T - lastTime > N  ->  rounds = lastTime + N + 2; full graph: default stops after 2 quiet rounds
    assert res.rounds >= 6 + 2 and default.rounds == default.settle_round + 2
    assert res.rounds > default.rounds


def test_node_messages_carry_only_winners_bids_timestamps() -> None:
    prob = mit_instance(3, 5, 0)
    node = CbbaNode(prob, 1, MitScore())
    command, out = node.act(0.0, None, None, [])
    assert command is None  # a planner moves nothing; its decision is its report
    assert len(out) == 1 and out[0].sender == 1 and out[0].to is None
    bid = out[0].payload
    assert isinstance(bid, BidMessage)
    assert [f.name for f in dataclasses.fields(bid)] == ["winners", "bids", "timestamps"]
    assert out[0].cost() == 8 * (2 * 5 + 3) + 24 == bid.size_bytes
    report = node.report()
    assert report.agent == 1 and report.new_bid == bool(report.bundle)


def test_bid_warping_keeps_bundles_non_increasing_and_converges_with_path_fuel() -> None:
    for seed in range(15):
        prob = mit_instance(4, 10, seed, 3, 2000.0)
        res = run_cbba(prob, PathFuelScore(), options=CbbaOptions(bid_warping=True))
        assert res.converged and res.conflicts() == 0
        for p in res.plans:
            assert all(a >= b for a, b in zip(p.bundle_bids, p.bundle_bids[1:], strict=False))


def test_disconnected_graph_reports_each_component() -> None:
    prob = mit_instance(4, 6, 2, 3, 100.0)
    adj = np.zeros((4, 4), bool)
    adj[0, 1] = adj[1, 0] = adj[2, 3] = adj[3, 2] = True  # {0,1} and {2,3}; types: 0,1 QUAD, 2,3 CAR
    res = run_cbba(prob, MitScore(), adj)
    assert res.components == [[0, 1], [2, 3]] and res.converged
    assert (res.winners[0] == res.winners[1]).all() and (res.winners[2] == res.winners[3]).all()


def test_disconnected_same_type_components_can_double_book() -> None:
    prob = mit_instance(2, 2, 0, 3, 100.0)
    prob2 = type(prob)(
        **{
            **{k: getattr(prob, k) for k in prob.__dataclass_fields__ if k not in ("dist_at", "dist_tt")},
            "compat": np.ones((2, 2), bool),
        }
    )
    res = run_cbba(prob2, MitScore(), np.zeros((2, 2), bool))
    assert len(res.components) == 2
    assert res.conflicts() >= 1  # each isolated agent takes the best task for itself


def test_real_score_counts_flown_path() -> None:
    prob = mit_instance(3, 8, 4, 3, 1500.0)
    res = run_cbba(prob)
    total, rewards, lengths = real_score(prob, MitScore(), res.paths, res.times)
    for i, p in enumerate(res.paths):
        if p:
            exp_len = prob.dist_at[i, p[0]] + sum(prob.dist_tt[a, b] for a, b in zip(p, p[1:], strict=False))
            assert lengths[i] == pytest.approx(exp_len)
    assert total == pytest.approx(float((rewards - prob.fuel * lengths).sum()))
    bid_fuel = sum(prob.fuel[i] * prob.dist_at[i, p].sum() for i, p in enumerate(res.paths) if p)
    assert total == pytest.approx(res.total_score + bid_fuel - float((prob.fuel * lengths).sum()))


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(1, 5),
    m=st.integers(1, 12),
    seed=st.integers(0, 10_000),
    uav=st.booleans(),
    kind=st.sampled_from(["full", "line", "rgg"]),
)
def test_cbba_equals_centralised_sequential_greedy(n: int, m: int, seed: int, uav: bool, kind: str) -> None:
    prob = uav_scale(n, m, seed) if uav else mit_instance(n, m, seed, 3, 1500.0)
    res = run_cbba(prob, MitScore(), graph(kind, n, seed))
    total, paths = sequential_greedy(prob)
    assert res.total_score == pytest.approx(total, abs=1e-9)
    assert [sorted(p) for p in res.paths] == [sorted(p) for p in paths]


@pytest.mark.parametrize("n,m", [(2, 6), (3, 7)])
def test_cbba_at_least_half_of_the_exact_optimum(n: int, m: int) -> None:
    ratios = []
    for seed in range(12):
        for spread in (100.0, 1000.0):
            prob = mit_instance(n, m, seed, 3, spread)
            res = run_cbba(prob)
            opt, paths = optimum(prob)
            assert res.total_score <= opt + 1e-6
            if opt > 0:
                ratios.append(res.total_score / opt)
                assert res.total_score >= 0.5 * opt
    assert np.mean(ratios) > 0.9


def test_exact_optimum_small_brute_force() -> None:
    # 1 agent, 2 compatible tasks: optimum is the better of {a}, {b}, (a, b), (b, a)
    prob = mit_instance(1, 2, 1, 3, 100.0)
    prob = type(prob)(
        **{
            **{k: getattr(prob, k) for k in prob.__dataclass_fields__ if k not in ("dist_at", "dist_tt")},
            "compat": np.ones((1, 2), bool),
        }
    )
    from masc.tasking.exact import sequence_score

    best = max(sequence_score(prob, MitScore(), 0, s)[0] for s in [(), (0,), (1,), (0, 1), (1, 0)] if s)
    assert optimum(prob)[0] == pytest.approx(max(best, 0.0))


def test_planned_positions_follow_the_schedule() -> None:
    from masc.tasking.schedules import planned_positions

    prob = mit_instance(3, 8, 7, 3, 1500.0)
    res = run_cbba(prob)
    for i, p in enumerate(res.plans):
        if not p.path:
            continue
        t = np.array([0.0, *p.times, p.times[-1] + prob.duration[p.path[-1]]])
        pos = planned_positions(prob, res, t)
        assert np.allclose(pos[0, i], prob.agent_xyz[i])
        for k, j in enumerate(p.path):
            assert np.allclose(pos[k + 1, i], prob.task_xyz[j])  # on site at its planned start
        assert np.allclose(pos[-1, i], prob.task_xyz[p.path[-1]])


def test_agent_node_contract_same_inputs_same_decisions_inputs_untouched() -> None:
    prob = mit_instance(4, 9, 11, 3, 1500.0)
    first = [CbbaNode(prob, k, MitScore()).act(0.0, None, None, [])[1][0] for k in range(4)]
    inbox = [first[0], first[3], first[2]]
    saved = [BidMessage(m.payload.winners.copy(), m.payload.bids.copy(), m.payload.timestamps.copy()) for m in inbox]
    runs = []
    for _ in range(2):
        node = CbbaNode(prob, 1, MitScore())
        _c0, o0 = node.act(0.0, None, None, [])
        r0 = node.report()
        _c1, o1 = node.act(1.0, None, None, list(inbox))
        r1 = node.report()
        runs.append((r0, r1, o0[0].payload, o1[0].payload))
        assert all(m.sender == 1 for m in o0 + o1)
    assert runs[0][0] == runs[1][0] and runs[0][1] == runs[1][1]
    for key in ("winners", "bids", "timestamps"):
        assert np.array_equal(getattr(runs[0][3], key), getattr(runs[1][3], key))
    for m, s in zip(inbox, saved, strict=True):
        for key in ("winners", "bids", "timestamps"):
            assert np.array_equal(getattr(m.payload, key), getattr(s, key)), "the node mutated a received message"
    assert runs[0][3].timestamps[[0, 2, 3]].tolist() == [1.0, 1.0, 1.0]  # s_ik <- T for each sender
    # the project's own conformance check: pickled half-way (as to its own process), it decides the same
    check_agent_node(lambda: CbbaNode(prob, 1, MitScore()), 1, [(0.0, None, None, []), (1.0, None, None, inbox)])


def test_lossy_links_still_agree_with_enough_quiet_rounds() -> None:
    for seed in range(8):
        prob = mit_instance(6, 12, seed, 3, 1500.0)
        adj = graph("ring", 6)
        res = run_cbba(prob, MitScore(), adj, _net(adj, 0.4, seed), CbbaOptions(quiet_rounds=25), engine="fast")
        assert res.converged and res.conflicts() == 0
        assert res.deliveries < res.messages * 2  # some of the two deliveries per broadcast were lost
        lossless = run_cbba(prob, MitScore(), adj)
        assert res.total_score == pytest.approx(lossless.total_score)
