"""Dubins paths of a fixed-wing UAV: all six words, vectorised, each checked by integrating to its end pose.

A vehicle that flies forward at constant speed with curvature at most ``1 / r`` (``r = v / omega_max`` for a
fixed-wing UAV, :meth:`masc.vehicles.limits.FixedWingLimits.min_turn_radius_m`) joins two poses along a shortest
path of one of six words (Dubins 1957): ``LSL, RSR, LSR, RSL, RLR, LRL`` (L/R: an arc of radius r turning
left/right, S: a straight). With ``phi = atan2(dy, dx)`` the bearing between the points, ``d = D / r`` their
normalised distance, ``a = theta_0 - phi`` and ``b = theta_1 - phi`` (mod 2 pi), the normalised segment lengths
``(t, p, q)`` are (Shkel & Lumelsky 2001)::

    LSL  p^2 = 2 + d^2 - 2 cos(a - b) + 2 d (sin a - sin b)
         u = atan2(cos b - cos a, d + sin a - sin b),            t = mod(-a + u),  q = mod(b - u)
    RSR  p^2 = 2 + d^2 - 2 cos(a - b) + 2 d (sin b - sin a)
         u = atan2(cos a - cos b, d - sin a + sin b),            t = mod(a - u),   q = mod(-b + u)
    LSR  p^2 = -2 + d^2 + 2 cos(a - b) + 2 d (sin a + sin b)
         u = atan2(-cos a - cos b, d + sin a + sin b) - atan2(-2, p),  t = mod(-a + u),  q = mod(-b + u)
    RSL  p^2 = -2 + d^2 + 2 cos(a - b) - 2 d (sin a + sin b)
         u = atan2(cos a + cos b, d - sin a - sin b) - atan2(2, p),    t = mod(a - u),   q = mod(b - u)
    RLR  c = (6 - d^2 + 2 cos(a - b) + 2 d (sin a - sin b)) / 8,   p = 2 pi - acos c
         t = mod(a - atan2(cos a - cos b, d - sin a + sin b) + p / 2),   q = mod(a - b - t + p)
    LRL  c = (6 - d^2 + 2 cos(a - b) + 2 d (sin b - sin a)) / 8,   p = 2 pi - acos c
         t = mod(-a - atan2(cos a - cos b, d + sin a - sin b) + p / 2),  q = mod(b - a - t + p)

A word exists where ``p^2 >= 0`` (CSC) or ``|c| <= 1`` (CCC); its length is ``r (t + p + q)``. The middle arc
of a CCC word lies in ``[pi, 2 pi]``: taking it mod 2 pi (as often written) turns the full circle at ``c = 1``
into a path of length 0 that never leaves the start. Every word is
then integrated in closed form (:func:`advance`) and kept only if it ends within ``tol * max(1, r)`` of the goal
pose (position error plus ``r`` times the heading error; ``tol = 1e-6``), so a rounding slip can never pass
off a wrong path. The formulas lose precision only through the cancellation in ``p^2`` near ``d = 0``, which
leaves an end error of about ``sqrt(eps) r = 1.5e-8 r``, far inside the check.

Frames. The maths uses the mathematical angle ``theta`` (counter-clockwise from East). MASC's yaw ``psi`` is
clockwise from North (:mod:`masc.core.geometry`), ``theta = pi/2 - psi``: a yaw-increasing turn is an ``R``
arc. The math-frame functions take poses ``(x, y, theta)``; the yaw-frame ones (:func:`dubins_length`,
:func:`dubins_path`, :func:`sample_path`) take ``(x_m, y_m, psi_rad)``.

Symbols -> names: r ``radius_m`` / ``r``; (t, p, q) ``seg``; word index into :data:`WORDS` ``word``.

References: L. E. Dubins, "On curves of minimal length with a constraint on average curvature and with
prescribed initial and terminal positions and tangents", Amer. J. Math. 79, 1957; A. M. Shkel, V. Lumelsky,
"Classification of the Dubins set", Robotics and Autonomous Systems 34, 2001.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.core.compiled import compiled_or_none

TWO_PI = 2.0 * np.pi
WORDS = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")


def _mod(x: np.ndarray) -> np.ndarray:
    return np.mod(x, TWO_PI)


def word_segments(alpha: np.ndarray, beta: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Normalised ``(t, p, q)`` of the six words, shape ``(6, *alpha.shape, 3)``; NaN where a word does not exist.

    ``alpha``, ``beta``: start and goal angles relative to the bearing ``phi``, in [0, 2 pi); ``d``: distance / r.
    """
    sa, sb, ca, cb = np.sin(alpha), np.sin(beta), np.cos(alpha), np.cos(beta)
    cab = np.cos(alpha - beta)
    out = np.full((6, *np.shape(alpha), 3), np.nan)
    with np.errstate(invalid="ignore"):
        # LSL
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        u = np.arctan2(cb - ca, d + sa - sb)
        out[0] = np.stack([_mod(-alpha + u), np.sqrt(p2), _mod(beta - u)], axis=-1)
        out[0][p2 < 0] = np.nan
        # RSR
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        u = np.arctan2(ca - cb, d - sa + sb)
        out[1] = np.stack([_mod(alpha - u), np.sqrt(p2), _mod(-beta + u)], axis=-1)
        out[1][p2 < 0] = np.nan
        # LSR
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        p = np.sqrt(p2)
        u = np.arctan2(-ca - cb, d + sa + sb) - np.arctan2(-2.0, p)
        out[2] = np.stack([_mod(-alpha + u), p, _mod(-beta + u)], axis=-1)
        out[2][~(p2 >= 0)] = np.nan
        # RSL
        p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
        p = np.sqrt(p2)
        u = np.arctan2(ca + cb, d - sa - sb) - np.arctan2(2.0, p)
        out[3] = np.stack([_mod(alpha - u), p, _mod(beta - u)], axis=-1)
        out[3][~(p2 >= 0)] = np.nan
        # RLR
        c = (6.0 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8.0
        p = TWO_PI - np.arccos(c)  # in [pi, 2 pi]: a full middle circle stays 2 pi, not 0
        t = _mod(alpha - np.arctan2(ca - cb, d - sa + sb) + p / 2.0)
        out[4] = np.stack([t, p, _mod(alpha - beta - t + p)], axis=-1)
        out[4][~(np.abs(c) <= 1)] = np.nan
        # LRL
        c = (6.0 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8.0
        p = TWO_PI - np.arccos(c)  # in [pi, 2 pi]: a full middle circle stays 2 pi, not 0
        t = _mod(-alpha - np.arctan2(ca - cb, d + sa - sb) + p / 2.0)
        out[5] = np.stack([t, p, _mod(beta - alpha - t + p)], axis=-1)
        out[5][~(np.abs(c) <= 1)] = np.nan
    return out


def advance(
    x: np.ndarray, y: np.ndarray, th: np.ndarray, letter: str, amount: np.ndarray, r: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Math-frame pose after one segment: ``amount`` is an angle (rad) for ``L``/``R``, a length / r for ``S``.

    ``L``: ``x' = x + r (sin(th + a) - sin th)``, ``y' = y + r (cos th - cos(th + a))``, ``th' = th + a``;
    ``R`` mirrors it; ``S``: ``x' = x + r a cos th``, ``y' = y + r a sin th``.
    """
    if letter == "L":
        return x + r * (np.sin(th + amount) - np.sin(th)), y + r * (np.cos(th) - np.cos(th + amount)), th + amount
    if letter == "R":
        return x + r * (np.sin(th) - np.sin(th - amount)), y + r * (np.cos(th - amount) - np.cos(th)), th - amount
    return x + r * amount * np.cos(th), y + r * amount * np.sin(th), th


def end_pose(start: np.ndarray, word: str, seg: np.ndarray, r: float) -> np.ndarray:
    """End poses ``(..., 3)`` of paths of one word from start poses ``(..., 3)`` with segments ``(..., 3)``."""
    x, y, th = start[..., 0], start[..., 1], start[..., 2]
    for k, letter in enumerate(word):
        x, y, th = advance(x, y, th, letter, seg[..., k], r)
    return np.stack([x, y, th], axis=-1)


def word_table(
    start: np.ndarray, goals: np.ndarray, r: float, tol: float = 1e-6, compiled: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Every word between math-frame poses: lengths ``(6, ...)`` m (``inf`` where a word does not exist or misses
    its goal) and normalised segments ``(6, ..., 3)`` (0 where it does not exist), in the order of :data:`WORDS`.

    ``start`` and ``goals`` are ``(..., 3)`` arrays ``(x, y, theta)`` that broadcast together (one start to many
    goals, many starts to many goals). ``compiled``: use the compiled table (:mod:`masc.vehicles._dubins_jit`)
    when numba is installed; it is about 4x faster but loading it costs a few seconds once per process, which
    pays only for a caller that evaluates thousands of tables (the coverage planner's rendezvous search).
    """
    if not r > 0:
        raise ValueError(f"turn radius must be > 0 m, got {r}")
    s = np.asarray(start, float)
    g = np.asarray(goals, float)
    s, g = np.broadcast_arrays(s, g)
    kernel = _compiled() if compiled else None
    if kernel is not None:
        return kernel(s, g, float(r), float(tol))  # type: ignore[no-any-return]
    return word_table_numpy(s, g, r, tol)


def word_table_numpy(s: np.ndarray, g: np.ndarray, r: float, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """:func:`word_table` in numpy on poses already broadcast together (the reference of the compiled one)."""
    dx, dy = g[..., 0] - s[..., 0], g[..., 1] - s[..., 1]
    phi = np.arctan2(dy, dx)
    d = np.hypot(dx, dy) / r
    alpha = _mod(s[..., 2] - phi)
    beta = _mod(g[..., 2] - phi)
    cand = word_segments(alpha, beta, d)
    lengths = np.full(cand.shape[:-1], np.inf)
    for k, word in enumerate(WORDS):
        seg = cand[k]
        ok = np.all(np.isfinite(seg), axis=-1)
        if not ok.any():
            continue
        e = end_pose(s, word, np.nan_to_num(seg), r)
        heading_err = np.abs(np.angle(np.exp(1j * (e[..., 2] - g[..., 2]))))
        err = np.hypot(e[..., 0] - g[..., 0], e[..., 1] - g[..., 1]) + r * heading_err
        ok &= err <= tol * max(1.0, r)
        lengths[k] = np.where(ok, r * seg.sum(axis=-1), np.inf)
    return lengths, np.nan_to_num(cand)


def _compiled() -> Any:
    """The compiled word table (:mod:`masc.vehicles._dubins_jit`) when numba is installed, else None."""
    return compiled_or_none("masc.vehicles._dubins_jit", "word_table_compiled")


@dataclass(frozen=True)
class DubinsPaths:
    """Shortest paths: ``length`` m, ``word`` index into :data:`WORDS`, normalised ``seg`` ``(..., 3)``."""

    length: np.ndarray
    word: np.ndarray
    seg: np.ndarray


def shortest(start: np.ndarray, goals: np.ndarray, r: float, tol: float = 1e-6, compiled: bool = False) -> DubinsPaths:
    """Shortest Dubins paths between math-frame poses (broadcast and ``compiled`` as in :func:`word_table`)."""
    lengths, cand = word_table(start, goals, r, tol, compiled)
    best = np.argmin(lengths, axis=0)
    length = np.take_along_axis(lengths, best[None], axis=0)[0]
    seg = np.take_along_axis(cand, best[None, ..., None], axis=0)[0]
    return DubinsPaths(length=length, word=best, seg=seg)


def poses_along(start: np.ndarray, word: int, seg: np.ndarray, r: float, s: np.ndarray) -> np.ndarray:
    """Math-frame poses ``(m, 3)`` at arc lengths ``s`` (m,) along the path ``WORDS[word]`` with segments ``seg``
    (3,) from ``start`` (3,); lengths past the end give the end pose."""
    s = np.asarray(s, float)
    out = np.empty((len(s), 3))
    x, y, th = float(start[0]), float(start[1]), float(start[2])
    cum = 0.0
    done = np.zeros(len(s), bool)
    for k, letter in enumerate(WORDS[word]):
        ell = float(seg[k]) * r
        sel = ~done & (s <= cum + ell + 1e-9)
        if sel.any():
            a = (s[sel] - cum) / r
            px, py, pt = advance(np.full(a.shape, x), np.full(a.shape, y), np.full(a.shape, th), letter, a, r)
            out[sel] = np.column_stack([px, py, pt])
            done |= sel
        x, y, th = (float(v) for v in advance(np.array(x), np.array(y), np.array(th), letter, np.array(seg[k]), r))
        cum += ell
    out[~done] = (x, y, th)
    return out


def yaw_to_theta(psi: np.ndarray | float) -> np.ndarray:
    """Math-frame angle (counter-clockwise from East) of a yaw (clockwise from North)."""
    return np.pi / 2.0 - np.asarray(psi, float)


def _poses(x: np.ndarray | float, y: np.ndarray | float, psi: np.ndarray | float) -> np.ndarray:
    x, y, th = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float), yaw_to_theta(psi))
    return np.stack([x, y, th], axis=-1)


def dubins_length(
    x0: np.ndarray | float,
    y0: np.ndarray | float,
    psi0: np.ndarray | float,
    x1: np.ndarray | float,
    y1: np.ndarray | float,
    psi1: np.ndarray | float,
    radius_m: float,
) -> np.ndarray:
    """Shortest Dubins path length, m, between yaw-frame poses (inputs broadcast together)."""
    lengths, _seg = word_table(_poses(x0, y0, psi0), _poses(x1, y1, psi1), float(radius_m))
    return np.asarray(lengths.min(axis=0))


def dubins_path(
    start: tuple[float, float, float], end: tuple[float, float, float], radius_m: float
) -> tuple[float, str, tuple[float, float, float]]:
    """``(length_m, word, (t, p, q))`` of the shortest path between two yaw-frame poses ``(x_m, y_m, psi_rad)``."""
    paths = shortest(_poses(*start), _poses(*end), float(radius_m))
    t, p, q = (float(v) for v in paths.seg)
    return float(paths.length), WORDS[int(paths.word)], (t, p, q)


def sample_path(
    start: tuple[float, float, float], end: tuple[float, float, float], radius_m: float, step_m: float = 20.0
) -> np.ndarray:
    """Poses ``(K, 3)`` ``(x_m, y_m, psi_rad)`` along the shortest path, at most ``step_m`` apart, ends included.

    Each segment is cut into ``ceil(length / step_m)`` equal steps, integrated one after the other.
    """
    length, word, seg = dubins_path(start, end, radius_m)
    if not np.isfinite(length):
        raise ValueError(f"no Dubins path from {start} to {end} with radius {radius_m} m")
    r = float(radius_m)
    x, y, th = float(start[0]), float(start[1]), np.pi / 2 - float(start[2])
    pts = [(x, y, float(start[2]))]
    for letter, amount in zip(word, seg, strict=True):
        seg_len = amount * r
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
    return np.asarray(pts)
