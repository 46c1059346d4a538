"""Waypoints under the fixed-wing limits: lanes, the lane auction, Dubins approaches.

Sweep planner (the default; it replaces the seed's steps 4-5, see ``docs/search.md``):

* The free cells are cut into north-south *lanes* of ``w`` columns, ``w = floor((F - 2 m) / cell) + 1``, so
  that every cell centre of a lane is within ``F/2 - m`` of the lane's centre line (F footprint side,
  m = 10 m of tracking margin); every lane has w columns and the set is centred on the region (the outer lanes
  may reach past its edge), so that the lane after the next one is always 2 w cell >= 2 R away and a half
  circle joins them (a turn onto the adjacent lane is a slow bulb). A lane is split into *segments*
  at rows where it has no free cell or where its centre line would come within 40 m of a no-fly cell. A segment is flown
  straight in either direction, extended by ``F/2 - cell/2 - 25 m`` past its end cells (about 7 looks of an
  end cell at 16.4 m/s), but never into a no-fly zone.
* Team plan (``teamplan``): each UAV computes which teammate flies which segment in which order, minimising
  the expected time to find every target; it follows its own sequence, skipping passes that are no longer
  fresh or that a teammate claims, then falls back to the auction below over every fresh segment.
* Auction (in ``agent``; the only rule for moving targets): a UAV that needs a task considers the first n
  *fresh* segments in lane order (west
  to east, at least half of the cells unresolved in its own map, not claimed by another UAV) and takes the
  one of least time ``T_go + T_seg``: ``T_go`` the Dubins time from its pose to the entry pose (shortest path
  with bounded curvature, radius R = max(v / r_max, v^2 / (g tan phi_max))), ``T_seg`` the pass length over v.
  Claims travel in every message and are relayed; of two claims of one segment, a protected one (its UAV is
  on the pass, or has held it for 10 s) wins, then the lower UAV id. With moving targets the n candidates are
  the segments of most probability mass, scored by mass / time. When no fresh segment is left, the UAV
  mop-ups single unresolved cells (the most probable per second of flight first) with a short pass.
* The approach to a pass is a Dubins path (planned with 1.08 R) followed by pure pursuit; the straight pass
  is tracked by the vector field (Nelson et al., IEEE TRO 2007)

      psi_d = psi_l + chi_inf (2/pi) atan(k e),   e = d_E (y - a_y) - d_N (x - a_x)

  (psi_l pass yaw, d its unit vector (East, North), a a point of the line, e the signed cross-track error,
  positive to the left, chi_inf = 90 deg, k = 1/40 m^-1). The guidance model bounds turn rate, bank and
  airspeed.

Separation from the other UAVs and the geofence are not the planner's: the safety layer
(``masc.runtime.safety``) has the last word on every command.

Dubins lengths and approach paths come from :mod:`masc.vehicles.dubins` (all six words, end poses checked).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from masc.core.geometry import wrap_pi
from masc.search.grid import SearchGrid

TWO_PI = 2.0 * np.pi
NOFLY_CLEARANCE_M = 40.0


@dataclass(frozen=True)
class Segment:
    """A straight pass: centre line x = ``x`` from ``y_lo`` to ``y_hi`` (m), and the free cells it covers."""

    index: int
    lane: int
    x: float
    y_lo: float
    y_hi: float
    cells: np.ndarray  # flat indices (r * nx + c) of free cells

    @property
    def length_m(self) -> float:
        return self.y_hi - self.y_lo

    def entry(self, direction: int) -> tuple[float, float, float]:
        """Entry pose (x, y, yaw rad) flying north (+1) or south (-1)."""
        return (self.x, self.y_lo, 0.0) if direction > 0 else (self.x, self.y_hi, np.pi)


def lane_width_cells(footprint_m: float, cell_m: float, overlap: float = 0.0, margin_m: float = 10.0) -> int:
    """Columns per lane such that every cell centre is inside the footprint with ``margin_m`` to spare."""
    eff = footprint_m * (1.0 - overlap) - 2.0 * margin_m
    return max(1, int(np.floor(eff / cell_m + 1e-9)) + 1) if eff > 0 else 1


def make_segments(grid: SearchGrid, footprint_m: float, overlap: float = 0.0) -> list[Segment]:
    """Lanes and their segments for a grid (see the module docstring)."""
    w = lane_width_cells(footprint_m, grid.cell_m, overlap)
    cols = np.flatnonzero(grid.free.any(axis=0))
    c_lo, c_hi = int(cols.min()), int(cols.max()) + 1
    n_lanes = int(np.ceil((c_hi - c_lo) / w))
    # every lane is w columns wide, the set centred on the region (the outer lanes may reach past its edge):
    # a constant spacing keeps the half-circle turn to the next lane but one (2 w cell >= 2 R) open everywhere
    pad = (n_lanes * w - (c_hi - c_lo)) // 2
    edges = c_lo - pad + w * np.arange(n_lanes + 1)
    ext = max(0.0, footprint_m / 2 - grid.cell_m / 2 - 25.0)
    out: list[Segment] = []
    for lane in range(n_lanes):
        a_lane, b = int(edges[lane]), int(edges[lane + 1])
        x = grid.x0 + (a_lane + b) / 2 * grid.cell_m
        a, b = max(a_lane, 0), min(b, grid.nx)
        band = grid.free[:, a:b]
        # the centre line keeps NOFLY_CLEARANCE_M from no-fly cells
        cx0 = int(np.floor((x - NOFLY_CLEARANCE_M - grid.x0) / grid.cell_m))
        cx1 = int(np.floor((x + NOFLY_CLEARANCE_M - grid.x0) / grid.cell_m))
        blocked: np.ndarray = np.asarray(grid.no_fly[:, max(cx0, 0) : min(cx1, grid.nx - 1) + 1].any(axis=1))
        ok = band.any(axis=1) & ~blocked
        rows = np.flatnonzero(ok)
        if rows.size == 0:
            continue
        breaks = np.flatnonzero(np.diff(rows) > 1)
        starts = np.concatenate([[0], breaks + 1])
        ends = np.concatenate([breaks, [rows.size - 1]])
        for s, e in zip(starts, ends, strict=True):
            r0, r1 = int(rows[s]), int(rows[e])
            rr, cc = np.nonzero(band[r0 : r1 + 1])
            cells = (rr + r0) * grid.nx + (cc + a)
            # do not extend a pass into a no-fly zone that ends it
            lo = 0.0 if r0 > 0 and bool(blocked[r0 - 1]) else ext
            hi = 0.0 if r1 < grid.ny - 1 and bool(blocked[r1 + 1]) else ext
            out.append(
                Segment(
                    len(out), lane, float(x), float(grid.ys[r0] - lo), float(grid.ys[r1] + hi), cells.astype(np.int64)
                )
            )
    return out


def pursue(x: float, y: float, path: np.ndarray, idx: int, lookahead: int = 3) -> tuple[float, int]:
    """Pure pursuit on a sampled path: (yaw command, new progress index)."""
    hi = min(len(path), idx + 12)
    d = np.hypot(path[idx:hi, 0] - x, path[idx:hi, 1] - y)
    idx = idx + int(np.argmin(d))
    tgt = path[min(len(path) - 1, idx + lookahead)]
    return bearing(x, y, float(tgt[0]), float(tgt[1])), idx


def line_follow_yaw(
    x: float, y: float, ax: float, ay: float, yaw_l: float, k: float = 1 / 40.0, chi_inf: float = np.pi / 2
) -> float:
    """Vector-field yaw command (rad) to track the line through (ax, ay) with yaw ``yaw_l``."""
    de, dn = np.sin(yaw_l), np.cos(yaw_l)
    e = de * (y - ay) - dn * (x - ax)
    return float(wrap_pi(yaw_l + chi_inf * (2 / np.pi) * np.arctan(k * e)))


def along_track(x: float, y: float, seg: Segment, direction: int) -> float:
    """Distance flown along a segment (m) from its entry, in the flight direction."""
    return (y - seg.y_lo) if direction > 0 else (seg.y_hi - y)


def bearing(x: float, y: float, tx: float, ty: float) -> float:
    """Yaw (rad, clockwise from North) from (x, y) to (tx, ty)."""
    return float(np.arctan2(tx - x, ty - y))
