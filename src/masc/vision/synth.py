"""Seeded synthetic scenes of quadrotors: drone silhouettes, frames with boxes, videos, with domain randomisation.

No public data set ships quadrotor images, so detection is trained and evaluated on rendered scenes. The
backgrounds are :mod:`masc.vision.scenes`; the imaging conditions (lighting, glare, blur, noise, JPEG, roll,
occlusion) are :mod:`masc.vision.imaging`; which families train and which are held out is
:mod:`masc.vision.families`.

Drones
    A multirotor is a 3-D wire model in body axes (x forward, y right, z down): arms of length :math:`L` at
    angles :math:`\\psi_k`, rotor discs of radius :math:`r` above the arm tips, a body box, optional skids,
    optional prop guards (a ring of radius :math:`1.15 r` around each rotor) and an optional payload (a box
    with a camera ball under the body). Airframes (:data:`DESIGNS`): quad X, quad plus, quad H, hexa, octo.
    It is rotated by yaw :math:`\\psi`, roll/pitch tilt and the viewing elevation :math:`\\epsilon`
    (``R = R_y(\\epsilon) R_z(\\psi) R_x(\\phi) R_y(\\theta)``), projected orthographically (image x = body y,
    image y = body z), turned in the image plane by the camera roll, drawn 4x supersampled and composited
    with an alpha mask in a tint colour. The ground-truth box is the square of side ``size_px`` (the larger
    projected extent) centred on the silhouette's extent; detections of a square Haar window are compared
    with it.

Ground truth of an image ``a.png`` or a video ``a.avi`` is written to the sidecar ``a.json``
(:func:`write_sidecar`): boxes ``[x, y, w, h]`` in pixels per image or per frame.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from masc.core.errors import InputFileError
from masc.core.io import atomic_write_json
from masc.core.rng import Generator
from masc.vision import imaging
from masc.vision.imaging import Conditions
from masc.vision.scenes import BACKGROUNDS, make_background, sky_limit

__all__ = ["BACKGROUNDS", "Conditions", "make_background", "sky_limit"]

Box = tuple[float, float, float, float]
"""An axis-aligned box ``(x, y, w, h)`` in pixels (top-left corner, width, height)."""

# Airframes: number of arms, arm angle offset (deg), rotor radius / arm length, body half-size
# (x, y, z) / arm length, skids.
DESIGNS: dict[str, dict[str, Any]] = {
    "quad_x": {"arms": 4, "offset": 45.0, "rotor": 0.45, "body": (0.28, 0.28, 0.12), "skids": True},
    "quad_plus": {"arms": 4, "offset": 0.0, "rotor": 0.40, "body": (0.22, 0.22, 0.14), "skids": False},
    "hexa": {"arms": 6, "offset": 30.0, "rotor": 0.32, "body": (0.25, 0.25, 0.12), "skids": True},
    "quad_h": {"arms": 4, "offset": 35.0, "rotor": 0.42, "body": (0.40, 0.18, 0.10), "skids": True},
    "octo": {"arms": 8, "offset": 22.5, "rotor": 0.24, "body": (0.24, 0.24, 0.12), "skids": True},
}

# Body colours (BGR) of coloured airframes; the rest are dark grey or light grey.
PALETTE = ((40, 40, 200), (40, 200, 220), (235, 235, 235), (180, 90, 30), (30, 120, 240), (60, 160, 60))


@dataclass(frozen=True)
class DronePose:
    """Appearance of one drone in one frame: centre (px), size (px), yaw/tilt/elevation (deg), airframe, grey
    level (or a BGR ``tint``), prop guards, payload and the camera roll it is seen under (deg)."""

    cx: float
    cy: float
    size_px: float
    yaw_deg: float = 0.0
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    elevation_deg: float = 10.0
    design: str = "quad_x"
    grey: float = 40.0
    tint: tuple[float, float, float] | None = None
    guards: bool = False
    payload: bool = False
    image_roll_deg: float = 0.0

    def box(self) -> Box:
        h = self.size_px / 2.0
        return (self.cx - h, self.cy - h, self.size_px, self.size_px)


# ----------------------------------------------------------------------------------------------------------
# drones


def _rot(axis: str, deg: float) -> np.ndarray:
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _drone_parts(design: str, guards: bool = False, payload: bool = False) -> list[tuple[str, np.ndarray, float]]:
    """Parts of a unit-arm drone in body axes: (kind, points (n, 3), thickness or alpha)."""
    d = DESIGNS[design]
    parts: list[tuple[str, np.ndarray, float]] = []
    angles = np.radians(d["offset"] + 360.0 / d["arms"] * np.arange(d["arms"]))
    phi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    ring = np.stack([np.cos(phi), np.sin(phi), 0 * phi], 1)
    for a in angles:
        tip = np.array([np.cos(a), np.sin(a), 0.0])
        parts.append(("line", np.stack([np.zeros(3), tip]), 0.07))
        parts.append(("line", np.stack([tip, tip + [0, 0, -0.12]]), 0.06))
        disc = tip[None, :] + d["rotor"] * ring + [0, 0, -0.12]
        parts.append(("disc", disc, 0.55))
        if guards:
            parts.append(("ring", tip[None, :] + 1.15 * d["rotor"] * ring + [0, 0, -0.1], 0.035))
    bx, by, bz = d["body"]
    corners = np.array([[sx * bx, sy * by, sz * bz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    parts.append(("hull", corners, 1.0))
    if payload:
        px, py, pz = 0.6 * bx, 0.5 * by, 0.12
        box = np.array([[sx * px, sy * py, bz + pz + sz * pz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        parts.append(("hull", box, 1.0))
        ball = np.array([px, 0.0, bz + 2 * pz]) + 0.1 * np.stack([np.cos(phi), 0 * phi, np.sin(phi)], 1)
        parts.append(("hull", ball, 1.0))
    if d["skids"]:
        for sy in (-1, 1):
            y = sy * 0.3
            parts.append(("line", np.array([[0.0, y * 0.5, bz], [0.0, y, 0.42]]), 0.05))
            parts.append(("line", np.array([[-0.45, y, 0.42], [0.45, y, 0.42]]), 0.05))
    return parts


def render_drone(pose: DronePose, supersample: int = 4) -> tuple[np.ndarray, tuple[float, float]]:
    """Alpha mask of a drone silhouette and the offset of its canvas.

    Returns
    -------
    alpha : float32 array (n, n) in [0, 1]
    origin : (x0, y0) of the canvas's top-left corner in frame pixels
    """
    r = _rot("y", pose.elevation_deg) @ _rot("z", pose.yaw_deg) @ _rot("x", pose.roll_deg) @ _rot("y", pose.pitch_deg)
    c, s = np.cos(np.radians(pose.image_roll_deg)), np.sin(np.radians(pose.image_roll_deg))
    turn = np.array([[c, -s], [s, c]])  # the camera roll turns the image (x right, y down)
    parts = [(k, (pts @ r.T)[:, 1:] @ turn.T, t) for k, pts, t in _drone_parts(pose.design, pose.guards, pose.payload)]
    allp = np.concatenate([p for _, p, _ in parts])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    extent = float(max(hi - lo))
    scale = pose.size_px / extent
    mid = (lo + hi) / 2.0
    n = int(np.ceil(pose.size_px * 1.3)) + 4
    ss = supersample
    canvas = np.zeros((n * ss, n * ss), np.uint8)
    c0 = n * ss / 2.0

    def to_px(p: np.ndarray) -> np.ndarray:
        return np.round(((p - mid) * scale * ss + c0) * 16).astype(np.int32)

    for kind, pts, val in parts:
        q = to_px(pts)
        if kind in ("line", "ring"):
            th = max(1, int(round(val * scale * ss)))
            if kind == "line":
                cv2.line(canvas, tuple(q[0]), tuple(q[1]), 255, th, cv2.LINE_AA, shift=4)
            else:
                cv2.polylines(canvas, [q], True, 255, th, cv2.LINE_AA, shift=4)
        elif kind == "disc":
            layer = np.zeros_like(canvas)
            cv2.fillPoly(layer, [q], 255, cv2.LINE_AA, shift=4)
            canvas = np.maximum(canvas, (layer.astype(np.float32) * val).astype(np.uint8))
        else:
            hull = cv2.convexHull(q)
            cv2.fillConvexPoly(canvas, hull, 255, cv2.LINE_AA, shift=4)
    alpha = cv2.resize(canvas, (n, n), interpolation=cv2.INTER_AREA).astype(np.float32) / 255.0
    return alpha, (pose.cx - n / 2.0, pose.cy - n / 2.0)


def composite(img: np.ndarray, pose: DronePose) -> None:
    """Draw ``pose`` into the float BGR image ``img`` in place (sub-pixel placement by a shift)."""
    alpha, (x0, y0) = render_drone(pose)
    ix, iy = int(np.floor(x0)), int(np.floor(y0))
    fx, fy = x0 - ix, y0 - iy
    m = np.array([[1, 0, fx], [0, 1, fy]], np.float32)
    n = alpha.shape[0]
    alpha = np.asarray(cv2.warpAffine(alpha, m, (n + 1, n + 1), flags=cv2.INTER_LINEAR))
    h, w = img.shape[:2]
    xa, ya, xb, yb = max(ix, 0), max(iy, 0), min(ix + n + 1, w), min(iy + n + 1, h)
    if xa >= xb or ya >= yb:
        return
    a = alpha[ya - iy : yb - iy, xa - ix : xb - ix, None]
    tint = np.array(pose.tint, np.float32) if pose.tint is not None else np.full(3, pose.grey, np.float32)
    img[ya:yb, xa:xb] = img[ya:yb, xa:xb] * (1 - a) + tint * a


def random_pose(
    rng: Generator,
    cx: float,
    cy: float,
    size_px: float,
    airframes: tuple[str, ...] | None = None,
    conditions: Conditions | None = None,
    image_roll_deg: float = 0.0,
) -> DronePose:
    """A drone of random airframe (among ``airframes``, default all), attitude, tone and accessories."""
    c = conditions or Conditions()
    dark = rng.random() < 0.8
    design = str(rng.choice(list(airframes or DESIGNS)))
    if design not in DESIGNS:
        raise ValueError(f"airframe must be one of {tuple(DESIGNS)}, got {design!r}")
    pose = DronePose(
        cx=cx,
        cy=cy,
        size_px=size_px,
        yaw_deg=float(rng.uniform(0, 360)),
        roll_deg=float(rng.normal(0, 8)),
        pitch_deg=float(rng.normal(0, 8)),
        elevation_deg=float(rng.uniform(-5, 30)),
        design=design,
        grey=float(rng.uniform(5, 80) if dark else rng.uniform(90, 130)),
        image_roll_deg=image_roll_deg,
    )
    guards, payload, coloured = rng.random(3) < (c.guard_prob, c.payload_prob, c.colour_prob)
    tint: tuple[float, float, float] | None = None
    if coloured:
        b, g, r = np.array(PALETTE[int(rng.integers(len(PALETTE)))], float) * rng.uniform(0.5, 1.0)
        tint = (float(b), float(g), float(r))
    return replace(pose, guards=bool(guards), payload=bool(payload), tint=tint)


def finish(img: np.ndarray, rng: Generator, blur_px: float | None = None, noise: float | None = None) -> np.ndarray:
    """Imaging with the mild default conditions: blur, lighting (gain, gamma), noise; returns uint8 BGR."""
    im = imaging.sample(Conditions(), rng, img.shape[1], img.shape[0])
    changes: dict[str, float] = {}
    if blur_px is not None:
        changes["defocus_px"] = blur_px
    if noise is not None:
        changes["noise_sd"] = noise
    return imaging.apply(img, imaging.Imaging(**{**im.__dict__, **changes}), rng)


def render_frame(
    background: np.ndarray,
    poses: list[DronePose],
    rng: Generator,
    conditions: Conditions | None = None,
    drawn: imaging.Imaging | None = None,
    **imaging_overrides: float,
) -> np.ndarray:
    """Composite ``poses`` over ``background`` (already rolled), occlude some, and image the frame under
    ``conditions`` (or the already drawn ``drawn`` conditions; ``blur_px`` / ``noise`` override the defaults)."""
    img = background.copy()
    for p in poses:
        composite(img, p)
    c = conditions or Conditions()
    for p in poses:
        if c.occlusion_prob > 0 and rng.random() < c.occlusion_prob:
            imaging.occlude(img, p.box(), float(rng.uniform(*c.occlusion_fraction)), rng)
    if drawn is None and conditions is None:
        return finish(img, rng, **imaging_overrides)
    im = drawn or imaging.sample(c, rng, img.shape[1], img.shape[0])
    return imaging.apply(img, im, rng)


def _place(rng: Generator, w: int, h: int, size: float, y_max: int, taken: list[Box]) -> tuple[float, float]:
    for _ in range(50):
        cx = rng.uniform(size / 2 + 2, w - size / 2 - 2)
        cy = rng.uniform(size / 2 + 2, max(size / 2 + 3, min(y_max, h) - size / 2 - 2))
        box = (cx - size / 2, cy - size / 2, size, size)
        if all(iou(box, b) == 0.0 for b in taken):
            return cx, cy
    return cx, cy


def random_frame(
    rng: Generator,
    width: int = 640,
    height: int = 480,
    n_drones: int | tuple[int, int] = (1, 2),
    size_px: tuple[float, float] = (16.0, 120.0),
    background: str = "outdoor",
    airframes: tuple[str, ...] | None = None,
    conditions: Conditions | None = None,
) -> tuple[np.ndarray, list[Box]]:
    """One frame (uint8 BGR) with 0..n drones and their boxes; drones are placed above the treeline.

    With ``conditions`` the frame is randomised (camera roll, occlusion, glare, blur, noise, JPEG); without,
    it is imaged under the mild defaults."""
    im = imaging.sample(conditions, rng, width, height) if conditions is not None else None
    bg = make_background(rng, width, height, background)
    y_max = sky_limit(bg) + 10
    if im is not None:
        bg = imaging.roll_scene(bg, im.roll_deg)
        y_max = height if abs(im.roll_deg) > 5 else y_max
    lo_n, hi_n = (n_drones, n_drones) if isinstance(n_drones, int) else n_drones
    count = int(rng.integers(lo_n, hi_n + 1))
    boxes: list[Box] = []
    poses = []
    for _ in range(count):
        s = float(np.exp(rng.uniform(np.log(size_px[0]), np.log(size_px[1]))))
        cx, cy = _place(rng, width, height, s, y_max, boxes)
        pose = random_pose(rng, cx, cy, s, airframes, conditions, im.roll_deg if im else 0.0)
        poses.append(pose)
        boxes.append(pose.box())
    return render_frame(bg, poses, rng, conditions, im), boxes


# ----------------------------------------------------------------------------------------------------------
# video


@dataclass(frozen=True)
class VideoSpec:
    """A synthetic video: size, length, drone motion, an optional absence interval (frames), the airframes to
    draw from (default all) and the randomised conditions (default: the mild ones); the conditions are drawn
    once per video (one camera, one light), the noise and occlusions per frame."""

    n_frames: int = 120
    width: int = 640
    height: int = 480
    fps: float = 20.0
    size_px: tuple[float, float] = (24.0, 70.0)
    background: str = "outdoor"
    absent: tuple[int, int] | None = None
    speed_px_s: float = 60.0
    airframes: tuple[str, ...] | None = None
    conditions: Conditions | None = None


def video_track(spec: VideoSpec, rng: Generator, roll_deg: float = 0.0) -> list[DronePose | None]:
    """Smooth random motion of one drone: centre, size, yaw per frame (None while absent)."""
    n, w, h = spec.n_frames, spec.width, spec.height
    t = np.arange(n) / spec.fps
    base = random_pose(rng, 0, 0, 1.0, spec.airframes, spec.conditions, roll_deg)
    s0 = np.exp(rng.uniform(np.log(spec.size_px[0]), np.log(spec.size_px[1])))
    amp_s = rng.uniform(0.0, 0.3)
    sizes = np.clip(
        s0 * (1 + amp_s * np.sin(2 * np.pi * t / rng.uniform(6, 14) + rng.uniform(0, 6))),
        spec.size_px[0],
        spec.size_px[1],
    )
    margin = sizes.max() / 2 + 4
    y_hi = 0.6 * h
    cx = np.empty(n)
    cy = np.empty(n)
    pos = np.array([rng.uniform(margin, w - margin), rng.uniform(margin, y_hi - margin)])
    heading = rng.uniform(0, 2 * np.pi)
    for i in range(n):
        cx[i], cy[i] = pos
        heading += rng.normal(0, 0.15)
        step = spec.speed_px_s / spec.fps * np.array([np.cos(heading), 0.5 * np.sin(heading)])
        nxt = pos + step
        if not (margin < nxt[0] < w - margin):
            heading = np.pi - heading
        if not (margin < nxt[1] < y_hi - margin):
            heading = -heading
        pos = np.clip(
            pos + spec.speed_px_s / spec.fps * np.array([np.cos(heading), 0.5 * np.sin(heading)]),
            margin,
            [w - margin, y_hi - margin],
        )
    yaw = base.yaw_deg + np.cumsum(rng.normal(0, 2.0, n))
    out: list[DronePose | None] = []
    for i in range(n):
        if spec.absent is not None and spec.absent[0] <= i < spec.absent[1]:
            out.append(None)
            continue
        out.append(replace(base, cx=float(cx[i]), cy=float(cy[i]), size_px=float(sizes[i]), yaw_deg=float(yaw[i])))
    return out


def write_video(path: str | Path, spec: VideoSpec, rng: Generator) -> list[list[Box]]:
    """Render a video (.avi, MJPG) and its ground-truth sidecar; returns the boxes per frame."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    bg = make_background(rng, spec.width, spec.height, spec.background)
    im = imaging.sample(spec.conditions, rng, spec.width, spec.height) if spec.conditions is not None else None
    if im is not None:
        bg = imaging.roll_scene(bg, im.roll_deg)
    track = video_track(spec, rng, im.roll_deg if im else 0.0)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), spec.fps, (spec.width, spec.height))
    if not writer.isOpened():
        raise InputFileError(f"{path}: cannot open a video writer (MJPG)")
    boxes: list[list[Box]] = []
    noise = float(rng.uniform(1.0, 3.0))
    for pose in track:
        poses = [pose] if pose else []
        if im is None:
            frame = render_frame(bg, poses, rng, blur_px=0.5, noise=noise)
        else:
            frame = render_frame(bg, poses, rng, spec.conditions, im)
        writer.write(frame)
        boxes.append([pose.box()] if pose else [])
    writer.release()
    write_sidecar(path, {"frames": [[list(b) for b in fb] for fb in boxes], "fps": spec.fps})
    return boxes


