"""Steps 2-5 of the seed's coverage iteration: the station a UAV plans to hold, from its neighbours' broadcasts.

See :mod:`masc.coverage.agent` for the equations (Voronoi cell, minimax centre, covered-area ascent averaged
over the common loiter offsets, travel-time term, link-preserving step).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.affinity import translate
from shapely.geometry.base import BaseGeometry

from masc.coverage.connectivity import constrained_step, rng_keep
from masc.coverage.params import CoverageBeacon, CoverageParams
from masc.coverage.voronoi import cell_vertices, farthest_distance, minimax_centre, voronoi_cell

LAMBDAS = np.linspace(0.0, 1.0, 11)
_ANG = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
_RING = np.column_stack([np.cos(_ANG), np.sin(_ANG)])


class StationPlanner:
    """Steps 2-5: the station a UAV plans to hold, from what its neighbours broadcast."""

    def __init__(self, uav_id: int, station: np.ndarray, params: CoverageParams) -> None:
        self.id = uav_id
        self.station = np.asarray(station, float).copy()
        self.p = params
        self.cell: BaseGeometry | None = None
        self.cell_radius = float("nan")
        self.kept: list[int] = []
        r_n = params.loiter_radius * params.loiter_slack
        self._shifted: list[BaseGeometry] = []
        self._region: BaseGeometry = params.area
        if r_n > 0 and params.loiter_phases > 1:
            ang = 2 * np.pi * np.arange(params.loiter_phases) / params.loiter_phases
            self._shifted = [translate(params.area, -r_n * np.cos(a), -r_n * np.sin(a)) for a in ang]
            self._region = params.area.buffer(r_n + 1.0)
        self.started = False
        self.heard_once = False

    def update(self, neigh: dict[int, CoverageBeacon], turn_centre: np.ndarray, psi: float) -> np.ndarray:
        """The next station from the neighbours' broadcasts (id -> payload) of the same snapshot."""
        p = self.p
        if not self.started:  # step 1 of the seed: initialise (announce the station, learn the neighbours)
            if neigh or self.heard_once:
                self._spread(neigh)
                self.started = True
            self.heard_once = True
            return self.station
        ids = sorted(neigh)
        others = [np.asarray(neigh[j].station_m, float) for j in ids]
        ties = [1 if self.id < j else -1 for j in ids]
        wide = voronoi_cell(self._region, self.station, others, ties)
        cell = wide.intersection(p.area) if self._shifted else wide
        self.cell = cell
        if cell.is_empty or wide.is_empty:
            centre = np.asarray(p.area.centroid.coords[0], float)
            target = centre
        else:
            centre, self.cell_radius = minimax_centre(cell)
            if self.cell_radius > p.deploy_factor * p.gradient_radius:
                target = self._best_on_segment(cell, centre, turn_centre, psi)
            else:
                target = self._gradient_step(wide)
        step = target - self.station
        n = float(np.hypot(*step))
        max_step = p.plan_speed * p.dt
        if n > max_step:
            target = self.station + step * (max_step / n)
        stations = {j: np.asarray(neigh[j].station_m, float) for j in ids}
        heard_by = {j: frozenset(int(k) for k in neigh[j].heard) for j in ids}
        self.kept = rng_keep(self.id, self.station, stations, heard_by, p.reach)
        partners = np.array([stations[j] for j in self.kept]).reshape(-1, 2)
        self.station = constrained_step(self.station, target, partners, p.reach)
        return self.station

    def _spread(self, neigh: dict[int, CoverageBeacon]) -> None:
        """First plan: slots evenly spaced on a ring around the start cluster, in the order of the bearings.

        A UAV inside the start cluster would otherwise keep an inner Voronoi cell (a hub) that the
        disk-covering iteration rarely leaves; on the ring every UAV starts in convex position. Each agent
        ranks the bearings of the cluster it hears from the cluster's centroid and takes the slot of its
        rank, so the agents of a cluster that hears itself agree without further messages. The chord
        between slots, ``2 rho sin(pi / n)``, is kept below the link reach.
        """
        ids = sorted([*neigh, self.id])
        pts = {j: np.asarray(neigh[j].pos_m, float) for j in neigh}
        pts[self.id] = self.station
        c = np.mean([pts[j] for j in ids], axis=0)
        bearing = {j: float(np.arctan2(*(pts[j] - c)[::-1])) for j in ids}
        order = sorted(ids, key=lambda j: (bearing[j], j))
        n = len(order)
        offsets = np.array([bearing[j] - 2 * np.pi * k / n for k, j in enumerate(order)])
        theta0 = float(np.angle(np.exp(1j * offsets).mean())) if n > 1 else bearing[self.id]
        theta = theta0 + 2 * np.pi * order.index(self.id) / n
        rho = 0.5 * float(np.sqrt(self.p.area.area / np.pi))
        if n > 1:
            rho = min(rho, 0.9 * self.p.reach / (2 * np.sin(np.pi / n)) if n > 2 else 0.45 * self.p.reach)
        hub = self.p.area.centroid
        if not self.p.area.contains(hub):
            hub = self.p.area.representative_point()
        centre = np.array([hub.x, hub.y]) if self.p.ring_at_area_centre else c
        self.station = centre + rho * np.array([np.cos(theta), np.sin(theta)])

    def _gradient_step(self, cell: BaseGeometry) -> np.ndarray:
        """Ascent step on the covered area: ``dA/ds_i = integral of the outward normal over arcs in V_i``.

        With a synchronised loiter every disk is shifted by the same offset ``o = R_n u(psi_ref)``, and
        the area covered at that phase is the area of ``Q - o`` covered by the station disks. The step
        follows the mean gradient over ``loiter_phases`` offsets (cells ``V_i ^ (Q - o_k)``).
        """
        p = self.p
        if self._shifted:
            r = p.coverage_radius
            cells = [cell.intersection(q) for q in self._shifted]
        else:
            r = p.gradient_radius
            cells = [cell]
        pts = shapely.points(self.station[None, :] + r * _RING)
        g = np.zeros(2)
        for c in cells:
            if c.is_empty:
                continue
            inside = np.asarray(shapely.covers(c, pts), dtype=bool)
            g += _RING[inside].sum(axis=0) * (2 * np.pi * r / len(_RING))
        g /= len(cells)
        n = float(np.hypot(*g))
        if n < 1e-12:
            return self.station.copy()
        return np.asarray(self.station + g / n * min(p.plan_speed * p.dt, p.gradient_gain * n))

    def _best_on_segment(
        self, cell: BaseGeometry, centre: np.ndarray, turn_centre: np.ndarray, psi: float
    ) -> np.ndarray:
        p = self.p
        cand = self.station[None, :] + LAMBDAS[:, None] * (centre - self.station)[None, :]
        h = farthest_distance(cell_vertices(cell), cand)
        shortfall = np.maximum(h - p.effective_radius, 0.0) / p.speed
        d = cand - turn_centre[None, :]
        dist = np.hypot(d[:, 0], d[:, 1])
        travel = dist / p.speed
        if p.omega > 0:
            bearing = np.arctan2(d[:, 0], d[:, 1])  # yaw convention
            dpsi = np.abs(np.angle(np.exp(1j * (bearing - psi))))
            travel = travel + np.where(dist > 1.0, dpsi / p.omega, 0.0)
        cost = shortfall + p.travel_weight * travel
        return np.asarray(cand[int(np.argmin(cost))])
