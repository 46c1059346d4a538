"""The network model: the only code that reads every agent's position.

Agents never hold a handle to each other. An agent puts :class:`Message` objects in its outbox; the network
decides, from the positions at the time of sending, which receivers get each one and when:

* a link i -> j exists when ``||p_i - p_j|| <= range_m``, both agents are alive, and the optional
  ``link_filter`` (line of sight, a given graph) allows it;
* each (message, receiver) pair is dropped independently with probability ``loss_prob``;
* a message sent at step k is delivered at step ``k + 1 + delay_steps`` (delay 0 means "next step": what
  an agent sends while acting at step k is in its neighbours' inboxes when they act at step k + 1).

Messages with ``to=None`` are broadcasts; otherwise they go to one receiver (if linked). The network keeps
counts of messages and bytes for the metrics.
"""

from __future__ import annotations

import pickle
from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from masc.core.geometry import pairwise_distances

LinkFilter = Callable[[np.ndarray], np.ndarray]
"""Maps positions (n, d) to a boolean (n, n) mask of allowed links (e.g. line of sight)."""


@dataclass(frozen=True)
class Message:
    """A message on the air. ``payload`` is any picklable value; ``size_bytes`` is what it would cost."""

    sender: int
    payload: Any
    to: int | None = None
    t_sent: float = 0.0
    size_bytes: int = -1

    def cost(self) -> int:
        return self.size_bytes if self.size_bytes >= 0 else estimate_size_bytes(self.payload)


def estimate_size_bytes(payload: Any) -> int:
    """Bytes a payload would take on a wire: array buffers counted exactly, the rest pickled."""
    if isinstance(payload, np.ndarray):
        return int(payload.nbytes)
    if isinstance(payload, dict) and payload and all(isinstance(v, np.ndarray) for v in payload.values()):
        return int(sum(v.nbytes for v in payload.values())) + 8 * len(payload)
    return len(pickle.dumps(payload, protocol=pickle.HIGHEST_PROTOCOL))


@dataclass(frozen=True)
class NetworkParams:
    """Link model. ``range_m = inf`` gives a complete graph."""

    range_m: float = float("inf")
    loss_prob: float = 0.0
    delay_steps: int = 0

    def __post_init__(self) -> None:
        if not self.range_m > 0:
            raise ValueError(f"range_m must be > 0, got {self.range_m}")
        if not 0.0 <= self.loss_prob < 1.0:
            raise ValueError(f"loss_prob must be in [0, 1), got {self.loss_prob}")
        if self.delay_steps < 0:
            raise ValueError(f"delay_steps must be >= 0, got {self.delay_steps}")


@dataclass
class NetworkStats:
    messages_sent: int = 0
    deliveries: int = 0
    dropped: int = 0
    bytes_sent: int = 0
    bytes_delivered: int = 0
    bytes_sent_by: dict[int, int] = field(default_factory=lambda: defaultdict(int))


