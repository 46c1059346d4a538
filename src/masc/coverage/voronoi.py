"""Voronoi cells clipped to the area, the minimax (disk-coverage) centre, and grid coverage.

A UAV ``i`` at station ``s_i`` that knows the stations ``s_j`` of its neighbours ``N_i`` owns the cell

    V_i = Q  intersect  { x : ||x - s_i|| <= ||x - s_j||  for all j in N_i }

of the area ``Q`` (any simple polygon, convex or not; shapely does the clipping). With complete neighbour
sets the cells partition ``Q``. The coverage cost of a cell for a disk of radius ``Rc`` centred at ``x`` is
the farthest cell point, ``H_i(x) = max_{q in V_i} ||q - x||``; the cell is covered when ``H_i(x) <= Rc``.
``H_i`` is convex in ``x`` and the farthest point of a polygon is one of its vertices, so the minimiser of
``H_i`` (the minimax or Chebyshev centre of Cortes & Bullo's disk-covering Lloyd algorithm) is the centre of
the smallest circle enclosing the cell's vertices, found by Welzl's algorithm.

Coverage of the area by disks at points ``p`` is measured on a grid of cell centres inside ``Q``: the share
of grid points within ``Rc`` of some ``p_k`` (vectorised over points and UAVs).

Reference: J. Cortes, F. Bullo, "Coordination and geometric optimization via distributed dynamical systems",
SIAM J. Control Optim. 44(5), 2005 (minimax / disk-covering centroidal configurations).

Symbols -> names: ``Q`` area polygon ``area``; ``s_i`` ``own``; ``s_j`` ``others``; ``V_i`` ``cell``;
``H_i`` ``farthest_distance``; ``Rc`` ``radius``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.geometry.base import BaseGeometry


def _size(area: BaseGeometry, own: np.ndarray) -> float:
    """A half-plane size that covers the area but stays small enough for robust overlays."""
    xmin, ymin, xmax, ymax = area.bounds
    return 4.0 * (max(xmax - xmin, ymax - ymin) + float(np.abs(own).max()) + 1.0)


def half_plane(own: np.ndarray, other: np.ndarray, tie: int = 0, size: float = 1e5) -> Polygon:
    """The half-plane of points at least as close to ``own`` as to ``other``, as a large polygon.

    Coincident stations are split by a line whose direction depends on ``tie`` (so two agents with the
    same station take complementary halves when they pass opposite ``tie`` signs).
    """
    own = np.asarray(own, float)
    other = np.asarray(other, float)
    d = own - other
    n = float(np.hypot(d[0], d[1]))
    if n < 1e-9:
        d = np.array([1.0, 0.3]) * (1.0 if tie >= 0 else -1.0)
        n = float(np.hypot(d[0], d[1]))
        mid = own
    else:
        mid = 0.5 * (own + other)
    u = d / n  # normal pointing towards own
    t = np.array([-u[1], u[0]])
    a = mid + t * size
    b = mid - t * size
    return Polygon([tuple(a), tuple(b), tuple(b + u * size), tuple(a + u * size)])


def voronoi_cell(
    area: BaseGeometry, own: np.ndarray, others: Sequence[np.ndarray], ties: Sequence[int] = ()
) -> Polygon:
    """The Voronoi cell of ``own`` among ``others``, clipped to ``area``.

    For a non-convex area the clipped cell may fall apart; the part that contains (or is nearest to)
    ``own`` is returned, so a cell is always one polygon (possibly empty when ``own`` is far outside).
    """
    cell: BaseGeometry = area
    for k, o in enumerate(others):
        tie = ties[k] if k < len(ties) else 0
        cell = cell.intersection(half_plane(own, o, tie, _size(area, own)))
        if cell.is_empty:
            return Polygon()
    return _main_part(cell, own)


def _main_part(geom: BaseGeometry, own: np.ndarray) -> Polygon:
    if isinstance(geom, Polygon):
        return geom
    polys = [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon) and g.area > 0]
    if isinstance(geom, MultiPolygon) or polys:
        p = Point(float(own[0]), float(own[1]))
        return min(polys, key=lambda g: (g.distance(p), -g.area))
    return Polygon()


def all_cells(area: BaseGeometry, stations: np.ndarray) -> list[Polygon]:
    """Cells of every station with complete neighbour sets (a partition of ``area``)."""
    st = np.asarray(stations, float)
    out = []
    for i in range(len(st)):
        others = [st[j] for j in range(len(st)) if j != i]
        ties = [1 if i < j else -1 for j in range(len(st)) if j != i]
        cell: BaseGeometry = area
        for o, tie in zip(others, ties, strict=True):
            cell = cell.intersection(half_plane(st[i], o, tie, _size(area, st[i])))
        out.append(cell if isinstance(cell, Polygon) else _as_polygonal(cell))
    return out


def _as_polygonal(geom: BaseGeometry) -> Polygon:
    polys = [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon)]
    if not polys:
        return Polygon()
    return max(polys, key=lambda g: g.area) if len(polys) == 1 else MultiPolygon(polys)  # type: ignore[return-value]


def cell_vertices(cell: BaseGeometry) -> np.ndarray:
    """(m, 2) exterior vertices of a polygon (or of every part of a multipolygon)."""
    if cell.is_empty:
        return np.zeros((0, 2))
    parts = cell.geoms if hasattr(cell, "geoms") else [cell]
    pts = [np.asarray(p.exterior.coords)[:-1, :2] for p in parts if isinstance(p, Polygon)]
    return np.vstack(pts) if pts else np.zeros((0, 2))


def farthest_distance(points: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``H(x) = max_k ||points_k - x||`` for one point (2,) or many (c, 2); shape () or (c,)."""
    pts = np.asarray(points, float)
    xx = np.atleast_2d(np.asarray(x, float))
    d = np.sqrt(((pts[None, :, :] - xx[:, None, :]) ** 2).sum(axis=2)).max(axis=1)
    return d if np.ndim(x) > 1 else d[0]


