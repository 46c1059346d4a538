"""Seeded backgrounds of the synthetic scenes: skies, clouds, treelines, buildings, ground, low sun.

Every background is one of :data:`BACKGROUNDS` (a *family*: the evaluation trains on some families and holds
others out, :mod:`masc.vision.families`).

Sky
    A vertical gradient between a zenith colour :math:`c_z` and a horizon colour :math:`c_h`,
    :math:`c(y) = c_z + (c_h - c_z)\\,(y/y_h)^{\\gamma}`.
Clouds
    A soft threshold of fractal value noise :math:`n = \\sum_k 2^{-k} U_k(x, y)` (upsampled uniform noise,
    octaves ``k``): cloud opacity :math:`\\alpha = \\mathrm{clip}((n - n_q)/s, 0, 1)` with :math:`n_q` the
    ``1 - cover`` quantile, blended towards a shaded cloud grey.
Treeline
    A horizon profile of random crowns (a sum of Gaussian bumps) with textured dark green below.
Buildings (``urban``)
    A skyline of boxes of random width and height, facades of textured grey or brick with a grid of windows,
    some lit; a textured ground strip below.
Low sun (``dusk``)
    A warm gradient (orange horizon, violet-blue zenith), a sun disc with a glare halo
    :math:`g(r) = a\\,e^{-r^2 / 2\\sigma^2}`, thin bright clouds and dark hills (a smooth random profile).
Ground
    A textured band below the treeline.
"""

from __future__ import annotations

import cv2
import numpy as np

from masc.core.rng import Generator

BACKGROUNDS = ("outdoor", "sky", "treeline", "cloudy", "urban", "dusk")
"""Background families: ``outdoor`` (sky, clouds, treeline, ground), ``sky`` (sky and clouds), ``treeline``
(a high treeline), ``cloudy`` (overcast with a low treeline), ``urban`` (buildings), ``dusk`` (low sun, hills)."""


def value_noise(rng: Generator, h: int, w: int, octaves: int = 5, base: int = 4) -> np.ndarray:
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


def texture(rng: Generator, h: int, w: int, colour: np.ndarray, contrast: float) -> np.ndarray:
    """A textured surface of mean ``colour`` (BGR): coarse value noise plus fine blurred noise."""
    n = value_noise(rng, h, w, octaves=6, base=8) - 0.5
    fine = rng.normal(0.0, 0.5, (h, w)).astype(np.float32)
    fine = np.asarray(cv2.GaussianBlur(fine, (0, 0), 1.2))
    shade = 1.0 + contrast * (n + 0.6 * fine)
    return np.clip(colour[None, None, :] * shade[:, :, None], 0, 255).astype(np.float32)


def _gradient(h: int, w: int, zenith: np.ndarray, horizon: np.ndarray, gamma: float) -> np.ndarray:
    t = (np.arange(h, dtype=np.float32) / h) ** gamma
    img = zenith[None, None, :] + (horizon - zenith)[None, None, :] * t[:, None, None]
    return np.repeat(img, w, axis=1).astype(np.float32)


def _clouds(rng: Generator, img: np.ndarray, cover: float, grey: float, opacity: float) -> np.ndarray:
    h, w = img.shape[:2]
    n = value_noise(rng, h, w, octaves=6, base=3)
    thr = np.quantile(n, 1.0 - cover)
    alpha = np.clip((n - thr) / rng.uniform(0.05, 0.25), 0.0, 1.0)[:, :, None] * opacity
    shade = 1.0 - 0.25 * (value_noise(rng, h, w, octaves=4, base=6) - 0.5)[:, :, None]
    return np.asarray(img * (1 - alpha) + alpha * grey * shade, np.float32)


