"""Running CBBA to convergence: agent nodes over the network model, or the vectorised synchronous engine.

Both engines run the same rounds (MIT CBBA_Main.m): in round T = 0, 1, ... every agent applies the messages
its neighbours sent at the end of round T - 1 (:mod:`masc.tasking.consensus`), runs its bundle phase
(:mod:`masc.tasking.bundle`) and broadcasts (winners, bids, timestamps) through :class:`masc.comms.Network`
(which decides, from the graph and the loss model, who hears whom). ``engine="nodes"`` runs one
:class:`~masc.tasking.node.CbbaNode` per agent; ``engine="fast"`` keeps every agent's views as rows of
(N, M) arrays and applies each sender's message to all its receivers at once (receivers are independent, so
this is the same computation), with the same network calls; the results are identical.

Stop rules (checked by the harness after each round, as CBBA_Main.m does):

* ``mode="mit"``: stop when no agent added a bid for more than N rounds (``T - lastTime > N``);
* ``mode="default"``: stop when no agent changed its winners, bids or bundle for ``D + 1`` consecutive
  rounds, D the diameter of the communication graph (largest over its components). After D rounds the
  timestamp comparisons of the table are stationary, so a round without change repeats for ever; the extra
  round covers the start-up. With packet loss set ``quiet_rounds`` larger.

The agent nodes run through the one loop, :func:`masc.runtime.loop.run_loop` (deliver -> act -> send, step k
being round k), over a :class:`~masc.runtime.world.StaticWorld`: CBBA plans before anyone moves, so the links
come from the fixed start positions. The stop rule is the loop's stop hook, fed by the nodes' typed reports. The
fast engine is the same computation on arrays; tests check the two give identical results.

``max_rounds`` bounds both; ``converged`` is true when the stop rule fired and every connected component
agrees on winners and bids.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, shortest_path

import masc.tasking.bundle_kernel as bundle_kernel
import masc.tasking.consensus_kernel as consensus_kernel
from masc.comms.network import Message, Network, NetworkParams
from masc.runtime.loop import Hooks, LoopFn, run_loop
from masc.runtime.world import StaticWorld
from masc.tasking.bundle import EPS, AgentPlan, bundle_phase
from masc.tasking.consensus import apply_message
from masc.tasking.node import HEADER_BYTES, CbbaNode, NodeReport
from masc.tasking.problem import Problem
from masc.tasking.scoring import MitScore, ScoreFunction

COMPILED_MIN_WORK = 2_000_000
"""N (N - 1) M (consensus) or N M min(L, M) (bundle phases, L the bundle depth) from which the fast engine
runs the compiled kernels from the first round: numpy would take longer than numba's import and first cache
load (about 0.7 s CPU once a process)."""
COMPILED_SWITCH_S = 0.3
"""Below that work the fast engine starts in numpy and switches to the kernels once the run has taken this
much CPU time (the same result either way; a run never costs more than about this plus numba's one-off
0.7 s over the faster choice, and a short one pays nothing). The bundle depth alone does not predict the
time: at 40 x 120, depth 120, the MIT family takes 0.08 s in numpy and the UAV family 1.0 s."""

Mode = Literal["default", "mit"]
Engine = Literal["nodes", "fast"]


@dataclass(frozen=True)
class CbbaOptions:
    """Algorithm options (see the module docstring)."""

    mode: Mode = "default"
    bid_warping: bool = False
    max_rounds: int = 1000
    quiet_rounds: int | None = None
    record_history: bool = False
    compiled: bool | None = None
    """Fast engine only: run consensus rounds and bundle phases with the numba kernels
    (:mod:`masc.tasking.consensus_kernel`, :mod:`masc.tasking.bundle_kernel`). None: when numba is installed,
    from the start if a kernel already ran in this process or the work is large (``COMPILED_MIN_WORK``), else
    from the round after the run took ``COMPILED_SWITCH_S`` of CPU; the result is the same either way."""


@dataclass
class CbbaResult:
    """Outcome of a CBBA run. Task and agent numbers are 0-based indices into the :class:`Problem`."""

    winners: np.ndarray
    winner_bids: np.ndarray
    plans: list[AgentPlan]
    rounds: int
    settle_round: int
    stopped: bool
    converged: bool
    messages: int
    deliveries: int
    bytes_sent: int
    wall_time_s: float
    components: list[list[int]]
    diameter: int
    history: list[list[tuple[int, ...]]] = field(default_factory=list)
    changes_per_round: list[int] = field(default_factory=list)

    @property
    def paths(self) -> list[list[int]]:
        return [list(p.path) for p in self.plans]

    @property
    def times(self) -> list[list[float]]:
        return [list(p.times) for p in self.plans]

    @property
    def total_score(self) -> float:
        """Sum of the path scores (CBBA_Main.m's Total_Score)."""
        return float(sum(sum(p.scores) for p in self.plans))

    def assignment(self) -> dict[int, int]:
        """task index -> agent index from the agents' own paths (first claimant if conflicting)."""
        out: dict[int, int] = {}
        for i, p in enumerate(self.plans):
            for j in p.path:
                out.setdefault(j, i)
        return out

    def conflicts(self) -> int:
        """Number of tasks that are in more than one agent's path."""
        count = np.zeros(self.winners.shape[1], dtype=int)
        for p in self.plans:
            count[p.path] += 1
        return int((count > 1).sum())


def adjacency_for(
    kind: str,
    n: int,
    edges: list[tuple[int, int]] | None = None,
    positions: np.ndarray | None = None,
    range_m: float = float("inf"),
) -> np.ndarray:
    """Boolean symmetric (n, n) adjacency: ``full``, ``ring``, ``line``, ``star`` (hub 0), ``range``, ``edges``."""
    a = np.zeros((n, n), dtype=bool)
    if kind == "full":
        a[:] = True
    elif kind in ("ring", "line"):
        for i in range(n - 1):
            a[i, i + 1] = True
        if kind == "ring" and n > 2:
            a[n - 1, 0] = True
    elif kind == "star":
        a[0, 1:] = True
    elif kind == "edges":
        for u, v in edges or []:
            a[u, v] = True
    elif kind == "range":
        if positions is None:
            raise ValueError("graph=range needs positions")
        p = np.asarray(positions, float)
        d = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(-1))
        a = d <= range_m
    else:
        raise ValueError(f"unknown graph kind {kind!r}")
    a = a | a.T
    np.fill_diagonal(a, False)
    return a


