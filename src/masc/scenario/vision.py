"""Scenario of the VisDet toolbox: a seeded synthetic video (or a user's source), the classifier, the
DetUAVConfig parameters and the geolocation set-up (seed Part II)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from masc.scenario.base import ScenarioBase, StrictModel
from masc.scenario.detuav_config import DetUAVConfig

Airframe = Literal["quad_x", "quad_plus", "hexa", "quad_h", "octo"]
Background = Literal["outdoor", "sky", "treeline", "cloudy", "urban", "dusk"]


RANGE_BOUNDS: dict[str, tuple[float, float, str]] = {
    "defocus_px": (0, 5, "Defocus (Gaussian blur sd), pixels"),
    "motion_blur_px": (0, 30, "Motion blur length, pixels"),
    "noise_sd": (0, 30, "Sensor noise sd, grey levels"),
    "gain": (0.2, 2, "Lighting gain"),
    "gamma": (0.3, 3, "Lighting gamma"),
    "glare_strength": (0, 255, "Sun glare peak, grey levels"),
    "jpeg_quality": (5, 100, "JPEG quality"),
    "camera_roll_deg": (-90, 90, "Camera roll, degrees"),
    "occlusion_fraction": (0, 0.9, "Occluded share of a drone's box"),
}
"""Each range option of :class:`RandomisationSettings`: the bounds its ``[lo, hi]`` must lie within."""


def _range(name: str, default: tuple[float, float]) -> Any:
    lo, hi, what = RANGE_BOUNDS[name]
    return Field(default, description=f"{what}: [lo, hi] within [{lo:g}, {hi:g}]")


class RandomisationSettings(StrictModel):
    """Domain randomisation of the synthetic scenes: each effect draws its strength per video (noise and
    occlusion per frame) uniformly from its range; on/off effects draw with their probability."""

    defocus_px: tuple[float, float] = _range("defocus_px", (0.0, 0.9))
    motion_blur_px: tuple[float, float] = _range("motion_blur_px", (0.0, 0.0))
    motion_blur_prob: float = Field(0.0, ge=0, le=1, description="Probability of motion blur")
    noise_sd: tuple[float, float] = _range("noise_sd", (1.0, 4.0))
    gain: tuple[float, float] = _range("gain", (0.85, 1.1))
    gamma: tuple[float, float] = _range("gamma", (0.85, 1.15))
    glare_prob: float = Field(0.0, ge=0, le=1, description="Probability of sun glare")
    glare_strength: tuple[float, float] = _range("glare_strength", (40.0, 140.0))
    jpeg_prob: float = Field(0.0, ge=0, le=1, description="Probability of JPEG compression")
    jpeg_quality: tuple[float, float] = _range("jpeg_quality", (60.0, 95.0))
    camera_roll_deg: tuple[float, float] = _range("camera_roll_deg", (0.0, 0.0))
    occlusion_prob: float = Field(0.0, ge=0, le=1, description="Probability that a drone is partly occluded")
    occlusion_fraction: tuple[float, float] = _range("occlusion_fraction", (0.05, 0.3))
    guard_prob: float = Field(0.3, ge=0, le=1, description="Probability of prop guards")
    payload_prob: float = Field(0.3, ge=0, le=1, description="Probability of a payload under the body")
    colour_prob: float = Field(0.3, ge=0, le=1, description="Probability of a coloured airframe")

    @model_validator(mode="after")
    def _check_ranges(self) -> RandomisationSettings:
        for name, (lo, hi, _) in RANGE_BOUNDS.items():
            a, b = getattr(self, name)
            if not (lo <= a <= b <= hi):  # also false for NaN
                raise ValueError(
                    f"{name}: [lo, hi] must be finite, within [{lo:g}, {hi:g}] and lo <= hi; got [{a}, {b}]"
                )
        return self


class VideoSettings(StrictModel):
    """The synthetic video to generate (ignored when ``source`` is given)."""

    n_frames: int = Field(120, ge=1, le=5000, description="Number of frames")
    width_px: int = Field(640, ge=64, le=1920, description="Frame width, pixels")
    height_px: int = Field(480, ge=64, le=1080, description="Frame height, pixels")
    fps: float = Field(20.0, gt=0, le=240, description="Frame rate, frames per second")
    size_min_px: float = Field(24.0, ge=8, le=400, description="Smallest drone size, pixels")
    size_max_px: float = Field(70.0, ge=8, le=400, description="Largest drone size, pixels")
    speed_px_s: float = Field(60.0, ge=0, le=5000, description="Drone speed in the image, pixels per second")
    background: Background = Field("outdoor", description="Background family")
    airframes: list[Airframe] | None = Field(None, min_length=1, description="Airframes to draw from (None: all)")
    randomisation: RandomisationSettings | None = Field(
        None, description="Domain randomisation of the imaging (None: the mild defaults of a clear day)"
    )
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
