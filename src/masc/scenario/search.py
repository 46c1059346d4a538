"""Scenario of the distributed target search (seed Part IV).

Defaults are the seed's example (Part IV 4.3.1): a 2 km x 2 km square, 3 UAVs launched from a corner, a
150 m x 150 m camera footprint, communication range 3000 m, detection probability 0.9, false-alarm probability
0.1, 5 static targets, the SB-III envelope (airspeed 12.4-16.4 m/s, turn rate 7.1 deg/s, bank +-12 deg).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from masc.scenario import limits
from masc.scenario.base import StrictModel, bbox_cells, polygon_problem
from masc.scenario.comms import Comms, comms_field
from masc.scenario.envelope import ENVELOPE_MOVED, Envelope
from masc.scenario.safety import FlyingScenario

Point2 = tuple[float, float]
Ring = list[Point2]


def _square() -> Ring:
    return [(0.0, 0.0), (2000.0, 0.0), (2000.0, 2000.0), (0.0, 2000.0)]


class Building(StrictModel):
    """A building: a footprint polygon and a roof height. It hides the ground behind it from a camera."""

    polygon: Ring = Field(description="Footprint vertices (x East, y North), m")
    height_m: float = Field(gt=0, description="Roof height above ground, m")

    @field_validator("polygon")
    @classmethod
    def _three(cls, v: Ring) -> Ring:
        why = polygon_problem(v)
        if why:
            raise ValueError(why)
        return v


class SearchRegion(StrictModel):
    """The search region: an outer polygon, holes (not searched) and no-fly polygons (not searched, not flown)."""

    outer: Ring = Field(default_factory=_square, description="Outer boundary vertices (x East, y North), m")
    holes: list[Ring] = Field(default_factory=list, description="Interior rings removed from the search area")
    no_fly: list[Ring] = Field(default_factory=list, description="No-fly polygons: never searched nor entered")
    buildings: list[Building] = Field(default_factory=list, description="Buildings (occlude the camera's view)")
    cell_m: float = Field(25.0, gt=0, le=500, description="Side of a grid cell of the probability map, m")

    @field_validator("outer")
    @classmethod
    def _outer_three(cls, v: Ring) -> Ring:
        why = polygon_problem(v)
        if why:
            raise ValueError(why)
        return v

    @field_validator("holes", "no_fly")
    @classmethod
    def _rings(cls, v: list[Ring]) -> list[Ring]:
        for i, ring in enumerate(v):
            why = polygon_problem(ring)
            if why:
                raise ValueError(f"[{i}] {why}")
        return v

    @model_validator(mode="after")
    def _area(self) -> SearchRegion:
        why = polygon_problem(self.outer, self.holes)
        if why:
            raise ValueError(f"outer with holes {why}")
        cells = bbox_cells(self.outer, self.cell_m)
        if cells > limits.MAX_GRID_CELLS:
            raise ValueError(limits.over("grid cells", cells, limits.MAX_GRID_CELLS, "outer, cell_m"))
        return self

    def n_cells(self) -> float:
        """Cells of the probability map's bounding grid."""
        return bbox_cells(self.outer, self.cell_m)


class Targets(StrictModel):
    """Ground targets, placed at random free cells from the scenario seed unless positions are given."""

    count: int = Field(5, ge=0, le=200, description="Number of targets")
    motion: Literal["static", "moving"] = Field("static", description="Static targets or moving ones")
    speed_m_s: float = Field(2.0, ge=0, le=30, description="Ground speed of moving targets, m/s")
    positions: list[Point2] | None = Field(None, description="Explicit positions (x, y), m; default: seeded random")
    min_spacing_m: float = Field(100.0, ge=0, description="Smallest distance between two random targets, m")

    @model_validator(mode="after")
    def _count_matches(self) -> Targets:
        if self.positions is not None and len(self.positions) != self.count:
            raise ValueError(f"positions has {len(self.positions)} entries but count is {self.count}")
        return self


class Camera(StrictModel):
    """Down-looking camera. The footprint is given, or derived from altitude and field of view."""

    footprint_m: float = Field(150.0, gt=0, le=2000, description="Side of the square ground footprint, m")
    fov_deg: float | None = Field(
        None, gt=0, lt=170, description="Full field of view; if set, footprint = 2 h tan(fov/2)"
    )


class UAVs(StrictModel):
    """The team. ``starts`` default: a row 100 m apart, 350 m south of the south-west corner, heading north."""

    count: int = Field(3, ge=1, le=100, description="Number of UAVs")
    starts: list[Point2] | None = Field(None, description="Start positions (x, y), m; default: SW-corner row")
    start_yaw_deg: float = Field(0.0, description="Start yaw, deg clockwise from North")
    altitude_m: float = Field(120.0, gt=0, le=2000, description="Flight altitude above ground, m")
    airspeed_m_s: list[float] | float = Field(16.4, description="Cruise airspeed (one value, or one per UAV), m/s")
    camera: Camera = Field(default_factory=Camera, description="Camera shared by every UAV")
    cameras: list[Camera] | None = Field(None, description="Per-UAV cameras (heterogeneous teams)")
    moved_fields = {**ENVELOPE_MOVED, "safety_radius_m": "safety.radius_m (the shared safety layer)"}

    @model_validator(mode="after")
    def _lists_match(self) -> UAVs:
        if self.starts is not None and len(self.starts) != self.count:
            raise ValueError(f"starts has {len(self.starts)} entries but count is {self.count}")
        if isinstance(self.airspeed_m_s, list) and len(self.airspeed_m_s) != self.count:
            raise ValueError(f"airspeed_m_s has {len(self.airspeed_m_s)} entries but count is {self.count}")
        if self.cameras is not None and len(self.cameras) != self.count:
            raise ValueError(f"cameras has {len(self.cameras)} entries but count is {self.count}")
        return self


