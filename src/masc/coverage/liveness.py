"""Failure detection from silence: gossip of last-heard times, and silence counted only while expected.

Every UAV keeps, per id, the latest time it heard of that UAV (directly, or in a neighbour's broadcast
table) and broadcasts the table (gossip: the latest entry per id wins), so a UAV that only left this one's
range is still heard of through the others. In a connected group the tables converge within a few hops, so
every survivor declares a failure at the same step and with the same time.

A failure can cut the group in two: the UAVs beyond the cut are silent too, but they are merely out of
reach. A quiet UAV ``j`` is *expected* at ``t`` while the plan puts it within ``reach`` of a UAV heard of
lately (within ``fail_after_s / 2``); it has failed when

.. math:: t - \\max(h_j, e_j) > T_f,

with ``h_j`` the last time it was heard of, ``e_j`` the start of its current expected interval (``h_j``
itself when it was expected from the moment it went quiet) and ``T_f`` = ``fail_after_s``. A UAV beyond a cut
is therefore not declared failed the moment the plan brings the halves together again, only if it is
still silent ``T_f`` later. Without a plan (``where`` None) the test is ``t - h_j > T_f``.

Lossy links. With packet loss ``p`` a live UAV's beacons can miss a neighbour ``k`` control steps in a row
with probability ``p^k``; over ``S`` steps and ``n`` UAVs a silence of ``k`` steps somewhere is expected about
``n S p^k`` times. :func:`silence_threshold` picks the smallest ``k`` with ``n S p^k <= risk`` (1 %), never
below the lossless ``T_f`` (4 s): 10 s at 50 % loss for the default run, against the 4 s that had set off
a false failure (and a recovery) every few tens of seconds.

Symbols -> names: ``h_j`` ``last_heard[j]``; ``e_j`` ``expected_since[j]``; ``max(h_j, e_j)``
:meth:`SilenceDetector.silent_since`. Reference for gossip of heartbeats: R. van Renesse, Y. Minsky,
M. Hayden, "A gossip-style failure detection service", Middleware 1998.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from masc.coverage.params import CoverageBeacon


def silence_threshold(
    loss_prob: float, dt: float, horizon_s: float, n_uavs: int, floor_s: float = 4.0, risk: float = 0.01
) -> float:
    """``T_f`` (s): the smallest silence of ``k`` steps with ``n S p^k <= risk`` (module docstring), at least
    ``floor_s``; ``S = horizon_s / dt`` steps, ``p = loss_prob``."""
    if loss_prob <= 0.0:
        return floor_s
    steps = max(1.0, horizon_s / dt)
    k = np.ceil(np.log(risk / (max(1, n_uavs) * steps)) / np.log(loss_prob))
    return float(max(floor_s, k * dt))


class SilenceDetector:
    """One UAV's view of who is alive (see the module docstring)."""

    def __init__(self, own_id: int, fail_after_s: float, dt: float, reach: float) -> None:
        self.id = own_id
        self.fail_after_s = fail_after_s
        self.dt = dt
        self.reach = reach
        self.last_heard: dict[int, float] = {}
        self.expected_since: dict[int, float] = {}

    def hear(self, t: float, neigh: Mapping[int, CoverageBeacon]) -> None:
        """Merge the neighbours' tables (their ``last_heard`` entries) and mark the neighbours heard at ``t``."""
        for m in neigh.values():
            for j, tj in m.last_heard_s:
                self.last_heard[int(j)] = max(self.last_heard.get(int(j), -np.inf), float(tj))
        for j in neigh:
            self.last_heard[int(j)] = t
        self.last_heard[self.id] = t

    def table(self) -> tuple[tuple[int, float], ...]:
        """The table to broadcast: (id, last heard) sorted by id."""
        return tuple(sorted(self.last_heard.items()))

    def silent(self, t: float, failed: Iterable[int], where: Mapping[int, np.ndarray] | None) -> set[int]:
        """Ids that have failed at ``t`` (not already in ``failed``); ``where``: planned positions (2,) at ``t``."""
        gone = set(failed)
        quiet = {j for j, tj in self.last_heard.items() if j not in gone and j != self.id and t - tj > self.dt + 1e-9}
        if where is None:
            return {j for j in quiet if t - self.last_heard[j] > self.fail_after_s}
        fresh = 0.5 * self.fail_after_s  # heard of lately: the gossip is a few hops old at most
        heard = [j for j, tj in self.last_heard.items() if t - tj <= fresh and j not in gone]
        expected = {
            j
            for j in quiet
            if j in where and any(k in where and np.hypot(*(where[j] - where[k])) <= self.reach for k in heard)
        }
        for j in list(self.expected_since):
            if j not in expected:
                del self.expected_since[j]
        for j in expected:  # expected from when it went quiet, unless it only became expected later
            tj = self.last_heard[j]
            self.expected_since.setdefault(j, tj if t - tj <= 2 * self.dt + 1e-9 else t)
        return {j for j in expected if t - self.silent_since(j) > self.fail_after_s}

    def silent_since(self, j: int) -> float:
        """Since when (s) UAV ``j`` has been silent while expected: ``max(h_j, e_j)``."""
        return max(self.last_heard.get(j, -np.inf), self.expected_since.get(j, -np.inf))
