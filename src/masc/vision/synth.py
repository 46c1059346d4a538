"""Seeded synthetic scenes of quadrotors: backgrounds, drone silhouettes, frames with boxes, videos.

No public data set ships quadrotor images, so detection is trained and evaluated on rendered scenes.

Backgrounds
    A vertical sky gradient between a zenith colour :math:`c_z` and a horizon colour :math:`c_h`,
    :math:`c(y) = c_z + (c_h - c_z)\\,(y/y_h)^{\\gamma}`; clouds as a soft threshold of fractal value noise
    :math:`n = \\sum_k 2^{-k} U_k(x, y)` (upsampled uniform noise, octaves ``k``), blended towards a cloud grey;
    a treeline as a horizon profile of random crowns (a sum of bumps) with textured dark green below, and a
    textured ground band.

Drones
    A quadrotor (or hexarotor) is a 3-D wire model in body axes (x forward, y right, z down): arms of length
    :math:`L` at angles :math:`\\psi_k`, rotor discs of radius :math:`r` above the arm tips, a body box and
    optional skids. It is rotated by yaw :math:`\\psi`, roll/pitch tilt and the viewing elevation :math:`\\epsilon`
    (``R = R_y(\\epsilon) R_z(\\psi) R_x(\\phi) R_y(\\theta)``) and projected orthographically
    (image x = body y, image y = body z), drawn 4x supersampled and composited with an alpha mask. The
    ground-truth box is the square of side ``size_px`` (the larger projected extent) centred on the
    silhouette's extent; detections of a square Haar window are compared with it.

Imaging
    Gaussian blur of standard deviation ``blur_px``, optional motion blur, a global gain and gamma
    (lighting), then additive Gaussian noise of standard deviation ``noise`` grey levels.

Ground truth of an image ``a.png`` or a video ``a.avi`` is written to the sidecar ``a.json``
(:func:`write_sidecar`): boxes ``[x, y, w, h]`` in pixels per image or per frame.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from masc.core.errors import InputFileError
from masc.core.io import atomic_write_json
from masc.core.rng import Generator

Box = tuple[float, float, float, float]
"""An axis-aligned box ``(x, y, w, h)`` in pixels (top-left corner, width, height)."""

BACKGROUNDS = ("outdoor", "sky", "treeline", "cloudy")

# Drone designs: number of arms, arm angle offset (deg), rotor radius / arm length, body half-size
# (x, y, z) / arm length, skids.
DESIGNS: dict[str, dict[str, Any]] = {
    "quad_x": {"arms": 4, "offset": 45.0, "rotor": 0.45, "body": (0.28, 0.28, 0.12), "skids": True},
    "quad_plus": {"arms": 4, "offset": 0.0, "rotor": 0.40, "body": (0.22, 0.22, 0.14), "skids": False},
    "hexa": {"arms": 6, "offset": 30.0, "rotor": 0.32, "body": (0.25, 0.25, 0.12), "skids": True},
    "quad_h": {"arms": 4, "offset": 35.0, "rotor": 0.42, "body": (0.40, 0.18, 0.10), "skids": True},
}


@dataclass(frozen=True)
class DronePose:
    """Appearance of one drone in one frame: centre (px), size (px), yaw/tilt/elevation (deg), design, grey."""

    cx: float
    cy: float
    size_px: float
    yaw_deg: float = 0.0
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    elevation_deg: float = 10.0
    design: str = "quad_x"
    grey: float = 40.0

    def box(self) -> Box:
        h = self.size_px / 2.0
        return (self.cx - h, self.cy - h, self.size_px, self.size_px)


# ----------------------------------------------------------------------------------------------------------
# backgrounds


def _value_noise(rng: Generator, h: int, w: int, octaves: int = 5, base: int = 4) -> np.ndarray:
    """Fractal value noise in [0, 1], shape (h, w)."""
    out = np.zeros((h, w), np.float32)
    amp, total = 1.0, 0.0
    for k in range(octaves):
        gh, gw = base * 2**k + 1, int(base * 2**k * w / max(h, 1)) + 1
        grid = rng.random((gh, gw)).astype(np.float32)
        out += amp * cv2.resize(grid, (w, h), interpolation=cv2.INTER_CUBIC)
        total += amp
        amp *= 0.5
    out /= total
    lo, hi = float(out.min()), float(out.max())
    return (out - lo) / max(hi - lo, 1e-6)


def _texture(rng: Generator, h: int, w: int, colour: np.ndarray, contrast: float) -> np.ndarray:
    n = _value_noise(rng, h, w, octaves=6, base=8) - 0.5
    fine = rng.normal(0.0, 0.5, (h, w)).astype(np.float32)
    fine = np.asarray(cv2.GaussianBlur(fine, (0, 0), 1.2))
    shade = 1.0 + contrast * (n + 0.6 * fine)
    return np.clip(colour[None, None, :] * shade[:, :, None], 0, 255).astype(np.float32)


def make_background(rng: Generator, width: int = 640, height: int = 480, kind: str = "outdoor") -> np.ndarray:
    """A background scene, float32 BGR, shape (height, width, 3), values 0..255.

    ``kind``: ``outdoor`` (sky, clouds, treeline, ground), ``sky`` (sky and clouds only), ``treeline``
    (a high treeline), ``cloudy`` (overcast sky with a low treeline).
    """
    if kind not in BACKGROUNDS:
        raise ValueError(f"background kind must be one of {BACKGROUNDS}, got {kind!r}")
    h, w = height, width
    zenith = np.array([rng.uniform(150, 215), rng.uniform(100, 160), rng.uniform(40, 110)], np.float32)
    horizon = np.array([rng.uniform(200, 245), rng.uniform(190, 235), rng.uniform(170, 225)], np.float32)
    if kind == "cloudy":
        zenith = np.full(3, rng.uniform(150, 200), np.float32) + rng.uniform(-8, 8, 3).astype(np.float32)
        horizon = np.full(3, rng.uniform(190, 230), np.float32)
    t = (np.arange(h, dtype=np.float32) / h) ** rng.uniform(0.6, 1.4)
    img = zenith[None, None, :] + (horizon - zenith)[None, None, :] * t[:, None, None]
    img = np.repeat(img, w, axis=1).astype(np.float32)
    # clouds
    cover = {
        "outdoor": rng.uniform(0.2, 0.6),
        "sky": rng.uniform(0.2, 0.7),
        "treeline": rng.uniform(0.1, 0.5),
        "cloudy": rng.uniform(0.7, 0.95),
    }[kind]
    n = _value_noise(rng, h, w, octaves=6, base=3)
    thr = np.quantile(n, 1.0 - cover)
    alpha = np.clip((n - thr) / rng.uniform(0.05, 0.25), 0.0, 1.0)[:, :, None] * rng.uniform(0.5, 0.95)
    cloud_grey = rng.uniform(200, 250)
    shade = 1.0 - 0.25 * (_value_noise(rng, h, w, octaves=4, base=6) - 0.5)[:, :, None]
    img = img * (1 - alpha) + alpha * cloud_grey * shade
    if kind != "sky":
        lo, hi = {"outdoor": (0.62, 0.85), "treeline": (0.45, 0.65), "cloudy": (0.75, 0.92)}[kind]
        y0 = rng.uniform(lo, hi) * h
        xs = np.arange(w, dtype=np.float32)
        profile = np.full(w, y0, np.float32)
        n_crowns = int(rng.integers(w // 25, w // 8))
        for _ in range(n_crowns):
            c, r, a = rng.uniform(0, w), rng.uniform(8, 40), rng.uniform(4, 0.07 * h)
            profile -= a * np.exp(-(((xs - c) / r) ** 2))
        profile += cv2.GaussianBlur(rng.normal(0, 1, (1, w)).astype(np.float32), (0, 0), 2.0)[0] * 3.0
        tree_col = np.array([rng.uniform(20, 60), rng.uniform(50, 100), rng.uniform(20, 60)], np.float32)
        trees = _texture(rng, h, w, tree_col, rng.uniform(0.4, 0.9))
        step = (np.arange(h, dtype=np.float32)[:, None] >= profile[None, :]).astype(np.float32)
        mask = np.asarray(cv2.GaussianBlur(step, (0, 0), 0.7))[:, :, None]
        img = img * (1 - mask) + trees * mask
        g0 = y0 + rng.uniform(0.08, 0.2) * h
        if g0 < h:
            ground_col = np.array([rng.uniform(40, 90), rng.uniform(90, 140), rng.uniform(90, 150)], np.float32)
            ground = _texture(rng, h, w, ground_col, rng.uniform(0.3, 0.6))
            gy = np.arange(h, dtype=np.float32)[:, None] + 0.0 * xs[None, :]
            gmask = np.clip((gy - g0) / 4.0, 0, 1)[:, :, None]
            img = img * (1 - gmask) + ground * gmask
    return np.clip(img, 0, 255).astype(np.float32)


def sky_limit(background: np.ndarray) -> int:
    """Row below which the scene is mostly not sky (crude: where the mean brightness drops), pixels."""
    grey = background.mean(axis=2).mean(axis=1)
    dark = np.nonzero(grey < 0.75 * float(np.median(grey[: max(len(grey) // 4, 1)])))[0]
    return int(dark[0]) if dark.size else background.shape[0]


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


def _drone_parts(design: str) -> list[tuple[str, np.ndarray, float]]:
    """Parts of a unit-arm drone in body axes: (kind, points (n, 3), thickness or alpha)."""
    d = DESIGNS[design]
    parts: list[tuple[str, np.ndarray, float]] = []
    angles = np.radians(d["offset"] + 360.0 / d["arms"] * np.arange(d["arms"]))
    phi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    for a in angles:
        tip = np.array([np.cos(a), np.sin(a), 0.0])
        parts.append(("line", np.stack([np.zeros(3), tip]), 0.07))
        parts.append(("line", np.stack([tip, tip + [0, 0, -0.12]]), 0.06))
        disc = tip[None, :] + np.stack([d["rotor"] * np.cos(phi), d["rotor"] * np.sin(phi), -0.12 + 0 * phi], 1)
        parts.append(("disc", disc, 0.55))
    bx, by, bz = d["body"]
    corners = np.array([[sx * bx, sy * by, sz * bz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    parts.append(("hull", corners, 1.0))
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
    parts = [(k, pts @ r.T, t) for k, pts, t in _drone_parts(pose.design)]
    allp = np.concatenate([p for _, p, _ in parts])
    lo, hi = allp[:, 1:].min(axis=0), allp[:, 1:].max(axis=0)  # image x = body y, image y = body z
    extent = float(max(hi - lo))
    scale = pose.size_px / extent
    mid = (lo + hi) / 2.0
    n = int(np.ceil(pose.size_px * 1.3)) + 4
    ss = supersample
    canvas = np.zeros((n * ss, n * ss), np.uint8)
    c0 = n * ss / 2.0

    def to_px(p: np.ndarray) -> np.ndarray:
        return np.round(((p[:, 1:] - mid) * scale * ss + c0) * 16).astype(np.int32)

    for kind, pts, val in parts:
        q = to_px(pts)
        if kind == "line":
            th = max(1, int(round(val * scale * ss)))
            cv2.line(canvas, tuple(q[0]), tuple(q[1]), 255, th, cv2.LINE_AA, shift=4)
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
    tint = np.array([1.0, 1.0, 1.0], np.float32) * pose.grey
    img[ya:yb, xa:xb] = img[ya:yb, xa:xb] * (1 - a) + tint * a


def random_pose(rng: Generator, cx: float, cy: float, size_px: float) -> DronePose:
    """A drone of random design, attitude and tone at a given place and size."""
    dark = rng.random() < 0.8
    return DronePose(
        cx=cx,
        cy=cy,
        size_px=size_px,
        yaw_deg=float(rng.uniform(0, 360)),
        roll_deg=float(rng.normal(0, 8)),
        pitch_deg=float(rng.normal(0, 8)),
        elevation_deg=float(rng.uniform(-5, 30)),
        design=str(rng.choice(list(DESIGNS))),
        grey=float(rng.uniform(5, 80) if dark else rng.uniform(90, 130)),
    )


def finish(img: np.ndarray, rng: Generator, blur_px: float | None = None, noise: float | None = None) -> np.ndarray:
    """Imaging: blur, lighting (gain, gamma), noise; returns uint8 BGR."""
    blur = float(rng.uniform(0.0, 0.9)) if blur_px is None else blur_px
    if blur > 0.05:
        img = cv2.GaussianBlur(img, (0, 0), blur)
    gain, gamma = rng.uniform(0.85, 1.1), rng.uniform(0.85, 1.15)
    img = 255.0 * np.clip(img * gain / 255.0, 0, 1) ** gamma
    sd = float(rng.uniform(1.0, 4.0)) if noise is None else noise
    img = img + rng.normal(0.0, sd, img.shape).astype(np.float32)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


def render_frame(background: np.ndarray, poses: list[DronePose], rng: Generator, **imaging: float) -> np.ndarray:
    img = background.copy()
    for p in poses:
        composite(img, p)
    return finish(img, rng, **imaging)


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
) -> tuple[np.ndarray, list[Box]]:
    """One frame (uint8 BGR) with 0..n drones and their boxes; drones are placed above the treeline."""
    bg = make_background(rng, width, height, background)
    lo_n, hi_n = (n_drones, n_drones) if isinstance(n_drones, int) else n_drones
    count = int(rng.integers(lo_n, hi_n + 1))
    y_max = sky_limit(bg) + 10
    boxes: list[Box] = []
    poses = []
    for _ in range(count):
        s = float(np.exp(rng.uniform(np.log(size_px[0]), np.log(size_px[1]))))
        cx, cy = _place(rng, width, height, s, y_max, boxes)
        pose = random_pose(rng, cx, cy, s)
        poses.append(pose)
        boxes.append(pose.box())
    return render_frame(bg, poses, rng), boxes


# ----------------------------------------------------------------------------------------------------------
# video


@dataclass(frozen=True)
class VideoSpec:
    """A synthetic video: size, length, drone motion and an optional absence interval (frames)."""

    n_frames: int = 120
    width: int = 640
    height: int = 480
    fps: float = 20.0
    size_px: tuple[float, float] = (24.0, 70.0)
    background: str = "outdoor"
    absent: tuple[int, int] | None = None
    speed_px_s: float = 60.0


def video_track(spec: VideoSpec, rng: Generator) -> list[DronePose | None]:
    """Smooth random motion of one drone: centre, size, yaw per frame (None while absent)."""
    n, w, h = spec.n_frames, spec.width, spec.height
    t = np.arange(n) / spec.fps
    base = random_pose(rng, 0, 0, 1.0)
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
        out.append(
            DronePose(
                float(cx[i]),
                float(cy[i]),
                float(sizes[i]),
                float(yaw[i]),
                base.roll_deg,
                base.pitch_deg,
                base.elevation_deg,
                base.design,
                base.grey,
            )
        )
    return out


def write_video(path: str | Path, spec: VideoSpec, rng: Generator) -> list[list[Box]]:
    """Render a video (.avi, MJPG) and its ground-truth sidecar; returns the boxes per frame."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    bg = make_background(rng, spec.width, spec.height, spec.background)
    track = video_track(spec, rng)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), spec.fps, (spec.width, spec.height))
    if not writer.isOpened():
        raise InputFileError(f"{path}: cannot open a video writer (MJPG)")
    boxes: list[list[Box]] = []
    noise = float(rng.uniform(1.0, 3.0))
    for pose in track:
        frame = render_frame(bg, [pose] if pose else [], rng, blur_px=0.5, noise=noise)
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
    background: str = "outdoor",
    width: int = 640,
    height: int = 480,
) -> dict[str, Any]:
    """A folder of images (png, each with a .json sidecar) and one video ``video.avi`` with its sidecar."""
    out = Path(out)
    (out / "images").mkdir(parents=True, exist_ok=True)
    for i in range(n_images + n_empty):
        img, boxes = random_frame(rng, width, height, (1, 2) if i < n_images else 0, background=background)
        p = out / "images" / f"frame_{i:04d}.png"
        cv2.imwrite(str(p), img)
        write_sidecar(p, {"boxes": [list(b) for b in boxes], "independent": True})
    write_video(
        out / "video.avi", VideoSpec(n_frames=video_frames, width=width, height=height, background=background), rng
    )
    return {"images": n_images + n_empty, "video_frames": video_frames, "folder": str(out)}
