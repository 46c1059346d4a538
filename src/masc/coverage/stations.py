"""Station set of the whole cluster: the phase-averaged covered area, maximised on board.

The distributed iteration (:mod:`masc.coverage.agent`) only ascends to a local optimum; from the common
start broadcast each UAV can also run, on board, a deterministic optimisation of the whole station set
(same inputs, same algorithm, same result on every UAV: no extra messages). With the phase-synchronised
loiter every disk centre is its station shifted by the common offset ``o(psi) = R_n u(psi)``, so the
figure of merit is the covered share of the area averaged over the loiter phase,

    A(s_1..s_n) = (1 / K) sum_k  |{q in Q : min_i ||q - s_i - o_k|| <= Rc}| / |Q|,

evaluated on a grid of cell ``h`` with ``K`` phases and smoothed by a logistic step of width ``w`` (so a
derivative-free local search sees a slope), subject to connectivity of the planned station graph: the
longest edge of the Euclidean minimum spanning tree must not exceed the link reach ``R``. The constraint
enters as a quadratic penalty ``mu max(0, L_mst - R)^2``. Powell's method is started from rings of ``n - 1``
stations at ``0.95 R`` around one at the area's centre (the ring and the ring turned by half a slot);
the best start is polished on a finer grid (cell ``polish_cell``), and each result is pulled back to the
reach exactly (contracted about its centroid until ``L_mst <= R``); the best feasible set, ``first``
included, wins. Stations are then assigned to UAVs minimising the longest, then the total, distance
(exhaustive for ``n <= 7``, greedy otherwise).

Symbols -> names: ``s_i`` ``stations``; ``R_n`` ``r_loiter``; ``Rc`` ``radius``; ``R`` ``reach``;
``h`` ``cell``; ``w`` ``soft``; ``mu`` ``penalty``.
Reference: the disk-covering problem, e.g. J. Cortes, F. Bullo, SIAM J. Control Optim. 44(5), 2005;
M. J. D. Powell, Computer J. 7(2), 1964.
"""

from __future__ import annotations

from itertools import permutations

import numpy as np
from scipy.optimize import minimize
from shapely.geometry.base import BaseGeometry

from masc.coverage.voronoi import coverage_grid


def mst_longest(stations: np.ndarray) -> float:
    """Longest edge (m) of the Euclidean minimum spanning tree of stations (n, 2)."""
    s = np.asarray(stations, float).reshape(-1, 2)
    n = len(s)
    if n < 2:
        return 0.0
    d = np.hypot(s[:, None, 0] - s[None, :, 0], s[:, None, 1] - s[None, :, 1])
    # Prim's algorithm on the dense matrix: every minimum spanning tree has the same longest edge, and for
    # the handful of stations here this is far cheaper than a sparse-graph routine's validation
    reached = np.zeros(n, bool)
    reached[0] = True
    link = d[0].copy()  # shortest link from the tree to each station
    longest = 0.0
    for _ in range(n - 1):
        link[reached] = np.inf
        j = int(np.argmin(link))
        longest = max(longest, float(link[j]))
        reached[j] = True
        link = np.minimum(link, d[j])
    return longest


def phase_coverage(
    stations: np.ndarray, grid: np.ndarray, radius: float, offsets: np.ndarray, soft: float | None = None
) -> float:
    """Covered share of the grid points (m, 2) averaged over common offsets (K, 2); logistic if ``soft``."""
    s = np.asarray(stations, float).reshape(-1, 2)
    c = s[None, :, :] + np.asarray(offsets, float).reshape(-1, 1, 2)  # (K, n, 2): the disks at each offset
    gx, gy = grid[None, :, 0], grid[None, :, 1]
    d2 = np.full((len(c), len(grid)), np.inf)  # (K, m): all offsets at once, nearest disk centre squared
    for j in range(s.shape[0]):
        dx, dy = gx - c[:, j, 0:1], gy - c[:, j, 1:2]
        np.minimum(d2, dx * dx + dy * dy, out=d2)
    d = np.sqrt(d2)
    if soft is None:
        shares = (d <= radius).mean(axis=1)
    else:
        with np.errstate(over="ignore"):  # far from every disk the logistic is 0: exp overflows to inf on purpose
            shares = (1 / (1 + np.exp((d - radius) / soft))).mean(axis=1)
    total = 0.0
    for share in shares:  # summed in offset order, as one offset at a time
        total += float(share)
    return total / len(offsets)


