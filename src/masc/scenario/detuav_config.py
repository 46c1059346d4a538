"""VisDet's parameter file ``DetUAVConfig.text``: read and write (seed Part II, Table 5.2).

One ``key value`` per line (``key = value`` and ``key: value`` are accepted too); ``#``, ``//`` and ``%`` start
comments. The seed's keys and defaults::

    bFrame_320_240     0      image size: 0 = 640x480, 1 = 320x240 (frames are halved before detection)
    MIN_NEIGHBORS_S1   15     minimum neighbours, detection stage
    MIN_NEIGHBORS_S2   4      minimum neighbours, tracking stage
    scaleFactor_S1     1.05   scale factor, detection stage
    scaleFactor_S2     1.05   scale factor, tracking stage
    minSizeHaarWindow  16     minimum Haar window (pixels)
    minSizeHaarWindow  220    the seed prints the maximum window under the same name: a second
                              ``minSizeHaarWindow`` line is read as the maximum (``maxSizeHaarWindow`` also works)
    M_TrackSigma       10     measurement noise of the image-plane Kalman filter (pixels)

Extra keys for data fusion: the camera intrinsics ``camera_fx camera_fy camera_cx camera_cy`` (pixels) and
distortion ``camera_k1 camera_k2 camera_p1 camera_p2 camera_k3``, the camera mount on the UAV
``mount_roll_deg mount_pitch_deg mount_yaw_deg mount_x_m mount_y_m mount_z_m`` and the target's span
``target_span_m`` (rotor tip to rotor tip, metres). Unknown keys and bad values raise a
:class:`~masc.core.errors.ScenarioError` naming the file and line. Every number is finite and inside a stated
range (``M_TrackSigma`` 0.01-1000 px, neighbours 0-1000, windows 1-4096 px, scale factors 1.001-2, focal
lengths 1-1e5 px, distortion -10..10, mount angles -360..360 deg and offsets -100..100 m, span 0.01-100 m).
"""

from __future__ import annotations

from pathlib import Path

from pydantic import Field, ValidationError

from masc.core.errors import Problem, ScenarioError
from masc.core.io import atomic_write_text
from masc.scenario.base import StrictModel


class DetUAVConfig(StrictModel):
    """The detector/tracker parameters (defaults = the seed's) and the camera model for fusion."""

    frame_320_240: bool = Field(False, description="bFrame_320_240: process frames at 320x240 instead of 640x480")
    min_neighbors_s1: int = Field(
        15, ge=0, le=1000, description="MIN_NEIGHBORS_S1: minimum neighbours, detection stage"
    )
    min_neighbors_s2: int = Field(4, ge=0, le=1000, description="MIN_NEIGHBORS_S2: minimum neighbours, tracking stage")
    scale_factor_s1: float = Field(
        1.05, ge=1.001, le=2.0, allow_inf_nan=False, description="scaleFactor_S1, detection stage"
    )
    scale_factor_s2: float = Field(
        1.05, ge=1.001, le=2.0, allow_inf_nan=False, description="scaleFactor_S2, tracking stage"
    )
    min_size_px: int = Field(16, ge=1, le=4096, description="minSizeHaarWindow (first line): minimum window, pixels")
    max_size_px: int = Field(220, ge=1, le=4096, description="minSizeHaarWindow (second line): maximum window, pixels")
    small_window_s1_px: int = Field(
        40,
        ge=0,
        le=4096,
        description=(
            "Stage 1: the neighbour threshold scales down for detections smaller than this (pixels; 0: one "
            "threshold for every size)"
        ),
    )
    track_sigma_px: float = Field(
        10.0, ge=0.01, le=1000, allow_inf_nan=False, description="M_TrackSigma: Kalman measurement noise, pixels"
    )
    camera_fx: float = Field(
        554.0, ge=1, le=1e5, allow_inf_nan=False, description="Focal length x, pixels (640x480 frame)"
    )
    camera_fy: float = Field(554.0, ge=1, le=1e5, allow_inf_nan=False, description="Focal length y, pixels")
    camera_cx: float = Field(320.0, ge=-1e5, le=1e5, allow_inf_nan=False, description="Principal point x, pixels")
    camera_cy: float = Field(240.0, ge=-1e5, le=1e5, allow_inf_nan=False, description="Principal point y, pixels")
    camera_k1: float = Field(0.0, ge=-10, le=10, allow_inf_nan=False, description="Radial distortion k1")
    camera_k2: float = Field(0.0, ge=-10, le=10, allow_inf_nan=False, description="Radial distortion k2")
    camera_p1: float = Field(0.0, ge=-10, le=10, allow_inf_nan=False, description="Tangential distortion p1")
    camera_p2: float = Field(0.0, ge=-10, le=10, allow_inf_nan=False, description="Tangential distortion p2")
    camera_k3: float = Field(0.0, ge=-10, le=10, allow_inf_nan=False, description="Radial distortion k3")
    mount_roll_deg: float = Field(
        0.0, ge=-360, le=360, allow_inf_nan=False, description="Camera mount roll relative to the body, degrees"
    )
    mount_pitch_deg: float = Field(
        0.0, ge=-360, le=360, allow_inf_nan=False, description="Camera mount pitch relative to the body, degrees"
    )
    mount_yaw_deg: float = Field(
        0.0, ge=-360, le=360, allow_inf_nan=False, description="Camera mount yaw relative to the body, degrees"
    )
    mount_x_m: float = Field(
        0.0, ge=-100, le=100, allow_inf_nan=False, description="Camera offset forward of the body origin, metres"
    )
    mount_y_m: float = Field(
        0.0, ge=-100, le=100, allow_inf_nan=False, description="Camera offset right of the body origin, metres"
    )
    mount_z_m: float = Field(
        0.0, ge=-100, le=100, allow_inf_nan=False, description="Camera offset below the body origin, metres"
    )
    target_span_m: float = Field(
        0.5, ge=0.01, le=100, allow_inf_nan=False, description="Target quadrotor span, rotor tip to rotor tip, metres"
    )


