"""CBBA over lossy, delayed and partitioned links ends conflict-free and agreed once the partition heals."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.tasking.asynchronous import DelayNetwork, Partition, run_async_cbba
from masc.tasking.engine import adjacency_for, run_cbba
from masc.tasking.instances import mit_like, uav_scale


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(2, 7),
    m=st.integers(1, 12),
    seed=st.integers(0, 10_000),
    loss=st.floats(0.0, 0.5),
    delay=st.integers(0, 3),
    heal=st.integers(0, 40),
    graph=st.sampled_from(["full", "ring", "line", "star"]),
    family=st.sampled_from(["mit", "uav"]),
)
def test_lossy_delayed_partitioned_consensus_ends_agreed_and_conflict_free(
    n: int, m: int, seed: int, loss: float, delay: int, heal: int, graph: str, family: str
) -> None:
    rng = np.random.default_rng(seed)
    prob = mit_like(n, m, seed) if family == "mit" else uav_scale(n, m, seed)
    order = rng.permutation(n)
    cut = int(rng.integers(1, n))
    parts = [Partition(0, heal, (tuple(order[:cut].tolist()), tuple(order[cut:].tolist())))]
    res, net = run_async_cbba(
        prob, adjacency=adjacency_for(graph, n), loss=loss, max_delay=delay, partitions=parts, rng=rng
    )
    assert res.stopped and res.converged
    assert res.conflicts() == 0
    assert (res.winners == res.winners[0]).all() and (res.winner_bids == res.winner_bids[0]).all()
    # winners match paths, and every path respects its windows
    for i, p in enumerate(res.plans):
        for j, t in zip(p.path, p.times, strict=True):
            assert res.winners[0, j] == i
            assert prob.start[j] - 1e-9 <= t <= prob.end[j] + 1e-9
    held = {j for p in res.plans for j in p.path}
    assert held == set(np.flatnonzero(res.winners[0] >= 0).tolist())
    assert res.messages == net.stats.messages_sent > 0 and res.rounds > heal


def test_partition_cuts_links_until_it_heals_and_delays_reorder() -> None:
    net = DelayNetwork(4, adjacency_for("full", 4), partitions=[Partition(0, 5, ((0, 1), (2, 3)))], max_delay=0)
    pos = np.zeros((4, 3))
    net.now = 2
    assert net.links(pos)[0, 2] == 0 and net.links(pos)[0, 1]
    net.now = 5
    assert net.links(pos).sum() == 12
    from masc.comms.network import Message

    dnet = DelayNetwork(2, adjacency_for("full", 2), max_delay=5, rng=np.random.default_rng(1))
    for t in range(30):
        dnet.send(t, [[Message(0, None, t_sent=float(t))], []], np.zeros((2, 3)))
    got = [msg.t_sent for t in range(40) for msg in dnet.deliver(t)[1]]
    assert sorted(got) == [float(t) for t in range(30)] and got != sorted(got)


def test_without_loss_or_delay_the_asynchronous_nodes_match_the_synchronous_engine() -> None:
    for seed in range(5):
        prob = mit_like(5, 9, seed)
        res, _ = run_async_cbba(prob, adjacency=adjacency_for("line", 5))
        ref = run_cbba(prob, adjacency=adjacency_for("line", 5))
        assert np.array_equal(res.winners[0], ref.winners[0]) and res.paths == ref.paths