def graph_components(adj: np.ndarray) -> tuple[list[list[int]], int]:
    """Connected components (lists of agent indices) and the largest component diameter (hops)."""
    n = adj.shape[0]
    if n == 0:
        return [], 0
    g = csr_matrix(adj.astype(np.int8))
    n_comp, labels = connected_components(g, directed=False)
    comps = [sorted(np.flatnonzero(labels == c).tolist()) for c in range(n_comp)]
    dist = shortest_path(g, directed=False, unweighted=True)
    finite = dist[np.isfinite(dist)]
    return comps, int(finite.max()) if finite.size else 0


def _message_bytes(prob: Problem) -> int:
    """The wire size of one :class:`~masc.tasking.node.BidMessage` of this problem."""
    return 8 * (2 * prob.n_tasks + prob.n_agents) + HEADER_BYTES


class _FixedLinks:
    """The lossless fixed graph ``run_cbba`` builds when no network is given, without message objects.

    Every agent broadcasts once a round and every out-neighbour hears it the next round, which is what
    :class:`~masc.comms.network.Network` does on this graph; the counts are the ones it would keep.
    """

    def __init__(self, adj: np.ndarray, size: int) -> None:
        a = np.array(adj, dtype=bool)
        np.fill_diagonal(a, False)
        self.receivers_of = {k: np.flatnonzero(a[k]) for k in range(a.shape[0]) if a[k].any()}
        self.n = a.shape[0]
        self.links = int(a.sum())
        self.size = size
        self.messages_sent = 0
        self.deliveries = 0
        self.bytes_sent = 0

    def round(self) -> None:
        self.messages_sent += self.n
        self.deliveries += self.links
        self.bytes_sent += self.n * self.size