def contract_to_reach(stations: np.ndarray, reach: float) -> np.ndarray:
    """Stations (n, 2) contracted about their centroid until the MST link is ``<= reach``."""
    s = np.asarray(stations, float).reshape(-1, 2)
    c = s.mean(axis=0)
    for _ in range(60):
        if mst_longest(s) <= reach:
            break
        s = c + (s - c) * 0.995
    return s


def optimise_stations(
    area: BaseGeometry,
    first: np.ndarray,
    radius: float,
    reach: float,
    r_loiter: float,
    cell: float = 40.0,  # for a 1 km square; cell, soft and penalty scale with sqrt(|Q|)
    phases: int = 6,
    soft: float = 8.0,
    penalty: float = 0.01,
    max_iter: int = 2500,
    local: bool = False,
    polish_cell: float = 20.0,
) -> np.ndarray:
    """Best station set (n, 2) found from ring starts, or from ``first`` (n, 2) only when ``local``."""
    first = np.asarray(first, float).reshape(-1, 2)
    n = len(first)
    scale = float(np.sqrt(area.area)) / 1000.0  # the constants are for a 1 km square; scale them
    cell, soft, penalty = cell * scale, soft * scale, penalty / scale**2
    grid = coverage_grid(area, cell)
    ang = 2 * np.pi * np.arange(phases) / phases
    offsets = r_loiter * np.column_stack([-np.cos(ang), np.sin(ang)]) if r_loiter > 0 else np.zeros((1, 2))
    hub = area.centroid if area.contains(area.centroid) else area.representative_point()
    centre = np.array([hub.x, hub.y])
    starts = [] if n >= 4 and not local else [first]
    if n >= 4 and not local:
        for turn in (0.0, np.pi / (n - 1)):  # the ring and the ring turned by half a slot
            for rho in (0.95 * reach,):
                a = np.pi / 2 + turn + 2 * np.pi * np.arange(n - 1) / (n - 1)
                ring = centre + rho * np.column_stack([np.cos(a), np.sin(a)])
                starts.append(np.vstack([ring, centre]))

    def cost(x: np.ndarray) -> float:
        excess = max(0.0, mst_longest(x) - reach)
        return -phase_coverage(x, grid, radius, offsets, soft) + penalty * excess * excess

    best = contract_to_reach(first, reach)
    best_val = phase_coverage(best, grid, radius, offsets)
    for x0 in starts:
        r = minimize(cost, x0.ravel(), method="Powell", options={"maxiter": max_iter, "xtol": scale, "ftol": 1e-6})
        cand = contract_to_reach(r.x, reach)
        val = phase_coverage(cand, grid, radius, offsets)
        if val > best_val + 1e-9:
            best, best_val = cand, val
    if local or polish_cell <= 0:
        return best
    # polish the winner on a finer grid: the coarse grid finds the basin fast, the fine one its floor
    fine = coverage_grid(area, polish_cell * scale)

    def fine_cost(x: np.ndarray) -> float:
        excess = max(0.0, mst_longest(x) - reach)
        return -phase_coverage(x, fine, radius, offsets, soft) + penalty * excess * excess

    r = minimize(fine_cost, best.ravel(), method="Powell", options={"maxiter": 600, "xtol": scale, "ftol": 1e-7})
    cand = contract_to_reach(r.x, reach)
    if phase_coverage(cand, fine, radius, offsets) > phase_coverage(best, fine, radius, offsets) + 1e-9:
        best = cand
    return best


def assign(starts: np.ndarray, stations: np.ndarray) -> np.ndarray:
    """Permutation ``perm`` (UAV k gets ``stations[perm[k]]``) minimising the longest, then total, distance."""
    a = np.asarray(starts, float).reshape(-1, 2)
    b = np.asarray(stations, float).reshape(-1, 2)
    d = np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1])
    n = len(a)
    if n <= 7:
        best: tuple[int, ...] = tuple(range(n))
        best_cost = (np.inf, np.inf)
        for cand in permutations(range(n)):
            vals = d[np.arange(n), cand]
            c = (round(float(vals.max()), 6), float(vals.sum()))
            if c < best_cost:
                best, best_cost = cand, c
        return np.asarray(best)
    perm = -np.ones(n, int)
    free = set(range(n))
    for k in np.argsort(-d.min(axis=1)):
        j = min(free, key=lambda j: d[k, j])
        perm[k] = j
        free.remove(j)
    return perm
