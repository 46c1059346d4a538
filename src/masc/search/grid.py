"""The search grid: free cells, building heights, the camera footprint and line of sight.

Cells are squares of side ``cell_m``; cell (r, c) has centre ``(xs[c], ys[r])`` (row = North index). A cell
is *free* (searchable) when its centre lies in the region (outer polygon minus holes) and outside every no-fly
polygon and building footprint. *Flyable* positions are everywhere except the no-fly polygons.

Camera footprint: a square of side ``F`` centred below the UAV, aligned with its yaw ``psi`` (clockwise
from North). A cell centre ``c`` is in view when, with ``d = c - p`` and the body axes
``f = (sin psi, cos psi)`` (forward) and ``r = (cos psi, -sin psi)`` (right),
``|d . f| <= F/2`` and ``|d . r| <= F/2``.

Line of sight: the ray from the camera at ``(x, y, h)`` to the ground point ``(cx, cy, 0)`` is sampled every
``cell_m / 2`` metres horizontally; at horizontal fraction ``s`` the ray height is ``h (1 - s)``. The cell is
hidden when a sample lies over a building cell whose roof height is above the ray there. The cell holding
the sample point itself is not tested against its own roof (targets stand on the ground).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from masc.core.geometry import Region


@dataclass(frozen=True)
class Window:
    """A rectangle of cells: rows ``r0 .. r0+nr-1``, columns ``c0 .. c0+nc-1``."""

    r0: int
    c0: int
    nr: int
    nc: int

    @property
    def slices(self) -> tuple[slice, slice]:
        return slice(self.r0, self.r0 + self.nr), slice(self.c0, self.c0 + self.nc)


class SearchGrid:
    """Rasterised search region.

    Parameters
    ----------
    outer, holes : the region polygon, m
    no_fly : no-fly polygons, m
    buildings : (polygon, height_m) pairs
    cell_m : cell side, m
    """

    def __init__(
        self,
        outer: Sequence[Sequence[float]],
        holes: Sequence[Sequence[Sequence[float]]] = (),
        no_fly: Sequence[Sequence[Sequence[float]]] = (),
        buildings: Sequence[tuple[Sequence[Sequence[float]], float]] = (),
        cell_m: float = 25.0,
    ) -> None:
        self.cell_m = float(cell_m)
        region = Region(outer, holes=holes)
        self.region = region
        xs, ys, inside = region.grid(self.cell_m)
        self.xs, self.ys = xs, ys
        self.x0 = float(xs[0] - self.cell_m / 2)
        self.y0 = float(ys[0] - self.cell_m / 2)
        self.ny, self.nx = inside.shape
        gx, gy = np.meshgrid(xs, ys)
        pts = shapely.points(np.column_stack([gx.ravel(), gy.ravel()]))
        nofly = np.zeros(inside.shape, dtype=bool)
        self.no_fly_polys = [Polygon(p) for p in no_fly]
        for poly in self.no_fly_polys:
            nofly |= np.asarray(shapely.covers(poly, pts), dtype=bool).reshape(inside.shape)
        height = np.zeros(inside.shape)
        self.building_polys = []
        for poly_pts, h in buildings:
            poly = Polygon(poly_pts)
            self.building_polys.append((poly, float(h)))
            m = np.asarray(shapely.covers(poly, pts), dtype=bool).reshape(inside.shape)
            height = np.where(m, np.maximum(height, h), height)
        self.height = height
        self.no_fly = nofly
        self.free = inside & ~nofly & (height <= 0)
        if not self.free.any():
            raise ValueError("the search region has no free cell")
        self.n_free = int(self.free.sum())
        self.has_buildings = bool((height > 0).any())
        self.centres = np.stack([gx, gy], axis=-1)  # (ny, nx, 2)

    # -- indexing -------------------------------------------------------------------------------------------
    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the cell holding point (x, y), clipped to the grid."""
        c = int(np.clip(np.floor((x - self.x0) / self.cell_m), 0, self.nx - 1))
        r = int(np.clip(np.floor((y - self.y0) / self.cell_m), 0, self.ny - 1))
        return r, c

    def cells_of(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rows and columns (n,) of points (n, 2), clipped."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        c = np.clip(np.floor((xy[:, 0] - self.x0) / self.cell_m), 0, self.nx - 1).astype(int)
        r = np.clip(np.floor((xy[:, 1] - self.y0) / self.cell_m), 0, self.ny - 1).astype(int)
        return r, c

    def in_no_fly(self, xy: np.ndarray) -> np.ndarray:
        """Mask (n,) of points (n, 2) inside a no-fly polygon."""
        pts = shapely.points(np.asarray(xy, dtype=float).reshape(-1, 2))
        out = np.zeros(len(pts), dtype=bool)
        for poly in self.no_fly_polys:
            out |= np.asarray(shapely.covers(poly, pts), dtype=bool)
        return out

    # -- camera ---------------------------------------------------------------------------------------------
    def footprint(self, x: float, y: float, h: float, psi: float, side_m: float) -> tuple[Window, np.ndarray]:
        """Cells seen by a down-looking camera at (x, y, h) with yaw ``psi``.

        Returns
        -------
        window : the rectangle of cells holding the footprint
        seen : (nr, nc) bool, cell centre inside the footprint, free, and in line of sight
        """
        half = side_m / 2.0
        reach = half * (abs(np.sin(psi)) + abs(np.cos(psi)))  # half-extent of the rotated square
        c0 = int(np.floor((x - reach - self.x0) / self.cell_m))
        c1 = int(np.floor((x + reach - self.x0) / self.cell_m))
        r0 = int(np.floor((y - reach - self.y0) / self.cell_m))
        r1 = int(np.floor((y + reach - self.y0) / self.cell_m))
        c0, r0 = max(c0, 0), max(r0, 0)
        c1, r1 = min(c1, self.nx - 1), min(r1, self.ny - 1)
        if c1 < c0 or r1 < r0:
            return Window(0, 0, 0, 0), np.zeros((0, 0), dtype=bool)
        win = Window(r0, c0, r1 - r0 + 1, c1 - c0 + 1)
        rs, cs = win.slices
        dx = self.xs[cs][None, :] - x
        dy = self.ys[rs][:, None] - y
        s, c = np.sin(psi), np.cos(psi)
        along = dx * s + dy * c
        across = dx * c - dy * s
        seen = (np.abs(along) <= half) & (np.abs(across) <= half) & self.free[rs, cs]
        if self.has_buildings and seen.any():
            seen &= self.line_of_sight(x, y, h, win, seen)
        return win, seen

    def line_of_sight(self, x: float, y: float, h: float, win: Window, mask: np.ndarray) -> np.ndarray:
        """(nr, nc) bool: True where the ground cell centre is visible from (x, y, h) (only ``mask`` cells tested)."""
        rs, cs = win.slices
        rr, cc = np.nonzero(mask)
        tx = self.xs[cs][cc]
        ty = self.ys[rs][rr]
        dist = np.hypot(tx - x, ty - y)
        n_samp = max(2, int(np.ceil(dist.max() / (self.cell_m / 2))) + 1)
        frac = np.linspace(0.0, 1.0, n_samp)[None, :]
        sx = x + (tx - x)[:, None] * frac
        sy = y + (ty - y)[:, None] * frac
        ray_h = h * (1.0 - frac)
        sc = np.clip(np.floor((sx - self.x0) / self.cell_m), 0, self.nx - 1).astype(int)
        sr = np.clip(np.floor((sy - self.y0) / self.cell_m), 0, self.ny - 1).astype(int)
        own = (sr == (rr + win.r0)[:, None]) & (sc == (cc + win.c0)[:, None])
        blocked = (self.height[sr, sc] > ray_h) & ~own
        vis = np.zeros(mask.shape, dtype=bool)
        vis[rr, cc] = ~blocked.any(axis=1)
        return vis
