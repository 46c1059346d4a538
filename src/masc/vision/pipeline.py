"""Run the detector-tracker over a source and evaluate it: the work behind ``masc vision run``.

For every frame: the tracker's step (stage 1 or 2, timed), and for frames with ground truth one full-frame
detection pass at ``minNeighbors = 1`` whose neighbour counts rank the detections (AP50); the detections
with more than ``MIN_NEIGHBORS_S2`` (resp. ``_S1``) neighbours are the S2 (S1) detections, as OpenCV's
grouping keeps a cluster of ``n`` raw windows when ``n > minNeighbors``.
"""

from __future__ import annotations

import csv
import importlib.resources
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from masc.core.errors import InputFileError
from masc.scenario.detuav_config import DetUAVConfig
from masc.vision.detector import (
    CascadeDetector,
    DetectParams,
    FrameResult,
    Tracker,
    TrackerParams,
    neighbour_threshold,
)
from masc.vision.evaluate import detection_metrics, tracking_metrics
from masc.vision.sources import Frame, open_source, prefetch
from masc.vision.synth import iou

SHIPPED = {
    "outdoor": "masc_quadrotor_outdoor_3000_11000.xml",
    "outdoor-small": "masc_quadrotor_outdoor_1600_6000.xml",
    "sky": "masc_quadrotor_sky_3000_7000.xml",
}


def classifier_path(name: str) -> Path:
    """A shipped classifier by name (``outdoor``, ``outdoor-small``, ``sky``) or a path to any cascade XML."""
    if name in SHIPPED:
        return Path(str(importlib.resources.files("masc") / "data" / "classifiers" / SHIPPED[name]))
    p = Path(name)
    if not p.is_file():
        raise InputFileError(f"{name}: classifier not found (a path to an XML, or one of {sorted(SHIPPED)})")
    return p


def tracker_params(cfg: DetUAVConfig) -> TrackerParams:
    k = 2 if cfg.frame_320_240 else 1
    return TrackerParams(
        s1=DetectParams(
            cfg.scale_factor_s1,
            cfg.min_neighbors_s1,
            cfg.min_size_px,
            cfg.max_size_px,
            cfg.small_window_s1_px // k,
            cfg.min_neighbors_s2,
        ),
        s2=DetectParams(cfg.scale_factor_s2, cfg.min_neighbors_s2, cfg.min_size_px, cfg.max_size_px),
        sigma_px=cfg.track_sigma_px,
        downscale=k,
        single_thread_s2=True,
    )


def s1_threshold(cfg: DetUAVConfig) -> Callable[[np.ndarray], np.ndarray]:
    """The score a detection (k, 4) needs at stage 1: one more than its neighbour threshold (OpenCV keeps a
    cluster of ``n`` windows when ``n > minNeighbors``), scaled for small windows as the tracker does."""
    p = tracker_params(cfg).s1
    k = 2 if cfg.frame_320_240 else 1
    return lambda boxes: neighbour_threshold(p, np.asarray(boxes, float).reshape(-1, 4)[:, 2] / k) + 1


@dataclass
class RunResult:
    results: list[FrameResult] = field(default_factory=list)
    truth: list[list[list[float]]] = field(default_factory=list)
    names: list[str] = field(default_factory=list)
    step_s: list[float] = field(default_factory=list)
    step_cpu_s: list[float] = field(default_factory=list)
    evaluated: list[tuple[np.ndarray, np.ndarray, list[list[float]]]] = field(default_factory=list)
    thumbs: list[np.ndarray] = field(default_factory=list)
    gif_frames: list[np.ndarray] = field(default_factory=list)
    thumb_names: list[str] = field(default_factory=list)
    has_truth: bool = False
    kind: str = ""


