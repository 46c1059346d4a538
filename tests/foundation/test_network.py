from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.comms import Message, Network, NetworkParams, algebraic_connectivity, is_connected


def test_range_decides_links_and_delivery_is_next_step() -> None:
    net = Network(3, NetworkParams(range_m=100.0))
    pos = np.array([[0.0, 0.0], [90.0, 0.0], [300.0, 0.0]])
    net.send(0, [[Message(0, "hello")], [], [Message(2, "far")]], pos)
    assert net.deliver(0) == [[], [], []]
    inboxes = net.deliver(1)
    assert [m.payload for m in inboxes[1]] == ["hello"]
    assert inboxes[0] == [] and inboxes[2] == []
    assert net.stats.messages_sent == 2 and net.stats.deliveries == 1


def test_delay_and_unicast() -> None:
    net = Network(3, NetworkParams(delay_steps=2))
    pos = np.zeros((3, 2))
    net.send(5, [[Message(0, 1, to=2)], [], []], pos)
    assert all(not b for b in net.deliver(6)) and all(not b for b in net.deliver(7))
    box = net.deliver(8)
    assert [m.payload for m in box[2]] == [1] and not box[1]


def test_dead_agents_neither_send_nor_receive() -> None:
    net = Network(2)
    net.fail(1)
    pos = np.zeros((2, 2))
    net.send(0, [[Message(0, "a")], [Message(1, "b")]], pos)
    assert net.deliver(1) == [[], []]


@settings(max_examples=30, deadline=None)
@given(st.floats(0.05, 0.9), st.integers(0, 2**31 - 1))
def test_loss_rate_matches_probability(p: float, seed: int) -> None:
    n = 20
    net = Network(n, NetworkParams(loss_prob=p), rng=np.random.default_rng(seed))
    pos = np.zeros((n, 2))
    for k in range(20):
        net.send(k, [[Message(i, i)] for i in range(n)], pos)
    pairs = 20 * n * (n - 1)
    observed = net.stats.dropped / pairs
    assert abs(observed - p) < 0.06
    assert net.stats.deliveries + net.stats.dropped == pairs


def test_bad_params_rejected() -> None:
    with pytest.raises(ValueError, match="loss_prob"):
        NetworkParams(loss_prob=1.0)
    with pytest.raises(ValueError, match="range_m"):
        NetworkParams(range_m=0.0)


def test_connectivity_helpers() -> None:
    line = np.zeros((4, 4), dtype=bool)
    for i in range(3):
        line[i, i + 1] = line[i + 1, i] = True
    assert is_connected(line)
    assert algebraic_connectivity(line) == pytest.approx(2 - np.sqrt(2), rel=1e-9)
    line[1, 2] = line[2, 1] = False
    assert not is_connected(line)
    assert algebraic_connectivity(line) == pytest.approx(0.0, abs=1e-12)
