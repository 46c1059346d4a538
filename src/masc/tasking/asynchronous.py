"""CBBA over lossy, delayed and partitioned links: asynchronous agent nodes until the team agrees again.

The synchronous engine (:mod:`masc.tasking.engine`) assumes that what an agent sends in round T arrives in
round T + 1. Here every (message, receiver) delivery is

* lost with probability ``loss`` (0-50 % in the tests),
* delayed by ``U{0 .. max_delay}`` extra rounds (so messages can overtake each other), and
* cut while a partition is in force: during ``[start_round, end_round)`` only agents of the same group hear
  each other; afterwards the partition heals.

Each agent node is the CBBA node of :mod:`masc.tasking.node` with one change to its consensus step, the rule
of asynchronous CBBA (Johnson, Ponda, Choi & How 2011) that information carries the time it was *created*:
the timestamp written for the sender is the message's sending time ``t_sent`` (not the receiving round),
and a message older than the latest one already applied from the same sender is discarded. Stale news then
never overwrites fresher news, and the decision table of Choi et al. (2009) applies unchanged.

The nodes run through the one loop (:func:`masc.runtime.loop.run_loop`, step k = round k) over a
:class:`~masc.runtime.world.StaticWorld`; the stop rule is its stop hook, fed by the nodes' reports.

Stop rule: after the last partition has healed, stop when no agent changed its winners, bids or bundle for
``quiet`` consecutive rounds (default ``(D + 1) (max_delay + 1) ceil(3 / (1 - loss))``, D the diameter of the
healed graph), or at ``max_rounds``. ``converged`` is true when the stop rule fired, every component agrees
on winners and bids, and no task is in two paths.

References: H.-L. Choi, L. Brunet, J. P. How, IEEE T-RO 25(4), 2009; L. B. Johnson, S. Ponda, H.-L. Choi,
J. P. How, "Asynchronous decentralized task allocation for dynamic environments", AIAA Infotech 2011.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from masc.comms.network import Message, Network, NetworkParams
from masc.runtime.loop import Hooks, LoopFn, run_loop
from masc.runtime.world import StaticWorld
from masc.tasking.consensus import apply_message
from masc.tasking.engine import CbbaResult, graph_components
from masc.tasking.node import BidMessage, CbbaNode, NodeReport
from masc.tasking.problem import Problem
from masc.tasking.scoring import MitScore, ScoreFunction


@dataclass(frozen=True)
class Partition:
    """During rounds ``[start_round, end_round)`` only agents in the same group (lists of indices) hear each other."""

    start_round: int
    end_round: int
    groups: tuple[tuple[int, ...], ...]

    def mask(self, n: int) -> np.ndarray:
        label = np.full(n, -1)
        for g, members in enumerate(self.groups):
            label[list(members)] = g
        # agents in no group are isolated
        same = (label[:, None] == label[None, :]) & (label[:, None] >= 0)
        return same


class DelayNetwork(Network):
    """:class:`masc.comms.Network` with a random extra delay per delivery and scheduled partitions."""

    def __init__(
        self,
        n_agents: int,
        adjacency: np.ndarray,
        loss: float = 0.0,
        max_delay: int = 0,
        partitions: Sequence[Partition] = (),
        rng: np.random.Generator | None = None,
    ) -> None:
        self.base = np.asarray(adjacency, bool)
        self.partitions = list(partitions)
        self.max_delay = int(max_delay)
        self.now = 0
        super().__init__(n_agents, NetworkParams(loss_prob=loss), rng=rng, link_filter=self._allowed)

    def _allowed(self, _pos: np.ndarray) -> np.ndarray:
        adj = self.base.copy()
        for p in self.partitions:
            if p.start_round <= self.now < p.end_round:
                adj &= p.mask(self.n)
        return adj

    def send(self, step: int, outboxes: Sequence[Sequence[Message] | None], positions: np.ndarray) -> None:
        self.now = step
        before = {k: len(v) for k, v in self._queue.items()}
        super().send(step, outboxes, positions)
        if self.max_delay <= 0:
            return
        due = step + 1
        fresh = self._queue.get(due, [])[before.get(due, 0) :]
        if not fresh:
            return
        del self._queue[due][before.get(due, 0) :]
        extra = self.rng.integers(0, self.max_delay + 1, size=len(fresh))
        for (receiver, msg), e in zip(fresh, extra, strict=True):
            self._queue[due + int(e)].append((receiver, msg))


class AsyncCbbaNode(CbbaNode):
    """CBBA node whose consensus uses the sending time as the timestamp and drops stale messages."""

    def __init__(self, prob: Problem, agent: int, score: ScoreFunction, bid_warping: bool = False) -> None:
        super().__init__(prob, agent, score, bid_warping)
        self.last_heard = np.full(prob.n_agents, -np.inf)

    def consensus(self, inbox: list[Message]) -> int:
        z = self.winners[None, :]
        y = self.winner_bids[None, :]
        s = self.timestamps[None, :]
        me = np.array([self.agent])
        changed = 0
        for msg in sorted(inbox, key=lambda m: (m.t_sent, m.sender)):
            if msg.t_sent < self.last_heard[msg.sender]:
                continue
            self.last_heard[msg.sender] = msg.t_sent
            bid: BidMessage = msg.payload
            changed += apply_message(z, y, s, me, msg.sender, bid.winners, bid.bids, bid.timestamps, msg.t_sent)
        return changed


def run_async_cbba(
    prob: Problem,
    score: ScoreFunction | None = None,
    adjacency: np.ndarray | None = None,
    loss: float = 0.0,
    max_delay: int = 0,
    partitions: Sequence[Partition] = (),
    rng: np.random.Generator | None = None,
    max_rounds: int = 3000,
    quiet_rounds: int | None = None,
    bid_warping: bool = False,
    loop: LoopFn = run_loop,
) -> tuple[CbbaResult, DelayNetwork]:
    """Run asynchronous CBBA agent nodes over a :class:`DelayNetwork` (see the module docstring), in ``loop``."""
    score = score or MitScore()
    n, m = prob.n_agents, prob.n_tasks
    adj = np.ones((n, n), bool) if adjacency is None else np.asarray(adjacency, bool).copy()
    np.fill_diagonal(adj, False)
    net = DelayNetwork(n, adj, loss, max_delay, partitions, rng)
    comps, diam = graph_components(adj)
    if quiet_rounds is None:
        quiet_rounds = (max(diam, 1) + 1) * (max_delay + 1) * math.ceil(3.0 / (1.0 - loss))
    healed = max([p.end_round for p in partitions], default=0)
    nodes = [AsyncCbbaNode(prob, i, score, bid_warping) for i in range(n)]
    started = time.perf_counter()
    last_change = -1
    changes: list[int] = []
    stopped = False

    def reports(k: int, _t: float, reps: list[NodeReport | None]) -> None:
        nonlocal last_change, stopped
        n_changed = sum(int(r.changed) for r in reps if r is not None)
        changes.append(n_changed)
        if n_changed:
            last_change = k
        stopped = k >= healed and k - max(last_change, healed - 1) >= quiet_rounds

    hooks = Hooks(reports=reports, stop=lambda _k, _t: stopped)
    rounds = loop(StaticWorld(prob.agent_xyz), nodes, net, 1.0, max(max_rounds, 1), hooks).steps
    Z = np.stack([nd.winners for nd in nodes]) if n else np.zeros((0, m), np.int64)
    Y = np.stack([nd.winner_bids for nd in nodes]) if n else np.zeros((0, m))
    plans = [nd.plan for nd in nodes]
    agree = all(bool((Z[c] == Z[c[0]]).all() and np.array_equal(Y[c], Y[np.full(len(c), c[0])])) for c in comps if c)
    st = net.stats
    res = CbbaResult(
        winners=Z,
        winner_bids=Y,
        plans=plans,
        rounds=rounds,
        settle_round=last_change + 1,
        stopped=stopped,
        converged=False,
        messages=st.messages_sent,
        deliveries=st.deliveries,
        bytes_sent=st.bytes_sent,
        wall_time_s=time.perf_counter() - started,
        components=comps,
        diameter=diam,
        changes_per_round=changes,
    )
    res.converged = bool(stopped and agree and res.conflicts() == 0)
    return res, net
