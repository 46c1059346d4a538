"""Geometry helpers: angles, rotations, and regions (polygons with holes) via shapely.

Frames: x points East, y North, h (or z) up. Yaw ``psi`` is measured clockwise from North, as the seed's
flight path does (a clockwise turn increases the yaw), so the ground-velocity direction of yaw ``psi`` is
``(sin psi, cos psi)`` in (East, North).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from shapely.geometry import MultiPolygon, Polygon

ArrayF = np.ndarray


def wrap_pi(angle: ArrayF | float) -> ArrayF | float:
    """Wrap angles (rad) into [-pi, pi); a scalar in gives a float out."""
    if isinstance(angle, float | int):  # fast path: controllers call this per UAV per step
        return (float(angle) + math.pi) % (2.0 * math.pi) - math.pi
    wrapped = (np.asarray(angle, dtype=float) + np.pi) % (2.0 * np.pi) - np.pi
    return wrapped if wrapped.ndim else float(wrapped)


def heading_vector(psi: ArrayF | float) -> ArrayF:
    """Unit vector(s) (East, North) of yaw ``psi`` (rad, clockwise from North); shape (..., 2)."""
    psi = np.asarray(psi, dtype=float)
    return np.stack([np.sin(psi), np.cos(psi)], axis=-1)


def yaw_of(vec_en: ArrayF) -> ArrayF:
    """Yaw (rad, clockwise from North) of vectors (..., 2) given as (East, North)."""
    vec_en = np.asarray(vec_en, dtype=float)
    return np.arctan2(vec_en[..., 0], vec_en[..., 1])


def rotation_en(psi: float) -> ArrayF:
    """3x3 matrix that rotates a body-frame offset (right, forward, up) into (East, North, up) for yaw ``psi``.

    A formation offset ``[d, 0, 0]`` is ``d`` metres to the right of a leader flying heading ``psi``; with
    ``psi = 0`` (north) right is East, which matches the seed's alongside shape (UAV1 East of UAV2).
    """
    c, s = np.cos(psi), np.sin(psi)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def pairwise_distances(points: ArrayF) -> ArrayF:
    """(n, n) Euclidean distances between the rows of ``points`` (n, d)."""
    p = np.asarray(points, dtype=float)
    diff = p[:, None, :] - p[None, :, :]
    return np.sqrt(np.einsum("ijk,ijk->ij", diff, diff))


def min_separation(points: ArrayF) -> float:
    """Smallest distance between two distinct rows; ``inf`` for fewer than two points."""
    n = len(points)
    if n < 2:
        return float("inf")
    d = pairwise_distances(points)
    return float(d[np.triu_indices(n, 1)].min())


class Region:
    """A planar area: an outer polygon, optional holes, minus optional no-fly polygons.

    Parameters
    ----------
    outer : sequence of (x, y)
        Vertices of the outer boundary, metres.
    holes : sequence of sequences of (x, y)
        Interior rings removed from the area.
    exclusions : sequence of sequences of (x, y)
        Further polygons removed (no-fly zones); they may cross the boundary.
    """

    def __init__(
        self,
        outer: Sequence[Sequence[float]],
        holes: Sequence[Sequence[Sequence[float]]] = (),
        exclusions: Sequence[Sequence[Sequence[float]]] = (),
    ) -> None:
        # shapely is imported here, not at the top: the angle helpers above are on every run's start-up path
        from shapely.geometry import Polygon
        from shapely.prepared import prep
        from shapely.validation import explain_validity

        poly: Polygon | MultiPolygon = Polygon(outer, holes=[list(h) for h in holes])
        if not poly.is_valid:
            raise ValueError(f"region polygon is not valid: {explain_validity(poly)}")
        for ex in exclusions:
            poly = poly.difference(Polygon(ex))
        if poly.is_empty:
            raise ValueError("region is empty after removing holes and exclusions")
        self.shape = poly
        self._prepared = prep(poly)

    def __getstate__(self) -> dict[str, Any]:
        # a prepared geometry cannot be pickled (a region travels with an agent to its own process)
        return {k: v for k, v in self.__dict__.items() if k != "_prepared"}

    def __setstate__(self, state: dict[str, Any]) -> None:
        from shapely.prepared import prep

        self.__dict__.update(state)
        self._prepared = prep(self.shape)

    @classmethod
    def rectangle(cls, xmin: float, ymin: float, xmax: float, ymax: float) -> Region:
        return cls([(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)])

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax)."""
        b = self.shape.bounds
        return (float(b[0]), float(b[1]), float(b[2]), float(b[3]))

    @property
    def area(self) -> float:
        return float(self.shape.area)

    def contains(self, points: ArrayF) -> ArrayF:
        """Boolean mask (n,) of points (n, 2) inside the region (boundary counts as inside)."""
        import shapely

        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        return np.asarray(shapely.covers(self.shape, shapely.points(pts)), dtype=bool)

    def contains_point(self, x: float, y: float) -> bool:
        from shapely.geometry import Point

        return bool(self._prepared.covers(Point(x, y)))

    def grid(self, cell_m: float) -> tuple[ArrayF, ArrayF, ArrayF]:
        """Rasterise onto square cells of side ``cell_m``.

        Returns
        -------
        xs : (nx,) cell-centre East coordinates
        ys : (ny,) cell-centre North coordinates
        mask : (ny, nx) bool, True where the cell centre lies in the region
        """
        xmin, ymin, xmax, ymax = self.bounds
        nx = max(1, int(np.ceil((xmax - xmin) / cell_m - 1e-9)))
        ny = max(1, int(np.ceil((ymax - ymin) / cell_m - 1e-9)))
        xs = xmin + (np.arange(nx) + 0.5) * cell_m
        ys = ymin + (np.arange(ny) + 0.5) * cell_m
        gx, gy = np.meshgrid(xs, ys)
        mask = self.contains(np.column_stack([gx.ravel(), gy.ravel()])).reshape(ny, nx)
        return xs, ys, mask
