"""Scenario of the distributed air-net coverage toolbox (seed Part V).

Defaults are the seed's example: six fixed-wing air-net UAVs at 10 m/s with a 6 deg/s turn rate cover the
square ``[0, 1000] m x [0, 1000] m`` with communication (coverage) disks of ``Rc = 380 m``; they start close
together near the centre, as the seed's Matlab excerpt does with ``rand(6,2)*0.5 - 0.25`` on ``[-1, 1]^2``
(a cluster a quarter of the area's width across). ``mode: matlab`` reproduces the Matlab excerpt itself:
single integrators in ``[-1, 1]^2``, sensing radius ``Rs = 0.6``, ``Rc = 1``, 500 steps of ``VR = 0.1``, cell
size 0.02 (see ``coverage-matlab.yaml``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from masc.scenario import limits
from masc.scenario.base import StrictModel, bbox_cells, polygon_problem
from masc.scenario.comms import Comms, comms_field
from masc.scenario.safety import FlyingScenario, Safety

SQUARE_1000 = [(0.0, 0.0), (1000.0, 0.0), (1000.0, 1000.0), (0.0, 1000.0)]


class StartCluster(StrictModel):
    """Where the UAVs start: uniformly at random in a square box (the Matlab ``rand(6,2)*0.5-0.25``)."""

    centre_m: tuple[float, float] | None = Field(
        None, description="Centre of the start box (x East, y North), m; default: the centroid of the area"
    )
    width_m: float = Field(250.0, gt=0, description="Side of the start box, m (a quarter of the 1000 m area)")
    heading: Literal["outward", "random", "north"] = Field(
        "outward",
        description="Initial yaw: away from the cluster centre (a break-up from a launch cluster), random, or North",
    )
    positions_m: list[tuple[float, float]] | None = Field(
        None, description="Explicit start positions (x, y), m, one per UAV; overrides the random box"
    )


class Failure(StrictModel):
    """A UAV that fails: it stops flying, sensing and broadcasting at ``t_s``."""

    uav: int = Field(..., ge=0, description="Index of the UAV that fails (0-based)")
    t_s: float = Field(..., ge=0, description="Failure time, s")


class CoverageScenario(FlyingScenario):
    """Distributed air-net coverage with connectivity maintenance."""

    kind: Literal["coverage"] = "coverage"
    # The guard is off by default here: the deployment and recovery flight plans are verified for
    # connectivity as planned, and the failure detector expects each UAV where the plan puts it, so a
    # guard's detour reads as a failure and sets off a re-plan. The monitor counts separation either way;
    # The deployment and recovery plans keep the tracks apart instead (masc.coverage.deploy.conflict_mask).
    safety: Safety = Field(
        default_factory=lambda: Safety(enabled=False), description="Separation assurance and geofences"
    )
    mode: Literal["fixed_wing", "matlab"] = Field(
        "fixed_wing",
        description="fixed_wing: guidance-model UAVs that loiter at their stations; "
        "matlab: single integrators as in the seed's Matlab excerpt",
    )
    area_m: list[tuple[float, float]] = Field(
        default_factory=lambda: list(SQUARE_1000),
        description="Vertices (x East, y North) of the area to cover, m; convex or not",
    )
    n_uavs: int = Field(6, ge=1, le=40, description="Number of air-net UAVs")
    start: StartCluster = Field(default_factory=StartCluster, description="Start cluster")
    speed_m_s: float = Field(10.0, gt=0, description="Airspeed (fixed wing) or VR / step (matlab), m/s")
    turn_rate_max_deg_s: float = Field(6.0, ge=0.1, le=360, description="Maximum turn rate, deg/s")
    coverage_radius_m: float = Field(380.0, gt=0, description="Radius Rc of a UAV's communication disk, m")
    loiter_radius_m: float | None = Field(
        None, description="Loiter circle radius at a station, m; default speed / turn rate (95.5 m)"
    )
    link_margin_m: float = Field(
        10.0, ge=0, description="Planned station links are kept this much shorter than the link range, m"
    )
    altitude_m: float = Field(150.0, description="Flight altitude, m")
    failures: list[Failure] = Field(default_factory=list, description="UAV failures (which UAV, when)")
    horizon_s: float = Field(600.0, gt=0, description="Simulated time, s (matlab mode: steps x dt)")
    dt_s: float = Field(0.5, gt=0, le=2.0, description="Control period, s (matlab mode: 1 = one step)")
    grid_cell_m: float = Field(10.0, gt=0, description="Cell size of the coverage grid, m")
    plan_speed_m_s: float = Field(20.0, gt=0, description="Largest speed of a UAV's planned station, m/s")
    travel_weight: float = Field(
        0.25, ge=0, lt=1, description="Weight of the travel-time term against the coverage cost (s per s, < 1)"
    )
    comms: Comms = comms_field(380.0)
    moved_fields = {
        "link_range_m": "comms.range_m (the comms block every toolbox shares)",
        "loss_prob": "comms.loss_prob (the comms block every toolbox shares)",
    }
    deployment: Literal["planned", "direct"] = Field(
        "planned",
        description="planned: the cluster flies a connectivity-verified joint plan to its stations; "
        "direct: every UAV flies its own earliest Dubins rendezvous (faster coverage, links may break)",
    )

    @field_validator("area_m")
    @classmethod
    def _polygon(cls, v: list[tuple[float, float]]) -> list[tuple[float, float]]:
        why = polygon_problem(v)
        if why:
            raise ValueError(why)
        return v

    @model_validator(mode="after")
    def _consistent(self) -> CoverageScenario:
        cells = bbox_cells(self.area_m, self.grid_cell_m)
        if cells > limits.MAX_GRID_CELLS:
            raise ValueError(limits.over("grid cells", cells, limits.MAX_GRID_CELLS, "area_m, grid_cell_m"))
        n_steps = limits.steps(self.horizon_s, self.dt_s)
        if n_steps > limits.MAX_COVERAGE_STEPS:
            raise ValueError(limits.over("control steps", n_steps, limits.MAX_COVERAGE_STEPS, "horizon_s, dt_s"))
        if cells * n_steps > limits.MAX_COVERAGE_WORK:
            raise ValueError(
                limits.over(
                    "cell updates (cells x steps)",
                    cells * n_steps,
                    limits.MAX_COVERAGE_WORK,
                    "area_m, grid_cell_m, horizon_s, dt_s",
                )
            )
        for f in self.failures:
            if f.uav >= self.n_uavs:
                raise ValueError(f"failures: uav {f.uav} does not exist (n_uavs = {self.n_uavs})")
        for problem in self.comms.uav_problems(self.n_uavs, "n_uavs"):
            raise ValueError(problem)
        if self.mode == "fixed_wing" and self.start.positions_m is None:
            # the random start keeps the UAVs a safety radius apart: leave room for it (a quarter of the box
            # in disks of half the radius, where dart throwing places every UAV at once)
            need = self.safety.radius_m * float(np.sqrt(self.n_uavs * np.pi))
            if self.start.width_m < need:
                raise ValueError(
                    f"start.width_m: {self.start.width_m:g} m is too small for {self.n_uavs} UAVs "
                    f"{self.safety.radius_m:g} m apart (safety.radius_m); it needs at least {need:.0f} m"
                )
        if self.start.positions_m is not None and len(self.start.positions_m) != self.n_uavs:
            raise ValueError(f"start.positions_m has {len(self.start.positions_m)} entries, n_uavs = {self.n_uavs}")
        if self.loiter_radius_m is not None and self.mode == "fixed_wing":
            r_min = self.speed_m_s / (self.turn_rate_max_deg_s * 3.141592653589793 / 180.0)
            if self.loiter_radius_m < r_min * (1 - 1e-6):
                raise ValueError(f"loiter_radius_m {self.loiter_radius_m} is below the turn radius {r_min:.1f} m")
        return self

    @property
    def loiter_radius(self) -> float:
        """Loiter radius, m (0 in matlab mode)."""
        if self.mode == "matlab":
            return 0.0
        if self.loiter_radius_m is not None:
            return self.loiter_radius_m
        return self.speed_m_s / (self.turn_rate_max_deg_s * 3.141592653589793 / 180.0)
