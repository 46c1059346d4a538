"""Air-to-air and air-to-ground links: range plus line of sight over obstacles (prisms), and the CSG window rule.

A link between points ``a`` and ``b`` (x, y, z in m) exists when

* ``|a - b| <= range_m``, and
* line of sight: for every obstacle (a vertical prism: a ground polygon ``P`` and a height ``h``), the part
  of the segment whose ground track lies inside ``P`` stays above ``h``. The segment is
  ``s(u) = a + u (b - a)``, ``u in [0, 1]``; the ground track crosses ``P`` on intervals ``[u0, u1]``
  (shapely intersection of the 2-D segment with ``P``); since ``z(u)`` is linear, the segment is blocked
  when ``min(z(u0), z(u1)) < h`` on any such interval.

The ground station (CSG) is one more node at a fixed position. The mission constraint of seed 3.1.1 "at
least one UAV directly connected to the CSG for some time" is made precise as: for every window
``[k W, (k + 1) W)`` of the horizon there is a time ``t`` in it at which some UAV is linked to the CSG.
:func:`csg_windows` checks it on sampled trajectories; the planner expresses it as a revisit chain at a relay
point (see :mod:`masc.tasking.requests`), so a UAV is scheduled over the CSG at least once per window.

Symbols -> names: ``range_m`` link range; ``W`` ``window_s``; obstacles ``Obstacle(polygon, height_m)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from shapely.geometry import LineString, Polygon
from shapely.prepared import prep


@dataclass(frozen=True)
class Obstacle:
    """A vertical prism: ground polygon ``vertices`` ((x, y) in m) from the ground up to ``height_m``."""

    vertices: tuple[tuple[float, float], ...]
    height_m: float

    @property
    def polygon(self) -> Polygon:
        return Polygon(self.vertices)


class LineOfSight:
    """Line-of-sight tests against a set of obstacles (prepared shapely polygons)."""

    def __init__(self, obstacles: Sequence[Obstacle] = ()) -> None:
        self.obstacles = list(obstacles)
        self._polys = [o.polygon for o in self.obstacles]
        self._prep = [prep(p) for p in self._polys]
        self._bounds = np.array([p.bounds for p in self._polys]).reshape(-1, 4)

    def visible(self, a: np.ndarray, b: np.ndarray) -> bool:
        """True when the segment ``a -> b`` (3-D points, m) clears every obstacle."""
        a = np.asarray(a, float)
        b = np.asarray(b, float)
        if not self.obstacles:
            return True
        lo = np.minimum(a[:2], b[:2])
        hi = np.maximum(a[:2], b[:2])
        cand = np.flatnonzero(
            (self._bounds[:, 0] <= hi[0])
            & (self._bounds[:, 2] >= lo[0])
            & (self._bounds[:, 1] <= hi[1])
            & (self._bounds[:, 3] >= lo[1])
        )
        if cand.size == 0:
            return True
        seg2 = b[:2] - a[:2]
        length2 = float(seg2 @ seg2)
        line = LineString([tuple(a[:2]), tuple(b[:2])]) if length2 > 0 else None
        for k in cand:
            h = self.obstacles[k].height_m
            if a[2] >= h and b[2] >= h:
                continue
            if line is None:
                from shapely.geometry import Point

                if self._prep[k].contains(Point(a[0], a[1])) and min(a[2], b[2]) < h:
                    return False
                continue
            if not self._prep[k].intersects(line):
                continue
            inter = self._polys[k].intersection(line)
            pieces = getattr(inter, "geoms", [inter])
            for piece in pieces:
                coords = np.asarray(piece.coords) if hasattr(piece, "coords") else np.empty((0, 2))
                if coords.size == 0:
                    continue
                u = ((coords - a[:2]) @ seg2) / length2
                z = a[2] + np.clip(u, 0, 1) * (b[2] - a[2])
                if float(z.min()) < h:
                    return False
        return True

    def link_matrix(self, positions: np.ndarray, range_m: float) -> np.ndarray:
        """Symmetric boolean (n, n) links among ``positions`` (n, 3): in range and in line of sight."""
        p = np.asarray(positions, float)
        n = p.shape[0]
        d = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(-1))
        adj = d <= range_m
        np.fill_diagonal(adj, False)
        for i in range(n):
            for j in range(i + 1, n):
                if adj[i, j] and not self.visible(p[i], p[j]):
                    adj[i, j] = adj[j, i] = False
        return adj

    def linked_to(self, positions: np.ndarray, station: np.ndarray, range_m: float) -> np.ndarray:
        """Boolean (n,) whether each of ``positions`` (n, 3) has a link to the fixed ``station`` (3,)."""
        p = np.asarray(positions, float)
        s = np.asarray(station, float)
        d = np.sqrt(((p - s) ** 2).sum(-1))
        return np.array([bool(d[i] <= range_m and self.visible(p[i], s)) for i in range(p.shape[0])], dtype=bool)

    def blocks_point(self, xy: np.ndarray, z: float) -> bool:
        """True when the point ``(x, y)`` at altitude ``z`` is inside an obstacle."""
        from shapely.geometry import Point

        pt = Point(float(xy[0]), float(xy[1]))
        return any(pr.contains(pt) and z < o.height_m for pr, o in zip(self._prep, self.obstacles, strict=True))


@dataclass(frozen=True)
class CsgReport:
    """Outcome of the CSG window check."""

    met: bool
    windows: int
    windows_linked: int
    first_unlinked_s: float | None
    linked_fraction: float


def csg_windows(
    t_s: np.ndarray,
    positions: np.ndarray,
    alive: np.ndarray,
    station: np.ndarray,
    range_m: float,
    window_s: float,
    los: LineOfSight,
    horizon_s: float,
    start_s: float = 0.0,
) -> CsgReport:
    """Check "some UAV linked to the CSG at some time in every window ``[k W, (k+1) W)``" on sampled trajectories.

    Parameters
    ----------
    t_s : (T,) sample times, s
    positions : (T, N, 3) UAV positions, m
    alive : (T, N) whether each UAV is flying (lost UAVs do not count)
    station : (3,) CSG position, m
    range_m, window_s : link range, m; window W, s
    los : obstacles
    horizon_s : end of the checked horizon, s; windows start at ``start_s``
    """
    t_s = np.asarray(t_s, float)
    linked = np.zeros(t_s.size, dtype=bool)
    for k in range(t_s.size):
        idx = np.flatnonzero(alive[k])
        if idx.size:
            linked[k] = bool(los.linked_to(positions[k, idx], station, range_m).any())
    n_win = max(1, int(np.ceil((horizon_s - start_s) / window_s - 1e-9)))
    ok = 0
    first_bad: float | None = None
    for w in range(n_win):
        lo, hi = start_s + w * window_s, min(start_s + (w + 1) * window_s, horizon_s + 1e-9)
        sel = (t_s >= lo) & (t_s < hi) if w < n_win - 1 else (t_s >= lo) & (t_s <= hi)
        if linked[sel].any():
            ok += 1
        elif first_bad is None:
            first_bad = lo
    return CsgReport(ok == n_win, n_win, ok, first_bad, float(linked.mean()) if linked.size else 0.0)
