"""The simulator's map: terrain height field, player starts, and the sensors mounted on each AirRobot.

A map file (YAML, ``masc usarsim serve --map FILE``, ``masc usarsim mission --map FILE``) holds::

    level: MASC-Hills                       # the NFO Level
    start_poses:                            # GETSTARTPOSES, INIT {Start name}; RightHand frame (x N, y E, z down)
      - {name: PlayerStart_0, location_m: [0, 0, -1], rotation_rad: [0, 0, 0]}
    terrain:                                # ground height above the datum, world frame (x East, y North)
      origin_m: [-50, -50]                  # world (x, y) of heights_m[0][0]
      cell_m: 10                            # grid spacing
      heights_m: [[0, 1, 2], [0, 1, 3]]     # rows along y (North), columns along x (East)
    sensors: {ground_truth: false, gps: true, imu: true, altitude: true, compass: true, mission_time: true,
              gps_satellites: 8}

The height between grid nodes is bilinear; outside the grid the edge value holds. A robot never goes below
the ground (its z, down, is at most ``-h(x, y)``), as a UDK robot collides with the terrain.

The default sensors are the stock AirRobot's of ``DefaultUSAR.ini`` (``[USARBot.AirRobot]``: GPS, MissionTime,
AltitudeSensor, IMU, MagneticCompass, a camera) and no GroundTruth; ``ground_truth: true`` adds one (as the
seed's setup did).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from masc.bridges.usarsim.protocol import StartPose
from masc.scenario.base import load_scenario_file

Finite = Annotated[float, Field(allow_inf_nan=False, ge=-1e6, le=1e6)]


class StartPoseSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")
    location_m: tuple[Finite, Finite, Finite]
    rotation_rad: tuple[Finite, Finite, Finite] = (0.0, 0.0, 0.0)


class TerrainSpec(BaseModel):
    """A height field (m above the datum) on a regular grid of the world frame."""

    model_config = ConfigDict(extra="forbid")
    origin_m: tuple[Finite, Finite] = (0.0, 0.0)
    cell_m: float = Field(10.0, gt=0.01, le=1e4, allow_inf_nan=False, description="Grid spacing, m")
    heights_m: list[list[Finite]] = Field(default_factory=lambda: [[0.0]], description="Rows along y, columns x")

    @field_validator("heights_m")
    @classmethod
    def _rectangular(cls, v: list[list[float]]) -> list[list[float]]:
        if not v or not v[0]:
            raise ValueError("needs at least one row of one height")
        if len(v) > 1000 or len(v[0]) > 1000:
            raise ValueError("at most 1000 x 1000 heights")
        if any(len(row) != len(v[0]) for row in v):
            raise ValueError("every row must have the same number of heights")
        return v


class SensorSpec(BaseModel):
    """Which sensors each AirRobot carries (stock: all but GroundTruth)."""

    model_config = ConfigDict(extra="forbid")
    ground_truth: bool = False
    gps: bool = True
    imu: bool = True
    altitude: bool = True
    compass: bool = True
    mission_time: bool = True
    gps_satellites: int = Field(8, ge=0, le=12, description="Satellites in view (GPS noise; < 4: no fix)")


class MapSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")
    level: str = Field("MASC-Sim", min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")
    start_poses: list[StartPoseSpec] = Field(
        default_factory=lambda: [
            StartPoseSpec(name="PlayerStart_0", location_m=(0.0, 0.0, -1.0)),
            StartPoseSpec(name="PlayerStart_1", location_m=(2.0, 0.0, -1.0)),
        ],
        max_length=256,
    )
    terrain: TerrainSpec = Field(default_factory=TerrainSpec)
    sensors: SensorSpec = Field(default_factory=SensorSpec)

    @model_validator(mode="after")
    def _unique_starts(self) -> MapSpec:
        names = [p.name for p in self.start_poses]
        if len(set(names)) != len(names):
            raise ValueError("start_poses: names must be unique")
        return self


class HeightField:
    """Bilinear ground height ``h(x, y)`` (m, up) of the world frame (x East, y North)."""

    def __init__(self, spec: TerrainSpec | None = None) -> None:
        spec = spec or TerrainSpec()
        self.x0, self.y0 = spec.origin_m
        self.cell = float(spec.cell_m)
        self.h = np.asarray(spec.heights_m, dtype=float)

    @property
    def flat(self) -> bool:
        return bool(self.h.size == 1 or np.all(self.h == self.h.flat[0]))

    def height(self, x_m: float, y_m: float) -> float:
        ny, nx = self.h.shape
        u = min(max((x_m - self.x0) / self.cell, 0.0), nx - 1.0)
        v = min(max((y_m - self.y0) / self.cell, 0.0), ny - 1.0)
        i0, j0 = int(math.floor(v)), int(math.floor(u))
        i1, j1 = min(i0 + 1, ny - 1), min(j0 + 1, nx - 1)
        fu, fv = u - j0, v - i0
        h = self.h
        return float((1 - fv) * ((1 - fu) * h[i0, j0] + fu * h[i0, j1]) + fv * ((1 - fu) * h[i1, j0] + fu * h[i1, j1]))

    def floor_z_usar(self, x_u: float, y_u: float) -> float:
        """The lowest z (down) a robot may have at RightHand (x North, y East): ``-h(x=y_u, y=x_u)``."""
        return -self.height(y_u, x_u)


def start_poses(spec: MapSpec) -> tuple[StartPose, ...]:
    return tuple(StartPose(p.name, tuple(p.location_m), tuple(p.rotation_rad)) for p in spec.start_poses)  # type: ignore[arg-type]


def load_map(path: str | Path) -> MapSpec:
    """Read and check a map file (errors name the file and field; :class:`masc.core.errors.ScenarioError`)."""
    return load_scenario_file(path, MapSpec)


def shipped_map_path(name: str = "hills") -> Path:
    """A map shipped with MASC (``masc/data/usarsim/<name>.yaml``)."""
    return Path(__file__).resolve().parents[2] / "data" / "usarsim" / f"{name}.yaml"
