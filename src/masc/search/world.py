"""The world side of the search: where the targets are, and what each camera reports.

Targets are placed at random points of free cells (seeded, at least ``min_spacing_m`` apart). A moving target
follows random waypoints (free cell centres in straight-line view) at constant speed. A camera look of UAV i
at time t covers the footprint cells in line of sight (``SearchGrid.footprint``); for each such cell g it reports

    z_g = 1 with probability pd   if a target is in g,
    z_g = 1 with probability pf   otherwise,

independently (the look model the maps assume). With the ``pass`` look model a cell that was in view at the
UAV's previous look is not looked at again until it has left the footprint. Only this module and the network
know the truth; the agents get the looks.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from masc.search.grid import SearchGrid, Window
from masc.search.voronoi import line_clear


@dataclass
class Targets:
    """Positions (k, 2) of the targets, m; moving ones carry their current waypoint."""

    pos: np.ndarray
    speed_m_s: float = 0.0
    goal: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    @property
    def moving(self) -> bool:
        return self.speed_m_s > 0

    def cells(self, grid: SearchGrid) -> tuple[np.ndarray, np.ndarray]:
        return grid.cells_of(self.pos)


def place_targets(
    grid: SearchGrid,
    count: int,
    rng: np.random.Generator,
    min_spacing_m: float = 0.0,
    positions: list[tuple[float, float]] | None = None,
) -> np.ndarray:
    """(count, 2) target positions in free cells."""
    if positions is not None:
        pos = np.asarray(positions, dtype=float).reshape(-1, 2)
        r, c = grid.cells_of(pos)
        ok = grid.free[r, c] & grid.region.contains(pos)
        if not ok.all():
            bad = int(np.flatnonzero(~ok)[0])
            raise ValueError(f"targets.positions[{bad}] is not in a free cell of the search region")
        return pos
    fr, fc = np.nonzero(grid.free)
    out: list[np.ndarray] = []
    tries = 0
    while len(out) < count:
        i = int(rng.integers(fr.size))
        p = np.array([grid.xs[fc[i]], grid.ys[fr[i]]]) + rng.uniform(-0.5, 0.5, 2) * grid.cell_m * 0.98
        tries += 1
        if tries < 10000 and any(np.hypot(*(p - q)) < min_spacing_m for q in out):
            continue
        out.append(p)
    return np.array(out).reshape(-1, 2)


def _new_goal(grid: SearchGrid, p: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    fr, fc = np.nonzero(grid.free)
    for _ in range(30):
        i = int(rng.integers(fr.size))
        if line_clear(grid.free, float(p[0]), float(p[1]), int(fr[i]), int(fc[i]), grid.x0, grid.y0, grid.cell_m):
            return np.array([grid.xs[fc[i]], grid.ys[fr[i]]])
    return p.copy()


def move_targets(tg: Targets, grid: SearchGrid, dt: float, rng: np.random.Generator) -> None:
    """Advance moving targets by ``dt`` seconds (in place)."""
    if not tg.moving or tg.pos.size == 0:
        return
    if tg.goal.shape != tg.pos.shape:
        tg.goal = np.array([_new_goal(grid, p, rng) for p in tg.pos]).reshape(-1, 2)
    step = tg.speed_m_s * dt
    for k in range(tg.pos.shape[0]):
        d = tg.goal[k] - tg.pos[k]
        n = float(np.hypot(*d))
        if n <= step:
            tg.pos[k] = tg.goal[k]
            tg.goal[k] = _new_goal(grid, tg.pos[k], rng)
        else:
            tg.pos[k] = tg.pos[k] + d / n * step


@dataclass
class Look:
    """One camera look: the window of cells, which were seen, and where a target was reported."""

    t: float
    window: Window
    seen: np.ndarray
    detected: np.ndarray


class Camera:
    """The camera of one UAV (footprint side ``side_m``), with its own random stream."""

    def __init__(
        self,
        grid: SearchGrid,
        side_m: float,
        pd: float,
        pf: float,
        period_s: float,
        look_model: str,
        rng: np.random.Generator,
    ) -> None:
        self.grid = grid
        self.side_m = float(side_m)
        self.pd, self.pf = float(pd), float(pf)
        self.period_s = float(period_s)
        self.per_pass = look_model == "pass"
        self.rng = rng
        self.next_t = 0.0
        self.prev = np.zeros(grid.free.shape, dtype=bool)

    def look(self, t: float, x: float, y: float, h: float, psi: float, target_cells: np.ndarray) -> Look | None:
        """The look at time t, or None between looks. ``target_cells`` (ny, nx) bool holds the truth."""
        if t + 1e-9 < self.next_t:
            return None
        while self.next_t <= t + 1e-9:
            self.next_t += self.period_s
        win, seen = self.grid.footprint(x, y, h, psi, self.side_m)
        if seen.size == 0:
            return Look(t, win, seen, seen.copy())
        rs, cs = win.slices
        if self.per_pass:
            in_view = seen.copy()
            seen = seen & ~self.prev[rs, cs]
            self.prev[:] = False
            self.prev[rs, cs] = in_view
        truth = target_cells[rs, cs]
        u = self.rng.random(seen.shape)
        detected = seen & np.where(truth, u < self.pd, u < self.pf)
        return Look(t, win, seen, detected)
