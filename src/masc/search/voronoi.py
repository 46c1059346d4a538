"""Geodesic Voronoi cells on the grid, and the seed's two goal rules (seed Part IV step 4).

Free cells form a graph: 8-neighbours, edge length ``cell`` (orthogonal) or ``cell sqrt 2`` (diagonal, only
when both orthogonal cells beside it are free, so a path never cuts the corner of a wall). The geodesic
distance d(g, i) from cell g to UAV i is the shortest path length in that graph from the free cell nearest
to the UAV; a multi-source Dijkstra labels every free cell with its nearest UAV:

    V_i = { g free : d(g, i) <= d(g, j) for every j }   (ties to the lower index).

In a non-convex region (an L, a region with no-fly zones) the cells of V_i are reached by paths inside the
region, never through walls; the cells together partition the free cells reachable from some UAV.

Goal rules inside V_i, with the density eta_g = exp(-k |Q_g|) (high where the map is uncertain):

* centroid:   c_i = sum_g eta_g x_g / sum_g eta_g, snapped to the cell of V_i nearest to it (c_i may lie
  outside a non-convex V_i);
* max uncertainty: argmax_g eta_g, ties broken by the smaller geodesic distance.

The UAV flies toward the goal along the geodesic path: the waypoint is the farthest cell of the path that
is in straight-line view through free cells.

Reference: the seed, Part IV; J. Cortes et al., "Coverage control for mobile sensing networks", IEEE TRA
2004 (Voronoi centroids); Hu, Xie, Lum & Xu, IEEE TCST 2013.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra


class GeodesicGraph:
    """The 8-connected graph of the free cells of a grid.

    Parameters
    ----------
    free : (ny, nx) bool
    cell_m : cell side, m
    """

    def __init__(self, free: np.ndarray, cell_m: float) -> None:
        self.free = np.asarray(free, dtype=bool)
        self.cell_m = float(cell_m)
        ny, nx = self.free.shape
        self.shape = (ny, nx)
        self.node = -np.ones((ny, nx), dtype=np.int64)
        fr, fc = np.nonzero(self.free)
        self.node[fr, fc] = np.arange(fr.size)
        self.rc = np.column_stack([fr, fc])
        rows: list[np.ndarray] = []
        cols: list[np.ndarray] = []
        wts: list[np.ndarray] = []
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            r2, c2 = fr + dr, fc + dc
            ok = (r2 >= 0) & (r2 < ny) & (c2 >= 0) & (c2 < nx)
            a, b = fr[ok], fc[ok]
            r2, c2 = r2[ok], c2[ok]
            ok2 = self.free[r2, c2]
            if dr and dc:
                ok2 &= self.free[a + dr, b] & self.free[a, b + dc]
            a, b, r2, c2 = a[ok2], b[ok2], r2[ok2], c2[ok2]
            w = self.cell_m * (np.sqrt(2.0) if dr and dc else 1.0)
            rows += [self.node[a, b], self.node[r2, c2]]
            cols += [self.node[r2, c2], self.node[a, b]]
            wts += [np.full(a.size, w), np.full(a.size, w)]
        n = fr.size
        self.matrix = csr_matrix((np.concatenate(wts), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
        # nearest free cell of every cell (for sources outside the free area)
        _, idx = ndimage.distance_transform_edt(~self.free, return_indices=True)
        self.nearest_free = idx  # (2, ny, nx)

    def source_node(self, r: int, c: int) -> int:
        rr, cc = int(self.nearest_free[0, r, c]), int(self.nearest_free[1, r, c])
        return int(self.node[rr, cc])

    def voronoi(self, sources: list[tuple[int, int]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Geodesic Voronoi labels of every cell.

        Parameters
        ----------
        sources : (row, col) of each UAV (any cell; mapped to the nearest free one)

        Returns
        -------
        label : (ny, nx) int, index into ``sources`` of the nearest UAV, -1 for non-free or unreachable
        dist : (ny, nx) geodesic distance to that UAV, m (inf where label is -1)
        pred : (n_free,) predecessor node on the shortest path toward the source (-9999 at sources)
        """
        nodes = [self.source_node(r, c) for r, c in sources]
        _, first = np.unique(nodes, return_index=True)
        order = np.sort(first)  # keep the first (lowest-index) UAV for a shared start cell
        src_nodes = np.array([nodes[i] for i in order])
        dist, pred, src = dijkstra(
            self.matrix, directed=False, indices=src_nodes, min_only=True, return_predecessors=True
        )
        node_to_uav = -np.ones(self.rc.shape[0] + 1, dtype=np.int64)
        for i in order[::-1]:
            node_to_uav[nodes[i]] = int(i)
        lab = np.where(src >= 0, node_to_uav[np.where(src >= 0, src, -1)], -1)
        label = -np.ones(self.shape, dtype=np.int64)
        d = np.full(self.shape, np.inf)
        label[self.rc[:, 0], self.rc[:, 1]] = lab
        d[self.rc[:, 0], self.rc[:, 1]] = dist
        return label, d, pred

    def path_to(self, pred: np.ndarray, r: int, c: int) -> list[tuple[int, int]]:
        """Cells from the source to cell (r, c) along ``pred`` (empty when unreachable)."""
        node = int(self.node[r, c])
        if node < 0:
            return []
        out = []
        guard = 0
        while node >= 0 and guard < pred.size + 1:
            out.append((int(self.rc[node, 0]), int(self.rc[node, 1])))
            node = int(pred[node])
            guard += 1
        return out[::-1]


