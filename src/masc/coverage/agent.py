"""Air-net coverage agent nodes: the seed's per-UAV steps, one node per UAV.

Every control step, agent ``i`` (seed Part V, steps 1-5 and connectivity maintenance):

1. reads its inbox: the broadcasts ``{station s_j, position p_j, velocity, heard ids}`` of the neighbours
   whose links reached it (the network model decides; a failed UAV sends nothing and simply vanishes);
2. computes its Voronoi cell ``V_i`` in the area from its own station and the neighbours' stations;
3. computes the coverage cost ``H_i(x) = max_{q in V_i} ||q - x||`` and its minimiser ``c_i`` (minimax
   centre). While ``H_i(c_i) > deploy_factor * R_eff`` (``R_eff = Rc - r_loiter``, what a disk whose centre
   circles at ``r_loiter`` covers in every phase) the station heads for ``c_i`` (step 4); otherwise it
   ascends the covered area, ``dA/ds_i = integral over the arcs of circle(s_i, Rc) inside V_i of the
   outward normal`` (Cortes, Martinez & Bullo 2005), averaged over ``loiter_phases`` common loiter offsets
   ``o_k`` (cells ``V_i ^ (Q - o_k)``), because phase-synchronised disks are all shifted by the same ``o``;
4. travel-time term: ``J(x) = max(H_i(x) - R_eff, 0) / v + w T_i(x)`` over points ``x`` on the segment from
   ``s_i`` to ``c_i``, with ``T_i(x) = ||x - k_i|| / v + Delta psi / omega`` the time for the UAV's turn
   centre ``k_i`` to reach ``x`` under the turn-rate limit (``w < 1``: coverage first; when the cell is
   covered anyway, the nearest covering station wins);
5. moves its station (next waypoint) by at most ``plan_speed * dt``, inside the link-preserving disks of
   its kept (RNG) links (:mod:`masc.coverage.connectivity`), and
6. flies (fixed wing): at the start the whole cluster's stations and its connectivity-verified flight to
   them are computed on board (:mod:`masc.coverage.plan`, :mod:`masc.coverage.deploy`), by every UAV from
   the same start poses, relayed in the beacons, once the whole roster's are known (or after a bounded
   wait; :meth:`FixedWingCoverageAgent._ready_to_deploy`), so that lossy links cannot split the plan; each UAV flies its
   planned track into the phase-synchronised loiter around its station and then holds it with a
   phase-steered vector field (:meth:`FixedWingCoverageAgent._fly`). When a UAV stays silent while the
   plan says it should be heard (a failure, :mod:`masc.coverage.liveness`), the failed ids and the time
   each went silent spread with the broadcasts, and every survivor computes the same new station set and
   the same verified flight there, flown from a common start time (:meth:`FixedWingCoverageAgent._plan_recovery`). With
   ``deployment: direct`` each UAV instead flies its own earliest Dubins rendezvous and a failure makes the
   neighbourhood re-partition for ``repartition_s`` (synchronous rounds of steps 2-5) and fly once to its
   new station. The single-integrator node of ``matlab`` mode is :mod:`masc.coverage.integrator`.

Symbols -> names: ``s_i`` ``station``; ``c_i`` ``centre``; ``R_eff`` ``effective_radius``; ``w``
``travel_weight``; ``k_i`` ``turn_centre``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.coverage.connectivity import rng_keep
from masc.coverage.deploy import DeploymentPlan, Track, track_yaw
from masc.coverage.liveness import SilenceDetector
from masc.coverage.params import CoverageBeacon, CoverageParams, payload_of
from masc.coverage.plan import choose_phase, deployment_plan, flight_plan, recovery_plan, replan_survivors
from masc.coverage.rendezvous import loiter_point, plan_rendezvous
from masc.coverage.station_planner import StationPlanner
from masc.vehicles.guidance import PSI, V, X, Y

__all__ = ["CoverageParams", "CoverageReport", "FixedWingCoverageAgent", "StationPlanner", "payload_of"]


@dataclass(frozen=True)
class CoverageReport:
    """A coverage UAV's telemetry: its committed station (2,) m, the UAVs it has declared failed, and whether it
    has left its initial phase (a fixed-wing UAV has planned its deployment)."""

    station: np.ndarray
    declared_failed: frozenset[int] = frozenset()
    deployed: bool = True


class FixedWingCoverageAgent:
    """A fixed-wing air-net UAV: plans its station, joins the synchronised loiter, guards its links.

    ``own`` is its guidance-model state row (x, y, h, v, psi, phi, gamma); the command is
    (airspeed m/s, altitude m, yaw rad).
    """

    def __init__(self, uav_id: int, start_station: np.ndarray, params: CoverageParams) -> None:
        self.id = uav_id
        self.p = params
        self.planner = StationPlanner(uav_id, start_station, params)
        self.committed = np.asarray(start_station, float).copy()
        self.psi_ref0 = params.psi_ref0
        self.mode = "init"
        self.guarding = False
        self.tau_s = float("nan")
        self.known: frozenset[int] = frozenset()
        self._captured = False
        self._t = 0.0
        self._pos = np.asarray(start_station, float).copy()
        self._repartition_until = -1.0
        self.plan_all: dict[int, np.ndarray] = {}
        self.track: Track | None = None
        self.flight: DeploymentPlan | None = None
        self._next_flight: DeploymentPlan | None = None
        self.failed_at: dict[int, float] = {}
        self.failed: frozenset[int] = frozenset()
        reach = params.link_range - params.fail_margin_m
        self.liveness = SilenceDetector(uav_id, params.fail_after_s, params.dt, reach)
        self._pending = False
        self._last_neigh: dict[int, CoverageBeacon] = {}
        self.start_poses: dict[int, tuple[float, float, float]] = {}  # id -> (x m, y m, yaw rad) at the start
        self._t_first = 0.0

    @property
    def station(self) -> np.ndarray:
        return self.committed

    def report(self) -> CoverageReport:
        return CoverageReport(self.committed.copy(), self.failed, self.mode != "init")

    def act(self, t: float, own: np.ndarray, sensed: Any, inbox: list[Message]) -> tuple[np.ndarray, list[Message]]:
        p = self.p
        pos = own[[X, Y]]
        psi = float(own[PSI])
        vel = own[V] * np.array([np.sin(psi), np.cos(psi)])
        turn_centre = pos + p.loiter_radius * np.array([np.cos(psi), -np.sin(psi)])
        neigh = payload_of(inbox)
        self._t = t
        self._pos = pos
        if self.mode == "init":
            yaw_c = psi
            if not self.start_poses:
                self.start_poses[self.id] = (float(pos[0]), float(pos[1]), psi)
                self._t_first = t
            for m in neigh.values():
                for j, x, y, yaw in m.start_poses:
                    self.start_poses.setdefault(int(j), (x, y, yaw))
            if self._ready_to_deploy(t, neigh):
                self._deploy(t)
        else:
            self._refine(neigh, turn_centre, psi)
            yaw_c = self._fly(t, pos, psi)
            yaw_c = self._guard(pos, vel, neigh, yaw_c)
        self.known = frozenset(neigh)
        beacon = CoverageBeacon(
            station_m=self.planner.station.copy(),
            pos_m=pos.copy(),
            vel_m_s=vel,
            heard=tuple(sorted(neigh)),
            cell_radius_m=self.planner.cell_radius,
            loitering=self.mode == "loiter",
            failed=tuple(sorted(self.failed)),
            failed_at_s=tuple(sorted(self.failed_at.items())),
            last_heard_s=self.liveness.table(),
            start_poses=self._start_poses_to_send(t),
        )
        return np.array([p.speed, p.altitude, yaw_c]), [beacon.message(self.id, t)]

    def _ready_to_deploy(self, t: float, neigh: dict[int, CoverageBeacon]) -> bool:
        """Plan once the whole roster's start poses are known, or at ``deploy_wait_s`` with those that are.

        Every member plans the deployment on its own, so the plans agree only when they start from the same
        poses of the same members. The start poses spread by relay (:attr:`CoverageBeacon.start_poses`), so
        under packet loss a member that missed a neighbour's beacons still learns its pose from a third one;
        the wait is bounded so that a UAV lost before the deployment does not hold the others back. With no
        roster size given (``team_size`` 0) the first UAVs heard make the cluster, as in the seed.
        """
        p = self.p
        if p.team_size <= 0:
            return bool(neigh)
        if len(self.start_poses) >= p.team_size:
            return True
        return len(self.start_poses) > 1 and t - self._t_first >= p.deploy_wait_s - 1e-9

    def _start_poses_to_send(self, t: float) -> tuple[tuple[int, float, float, float], ...]:
        """The known start poses, relayed while some member may still be gathering them."""
        if t - self._t_first > self.p.deploy_wait_s + 1e-9:
            return ()
        return tuple((j, *pose) for j, pose in sorted(self.start_poses.items()))

    def _deploy(self, t: float) -> None:
        """Plan the deployment of the gathered cluster from its start poses (the same plan on every member)."""
        poses = {j: (np.array([x, y]), yaw) for j, (x, y, yaw) in sorted(self.start_poses.items())}
        stations = deployment_plan(self.p, poses)
        if self.p.planned_deployment:
            # ranked by when the planned coverage is held, not first touched (a plan that touches 95 % early
            # and dips while the UAVs turn into their loiters is no coverage a user can rely on); it starts
            # at the time of the start poses, and a UAV that planned later joins its track where it is now
            plan = flight_plan(self.p, poses, stations, self._t_first, objective="held")
            self.flight = plan
            self.track = plan.tracks[self.id]
            self.psi_ref0 = self.track.clock.psi0
            stations = {j: tr.station for j, tr in plan.tracks.items()}  # the plan may swap stations
        else:
            self.psi_ref0 = choose_phase(self.p, poses, stations, self._t_first)
        self.committed = stations[self.id].copy()
        self.planner.station = self.committed.copy()
        self.plan_all = {j: np.asarray(st, float).copy() for j, st in stations.items()}
        self.planner.started = True
        self.mode = "transit"

    def _refine(self, neigh: dict[int, CoverageBeacon], turn_centre: np.ndarray, psi: float) -> None:
        """On-line distributed iteration once the neighbourhood loiters (or lost a member: a failure)."""
        gone = self.known - frozenset(neigh)
        # a neighbour that was holding its station and fell silent although it should still be in range
        # (its last position advanced by its velocity) has failed: re-partition
        lost = False
        for j in gone:
            m = self._last_neigh.get(j)
            if m is not None and self.mode == "loiter" and m.loitering:
                pred = np.asarray(m.pos_m, float) + np.asarray(m.vel_m_s, float) * self.p.dt
                if float(np.hypot(*(pred - self._pos))) < self.p.link_range - self.p.failure_margin_m:
                    lost = True
        self._last_neigh = neigh
        if (self.p.replan_whole or self.flight is not None) and self.plan_all:
            self._replan_whole(neigh, self._silent(neigh))
            return
        if lost:
            self._repartition_until = self._t + self.p.repartition_s
        settled = self.mode == "loiter" and all(m.loitering for m in neigh.values())
        if self._t < self._repartition_until or (settled and self.p.refine_when_settled):
            # one synchronous round of the distributed iteration per step; the UAV keeps its station
            self.planner.update(neigh, turn_centre, psi)
            self._pending = True
            return
        if self._pending:  # the re-partition is over: fly once to the new station
            self._pending = False
            if float(np.hypot(*(self.planner.station - self.committed))) > self.p.commit_m:
                self.committed = self.planner.station.copy()
            else:
                self.planner.station = self.committed.copy()

    def _silent(self, neigh: dict[int, CoverageBeacon]) -> set[int]:
        """UAVs that should have been heard but were not for ``fail_after_s`` (:mod:`masc.coverage.liveness`)."""
        self.liveness.hear(self._t, neigh)
        plan = self._next_flight or self.flight
        where = None if plan is None else {j: tr.pose(np.array([self._t]))[0][0] for j, tr in plan.tracks.items()}
        return self.liveness.silent(self._t, self.failed, where)

    def _replan_whole(self, neigh: dict[int, CoverageBeacon], lost: set[int]) -> None:
        """Failure handling with the whole-cluster plan: the survivors' station set, the same on every UAV.

        The failed ids spread with the broadcasts (union of the ``failed`` sets heard). Every UAV knows the
        plan of the whole cluster (:attr:`plan_all`), so for a given failed set each survivor computes the
        same optimised station set for the survivors (:func:`~masc.coverage.stations.optimise_stations`,
        started from their current stations) and the same assignment (least longest move), and flies
        once to its new station. The survivors' set is planned connected (MST link ``<= reach``), so the
        group stays one network after two failures as well.
        """
        failed = set(self.failed) | lost
        for j in lost:  # when anybody last heard it
            self.failed_at[j] = max(self.failed_at.get(j, -np.inf), self.liveness.silent_since(j))
        for m in neigh.values():
            failed |= {int(k) for k in m.failed}
            for j, tj in m.failed_at_s:
                self.failed_at[int(j)] = max(self.failed_at.get(int(j), -np.inf), float(tj))
        failed.discard(self.id)
        if frozenset(failed) == self.failed:
            return
        self.failed = frozenset(failed)
        survivors = {i: s for i, s in self.plan_all.items() if i not in self.failed}
        if len(survivors) < 2:
            return
        if self.flight is not None:
            self._plan_recovery(survivors)
            return
        self.plan_all = replan_survivors(self.p, survivors)
        self.committed = self.plan_all[self.id].copy()
        self.planner.station = self.committed.copy()

    def _plan_recovery(self, survivors: dict[int, np.ndarray]) -> None:
        """The survivors' new stations and their connectivity-verified flight there, the same on every UAV.

        Every survivor knows the current plan of all, hence where each survivor will be at the common
        start ``t_s`` = (newest failure's ``silent_since``) + ``fail_after_s`` + ``recovery_lead_s`` (on the
        control grid), late enough for the news to spread; the plan (:func:`~masc.coverage.plan.flight_plan`)
        starts from those poses and is flown from ``t_s`` on.
        """
        p = self.p
        base = self._next_flight or self.flight
        assert base is not None
        known = [self.failed_at[j] for j in self.failed if j in self.failed_at]
        t_last = max(known) if known else self._t  # the newest failure
        t_s = float(np.ceil((t_last + p.fail_after_s + p.recovery_lead_s) / p.dt - 1e-9) * p.dt)
        poses = {}
        for j in sorted(survivors):
            xy, yaw = base.tracks[j].pose(np.array([t_s]))
            poses[j] = (xy[0], float(yaw[0]))
        vacated = [base.tracks[j].station for j in sorted(self.failed) if j in base.tracks]
        own = {j: base.tracks[j].clock.psi0 for j in sorted(survivors)}
        self._next_flight = recovery_plan(p, poses, survivors, t_s, base.clock.psi0, vacated, own)

    def _switch_flight(self, t: float) -> None:
        """Start flying the recovery plan once its start time has come."""
        plan = self._next_flight
        if plan is None or t < min(tr.legs[0].t_start for tr in plan.tracks.values()) - 1e-9:
            return
        self._next_flight = None
        self.flight = plan
        self.track = plan.tracks[self.id]
        self.psi_ref0 = self.track.clock.psi0  # a recovery may give each UAV its own clock
        self.committed = self.track.station.copy()
        self.planner.station = self.committed.copy()
        self.plan_all = {j: tr.station.copy() for j, tr in plan.tracks.items()}
        self._captured = False

    def _fly(self, t: float, pos: np.ndarray, psi: float) -> float:
        """Yaw command: Dubins rendezvous with the synchronised loiter point, then a phase-steered loiter.

        Far from the reference point ``T(t) = s + R_n u(psi_ref(t))`` (loiter radius
        ``R_n = loiter_slack * v / omega_max``, ``psi_ref = psi_0 + (v / R_n) t``, a shared clock) the UAV
        flies the earliest on-time Dubins path to it (:func:`~masc.coverage.rendezvous.plan_rendezvous`).
        Within ``capture_m`` it follows Lawrence's Lyapunov vector field onto the clockwise circle of
        radius ``R_d`` around ``s`` (``rho = p - s``, ``d = ||rho||``, tangent ``t = (rho_y, -rho_x) / d``):

            u = -(d^2 - R_d^2) / (d^2 + R_d^2) rho / d + 2 d R_d / (d^2 + R_d^2) t,   psi_c = yaw(u),

        and steers its phase with the radius: behind the reference it flies a tighter circle, ahead a
        wider one, ``R_d = clip(R_n (1 - k_phi e), 1.02 r_min, 2 R_n)``. Loitering UAVs then keep equal
        offsets ``R_n u(psi_ref)``, so their links do not breathe.
        """
        p = self.p
        self._switch_flight(t)
        if self.track is not None:
            if t < self.track.t_end:
                self.mode = "transit"
                return track_yaw(self.track, t, pos, p.track_lead_s, p.track_lateral_m)
            self.track = None  # the planned flight is over: the loiter controller takes the UAV on
            self._captured = True
        r_n = p.loiter_radius * p.loiter_slack
        w_n = p.speed / r_n
        psi_ref = self.psi_ref0 + w_n * t
        target = loiter_point(self.committed, psi_ref, r_n)
        err = float(np.hypot(*(pos - target)))
        captured = self.mode == "loiter" or self._captured
        d_station = float(np.hypot(*(pos - self.committed)))
        if p.widen:
            # on (or near) the circle in the loiter direction: stay on it whatever the phase error, and let
            # the radius law absorb the error (captured UAVs are released only far from the circle)
            tang = np.array([pos[1] - self.committed[1], -(pos[0] - self.committed[0])])
            head = np.array([np.sin(psi), np.cos(psi)])
            on_ring = abs(d_station - r_n) < p.ring_capture_m and float(head @ tang) > 0.8 * max(d_station, 1e-6)
            captured = (captured and d_station < 2.6 * r_n) or on_ring
            release = not captured and err > p.capture_m
        else:
            release = err > (p.release_m if captured else p.capture_m)
        if release:
            self._captured = False
            self.mode = "transit"
            if d_station < 2.5 * r_n:
                # near the circle but out of phase: cut across towards where the reference point will be
                lead = loiter_point(self.committed, psi_ref + w_n * p.intercept_lead * err / p.speed, r_n)
                self.tau_s = err / p.speed
                return float(np.arctan2(lead[0] - pos[0], lead[1] - pos[1]))
            plan = plan_rendezvous(
                pos,
                psi,
                self.committed,
                t,
                self.psi_ref0,
                w_n,
                p.speed,
                r_n,
                p.dt,
                r_turn=p.loiter_radius * p.turn_margin,
            )
            self.tau_s = plan.tau_s
            if plan.first == "S":
                return psi
            amount = min(np.pi - 0.05, plan.first_amount + p.omega * 1.5)
            return psi + amount if plan.first == "R" else psi - amount
        rho = pos - self.committed
        d = max(float(np.hypot(*rho)), 1e-6)
        theta = float(np.arctan2(rho[1], rho[0]))
        theta_ref = float(np.arctan2(target[1] - self.committed[1], target[0] - self.committed[0]))
        e = float(np.angle(np.exp(1j * (theta - theta_ref))))  # > 0: behind (clockwise motion)
        if p.widen and not (0.0 <= e < p.tighten_rad):
            # ahead by a = mod(-e, 2 pi): a wider circle lets the reference catch up (a UAV behind waits for
            # the reference to lap it); the loiter rate v / R_n is close to the turn-rate limit, so the
            # tighter circle has little authority and serves only for small lags
            a = float(np.mod(-e, 2 * np.pi))
            r_d = float(np.clip(r_n * (1 + p.widen_gain * a), r_n, 2.0 * r_n))
        else:
            r_d = float(np.clip(r_n * (1 - p.phase_gain * e), 1.02 * p.loiter_radius, 2.0 * r_n))
        self.tau_s = 0.0
        self._captured = True
        self.mode = "loiter" if err < p.loiter_enter_m else "transit"
        tang = np.array([rho[1], -rho[0]]) / d
        den = d * d + r_d * r_d
        u = -(d * d - r_d * r_d) / den * rho / d + 2 * d * r_d / den * tang
        # feed-forward of the circle's turn rate through the autopilot's yaw lag (psi_c leads psi)
        return float(np.arctan2(u[0], u[1])) + (p.speed / r_d) * p.yaw_lead_s

    def _guard(self, pos: np.ndarray, vel: np.ndarray, neigh: dict[int, CoverageBeacon], yaw_c: float) -> float:
        """Turn towards kept physical neighbours whose link is predicted to stretch past ``range - guard``."""
        p = self.p
        if not p.guard:
            return yaw_c
        positions = {j: np.asarray(neigh[j].pos_m, float) for j in neigh}
        heard_by = {j: frozenset(int(k) for k in neigh[j].heard) for j in neigh}
        kept = rng_keep(self.id, pos, positions, heard_by, p.link_range)
        h = p.guard_horizon_s
        pulls = []
        for j in kept:
            pj = positions[j] + np.asarray(neigh[j].vel_m_s, float) * h
            pi = pos + vel * h
            if float(np.hypot(*(pj - pi))) > p.link_range - p.guard_m:
                pulls.append(pj - pos)
        self.guarding = bool(pulls)
        if not pulls:
            return yaw_c
        d = np.sum([u / max(np.hypot(*u), 1e-9) for u in pulls], axis=0)
        return float(np.arctan2(d[0], d[1]))
