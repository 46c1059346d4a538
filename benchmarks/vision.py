"""VisDet benchmark (issue 8): detection, tracking and geolocation on a held-out synthetic set.

Held out: other seeds than the training presets (11, 12, 13), every background kind. 200 frames at 640x480
with 1-2 drones of 16-120 px plus 50 empty frames; a 300-frame video; geolocation Monte Carlo at 12 m.
Timings on one core (``cv2.setNumThreads(1)``): the figures checked against the targets are CPU time of this
process (``time.process_time``), which does not grow when other jobs share the machine; wall-clock figures are
printed beside them.

    PYTHONPATH=src python benchmarks/vision.py [--classifier outdoor] [--quick]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from masc.core.io import atomic_write_json
from masc.core.rng import make_rng
from masc.scenario.detuav_config import DetUAVConfig
from masc.vision import fusion, pipeline, synth
from masc.vision.detector import CascadeDetector, DetectParams
from masc.vision.evaluate import detection_metrics

RESULTS = Path(__file__).resolve().parent / "results" / "vision.json"
TARGETS = {
    "precision_s2": (">=", 0.95),
    "recall_s2": (">=", 0.90),
    "ap50": (">=", 0.95),
    "fp_per_frame_s1": ("<=", 0.05),
    "success_rate": (">=", 0.95),
    "median_centre_error_px": ("<=", 3.0),
    "full_frame_detection_ms": ("<=", 25.0),
    "tracking_stage_fps": (">=", 200.0),
    "geolocation_rmse_one_uav_m": ("<=", 1.5),
    "geolocation_rmse_two_uavs_m": ("<=", 0.5),
}


def detection_set(det: CascadeDetector, cfg: DetUAVConfig, n_pos: int, n_empty: int, seed: int) -> dict[str, Any]:
    rng = make_rng(seed)
    frames = []
    times: list[float] = []
    cpu: list[float] = []
    p_rank = DetectParams(cfg.scale_factor_s2, 1, cfg.min_size_px, cfg.max_size_px)
    p_s1 = DetectParams(cfg.scale_factor_s1, cfg.min_neighbors_s1, cfg.min_size_px, cfg.max_size_px)
    for i in range(n_pos + n_empty):
        kind = synth.BACKGROUNDS[i % len(synth.BACKGROUNDS)]
        img, boxes = synth.random_frame(rng, 640, 480, (1, 2) if i < n_pos else 0, (16.0, 120.0), kind)
        gray = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
        b, s = det.detect(gray, p_rank)
        frames.append((b, s, [list(x) for x in boxes]))
        t0, c0 = time.perf_counter(), time.process_time()
        det.detect(gray, p_s1)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    s2 = detection_metrics(frames, min_score=cfg.min_neighbors_s2 + 1)
    s1 = detection_metrics(frames, min_score=cfg.min_neighbors_s1 + 1)
    return {
        "precision_s2": s2["precision"],
        "recall_s2": s2["recall"],
        "fp_per_frame_s2": s2["fp_per_frame"],
        "ap50": s2["ap50"],
        "precision_s1": s1["precision"],
        "recall_s1": s1["recall"],
        "fp_per_frame_s1": s1["fp_per_frame"],
        "full_frame_detection_ms": float(np.median(cpu) * 1e3),
        "full_frame_detection_wall_ms": float(np.median(times) * 1e3),
        "n_truth": s2["n_truth"],
        "n_frames": s2["n_frames"],
    }


def tracking_video(classifier: Path, cfg: DetUAVConfig, n_frames: int, seed: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        v = Path(tmp) / "held_out.avi"
        synth.write_video(v, synth.VideoSpec(n_frames=n_frames, size_px=(20.0, 90.0)), make_rng(seed))
        _, m = pipeline.run_source(v, classifier, cfg, Path(tmp), evaluate=False)
    keys = ("success_rate", "mean_iou", "median_centre_error_px", "frames_stage1", "frames_stage2", "losses")
    out = {k: m[k] for k in keys}
    out["tracking_stage_fps"] = m["tracking_stage_fps_cpu"]
    out["tracking_stage_wall_fps"] = m["tracking_stage_fps"]
    return out


def geolocation(n_runs: int, seed: int) -> dict[str, Any]:
    rng = make_rng(seed)
    cam = fusion.Camera()
    out = {}
    for key, n, method in (
        ("geolocation_rmse_one_uav_m", 1, "ekf"),
        ("geolocation_rmse_two_uavs_m", 2, "ekf"),
        ("geolocation_rmse_two_uavs_ci_m", 2, "ci"),
        ("geolocation_rmse_two_uavs_triangulation_m", 2, "triangulate"),
    ):
        e = np.array(
            [
                fusion.simulate_geolocation(rng, cam, n, 12.0, 100, 0.05, 0.5, 2.5, 0.1, method)["error"][20:]
                for _ in range(n_runs)
            ]
        )
        out[key] = float(np.sqrt(np.mean(e**2)))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--classifier", default="outdoor")
    ap.add_argument("--quick", action="store_true", help="a tenth of the frames (smoke test)")
    a = ap.parse_args()
    cv2.setNumThreads(1)
    cfg = DetUAVConfig()
    clf = pipeline.classifier_path(a.classifier)
    det = CascadeDetector(str(clf))
    k = 10 if a.quick else 1
    res: dict[str, Any] = {"classifier": str(clf.name)}
    res.update(detection_set(det, cfg, 200 // k, 50 // k, seed=9001))
    res.update(tracking_video(clf, cfg, 300 // k, seed=9002))
    res.update(geolocation(50 // k, seed=9003))
    res["targets"] = {key: f"{op} {v}" for key, (op, v) in TARGETS.items()}
    res["met"] = {key: bool(res[key] >= v if op == ">=" else res[key] <= v) for key, (op, v) in TARGETS.items()}
    print(f"{'figure':<44}{'value':>12}   target      met")
    for key in [
        *TARGETS,
        "precision_s1",
        "recall_s1",
        "fp_per_frame_s2",
        "full_frame_detection_wall_ms",
        "tracking_stage_wall_fps",
        "mean_iou",
        "geolocation_rmse_two_uavs_ci_m",
        "geolocation_rmse_two_uavs_triangulation_m",
    ]:
        tgt = " ".join(map(str, TARGETS[key])) if key in TARGETS else ""
        met = ("yes" if res["met"][key] else "NO") if key in TARGETS else ""
        print(f"{key:<44}{res[key]:>12.4g}   {tgt:<11} {met}")
    if not a.quick:
        atomic_write_json(RESULTS, res)
        print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
