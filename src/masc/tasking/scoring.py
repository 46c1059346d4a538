"""Score functions of CBBA (pluggable): the MIT Scoring_CalcScore.m rule and a path-fuel variant.

Insertion of task j between ``prev`` and ``next`` in agent i's path (MIT Scoring_CalcScore.m)::

    arrival   = a_i + |p_i - q_j| / v_i                                    (first slot)
              = t_prev + d_prev + |q_prev - q_j| / v_i                     (otherwise)
    minStart  = max(s_j, arrival)
    maxStart  = e_j                                                        (last slot)
              = min(e_j, t_next - d_j - |q_j - q_next| / v_i)              (otherwise)
    infeasible when minStart > maxStart
    reward    = c_j * exp(-lambda_j * (minStart - s_j))
    penalty   = f_i * |p_i - q_j|          (constant per agent-task pair: marginal gains diminish)
    score     = reward - penalty,  and the task is scheduled at minStart.

``e_j`` is the latest start time. Insertion never moves the tasks already in the path, so the score of
the other tasks is unchanged and ``score`` is the marginal gain of the insertion.

:class:`PathFuelScore` charges the fuel of the detour instead,
``penalty = f_i * (|q_prev - q_j| + |q_j - q_next| - |q_prev - q_next|)`` (``q_prev = p_i`` in the first
slot, no ``next`` term in the last); its marginal gains are not diminishing, so use it with bid warping
(Choi et al. 2009, Sec. IV-C).

A score function is any object with ``name``, ``diminishing`` and the two methods of :class:`ScoreFunction`,
vectorised over candidate tasks; the same object is used by the agent nodes and by the fast engine. It may
also offer ``slot_kernel(prob, agent, cand)``: a function ``(prev, t_prev, nxt, t_next) -> (score, min_start,
max_start)`` for a fixed agent and candidate set that gathers the per-task arrays once and then evaluates
exactly the same expressions as ``insertion`` (same operations in the same order, so the same bits); the
bundle phase calls it once per slot of the path (see :mod:`masc.tasking.bundle`).

Reference: H.-L. Choi, L. Brunet, J. P. How, "Consensus-Based Decentralized Auctions for Robust Task
Allocation", IEEE Trans. Robotics 25(4), 2009; the MIT Aerospace Controls Lab CBBA Matlab release.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from masc.tasking.problem import Problem


class ScoreFunction(Protocol):
    """Pluggable score: marginal gain and time window of inserting candidate tasks into one slot."""

    name: str
    diminishing: bool

    def insertion(
        self, prob: Problem, agent: int, cand: np.ndarray, prev: int, t_prev: float, nxt: int, t_next: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(score, min_start_s, max_start_s)`` of inserting each task in ``cand`` (K,) into one slot.

        ``prev`` / ``nxt`` are task indices (-1: none, i.e. first / last slot), ``t_prev`` / ``t_next``
        their planned start times, s. Infeasible where ``min_start > max_start``.
        """
        ...

    def reward(self, prob: Problem, tasks: np.ndarray, start_s: np.ndarray) -> np.ndarray:
        """Reward of servicing ``tasks`` (K,) starting at ``start_s`` (K,)."""
        ...


def _window(
    prob: Problem, agent: int, cand: np.ndarray, prev: int, t_prev: float, nxt: int, t_next: float
) -> tuple[np.ndarray, np.ndarray]:
    v = prob.nom_vel[agent]
    if prev < 0:
        arrival = prob.avail[agent] + prob.dist_at[agent, cand] / v
    else:
        arrival = t_prev + prob.duration[prev] + prob.dist_tt[prev, cand] / v
    min_start = np.maximum(prob.start[cand], arrival)
    if nxt < 0:
        max_start = prob.end[cand].astype(float)
    else:
        max_start = np.minimum(prob.end[cand], t_next - prob.duration[cand] - prob.dist_tt[cand, nxt] / v)
    return min_start, max_start


