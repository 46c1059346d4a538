"""Fusion: exact increments never count a look twice; Metropolis weights; consensus agreement."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.comms.network import Message
from masc.search.fusion import Record, RecordStore, metropolis_weights
from masc.search.grid import Window


def _rec(origin: int, seq: int) -> Record:
    seen = np.ones((2, 2), dtype=bool)
    return Record(origin, seq, float(seq), Window(origin, seq % 5, 2, 2), seen, np.zeros((2, 2), dtype=bool))


@settings(max_examples=40, deadline=None)
@given(order=st.lists(st.tuples(st.integers(0, 2), st.integers(0, 7)), min_size=1, max_size=60))
def test_store_applies_each_look_once_whatever_the_arrival_order(order: list[tuple[int, int]]) -> None:
    store = RecordStore(n=3, me=0)
    applied: list[tuple[int, int]] = []
    for step, (o, s) in enumerate(order):
        if store.add(_rec(o, s), step):
            applied.append((o, s))
    assert len(applied) == len(set(applied)) == len(set(order))
    for o in range(3):
        held = {s for oo, s in applied if oo == o}
        prefix = 0
        while prefix in held:
            prefix += 1
        assert store.prefix[o] == prefix


def test_relay_fills_a_neighbours_gap_after_the_wait_and_not_before() -> None:
    relay = RecordStore(n=3, me=1, wait_steps=2, resend_steps=6)
    for s in range(3):
        relay.add(_rec(0, s), step=0)
    relay.heard(2, np.array([1, 0, 0]), step=0)  # neighbour 2 holds only (0, 0)
    assert relay.outgoing(step=1) == []  # it may still hear the origin directly
    out = relay.outgoing(step=2)
    assert sorted((r.origin, r.seq) for r in out) == [(0, 1), (0, 2)]
    assert relay.outgoing(step=3) == []  # not resent before resend_steps


def test_own_records_are_sent_once() -> None:
    st_ = RecordStore(n=2, me=0)
    seen = np.ones((1, 1), dtype=bool)
    st_.new_own(0.0, Window(0, 0, 1, 1), seen, seen, step=0)
    assert len(st_.outgoing(step=0)) == 1
    assert st_.outgoing(step=1) == []


def test_metropolis_weights_are_doubly_stochastic() -> None:
    rng = np.random.default_rng(1)
    n = 6
    a = rng.random((n, n)) < 0.5
    a = np.triu(a, 1)
    a = a | a.T
    deg = a.sum(axis=1)
    w = np.zeros((n, n))
    for i in range(n):
        nb = list(np.flatnonzero(a[i]))
        wii, wij = metropolis_weights(int(deg[i]), [int(deg[j]) for j in nb])
        w[i, i] = wii
        w[i, nb] = wij
    assert np.allclose(w.sum(axis=0), 1) and np.allclose(w.sum(axis=1), 1) and np.allclose(w, w.T)
    assert (w >= 0).all()


def test_exact_fusion_team_maps_equal_the_sum_of_distinct_looks() -> None:
    """Three agents in a line (0 - 1 - 2), 0 and 2 out of range: the relayed map of 2 has 0's looks once."""
    from masc.search.agent import AgentParams, SearchAgent
    from masc.search.grid import SearchGrid
    from masc.search.voronoi import GeodesicGraph
    from masc.search.world import Look

    grid = SearchGrid([(0, 0), (200, 0), (200, 200), (0, 200)], cell_m=25)
    graph = GeodesicGraph(grid.free, grid.cell_m)
    agents = []
    for i in range(3):
        p = AgentParams(
            n=3,
            me=i,
            pd=0.9,
            pf=0.1,
            q0=-4.0,
            p_declare=0.9,
            p_clear=0.1,
            airspeed_m_s=16.4,
            altitude_m=100,
            turn_radius_m=132,
            planner="sweep",
            fusion="increments",
            eta_k=0.3,
            replan_period_s=2,
            dt_s=0.5,
        )
        agents.append(SearchAgent(p, grid, graph, []))
    links = {0: [1], 1: [0, 2], 2: [1]}
    inbox: dict[int, list[Message]] = {i: [] for i in range(3)}
    own = np.array([100.0, 100.0, 100.0, 16.4, 0.0, 0.0, 0.0])
    rng = np.random.default_rng(0)
    expected = np.zeros(grid.free.shape)
    for k in range(30):
        nxt: dict[int, list[Message]] = {i: [] for i in range(3)}
        for i, ag in enumerate(agents):
            look = None
            if i == 0 and k < 10:
                win, seen = grid.footprint(100, 100, 100, 0.0, 150)
                det = seen & (rng.random(seen.shape) < 0.3)
                look = Look(k * 0.5, win, seen, det)
                rs, cs = win.slices
                expected[rs, cs] += np.where(seen, np.where(det, np.log(9), -np.log(9)), 0)
            _, out = ag.act(k * 0.5, own, look, inbox[i])
            for j in links[i]:
                nxt[j].extend(out)
        inbox = nxt
    for ag in agents:
        assert np.allclose(ag.q - (-4.0), expected)
    assert agents[2].store.prefix[0] == 10
