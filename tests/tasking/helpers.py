"""Instance and graph generators shared by the tasking tests."""

from __future__ import annotations

import numpy as np

from masc.tasking import Problem, adjacency_for
from masc.tasking.instances import mit_like


def mit_instance(n: int, m: int, seed: int, depth: int = 3, spread_s: float = 100.0) -> Problem:
    """A MainTestScript-like instance: two agent and two task types by halves, unit world."""
    return mit_like(n, m, seed, depth, spread_s)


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