# ----------------------------------------------------------------------------------------------------------
# ground truth files and box geometry


def sidecar_path(path: str | Path) -> Path:
    return Path(path).with_suffix(".json")


def write_sidecar(path: str | Path, data: dict[str, Any]) -> Path:
    return atomic_write_json(sidecar_path(path), data)


def read_sidecar(path: str | Path) -> dict[str, Any] | None:
    """Ground truth beside an image or video (``None`` when there is none)."""
    p = sidecar_path(path)
    if not p.is_file():
        return None
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputFileError(f"{p}: not a valid ground-truth JSON file ({err})") from None
    if not isinstance(data, dict) or not ("boxes" in data or "frames" in data):
        raise InputFileError(f"{p}: ground truth needs a 'boxes' or 'frames' list")
    return data


def iou(a: Box, b: Box) -> float:
    """Intersection over union of two boxes."""
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = a[2] * a[3] + b[2] * b[3] - inter
    return inter / union if union > 0 else 0.0


def write_test_set(
    out: str | Path,
    rng: Generator,
    n_images: int = 20,
    n_empty: int = 5,
    video_frames: int = 100,
    background: str | tuple[str, ...] = "outdoor",
    width: int = 640,
    height: int = 480,
    airframes: tuple[str, ...] | None = None,
    conditions: Conditions | None = None,
) -> dict[str, Any]:
    """A folder of images (png, each with a .json sidecar) and one video ``video.avi`` with its sidecar.

    ``background`` is one family or several (the images cycle through them, the video takes the first);
    ``airframes`` and ``conditions`` randomise the drones and the imaging (:func:`random_frame`)."""
    out = Path(out)
    kinds = (background,) if isinstance(background, str) else tuple(background)
    (out / "images").mkdir(parents=True, exist_ok=True)
    for i in range(n_images + n_empty):
        kind = kinds[i % len(kinds)]
        n = (1, 2) if i < n_images else 0
        img, boxes = random_frame(rng, width, height, n, background=kind, airframes=airframes, conditions=conditions)
        p = out / "images" / f"frame_{i:04d}.png"
        cv2.imwrite(str(p), img)
        write_sidecar(p, {"boxes": [list(b) for b in boxes], "independent": True, "background": kind})
    spec = VideoSpec(
        n_frames=video_frames,
        width=width,
        height=height,
        background=kinds[0],
        airframes=airframes,
        conditions=conditions,
    )
    write_video(out / "video.avi", spec, rng)
    return {"images": n_images + n_empty, "video_frames": video_frames, "folder": str(out)}
