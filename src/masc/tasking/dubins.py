"""Dubins path lengths (vectorised) and travel-time matrices for flyable fixed-wing schedules.

A Dubins car (Dubins 1957) moves forward at constant speed with curvature bounded by ``1 / r``; the
shortest path between two poses ``(x, y, heading)`` is one of six words: LSL, RSR, LSR, RSL, RLR, LRL
(L/R: arc of radius r turning left/right, S: straight). With ``d = D / r`` (D the distance between the
points), ``phi`` the bearing of the segment (counter-clockwise from East), ``alpha = theta_0 - phi`` and
``beta = theta_1 - phi`` (theta counter-clockwise from East), the normalised lengths are (Shkel &
Lumelsky 2001)::

    LSL  p^2 = 2 + d^2 - 2 cos(a - b) + 2 d (sin a - sin b)
         t = mod(-a + atan2(cos b - cos a, d + sin a - sin b)),  q = mod(b - atan2(...))
    RSR  p^2 = 2 + d^2 - 2 cos(a - b) + 2 d (sin b - sin a)
         t = mod(a - atan2(cos a - cos b, d - sin a + sin b)),   q = mod(-b + atan2(...))
    LSR  p^2 = -2 + d^2 + 2 cos(a - b) + 2 d (sin a + sin b)
         u = atan2(-cos a - cos b, d + sin a + sin b) - atan2(-2, p),  t = mod(-a + u),  q = mod(-b + u)
    RSL  p^2 = -2 + d^2 + 2 cos(a - b) - 2 d (sin a + sin b)
         u = atan2(cos a + cos b, d - sin a - sin b) - atan2(2, p),    t = mod(a - u),   q = mod(b - u)
    RLR  c = (6 - d^2 + 2 cos(a - b) + 2 d (sin a - sin b)) / 8,  p = mod(2 pi - acos c)
         t = mod(a - atan2(cos a - cos b, d - sin a + sin b) + p / 2),  q = mod(a - b - t + p)
    LRL  c = (6 - d^2 + 2 cos(a - b) + 2 d (sin b - sin a)) / 8,  p = mod(2 pi - acos c)
         t = mod(-a - atan2(cos a - cos b, d + sin a - sin b) + p / 2), q = mod(b - a - t + p)

    length = r (t + p + q), the minimum over the feasible words (p^2 >= 0, |c| <= 1).

Altitude changes are flown as a helix over the planar path: ``L3 = sqrt(L^2 + dz^2)``, which is never shorter
than the straight 3-D segment because ``L`` is never shorter than the planar distance.

Symbols -> names: r ``radius_m``; poses ``(x_m, y_m, psi_rad)`` with the foundation's yaw convention
(clockwise from North, :mod:`masc.core.geometry`), converted by ``theta = pi/2 - psi``.

The minimum turn radius of a fixed-wing UAV is ``v / yaw_rate_max``
(:meth:`masc.vehicles.limits.FixedWingLimits.min_turn_radius_m`).

References: L. E. Dubins, "On curves of minimal length with a constraint on average curvature", Am. J.
Math. 79, 1957; A. M. Shkel, V. Lumelsky, "Classification of the Dubins set", Robot. Auton. Syst. 34, 2001.
"""

from __future__ import annotations

import numpy as np

WORDS = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")
TWO_PI = 2.0 * np.pi


def _mod(x: np.ndarray) -> np.ndarray:
    return np.mod(x, TWO_PI)


