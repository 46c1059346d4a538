"""CBBA bundle phase of one agent (MIT CBBA_Bundle.m, CBBA_BundleRemove.m, CBBA_BundleAdd.m, CBBA_ComputeBids.m).

State of agent i: bundle b_i (tasks in the order they were added), path p_i (the same tasks in execution
order), planned start times tau_i, the score of each path entry, and its views z_i (winners, -1 = none) and
y_i (winning bids) of every task.

Remove (after consensus): walk the bundle in order; from the first task whose winner is no longer i, release
that task and every later one (a later one that still names i as winner is reset to none, y = 0) and delete
them from the path.

Add (greedy, until the bundle holds ``max_depth`` tasks or nothing can be added):

1. for every compatible task j not in the path, try every slot of the path (first to last); keep the slot
   with the largest feasible score by strict ``>`` (the earliest slot wins ties), starting from 0, so the bid
   c_ij is 0 when no slot is feasible or positive (``ComputeBids``);
2. with bid warping, c_ij <- min(c_ij, y of the last task added to the bundle) (Choi et al. 2009, IV-C);
3. task j is available when ``c_ij - y_ij > eps`` or (``|c_ij - y_ij| <= eps`` and ``i < z_ij``), eps = 1e-5;
4. take the available task of largest bid if that bid is > 0; among exactly equal bids the earliest
   ``start`` (then the lowest index) wins; set z_ij = i, y_ij = c_ij, insert j in the path at its slot with
   start time minStart, append it to the bundle.

Bids of an unchanged path are cached between rounds (they depend only on the agent's own path), so a
round in which an agent was not outbid costs one comparison against y_i.

Incremental bids (:class:`_BidCache`): the score of inserting task j into slot s depends only on the tasks
around the slot and their start times, and an insertion never moves the other tasks. So the cache keeps,
for every slot of the path, the insertion score of every compatible task (``-inf`` where infeasible) and
its minStart, plus the best slot of every task. Inserting task x into slot s replaces that slot by the two
slots (prev, x) and (x, next) and re-scores only those; the best slot of a task changes to a new slot when
that one is better (ties go to the earlier slot, as the sequential ``>`` scan of step 1 does), and only the
tasks whose best slot was s are re-reduced over all slots. Removing tasks keeps the slots whose neighbours
and times are unchanged. The bids are those of :func:`compute_bids` bit for bit (same expressions on the
same numbers; ``tests/tasking`` checks it on random insert / remove sequences).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import masc.tasking.bundle_kernel as bundle_kernel
from masc.tasking.problem import Problem
from masc.tasking.scoring import MitScore, PathFuelScore, ScoreFunction, SlotKernel

EPS = 1e-5
"""Bid tolerance of the MIT release (``epsilon = 10e-6``)."""


@dataclass
class AgentPlan:
    """Bundle, path, planned start times and scores of one agent, plus its bid cache."""

    bundle: list[int] = field(default_factory=list)
    bundle_bids: list[float] = field(default_factory=list)
    path: list[int] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    scores: list[float] = field(default_factory=list)
    _bids: np.ndarray | None = field(default=None, repr=False)
    _slot: np.ndarray | None = field(default=None, repr=False)
    _time: np.ndarray | None = field(default=None, repr=False)
    _cache: _BidCache | None = field(default=None, repr=False)
    _kernel_bids: tuple[np.ndarray, np.ndarray, np.ndarray] | None = field(default=None, repr=False)

    def copy(self) -> AgentPlan:
        return AgentPlan(
            list(self.bundle), list(self.bundle_bids), list(self.path), list(self.times), list(self.scores)
        )

    def __getstate__(self) -> dict[str, object]:
        """Pickled without the bid cache, which holds the score's compiled slot kernel (a closure): it is derived
        from the path and rebuilt on first use, so a plan that travels to another process decides the same."""
        state = dict(self.__dict__)
        state["_cache"] = None
        return state

    def invalidate(self) -> None:
        """Forget every cached bid (call after editing the path by hand)."""
        self._bids = None
        self._cache = None
        self._kernel_bids = None


def _kernel(prob: Problem, score: ScoreFunction, agent: int, cand: np.ndarray) -> SlotKernel:
    make = getattr(score, "slot_kernel", None)
    if make is not None:
        kernel: SlotKernel = make(prob, agent, cand)
        return kernel

    def generic(prev: int, t_prev: float, nxt: int, t_next: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return score.insertion(prob, agent, cand, prev, t_prev, nxt, t_next)

    return generic


_SlotKey = tuple[int, float, int, float]


class _BidCache:
    """Per-slot insertion scores of one agent's path and the best slot of every compatible task.

    Arrays are over ``cand`` (the agent's compatible tasks, K of them): row s of ``value`` is the score of
    slot s (``-inf`` where minStart > maxStart), row s of ``start`` its minStart (the first ``len(keys)``
    rows of buffers that grow by doubling); ``best`` / ``best_slot`` / ``best_time`` the first slot of
    largest positive score (0 / -1 / -1 when none).
    """

    def __init__(self, prob: Problem, score: ScoreFunction, row: int, plan: AgentPlan) -> None:
        self.prob, self.score, self.row = prob, score, row
        self.cand = np.flatnonzero(prob.compat[row])
        self.kernel = _kernel(prob, score, row, self.cand)
        self.keys: list[_SlotKey] = []
        self.value = np.empty((4, self.cand.size))
        self.start = np.empty((4, self.cand.size))
        self.rebuild(plan)

    def fits(self, prob: Problem, score: ScoreFunction, row: int) -> bool:
        return self.prob is prob and self.score is score and self.row == row

    @staticmethod
    def slot_keys(plan: AgentPlan) -> list[_SlotKey]:
        path, times = plan.path, plan.times
        n = len(path)
        return [
            (
                path[s - 1] if s > 0 else -1,
                times[s - 1] if s > 0 else 0.0,
                path[s] if s < n else -1,
                times[s] if s < n else 0.0,
            )
            for s in range(n + 1)
        ]

    def _eval(self, key: _SlotKey) -> tuple[np.ndarray, np.ndarray]:
        sc, mn, mx = self.kernel(*key)
        return np.where(mn <= mx, sc, -np.inf), mn

    def _reduce(self, cols: np.ndarray | None) -> None:
        """Best slot over all slots for the columns ``cols`` (all when None): the first argmax if > 0."""
        n = len(self.keys)
        vals = self.value[:n] if cols is None else self.value[:n, cols]
        idx = np.argmax(vals, axis=0)
        k = np.arange(vals.shape[1])
        v = vals[idx, k]
        ok = v > 0.0
        best = np.where(ok, v, 0.0)
        slot = np.where(ok, idx, -1)
        mins = self.start[idx, cols if cols is not None else k]
        time = np.where(ok, mins, -1.0)
        if cols is None:
            self.best, self.best_slot, self.best_time = best, slot, time
        else:
            self.best[cols], self.best_slot[cols], self.best_time[cols] = best, slot, time

    def _room(self, rows: int) -> None:
        if rows > self.value.shape[0]:
            cap = max(rows, 2 * self.value.shape[0])
            for name in ("value", "start"):
                old = getattr(self, name)
                buf = np.empty((cap, old.shape[1]))
                buf[: old.shape[0]] = old
                setattr(self, name, buf)

    def rebuild(self, plan: AgentPlan) -> None:
        """Slots of the current path, re-using the scores of slots whose neighbours and times are unchanged."""
        old = {k: r for r, k in enumerate(self.keys)}
        keys = self.slot_keys(plan)
        value = np.empty((max(4, len(keys)), self.cand.size))
        start = np.empty_like(value)
        for r, k in enumerate(keys):
            o = old.get(k)
            if o is None:
                value[r], start[r] = self._eval(k)
            else:
                value[r], start[r] = self.value[o], self.start[o]
        self.keys, self.value, self.start = keys, value, start
        self._reduce(None)

    def inserted(self, s: int, plan: AgentPlan) -> None:
        """The path got a task in slot ``s``: split that slot in two and update the best slots."""
        prev, t_prev, nxt, t_next = self.keys[s]
        x, t_x = plan.path[s], plan.times[s]
        key_a, key_b = (prev, t_prev, x, t_x), (x, t_x, nxt, t_next)
        va, ta = self._eval(key_a)
        vb, tb = self._eval(key_b)
        n = len(self.keys)
        self._room(n + 1)
        self.value[s + 2 : n + 1] = self.value[s + 1 : n]  # numpy copies overlapping slices safely
        self.start[s + 2 : n + 1] = self.start[s + 1 : n]
        self.value[s], self.value[s + 1] = va, vb
        self.start[s], self.start[s + 1] = ta, tb
        self.keys[s : s + 1] = [key_a, key_b]
        take_b = vb > va  # the earlier slot wins ties
        v_new = np.where(take_b, vb, va)
        old_slot = self.best_slot
        later = old_slot > s
        # a new slot comes before every old slot > s (wins ties there) and after every old slot < s; where
        # the best was the split slot s itself, every other slot scores below it (earlier ones) or at most
        # as much (later ones), so a new slot scoring at least as much is the best, and only the tasks whose
        # two new slots both score less need a scan of all slots
        win = np.where(old_slot >= s, v_new >= self.best, v_new > self.best)
        redo = np.flatnonzero((old_slot == s) & ~win)
        self.best_slot = np.where(win, s + take_b, np.where(later, old_slot + 1, old_slot))
        self.best = np.where(win, v_new, self.best)
        self.best_time = np.where(win, np.where(take_b, tb, ta), self.best_time)
        if redo.size:
            self._reduce(redo)

    def bids(self, plan: AgentPlan) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(bids, slot, start_s)`` over all M tasks, as :func:`compute_bids` returns them."""
        m = self.prob.n_tasks
        bids = np.zeros(m)
        slot = np.full(m, -1, dtype=np.int64)
        tstart = np.full(m, -1.0)
        bids[self.cand] = self.best
        slot[self.cand] = self.best_slot
        tstart[self.cand] = self.best_time
        if plan.path:
            bids[plan.path] = 0.0
            slot[plan.path] = -1
            tstart[plan.path] = -1.0
        return bids, slot, tstart


def cached_bids(
    prob: Problem, score: ScoreFunction, row: int, plan: AgentPlan
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`compute_bids` through the plan's incremental cache (built on first use)."""
    cache = plan._cache
    if cache is None or not cache.fits(prob, score, row):
        cache = plan._cache = _BidCache(prob, score, row, plan)
    return cache.bids(plan)


def compute_bids(
    prob: Problem, score: ScoreFunction, agent: int, plan: AgentPlan
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Best insertion of every task into the current path: ``(bids (M,), slot (M,), start_s (M,))``.

    ``bids`` is 0 for incompatible tasks, tasks in the path and tasks with no feasible positive slot
    (slot -1 there).
    """
    m = prob.n_tasks
    bids = np.zeros(m)
    slot = np.full(m, -1, dtype=np.int64)
    tstart = np.full(m, -1.0)
    ok = prob.compat[agent].copy()
    if plan.path:
        ok[plan.path] = False
    cand = np.flatnonzero(ok)
    if cand.size == 0:
        return bids, slot, tstart
    best = np.zeros(cand.size)
    best_slot = np.full(cand.size, -1, dtype=np.int64)
    best_time = np.full(cand.size, -1.0)
    n_path = len(plan.path)
    for s in range(n_path + 1):
        prev = plan.path[s - 1] if s > 0 else -1
        t_prev = plan.times[s - 1] if s > 0 else 0.0
        nxt = plan.path[s] if s < n_path else -1
        t_next = plan.times[s] if s < n_path else 0.0
        sc, mn, mx = score.insertion(prob, agent, cand, prev, t_prev, nxt, t_next)
        better = (mn <= mx) & (sc > best)
        best = np.where(better, sc, best)
        best_slot = np.where(better, s, best_slot)
        best_time = np.where(better, mn, best_time)
    bids[cand] = best
    slot[cand] = best_slot
    tstart[cand] = best_time
    return bids, slot, tstart


def bundle_remove(plan: AgentPlan, agent: int, winners: np.ndarray, winner_bids: np.ndarray) -> bool:
    """Release the first outbid task and every later one (CBBA_BundleRemove.m); True when anything was released."""
    pos = next((b for b, j in enumerate(plan.bundle) if winners[j] != agent), -1)
    if pos < 0:
        return False
    for j in plan.bundle[pos:]:
        if winners[j] == agent:
            winners[j] = -1
            winner_bids[j] = 0.0
        k = plan.path.index(j)
        del plan.path[k], plan.times[k], plan.scores[k]
    del plan.bundle[pos:], plan.bundle_bids[pos:]
    plan._bids = None
    plan._kernel_bids = None
    if plan._cache is not None:
        plan._cache.rebuild(plan)
    return True


def bundle_add(
    prob: Problem,
    score: ScoreFunction,
    agent: int,
    plan: AgentPlan,
    winners: np.ndarray,
    winner_bids: np.ndarray,
    bid_warping: bool = False,
    row: int | None = None,
    compiled: bool = False,
) -> bool:
    """Greedily add tasks (CBBA_BundleAdd.m); updates ``winners`` / ``winner_bids`` in place; True on a new bid.

    ``agent`` is the agent's identity (tie-break rank, the value written into ``winners``); ``row`` is its row
    in ``prob``'s agent arrays (default ``agent``; 0 for a node holding only its own row, see
    :meth:`Problem.local`). ``compiled`` runs the same loop compiled (:mod:`masc.tasking.bundle_kernel`)
    when the score is a built-in one and numba is installed; the result is the same.
    """
    new_bid = False
    r = agent if row is None else row
    if compiled and type(score) in (MitScore, PathFuelScore) and bundle_kernel.available():
        return bundle_kernel.bundle_add(
            prob, type(score) is PathFuelScore, agent, r, plan, winners, winner_bids, bid_warping, EPS
        )
    while prob.n_tasks and len(plan.bundle) < prob.max_depth:
        if plan._bids is None:
            plan._bids, plan._slot, plan._time = cached_bids(prob, score, r, plan)
        bids = plan._bids
        assert plan._slot is not None and plan._time is not None
        if bid_warping and plan.bundle_bids:
            bids = np.minimum(bids, plan.bundle_bids[-1])
        diff = bids - winner_bids
        avail = (diff > EPS) | ((np.abs(diff) <= EPS) & (agent < winners))
        db = np.where(avail, bids, 0.0)
        best = int(np.argmax(db))
        value = float(db[best])
        if not value > 0.0:
            break
        ties = np.flatnonzero(db == value)
        if ties.size > 1:
            best = int(ties[np.argmin(prob.start[ties])])
        new_bid = True
        winners[best] = agent
        winner_bids[best] = bids[best]
        s = int(plan._slot[best])
        plan.path.insert(s, best)
        plan.times.insert(s, float(plan._time[best]))
        plan.scores.insert(s, float(plan._bids[best]))
        plan.bundle.append(best)
        plan.bundle_bids.append(float(bids[best]))
        plan._bids = None
        if plan._cache is not None:
            plan._cache.inserted(s, plan)
    return new_bid


def bundle_phase(
    prob: Problem,
    score: ScoreFunction,
    agent: int,
    plan: AgentPlan,
    winners: np.ndarray,
    winner_bids: np.ndarray,
    bid_warping: bool = False,
    row: int | None = None,
    compiled: bool = False,
) -> tuple[bool, bool]:
    """Remove outbid tasks then add new ones (CBBA_Bundle.m); returns ``(released, new_bid)``."""
    released = bundle_remove(plan, agent, winners, winner_bids)
    new_bid = bundle_add(prob, score, agent, plan, winners, winner_bids, bid_warping, row, compiled)
    return released, new_bid
