"""Recovery flights in which every survivor may take its own loiter phase, within the slack of its links.

With one shared loiter clock the survivors move as a rigid, rotating body: a UAV that flies straight for
``ell`` metres falls ``ell / R_n`` radians behind the clock, so every mover has to lose the same phase
(mod 2 pi), and a reconfiguration that moves UAVs in different directions waits up to one loiter period
(69 s at ``R_n`` = 110 m). This module lets each UAV keep its own clock ``psi_i(t) = psi_0i + omega t``
(the same ``omega`` for all) where the links allow it.

Two UAVs on stations ``d`` apart, loitering with clocks ``Delta`` apart, are at
``d + R_n (u(psi + Delta) - u(psi))`` from each other: a vector of constant length
``2 R_n sin(|Delta| / 2)`` rotating about ``d``. Their link holds in every phase iff

.. math:: |d| + 2 R_n \\sin(|\\Delta| / 2) \\le R', \\qquad
          |\\Delta| \\le \\delta = 2 \\arcsin\\frac{R' - |d|}{2 R_n}.

Connectivity needs a spanning tree of such links only, so on the Euclidean minimum spanning tree of the
new stations every UAV may take any clock within ``delta`` of its tree parent's. For each assignment of
UAVs to stations the earliest on-time Dubins rendezvous of every UAV with every station under every
candidate clock is tabulated (:func:`arrival_table`; a UAV's candidates are ``clocks`` evenly spaced
phases plus its current clock, under which a UAV that keeps its station needs no leg), and a dynamic
programme over the tree chooses the clocks that minimise the latest arrival (:func:`best_phasing`):

.. math:: f_j(c) = \\max\\Big(\\tau_j(c),\\ \\max_{k \\in ch(j)} \\min_{|c' - c| \\le \\delta_{jk}} f_k(c')\\Big),
          \\qquad \\tau^* = \\min_c f_{root}(c).

The best few plans (per station set) are returned; the caller ranks them with the same planned coverage
and connectivity score as the synchronised ones (:func:`masc.coverage.deploy.plan_score`), which samples
the real, possibly out-of-phase, planned positions.

Symbols -> names: ``R_n`` ``prm.loiter_radius``; ``R'`` ``prm.check_range``; ``delta`` :func:`phase_window`;
``tau_j(c)`` ``table[uav, station, clock]``; ``f_j`` the DP values.
Reference: the synchronised loiter and rendezvous of :mod:`masc.coverage.deploy`; dynamic programming on
trees, e.g. R. Bellman, "Dynamic Programming", 1957.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import permutations

import numpy as np
from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree

from masc.core.geometry import wrap_pi
from masc.coverage.deploy import DeploymentPlan, DeployParams, Leg, LoiterClock, Track, rendezvous_leg

LEG_HORIZON_S = 100.0
"""Longest leg considered (s); a slower rendezvous is no recovery."""


def phase_window(distance: float | np.ndarray, check_range: float, radius: float) -> np.ndarray:
    """Largest clock difference (rad) that keeps a link of station ``distance`` (m) within ``check_range``
    in every loiter phase (``radius`` the loiter radius); negative when even synchronised loiters fail."""
    slack = np.asarray(check_range - np.asarray(distance, float))
    out = 2 * np.arcsin(np.clip(slack / (2 * radius), 0.0, 1.0))
    return np.where(slack < 0, -1.0, out)


def tree_edges(stations: np.ndarray) -> list[tuple[int, int]]:
    """(parent, child) edges of the Euclidean minimum spanning tree of ``stations`` (n, 2), rooted at 0,
    parents before children."""
    s = np.asarray(stations, float)
    n = len(s)
    if n < 2:
        return []
    d = np.hypot(s[:, None, 0] - s[None, :, 0], s[:, None, 1] - s[None, :, 1])
    d = np.where(d > 0, d, 1e-9) - np.eye(n) * 1e-9
    tree = minimum_spanning_tree(d)
    tree = tree + tree.T
    order, pred = breadth_first_order(tree, 0, directed=False, return_predecessors=True)
    return [(int(pred[k]), int(k)) for k in order[1:]]


def arrival_table(
    poses: dict[int, tuple[np.ndarray, float]],
    stations: np.ndarray,
    clocks: np.ndarray,
    t0: float,
    prm: DeployParams,
) -> tuple[np.ndarray, list[list[list[Leg]]]]:
    """Arrival times (n_uav, n_station, C) after ``t0`` (inf when no on-time leg) and the legs.

    ``clocks`` (n_uav, C): each UAV's candidate clock phases ``psi_0`` (rad).
    """
    ids = sorted(poses)
    omega = prm.v / prm.loiter_radius
    tab = np.full((len(ids), len(stations), clocks.shape[1]), np.inf)
    legs: list[list[list[Leg]]] = []
    for a, i in enumerate(ids):
        row: list[list[Leg]] = []
        for b, s in enumerate(stations):
            cell = []
            for c, psi0 in enumerate(clocks[a]):
                clock = LoiterClock(float(psi0), omega, prm.loiter_radius)
                leg = rendezvous_leg(
                    poses[i][0], poses[i][1], t0, s, clock, prm.v, prm.r_turn, prm.dt, horizon_s=LEG_HORIZON_S
                )
                if leg.on_time:
                    tab[a, b, c] = leg.t_arrive - t0
                cell.append(leg)
            row.append(cell)
        legs.append(row)
    return tab, legs


def best_phasing(
    times: np.ndarray, clocks: np.ndarray, edges: Sequence[tuple[int, int]], windows: dict[tuple[int, int], float]
) -> tuple[float, np.ndarray]:
    """Latest arrival (s) and the clock index per station minimising it (the tree DP of the module docstring).

    ``times`` (n, C): arrival of the UAV assigned to each station under each of its candidate ``clocks``
    (n, C) (rad); ``edges`` (parent, child) of the station tree, parents first; ``windows[(p, c)]`` the
    clock difference allowed on each edge (rad).
    """
    n = len(times)
    f = times.copy()
    choice: dict[tuple[int, int], np.ndarray] = {}
    for p, k in reversed(edges):
        diff = np.abs(wrap_pi(clocks[p][:, None] - clocks[k][None, :]))
        ok = diff <= windows[(p, k)] + 1e-9  # (C_p, C_k)
        masked = np.where(ok, f[k][None, :], np.inf)
        choice[(p, k)] = np.argmin(masked, axis=1)
        f[p] = np.maximum(f[p], masked.min(axis=1))
    pick = np.zeros(n, int)
    pick[0] = int(np.argmin(f[0]))
    for p, k in edges:
        pick[k] = int(choice[(p, k)][pick[p]])
    return float(f[0][pick[0]]), pick


def desynchronised_plans(
    poses: dict[int, tuple[np.ndarray, float]],
    own_clocks: dict[int, float],
    station_sets: Sequence[np.ndarray],
    t0: float,
    prm: DeployParams,
    clocks: int = 36,
    keep: int = 2,
) -> list[DeploymentPlan]:
    """The ``keep`` plans per station set (n, 2) with the earliest latest arrival, every UAV on its own clock.

    ``own_clocks``: each UAV's current clock phase; it is always a candidate, so a UAV that keeps its
    station and clock flies no leg.
    """
    ids = sorted(poses)
    n = len(ids)
    grid = 2 * np.pi * np.arange(clocks) / clocks
    cand = np.array([[own_clocks[i], *grid] for i in ids])  # (n, C)
    omega = prm.v / prm.loiter_radius
    plans: list[DeploymentPlan] = []
    for stations in station_sets:
        st = np.asarray(stations, float)
        tab, legs = arrival_table(poses, st, cand, t0, prm)
        edges = tree_edges(st)
        windows = {
            (p, k): float(phase_window(np.hypot(*(st[p] - st[k])), prm.check_range, prm.loiter_radius))
            for p, k in edges
        }
        if any(w < 0 for w in windows.values()):
            continue  # the set itself is not connected at the check range
        scored = []
        for perm in permutations(range(n)):
            uav_at = np.argsort(perm)  # station j is flown by UAV uav_at[j]
            worst, pick = best_phasing(tab[uav_at, np.arange(n)], cand[uav_at], edges, windows)
            if np.isfinite(worst):
                scored.append((worst, perm, pick))
        scored.sort(key=lambda s: s[0])
        for _, perm, pick in scored[:keep]:
            tracks = {}
            for a, i in enumerate(ids):
                j = perm[a]
                c = int(pick[j])
                tracks[i] = Track((legs[a][j][c],), LoiterClock(float(cand[a][c]), omega, prm.loiter_radius))
            root = ids[int(np.argsort(perm)[0])]
            plans.append(DeploymentPlan(tracks[root].clock, tracks))
    return plans
