"""Compiled Dubins word table: the formulas of :mod:`masc.vehicles.dubins`, one goal at a time.

Imported only by :func:`masc.vehicles.dubins.word_table` (after numba imports). The numpy version stays the
reference: ``tests/vehicles/test_dubins_compiled.py`` checks that both give the same lengths and segments.
The rendezvous search of the coverage planner evaluates the table for hundreds of moving goals thousands of
times per run, where the numpy version spends most of its time allocating small temporaries.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from masc.core.compiled import import_numba

numba = import_numba()

TWO_PI = 2.0 * math.pi


@numba.njit(cache=True, nogil=True, inline="always")  # type: ignore[misc]
def _mod(x: float) -> float:
    """``np.mod(x, 2 pi)``: the remainder with the sign of the divisor."""
    return np.mod(x, TWO_PI)  # type: ignore[no-any-return]


@numba.njit(cache=True, nogil=True, inline="always")  # type: ignore[misc]
def _advance(x: float, y: float, th: float, letter: int, a: float, r: float) -> tuple[float, float, float]:
    """One segment (letter 0 ``L``, 1 ``R``, 2 ``S``), as :func:`masc.vehicles.dubins.advance`."""
    if letter == 0:
        return x + r * (math.sin(th + a) - math.sin(th)), y + r * (math.cos(th) - math.cos(th + a)), th + a
    if letter == 1:
        return x + r * (math.sin(th) - math.sin(th - a)), y + r * (math.cos(th - a) - math.cos(th)), th - a
    return x + r * a * math.cos(th), y + r * a * math.sin(th), th


# letters of LSL, RSR, LSR, RSL, RLR, LRL (L 0, R 1, S 2)
_LETTERS = np.array([[0, 2, 0], [1, 2, 1], [0, 2, 1], [1, 2, 0], [1, 0, 1], [0, 1, 0]], dtype=np.int64)


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def word_table_flat(s: Any, g: Any, r: float, tol: float, letters: Any) -> tuple[Any, Any]:
    """Lengths (6, N) and normalised segments (6, N, 3) between start poses ``s`` (N, 3) and goals ``g`` (N, 3)."""
    n = s.shape[0]
    lengths = np.full((6, n), np.inf)
    segs = np.zeros((6, n, 3))
    tol_m = tol * max(1.0, r)
    seg = np.empty(3)
    for i in range(n):
        dx = g[i, 0] - s[i, 0]
        dy = g[i, 1] - s[i, 1]
        phi = math.atan2(dy, dx)
        d = math.hypot(dx, dy) / r
        alpha = _mod(s[i, 2] - phi)
        beta = _mod(g[i, 2] - phi)
        sa, sb, ca, cb = math.sin(alpha), math.sin(beta), math.cos(alpha), math.cos(beta)
        cab = math.cos(alpha - beta)
        for k in range(6):
            ok = True
            if k == 0:  # LSL
                p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
                u = math.atan2(cb - ca, d + sa - sb)
                ok = p2 >= 0
                if ok:
                    seg[0], seg[1], seg[2] = _mod(-alpha + u), math.sqrt(p2), _mod(beta - u)
            elif k == 1:  # RSR
                p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
                u = math.atan2(ca - cb, d - sa + sb)
                ok = p2 >= 0
                if ok:
                    seg[0], seg[1], seg[2] = _mod(alpha - u), math.sqrt(p2), _mod(-beta + u)
            elif k == 2:  # LSR
                p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
                ok = p2 >= 0
                if ok:
                    p = math.sqrt(p2)
                    u = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
                    seg[0], seg[1], seg[2] = _mod(-alpha + u), p, _mod(-beta + u)
            elif k == 3:  # RSL
                p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
                ok = p2 >= 0
                if ok:
                    p = math.sqrt(p2)
                    u = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
                    seg[0], seg[1], seg[2] = _mod(alpha - u), p, _mod(beta - u)
            elif k == 4:  # RLR
                c = (6.0 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8.0
                ok = abs(c) <= 1
                if ok:
                    p = TWO_PI - math.acos(c)
                    t = _mod(alpha - math.atan2(ca - cb, d - sa + sb) + p / 2.0)
                    seg[0], seg[1], seg[2] = t, p, _mod(alpha - beta - t + p)
            else:  # LRL
                c = (6.0 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8.0
                ok = abs(c) <= 1
                if ok:
                    p = TWO_PI - math.acos(c)
                    t = _mod(-alpha - math.atan2(ca - cb, d + sa - sb) + p / 2.0)
                    seg[0], seg[1], seg[2] = t, p, _mod(beta - alpha - t + p)
            if not ok:
                continue
            segs[k, i, 0], segs[k, i, 1], segs[k, i, 2] = seg[0], seg[1], seg[2]
            x, y, th = s[i, 0], s[i, 1], s[i, 2]
            for m in range(3):
                x, y, th = _advance(x, y, th, letters[k, m], seg[m], r)
            e = th - g[i, 2]
            heading_err = abs(math.atan2(math.sin(e), math.cos(e)))
            err = math.hypot(x - g[i, 0], y - g[i, 1]) + r * heading_err
            if err <= tol_m:
                lengths[k, i] = r * (seg[0] + seg[1] + seg[2])
    return lengths, segs


def word_table_compiled(s: np.ndarray, g: np.ndarray, r: float, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`word_table_flat` on broadcast poses ``(..., 3)``: lengths ``(6, ...)`` and segments ``(6, ..., 3)``."""
    shape = s.shape[:-1]
    lengths, segs = word_table_flat(
        np.ascontiguousarray(s.reshape(-1, 3)), np.ascontiguousarray(g.reshape(-1, 3)), float(r), float(tol), _LETTERS
    )
    return lengths.reshape((6, *shape)), segs.reshape((6, *shape, 3))
