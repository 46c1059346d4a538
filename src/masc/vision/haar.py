"""Haar cascades: features, integral images, our own evaluator, and OpenCV's cascade XML.

A Haar feature is a weighted sum of up to three rectangle sums over a ``W x H`` window,

.. math::  f(x) = \\frac{\\sum_k w_k \\, S(r_k)}{\\sigma_A}, \\qquad
           S(r) = I(y_1, x_1) - I(y_0, x_1) - I(y_1, x_0) + I(y_0, x_0)

with :math:`I` the integral image (an extra zero row and column), and :math:`\\sigma_A = A\\,\\sigma`, where
:math:`A = (W-2)(H-2)` and :math:`\\sigma` the standard deviation over the inner rectangle ``(1, 1, W-2, H-2)``:
:math:`\\sigma_A = \\sqrt{A \\sum p^2 - (\\sum p)^2}`. This is what OpenCV's ``HaarEvaluator`` computes, in single
precision, and it rejects a window outright when :math:`A / \\sigma_A \\ge 0.1`, i.e. when :math:`\\sigma \\le 10`
grey levels. A stump ``(feature, t, l, r)`` votes ``l`` when :math:`f < t` and ``r`` otherwise; a stage passes a
window when the sum of its votes is at least the stage threshold; the cascade accepts a window that passes
every stage (Viola and Jones, CVPR 2001; Lienhart and Maydt, ICIP 2002, for the normalisation).

Feature kinds (weights chosen so that a flat window gives zero): edges ``x2``/``y2`` (whole -1, half +2),
lines ``x3``/``y3`` (whole -1, middle third +3), ``x2y2`` (whole -1, two diagonal quarters +2) and the
centre-surround ``c3`` (whole -1, centre ninth +9).

The XML is OpenCV's new cascade format (``stageType BOOST``, ``featureType HAAR``, ``internalNodes``
``0 -1 feature threshold``, ``leafValues l r``, ``rects`` ``x y w h weight``), readable by
``cv2.CascadeClassifier``.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from masc.core.errors import InputFileError
from masc.core.io import atomic_write_text

Rect = tuple[int, int, int, int, float]
"""One weighted rectangle ``(x, y, w, h, weight)`` of a Haar feature, in window pixels."""


@dataclass(frozen=True)
class HaarFeature:
    rects: tuple[Rect, ...]


@dataclass
class Stage:
    """A boosted stage of decision stumps."""

    threshold: float
    feature: np.ndarray  # (n,) int, index into Cascade.features
    split: np.ndarray  # (n,) float32 thresholds t
    left: np.ndarray  # (n,) float32 vote when f < t
    right: np.ndarray  # (n,) float32 vote when f >= t


@dataclass
class Cascade:
    width: int
    height: int
    features: list[HaarFeature] = field(default_factory=list)
    stages: list[Stage] = field(default_factory=list)

    @property
    def n_weak(self) -> int:
        return int(sum(len(s.feature) for s in self.stages))


# ----------------------------------------------------------------------------------------------------------
# features


def generate_features(width: int, height: int) -> list[HaarFeature]:
    """Every Haar feature of the six kinds that fits in the window (positions and sizes on the pixel grid)."""
    out: list[HaarFeature] = []
    kinds = {"x2": (2, 1), "y2": (1, 2), "x3": (3, 1), "y3": (1, 3), "x2y2": (2, 2), "c3": (3, 3)}
    for kind, (cx, cy) in kinds.items():
        for cw in range(1, width // cx + 1):
            for ch in range(1, height // cy + 1):
                fw, fh = cw * cx, ch * cy
                for x in range(0, width - fw + 1):
                    for y in range(0, height - fh + 1):
                        whole: Rect = (x, y, fw, fh, -1.0)
                        if kind == "x2":
                            rects: tuple[Rect, ...] = (whole, (x, y, cw, fh, 2.0))
                        elif kind == "y2":
                            rects = (whole, (x, y, fw, ch, 2.0))
                        elif kind == "x3":
                            rects = (whole, (x + cw, y, cw, fh, 3.0))
                        elif kind == "y3":
                            rects = (whole, (x, y + ch, fw, ch, 3.0))
                        elif kind == "x2y2":
                            rects = (whole, (x, y, cw, ch, 2.0), (x + cw, y + ch, cw, ch, 2.0))
                        else:
                            rects = (whole, (x + cw, y + ch, cw, ch, 9.0))
                        out.append(HaarFeature(rects))
    return out


def feature_matrix(features: list[HaarFeature], width: int, height: int) -> np.ndarray:
    """Linear map from a flattened patch integral image ((H+1)*(W+1),) to raw feature values; (n_ii, n_f)."""
    stride = width + 1
    m = np.zeros(((height + 1) * stride, len(features)), np.float32)
    for j, f in enumerate(features):
        for x, y, w, h, wt in f.rects:
            m[(y + h) * stride + x + w, j] += wt
            m[y * stride + x + w, j] -= wt
            m[(y + h) * stride + x, j] -= wt
            m[y * stride + x, j] += wt
    return m


def integrals(patches: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integral and squared integral images of patches (n, H, W) uint8 -> two (n, H+1, W+1) int64 arrays."""
    p = patches.astype(np.int64)
    n, h, w = p.shape
    ii = np.zeros((n, h + 1, w + 1), np.int64)
    sq = np.zeros((n, h + 1, w + 1), np.int64)
    ii[:, 1:, 1:] = p.cumsum(1).cumsum(2)
    sq[:, 1:, 1:] = (p * p).cumsum(1).cumsum(2)
    return ii, sq