class Network:
    """Delivers agents' outboxes to inboxes over range-limited, lossy, delayed links.

    Parameters
    ----------
    n_agents : number of agents (ids 0 .. n-1)
    params : link model
    rng : generator for packet loss (used only when ``loss_prob > 0``)
    link_filter : optional extra condition on links, from positions
    """

    def __init__(
        self,
        n_agents: int,
        params: NetworkParams | None = None,
        rng: np.random.Generator | None = None,
        link_filter: LinkFilter | None = None,
    ) -> None:
        self.n = int(n_agents)
        self.params = params or NetworkParams()
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.link_filter = link_filter
        self.alive = np.ones(self.n, dtype=bool)
        self.silent = np.zeros(self.n, dtype=bool)
        self.stats = NetworkStats()
        self._queue: dict[int, list[tuple[int, Message]]] = defaultdict(list)

    def links(self, positions: np.ndarray) -> np.ndarray:
        """Boolean (n, n) adjacency at these positions (no self-links, dead agents unlinked)."""
        pos = np.asarray(positions, dtype=float)
        if pos.shape[0] != self.n:
            raise ValueError(f"expected {self.n} positions, got {pos.shape[0]}")
        if np.isinf(self.params.range_m):
            adj = np.ones((self.n, self.n), dtype=bool)
        else:
            adj = pairwise_distances(pos) <= self.params.range_m
        if self.link_filter is not None:
            adj &= np.asarray(self.link_filter(pos), dtype=bool)
        np.fill_diagonal(adj, False)
        radio = self.alive & ~self.silent
        adj &= radio[:, None] & radio[None, :]
        return adj

    def silence(self, agent: int) -> None:
        """Agent's radio goes silent: it neither sends nor receives, but its UAV still flies and acts."""
        self.silent[agent] = True

    def fail(self, agent: int) -> None:
        """Agent stops sending and receiving (a lost UAV)."""
        self.alive[agent] = False

    def send(self, step: int, outboxes: Sequence[Sequence[Message] | None], positions: np.ndarray) -> None:
        """Queue every message of every outbox for delivery, deciding links and losses now."""
        adj = self.links(positions)
        due = step + 1 + self.params.delay_steps
        loss = self.params.loss_prob
        for sender, box in enumerate(outboxes):
            if not box or not self.alive[sender]:
                continue
            for msg in box:
                size = msg.cost()
                self.stats.messages_sent += 1
                self.stats.bytes_sent += size
                self.stats.bytes_sent_by[sender] += size
                receivers = (
                    np.flatnonzero(adj[sender])
                    if msg.to is None
                    else (np.array([msg.to]) if adj[sender, msg.to] else np.array([], dtype=int))
                )
                if loss > 0.0 and receivers.size:
                    kept = self.rng.random(receivers.size) >= loss
                    self.stats.dropped += int((~kept).sum())
                    receivers = receivers[kept]
                for r in receivers:
                    self._queue[due].append((int(r), msg))
                self.stats.deliveries += int(receivers.size)
                self.stats.bytes_delivered += size * int(receivers.size)

    def deliver(self, step: int) -> list[list[Message]]:
        """Inboxes (one list per agent) of the messages due at ``step``, in sending order."""
        inboxes: list[list[Message]] = [[] for _ in range(self.n)]
        for receiver, msg in self._queue.pop(step, []):
            if self.alive[receiver]:
                inboxes[receiver].append(msg)
        return inboxes

    def pending(self) -> int:
        """Messages still in flight."""
        return sum(len(v) for v in self._queue.values())

    def in_flight(self, step: int) -> list[tuple[int, Message]]:
        """The ``(receiver, message)`` deliveries due at ``step`` (a copy): for a harness's stop rule, which may
        judge an exchange complete once what is on the air has landed."""
        return list(self._queue.get(step, []))


class Links(Protocol):
    """What a loop needs of a network: deliver the inboxes of a step, send its outboxes, fail an agent."""

    @property
    def n(self) -> int: ...

    @property
    def alive(self) -> np.ndarray: ...

    def deliver(self, step: int) -> list[list[Message]]: ...

    def send(self, step: int, outboxes: Sequence[Sequence[Message] | None], positions: np.ndarray) -> None: ...

    def fail(self, agent: int) -> None: ...


class StepShifted:
    """``network`` seen from its step ``offset`` on: the loop's step k is the network's step ``offset + k``.

    A second exchange on the same links (the same loss generator, counts, failures and partitions in time)
    that starts with its own step 0, yet never receives what an earlier exchange left in flight."""

    def __init__(self, network: Network, offset: int) -> None:
        self.network = network
        self.offset = int(offset)

    @property
    def n(self) -> int:
        return self.network.n

    @property
    def alive(self) -> np.ndarray:
        return self.network.alive

    @property
    def stats(self) -> NetworkStats:
        return self.network.stats

    def deliver(self, step: int) -> list[list[Message]]:
        return self.network.deliver(self.offset + step)

    def send(self, step: int, outboxes: Sequence[Sequence[Message] | None], positions: np.ndarray) -> None:
        self.network.send(self.offset + step, outboxes, positions)

    def fail(self, agent: int) -> None:
        self.network.fail(agent)

    def in_flight(self, step: int) -> list[tuple[int, Message]]:
        return self.network.in_flight(self.offset + step)


def is_connected(adjacency: np.ndarray) -> bool:
    """True when the undirected graph of ``adjacency`` (n, n) is connected (n <= 1 counts as connected)."""
    adj = np.asarray(adjacency, dtype=bool)
    n = adj.shape[0]
    if n <= 1:
        return True
    seen = np.zeros(n, dtype=bool)
    seen[0] = True
    frontier = np.array([0])
    sym = adj | adj.T
    while frontier.size:
        nxt = np.flatnonzero(sym[frontier].any(axis=0) & ~seen)
        seen[nxt] = True
        frontier = nxt
    return bool(seen.all())


def algebraic_connectivity(adjacency: np.ndarray) -> float:
    """lambda_2 of the graph Laplacian L = D - A (0 when disconnected)."""
    a = np.asarray(adjacency, dtype=float)
    a = np.maximum(a, a.T)
    lap = np.diag(a.sum(axis=1)) - a
    eig = np.linalg.eigvalsh(lap)
    return float(eig[1]) if len(eig) > 1 else 0.0