def density(q: np.ndarray, k: float) -> np.ndarray:
    """eta = exp(-k |Q|)."""
    return np.exp(-k * np.abs(q))


def centroid_goal(own: np.ndarray, eta: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> tuple[int, int] | None:
    """Cell of ``own`` (bool (ny, nx)) nearest to the eta-weighted centroid of ``own``; None if ``own`` is empty."""
    w = np.where(own, eta, 0.0)
    tot = w.sum()
    if tot <= 0:
        return None
    cx = float((w.sum(axis=0) * xs).sum() / tot)
    cy = float((w.sum(axis=1) * ys).sum() / tot)
    rr, cc = np.nonzero(own)
    i = int(np.argmin((xs[cc] - cx) ** 2 + (ys[rr] - cy) ** 2))
    return int(rr[i]), int(cc[i])


def max_uncertainty_goal(own: np.ndarray, eta: np.ndarray, dist: np.ndarray) -> tuple[int, int] | None:
    """Cell of ``own`` with the largest eta; ties (within 1e-9 relative) go to the geodesically nearest."""
    if not own.any():
        return None
    w = np.where(own, eta, -1.0)
    best = w.max()
    cand = own & (w >= best * (1 - 1e-9))
    dd = np.where(cand, dist, np.inf)
    r, c = np.unravel_index(int(np.argmin(dd)), dd.shape)
    return int(r), int(c)


def line_clear(
    free: np.ndarray, x0: float, y0: float, r1: int, c1: int, x_origin: float, y_origin: float, cell_m: float
) -> bool:
    """True when the straight segment from (x0, y0) to the centre of cell (r1, c1) stays over free cells."""
    x1 = x_origin + (c1 + 0.5) * cell_m
    y1 = y_origin + (r1 + 0.5) * cell_m
    n = max(2, int(np.hypot(x1 - x0, y1 - y0) / (cell_m / 2)) + 1)
    s = np.linspace(0.0, 1.0, n)
    cc = np.clip(np.floor((x0 + (x1 - x0) * s - x_origin) / cell_m), 0, free.shape[1] - 1).astype(int)
    rr = np.clip(np.floor((y0 + (y1 - y0) * s - y_origin) / cell_m), 0, free.shape[0] - 1).astype(int)
    inside = free[rr, cc]
    # the UAV may start outside the free area: test from the first free sample on
    first = int(np.argmax(inside)) if inside.any() else n
    return bool(inside[first:].all())
