"""Exact optimum of small instances, the baseline CBBA is checked against.

Maximise the sum over agents of the score of their paths, each task serviced at most once, each path of at
most ``max_depth`` compatible tasks, every task started inside its window:

1. for every agent and every ordered sequence of up to L compatible tasks, schedule each task at its
   earliest feasible start (appending with the score function's last-slot rule; with a reward that does not
   increase with time, earliest starts are optimal for a fixed order) and keep, per task *set*, the best
   sequence;
2. combine agents by dynamic programming over the bit mask of used tasks:
   ``best_{i+1}(U | S) = max(best_i(U) + v_i(S))`` over disjoint ``U``, ``S``.

Cost: sum_k P(M, k) sequences per agent (k <= L) and N * 3^M mask pairs at most; fine for M <= 10.
"""

from __future__ import annotations

from itertools import permutations

import numpy as np

from masc.tasking.problem import Problem
from masc.tasking.scoring import MitScore, ScoreFunction


def sequence_score(prob: Problem, score: ScoreFunction, agent: int, seq: tuple[int, ...]) -> tuple[float, list[float]]:
    """Score and start times of servicing ``seq`` in order at earliest starts; ``-inf`` when infeasible."""
    total = 0.0
    times: list[float] = []
    prev, t_prev = -1, 0.0
    for j in seq:
        sc, mn, mx = score.insertion(prob, agent, np.array([j]), prev, t_prev, -1, 0.0)
        if mn[0] > mx[0]:
            return float("-inf"), []
        total += float(sc[0])
        times.append(float(mn[0]))
        prev, t_prev = j, float(mn[0])
    return total, times


def optimum(prob: Problem, score: ScoreFunction | None = None) -> tuple[float, list[list[int]]]:
    """``(optimal total score, one optimal path per agent)`` by enumeration (small instances only)."""
    score = score or MitScore()
    n, m, depth = prob.n_agents, prob.n_tasks, prob.max_depth
    if m > 12:
        raise ValueError("exact optimum is for small instances (M <= 12)")
    per_agent: list[dict[int, tuple[float, tuple[int, ...]]]] = []
    for i in range(n):
        comp = [j for j in range(m) if prob.compat[i, j]]
        best: dict[int, tuple[float, tuple[int, ...]]] = {0: (0.0, ())}
        for k in range(1, min(depth, len(comp)) + 1):
            for seq in permutations(comp, k):
                val, _ = sequence_score(prob, score, i, seq)
                if val == float("-inf"):
                    continue
                mask = sum(1 << j for j in seq)
                if mask not in best or val > best[mask][0]:
                    best[mask] = (val, seq)
        per_agent.append(best)
    dp: dict[int, tuple[float, list[tuple[int, ...]]]] = {0: (0.0, [])}
    for i in range(n):
        nxt: dict[int, tuple[float, list[tuple[int, ...]]]] = {}
        for used, (val, seqs) in dp.items():
            for mask, (v, seq) in per_agent[i].items():
                if mask & used:
                    continue
                u = used | mask
                cand = val + v
                if u not in nxt or cand > nxt[u][0]:
                    nxt[u] = (cand, [*seqs, seq])
        dp = nxt
    total, seqs = max(dp.values(), key=lambda e: e[0])
    return float(total), [list(s) for s in seqs]


def sequential_greedy(prob: Problem, score: ScoreFunction | None = None) -> tuple[float, list[list[int]]]:
    """Centralised sequential greedy assignment (SGA): repeatedly give the best (agent, task, slot) insertion.

    With diminishing marginal gains and a connected graph, CBBA converges to this assignment (Choi et al.
    2009, Sec. IV); ties are broken as CBBA does (lower agent, then earliest start, then lower task index).
    """
    from masc.tasking.bundle import EPS, AgentPlan, compute_bids

    score = score or MitScore()
    plans = [AgentPlan() for _ in range(prob.n_agents)]
    taken = np.zeros(prob.n_tasks, dtype=bool)
    total = 0.0
    while True:
        best: tuple[float, int, int, int, float] | None = None
        for i in range(prob.n_agents):
            if len(plans[i].bundle) >= prob.max_depth:
                continue
            bids, slot, start = compute_bids(prob, score, i, plans[i])
            bids = np.where(taken, 0.0, bids)
            if not bids.max() > 0:
                continue
            top = np.flatnonzero(bids == bids.max())
            j = int(top[np.argmin(prob.start[top])])
            if best is None or bids[j] - best[0] > EPS:
                best = (float(bids[j]), i, j, int(slot[j]), float(start[j]))
        if best is None:
            return total, [list(p.path) for p in plans]
        v, i, j, s, t = best
        taken[j] = True
        total += v
        plans[i].path.insert(s, j)
        plans[i].times.insert(s, t)
        plans[i].scores.insert(s, v)
        plans[i].bundle.append(j)
        plans[i].invalidate()
