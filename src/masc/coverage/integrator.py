"""The single-integrator node of the seed's Matlab excerpt (``mode: matlab``).

Its position is its station: every step it moves by at most ``VR`` towards the station the distributed
iteration (:class:`~masc.coverage.agent.StationPlanner`, steps 2-5) gives, inside the link-preserving disks of
its physical RNG links (:mod:`masc.coverage.connectivity`), so its link graph stays connected at every step.
At the first step the cluster hears itself and every node computes the same whole-set plan
(:func:`~masc.coverage.plan.deployment_plan`); after a failure the nodes go back to the iteration.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.coverage.agent import CoverageReport
from masc.coverage.connectivity import constrained_step, rng_keep
from masc.coverage.params import CoverageBeacon, CoverageParams, payload_of
from masc.coverage.plan import deployment_plan
from masc.coverage.station_planner import StationPlanner


class IntegratorCoverageAgent:
    """A single-integrator UAV of the seed's Matlab excerpt: its position is its station.

    ``own`` is (x, y); the command is the velocity (vx, vy) for one step (|v| <= VR / dt).
    """

    def __init__(self, uav_id: int, start: np.ndarray, params: CoverageParams) -> None:
        self.id = uav_id
        self.p = params
        self.planner = StationPlanner(uav_id, start, params)
        self._fixed = False
        self._prev: dict[int, np.ndarray] = {}
        self._pos = np.asarray(start, float).copy()

    @property
    def station(self) -> np.ndarray:
        return self.planner.station

    def report(self) -> CoverageReport:
        return CoverageReport(np.asarray(self.planner.station, float).copy())

    def _lost_neighbour(self, neigh: dict[int, CoverageBeacon]) -> bool:
        """A neighbour heard last step, well inside the range, fell silent (it failed)."""
        for j, q in self._prev.items():
            if j not in neigh and float(np.hypot(*(q - self._pos))) < 0.9 * self.p.link_range:
                return True
        return False

    def act(self, t: float, own: np.ndarray, sensed: Any, inbox: list[Message]) -> tuple[np.ndarray, list[Message]]:
        p = self.p
        neigh = payload_of(inbox)
        pos = np.asarray(own[:2], float)
        if self._fixed and self._lost_neighbour(neigh):
            self._fixed = False  # a failure: back to the distributed iteration, which re-partitions
        if self._fixed:
            station = self.planner.station
        elif p.optimise_plan and neigh and not self.planner.started and len(neigh) >= 3:
            # the whole cluster hears itself at the start: the on-board whole-set plan
            poses = {j: (np.asarray(m.pos_m, float), 0.0) for j, m in neigh.items()}
            poses[self.id] = (pos.copy(), 0.0)
            station = deployment_plan(p, poses)[self.id].copy()
            self.planner.station = station
            self.planner.started = True
            self._fixed = True
        else:
            station = self.planner.update(neigh, pos, 0.0)
        self._prev = {j: np.asarray(m.pos_m, float) for j, m in neigh.items()}
        goal = station
        d = goal - pos
        n = float(np.hypot(*d))
        if n > p.speed * p.dt:
            goal = pos + d * (p.speed * p.dt / n)
        positions = {j: np.asarray(neigh[j].pos_m, float) for j in neigh}
        heard_by = {j: frozenset(int(k) for k in neigh[j].heard) for j in neigh}
        kept = rng_keep(self.id, pos, positions, heard_by, p.link_range)
        partners = np.array([positions[j] for j in kept]).reshape(-1, 2)
        new = constrained_step(pos, goal, partners, p.link_range) if self.planner.started else pos
        vel = (new - pos) / p.dt
        self._pos = new.copy()
        beacon = CoverageBeacon(
            station_m=station.copy(),
            pos_m=new.copy(),
            vel_m_s=vel,
            heard=tuple(sorted(neigh)),
            cell_radius_m=self.planner.cell_radius,
        )
        return vel, [beacon.message(self.id, t)]


def integrator_step(
    state: np.ndarray, command: np.ndarray, dt: float, rng: np.random.Generator | None = None
) -> np.ndarray:
    """Single integrators: ``x += u dt`` for states (n, 2) and velocities (n, 2)."""
    return np.asarray(state, float) + np.asarray(command, float) * dt