def norm_factor(valsum: np.ndarray, valsqsum: np.ndarray, area: int) -> tuple[np.ndarray, np.ndarray]:
    """OpenCV's ``varianceNormFactor`` (float32) and whether the window is evaluated at all (sigma > 10)."""
    nf = float(area) * valsqsum.astype(np.float64) - valsum.astype(np.float64) ** 2
    pos = nf > 0
    vnf = np.ones(nf.shape, np.float32)
    vnf[pos] = (1.0 / np.sqrt(nf[pos])).astype(np.float32)
    valid = pos & (area * vnf.astype(np.float64) < 0.1)
    return vnf, valid


def patch_norm(patches: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``norm_factor`` of patches (n, H, W)."""
    ii, sq = integrals(patches)
    h, w = patches.shape[1:]

    def inner(a: np.ndarray) -> np.ndarray:
        return a[:, h - 1, w - 1] - a[:, 1, w - 1] - a[:, h - 1, 1] + a[:, 1, 1]

    return norm_factor(inner(ii), inner(sq), (w - 2) * (h - 2))


def training_values(patches: np.ndarray, fmat: np.ndarray) -> np.ndarray:
    """Normalised feature values of patches, fast path for training; (n_features, n) float32."""
    ii, _ = integrals(patches)
    flat = ii.reshape(len(patches), -1).astype(np.float32)
    vnf, _ = patch_norm(patches)
    return np.ascontiguousarray((flat @ fmat).T * vnf[None, :])


# ----------------------------------------------------------------------------------------------------------
# evaluation exactly as OpenCV does it (single precision), on windows of one integral image


def _eval_flat(
    cascade: Cascade, ii: np.ndarray, base: np.ndarray, stride: int, vnf: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Stages passed and last stage sum of windows with top-left flat offsets ``base`` into ``ii`` (flat)."""
    n = len(base)
    passed = np.zeros(n, np.int32)
    last = np.zeros(n, np.float64)
    alive = np.arange(n)
    cache: dict[int, np.ndarray] = {}
    for si, st in enumerate(cascade.stages):
        if alive.size == 0:
            break
        b = base[alive]
        tot = np.zeros(alive.size, np.float64)
        cache.clear()
        for fi, t, lv, rv in zip(st.feature, st.split, st.left, st.right, strict=True):
            val = cache.get(int(fi))
            if val is None:
                val = np.zeros(alive.size, np.float32)
                for k, (x, y, w, h, wt) in enumerate(cascade.features[int(fi)].rects):
                    if wt == 0.0:
                        continue
                    s = (
                        ii[b + ((y + h) * stride + x + w)]
                        - ii[b + (y * stride + x + w)]
                        - ii[b + ((y + h) * stride + x)]
                        + ii[b + (y * stride + x)]
                    )
                    term = np.float32(wt) * s.astype(np.float32)
                    val = term if k == 0 else (val + term).astype(np.float32)
                val = (val * vnf[alive]).astype(np.float32)
                cache[int(fi)] = val
            tot += np.where(val < np.float32(t), np.float64(lv), np.float64(rv))
        ok = tot >= np.float64(np.float32(st.threshold))
        last[alive] = tot
        passed[alive[ok]] = si + 1
        alive = alive[ok]
    return passed, last


def evaluate_patches(cascade: Cascade, patches: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Evaluate the cascade on patches (n, H, W) uint8 of the window size.

    Returns
    -------
    accepted : (n,) bool, as ``cv2.CascadeClassifier`` would decide at scale 1
    stages_passed : (n,) int
    last_sum : (n,) float, vote sum of the last stage evaluated
    """
    n, h, w = patches.shape
    if (w, h) != (cascade.width, cascade.height):
        raise ValueError(f"patches are {w}x{h}, the cascade's window is {cascade.width}x{cascade.height}")
    ii, _ = integrals(patches)
    vnf, valid = patch_norm(patches)
    stride = w + 1
    flat = ii.reshape(-1)
    base = np.arange(n, dtype=np.int64) * (h + 1) * stride
    passed, last = _eval_flat(cascade, flat, base, stride, vnf)
    passed[~valid] = 0
    return (passed == len(cascade.stages)) & valid, passed, last


def scan_image(
    cascade: Cascade,
    gray: np.ndarray,
    scale: float = 1.0,
    step: int = 2,
    max_windows: int | None = None,
    rng: np.random.Generator | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """All windows of one pyramid level accepted by the cascade.

    The level is ``gray`` resized by ``1/scale`` (bilinear, as OpenCV's detector does). Returns the window
    top-left corners in level pixels (k, 2), the windows' patches (k, H, W) uint8 and their last stage sums.
    """
    hh, ww = gray.shape
    sz = (int(round(ww / scale)), int(round(hh / scale)))
    level = gray if scale == 1.0 else cv2.resize(gray, sz, interpolation=cv2.INTER_LINEAR)
    H, W = cascade.height, cascade.width
    lh, lw = level.shape
    if lh < H or lw < W:
        return np.zeros((0, 2), int), np.zeros((0, H, W), np.uint8), np.zeros(0)
    ii = cv2.integral(level, sdepth=cv2.CV_64F).astype(np.int64)
    sq = cv2.integral2(level, sdepth=cv2.CV_64F, sqdepth=cv2.CV_64F)[1].astype(np.int64)
    stride = lw + 1
    ys, xs = np.mgrid[0 : lh - H + 1 : step, 0 : lw - W + 1 : step]
    xs, ys = xs.ravel(), ys.ravel()
    if max_windows is not None and rng is not None and xs.size > max_windows:
        sub = np.sort(rng.choice(xs.size, max_windows, replace=False))
        xs, ys = xs[sub], ys[sub]
    base = ys.astype(np.int64) * stride + xs

    def inner(a: np.ndarray) -> np.ndarray:
        f = a.reshape(-1)
        return (
            f[base + (H - 1) * stride + W - 1]
            - f[base + stride + W - 1]
            - f[base + (H - 1) * stride + 1]
            + f[base + stride + 1]
        )

    vnf, valid = norm_factor(inner(ii), inner(sq), (W - 2) * (H - 2))
    keep = np.nonzero(valid)[0]
    passed, last = _eval_flat(cascade, ii.reshape(-1), base[keep], stride, vnf[keep])
    ok = keep[passed == len(cascade.stages)]
    corners = np.stack([xs[ok], ys[ok]], 1)
    patches = np.stack([level[y : y + H, x : x + W] for x, y in corners]) if ok.size else np.zeros((0, H, W), np.uint8)
    return corners, patches, last[passed == len(cascade.stages)]


def pyramid_scales(
    size: tuple[int, int], window: tuple[int, int], scale_factor: float, min_size: int, max_size: int
) -> list[float]:
    """The scales OpenCV's ``detectMultiScale`` visits for an image of ``size`` = (w, h)."""
    out = []
    f = 1.0
    while True:
        ws = (round(window[0] * f), round(window[1] * f))
        if ws[0] > min(max_size, size[0]) or ws[1] > min(max_size, size[1]):
            break
        if ws[0] >= min_size and ws[1] >= min_size:
            out.append(f)
        f *= scale_factor
    return out


# ----------------------------------------------------------------------------------------------------------
# OpenCV XML


def _g(x: float) -> str:
    return f"{float(np.float32(x)):.9g}"


def cascade_to_xml(cascade: Cascade, params: dict[str, float] | None = None) -> str:
    """OpenCV cascade XML text of a stump cascade."""
    p = {"minHitRate": 0.995, "maxFalseAlarm": 0.5, "maxWeakCount": 100, **(params or {})}
    used = sorted({int(f) for s in cascade.stages for f in s.feature})
    remap = {f: i for i, f in enumerate(used)}
    lines = [
        '<?xml version="1.0"?>',
        "<opencv_storage>",
        '<cascade type_id="opencv-cascade-classifier">',
        "  <stageType>BOOST</stageType>",
        "  <featureType>HAAR</featureType>",
        f"  <height>{cascade.height}</height>",
        f"  <width>{cascade.width}</width>",
        "  <stageParams>",
        "    <boostType>GAB</boostType>",
        f"    <minHitRate>{p['minHitRate']}</minHitRate>",
        f"    <maxFalseAlarm>{p['maxFalseAlarm']}</maxFalseAlarm>",
        "    <weightTrimRate>0.95</weightTrimRate>",
        "    <maxDepth>1</maxDepth>",
        f"    <maxWeakCount>{int(p['maxWeakCount'])}</maxWeakCount></stageParams>",
        "  <featureParams>",
        "    <maxCatCount>0</maxCatCount>",
        "    <featSize>1</featSize>",
        "    <mode>ALL</mode></featureParams>",
        f"  <stageNum>{len(cascade.stages)}</stageNum>",
        "  <stages>",
    ]
    for i, st in enumerate(cascade.stages):
        lines += [
            f"    <!-- stage {i} -->",
            "    <_>",
            f"      <maxWeakCount>{len(st.feature)}</maxWeakCount>",
            f"      <stageThreshold>{_g(st.threshold)}</stageThreshold>",
            "      <weakClassifiers>",
        ]
        for fi, t, lv, rv in zip(st.feature, st.split, st.left, st.right, strict=True):
            lines += [
                "        <_>",
                f"          <internalNodes>0 -1 {remap[int(fi)]} {_g(t)}</internalNodes>",
                f"          <leafValues>{_g(lv)} {_g(rv)}</leafValues></_>",
            ]
        lines += ["      </weakClassifiers></_>"]
    lines += ["  </stages>", "  <features>"]
    for f in used:
        rects = "".join(f"<_>{x} {y} {w} {h} {wt:.1f}</_>" for x, y, w, h, wt in cascade.features[f].rects)
        lines.append(f"    <_><rects>{rects}</rects><tilted>0</tilted></_>")
    lines += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    return "\n".join(lines)


def write_cascade(cascade: Cascade, path: str | Path, params: dict[str, float] | None = None) -> Path:
    return atomic_write_text(path, cascade_to_xml(cascade, params))


def read_cascade(path: str | Path) -> Cascade:
    """Read a stump cascade in OpenCV's new XML format (``stageType BOOST``, ``featureType HAAR``)."""
    p = Path(path)
    if not p.is_file():
        raise InputFileError(f"{p}: classifier file not found")
    try:
        root = ET.parse(p).getroot()
    except ET.ParseError as err:
        raise InputFileError(f"{p}: not a valid XML file ({err})") from None
    node = root.find("cascade")
    if node is None or (node.findtext("featureType") or "").strip() != "HAAR":
        raise InputFileError(f"{p}: not an OpenCV HAAR cascade in the new format")
    width, height = int(node.findtext("width") or 0), int(node.findtext("height") or 0)
    feats = []
    for fnode in node.findall("features/_"):
        rects = []
        for r in fnode.findall("rects/_"):
            v = (r.text or "").split()
            rects.append((int(v[0]), int(v[1]), int(v[2]), int(v[3]), float(v[4])))
        feats.append(HaarFeature(tuple(rects)))
    stages = []
    for snode in node.findall("stages/_"):
        fi, sp, lv, rv = [], [], [], []
        for wnode in snode.findall("weakClassifiers/_"):
            nodes = (wnode.findtext("internalNodes") or "").split()
            leaves = (wnode.findtext("leafValues") or "").split()
            if len(nodes) != 4 or len(leaves) != 2:
                raise InputFileError(f"{p}: only stump cascades (maxDepth 1) can be evaluated by masc")
            fi.append(int(nodes[2]))
            sp.append(float(nodes[3]))
            lv.append(float(leaves[0]))
            rv.append(float(leaves[1]))
        stages.append(
            Stage(
                float(snode.findtext("stageThreshold") or 0.0),
                np.array(fi, int),
                np.array(sp, np.float32),
                np.array(lv, np.float32),
                np.array(rv, np.float32),
            )
        )
    return Cascade(width, height, feats, stages)


MAX_CASCADE_BYTES = 64 * 1024 * 1024
"""Largest cascade XML we read (OpenCV's shipped cascades are under 2 MB)."""


def _numbers(text: str | None, where: str, count: int | None = None, ints: int = 0) -> list[float]:
    """The whitespace-separated numbers of a node (the first ``ints`` of them integers), or a ValueError."""
    parts = (text or "").split()
    if count is not None and len(parts) != count:
        raise ValueError(f"{where}: expected {count} numbers, got {len(parts)} ({' '.join(parts[:6])!r})")
    out: list[float] = []
    for k, v in enumerate(parts):
        try:
            x = float(int(v)) if k < ints else float(v)
        except ValueError:
            raise ValueError(f"{where}: {v!r} is not {'an integer' if k < ints else 'a number'}") from None
        if not np.isfinite(x):
            raise ValueError(f"{where}: {v!r} is not a finite number")
        out.append(x)
    return out


def _check_new_format(node: ET.Element) -> None:
    stage_type = (node.findtext("stageType") or "").strip()
    feature_type = (node.findtext("featureType") or "").strip()
    if stage_type != "BOOST":
        raise ValueError(f"cascade/stageType must be BOOST, got {stage_type!r}")
    if feature_type not in ("HAAR", "LBP", "HOG"):
        raise ValueError(f"cascade/featureType must be HAAR, LBP or HOG, got {feature_type!r}")
    width = int(_numbers(node.findtext("width"), "cascade/width", 1, 1)[0])
    height = int(_numbers(node.findtext("height"), "cascade/height", 1, 1)[0])
    if not (1 <= width <= 1024 and 1 <= height <= 1024):
        raise ValueError(f"cascade: window {width}x{height} must be 1-1024 pixels a side")
    stages = node.findall("stages/_")
    n_stages = int(_numbers(node.findtext("stageNum"), "cascade/stageNum", 1, 1)[0])
    if n_stages != len(stages) or not stages:
        raise ValueError(f"cascade/stageNum says {n_stages} stages, the file holds {len(stages)}")
    features = node.findall("features/_")
    if not features:
        raise ValueError("cascade/features: no features")
    for s, snode in enumerate(stages):
        where = f"stage {s}"
        weak = snode.findall("weakClassifiers/_")
        n_weak = int(_numbers(snode.findtext("maxWeakCount"), f"{where}/maxWeakCount", 1, 1)[0])
        if n_weak != len(weak) or not weak:
            raise ValueError(f"{where}: maxWeakCount says {n_weak} weak classifiers, the file holds {len(weak)}")
        _numbers(snode.findtext("stageThreshold"), f"{where}/stageThreshold", 1)
        for k, wnode in enumerate(weak):
            w = f"{where}, weak classifier {k}"
            nodes = _numbers(wnode.findtext("internalNodes"), f"{w}/internalNodes")
            if not nodes or (feature_type == "HAAR" and len(nodes) % 4):
                raise ValueError(f"{w}/internalNodes: expected 4 numbers per node, got {len(nodes)}")
            step = 4 if feature_type == "HAAR" else len(nodes)
            for j in range(2, len(nodes), step):
                if not (nodes[j].is_integer() and 0 <= nodes[j] < len(features)):
                    raise ValueError(f"{w}: feature index {nodes[j]:g} is outside 0..{len(features) - 1}")
            leaves = _numbers(wnode.findtext("leafValues"), f"{w}/leafValues")
            if feature_type == "HAAR" and len(leaves) != len(nodes) // 4 + 1:
                raise ValueError(f"{w}/leafValues: expected {len(nodes) // 4 + 1} values, got {len(leaves)}")
    if feature_type != "HAAR":
        return
    for f, fnode in enumerate(features):
        rects = fnode.findall("rects/_")
        if not 1 <= len(rects) <= 3:
            raise ValueError(f"feature {f}: a Haar feature has 1-3 rectangles, got {len(rects)}")
        for r in rects:
            rx, ry, rw, rh, _wt = _numbers(r.text, f"feature {f}/rects", 5, 4)
            if rx < 0 or ry < 0 or rw <= 0 or rh <= 0 or rx + rw > width or ry + rh > height:
                raise ValueError(f"feature {f}: rectangle {r.text!r} is not inside the {width}x{height} window")


def check_cascade_xml(path: str | Path) -> None:
    """Raise :class:`InputFileError` saying what is wrong with a cascade XML (size, syntax, structure), before
    OpenCV reads it: OpenCV's own message for a malformed file is only "returned a result with an exception
    set". Both formats are recognised: the new one (``<cascade>``, checked node by node) and the old one
    (``type_id="opencv-haar-classifier"``, checked for its size and stages)."""
    p = Path(path)
    if not p.is_file():
        raise InputFileError(f"{p}: classifier file not found")
    size = p.stat().st_size
    if size > MAX_CASCADE_BYTES:
        raise InputFileError(f"{p}: {size} bytes, larger than the {MAX_CASCADE_BYTES} bytes a cascade may have")
    head = p.read_bytes()
    if b"<!ENTITY" in head or b"<!DOCTYPE" in head:
        raise InputFileError(f"{p}: cascade XML may not declare a DOCTYPE or entities")
    try:
        root = ET.fromstring(head)
    except ET.ParseError as err:
        raise InputFileError(f"{p}: not a valid XML file ({err})") from None
    if root.tag != "opencv_storage":
        raise InputFileError(f"{p}: the root element is <{root.tag}>, an OpenCV cascade has <opencv_storage>")
    node = root.find("cascade")
    try:
        for el in root.iter():
            stray = [t.strip() for t in [el.text if len(el) else None, *(c.tail for c in el)] if t and t.strip()]
            if stray:
                raise ValueError(f"stray text {stray[0][:40]!r} inside <{el.tag}> (between its child elements)")
        if node is not None:
            _check_new_format(node)
            return
        old = next((c for c in root if c.get("type_id") == "opencv-haar-classifier"), None)
        if old is None:
            raise ValueError('holds neither a <cascade> nor an old-format "opencv-haar-classifier" node')
        _numbers(old.findtext("size"), f"{old.tag}/size", 2, 2)
        if not old.findall("stages/_"):
            raise ValueError(f"{old.tag}/stages: no stages")
    except ValueError as err:
        raise InputFileError(f"{p}: malformed cascade: {err}") from None