class Sensing(StrictModel):
    """Sensor and belief model."""

    pd: float = Field(0.9, gt=0, lt=1, description="Detection probability of a target in view")
    pf: float = Field(0.1, gt=0, lt=1, description="False-alarm probability of an empty cell in view")
    look_model: Literal["period", "pass"] = Field(
        "period", description="'period': one independent look per cell per sensor period; 'pass': one per pass"
    )
    sensor_period_s: float = Field(
        0.5, gt=0, description="Time between two looks of the camera, s (the seed looks every 0.1 s step)"
    )
    prior_p: float | None = Field(
        None, gt=0, lt=1, description="Prior target probability per cell; default: target count / free cells"
    )
    p_declare: float = Field(0.9, gt=0.5, lt=1, description="Declare a target when P >= this")
    p_clear: float = Field(0.1, gt=0, lt=0.5, description="Call a cell clear when P <= this (after a look)")

    @model_validator(mode="after")
    def _informative(self) -> Sensing:
        if self.pd <= self.pf:
            raise ValueError("pd must exceed pf for a look to carry evidence of a target")
        return self


class Planning(StrictModel):
    """Waypoint planner and information fusion."""

    planner: Literal["sweep", "lawnmower", "centroid", "max_uncertainty"] = Field(
        "sweep",
        description="'sweep': a team plan of lane passes, then an auction (default); 'lawnmower': the "
        "boustrophedon baseline, one block of adjacent lanes per UAV; 'centroid' (seed): centroid of "
        "eta = exp(-k|Q|) in the geodesic Voronoi cell; 'max_uncertainty' (seed): its most uncertain cell",
    )
    fusion: Literal["increments", "full_map", "consensus"] = Field(
        "increments",
        description="'increments': exact fusion of looks with de-duplication (default); 'full_map': each UAV "
        "broadcasts its whole evidence map every step; 'consensus': Metropolis consensus on log-odds (seed)",
    )
    eta_k: float = Field(0.3, gt=0, description="k of the density eta = exp(-k |Q|)")
    replan_period_s: float = Field(2.0, gt=0, description="Voronoi/centroid re-planning period, s")
    lane_overlap: float = Field(0.0, ge=0, lt=0.9, description="Fraction of a footprint that adjacent lanes share")


class SearchScenario(FlyingScenario):
    """Distributed target search by fixed-wing UAVs."""

    kind: Literal["search"] = "search"
    region: SearchRegion = Field(default_factory=SearchRegion, description="Search region and obstacles")
    targets: Targets = Field(default_factory=Targets, description="Ground targets")
    uavs: UAVs = Field(default_factory=UAVs, description="UAV team")
    envelope: Envelope = Field(default_factory=Envelope, description="Flight envelope of every UAV (SB-III by default)")
    comms: Comms = comms_field(3000.0)
    sensing: Sensing = Field(default_factory=Sensing, description="Camera and belief model")
    planning: Planning = Field(default_factory=Planning, description="Planner and fusion")
    dt_s: float = Field(0.5, gt=0, le=2, description="Control step of every UAV, s")
    vehicle_substeps: int = Field(5, ge=1, le=50, description="Vehicle-model steps per control step")
    duration_s: float = Field(1800.0, gt=0, le=14400, description="Longest simulated time, s")
    stop_when_all_found: bool = Field(True, description="End the run when every true target is declared")

    @model_validator(mode="after")
    def _size(self) -> SearchScenario:
        problems = []
        problems += self.comms.uav_problems(self.uavs.count, "uavs.count")
        env = self.envelope
        speeds = self.uavs.airspeed_m_s if isinstance(self.uavs.airspeed_m_s, list) else [self.uavs.airspeed_m_s]
        for v in speeds:
            if not env.v_min_m_s <= v <= env.v_max_m_s:
                problems.append(
                    f"uavs.airspeed_m_s: {v} m/s is outside the envelope [{env.v_min_m_s}, {env.v_max_m_s}] m/s"
                )
        cell_uavs = self.region.n_cells() * self.uavs.count
        if cell_uavs > limits.MAX_SEARCH_CELL_UAVS:
            problems.append(
                limits.over("cell maps (cells x UAVs)", cell_uavs, limits.MAX_SEARCH_CELL_UAVS, "region, uavs.count")
            )
        n_steps = limits.steps(self.duration_s, self.dt_s) * self.vehicle_substeps
        if n_steps > limits.MAX_SEARCH_STEPS:
            problems.append(
                limits.over("vehicle steps", n_steps, limits.MAX_SEARCH_STEPS, "duration_s, dt_s, vehicle_substeps")
            )
        ticks = limits.steps(self.duration_s, self.sensing.sensor_period_s)
        if ticks > limits.MAX_CAMERA_TICKS:
            problems.append(
                limits.over("camera ticks", ticks, limits.MAX_CAMERA_TICKS, "duration_s, sensing.sensor_period_s")
            )
        if problems:
            raise ValueError("; ".join(problems))
        return self
