"""CBBA agent node: one agent's memory and its ``act(t, own, sensed, inbox) -> (command, outbox)``.

Each round T an agent node (MIT CBBA_Main.m, one column of the loop):

1. consensus: applies the messages in its inbox (sent by its neighbours at the end of round T - 1) in
   increasing sender index, each with the decision table of :mod:`masc.tasking.consensus`;
2. bundle phase: releases outbid tasks and adds new ones (:mod:`masc.tasking.bundle`);
3. broadcasts a :class:`BidMessage` ``(winners, bids, timestamps)`` -- nothing else leaves the node.

CBBA plans before anyone moves, so the node commands nothing (``None``); what it decided this round is its
typed report (:class:`NodeReport`: own bundle, path, schedule and change flags), which the harness reads to
decide when to stop. The node never sees another agent's object. The task list and its own agent row are its
prior knowledge (the mission's task set and its own capabilities); it reads no other agent's state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.tasking.bundle import AgentPlan, bundle_phase
from masc.tasking.consensus import apply_message
from masc.tasking.problem import Problem
from masc.tasking.scoring import ScoreFunction

HEADER_BYTES = 24
"""Sender id, round and length fields of a :class:`BidMessage` on the wire."""


@dataclass(frozen=True, eq=False)
class BidMessage:
    """What a CBBA agent broadcasts after its round: its view of the team's allocation.

    winners : (M,) int64, the agent it believes wins each task (-1: none)
    bids : (M,) float64, that winner's bid
    timestamps : (N,) float64, the round of the latest news it holds from each agent
    """

    winners: np.ndarray
    bids: np.ndarray
    timestamps: np.ndarray

    @property
    def size_bytes(self) -> int:
        """8-byte entries of the three vectors plus the header: 8 (2 M + N) + 24."""
        return int(self.winners.nbytes + self.bids.nbytes + self.timestamps.nbytes) + HEADER_BYTES


@dataclass(frozen=True)
class NodeReport:
    """What an agent node reports about itself after one round."""

    agent: int
    new_bid: bool
    changed: bool
    bundle: tuple[int, ...]
    path: tuple[int, ...]
    times: tuple[float, ...]


class CbbaNode:
    """The CBBA agent ``agent`` (0-based index, which is also its tie-break rank).

    Parameters
    ----------
    prob : the mission; the node keeps only ``prob.local(agent)`` (its own agent row and the tasks)
    agent : own index
    score : score function
    bid_warping : bid min(marginal gain, previous bid)
    """

    def __init__(self, prob: Problem, agent: int, score: ScoreFunction, bid_warping: bool = False) -> None:
        self.agent = int(agent)
        self.prob = prob.local(self.agent)  # own row and the task set: nothing about the other agents
        self.score = score
        self.bid_warping = bid_warping
        self.winners = np.full(prob.n_tasks, -1, dtype=np.int64)
        self.winner_bids = np.zeros(prob.n_tasks)
        self.timestamps = np.zeros(prob.n_agents)
        self.plan = AgentPlan()
        self.round = 0
        self.last_report = NodeReport(self.agent, False, False, (), (), ())

    def consensus(self, inbox: list[Message]) -> int:
        """Apply the inbox (sender-major, in place); returns the number of entries changed."""
        z = self.winners[None, :]
        y = self.winner_bids[None, :]
        s = self.timestamps[None, :]
        me = np.array([self.agent])
        changed = 0
        for msg in sorted(inbox, key=lambda m: m.sender):
            bid: BidMessage = msg.payload
            changed += apply_message(z, y, s, me, msg.sender, bid.winners, bid.bids, bid.timestamps, float(self.round))
        return changed

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[None, list[Message]]:
        """One CBBA round: consensus on the inbox, bundle phase, broadcast."""
        before = (self.winners.copy(), self.winner_bids.copy(), tuple(self.plan.bundle))
        self.consensus(inbox)
        _released, new_bid = bundle_phase(
            self.prob, self.score, self.agent, self.plan, self.winners, self.winner_bids, self.bid_warping, row=0
        )
        changed = (
            not np.array_equal(before[0], self.winners)
            or not np.array_equal(before[1], self.winner_bids)
            or before[2] != tuple(self.plan.bundle)
        )
        bid = BidMessage(self.winners.copy(), self.winner_bids.copy(), self.timestamps.copy())
        self.last_report = NodeReport(
            self.agent, new_bid, changed, tuple(self.plan.bundle), tuple(self.plan.path), tuple(self.plan.times)
        )
        self.round += 1
        return None, [Message(sender=self.agent, payload=bid, t_sent=t, size_bytes=bid.size_bytes)]

    def report(self) -> NodeReport:
        """This round's decision (bundle, path, schedule, whether anything changed)."""
        return self.last_report