def annotate(img: np.ndarray, res: FrameResult, truth: list[list[float]] | None) -> np.ndarray:
    """Draw the truth (green), the tracker's box (red: detected, orange: coasting) and its stage."""
    out = img.copy()
    for g in truth or []:
        x, y, w, h = (int(round(v)) for v in g)
        cv2.rectangle(out, (x, y), (x + w, y + h), (0, 200, 0), 1)
    if res.box is not None:
        x, y, w, h = (int(round(v)) for v in res.box)
        col = (0, 0, 255) if res.detected else (0, 140, 255)
        cv2.rectangle(out, (x, y), (x + w, y + h), col, 2)
    label = f"S{res.stage} {res.state}"
    (tw, th), base = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, 0.6, 1)
    # a dark plate behind the label: white text alone is unreadable over clouds and bright sky
    x0, y0, x1, y1 = 4, 22 - th - 4, 12 + tw, 22 + base + 2
    plate = out[max(0, y0) : y1, x0:x1]
    plate[:] = (0.35 * plate).astype(out.dtype)
    cv2.putText(out, label, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA)
    return out


def run_source(
    source: str | Path,
    classifier: str | Path,
    cfg: DetUAVConfig,
    out_dir: Path,
    max_frames: int | None = None,
    evaluate: bool = True,
    n_thumbs: int = 12,
    progress: Callable[[float], None] | None = None,
    expected_frames: int | None = None,
) -> tuple[RunResult, dict[str, Any]]:
    """Process ``source``; write ``annotated.avi`` or ``annotated/`` and ``tracks.csv`` into ``out_dir``."""
    det = CascadeDetector(str(classifier))
    tracker = Tracker(det, tracker_params(cfg))
    src = open_source(source, max_frames)
    rr = RunResult(has_truth=src.has_truth, kind=src.kind)
    writer: cv2.VideoWriter | None = None
    ann_dir = out_dir / "annotated"
    independent = False
    frames: list[Frame] = []
    k_down = 2 if cfg.frame_320_240 else 1
    for fr in prefetch(src.frames):
        if src.kind == "folder" and fr.index == 0:
            from masc.vision.synth import read_sidecar

            gt = read_sidecar(Path(src.label) / fr.name)
            independent = bool(gt and gt.get("independent", False))
        if independent:
            tracker.reset()
        t0, c0 = time.perf_counter(), time.process_time()
        res = tracker.step(fr.image)
        rr.step_s.append(time.perf_counter() - t0)
        rr.step_cpu_s.append(time.process_time() - c0)
        rr.results.append(res)
        rr.names.append(fr.name)
        truth = fr.truth if fr.truth is not None else []
        rr.truth.append(truth)
        if evaluate and src.has_truth:
            gray = cv2.cvtColor(fr.image, cv2.COLOR_BGR2GRAY)
            if k_down > 1:
                gray = cv2.resize(gray, (gray.shape[1] // 2, gray.shape[0] // 2), interpolation=cv2.INTER_AREA)
            p = DetectParams(cfg.scale_factor_s2, 1, cfg.min_size_px, cfg.max_size_px)
            boxes, scores = det.detect(gray, p)
            rr.evaluated.append((boxes * k_down, scores, truth))
        ann = annotate(fr.image, res, fr.truth)
        if src.kind in ("video", "camera"):
            if writer is None:
                writer = cv2.VideoWriter(
                    str(out_dir / "annotated.avi"),
                    cv2.VideoWriter.fourcc(*"MJPG"),
                    src.fps or 20.0,
                    (ann.shape[1], ann.shape[0]),
                )
            writer.write(ann)
        else:
            ann_dir.mkdir(parents=True, exist_ok=True)
            cv2.imwrite(str(ann_dir / (Path(fr.name).stem + ".png")), ann)
        if len(frames) < 300:
            small = cv2.resize(ann, (ann.shape[1] // 2, ann.shape[0] // 2), interpolation=cv2.INTER_AREA)
            frames.append(Frame(fr.index, small, fr.name, None))
        if progress is not None and expected_frames:
            progress(min(1.0, (fr.index + 1) / expected_frames))
    if writer is not None:
        writer.release()
    if not rr.results:
        raise InputFileError(f"{source}: no frames could be read")
    n = len(frames)
    pick = np.unique(np.linspace(0, n - 1, min(n_thumbs, n)).round().astype(int))
    rr.thumbs = [frames[i].image for i in pick]
    rr.thumb_names = [frames[i].name for i in pick]
    rr.gif_frames = [f.image for f in frames[:: max(1, n // 60)]]
    write_tracks_csv(out_dir / "tracks.csv", rr)
    return rr, summarise(rr, cfg)


def write_tracks_csv(path: Path, rr: RunResult) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "frame",
                "name",
                "stage",
                "state",
                "detected",
                "x",
                "y",
                "w",
                "h",
                "kf_cx",
                "kf_cy",
                "truth_x",
                "truth_y",
                "truth_w",
                "truth_h",
                "iou",
                "step_ms",
            ]
        )
        for i, (res, gt, name, dt) in enumerate(zip(rr.results, rr.truth, rr.names, rr.step_s, strict=True)):
            box = [f"{v:.2f}" for v in res.box] if res.box is not None else [""] * 4
            kf = (
                [f"{res.filtered[0] + res.filtered[2] / 2:.2f}", f"{res.filtered[1] + res.filtered[3] / 2:.2f}"]
                if res.filtered is not None
                else ["", ""]
            )
            g = gt[0] if gt else None
            tb = [f"{v:.2f}" for v in g] if g else [""] * 4
            v = f"{iou(tuple(res.box), tuple(g)):.4f}" if (g and res.box is not None) else ""  # type: ignore[arg-type]
            w.writerow([i, name, res.stage, res.state, int(res.detected), *box, *kf, *tb, v, f"{dt * 1e3:.3f}"])


def summarise(rr: RunResult, cfg: DetUAVConfig) -> dict[str, Any]:
    steps = np.array(rr.step_s)
    cpu = np.array(rr.step_cpu_s)
    stages = np.array([r.stage for r in rr.results])
    m: dict[str, Any] = {
        "frames": len(rr.results),
        "fps": float(len(steps) / max(steps.sum(), 1e-9)),
        "detection_stage_ms": float(steps[stages == 1].mean() * 1e3) if (stages == 1).any() else None,
        "tracking_stage_fps": float(1.0 / steps[stages == 2].mean()) if (stages == 2).any() else None,
        "tracking_stage_fps_cpu": float(1.0 / max(cpu[stages == 2].mean(), 1e-6)) if (stages == 2).any() else None,
        "detection_stage_ms_cpu": float(cpu[stages == 1].mean() * 1e3) if (stages == 1).any() else None,
        "frames_stage1": int((stages == 1).sum()),
        "frames_stage2": int((stages == 2).sum()),
        "frames_detected": int(sum(r.detected for r in rr.results)),
        "reacquisitions": int(sum(1 for r in rr.results if r.state == "acquired")),
        "losses": int(sum(1 for r in rr.results if r.state == "lost")),
    }
    if rr.has_truth and rr.evaluated:
        s2 = detection_metrics(rr.evaluated, min_score=cfg.min_neighbors_s2 + 1)
        s1 = detection_metrics(rr.evaluated, min_score=s1_threshold(cfg))
        m.update(
            precision=s2["precision"],
            recall=s2["recall"],
            fp_per_frame_s2=s2["fp_per_frame"],
            ap50=s2["ap50"],
            precision_s1=s1["precision"],
            recall_s1=s1["recall"],
            fp_per_frame_s1=s1["fp_per_frame"],
            pr_recall=s2["pr_recall"],
            pr_precision=s2["pr_precision"],
        )
    if rr.has_truth:
        tm = tracking_metrics([r.box for r in rr.results], rr.truth)
        m.update(tm)
    return m
