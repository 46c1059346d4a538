"""Where each UAV is over time when it flies its schedule (for the CSG link check, plots and animations).

A schedule is a list of visits ``(xyz, psi, start_s, duration_s)`` in time order. The UAV waits at its start
pose until ``avail``; for each visit it leaves when the previous service ends, flies the leg (Dubins path
with its turn radius, or a straight line) at its cruise speed, waits (loiters) at the visit point until the
start and stays for the duration; after the last visit it stays there. A lost UAV is not alive after its
loss time. Positions are sampled on a time grid ``t_s``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from masc.vehicles.dubins import sample_path


@dataclass(frozen=True)
class Visit:
    """One service of a schedule."""

    xyz: tuple[float, float, float]
    psi: float
    start_s: float
    duration_s: float
    label: str = ""


def leg_points(
    p0: np.ndarray, psi0: float, p1: np.ndarray, psi1: float, radius_m: float, mode: str, step_m: float = 25.0
) -> np.ndarray:
    """Points (K, 3) of the leg from ``p0`` to ``p1`` (x, y, z in m), altitude interpolated."""
    if mode == "dubins":
        pts = sample_path((float(p0[0]), float(p0[1]), psi0), (float(p1[0]), float(p1[1]), psi1), radius_m, step_m)
        xy = pts[:, :2]
    else:
        n = max(2, int(np.ceil(np.linalg.norm(p1[:2] - p0[:2]) / step_m)) + 1)
        xy = np.linspace(p0[:2], p1[:2], n)
    seg = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
    frac = seg / seg[-1] if seg[-1] > 0 else np.zeros_like(seg)
    z = p0[2] + frac * (p1[2] - p0[2])
    return np.c_[xy, z]


def flown_path(
    start_xyz: np.ndarray, start_psi: float, visits: list[Visit], radius_m: float, mode: str
) -> list[np.ndarray]:
    """The legs (one (K, 3) array each) from the start through every visit."""
    legs = []
    p, psi = np.asarray(start_xyz, float), float(start_psi)
    for v in visits:
        q = np.asarray(v.xyz, float)
        legs.append(leg_points(p, psi, q, v.psi, radius_m, mode))
        p, psi = q, v.psi
    return legs


def positions(
    t_s: np.ndarray,
    start_xyz: np.ndarray,
    start_psi: float,
    avail_s: float,
    vel_m_s: float,
    visits: list[Visit],
    radius_m: float,
    mode: str,
    lost_at_s: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Positions ``(T, 3)`` and alive flags ``(T,)`` on the grid ``t_s``."""
    t_s = np.asarray(t_s, float)
    out = np.repeat(np.asarray(start_xyz, float)[None], t_s.size, axis=0)
    free = float(avail_s)
    for leg, v in zip(flown_path(start_xyz, start_psi, visits, radius_m, mode), visits, strict=True):
        seg = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(leg, axis=0), axis=1))]
        dist = (t_s - free) * vel_m_s
        moving = t_s >= free
        if seg[-1] > 0:
            s = np.clip(dist, 0.0, seg[-1])
            for ax in range(3):
                out[moving, ax] = np.interp(s[moving], seg, leg[:, ax])
        else:
            out[moving] = leg[-1]
        free = v.start_s + v.duration_s
    alive = np.ones(t_s.size, dtype=bool) if lost_at_s is None else t_s < lost_at_s
    return out, alive
