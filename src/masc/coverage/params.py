"""The parameters every coverage node shares, and the broadcast they read (SI units)."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from shapely.geometry.base import BaseGeometry

from masc.comms.network import Message


class PlanMemo:
    """Results of the on-board planners, keyed by everything they depend on, kept for one run's nodes.

    Every node of a run computes the same plans from the same broadcasts (the whole-set deployment, the
    recovery after a failure). In one process the nodes of a run share one memo, so a plan is computed once
    instead of once per node; a node in its own process has its own memo and computes it itself, with the same
    result. At most ``max_entries`` plans are kept (the oldest run's are dropped first).
    """

    def __init__(self, max_entries: int = 256) -> None:
        self.max_entries = max_entries
        self._plans: dict[Hashable, Any] = {}

    def __deepcopy__(self, memo: dict[int, Any]) -> PlanMemo:
        return self  # a copy of a node shares its run's plans: they are pure results of their keys

    def get(self, key: Hashable, compute: Callable[[], Any]) -> Any:
        if key not in self._plans:
            if len(self._plans) >= self.max_entries:
                self._plans.pop(next(iter(self._plans)))
            self._plans[key] = compute()
        return self._plans[key]


@dataclass(frozen=True)
class CoverageParams:
    """Parameters shared by every node (SI units); ``memo`` holds the run's planner results (not a parameter)."""

    area: BaseGeometry
    coverage_radius: float
    link_range: float
    link_margin: float
    speed: float
    omega: float  # turn rate, rad/s (0 in matlab mode)
    loiter_radius: float
    dt: float
    plan_speed: float
    travel_weight: float
    altitude: float = 150.0
    psi_ref0: float = 0.0
    gradient_gain: float = 0.2
    deploy_factor: float = 10.0
    loiter_weight: float = 1.0
    guard_m: float = 15.0
    loiter_enter_m: float = 20.0
    loiter_exit_m: float = 60.0
    loiter_phase_rad: float = 0.15
    commit_m: float = 10.0
    loiter_slack: float = 1.15
    phase_gain: float = 0.6
    capture_m: float = 40.0
    release_m: float = 120.0
    yaw_lead_s: float = 1.5
    intercept_lead: float = 1.0
    repartition_s: float = 20.0
    failure_margin_m: float = 10.0
    refine_when_settled: bool = False
    turn_margin: float = 1.1
    loiter_phases: int = 8
    ring_at_area_centre: bool = True
    guard: bool = False
    guard_horizon_s: float = 6.0
    widen: bool = True
    optimise_plan: bool = True
    replan_whole: bool = False
    fail_after_s: float = 4.0
    fail_margin_m: float = 8.0
    tighten_rad: float = 0.3
    widen_gain: float = 0.5
    ring_capture_m: float = 25.0
    planned_deployment: bool = True
    track_margin_m: float = 6.0
    track_lead_s: float = 2.0
    track_lateral_m: float = 25.0
    recovery_lead_s: float = 1.0
    recovery_deadline_s: float = 50.0  # a recovery plan's coverage should settle this long after its start
    recovery_share: float = 0.96  # ... at this share: 95 % plus a margin for tracking and the planning grid
    plan_separation_m: float = 0.0  # planned tracks closer than this are unsafe samples, like a cut group (0: off)
    team_size: int = 0  # UAVs in the team roster (0: unknown, plan the deployment on the first UAVs heard)
    deploy_wait_s: float = 5.0  # longest wait for the whole roster's start poses before planning without them
    memo: PlanMemo = field(default_factory=PlanMemo, compare=False, repr=False)

    @property
    def reach(self) -> float:
        """Longest planned station link, m."""
        return self.link_range - self.link_margin

    @property
    def effective_radius(self) -> float:
        """Radius covered in every loiter phase, m."""
        return self.coverage_radius - self.loiter_radius

    @property
    def gradient_radius(self) -> float:
        """Disk radius of the covered-area ascent, m (``Rc - loiter_weight * r_loiter``)."""
        return self.coverage_radius - self.loiter_weight * self.loiter_radius


@dataclass(frozen=True)
class CoverageBeacon:
    """What a coverage UAV broadcasts every control step.

    station_m : (2,) its planned station, m; pos_m : (2,) its position, m; vel_m_s : (2,) its velocity (East,
    North), m/s; heard : the ids it heard this step; cell_radius_m : its Voronoi cell's covering radius, m;
    loitering : it holds its station; failed : the ids it has declared failed, with ``failed_at_s`` when each
    went silent; last_heard_s : its table of when each UAV was last heard of (gossip, :mod:`~masc.coverage.liveness`);
    start_poses : the start poses ``(id, x m, y m, yaw rad)`` it knows of, its own and relayed ones, sent while
    the team gathers them for the deployment plan.
    """

    station_m: np.ndarray
    pos_m: np.ndarray
    vel_m_s: np.ndarray
    heard: tuple[int, ...]
    cell_radius_m: float
    loitering: bool = False
    failed: tuple[int, ...] = ()
    failed_at_s: tuple[tuple[int, float], ...] = ()
    last_heard_s: tuple[tuple[int, float], ...] = ()
    start_poses: tuple[tuple[int, float, float, float], ...] = ()

    @property
    def wire_bytes(self) -> int:
        """Size on a wire: three float64 2-vectors, the radius, a flag, 2-byte ids, (id, float64 time) pairs,
        (id, three float64) start poses."""
        pairs = len(self.failed_at_s) + len(self.last_heard_s)
        ids = len(self.heard) + len(self.failed)
        return 3 * 16 + 8 + 1 + 2 * ids + 10 * pairs + 26 * len(self.start_poses)

    def message(self, sender: int, t: float) -> Message:
        return Message(sender=sender, payload=self, t_sent=t, size_bytes=self.wire_bytes)


def payload_of(inbox: list[Message]) -> dict[int, CoverageBeacon]:
    """The coverage beacons of an inbox, by sender (the newest one of each sender)."""
    out: dict[int, CoverageBeacon] = {}
    for m in inbox:
        if isinstance(m.payload, CoverageBeacon):
            out[int(m.sender)] = m.payload
    return out