def dubins_words(
    x0: np.ndarray, y0: np.ndarray, psi0: np.ndarray, x1: np.ndarray, y1: np.ndarray, psi1: np.ndarray, radius_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Normalised ``(t, p, q)`` of all six words, shape (6, ..., 3) (NaN where infeasible), and the lengths (6, ...) m.

    Inputs broadcast together; headings ``psi`` in rad clockwise from North.
    """
    x0, y0, psi0, x1, y1, psi1 = np.broadcast_arrays(*(np.asarray(v, float) for v in (x0, y0, psi0, x1, y1, psi1)))
    r = float(radius_m)
    if not r > 0:
        raise ValueError(f"radius_m must be > 0, got {radius_m}")
    dx, dy = x1 - x0, y1 - y0
    d = np.hypot(dx, dy) / r
    phi = np.arctan2(dy, dx)
    a = _mod((np.pi / 2 - psi0) - phi)
    b = _mod((np.pi / 2 - psi1) - phi)
    sa, sb, ca, cb = np.sin(a), np.sin(b), np.cos(a), np.cos(b)
    cab = np.cos(a - b)
    out = np.full((6, *d.shape, 3), np.nan)
    with np.errstate(invalid="ignore"):
        # LSL
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        ang = np.arctan2(cb - ca, d + sa - sb)
        ok = p2 >= 0
        out[0] = np.where(
            ok[..., None], np.stack([_mod(-a + ang), np.sqrt(np.maximum(p2, 0)), _mod(b - ang)], -1), np.nan
        )
        # RSR
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        ang = np.arctan2(ca - cb, d - sa + sb)
        ok = p2 >= 0
        out[1] = np.where(
            ok[..., None], np.stack([_mod(a - ang), np.sqrt(np.maximum(p2, 0)), _mod(-b + ang)], -1), np.nan
        )
        # LSR
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        p = np.sqrt(np.maximum(p2, 0))
        u = np.arctan2(-ca - cb, d + sa + sb) - np.arctan2(-2.0, p)
        ok = p2 >= 0
        out[2] = np.where(ok[..., None], np.stack([_mod(-a + u), p, _mod(-_mod(b) + u)], -1), np.nan)
        # RSL
        p2 = -2 + d * d + 2 * cab - 2 * d * (sa + sb)
        p = np.sqrt(np.maximum(p2, 0))
        u = np.arctan2(ca + cb, d - sa - sb) - np.arctan2(2.0, p)
        ok = p2 >= 0
        out[3] = np.where(ok[..., None], np.stack([_mod(a - u), p, _mod(b - u)], -1), np.nan)
        # RLR
        c = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8
        ok = np.abs(c) <= 1
        p = _mod(TWO_PI - np.arccos(np.clip(c, -1, 1)))
        t = _mod(a - np.arctan2(ca - cb, d - sa + sb) + p / 2)
        out[4] = np.where(ok[..., None], np.stack([t, p, _mod(a - b - t + p)], -1), np.nan)
        # LRL
        c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8
        ok = np.abs(c) <= 1
        p = _mod(TWO_PI - np.arccos(np.clip(c, -1, 1)))
        t = _mod(-a - np.arctan2(ca - cb, d + sa - sb) + p / 2)
        out[5] = np.where(ok[..., None], np.stack([t, p, _mod(_mod(b) - a - t + p)], -1), np.nan)
    lengths = r * out.sum(axis=-1)
    return out, lengths


def dubins_length(
    x0: np.ndarray | float,
    y0: np.ndarray | float,
    psi0: np.ndarray | float,
    x1: np.ndarray | float,
    y1: np.ndarray | float,
    psi1: np.ndarray | float,
    radius_m: float,
) -> np.ndarray:
    """Shortest Dubins path length, m, between poses (broadcast); headings in rad clockwise from North."""
    _w, lengths = dubins_words(
        np.asarray(x0), np.asarray(y0), np.asarray(psi0), np.asarray(x1), np.asarray(y1), np.asarray(psi1), radius_m
    )
    return np.asarray(np.nanmin(lengths, axis=0))


def dubins_path(
    start: tuple[float, float, float], end: tuple[float, float, float], radius_m: float
) -> tuple[float, str, tuple[float, float, float]]:
    """``(length_m, word, (t, p, q))`` of the shortest path between two poses ``(x_m, y_m, psi_rad)``."""
    w, lengths = dubins_words(
        np.array(start[0]),
        np.array(start[1]),
        np.array(start[2]),
        np.array(end[0]),
        np.array(end[1]),
        np.array(end[2]),
        radius_m,
    )
    k = int(np.nanargmin(lengths))
    t, p, q = (float(v) for v in w[k])
    return float(lengths[k]), WORDS[k], (t, p, q)


def sample_dubins(
    start: tuple[float, float, float], end: tuple[float, float, float], radius_m: float, step_m: float = 20.0
) -> np.ndarray:
    """Points (K, 3) ``(x_m, y_m, psi_rad)`` along the shortest path from ``start`` to ``end``, ``step_m`` apart."""
    length, word, params = dubins_path(start, end, radius_m)
    r = float(radius_m)
    x, y, th = float(start[0]), float(start[1]), np.pi / 2 - float(start[2])
    pts = [(x, y, start[2])]
    for letter, seg in zip(word, params, strict=True):
        seg_len = seg * r
        n = max(1, int(np.ceil(seg_len / step_m)))
        ds = seg_len / n
        for _ in range(n):
            if letter == "S":
                x += ds * np.cos(th)
                y += ds * np.sin(th)
            else:
                sgn = 1.0 if letter == "L" else -1.0
                dth = sgn * ds / r
                x += r * sgn * (np.sin(th + dth) - np.sin(th))
                y += -r * sgn * (np.cos(th + dth) - np.cos(th))
                th += dth
            pts.append((x, y, float(np.pi / 2 - th)))
    del length
    return np.asarray(pts)


def travel_matrices(
    agent_xy: np.ndarray,
    agent_z: np.ndarray,
    agent_psi: np.ndarray,
    agent_radius_m: np.ndarray,
    task_xy: np.ndarray,
    task_z: np.ndarray,
    task_psi: np.ndarray,
) -> tuple[np.ndarray, dict[float, np.ndarray]]:
    """Dubins leg lengths: agent start -> task ``(N, M)`` and, per distinct radius, task -> task ``(M, M)``, m.

    Each task is passed through at its heading ``task_psi`` (rad, clockwise from North): the UAV arrives at
    the task point at that heading and, after its loiter (a circle through the point), leaves it at the same
    heading. Legs include the helical climb ``sqrt(L^2 + dz^2)``.
    """
    ax, ay = agent_xy[:, 0][:, None], agent_xy[:, 1][:, None]
    tx, ty = task_xy[:, 0][None, :], task_xy[:, 1][None, :]
    m = task_xy.shape[0]
    at = np.zeros((agent_xy.shape[0], m))
    for i in range(agent_xy.shape[0]):
        planar = dubins_length(ax[i], ay[i], agent_psi[i], tx[0], ty[0], task_psi, float(agent_radius_m[i]))
        at[i] = np.sqrt(planar**2 + (task_z - agent_z[i]) ** 2)
    tt: dict[float, np.ndarray] = {}
    for r in sorted({float(v) for v in agent_radius_m}):
        planar = dubins_length(
            task_xy[:, 0][:, None], task_xy[:, 1][:, None], task_psi[:, None], tx, ty, task_psi[None, :], r
        )
        tt[r] = np.sqrt(planar**2 + (task_z[:, None] - task_z[None, :]) ** 2)
    return at, tt
