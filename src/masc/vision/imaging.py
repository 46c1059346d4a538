"""Domain randomisation of the imaging: lighting, sun glare, defocus, motion blur, sensor noise, JPEG, camera
roll and partial occlusion, each with its range (:class:`Conditions`).

Per frame (:func:`sample`) every effect draws its strength uniformly from its range ``(lo, hi)``; effects
that are either on or off draw with their probability ``*_prob``. Applied in the order of a camera
(:func:`apply`): scene -> occluders -> glare -> defocus -> motion blur -> gain and gamma -> noise -> JPEG.

* Defocus: Gaussian blur of standard deviation :math:`\\sigma_d` (pixels).
* Motion blur: convolution with a line kernel of length :math:`L` pixels at a random angle (camera or
  target motion during the exposure).
* Lighting: :math:`I' = 255\\,\\mathrm{clip}(g I / 255, 0, 1)^{\\gamma}`, gain :math:`g`, gamma :math:`\\gamma`.
* Sun glare: an additive halo :math:`a\\,e^{-r^2/2\\sigma^2}` around a sun position (in or near the frame) and
  a flare streak through it.
* Sensor noise: additive Gaussian, standard deviation :math:`\\sigma_n` grey levels.
* JPEG: encode and decode at quality ``q`` (blocking and ringing).
* Camera roll: the scene rotates by the roll angle about the frame centre (a tilted horizon) and so does every
  drone's silhouette (:attr:`masc.vision.synth.DronePose.image_roll_deg`).
* Partial occlusion: a foreground edge (a branch, a pole, a building corner) covers a fraction of a drone's
  box: the half-plane :math:`(p - c)\\cdot n > d` inside the box, :math:`d` set so that the covered share
  is the drawn fraction, filled with a dark textured colour.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import cv2
import numpy as np

from masc.core.rng import Generator

Range = tuple[float, float]


@dataclass(frozen=True)
class Conditions:
    """Ranges of the randomised conditions; the defaults are mild (a clear day, a good camera)."""

    defocus_px: Range = (0.0, 0.9)
    motion_blur_px: Range = (0.0, 0.0)
    motion_blur_prob: float = 0.0
    noise_sd: Range = (1.0, 4.0)
    gain: Range = (0.85, 1.1)
    gamma: Range = (0.85, 1.15)
    glare_prob: float = 0.0
    glare_strength: Range = (40.0, 140.0)
    jpeg_prob: float = 0.0
    jpeg_quality: Range = (60.0, 95.0)
    camera_roll_deg: Range = (0.0, 0.0)
    occlusion_prob: float = 0.0
    occlusion_fraction: Range = (0.05, 0.3)
    guard_prob: float = 0.3
    payload_prob: float = 0.3
    colour_prob: float = 0.3

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            vals = v if isinstance(v, tuple) else (v,)
            if not all(np.isfinite(x) for x in vals):
                raise ValueError(f"{f.name}: must be finite, got {v!r}")
            if isinstance(v, tuple) and not (len(v) == 2 and v[0] <= v[1]):
                raise ValueError(f"{f.name}: a range (lo, hi) with lo <= hi, got {v!r}")
            if f.name.endswith("_prob") and not 0.0 <= float(v) <= 1.0:
                raise ValueError(f"{f.name}: a probability in [0, 1], got {v!r}")
            if isinstance(v, tuple) and f.name != "camera_roll_deg" and v[0] < 0:
                raise ValueError(f"{f.name}: must not be negative, got {v!r}")

    def replace(self, **changes: Any) -> Conditions:
        return Conditions(**{**{f.name: getattr(self, f.name) for f in fields(self)}, **changes})


CONDITION_SETS: dict[str, Conditions] = {
    "clear": Conditions(),
    "blur-noise": Conditions(motion_blur_px=(7.0, 11.0), motion_blur_prob=1.0, noise_sd=(6.0, 6.0)),
    "defocus": Conditions(defocus_px=(1.2, 2.2)),
    "jpeg": Conditions(jpeg_prob=1.0, jpeg_quality=(25.0, 50.0)),
    "glare": Conditions(glare_prob=1.0),
    "roll": Conditions(camera_roll_deg=(-30.0, 30.0)),
    "occlusion": Conditions(occlusion_prob=1.0, occlusion_fraction=(0.1, 0.3)),
    "dim": Conditions(gain=(0.45, 0.65), gamma=(1.0, 1.3)),
}
"""Named evaluation conditions: ``blur-noise`` is motion blur of 7-11 px with sensor noise of sd 6."""

TRAINING = Conditions(
    defocus_px=(0.0, 1.6),
    motion_blur_px=(2.0, 12.0),
    motion_blur_prob=0.3,
    noise_sd=(1.0, 8.0),
    gain=(0.5, 1.15),
    gamma=(0.8, 1.3),
    glare_prob=0.2,
    jpeg_prob=0.4,
    jpeg_quality=(30.0, 95.0),
    camera_roll_deg=(-25.0, 25.0),
    occlusion_prob=0.15,
    occlusion_fraction=(0.05, 0.3),
)
"""The conditions the shipped classifiers are trained under (wider than every evaluation set but one kind)."""


@dataclass(frozen=True)
class Imaging:
    """One frame's drawn conditions (see :class:`Conditions` for their meaning)."""

    defocus_px: float
    motion_blur_px: float
    motion_angle_deg: float
    noise_sd: float
    gain: float
    gamma: float
    glare: tuple[float, float, float] | None  # (x, y, strength) of the sun, None: no glare
    jpeg_quality: int | None
    roll_deg: float