def _components_agree(Z: np.ndarray, Y: np.ndarray, comps: list[list[int]]) -> bool:
    """True when, in every component, all agents hold the same winners and bids.

    Then every message repeats what its receiver holds: the table changes nothing (an entry equal on both
    sides is left by every rule), bundles are unchanged (nothing outbid, the same bids and views as when the
    bundle phase last stopped), and only timestamps move, which no later decision reads while this holds.
    """
    for c in comps:
        if len(c) > 1:
            zc, yc = Z[c], Y[c]
            if not ((zc == zc[0]).all() and (yc == yc[0]).all()):
                return False
    return True


def _consensus(
    Z: np.ndarray,
    Y: np.ndarray,
    S: np.ndarray,
    receivers_of: Mapping[int, np.ndarray],
    round_t: float,
    compiled: bool = False,
) -> None:
    """Apply every sender's message (as sent at the end of the previous round) to its receivers, in place."""
    if not receivers_of:
        return
    if compiled:
        consensus_kernel.consensus_round(Z, Y, S, receivers_of, round_t, EPS)
        return
    if (Z == Z[0]).all() and (Y == Y[0]).all():
        # every agent holds the same winners and bids: the table changes nothing, only timestamps move;
        # their sequential update has the closed form max over the senders, then T
        S0 = S.copy()
        senders_of: dict[int, list[int]] = {}
        for k, recv in receivers_of.items():
            for i in recv:
                senders_of.setdefault(int(i), []).append(k)
        for i, senders in senders_of.items():
            own = S[i, i]
            np.maximum(S[i], S0[senders].max(axis=0), out=S[i])
            S[i, i] = own
            S[i, senders] = round_t
        return
    Z0, Y0, S0 = Z.copy(), Y.copy(), S.copy()
    for k in sorted(receivers_of):
        recv = receivers_of[k]
        zz, yy, ss = Z[recv], Y[recv], S[recv]
        apply_message(zz, yy, ss, recv, k, Z0[k], Y0[k], S0[k], round_t)
        Z[recv], Y[recv], S[recv] = zz, yy, ss


def resolve_engine(engine: str, transport: str = "inprocess") -> Engine:
    """``auto`` resolved: both engines give the same result (tests/tasking); the vectorised one is the faster at
    every size measured (3 x 5: 7 ms against 10 ms; 40 x 120: 0.17 s against 1.6 s, and with loss 0.2 0.25 s
    against 2.1 s), but only agent nodes can run in a transport's processes."""
    if engine in ("nodes", "fast"):
        return engine  # type: ignore[return-value]
    if engine != "auto":
        raise ValueError(f"engine must be 'auto', 'nodes' or 'fast', got {engine!r}")
    return "fast" if transport == "inprocess" else "nodes"


class StopRule:
    """The harness's stop rule (module docstring), fed one round at a time; it also keeps the per-round record.

    ``mode="mit"`` stops when no agent added a bid for more than ``quiet`` rounds, ``mode="default"`` when no
    agent changed anything for ``quiet`` rounds; both stop at ``max_rounds`` without ``stopped``.
    """

    def __init__(self, mode: Mode, quiet: int, max_rounds: int, record_history: bool) -> None:
        self.mode = mode
        self.quiet = quiet
        self.max_rounds = max_rounds
        self.record_history = record_history
        self.last_event = -1
        self.settle_round = 0
        self.stopped = False
        self.changes: list[int] = []
        self.history: list[list[tuple[int, ...]]] = []

    def after_round(self, T: int, any_new: bool, n_changed: int, paths: list[tuple[int, ...]]) -> bool:
        """Record round ``T``; True when the run ends after it (by the rule or at ``max_rounds``)."""
        self.changes.append(n_changed)
        if n_changed:
            self.settle_round = T + 1
        if self.record_history:
            self.history.append(paths)
        if any_new if self.mode == "mit" else n_changed > 0:
            self.last_event = T
        if T - self.last_event > (self.quiet if self.mode == "mit" else self.quiet - 1):
            self.stopped = True
            return True
        return T + 1 >= self.max_rounds


