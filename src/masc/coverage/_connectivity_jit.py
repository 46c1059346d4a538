"""Compiled connectivity check of candidate deployment plans: :func:`masc.coverage.deploy.disconnected_mask`.

Imported only through :func:`masc.core.compiled.compiled_or_none` (when numba is installed). The numpy version
stays the reference; ``tests/airnet/test_compiled_connectivity.py`` checks that both give the same masks. The
planner checks tens of candidate sets of n tracks at hundreds of sample times each; the numpy version builds
the whole ``(P, n, n, K)`` adjacency and grows reachability ``n - 1`` times over it, where a search from node 0
per sample stops as soon as every node is reached.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from masc.core.compiled import import_numba

numba = import_numba()


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def disconnected_mask_compiled(xy: Any, reach: float) -> Any:
    """(P, K) bool: candidate set p is disconnected at sample k (links ``hypot <= reach``), ``xy`` (P, n, K, 2)."""
    p_count, n, k_count, _ = xy.shape
    out = np.zeros((p_count, k_count), np.bool_)
    seen = np.zeros(n, np.bool_)
    stack = np.zeros(n, np.int64)
    for p in range(p_count):
        for k in range(k_count):
            seen[:] = False
            seen[0] = True
            stack[0] = 0
            top = 1
            count = 1
            while top > 0 and count < n:
                top -= 1
                i = stack[top]
                xi = xy[p, i, k, 0]
                yi = xy[p, i, k, 1]
                for j in range(n):
                    if not seen[j] and math.hypot(xi - xy[p, j, k, 0], yi - xy[p, j, k, 1]) <= reach:
                        seen[j] = True
                        stack[top] = j
                        top += 1
                        count += 1
            out[p, k] = count < n
    return out


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def conflict_mask_compiled(xy: Any, separation: float, slack: float) -> Any:
    """(P, K) bool: some pair of set p is closer at sample k than ``min(separation, the farthest apart it has
    been so far) - slack`` (``xy`` (P, n, K, 2)); :func:`masc.coverage.deploy.conflict_mask_numpy`."""
    p_count, n, k_count, _ = xy.shape
    out = np.zeros((p_count, k_count), np.bool_)
    for p in range(p_count):
        for i in range(n):
            for j in range(i + 1, n):
                widest = 0.0
                for k in range(k_count):
                    d = math.hypot(xy[p, i, k, 0] - xy[p, j, k, 0], xy[p, i, k, 1] - xy[p, j, k, 1])
                    widest = max(widest, d)
                    if d < min(separation, widest) - slack:
                        out[p, k] = True
    return out
