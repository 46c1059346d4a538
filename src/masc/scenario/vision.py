"""Scenario of the VisDet toolbox: a seeded synthetic video (or a user's source), the classifier, the
DetUAVConfig parameters and the geolocation set-up (seed Part II)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from masc.scenario.base import ScenarioBase, StrictModel
from masc.scenario.detuav_config import DetUAVConfig


class VideoSettings(StrictModel):
    """The synthetic video to generate (ignored when ``source`` is given)."""

    n_frames: int = Field(120, ge=1, le=5000, description="Number of frames")
    width_px: int = Field(640, ge=64, le=1920, description="Frame width, pixels")
    height_px: int = Field(480, ge=64, le=1080, description="Frame height, pixels")
    fps: float = Field(20.0, gt=0, description="Frame rate, frames per second")
    size_min_px: float = Field(24.0, ge=8, description="Smallest drone size, pixels")
    size_max_px: float = Field(70.0, ge=8, description="Largest drone size, pixels")
    speed_px_s: float = Field(60.0, ge=0, description="Drone speed in the image, pixels per second")
    background: Literal["outdoor", "sky", "treeline", "cloudy"] = Field("outdoor", description="Scene kind")
    absent_from_frame: int | None = Field(60, ge=0, description="First frame the drone is hidden (None: never)")
    absent_to_frame: int | None = Field(72, ge=0, description="Frame the drone reappears")


class GeolocationSettings(StrictModel):
    """Monte Carlo geolocation of a target from one and from two observer UAVs (fusion layers 1 and 2)."""

    range_m: float = Field(12.0, gt=0, description="Observer to target range, metres")
    pixel_sigma_px: float = Field(2.5, ge=0, description="Detection centre noise, pixels")
    size_sigma: float = Field(0.1, ge=0, description="Relative error of the apparent size")
    n_frames: int = Field(100, ge=2, description="Frames per run")
    dt_s: float = Field(0.05, gt=0, description="Time between frames, seconds")
    n_runs: int = Field(20, ge=1, description="Monte Carlo runs")


class VisionScenario(ScenarioBase):
    kind: Literal["vision"] = "vision"
    source: str | None = Field(None, description="Image, folder, .avi or camera index; None: a synthetic video")
    classifier: str = Field("outdoor", description="Shipped classifier (outdoor, outdoor-small, sky) or XML path")
    max_frames: int | None = Field(None, ge=1, description="Stop after this many frames")
    config: DetUAVConfig = Field(default_factory=DetUAVConfig, description="DetUAVConfig.text parameters")
    video: VideoSettings = Field(default_factory=VideoSettings, description="Synthetic video")
    geolocation: GeolocationSettings = Field(default_factory=GeolocationSettings, description="Fusion runs")
