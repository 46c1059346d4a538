"""Dubins paths (vectorised) and the phase-synchronised loiter rendezvous of a fixed-wing UAV.

A UAV flying at constant speed ``v`` with turn rate at most ``omega`` has turn radius ``r = v / omega``;
the shortest path between two poses is a Dubins path, one of ``LSL, RSR, LSR, RSL, RLR, LRL`` (arcs of
radius ``r`` and a straight or a third arc). With ``alpha = theta_0 - phi``, ``beta = theta_1 - phi``,
``phi = atan2(dy, dx)`` and ``d = D / r`` (Shkel & Lumelsky 2001), e.g. for LSL

    p^2 = 2 + d^2 - 2 cos(alpha - beta) + 2 d (sin alpha - sin beta),
    t = mod(-alpha + atan2(cos beta - cos alpha, d + sin alpha - sin beta)),  q = mod(beta - atan2(...)),

and the length is ``r (t + p + q)``. Every candidate is checked by integrating its three segments in closed
form; a candidate whose end pose misses the goal is discarded.

Loiter and rendezvous. At its station ``s`` a UAV circles clockwise (yaw ``psi`` increasing at ``omega``) on
the circle of radius ``r`` around ``s``; its position there is ``s + r u(psi)`` with
``u(psi) = (-cos psi, sin psi)`` (the centre lies to the right of the heading). All UAVs share the reference
yaw ``psi_ref(t) = psi_0 + omega t`` (a common clock, no messages), so loitering UAVs keep the same offset
``r u(psi_ref)``: their relative positions equal their stations' and loitering does not stretch a link.
To join, a UAV flies the shortest Dubins path to the moving loiter point ``T(t + tau)`` with heading
``psi_ref(t + tau)``, for the smallest ``tau`` with ``length(tau) <= v tau + tol`` (it arrives on time);
this is re-planned every control step and only the first segment is flown (receding horizon).

Frames: planning uses the mathematical frame (``theta`` counter-clockwise from East); yaw ``psi`` is
clockwise from North, so ``theta = pi/2 - psi`` and a yaw-increasing turn is an ``R`` arc.

Reference: L. E. Dubins, Amer. J. Math. 79, 1957; A. M. Shkel, V. Lumelsky, "Classification of the Dubins
set", Robotics and Autonomous Systems 34, 2001.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TWO_PI = 2.0 * np.pi
TYPES = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")


def _mod(x: np.ndarray) -> np.ndarray:
    return np.mod(x, TWO_PI)


def _candidates(alpha: np.ndarray, beta: np.ndarray, d: np.ndarray) -> np.ndarray:
    """(6, n, 3) normalised segment lengths (t, p, q) of each type; NaN where a type does not exist."""
    sa, sb, ca, cb = np.sin(alpha), np.sin(beta), np.cos(alpha), np.cos(beta)
    cab = np.cos(alpha - beta)
    n = alpha.shape[0]
    out = np.full((6, n, 3), np.nan)
    with np.errstate(invalid="ignore"):
        # LSL
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        tmp = np.arctan2(cb - ca, d + sa - sb)
        out[0] = np.stack([_mod(-alpha + tmp), np.sqrt(p2), _mod(beta - tmp)], axis=1)
        out[0][p2 < 0] = np.nan
        # RSR
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        tmp = np.arctan2(ca - cb, d - sa + sb)
        out[1] = np.stack([_mod(alpha - tmp), np.sqrt(p2), _mod(-beta + tmp)], axis=1)
        out[1][p2 < 0] = np.nan
        # LSR
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        p = np.sqrt(p2)
        tmp = np.arctan2(-ca - cb, d + sa + sb) - np.arctan2(-2.0, p)
        out[2] = np.stack([_mod(-alpha + tmp), p, _mod(-beta + tmp)], axis=1)
        out[2][~(p2 >= 0)] = np.nan
        # RSL
        p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
        p = np.sqrt(p2)
        tmp = np.arctan2(ca + cb, d - sa - sb) - np.arctan2(2.0, p)
        out[3] = np.stack([_mod(alpha - tmp), p, _mod(beta - tmp)], axis=1)
        out[3][~(p2 >= 0)] = np.nan
        # RLR
        c = (6.0 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8.0
        p = _mod(TWO_PI - np.arccos(c))
        t = _mod(alpha - np.arctan2(ca - cb, d - sa + sb) + p / 2.0)
        out[4] = np.stack([t, p, _mod(alpha - beta - t + p)], axis=1)
        out[4][~(np.abs(c) <= 1)] = np.nan
        # LRL
        c = (6.0 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8.0
        p = _mod(TWO_PI - np.arccos(c))
        t = _mod(-alpha - np.arctan2(ca - cb, d + sa - sb) + p / 2.0)
        out[5] = np.stack([t, p, _mod(beta - alpha - t + p)], axis=1)
        out[5][~(np.abs(c) <= 1)] = np.nan
    return out


def _advance(x: np.ndarray, y: np.ndarray, th: np.ndarray, kind: str, a: np.ndarray, r: float) -> tuple:
    """Pose after one segment: ``a`` is an angle (arcs) or a normalised length (straight)."""
    if kind == "L":
        return x + r * (np.sin(th + a) - np.sin(th)), y + r * (np.cos(th) - np.cos(th + a)), th + a
    if kind == "R":
        return x + r * (np.sin(th) - np.sin(th - a)), y + r * (np.cos(th - a) - np.cos(th)), th - a
    return x + r * a * np.cos(th), y + r * a * np.sin(th), th


def end_pose(start: np.ndarray, types: str, seg: np.ndarray, r: float) -> np.ndarray:
    """End poses (n, 3) ``(x, y, theta)`` of paths of one type from start poses (n, 3) with segments (n, 3)."""
    x, y, th = start[:, 0], start[:, 1], start[:, 2]
    for k, kind in enumerate(types):
        x, y, th = _advance(x, y, th, kind, seg[:, k], r)
    return np.stack([x, y, th], axis=1)


@dataclass(frozen=True)
class DubinsPaths:
    """Shortest Dubins paths to many goals: ``length`` (n,), ``kind`` (n,) index in TYPES, ``seg`` (n, 3)."""

    length: np.ndarray
    kind: np.ndarray
    seg: np.ndarray


def type_paths(start: np.ndarray, goals: np.ndarray, r: float, tol: float = 1e-3) -> tuple[np.ndarray, np.ndarray]:
    """Every Dubins word from one pose (3,) to goal poses (n, 3), math frame, turn radius ``r``.

    Returns lengths (6, n) (``inf`` where a word does not exist or misses the goal) and normalised
    segments (6, n, 3), in the order of :data:`TYPES`.
    """
    g = np.atleast_2d(np.asarray(goals, float))
    s = np.asarray(start, float)
    dx, dy = g[:, 0] - s[0], g[:, 1] - s[1]
    phi = np.arctan2(dy, dx)
    d = np.hypot(dx, dy) / r
    alpha = _mod(s[2] - phi)
    beta = _mod(g[:, 2] - phi)
    cand = _candidates(alpha, beta, d)  # (6, n, 3)
    n = g.shape[0]
    lengths = np.full((6, n), np.inf)
    starts = np.broadcast_to(s, (n, 3))
    for k, types in enumerate(TYPES):
        seg = cand[k]
        ok = np.all(np.isfinite(seg), axis=1)
        if not ok.any():
            continue
        e = end_pose(starts, types, np.nan_to_num(seg), r)
        err = np.hypot(e[:, 0] - g[:, 0], e[:, 1] - g[:, 1]) + r * np.abs(np.angle(np.exp(1j * (e[:, 2] - g[:, 2]))))
        ok &= err <= tol * max(1.0, r)
        lengths[k] = np.where(ok, r * seg.sum(axis=1), np.inf)
    return lengths, np.nan_to_num(cand)


def shortest_paths(start: np.ndarray, goals: np.ndarray, r: float, tol: float = 1e-3) -> DubinsPaths:
    """Shortest Dubins paths from one pose (3,) to goal poses (n, 3), math frame, turn radius ``r``."""
    lengths, cand = type_paths(start, goals, r, tol)
    best = np.argmin(lengths, axis=0)
    idx = np.arange(lengths.shape[1])
    return DubinsPaths(length=lengths[best, idx], kind=best, seg=cand[best, idx])


def yaw_to_theta(psi: np.ndarray | float) -> np.ndarray:
    """Math-frame angle of a yaw (clockwise from North)."""
    return np.pi / 2.0 - np.asarray(psi, float)


def loiter_point(station: np.ndarray, psi: np.ndarray | float, r: float) -> np.ndarray:
    """Position(s) on the clockwise loiter circle of ``station`` where the yaw is ``psi``; shape (..., 2)."""
    psi = np.asarray(psi, float)
    return np.asarray(station, float) + r * np.stack([-np.cos(psi), np.sin(psi)], axis=-1)


@dataclass(frozen=True)
class Rendezvous:
    """Plan to join the synchronised loiter: arrival in ``tau_s`` seconds; first segment to fly."""

    tau_s: float
    length_m: float
    first: str  # "L", "R" or "S"
    first_amount: float  # angle (rad) for arcs, metres for straight
    found: bool


def plan_rendezvous(
    position: np.ndarray,
    psi: float,
    station: np.ndarray,
    t: float,
    psi_ref0: float,
    omega: float,
    v: float,
    r: float,
    dt: float,
    horizon_s: float = 180.0,
    tol_m: float = 12.0,
    turn_margin: float = 1.2,
    r_turn: float | None = None,
) -> Rendezvous:
    """Earliest on-time Dubins rendezvous with the synchronised loiter point of ``station``.

    Parameters
    ----------
    position : (2,) UAV position, m; ``psi`` its yaw, rad
    station : (2,) loiter centre, m
    t : now, s; ``psi_ref0`` reference yaw at t = 0 (rad) and ``omega`` its rate (rad/s)
    v : speed, m/s; ``r`` turn (loiter) radius, m; ``dt`` spacing of candidate arrival times, s
    tol_m : accepted arrival lag, m
    turn_margin : the paths are planned with turn radius ``turn_margin * r`` so that the autopilot's lags
        leave it turn authority to stay on them; the loiter itself is flown at the tightest turn
    r_turn : turn radius of the paths, m (overrides ``turn_margin``); the loiter circle of radius ``r``
        is then flown at the angular rate ``omega`` (``v = omega r`` for an on-time reference point)
    """
    taus = np.arange(1, int(horizon_s / dt) + 1) * dt
    psi_g = psi_ref0 + omega * (t + taus)
    pts = loiter_point(station, psi_g, r)
    goals = np.column_stack([pts, yaw_to_theta(psi_g)])
    start = np.array([position[0], position[1], float(yaw_to_theta(psi))])
    rt = turn_margin * r if r_turn is None else r_turn
    paths = shortest_paths(start, goals, rt)
    ok = paths.length <= v * taus + tol_m
    if ok.any():
        k = int(np.argmax(ok))
        found = True
    else:
        k = int(np.argmin(paths.length - v * taus))
        found = False
    types = TYPES[int(paths.kind[k])]
    seg = paths.seg[k]
    j = 0
    while j < 2 and seg[j] * rt < 1e-6:
        j += 1
    amount = float(seg[j] * rt) if types[j] == "S" else float(seg[j])
    return Rendezvous(float(taus[k]), float(paths.length[k]), types[j], amount, found)
