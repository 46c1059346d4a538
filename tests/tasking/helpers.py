"""Instance and graph generators shared by the tasking tests."""

from __future__ import annotations

import numpy as np

from masc.tasking import Problem, adjacency_for, make_problem


def mit_instance(n: int, m: int, seed: int, depth: int = 3, spread_s: float = 100.0) -> Problem:
    """A MainTestScript-like instance: two agent and two task types by halves, unit world, tight windows."""
    rng = np.random.default_rng(seed)
    a = np.c_[rng.uniform(-2, 2.5, n), rng.uniform(-1.5, 5.5, n), np.zeros(n)]
    t = np.c_[rng.uniform(-2, 2.5, m), rng.uniform(-1.5, 5.5, m), rng.uniform(0, 2, m)]
    at = np.where(np.arange(1, n + 1) / n <= 0.5, 0, 1)
    tt = np.where(np.arange(1, m + 1) / m <= 0.5, 0, 1)
    dur = np.where(tt == 0, 200.0, 600.0)
    st = rng.uniform(0, spread_s, m)
    return make_problem(a, t, at[:, None] == tt[None, :], depth, start=st, end=st + dur, duration=dur)


def graph(kind: str, n: int, seed: int = 0) -> np.ndarray:
    """full, ring, line, star, or rgg (random geometric, range = longest edge of the spanning tree: connected)."""
    if kind != "rgg":
        return adjacency_for(kind, n)
    rng = np.random.default_rng(seed + 991)
    p = rng.uniform(0, 1, (n, 2))
    d = np.sqrt(((p[:, None] - p[None]) ** 2).sum(-1))
    # Prim: longest edge of the minimum spanning tree
    inside = [0]
    longest = 0.0
    while len(inside) < n:
        rest = [j for j in range(n) if j not in inside]
        sub = d[np.ix_(inside, rest)]
        k = np.unravel_index(np.argmin(sub), sub.shape)
        longest = max(longest, float(sub[k]))
        inside.append(rest[k[1]])
    return adjacency_for("range", n, positions=np.c_[p, np.zeros(n)], range_m=longest + 1e-12)