LEGACY_KEYS: dict[str, str] = {
    "bFrame_320_240": "frame_320_240",
    "MIN_NEIGHBORS_S1": "min_neighbors_s1",
    "MIN_NEIGHBORS_S2": "min_neighbors_s2",
    "scaleFactor_S1": "scale_factor_s1",
    "scaleFactor_S2": "scale_factor_s2",
    "minSizeHaarWindow": "min_size_px",
    "maxSizeHaarWindow": "max_size_px",
    "M_TrackSigma": "track_sigma_px",
}
EXTRA_KEYS = [k for k in DetUAVConfig.model_fields if k not in LEGACY_KEYS.values()]
DESCRIPTIONS = {
    "bFrame_320_240": "The size of the images. 0: 640 x 480, 1: 320 x 240",
    "MIN_NEIGHBORS_S1": "Min neighbours in the detection stage",
    "MIN_NEIGHBORS_S2": "Min neighbours in the tracking stage",
    "scaleFactor_S1": "Scale factor in the detection stage",
    "scaleFactor_S2": "Scale factor in the tracking stage",
    "M_TrackSigma": "Covariance of the Kalman filter (measurement noise, pixels)",
}


def _strip(line: str) -> str:
    for mark in ("#", "//", "%"):
        i = line.find(mark)
        if i >= 0:
            line = line[:i]
    return line.strip()


def parse_config(text: str, source: str = "DetUAVConfig.text") -> DetUAVConfig:
    """Parse the text of a DetUAVConfig file; every problem names ``source`` and its line."""
    values: dict[str, object] = {}
    lines_of: dict[str, int] = {}
    problems: list[Problem] = []
    seen_min = False
    for no, raw in enumerate(text.splitlines(), start=1):
        line = _strip(raw)
        if not line:
            continue
        for sep in ("=", ":"):
            line = line.replace(sep, " ")
        parts = line.split()
        if len(parts) != 2:
            problems.append(Problem(source, f"line {no}", f"expected 'key value', got {raw.strip()!r}"))
            continue
        key, val = parts
        if key == "minSizeHaarWindow" and seen_min:
            field = "max_size_px"
        elif key in LEGACY_KEYS:
            field = LEGACY_KEYS[key]
            seen_min = seen_min or key == "minSizeHaarWindow"
        elif key in EXTRA_KEYS:
            field = key
        else:
            known = ", ".join([*LEGACY_KEYS, *EXTRA_KEYS])
            problems.append(Problem(source, f"line {no}", f"unknown key {key!r} (known keys: {known})"))
            continue
        if field in values:
            problems.append(Problem(source, f"line {no}", f"{key} is given twice"))
            continue
        if field == "frame_320_240" and val not in ("0", "1"):
            problems.append(Problem(source, f"line {no}", f"{key} must be 0 or 1, got {val!r}"))
            continue
        values[field] = val
        lines_of[field] = no
    try:
        cfg = DetUAVConfig.model_validate(values)
    except ValidationError as err:
        for e in err.errors():
            field = str(e["loc"][0]) if e["loc"] else ""
            where = f"line {lines_of[field]}" if field in lines_of else field
            reason = f"{_legacy_name(field)}: {e['msg']} (got {values.get(field)!r})"
            problems.append(Problem(source, where, reason))
        raise ScenarioError(problems) from None
    if not problems and cfg.min_size_px > cfg.max_size_px:
        where = f"line {lines_of.get('max_size_px', lines_of.get('min_size_px', 0))}"
        reason = f"the maximum window ({cfg.max_size_px}) is below the minimum ({cfg.min_size_px})"
        problems.append(Problem(source, where, reason))
    if problems:
        raise ScenarioError(problems)
    return cfg


def _legacy_name(field: str) -> str:
    for k, v in LEGACY_KEYS.items():
        if v == field:
            return "minSizeHaarWindow (maximum)" if field == "max_size_px" else k
    return field


def read_config(path: str | Path) -> DetUAVConfig:
    p = Path(path)
    if not p.is_file():
        raise ScenarioError.single(str(p), "", "file not found")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        text = p.read_text(encoding="latin-1")
    return parse_config(text, str(p))


def format_config(cfg: DetUAVConfig) -> str:
    """The file text, in the seed's layout (the maximum window as a second ``minSizeHaarWindow`` line)."""
    out = ["# DetUAVConfig.text: VisDet parameters (key value; # starts a comment)"]
    for key, field in LEGACY_KEYS.items():
        if key == "maxSizeHaarWindow":
            continue
        val = getattr(cfg, field)
        text = str(int(val)) if isinstance(val, bool) else str(val)
        desc = DESCRIPTIONS.get(key, "Minimal size of the Haar window")
        out.append(f"{key:<20} {text:<10} # {desc}")
        if key == "minSizeHaarWindow":
            out.append(f"{key:<20} {cfg.max_size_px!s:<10} # Maximum size of the Haar window")
    out.append("# camera and target for data fusion")
    for field in EXTRA_KEYS:
        out.append(f"{field:<20} {getattr(cfg, field)!s:<10} # {DetUAVConfig.model_fields[field].description}")
    return "\n".join(out) + "\n"


def write_config(cfg: DetUAVConfig, path: str | Path) -> Path:
    return atomic_write_text(path, format_config(cfg))