def run_nodes(
    nodes: list[CbbaNode], network: Network, positions: np.ndarray, rule: StopRule, loop: LoopFn = run_loop
) -> int:
    """Run CBBA agent nodes through the one loop until ``rule`` ends the run; returns the rounds run.

    Step k of the loop is round k (``t = k``); the nodes' reports after each round feed the stop rule."""
    ended = False

    def reports(k: int, _t: float, reps: list[NodeReport | None]) -> None:
        nonlocal ended
        done = [r for r in reps if r is not None]
        any_new = any(r.new_bid for r in done)
        n_changed = sum(int(r.changed) for r in done)
        ended = rule.after_round(k, any_new, n_changed, [r.path for r in done])

    hooks = Hooks(reports=reports, stop=lambda _k, _t: ended)
    result = loop(StaticWorld(positions), nodes, network, 1.0, max(rule.max_rounds, 1), hooks)
    return result.steps


def _run_fast(
    prob: Problem,
    score: ScoreFunction,
    opts: CbbaOptions,
    network: Network,
    links: _FixedLinks | None,
    comps: list[list[int]],
    Z: np.ndarray,
    Y: np.ndarray,
    plans: list[AgentPlan],
    rule: StopRule,
) -> int:
    """The vectorised engine: every agent's view as a row of (N, M) arrays, the same rounds as the nodes'."""
    n, m = prob.n_agents, prob.n_tasks
    S = np.zeros((n, n))
    size = _message_bytes(prob)
    positions = prob.agent_xyz
    adaptive = opts.compiled is None and n > 0
    compiled = bool(opts.compiled)
    if adaptive:
        # the kernels are 5-10x faster than numpy at every size; what they cost is numba's import and the
        # first cache load, once a process
        warm = bundle_kernel.warm() or consensus_kernel.warm()
        compiled = warm or max(n * (n - 1) * m, n * m * min(prob.max_depth, m)) >= COMPILED_MIN_WORK
    compiled = compiled and consensus_kernel.available()
    cpu0 = time.process_time()
    steady = False  # every component agrees after the bundle phase: each later round repeats (own links)
    T = 0
    while True:
        any_new = False
        n_changed = 0
        if steady:
            assert links is not None
            links.round()
        else:
            before_z, before_y = Z.copy(), Y.copy()
            before_b = [tuple(p.bundle) for p in plans]
            receivers_of: dict[int, np.ndarray]
            if links is not None:
                receivers_of = dict(links.receivers_of) if T > 0 else {}
            else:
                heard: dict[int, list[int]] = {}
                for i, box in enumerate(network.deliver(T)):
                    for msg in box:
                        heard.setdefault(msg.sender, []).append(i)
                receivers_of = {k: np.asarray(v, dtype=np.int64) for k, v in heard.items()}
            _consensus(Z, Y, S, receivers_of, float(T), compiled)
            for i in range(n):
                _rel, new = bundle_phase(prob, score, i, plans[i], Z[i], Y[i], opts.bid_warping, None, compiled)
                any_new |= new
            row_changed = (Z != before_z).any(axis=1) | (Y != before_y).any(axis=1)
            row_changed |= np.array([tuple(p.bundle) != b for p, b in zip(plans, before_b, strict=True)], dtype=bool)
            n_changed = int(row_changed.sum())
            if links is not None:
                links.round()
                steady = _components_agree(Z, Y, comps)
            else:
                outboxes = [[Message(sender=i, payload=None, t_sent=float(T), size_bytes=size)] for i in range(n)]
                network.send(T, outboxes, positions)
        if adaptive and not compiled and time.process_time() - cpu0 > COMPILED_SWITCH_S:
            compiled = consensus_kernel.available()  # both paths keep the same state: switching changes nothing
        if rule.after_round(T, any_new, n_changed, [tuple(p.path) for p in plans] if rule.record_history else []):
            return T + 1
        T += 1