def _circle2(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, float]:
    c = 0.5 * (a + b)
    return c, float(np.hypot(*(a - c)))


def _circle3(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, float]:
    ax, ay = a
    bx, by = b
    cx, cy = c
    d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    if abs(d) < 1e-12:  # collinear: the two farthest points span the circle
        pairs = [(a, b), (a, c), (b, c)]
        return max((_circle2(p, q) for p, q in pairs), key=lambda cr: cr[1])
    a2, b2, c2 = ax * ax + ay * ay, bx * bx + by * by, cx * cx + cy * cy
    ux = (a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / d
    uy = (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d
    centre = np.array([ux, uy])
    return centre, float(np.hypot(*(a - centre)))


def smallest_enclosing_circle(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre (2,) and radius of the smallest circle enclosing ``points`` (m, 2) (Welzl, iterative form).

    Points are visited in a fixed order, so the result is deterministic (expected linear time does not
    matter for the ~10 vertices of a cell).
    """
    pts = np.asarray(points, float)
    if len(pts) == 0:
        raise ValueError("no points")
    eps = 1e-9
    c, r = pts[0].copy(), 0.0
    for i in range(1, len(pts)):
        p = pts[i]
        if np.hypot(*(p - c)) <= r + eps:
            continue
        c, r = p.copy(), 0.0
        for j in range(i):
            q = pts[j]
            if np.hypot(*(q - c)) <= r + eps:
                continue
            c, r = _circle2(p, q)
            for k in range(j):
                s = pts[k]
                if np.hypot(*(s - c)) <= r + eps:
                    continue
                c, r = _circle3(p, q, s)
    return c, r


def minimax_centre(cell: BaseGeometry) -> tuple[np.ndarray, float]:
    """Minimiser of ``H`` over the plane for a cell, and ``H`` there (the cell's circumradius)."""
    return smallest_enclosing_circle(cell_vertices(cell))


def coverage_grid(area: BaseGeometry, cell_m: float) -> np.ndarray:
    """(M, 2) centres of the square grid cells of side ``cell_m`` that lie inside ``area``."""
    xmin, ymin, xmax, ymax = area.bounds
    nx = max(1, int(np.ceil((xmax - xmin) / cell_m - 1e-9)))
    ny = max(1, int(np.ceil((ymax - ymin) / cell_m - 1e-9)))
    xs = xmin + (np.arange(nx) + 0.5) * cell_m
    ys = ymin + (np.arange(ny) + 0.5) * cell_m
    gx, gy = np.meshgrid(xs, ys)
    pts = np.column_stack([gx.ravel(), gy.ravel()])
    inside = np.asarray(shapely.covers(area, shapely.points(pts)), dtype=bool)
    return pts[inside]


def covered_fraction(grid: np.ndarray, centres: np.ndarray, radius: float) -> float:
    """Share of the grid points within ``radius`` of at least one of ``centres`` (k, 2)."""
    c = np.asarray(centres, float).reshape(-1, 2)
    if len(c) == 0 or len(grid) == 0:
        return 0.0
    d2 = ((grid[:, None, :] - c[None, :, :]) ** 2).sum(axis=2)
    return float((d2.min(axis=1) <= radius * radius).mean())
