"""Hard geofences: the operations area a UAV must stay in and the no-fly zones it must stay out of.

The safety layer asks for the clearance of thousands of predicted points a step, so the fence is also kept
as a signed-distance raster: ``clearance(p) = +dist(p, boundary)`` inside the allowed set (the area minus
the no-fly zones), negative outside, from an exact Euclidean distance transform of the rasterised set. A
raster lookup can be off by a cell diagonal; :meth:`Geofence.clearance` subtracts that, so it never
overstates the room left (for zones wider than a cell; the raster is 5 m unless the area is huge).
Counting violations in a recorded run uses the exact polygons.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from shapely.geometry.base import BaseGeometry

MAX_CELLS = 4_000_000
OUTSIDE_M = -1.0e4  # clearance beyond the raster: far outside


class Geofence:
    """The allowed set ``area - no_fly``.

    Parameters
    ----------
    area : the operations area (already buffered as the scenario asks)
    no_fly : zones the UAVs must never enter
    cell_m : the raster's cell; coarsened when the area would need more than ``MAX_CELLS`` cells
    """

    def __init__(self, area: BaseGeometry, no_fly: Sequence[BaseGeometry] = (), cell_m: float = 5.0) -> None:
        import shapely  # here: a run without a geofence (formation) does not pay shapely's import

        allowed = area.difference(shapely.union_all(list(no_fly))) if no_fly else area
        if allowed.is_empty:
            raise ValueError("the geofence leaves no room to fly (the no-fly zones cover the whole area)")
        self.allowed = allowed
        shapely.prepare(self.allowed)
        x0, y0, x1, y1 = allowed.bounds
        pad = 50.0
        x0, y0, x1, y1 = x0 - pad, y0 - pad, x1 + pad, y1 + pad
        cell = max(cell_m, float(np.sqrt((x1 - x0) * (y1 - y0) / MAX_CELLS)))
        nx, ny = int(np.ceil((x1 - x0) / cell)) + 1, int(np.ceil((y1 - y0) / cell)) + 1
        xs, ys = x0 + cell * np.arange(nx), y0 + cell * np.arange(ny)
        gx, gy = np.meshgrid(xs, ys)
        inside = shapely.contains_xy(allowed, gx.ravel(), gy.ravel()).reshape(ny, nx)
        from scipy import ndimage  # here: scipy.ndimage takes half a second to import, and runs without a fence skip it

        dist_in = ndimage.distance_transform_edt(inside)
        dist_out = ndimage.distance_transform_edt(~inside)
        self._field = (np.asarray(dist_in) - np.asarray(dist_out)) * cell
        self._origin = (x0, y0)
        self._cell = cell
        # a cell's distance to the nearest cell across the boundary exceeds its true distance by up to half a
        # diagonal, and the query point is up to half a diagonal from its cell: one diagonal in all
        self._slack = 1.42 * cell

    @property
    def slack_m(self) -> float:
        """How far :meth:`clearance` may understate the true room (a cell diagonal): between two points ``p``
        and ``q`` the clearance changes by at most ``|p - q| + 2 slack_m``."""
        return self._slack

    def __getstate__(self) -> dict[str, Any]:
        # a prepared geometry cannot be pickled (an agent's fence travels to its own process): send the
        # geometry unprepared (WKB keeps every coordinate bit for bit) and prepare it again on arrival
        import shapely

        state = dict(self.__dict__)
        state["allowed"] = shapely.from_wkb(shapely.to_wkb(self.allowed))
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        import shapely

        self.__dict__.update(state)
        shapely.prepare(self.allowed)

    @classmethod
    def from_polygons(
        cls,
        area: Sequence[tuple[float, float]],
        buffer_m: float,
        no_fly: Sequence[Sequence[tuple[float, float]]] = (),
    ) -> Geofence:
        """The area polygon grown by ``buffer_m`` (round corners), minus the no-fly polygons."""
        from shapely.geometry import Polygon

        grown = Polygon(area).buffer(buffer_m) if buffer_m > 0 else Polygon(area)
        return cls(grown, [Polygon(z) for z in no_fly])

    def clearance(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Room left (m) at points ``(x, y)``: > 0 inside the allowed set, never more than the true distance."""
        x0, y0 = self._origin
        ny, nx = self._field.shape
        col = np.rint((np.asarray(x) - x0) / self._cell)
        row = np.rint((np.asarray(y) - y0) / self._cell)
        ok = (col >= 0) & (col < nx) & (row >= 0) & (row < ny)
        out = np.full(np.shape(col), OUTSIDE_M)
        out[ok] = self._field[row[ok].astype(np.intp), col[ok].astype(np.intp)] - self._slack
        return out

    def outside(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Exact test: True where a point is outside the allowed set (out of the area or in a no-fly zone)."""
        import shapely

        return ~shapely.contains_xy(self.allowed, np.asarray(x, float), np.asarray(y, float))