def _paste_below(img: np.ndarray, layer: np.ndarray, profile: np.ndarray, soft: float = 0.7) -> np.ndarray:
    """Put ``layer`` over ``img`` below the row ``profile[x]`` of every column (anti-aliased edge)."""
    h = img.shape[0]
    step = (np.arange(h, dtype=np.float32)[:, None] >= profile[None, :]).astype(np.float32)
    mask = np.asarray(cv2.GaussianBlur(step, (0, 0), soft))[:, :, None]
    return np.asarray(img * (1 - mask) + layer * mask, np.float32)


def _ground(rng: Generator, img: np.ndarray, g0: float) -> np.ndarray:
    h, w = img.shape[:2]
    if g0 >= h:
        return img
    ground_col = np.array([rng.uniform(40, 90), rng.uniform(90, 140), rng.uniform(90, 150)], np.float32)
    ground = texture(rng, h, w, ground_col, rng.uniform(0.3, 0.6))
    gy = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, axis=1)
    gmask = np.clip((gy - g0) / 4.0, 0, 1)[:, :, None]
    return np.asarray(img * (1 - gmask) + ground * gmask, np.float32)


def _treeline(rng: Generator, img: np.ndarray, y0: float) -> np.ndarray:
    h, w = img.shape[:2]
    xs = np.arange(w, dtype=np.float32)
    profile = np.full(w, y0, np.float32)
    for _ in range(int(rng.integers(w // 25, w // 8))):
        c, r, a = rng.uniform(0, w), rng.uniform(8, 40), rng.uniform(4, 0.07 * h)
        profile -= a * np.exp(-(((xs - c) / r) ** 2))
    profile += cv2.GaussianBlur(rng.normal(0, 1, (1, w)).astype(np.float32), (0, 0), 2.0)[0] * 3.0
    tree_col = np.array([rng.uniform(20, 60), rng.uniform(50, 100), rng.uniform(20, 60)], np.float32)
    trees = texture(rng, h, w, tree_col, rng.uniform(0.4, 0.9))
    img = _paste_below(img, trees, profile)
    return _ground(rng, img, y0 + rng.uniform(0.08, 0.2) * h)


def _buildings(rng: Generator, img: np.ndarray, y0: float) -> np.ndarray:
    """A skyline of textured boxes with window grids; the street level at ``y0`` plus a band of ground."""
    h, w = img.shape[:2]
    out = img.copy()
    x = -float(rng.uniform(0, 40))
    while x < w:
        bw = float(rng.uniform(0.06, 0.22) * w)
        top = float(y0 - rng.uniform(0.05, 0.45) * h)
        xa, xb, ya = int(max(x, 0)), int(min(x + bw, w)), int(max(top, 0))
        if xb > xa and int(h) > ya:
            brick = rng.random() < 0.35
            col = (
                np.array([rng.uniform(40, 80), rng.uniform(60, 100), rng.uniform(110, 170)], np.float32)
                if brick
                else np.full(3, rng.uniform(70, 200), np.float32) + rng.uniform(-10, 10, 3).astype(np.float32)
            )
            face = texture(rng, h - ya, xb - xa, col, rng.uniform(0.1, 0.35))
            # windows: a grid of darker (or lit) rectangles
            pw, ph = int(rng.integers(6, 16)), int(rng.integers(8, 18))
            ww, wh = max(2, int(pw * rng.uniform(0.4, 0.7))), max(2, int(ph * rng.uniform(0.4, 0.7)))
            dark = rng.uniform(0.35, 0.7)
            for wy in range(int(rng.integers(3, 8)), face.shape[0] - wh, ph):
                for wx in range(int(rng.integers(2, 6)), face.shape[1] - ww, pw):
                    lit = rng.random() < 0.1
                    face[wy : wy + wh, wx : wx + ww] *= 1.35 if lit else dark
            out[ya:, xa:xb] = np.clip(face, 0, 255)
        x += bw + float(rng.uniform(0, 0.05) * w)
    return _ground(rng, out, y0 + rng.uniform(0.02, 0.08) * h)


def _dusk(rng: Generator, h: int, w: int) -> np.ndarray:
    zenith = np.array([rng.uniform(110, 170), rng.uniform(60, 110), rng.uniform(60, 120)], np.float32)
    horizon = np.array([rng.uniform(60, 140), rng.uniform(140, 200), rng.uniform(210, 250)], np.float32)
    img = _gradient(h, w, zenith, horizon, float(rng.uniform(0.8, 1.6)))
    img = _clouds(rng, img, float(rng.uniform(0.05, 0.35)), float(rng.uniform(170, 235)), float(rng.uniform(0.3, 0.7)))
    sx, sy = rng.uniform(-0.2, 1.2) * w, rng.uniform(0.35, 0.8) * h
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    r2 = (xx - sx) ** 2 + (yy - sy) ** 2
    sigma = rng.uniform(0.08, 0.25) * w
    halo = rng.uniform(60, 140) * np.exp(-r2 / (2 * sigma**2)) + 255.0 * (r2 < rng.uniform(6, 18) ** 2)
    img = np.clip(img + (halo[:, :, None] * np.array([0.7, 0.9, 1.0], np.float32)), 0, 255)
    y0 = float(rng.uniform(0.7, 0.9) * h)
    xs = np.arange(w, dtype=np.float32)
    profile = y0 - rng.uniform(5, 0.1 * h) * np.sin(xs / rng.uniform(60, 200) + rng.uniform(0, 6))
    hill = texture(rng, h, w, np.full(3, rng.uniform(15, 45), np.float32), 0.3)
    return _paste_below(img, hill, profile, soft=1.0)


def make_background(rng: Generator, width: int = 640, height: int = 480, kind: str = "outdoor") -> np.ndarray:
    """A background scene of family ``kind`` (:data:`BACKGROUNDS`), float32 BGR (height, width, 3), 0..255."""
    if kind not in BACKGROUNDS:
        raise ValueError(f"background kind must be one of {BACKGROUNDS}, got {kind!r}")
    h, w = height, width
    if kind == "dusk":
        return np.clip(_dusk(rng, h, w), 0, 255).astype(np.float32)
    zenith = np.array([rng.uniform(150, 215), rng.uniform(100, 160), rng.uniform(40, 110)], np.float32)
    horizon = np.array([rng.uniform(200, 245), rng.uniform(190, 235), rng.uniform(170, 225)], np.float32)
    if kind == "cloudy":
        zenith = np.full(3, rng.uniform(150, 200), np.float32) + rng.uniform(-8, 8, 3).astype(np.float32)
        horizon = np.full(3, rng.uniform(190, 230), np.float32)
    img = _gradient(h, w, zenith, horizon, float(rng.uniform(0.6, 1.4)))
    cover = {
        "outdoor": (0.2, 0.6),
        "sky": (0.2, 0.7),
        "treeline": (0.1, 0.5),
        "cloudy": (0.7, 0.95),
        "urban": (0.1, 0.6),
    }[kind]
    img = _clouds(rng, img, float(rng.uniform(*cover)), float(rng.uniform(200, 250)), float(rng.uniform(0.5, 0.95)))
    if kind == "urban":
        img = _buildings(rng, img, float(rng.uniform(0.75, 0.92) * h))
    elif kind != "sky":
        lo, hi = {"outdoor": (0.62, 0.85), "treeline": (0.45, 0.65), "cloudy": (0.75, 0.92)}[kind]
        img = _treeline(rng, img, float(rng.uniform(lo, hi) * h))
    return np.clip(img, 0, 255).astype(np.float32)


def sky_limit(background: np.ndarray) -> int:
    """Row below which the scene is mostly not sky (crude: where the mean brightness drops), pixels."""
    grey = background.mean(axis=2).mean(axis=1)
    dark = np.nonzero(grey < 0.75 * float(np.median(grey[: max(len(grey) // 4, 1)])))[0]
    return int(dark[0]) if dark.size else background.shape[0]