def run_cbba(
    prob: Problem,
    score: ScoreFunction | None = None,
    adjacency: np.ndarray | None = None,
    network: Network | None = None,
    options: CbbaOptions | None = None,
    engine: Engine = "fast",
    loop: LoopFn = run_loop,
) -> CbbaResult:
    """Run CBBA on ``prob`` until the stop rule (or ``max_rounds``).

    Parameters
    ----------
    prob : the instance
    score : score function (default :class:`MitScore`)
    adjacency : (N, N) communication graph (default: full); used for the network when ``network`` is None,
        and for the diameter and the components in any case
    network : a network model to deliver the messages (default: lossless links of ``adjacency``)
    options : algorithm options
    engine : ``nodes`` (agent nodes) or ``fast`` (vectorised synchronous engine), identical results
    loop : the loop the agent nodes run in (a transport's, e.g. every node its own process); ``nodes`` only
    """
    score = score or MitScore()
    opts = options or CbbaOptions()
    if engine not in ("nodes", "fast"):
        raise ValueError(f"engine must be 'nodes' or 'fast', got {engine!r}")
    n, m = prob.n_agents, prob.n_tasks
    adj = adjacency_for("full", n) if adjacency is None else np.asarray(adjacency, bool)
    if adj.shape != (n, n):
        raise ValueError(f"adjacency must have shape {(n, n)}, got {adj.shape}")
    own_links = network is None and engine == "fast"
    if network is None:
        fixed = adj.copy()
        network = Network(n, NetworkParams(), link_filter=lambda _pos: fixed)
    if network.params.delay_steps != 0:
        raise ValueError("CBBA rounds need delay_steps = 0 (a message sent in round T is used in round T + 1)")
    comps, diam = graph_components(adj)
    if opts.quiet_rounds is not None:
        quiet = int(opts.quiet_rounds)
    else:
        quiet = n if opts.mode == "mit" else max(diam, 1) + 1
    positions = prob.agent_xyz
    started = time.perf_counter()
    rule = StopRule(opts.mode, quiet, opts.max_rounds, opts.record_history)
    Z = np.full((n, m), -1, dtype=np.int64)
    Y = np.zeros((n, m))
    plans = [AgentPlan() for _ in range(n)]
    if engine == "nodes":
        nodes = [CbbaNode(prob, i, score, opts.bid_warping) for i in range(n)]
        rounds = run_nodes(nodes, network, positions, rule, loop)
        if n:
            Z = np.stack([nd.winners for nd in nodes])
            Y = np.stack([nd.winner_bids for nd in nodes])
        plans = [nd.plan for nd in nodes]
        links = None
    else:
        links = _FixedLinks(adj, _message_bytes(prob)) if own_links else None
        rounds = _run_fast(prob, score, opts, network, links, comps, Z, Y, plans, rule)
    agree = all(bool((Z[c] == Z[c[0]]).all() and np.allclose(Y[c], Y[c[0]], rtol=0, atol=0)) for c in comps if c)
    st = network.stats if links is None else links
    return CbbaResult(
        winners=Z,
        winner_bids=Y,
        plans=plans,
        rounds=rounds,
        settle_round=rule.settle_round,
        stopped=rule.stopped,
        converged=rule.stopped and agree,
        messages=st.messages_sent,
        deliveries=st.deliveries,
        bytes_sent=st.bytes_sent,
        wall_time_s=time.perf_counter() - started,
        components=comps,
        diameter=diam,
        history=rule.history,
        changes_per_round=rule.changes,
    )
