"""Detection and tracking evaluation (our own code).

Detections are matched to ground-truth boxes per frame greedily in order of decreasing score: a detection is
a true positive when its IoU with a still unmatched truth box is at least 0.5 (PASCAL VOC rule). Then

* precision :math:`P = TP/(TP+FP)`, recall :math:`R = TP/N_{gt}`, false positives per frame :math:`FP/N_f`;
* AP at IoU 0.5: the area under the interpolated precision-recall curve,
  :math:`AP = \\sum_k (R_k - R_{k-1}) \\max_{R \\ge R_k} P(R)` over the detections ranked by score (ties of a
  score are taken together);
* tracking success rate: the fraction of frames with a target whose reported box has IoU >= 0.5 with it;
  mean IoU over those frames (0 when no box), centre error (pixels) over frames with both boxes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from masc.vision.synth import iou


def match_frame(dets: np.ndarray, scores: np.ndarray, truth: Sequence[Sequence[float]], thr: float = 0.5) -> np.ndarray:
    """True-positive flags (k,) of detections ``dets`` (k, 4) sorted by ``scores`` against ``truth``."""
    order = np.argsort(-np.asarray(scores), kind="stable")
    tp = np.zeros(len(dets), bool)
    used = [False] * len(truth)
    for i in order:
        best, bj = thr, -1
        for j, g in enumerate(truth):
            if used[j]:
                continue
            v = iou(tuple(dets[i]), tuple(g))  # type: ignore[arg-type]
            if v >= best:
                best, bj = v, j
        if bj >= 0:
            used[bj] = True
            tp[i] = True
    return tp


def average_precision(scores: np.ndarray, tp: np.ndarray, n_truth: int) -> tuple[float, np.ndarray, np.ndarray]:
    """AP and the precision-recall curve (one point per distinct score)."""
    if n_truth == 0:
        return float("nan"), np.zeros(0), np.zeros(0)
    if len(scores) == 0:
        return 0.0, np.zeros(1), np.zeros(1)
    order = np.argsort(-scores, kind="stable")
    s, t = scores[order], tp[order].astype(float)
    ctp, cfp = np.cumsum(t), np.cumsum(1 - t)
    last = np.r_[np.nonzero(np.diff(s))[0], len(s) - 1]  # last index of each score group
    rec = ctp[last] / n_truth
    prec = ctp[last] / (ctp[last] + cfp[last])
    env = np.maximum.accumulate(prec[::-1])[::-1]
    ap = float(np.sum(np.diff(np.r_[0.0, rec]) * env))
    return ap, rec, prec


def detection_metrics(
    frames: list[tuple[np.ndarray, np.ndarray, list[list[float]]]],
    min_score: float | Callable[[np.ndarray], np.ndarray] = -np.inf,
) -> dict[str, Any]:
    """Precision, recall, FP per frame, AP50 over frames of (detections, scores, truth).

    Precision, recall and FP count the detections whose score is at least ``min_score`` (a number, or a
    function of the boxes (k, 4) giving each detection's own minimum); AP50 ranks them all."""
    all_s, all_tp = [], []
    n_truth = 0
    fp = tp_count = 0
    for dets, scores, truth in frames:
        tp = match_frame(dets, scores, truth)
        all_s.append(scores)
        all_tp.append(tp)
        n_truth += len(truth)
        keep = scores >= (min_score(dets) if callable(min_score) else min_score)
        tpk = match_frame(dets[keep], scores[keep], truth)
        tp_count += int(tpk.sum())
        fp += int((~tpk).sum())
    s = np.concatenate(all_s) if all_s else np.zeros(0)
    t = np.concatenate(all_tp) if all_tp else np.zeros(0, bool)
    ap, rec, prec = average_precision(s, t, n_truth)
    n_f = max(len(frames), 1)
    return {
        "precision": tp_count / (tp_count + fp) if tp_count + fp else 1.0,
        "recall": tp_count / n_truth if n_truth else float("nan"),
        "fp_per_frame": fp / n_f,
        "ap50": ap,
        "n_truth": n_truth,
        "n_frames": len(frames),
        "pr_recall": rec.tolist(),
        "pr_precision": prec.tolist(),
    }


def tracking_metrics(boxes: list[np.ndarray | None], truth: list[list[list[float]]]) -> dict[str, Any]:
    """Success rate (IoU >= 0.5), mean IoU and centre errors of one reported box per frame against the truth.

    Frames with several truth boxes count the one with the highest IoU.
    """
    ious, errs = [], []
    false_tracks = 0
    for b, gt in zip(boxes, truth, strict=True):
        if not gt:
            false_tracks += int(b is not None)
            continue
        if b is None:
            ious.append(0.0)
            errs.append(np.nan)
            continue
        best = max(gt, key=lambda g: iou(tuple(b), tuple(g)))  # type: ignore[arg-type]
        ious.append(iou(tuple(b), tuple(best)))  # type: ignore[arg-type]
        errs.append(float(np.hypot(b[0] + b[2] / 2 - best[0] - best[2] / 2, b[1] + b[3] / 2 - best[1] - best[3] / 2)))
    iv = np.array(ious)
    ev = np.array(errs)
    finite = ev[np.isfinite(ev)]
    return {
        "success_rate": float(np.mean(iv >= 0.5)) if iv.size else float("nan"),
        "mean_iou": float(iv.mean()) if iv.size else float("nan"),
        "median_centre_error_px": float(np.median(finite)) if finite.size else float("nan"),
        "mean_centre_error_px": float(finite.mean()) if finite.size else float("nan"),
        "frames_with_target": int(iv.size),
        "false_track_frames": false_tracks,
        "iou_per_frame": iv.tolist(),
        "centre_error_per_frame": ev.tolist(),
    }
