"""A numpy Viola-Jones trainer: Gentle AdaBoost stumps on Haar features, a cascade of stages, hard negatives.

Each stage ``s`` is trained on the positives and negatives that pass stages ``0..s-1``. Gentle AdaBoost
(Friedman, Hastie and Tibshirani, Ann. Stat. 2000) fits, in round ``m``, the weighted least-squares stump

.. math::  f_m(x) = a\\,[h_j(x) < t] + b\\,[h_j(x) \\ge t], \\quad a = \\frac{\\sum_{h<t} w y}{\\sum_{h<t} w},
           \\; b = \\frac{\\sum_{h \\ge t} w y}{\\sum_{h \\ge t} w}

over every feature ``j`` and split ``t`` (the gain :math:`S_L^2/W_L + S_R^2/W_R` is maximised over the sorted
feature values), then updates :math:`F \\leftarrow F + f_m`, :math:`w_i \\leftarrow w_i e^{-y_i f_m(x_i)}`.
Labels ``y`` are +1 (drone) and -1. The stage threshold :math:`\\theta` is set so that a fraction
``min_hit_rate`` of the positives has :math:`F \\ge \\theta`; rounds stop when the false-alarm rate of the
negatives at :math:`\\theta` is at most ``max_false_alarm`` (Viola and Jones, CVPR 2001).

Cascade shape. A window that reaches stage ``k`` costs OpenCV every stump of that stage, so a window costs
:math:`\\sum_k n_k \\prod_{j<k} f_j` stumps (``n_k`` stumps and false-alarm rate ``f_k`` of stage ``k``;
:func:`expected_stumps`). The shipped presets start with one-stump *rejector* stages
(:func:`rejector_stage`): the one feature and one-sided threshold that reject the most negatives while keeping
``stage_hit_rate`` of the positives; boosting cannot build a stage this small (a stump's two votes leave no
threshold with a high hit rate that rejects anything), and a window rejected by one costs one feature. After
them come boosted stages whose size limits grow (``stage_max_weak``). Per-stage limits (``stage_max_weak``,
``stage_false_alarm``, ``stage_hit_rate``, ``stage_features``) fall back to ``max_weak``, ``max_false_alarm``,
``min_hit_rate`` and ``n_features`` beyond their length (:meth:`Preset.limits`).

Negatives for stage ``s`` are windows that the current cascade accepts (bootstrapping), mined from synthetic
frames: frames without drones, and frames with drones where only windows with IoU < ``neg_iou`` (0.5) to every
drone count (so windows much larger than a small drone, or half on it, are learnt as negatives; with 0.3 the
windows of 1.4-1.8 times a drone's size are neither positives nor negatives, the cascade accepts them and the
grouped boxes come out about 1.4 times too large). Positives are drones rendered on random backgrounds,
cropped to their square box with small jitter and brought to 16x16 by the same bilinear resize as the
detector's image pyramid.

Symbols -> names: :math:`h_j` ``values[j]``, :math:`w` ``w``, :math:`F` ``score``, :math:`\\theta`
``Stage.threshold``, ``t`` ``Stage.split``, ``a, b`` ``Stage.left, Stage.right``.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from scipy import sparse

from masc.core.rng import Generator, make_rng, streams
from masc.vision import imaging, synth
from masc.vision.families import OUTDOOR, SKY
from masc.vision.haar import (
    Cascade,
    HaarFeature,
    Stage,
    evaluate_patches,
    feature_matrix,
    generate_features,
    patch_norm,
    pyramid_scales,
    scan_image,
    training_values,
    write_cascade,
)


@dataclass(frozen=True)
class Preset:
    """What and how to train; every classifier is reproducible from its preset (and seed)."""

    name: str
    n_pos: int
    n_neg: int
    backgrounds: tuple[str, ...] = OUTDOOR.train_backgrounds
    airframes: tuple[str, ...] = OUTDOOR.train_airframes
    conditions: str = "training"
    n_stages: int = 20
    min_hit_rate: float = 0.997
    max_false_alarm: float = 0.45
    max_weak: int = 80
    stage_max_weak: tuple[int, ...] = ()
    stage_false_alarm: tuple[float, ...] = ()
    stage_hit_rate: tuple[float, ...] = ()
    stage_features: tuple[int, ...] = ()
    n_features: int = 2000
    pos_size_px: tuple[float, float] = (16.0, 100.0)
    jitter: float = 0.04
    hard_fraction: float = 0.6
    neg_iou: float = 0.5
    mine_scale_factor: float = 1.15
    mining_backgrounds: int = 60
    seed: int = 1
    window: int = 16
    description: str = ""

    def limits(self, s: int) -> tuple[int, float, float, int]:
        """Stage ``s``'s (max stumps, false-alarm target, hit-rate target, candidate features): the per-stage
        tuples where they reach stage ``s``, else ``max_weak``, ``max_false_alarm``, ``min_hit_rate``,
        ``n_features``."""

        def pick(seq: tuple[Any, ...], default: Any) -> Any:
            return seq[s] if s < len(seq) else default

        return (
            int(pick(self.stage_max_weak, self.max_weak)),
            float(pick(self.stage_false_alarm, self.max_false_alarm)),
            float(pick(self.stage_hit_rate, self.min_hit_rate)),
            int(pick(self.stage_features, self.n_features)),
        )


def training_conditions(name: str) -> imaging.Conditions:
    """The randomised conditions a preset trains under: ``training`` (:data:`masc.vision.imaging.TRAINING`)
    or one of :data:`masc.vision.imaging.CONDITION_SETS`."""
    if name == "training":
        return imaging.TRAINING
    if name not in imaging.CONDITION_SETS:
        raise KeyError(f"unknown conditions {name!r} (training or one of {sorted(imaging.CONDITION_SETS)})")
    return imaging.CONDITION_SETS[name]


REJECTORS = 12
"""One-stump stages at the head of the shipped cascades (hit rate 0.9975 each), then boosted stages that grow."""
SHAPE: dict[str, Any] = {
    "stage_max_weak": (1,) * REJECTORS + (10, 16, 24, 32, 40, 48, 64),
    "stage_hit_rate": (0.9975,) * REJECTORS,
    "stage_features": (8000,) * REJECTORS,
    "mining_backgrounds": 120,
}

PRESETS: dict[str, Preset] = {
    "outdoor": Preset(
        "outdoor",
        3000,
        11000,
        n_stages=REJECTORS + 22,
        seed=11,
        **SHAPE,
        description=(
            "Quadrotor detection in outdoor environments (sky, clouds, treelines), 3000 positives and 11000 "
            "negatives per stage (seed classifier: outdoor_PGR_3000_11000)"
        ),
    ),
    "outdoor-small": Preset(
        "outdoor-small",
        1600,
        6000,
        n_stages=REJECTORS + 18,
        seed=12,
        **SHAPE,
        description=(
            "Quadrotor detection in outdoor environments, 1600 positives and 6000 negatives per stage "
            "(seed classifier: outdoor_PGR_1600_6000)"
        ),
    ),
    "sky": Preset(
        "sky",
        3000,
        7000,
        backgrounds=SKY.train_backgrounds,
        airframes=SKY.train_airframes,
        n_stages=REJECTORS + 16,
        seed=13,
        **SHAPE,
        description=(
            "Quadrotor detection against sky backgrounds, 3000 positives and 7000 negatives per stage "
            "(seed classifier: sky_PGR_300_7000_12)"
        ),
    ),
    "tiny": Preset(
        "tiny",
        300,
        600,
        n_stages=3,
        max_weak=12,
        n_features=400,
        seed=5,
        mining_backgrounds=4,
        description="A tiny cascade for tests",
    ),
}

FILE_NAMES = {
    "outdoor": "masc_quadrotor_outdoor_3000_11000.xml",
    "outdoor-small": "masc_quadrotor_outdoor_1600_6000.xml",
    "sky": "masc_quadrotor_sky_3000_7000.xml",
}


@dataclass
class TrainReport:
    preset: dict[str, Any]
    stages: list[dict[str, Any]] = field(default_factory=list)
    n_weak: int = 0
    train_time_s: float = 0.0
    final_false_alarm: float = 1.0
    final_hit_rate: float = 1.0
    expected_stumps: float = 0.0
    stopped: str = ""


# ----------------------------------------------------------------------------------------------------------
# samples


def to_gray(img: np.ndarray) -> np.ndarray:
    return img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)


def window_patch(gray: np.ndarray, box: synth.Box, win: int) -> np.ndarray | None:
    """The ``win x win`` patch the detector would see for a square box: bilinear resize of the image by
    ``win / side`` (as the pyramid does) and a crop at the scaled corner."""
    x, y, s, _ = box
    scale = s / win
    pad = int(np.ceil(2 * scale)) + 2
    x0, y0 = int(np.floor(x)) - pad, int(np.floor(y)) - pad
    x1, y1 = int(np.ceil(x + s)) + pad, int(np.ceil(y + s)) + pad
    h, w = gray.shape
    if x0 < 0 or y0 < 0 or x1 > w or y1 > h:
        return None
    crop = gray[y0:y1, x0:x1]
    cw, ch = round(crop.shape[1] / scale), round(crop.shape[0] / scale)
    small = cv2.resize(crop, (cw, ch), interpolation=cv2.INTER_LINEAR)
    px, py = int(round((x - x0) / scale)), int(round((y - y0) / scale))
    patch = small[py : py + win, px : px + win]
    return patch if patch.shape == (win, win) else None


def make_positives(preset: Preset, n: int, rng: Generator) -> np.ndarray:
    """``n`` positive patches (n, win, win) uint8 of drones of the preset's airframes on random backgrounds of
    its families, imaged under its randomised conditions (camera roll, glare, blur, noise, JPEG, occlusion)."""
    win = preset.window
    cond = training_conditions(preset.conditions)
    bgs = [synth.make_background(rng, 320, 240, str(rng.choice(preset.backgrounds))) for _ in range(24)]
    out: list[np.ndarray] = []
    while len(out) < n:
        bg = bgs[int(rng.integers(len(bgs)))]
        s = float(np.exp(rng.uniform(np.log(preset.pos_size_px[0]), np.log(preset.pos_size_px[1]))))
        c = int(np.ceil(s * 1.6)) + 8
        sy = min(synth.sky_limit(bg) + 10, bg.shape[0])
        if bg.shape[1] <= c:
            continue
        x0 = int(rng.integers(0, bg.shape[1] - c))
        y0 = int(rng.integers(0, max(sy - c, 1))) if sy > c else int(rng.integers(0, max(bg.shape[0] - c, 1)))
        tile = bg[y0 : y0 + c, x0 : x0 + c]
        if tile.shape[:2] != (c, c):
            continue
        if rng.random() < 0.5:
            tile = tile[:, ::-1]
        im = imaging.sample(cond, rng, c, c)
        tile = imaging.roll_scene(np.ascontiguousarray(tile), im.roll_deg)
        pose = synth.random_pose(rng, c / 2, c / 2, s, preset.airframes, cond, im.roll_deg)
        img = synth.render_frame(tile, [pose], rng, cond, im)
        j = preset.jitter * s
        side = s * float(np.exp(rng.uniform(-preset.jitter, preset.jitter)))
        box = (c / 2 - side / 2 + rng.uniform(-j, j), c / 2 - side / 2 + rng.uniform(-j, j), side, side)
        p = window_patch(to_gray(img), box, win)
        if p is not None:
            out.append(p)
    return np.stack(out)


class MiningFrames:
    """Frames to mine negatives from: backgrounds are drawn once and reused (flipped, with new drones, blur and
    noise), since drawing a background costs more than scanning it."""

    def __init__(self, preset: Preset, rng: Generator, n_backgrounds: int = 60) -> None:
        self.preset, self.rng = preset, rng
        self.conditions = training_conditions(preset.conditions)
        self.bgs = [
            synth.make_background(rng, 640, 480, str(rng.choice(preset.backgrounds))) for _ in range(n_backgrounds)
        ]

    def next(self) -> tuple[np.ndarray, list[synth.Box]]:
        rng = self.rng
        bg = self.bgs[int(rng.integers(len(self.bgs)))]
        if rng.random() < 0.5:
            bg = bg[:, ::-1]
        h, w = bg.shape[:2]
        im = imaging.sample(self.conditions, rng, w, h)
        bg = imaging.roll_scene(np.ascontiguousarray(bg), im.roll_deg)
        boxes: list[synth.Box] = []
        poses = []
        if rng.random() < self.preset.hard_fraction:
            y_max = synth.sky_limit(bg) + 10 if abs(im.roll_deg) <= 5 else h
            for _ in range(int(rng.integers(1, 4))):
                s = float(np.exp(rng.uniform(np.log(12.0), np.log(140.0))))
                cx = rng.uniform(s / 2 + 2, w - s / 2 - 2)
                cy = rng.uniform(s / 2 + 2, max(s / 2 + 3, min(y_max, h) - s / 2 - 2))
                pose = synth.random_pose(rng, cx, cy, s, self.preset.airframes, self.conditions, im.roll_deg)
                poses.append(pose)
                boxes.append(pose.box())
        img = synth.render_frame(bg, poses, rng, self.conditions, im)
        return to_gray(img), boxes


def _level_patch(level: np.ndarray, x: int, y: int, win: int) -> np.ndarray | None:
    p = level[y : y + win, x : x + win]
    return p if p.shape == (win, win) else None


def _ious(corners: np.ndarray, side: float, box: synth.Box) -> np.ndarray:
    x0, y0 = corners[:, 0], corners[:, 1]
    ix = np.clip(np.minimum(x0 + side, box[0] + box[2]) - np.maximum(x0, box[0]), 0, None)
    iy = np.clip(np.minimum(y0 + side, box[1] + box[3]) - np.maximum(y0, box[1]), 0, None)
    inter = ix * iy
    return np.asarray(inter / (side * side + box[2] * box[3] - inter))


def mine_negatives(
    cascade: Cascade,
    preset: Preset,
    n: int,
    frames: MiningFrames,
    rate_hint: float = 1.0,
    max_frames: int = 500,
    min_frames: int = 30,
) -> tuple[np.ndarray, float]:
    """Up to ``n`` windows accepted by ``cascade`` with IoU < ``neg_iou`` to every drone; and the acceptance rate.

    Early stages evaluate a random subset of windows per pyramid level with our evaluator (``rate_hint``, the
    expected acceptance rate, sets how many, so that negatives come from at least ``min_frames`` frames);
    once the cascade is selective, frames are scanned whole by ``cv2.CascadeClassifier`` (raw windows,
    no grouping) and each window found is re-checked by our evaluator on the same pyramid level.
    """
    win = preset.window
    got: list[np.ndarray] = []
    count, scanned = 0, 0
    use_cv = rate_hint < 0.02 and cascade.stages
    cc = None
    if use_cv:
        with tempfile.TemporaryDirectory() as tmp:
            xml = Path(tmp) / "c.xml"
            write_cascade(cascade, xml)
            cc = cv2.CascadeClassifier(str(xml))
    for _ in range(max_frames):
        gray, boxes = frames.next()
        scales = pyramid_scales((gray.shape[1], gray.shape[0]), (win, win), preset.mine_scale_factor, win, 220)
        if cc is not None:
            rects = np.asarray(cc.detectMultiScale(gray, preset.mine_scale_factor, 0, 0, (win, win), (220, 220)))
            rects = rects.reshape(-1, 4)
            rects = rects[np.lexsort((rects[:, 0], rects[:, 1], rects[:, 2]))]  # OpenCV's order varies with threads
            widths = {round(win * sc): sc for sc in scales}
            cand: list[np.ndarray] = []
            levels: dict[float, np.ndarray] = {}
            for x, y, w, _h in rects:
                sc = widths.get(int(w))
                if sc is None or any(synth.iou((x, y, w, w), b) >= preset.neg_iou for b in boxes):
                    continue
                if sc not in levels:
                    size = (round(gray.shape[1] / sc), round(gray.shape[0] / sc))
                    levels[sc] = gray if sc == 1.0 else cv2.resize(gray, size, interpolation=cv2.INTER_LINEAR)
                p = _level_patch(levels[sc], int(round(x / sc)), int(round(y / sc)), win)
                if p is not None:
                    cand.append(p)
            for sc in scales:
                lh, lw = round(gray.shape[0] / sc) - win + 1, round(gray.shape[1] / sc) - win + 1
                step = 2 if sc <= 2 else 1
                scanned += ((lh + step - 1) // step) * ((lw + step - 1) // step)
            if cand:
                arr = np.stack(cand)
                acc, _, _ = evaluate_patches(cascade, arr)
                got.append(arr[acc])
                count += int(acc.sum())
        else:
            cap = int(np.ceil(n / (min_frames * len(scales)) / max(rate_hint, 1e-9)))
            for scale in scales:
                step = 2 if scale <= 2 else 1
                corners, patches, _ = scan_image(cascade, gray, scale, step, max_windows=cap, rng=frames.rng)
                lh = round(gray.shape[0] / scale) - win + 1
                lw = round(gray.shape[1] / scale) - win + 1
                scanned += min(((lh + step - 1) // step) * ((lw + step - 1) // step), cap)
                if not len(corners):
                    continue
                keep = np.ones(len(corners), bool)
                for b in boxes:
                    keep &= _ious(corners * scale, win * scale, b) < preset.neg_iou
                got.append(patches[keep])
                count += int(keep.sum())
        if count >= n:
            break
    allp = np.concatenate(got) if got else np.zeros((0, win, win), np.uint8)
    if len(allp) > n:
        allp = allp[np.sort(frames.rng.choice(len(allp), n, replace=False))]
    rate = float(count) / max(scanned, 1)
    return allp, rate


# ----------------------------------------------------------------------------------------------------------
# boosting


class StumpFitter:
    """Finds Gentle AdaBoost stumps fast: each feature's samples are cut into ``bins`` equal-count groups of its
    sorted values, and the weighted sums per group come from one sparse matrix-vector product per round."""

    def __init__(self, values: np.ndarray, bins: int = 128) -> None:
        nf, n = values.shape
        order = np.argsort(values, axis=1, kind="stable").astype(np.int32)
        sv = np.take_along_axis(values, order, axis=1)
        cuts = np.unique(np.linspace(0, n, bins + 1).round().astype(np.int64))
        inner = cuts[1:-1]
        self.lo = sv[:, inner - 1]
        self.hi = sv[:, inner]
        self.ok = self.hi > self.lo
        del sv
        nb = len(cuts) - 1
        indptr = (np.arange(nf, dtype=np.int64)[:, None] * n + cuts[None, :-1]).ravel()
        indptr = np.append(indptr, nf * n)
        self.m = sparse.csr_matrix((np.ones(nf * n, np.float32), order.ravel(), indptr), shape=(nf * nb, n))
        self.nf, self.nb = nf, nb

    def fit(self, w: np.ndarray, y: np.ndarray) -> tuple[int, float]:
        """Best (feature row, split threshold) for weights ``w`` and labels ``y``."""
        x = np.stack([w, w * y], 1).astype(np.float32)
        hist = (self.m @ x).reshape(self.nf, self.nb, 2).astype(np.float64)
        cum = np.cumsum(hist, axis=1)[:, :-1, :]
        wl, sl = cum[..., 0], cum[..., 1]
        wt, st = float(w.sum()), float((w * y).sum())
        wr, sr = wt - wl, st - sl
        gain = sl * sl / np.maximum(wl, 1e-15) + sr * sr / np.maximum(wr, 1e-15)
        gain[~self.ok] = -np.inf
        j = int(np.argmax(gain))
        r, c = divmod(j, gain.shape[1])
        v0, v1 = self.lo[r, c], self.hi[r, c]
        split = np.float32((np.float64(v0) + np.float64(v1)) / 2.0)
        if not (v0 < split <= v1):
            split = v1
        return r, float(split)


def rejector_stage(values: np.ndarray, n_pos: int, min_hit_rate: float) -> tuple[Stage, dict[str, Any]]:
    """A one-stump stage: the feature and one-sided threshold that reject the most negatives while keeping
    a fraction ``min_hit_rate`` of the positives (``values`` (n_features, n), positives first).

    With ``k = floor((1 - min_hit_rate) n_pos)``, the threshold is the ``k``-th smallest positive value
    (reject :math:`h_j < t`) or just above the ``k``-th largest (reject :math:`h_j \\ge t`); the stump votes
    -1 on the rejected side and +1 on the other, and the stage threshold is 0. Boosting cannot make a stage
    this small (a stump's two votes leave no threshold with a high hit rate that rejects anything), and a
    one-stump stage is the cheapest rejection there is: a window it rejects costs one feature.
    """
    vp, vn = values[:, :n_pos], values[:, n_pos:]
    k = int(np.floor((1.0 - min_hit_rate) * n_pos))
    lo = np.partition(vp, k, axis=1)[:, k]
    hi = np.nextafter(-np.partition(-vp, k, axis=1)[:, k], np.float32(np.inf)).astype(np.float32)
    rej_lo = (vn < lo[:, None]).sum(1)
    rej_hi = (vn >= hi[:, None]).sum(1)
    j_lo, j_hi = int(np.argmax(rej_lo)), int(np.argmax(rej_hi))
    if rej_lo[j_lo] >= rej_hi[j_hi]:
        row, t, votes = j_lo, float(lo[j_lo]), (-1.0, 1.0)
        passed_p, passed_n = vp[row] >= lo[row], vn[row] >= lo[row]
    else:
        row, t, votes = j_hi, float(hi[j_hi]), (1.0, -1.0)
        passed_p, passed_n = vp[row] < hi[row], vn[row] < hi[row]
    stage = Stage(
        0.0,
        np.array([row], int),
        np.array([t], np.float32),
        np.array([votes[0]], np.float32),
        np.array([votes[1]], np.float32),
    )
    return stage, {"n_weak": 1, "hit_rate": float(passed_p.mean()), "false_alarm": float(passed_n.mean())}


def train_stage(
    pos: np.ndarray,
    neg: np.ndarray,
    feats: list[HaarFeature],
    window: int,
    max_weak: int,
    max_false_alarm: float,
    min_hit_rate: float,
) -> tuple[Stage, dict[str, Any]]:
    """Boost one stage until its false-alarm rate at hit rate ``min_hit_rate`` is at most ``max_false_alarm``
    or it has ``max_weak`` stumps (the first stages are kept short so that most windows are rejected after a
    few features)."""
    win = window
    fmat = feature_matrix(feats, win, win)
    samples = np.concatenate([pos, neg])
    values = training_values(samples, fmat)  # (nf, n)
    if max_weak == 1:
        return rejector_stage(values, len(pos), min_hit_rate)
    y = np.concatenate([np.ones(len(pos)), -np.ones(len(neg))])
    w = np.where(y > 0, 0.5 / len(pos), 0.5 / len(neg))
    fitter = StumpFitter(values)
    score = np.zeros(len(y))
    rows, splits, lefts, rights = [], [], [], []
    thr, fa, hr = 0.0, 1.0, 1.0
    for _m in range(max_weak):
        row, split = fitter.fit(w, y)
        left = values[row] < np.float32(split)
        wy = w * y
        a = float(wy[left].sum() / max(w[left].sum(), 1e-15))
        b = float(wy[~left].sum() / max(w[~left].sum(), 1e-15))
        f = np.where(left, np.float32(a), np.float32(b)).astype(np.float64)
        score += f
        w *= np.exp(-y * f)
        w /= w.sum()
        rows.append(row)
        splits.append(split)
        lefts.append(a)
        rights.append(b)
        ps = np.sort(score[: len(pos)])
        k = int(np.floor((1.0 - min_hit_rate) * len(pos)))
        thr = float(np.nextafter(np.float32(ps[k]), np.float32(-np.inf)))
        fa = float(np.mean(score[len(pos) :] >= thr))
        hr = float(np.mean(score[: len(pos)] >= thr))
        if fa <= max_false_alarm and len(rows) >= min(2, max_weak):
            break
    stage = Stage(
        thr,
        np.array(rows, int),
        np.array(splits, np.float32),
        np.array(lefts, np.float32),
        np.array(rights, np.float32),
    )
    return stage, {"n_weak": len(rows), "hit_rate": hr, "false_alarm": fa}


def expected_stumps(stages: list[dict[str, Any]]) -> float:
    """Stumps evaluated per window that reaches stage 0, :math:`\\sum_k n_k \\prod_{j<k} f_j`, from the
    training report's stage sizes ``n_k`` and false-alarm rates ``f_j`` (OpenCV evaluates every stump of a
    stage, and stops at the first stage that rejects)."""
    total, alive = 0.0, 1.0
    for st in stages:
        total += alive * st["n_weak"]
        alive *= st["false_alarm"]
    return total


def train(preset: Preset, progress: Callable[[float], None] | None = None) -> tuple[Cascade, TrainReport]:
    """Train a cascade from ``preset``; deterministic for a given preset (its seed)."""
    started = time.perf_counter()
    rs = streams(preset.seed, ["positives", "mining", "features"])
    win = preset.window
    pool = generate_features(win, win)
    cascade = Cascade(win, win, [], [])
    report = TrainReport(preset=asdict(preset))
    pos_all = make_positives(preset, int(preset.n_pos * 1.15), rs["positives"])
    _, valid = patch_norm(pos_all)
    pos_all = pos_all[valid]  # OpenCV never evaluates windows with sigma <= 10 grey levels
    rate_hint = 1.0
    frames = MiningFrames(preset, rs["mining"], preset.mining_backgrounds)
    for s in range(preset.n_stages):
        acc, _, _ = evaluate_patches(cascade, pos_all)
        pos = pos_all[acc][: preset.n_pos]
        neg, rate = mine_negatives(cascade, preset, preset.n_neg, frames, rate_hint)
        if len(neg) < max(50, preset.n_neg // 20):
            report.stopped = f"stage {s}: only {len(neg)} negatives left to mine (acceptance rate {rate:.2e})"
            break
        cap, fa_target, hr_target, n_feat = preset.limits(s)
        pick = rs["features"].choice(len(pool), min(n_feat, len(pool)), replace=False)
        stage_feats = [pool[i] for i in pick]
        t_stage = time.perf_counter()
        stage, info = train_stage(pos, neg, stage_feats, win, cap, fa_target, hr_target)
        base = len(cascade.features)
        cascade.features.extend(stage_feats[int(r)] for r in stage.feature)
        stage.feature = np.arange(base, base + len(stage.feature))
        cascade.stages.append(stage)
        info.update(
            stage=s,
            n_pos=int(len(pos)),
            n_neg=int(len(neg)),
            acceptance_before=rate,
            max_weak=cap,
            false_alarm_target=fa_target,
            hit_rate_target=hr_target,
            boost_time_s=time.perf_counter() - t_stage,
            time_s=time.perf_counter() - started,
        )
        report.stages.append(info)
        rate_hint = max(rate * info["false_alarm"], 1e-7)
        if progress is not None:
            progress((s + 1) / preset.n_stages)
    else:
        report.stopped = f"reached {preset.n_stages} stages"
    acc, _, _ = evaluate_patches(cascade, pos_all)
    report.final_hit_rate = float(acc.mean())
    check = MiningFrames(preset, make_rng(preset.seed + 1000), n_backgrounds=min(10, preset.mining_backgrounds))
    _, rate = mine_negatives(cascade, preset, 10**9, check, 1e-9, max_frames=20)
    report.final_false_alarm = rate
    report.n_weak = cascade.n_weak
    report.expected_stumps = expected_stumps(report.stages)
    report.train_time_s = time.perf_counter() - started
    return cascade, report


def preset(name: str, **overrides: Any) -> Preset:
    if name not in PRESETS:
        raise KeyError(f"unknown preset {name!r} (one of {sorted(PRESETS)})")
    return replace(PRESETS[name], **overrides) if overrides else PRESETS[name]
