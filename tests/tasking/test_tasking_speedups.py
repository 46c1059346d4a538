"""The speed-ups change nothing: incremental bids, the fixed-graph engine with its early stop, the compiled
consensus; and the library API refuses impossible numbers and handles empty problems."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import graph, mit_instance
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.comms.network import Network, NetworkParams
from masc.tasking import (
    CbbaOptions,
    CbbaResult,
    MitScore,
    PathFuelScore,
    bundle_kernel,
    consensus_kernel,
    make_problem,
    run_cbba,
)
from masc.tasking.bundle import AgentPlan, bundle_add, bundle_remove, cached_bids, compute_bids
from masc.tasking.consensus import apply_message
from masc.tasking.engine import _consensus
from masc.tasking.instances import uav_scale


def _same_result(a, b) -> None:  # type: ignore[no-untyped-def]
    assert np.array_equal(a.winners, b.winners) and np.array_equal(a.winner_bids, b.winner_bids)
    assert [p.path for p in a.plans] == [p.path for p in b.plans]
    assert [p.times for p in a.plans] == [p.times for p in b.plans]
    assert [p.scores for p in a.plans] == [p.scores for p in b.plans]
    assert [p.bundle_bids for p in a.plans] == [p.bundle_bids for p in b.plans]
    assert (a.rounds, a.settle_round, a.stopped, a.converged) == (b.rounds, b.settle_round, b.stopped, b.converged)
    assert (a.messages, a.deliveries, a.bytes_sent) == (b.messages, b.deliveries, b.bytes_sent)
    assert a.changes_per_round == b.changes_per_round


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), uav=st.booleans(), fuel_path=st.booleans(), steps=st.integers(1, 25))
def test_incremental_bids_equal_a_full_recompute(seed: int, uav: bool, fuel_path: bool, steps: int) -> None:
    prob = uav_scale(3, 30, seed, depth=30) if uav else mit_instance(3, 30, seed, 30, 2000.0)
    score = PathFuelScore() if fuel_path else MitScore()
    rng = np.random.default_rng(seed)
    plan = AgentPlan()
    winners = np.full(prob.n_tasks, -1, dtype=np.int64)
    bids_y = np.zeros(prob.n_tasks)
    agent = int(rng.integers(0, prob.n_agents))
    for _ in range(steps):
        got = cached_bids(prob, score, agent, plan)
        want = compute_bids(prob, score, agent, plan)
        for g, w in zip(got, want, strict=True):
            assert np.array_equal(g, w)  # bit for bit
        bids, slot, start = want
        if rng.random() < 0.25 and plan.bundle:  # an outbid: release from a random bundle position on
            winners[plan.bundle] = agent
            winners[plan.bundle[int(rng.integers(0, len(plan.bundle)))]] = (agent + 1) % prob.n_agents
            bundle_remove(plan, agent, winners, bids_y)
            plan._bids = None
            continue
        if not bids.max() > 0:
            break
        j = int(rng.choice(np.flatnonzero(bids > 0)))  # any feasible task, not only the best one
        s = int(slot[j])
        plan.path.insert(s, j)
        plan.times.insert(s, float(start[j]))
        plan.scores.insert(s, float(bids[j]))
        plan.bundle.append(j)
        plan.bundle_bids.append(float(bids[j]))
        assert plan._cache is not None
        plan._cache.inserted(s, plan)


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(1, 7),
    m=st.integers(0, 14),
    seed=st.integers(0, 10_000),
    kind=st.sampled_from(["full", "ring", "line", "star", "rgg"]),
    mode=st.sampled_from(["default", "mit"]),
    warp=st.booleans(),
    depth=st.sampled_from([1, 3, 14]),
)
def test_fixed_graph_fast_engine_equals_agent_nodes(
    n: int, m: int, seed: int, kind: str, mode: str, warp: bool, depth: int
) -> None:
    # no network given: the fast engine counts messages itself and stops early once components agree
    prob = mit_instance(n, m, seed, depth, 1500.0)
    adj = graph(kind, n, seed)
    score = PathFuelScore() if warp else MitScore()
    opts = CbbaOptions(mode=mode, bid_warping=warp, max_rounds=300, record_history=True)
    a = run_cbba(prob, score, adj, None, opts, engine="nodes")
    b = run_cbba(prob, score, adj, None, opts, engine="fast")
    _same_result(a, b)
    assert a.history == b.history


def test_fixed_graph_engine_respects_max_rounds() -> None:
    prob = mit_instance(5, 12, 3, 12, 1500.0)
    for rounds in (1, 2, 4, 30):
        opts = CbbaOptions(mode="mit", max_rounds=rounds)
        _same_result(run_cbba(prob, options=opts, engine="nodes"), run_cbba(prob, options=opts, engine="fast"))


needs_numba = pytest.mark.skipif(not consensus_kernel.available(), reason="numba is not installed")


@needs_numba
@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 8), m=st.integers(1, 20), seed=st.integers(0, 10_000), density=st.floats(0.2, 1.0))
def test_compiled_consensus_round_equals_the_vectorised_table(n: int, m: int, seed: int, density: float) -> None:
    rng = np.random.default_rng(seed)
    Z = rng.integers(-1, n, (n, m)).astype(np.int64)
    # few distinct bids so that ties (within eps) and exact equalities occur
    Y = np.where(Z >= 0, rng.choice([1.0, 2.0, 2.0 + 5e-6, 3.0], (n, m)), 0.0)
    S = rng.integers(0, 4, (n, n)).astype(float)
    adj = rng.random((n, n)) < density
    np.fill_diagonal(adj, False)
    receivers_of = {k: np.flatnonzero(adj[k]) for k in range(n) if adj[k].any()}
    a = (Z.copy(), Y.copy(), S.copy())
    b = (Z.copy(), Y.copy(), S.copy())
    _consensus(*a, receivers_of, 5.0, compiled=False)
    consensus_kernel.consensus_round(*b, receivers_of, 5.0, 1e-5)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)
    # and the vectorised path is the per-receiver table of the agent nodes
    c = (Z.copy(), Y.copy(), S.copy())
    Z0, Y0, S0 = Z.copy(), Y.copy(), S.copy()
    for k in sorted(receivers_of):
        for i in receivers_of[k]:
            zz, yy, ss = c[0][i : i + 1], c[1][i : i + 1], c[2][i : i + 1]
            apply_message(zz, yy, ss, np.array([i]), k, Z0[k], Y0[k], S0[k], 5.0)
    for x, y in zip(a, c, strict=True):
        assert np.array_equal(x, y)


@needs_numba
@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(2, 9),
    m=st.integers(60, 300),
    seed=st.integers(0, 10_000),
    changes=st.integers(0, 12),
    density=st.floats(0.3, 1.0),
    same_times=st.booleans(),
)
def test_compiled_round_on_rows_that_agree_on_most_tasks(
    n: int, m: int, seed: int, changes: int, density: float, same_times: bool
) -> None:
    """Rows that agree on most tasks (as CBBA's views do), several senders per receiver; with equal timestamps
    (a full graph after its first round) only the tasks claimed by the sender or held for it are looked at.
    The same bits as numpy in every case."""
    rng = np.random.default_rng(seed)
    base_z = rng.integers(-1, n, m).astype(np.int64)
    base_y = np.where(base_z >= 0, rng.choice([1.0, 2.0, 2.0 + 5e-6, 3.0], m), 0.0)
    Z = np.tile(base_z, (n, 1))
    Y = np.tile(base_y, (n, 1))
    for _ in range(changes * n):  # a few entries differ, clustered in some blocks
        i, j = int(rng.integers(0, n)), int(rng.integers(0, m) if rng.random() < 0.5 else rng.integers(0, 70) % m)
        Z[i, j] = rng.integers(-1, n)
        Y[i, j] = 0.0 if Z[i, j] < 0 else rng.choice([1.0, 2.0, 2.0 + 5e-6, 3.0])
    S = np.full((n, n), 4.0) if same_times else rng.integers(0, 4, (n, n)).astype(float)
    adj = rng.random((n, n)) < density
    np.fill_diagonal(adj, False)
    receivers_of = {k: np.flatnonzero(adj[k]) for k in range(n) if adj[k].any()}
    a = (Z.copy(), Y.copy(), S.copy())
    b = (Z.copy(), Y.copy(), S.copy())
    _consensus(*a, receivers_of, 5.0, compiled=False)
    consensus_kernel.consensus_round(*b, receivers_of, 5.0, 1e-5)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)


@needs_numba
@settings(max_examples=15, deadline=None)
@given(
    n=st.integers(2, 7),
    m=st.integers(1, 14),
    seed=st.integers(0, 10_000),
    kind=st.sampled_from(["full", "line", "rgg"]),
    loss=st.sampled_from([0.0, 0.3]),
    mode=st.sampled_from(["default", "mit"]),
)
def test_compiled_engine_equals_numpy_engine(n: int, m: int, seed: int, kind: str, loss: float, mode: str) -> None:
    prob = uav_scale(n, m, seed, depth=m)
    adj = graph(kind, n, seed)

    def net() -> Network:
        fixed = adj.copy()
        return Network(n, NetworkParams(loss_prob=loss), np.random.default_rng(seed), lambda _p: fixed)

    runs = [
        run_cbba(prob, MitScore(), adj, net(), CbbaOptions(mode=mode, max_rounds=200, compiled=c))
        for c in (False, True)
    ]
    _same_result(*runs)


@pytest.mark.parametrize("engine", ["fast", "nodes"])
@pytest.mark.parametrize("mode", ["default", "mit"])
def test_empty_problems_give_an_empty_valid_result(engine: str, mode: str) -> None:
    no_tasks = make_problem(np.zeros((3, 3)), np.zeros((0, 3)), np.zeros((3, 0), bool))
    res = run_cbba(no_tasks, options=CbbaOptions(mode=mode), engine=engine)  # type: ignore[arg-type]
    assert res.paths == [[], [], []] and res.winners.shape == (3, 0) and res.converged
    assert res.total_score == 0.0 and res.assignment() == {} and res.conflicts() == 0
    no_agents = make_problem(np.zeros((0, 3)), np.ones((4, 3)), np.zeros((0, 4), bool))
    res = run_cbba(no_agents, options=CbbaOptions(mode=mode), engine=engine)  # type: ignore[arg-type]
    assert res.paths == [] and res.winners.shape == (0, 4) and res.converged and res.messages == 0


@pytest.mark.parametrize(
    "field,value,message",
    [
        ("agent_xyz", np.nan, r"agent_xyz\[1, 0\] must be a finite number"),
        ("task_xyz", np.inf, r"task_xyz\[1, 0\] must be a finite number"),
        ("start", np.nan, r"start\[1\] must be a finite number"),
        ("duration", -5.0, r"duration\[1\] must be >= 0"),
        ("duration", np.inf, r"duration\[1\] must be a finite number"),
        ("lam", np.inf, r"lam\[1\] must be a finite number"),
        ("lam", -0.1, r"lam\[1\] must be >= 0"),
        ("end", np.nan, r"end\[1\] must be a finite number"),
    ],
)
def test_impossible_numbers_are_refused_naming_the_field(field: str, value: float, message: str) -> None:
    """The problem refuses them when it is built, so no engine ever sees them."""
    p = mit_instance(3, 5, 0)
    kw = {"agent_xyz": p.agent_xyz.copy(), "task_xyz": p.task_xyz.copy(), "start": p.start.copy()}
    kw |= {"duration": p.duration.copy(), "lam": p.lam.copy(), "end": p.end.copy()}
    kw[field][1] = value
    with pytest.raises(ValueError, match=message):
        make_problem(
            kw["agent_xyz"],
            kw["task_xyz"],
            p.compat,
            start=kw["start"],
            end=kw["end"],
            duration=kw["duration"],
            lam=kw["lam"],
        )


def test_no_latest_start_is_allowed() -> None:
    p = mit_instance(3, 5, 0)
    open_ended = make_problem(p.agent_xyz, p.task_xyz, p.compat, start=p.start, end=np.inf, duration=p.duration)
    assert run_cbba(open_ended).converged


bundle_numba = pytest.mark.skipif(not bundle_kernel.available(), reason="numba is not installed")


@bundle_numba
@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(1, 6),
    m=st.integers(1, 16),
    seed=st.integers(0, 10_000),
    family=st.sampled_from(["mit", "uav", "uav_nofuel"]),
    warp=st.booleans(),
    depth=st.sampled_from([1, 3, 16]),
    mode=st.sampled_from(["default", "mit"]),
)
def test_compiled_bundle_phase_equals_the_vectorised_one(
    n: int, m: int, seed: int, family: str, warp: bool, depth: int, mode: str
) -> None:
    if family == "mit":
        prob = mit_instance(n, m, seed, depth, 1500.0)
    else:
        prob = uav_scale(n, m, seed, depth=depth, fuel=family == "uav")
    score = PathFuelScore() if warp else MitScore()
    opts = dict(mode=mode, bid_warping=warp, max_rounds=300)
    numpy_run = run_cbba(prob, score, options=CbbaOptions(**opts, compiled=False))  # type: ignore[arg-type]
    compiled_run = run_cbba(prob, score, options=CbbaOptions(**opts, compiled=True))  # type: ignore[arg-type]
    nodes_run = run_cbba(prob, score, options=CbbaOptions(**opts), engine="nodes")  # type: ignore[arg-type]
    _same_result(numpy_run, compiled_run)
    _same_result(nodes_run, compiled_run)


@bundle_numba
def test_compiled_bundle_add_continues_a_partial_bundle_as_the_vectorised_one() -> None:
    prob = uav_scale(3, 40, 7, depth=40, fuel=False)
    for agent in range(3):
        a, b = AgentPlan(), AgentPlan()
        za, ya = np.full(40, -1, dtype=np.int64), np.zeros(40)
        zb, yb = za.copy(), ya.copy()
        # other agents hold some tasks with bids to beat
        za[::5] = zb[::5] = (agent + 1) % 3
        ya[::5] = yb[::5] = 50.0
        for _ in range(2):  # a second call continues the bundle the first one built
            ra = bundle_add(prob, MitScore(), agent, a, za, ya, compiled=False)
            rb = bundle_add(prob, MitScore(), agent, b, zb, yb, compiled=True)
            assert ra == rb and (a.path, a.times, a.scores, a.bundle, a.bundle_bids) == (
                b.path,
                b.times,
                b.scores,
                b.bundle,
                b.bundle_bids,
            )
            assert np.array_equal(za, zb) and np.array_equal(ya, yb)
            # outbid on the first task: the remove releases the bundle from there on
            if a.bundle:
                za[a.bundle[0]] = zb[b.bundle[0]] = (agent + 2) % 3
                bundle_remove(a, agent, za, ya)
                bundle_remove(b, agent, zb, yb)


@bundle_numba
@pytest.mark.parametrize(("family", "loss"), [("uav", 0.0), ("uav", 0.3), ("mit", 0.0)])
def test_switching_to_the_kernels_mid_run_changes_nothing(
    monkeypatch: pytest.MonkeyPatch, family: str, loss: float
) -> None:
    import masc.tasking.bundle as bundle
    import masc.tasking.engine as engine

    n, m = 6, 24
    prob = uav_scale(n, m, 3, depth=m) if family == "uav" else mit_instance(n, m, 3, m, 1500.0)
    adj = graph("rgg", n, 3)

    def run(compiled: bool | None) -> CbbaResult:
        fixed = adj.copy()
        net = Network(n, NetworkParams(loss_prob=loss), np.random.default_rng(3), lambda _p: fixed)
        return run_cbba(prob, MitScore(), adj, net, CbbaOptions(max_rounds=200, compiled=compiled))

    numpy_run = run(False)
    # a cold process (no kernel ran yet) whose run has used up its time budget after the first round
    monkeypatch.setattr(engine.bundle_kernel, "warm", lambda: False)
    monkeypatch.setattr(engine.consensus_kernel, "warm", lambda: False)
    monkeypatch.setattr(engine, "COMPILED_SWITCH_S", -1.0)
    consensus_calls: list[float] = []
    bundle_calls: list[int] = []
    consensus_round, bundle_add_kernel = engine.consensus_kernel.consensus_round, bundle.bundle_kernel.bundle_add

    def counted_round(*a, **k):  # type: ignore[no-untyped-def]
        consensus_calls.append(a[4])
        return consensus_round(*a, **k)

    def counted_add(*a, **k):  # type: ignore[no-untyped-def]
        bundle_calls.append(a[2])
        return bundle_add_kernel(*a, **k)

    monkeypatch.setattr(engine.consensus_kernel, "consensus_round", counted_round)
    monkeypatch.setattr(bundle.bundle_kernel, "bundle_add", counted_add)
    switched = run(None)
    assert switched.rounds > 2 and consensus_calls
    assert len(bundle_calls) == n * (switched.rounds - 1)  # round 0 in numpy, every later one compiled
    _same_result(numpy_run, switched)