SlotKernel = Callable[[int, float, int, float], tuple[np.ndarray, np.ndarray, np.ndarray]]
"""``(prev, t_prev, nxt, t_next) -> (score, min_start_s, max_start_s)`` over a fixed candidate set."""


class _Gathered:
    """Per-(agent, candidate set) arrays of the score, gathered once.

    ``dist_tt`` is symmetric bit for bit (see :class:`~masc.tasking.problem.Problem`), so the column
    ``dist_tt[cand, nxt]`` is read as the contiguous row ``dist_tt[nxt, cand]``.
    """

    def __init__(self, prob: Problem, agent: int, cand: np.ndarray) -> None:
        self.all = cand.size == prob.n_tasks
        self.cand = cand
        self.v = prob.nom_vel[agent]
        self.dist_at = prob.dist_at[agent, cand]
        self.arrival0 = prob.avail[agent] + self.dist_at / self.v
        self.start = prob.start[cand]
        self.end = prob.end[cand].astype(float)
        self.duration = prob.duration[cand]
        self.value = prob.value[cand]
        self.neg_lam = -prob.lam[cand]
        self.fuel_dist = prob.fuel[agent] * self.dist_at
        self.fuel = prob.fuel[agent]
        self.prob = prob
        self.agent = agent

    def row(self, task: int) -> np.ndarray:
        d = self.prob.dist_tt[task]
        return d if self.all else d[self.cand]

    def window(self, prev: int, t_prev: float, nxt: int, t_next: float) -> tuple[np.ndarray, np.ndarray]:
        """:func:`_window` on the gathered arrays (same expressions)."""
        prob = self.prob
        if prev < 0:
            arrival = self.arrival0
        else:
            arrival = t_prev + prob.duration[prev] + self.row(prev) / self.v
        min_start = np.maximum(self.start, arrival)
        if nxt < 0:
            max_start = self.end
        else:
            max_start = np.minimum(self.end, t_next - self.duration - self.row(nxt) / self.v)
        return min_start, max_start

    def reward(self, min_start: np.ndarray) -> np.ndarray:
        return np.asarray(self.value * np.exp(self.neg_lam * (min_start - self.start)))