def sample(c: Conditions, rng: Generator, width: int, height: int) -> Imaging:
    """Draw one frame's imaging conditions from the ranges ``c``."""
    blur = float(rng.uniform(*c.motion_blur_px)) if rng.random() < c.motion_blur_prob else 0.0
    glare = None
    if rng.random() < c.glare_prob:
        glare = (
            float(rng.uniform(-0.1, 1.1) * width),
            float(rng.uniform(-0.1, 0.6) * height),
            float(rng.uniform(*c.glare_strength)),
        )
    jpeg = int(round(rng.uniform(*c.jpeg_quality))) if rng.random() < c.jpeg_prob else None
    return Imaging(
        defocus_px=float(rng.uniform(*c.defocus_px)),
        motion_blur_px=blur,
        motion_angle_deg=float(rng.uniform(0, 180)),
        noise_sd=float(rng.uniform(*c.noise_sd)),
        gain=float(rng.uniform(*c.gain)),
        gamma=float(rng.uniform(*c.gamma)),
        glare=glare,
        jpeg_quality=jpeg,
        roll_deg=float(rng.uniform(*c.camera_roll_deg)),
    )


def roll_scene(img: np.ndarray, roll_deg: float) -> np.ndarray:
    """Rotate a background by the camera roll about its centre (reflected borders keep the frame full)."""
    if abs(roll_deg) < 1e-3:
        return img
    h, w = img.shape[:2]
    m = cv2.getRotationMatrix2D((w / 2.0, h / 2.0), roll_deg, 1.0)
    return np.asarray(cv2.warpAffine(img, m, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT_101))


def occlude(img: np.ndarray, box: tuple[float, float, float, float], fraction: float, rng: Generator) -> None:
    """Cover ``fraction`` of the square ``box`` with a foreground edge (in place; see the module docstring)."""
    x, y, s, _ = box
    h, w = img.shape[:2]
    xa, ya, xb, yb = (
        int(max(np.floor(x), 0)),
        int(max(np.floor(y), 0)),
        int(min(np.ceil(x + s), w)),
        int(min(np.ceil(y + s), h)),
    )
    if xb <= xa or yb <= ya:
        return
    yy, xx = np.mgrid[ya:yb, xa:xb].astype(np.float32)
    a = rng.uniform(0, 2 * np.pi)
    proj = (xx - (x + s / 2)) * np.cos(a) + (yy - (y + s / 2)) * np.sin(a)
    d = float(np.quantile(proj, 1.0 - fraction))
    mask = np.clip(proj - d + 0.5, 0.0, 1.0)[:, :, None]
    col = np.array([rng.uniform(15, 60), rng.uniform(25, 90), rng.uniform(15, 70)], np.float32)
    fill = col[None, None, :] * (1.0 + 0.25 * rng.normal(0, 1, (yb - ya, xb - xa, 1))).astype(np.float32)
    img[ya:yb, xa:xb] = img[ya:yb, xa:xb] * (1 - mask) + fill * mask


def _line_kernel(length: float, angle_deg: float) -> np.ndarray:
    n = int(np.ceil(length)) | 1
    k = np.zeros((n, n), np.float32)
    c = (n - 1) / 2.0
    dx, dy = np.cos(np.radians(angle_deg)) * length / 2, np.sin(np.radians(angle_deg)) * length / 2
    cv2.line(
        k,
        (int(round((c - dx) * 16)), int(round((c - dy) * 16))),
        (int(round((c + dx) * 16)), int(round((c + dy) * 16))),
        1.0,
        1,
        cv2.LINE_AA,
        shift=4,
    )
    total = float(k.sum())
    if total <= 0:
        k[int(c), int(c)] = 1.0
        total = 1.0
    return k / total


def apply(img: np.ndarray, im: Imaging, rng: Generator) -> np.ndarray:
    """The camera: glare, defocus, motion blur, lighting, noise, JPEG; float BGR in, uint8 BGR out."""
    h, w = img.shape[:2]
    if im.glare is not None:
        sx, sy, a = im.glare
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        r2 = (xx - sx) ** 2 + (yy - sy) ** 2
        sigma = 0.18 * w
        halo = a * np.exp(-r2 / (2 * sigma**2))
        # a flare streak through the sun towards the frame centre
        ang = np.arctan2(h / 2 - sy, w / 2 - sx)
        dist = np.abs((xx - sx) * np.sin(ang) - (yy - sy) * np.cos(ang))
        halo += 0.25 * a * np.exp(-(dist**2) / (2 * 3.0**2)) * np.exp(-r2 / (2 * (0.6 * w) ** 2))
        img = img + halo[:, :, None]
    if im.defocus_px > 0.05:
        img = cv2.GaussianBlur(img, (0, 0), im.defocus_px)
    if im.motion_blur_px >= 1.5:
        img = cv2.filter2D(
            img, -1, _line_kernel(im.motion_blur_px, im.motion_angle_deg), borderType=cv2.BORDER_REFLECT_101
        )
    img = 255.0 * np.clip(img * im.gain / 255.0, 0, 1) ** im.gamma
    img = img + rng.normal(0.0, im.noise_sd, img.shape).astype(np.float32)
    out = np.clip(np.round(img), 0, 255).astype(np.uint8)
    if im.jpeg_quality is not None:
        ok, buf = cv2.imencode(".jpg", out, [cv2.IMWRITE_JPEG_QUALITY, int(im.jpeg_quality)])
        if ok:
            out = np.asarray(cv2.imdecode(buf, cv2.IMREAD_COLOR if out.ndim == 3 else cv2.IMREAD_GRAYSCALE))
    return out
