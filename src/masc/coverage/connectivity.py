"""Connectivity maintenance: keep the links of a local spanning subgraph, move inside link-preserving disks.

Kept links. Among the links an agent can confirm (both ends hear each other and their stations are within
``R = range - margin``), agent ``i`` keeps the relative-neighbourhood-graph (RNG) links: ``(i, j)`` is kept
unless a common neighbour ``k`` is closer to both, ``max(d_ik, d_jk) < d_ij``. The RNG of a connected disk
graph is connected, and both ends of a link take the same decision because the witness ``k`` is heard by
both (each agent broadcasts the ids it hears).

Link-preserving disks. With the stations ``s_i, s_j`` of a kept link known to both ends (the same snapshot),
agent ``i`` restricts its next station to the disk ``||x - m_ij|| <= R / 2`` around the midpoint
``m_ij = (s_i + s_j) / 2``; ``j`` does the same, so ``||s_i' - s_j'|| <= R`` after the simultaneous move
(triangle inequality) and every kept link, hence the graph, survives the step. The desired move is projected
onto the intersection of the disks (Dykstra's alternating projections) and then clipped on the segment from
the current station, which always lies in every disk.

Reference: M. Ji, M. Egerstedt, "Distributed coordination control of multiagent systems while preserving
connectedness", IEEE T-RO 23(4), 2007; the RNG: G. Toussaint, Pattern Recognition 12, 1980.

Symbols -> names: ``R`` ``reach``; ``m_ij`` ``midpoints``; ``s_i`` ``own``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np


def rng_keep(
    own_id: int,
    own: np.ndarray,
    neighbours: Mapping[int, np.ndarray],
    heard_by: Mapping[int, frozenset[int]],
    reach: float,
) -> list[int]:
    """Ids of the RNG links agent ``own_id`` keeps.

    Parameters
    ----------
    own : (2,) own station, m
    neighbours : id -> (2,) station of each heard neighbour, m
    heard_by : id -> ids that neighbour hears (from its broadcast)
    reach : longest link that may be kept, m
    """
    keep = []
    for j, sj in neighbours.items():
        dij = float(np.hypot(*(own - sj)))
        if dij > reach:
            continue
        witness = False
        for k, sk in neighbours.items():
            if k == j or k not in heard_by.get(j, frozenset()):
                continue
            if max(float(np.hypot(*(own - sk))), float(np.hypot(*(sj - sk)))) < dij:
                witness = True
                break
        if not witness:
            keep.append(j)
    return keep


def project_to_disks(target: np.ndarray, centres: np.ndarray, radius: float, iterations: int = 60) -> np.ndarray:
    """Approximate Euclidean projection of ``target`` onto the intersection of disks (Dykstra)."""
    x = np.asarray(target, float).copy()
    c = np.asarray(centres, float).reshape(-1, 2)
    if len(c) == 0:
        return x
    incr = np.zeros_like(c)
    for _ in range(iterations):
        moved = 0.0
        for k in range(len(c)):
            y = x + incr[k]
            d = y - c[k]
            n = float(np.hypot(*d))
            p = y if n <= radius else c[k] + d * (radius / n)
            incr[k] = y - p
            moved = max(moved, float(np.hypot(*(p - x))))
            x = p
        if moved < 1e-6:
            break
    return x


def clip_to_disks(start: np.ndarray, goal: np.ndarray, centres: np.ndarray, radius: float) -> np.ndarray:
    """The point ``start + lam (goal - start)`` with the largest ``lam in [0, 1]`` inside every disk.

    ``start`` must lie in every disk (it does for link-preserving disks), so the result always does.
    """
    s = np.asarray(start, float)
    g = np.asarray(goal, float)
    d = g - s
    lam = 1.0
    for c in np.asarray(centres, float).reshape(-1, 2):
        f = s - c
        a = float(d @ d)
        if a < 1e-18:
            continue
        b = 2.0 * float(f @ d)
        cc = float(f @ f) - radius * radius
        disc = b * b - 4 * a * cc
        if disc < 0:
            lam = 0.0
            continue
        root = (-b + np.sqrt(disc)) / (2 * a)
        lam = min(lam, max(0.0, float(root)))
    return s + lam * d


def constrained_step(own: np.ndarray, desired: np.ndarray, partners: np.ndarray, reach: float) -> np.ndarray:
    """Next station: ``desired`` moved into the link-preserving disks of the kept partners' stations.

    Parameters
    ----------
    own : (2,) current station
    desired : (2,) wanted next station
    partners : (k, 2) stations of the kept links (same snapshot as ``own``)
    reach : link length to preserve, m
    """
    partners = np.asarray(partners, float).reshape(-1, 2)
    if len(partners) == 0:
        return np.asarray(desired, float)
    mids = 0.5 * (partners + np.asarray(own, float)[None, :])
    r = 0.5 * reach * (1 - 1e-9)
    proj = project_to_disks(desired, mids, r)
    return clip_to_disks(own, proj, mids, r)