class MitScore:
    """Scoring_CalcScore.m: reward discounted from the earliest start, minus fuel * distance from the start."""

    name = "mit"
    diminishing = True

    def slot_kernel(self, prob: Problem, agent: int, cand: np.ndarray) -> SlotKernel:
        """:meth:`insertion` for a fixed agent and candidate set (see the module docstring)."""
        g = _Gathered(prob, agent, cand)

        def kernel(prev: int, t_prev: float, nxt: int, t_next: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            min_start, max_start = g.window(prev, t_prev, nxt, t_next)
            return g.reward(min_start) - g.fuel_dist, min_start, max_start

        return kernel

    def insertion(
        self, prob: Problem, agent: int, cand: np.ndarray, prev: int, t_prev: float, nxt: int, t_next: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        min_start, max_start = _window(prob, agent, cand, prev, t_prev, nxt, t_next)
        score = self.reward(prob, cand, min_start) - prob.fuel[agent] * prob.dist_at[agent, cand]
        return score, min_start, max_start

    def reward(self, prob: Problem, tasks: np.ndarray, start_s: np.ndarray) -> np.ndarray:
        return np.asarray(prob.value[tasks] * np.exp(-prob.lam[tasks] * (start_s - prob.start[tasks])))


class PathFuelScore(MitScore):
    """Reward as MIT, minus fuel * the detour the insertion adds to the path (not diminishing)."""

    name = "path_fuel"
    diminishing = False

    def slot_kernel(self, prob: Problem, agent: int, cand: np.ndarray) -> SlotKernel:
        """:meth:`insertion` for a fixed agent and candidate set (see the module docstring)."""
        g = _Gathered(prob, agent, cand)

        def kernel(prev: int, t_prev: float, nxt: int, t_next: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            min_start, max_start = g.window(prev, t_prev, nxt, t_next)
            d_in = g.dist_at if prev < 0 else g.row(prev)
            if nxt < 0:
                detour = d_in
            else:
                d_pn = prob.dist_at[agent, nxt] if prev < 0 else prob.dist_tt[prev, nxt]
                detour = d_in + g.row(nxt) - d_pn
            return g.reward(min_start) - g.fuel * detour, min_start, max_start

        return kernel

    def insertion(
        self, prob: Problem, agent: int, cand: np.ndarray, prev: int, t_prev: float, nxt: int, t_next: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        min_start, max_start = _window(prob, agent, cand, prev, t_prev, nxt, t_next)
        d_in = prob.dist_at[agent, cand] if prev < 0 else prob.dist_tt[prev, cand]
        if nxt < 0:
            detour = d_in
        else:
            d_pn = prob.dist_at[agent, nxt] if prev < 0 else prob.dist_tt[prev, nxt]
            detour = d_in + prob.dist_tt[cand, nxt] - d_pn
        score = self.reward(prob, cand, min_start) - prob.fuel[agent] * detour
        return score, min_start, max_start


SCORES: dict[str, type[MitScore]] = {"mit": MitScore, "path_fuel": PathFuelScore}


def get_score(name: str) -> ScoreFunction:
    """A built-in score function by name (``mit`` or ``path_fuel``)."""
    if name not in SCORES:
        raise ValueError(f"unknown score {name!r} (one of {sorted(SCORES)})")
    return SCORES[name]()


def mit_score_scalar(
    agent_xyz: tuple[float, float, float],
    avail: float,
    nom_vel: float,
    fuel: float,
    task: dict[str, float],
    prev: dict[str, float] | None = None,
    t_prev: float = 0.0,
    nxt: dict[str, float] | None = None,
    t_next: float = 0.0,
) -> tuple[float, float, float]:
    """Plain-Python Scoring_CalcScore.m for one insertion (documentation and golden tests).

    ``task``, ``prev`` and ``nxt`` are mappings with ``x, y, z, value, start, end, duration, lambda``.
    Returns ``(score, min_start_s, max_start_s)``.
    """
    import math

    def d(a: tuple[float, float, float], b: dict[str, float]) -> float:
        return math.dist(a, (b["x"], b["y"], b["z"]))

    here = (task["x"], task["y"], task["z"])
    if prev is None:
        min_start = max(task["start"], avail + d(agent_xyz, task) / nom_vel)
    else:
        min_start = max(task["start"], t_prev + prev["duration"] + d((prev["x"], prev["y"], prev["z"]), task) / nom_vel)
    if nxt is None:
        max_start = task["end"]
    else:
        max_start = min(task["end"], t_next - task["duration"] - d(here, nxt) / nom_vel)
    reward = task["value"] * math.exp(-task["lambda"] * (min_start - task["start"]))
    return reward - fuel * d(agent_xyz, task), min_start, max_start


def real_score(
    prob: Problem, score: ScoreFunction, paths: list[list[int]], times: list[list[float]]
) -> tuple[float, np.ndarray, np.ndarray]:
    """Score of the plan as flown: rewards at the planned starts minus fuel * path length actually flown.

    Returns ``(total, reward per agent (N,), path length per agent (N,) in m)``. This is the figure to compare
    with an optimum; the MIT bid total counts the fuel of each task from the start position (a bound used only
    to make gains diminish).
    """
    rewards = np.zeros(prob.n_agents)
    lengths = np.zeros(prob.n_agents)
    for i, (p, t) in enumerate(zip(paths, times, strict=True)):
        if not p:
            continue
        idx = np.asarray(p, dtype=int)
        rewards[i] = float(score.reward(prob, idx, np.asarray(t, float)).sum())
        lengths[i] = prob.dist_at[i, idx[0]] + float(prob.dist_tt[idx[:-1], idx[1:]].sum())
    return float((rewards - prob.fuel * lengths).sum()), rewards, lengths
