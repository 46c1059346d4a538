"""VisDet benchmark: detection and tracking on families held out from training, and the real-time
pipeline.

Evaluation protocol. Every shipped classifier is trained on some background families and airframes
(:mod:`masc.vision.families`) under randomised conditions; it is evaluated here on frames whose background
family *and* airframe were both held out of its training (``held-out``), beside frames of its training
families (``in-family``), all on seeds 101-199 that neither training (seeds 11-13 and their streams) nor
development (seeds 0-99) used. The held-out families stand in for an independent generator, which the project
does not have: they are drawn by the same renderer with other shapes, so they measure generalisation across
families, not across renderers.

Per set: precision, recall and AP50 at the S2 settings (one pass at minNeighbors 1, scale factor 1.05;
detections with more than ``MIN_NEIGHBORS_S2`` = 4 neighbours), S1 figures (``MIN_NEIGHBORS_S1`` = 15, and the
same scaled down for windows under ``small_window_s1_px``), false positives per frame, and per size bin
(16-30, 31-70, 71-160 px: recall by the truth's size, precision by the detection's). Conditions: clear, motion
blur 7-11 px with noise sd 6, defocus, JPEG, glare, camera roll, occlusion, dim light. Tracking: videos of
held-out families per size bin, with an absence (loss of track, then acquisition by stage 1). Speed: the whole
two-stage pipeline on 640x480 video (decode, grey conversion, stage 1 or 2) on both cores (frames decoded ahead
by a reader thread, stage 1 with OpenCV on two threads, stage 2 on one), wall clock on a machine shared with
other jobs; the stage-1 pass per band of window sizes.

    PYTHONPATH=src python benchmarks/vision.py [--classifiers outdoor,outdoor-small,sky]
        [--baseline DIR] [--quick]

``--baseline DIR`` also evaluates the cascades of the same file names in DIR (the previously shipped ones) on
the held-out sets.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from masc.core.io import atomic_write_json
from masc.core.rng import make_rng
from masc.scenario.detuav_config import DetUAVConfig
from masc.vision import families, fusion, imaging, pipeline, sources, synth
from masc.vision.detector import CascadeDetector, DetectParams, Tracker
from masc.vision.evaluate import detection_metrics, match_frame, tracking_metrics

RESULTS = Path(__file__).resolve().parent / "results" / "vision.json"
BINS = ((16.0, 30.0), (31.0, 70.0), (71.0, 160.0))
CONFIG = DetUAVConfig()  # the defaults: the seed's, and small_window_s1_px 40
TARGETS = {
    "precision_s2": (">=", 0.95),
    "recall_s2": (">=", 0.93),
    "ap50": (">=", 0.94),
    "min_bin_recall_s2": (">=", 0.90),
    "recall_s1_16_30": (">=", 0.80),
    "fp_per_frame_s1": ("<=", 0.01),
    "ap50_blur_noise": (">=", 0.90),
    "min_bin_success_rate": (">=", 0.95),
    "median_centre_error_px": ("<=", 1.5),
    "pipeline_fps": (">=", 30.0),
    "tracking_stage_fps": (">=", 250.0),
}


def _bin(side: float) -> int:
    """Size bin of a box side: 16-30, 31-70, 71-160 px (sides between bins go to the nearer upper one)."""
    return 0 if side < 30.5 else (1 if side < 70.5 else 2)


def render_set(
    split: families.Split, which: str, cond: str, n_pos: int, n_empty: int, seed: int, cache: Path | None = None
) -> list[Any]:
    """Grey frames with their truth: the backgrounds cycle through the set's families (kept in ``cache``, a
    folder, when given: rendering costs more than detecting, and every classifier sees the same frames)."""
    if cache is not None:
        f = cache / f"{'-'.join(split.families(which)[0])}_{which}_{cond}_{n_pos}_{n_empty}_{seed}.npz"
        if f.is_file():
            z = np.load(f, allow_pickle=False)
            truth = json.loads(str(z["truth"]))
            return [(g, t) for g, t in zip(z["grey"], truth, strict=True)]
        out = render_set(split, which, cond, n_pos, n_empty, seed)
        cache.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(f, grey=np.stack([g for g, _ in out]), truth=json.dumps([t for _, t in out]))
        return out
    rng = make_rng(seed)
    kinds, airframes = split.families(which)
    out = []
    for i in range(n_pos + n_empty):
        img, boxes = synth.random_frame(
            rng, 640, 480, (1, 2) if i < n_pos else 0, (16.0, 160.0), kinds[i % len(kinds)], airframes,
            imaging.CONDITION_SETS[cond],
        )  # fmt: skip
        out.append((cv2.cvtColor(img, cv2.COLOR_BGR2GRAY), [list(b) for b in boxes]))
    return out


def detection_figures(det: CascadeDetector, frames: list[Any], cfg: DetUAVConfig) -> dict[str, Any]:
    p_rank = DetectParams(cfg.scale_factor_s2, 1, cfg.min_size_px, cfg.max_size_px)
    evaluated = []
    for gray, truth in frames:
        b, s = det.detect(gray, p_rank)
        evaluated.append((b, s, truth))
    s2_min = cfg.min_neighbors_s2 + 1
    s2 = detection_metrics(evaluated, min_score=s2_min)
    s1 = detection_metrics(evaluated, min_score=pipeline.s1_threshold(cfg))
    s1_flat = detection_metrics(evaluated, min_score=cfg.min_neighbors_s1 + 1)
    out: dict[str, Any] = {
        "precision_s2": s2["precision"],
        "recall_s2": s2["recall"],
        "ap50": s2["ap50"],
        "fp_per_frame_s2": s2["fp_per_frame"],
        "precision_s1": s1["precision"],
        "recall_s1": s1["recall"],
        "fp_per_frame_s1": s1["fp_per_frame"],
        "recall_s1_flat15": s1_flat["recall"],
        "fp_per_frame_s1_flat15": s1_flat["fp_per_frame"],
        "n_truth": s2["n_truth"],
        "n_frames": s2["n_frames"],
    }
    s1_thr = pipeline.s1_threshold(cfg)
    for name, thr in (("s2", lambda b: np.full(len(b), float(s2_min))), ("s1", s1_thr), ("s1_flat15", None)):
        found = np.zeros(len(BINS))
        total = np.zeros(len(BINS))
        tp_bin = np.zeros(len(BINS))
        fp_bin = np.zeros(len(BINS))
        for b, s, truth in evaluated:
            need = thr(b) if thr is not None else np.full(len(b), cfg.min_neighbors_s1 + 1.0)
            keep = s >= need
            kb, ks = b[keep], s[keep]
            tp = match_frame(kb, ks, truth)
            for box, t in zip(kb, tp, strict=True):
                (tp_bin if t else fp_bin)[_bin(box[2])] += 1
            for g in truth:
                k = _bin(g[2])
                total[k] += 1
                found[k] += any(synth.iou(tuple(box), tuple(g)) >= 0.5 for box in kb)  # type: ignore[arg-type]
        for k, (lo, hi) in enumerate(BINS):
            tag = f"{int(lo)}_{int(hi)}"
            out[f"recall_{name}_{tag}"] = float(found[k] / total[k]) if total[k] else float("nan")
            n = tp_bin[k] + fp_bin[k]
            out[f"precision_{name}_{tag}"] = float(tp_bin[k] / n) if n else float("nan")
    return out


def tracking_videos(
    classifier: Path,
    split: families.Split,
    n_videos: int,
    n_frames: int,
    seed: int,
    threads: int,
    cache: Path | None = None,
) -> dict[str, Any]:
    """Per size bin: success rate, centre error, frames never out of stage 1, and the pipeline's speed."""
    cfg = CONFIG
    kinds, airframes = split.families("held-out")
    out: dict[str, Any] = {}
    all_err: list[float] = []
    step_wall: dict[int, list[float]] = {1: [], 2: []}
    step_cpu: dict[int, list[float]] = {1: [], 2: []}
    loop_wall, loop_cpu, loop_frames, acquisitions = 0.0, 0.0, 0, 0
    cv2.setNumThreads(threads)
    det = CascadeDetector(str(classifier))
    with tempfile.TemporaryDirectory() as tmp_dir:
        tmp = str(cache) if cache is not None else tmp_dir
        for k, (lo, hi) in enumerate(BINS):
            succ, stuck = [], 0
            for v in range(n_videos):
                rng = make_rng(seed + 10 * k + v)
                path = Path(tmp) / f"v{'-'.join(kinds)}_{n_frames}_{seed}_{k}_{v}.avi"
                absent = (n_frames // 2, n_frames // 2 + 10)
                spec = synth.VideoSpec(
                    n_frames, 640, 480, 20.0, (lo, hi), kinds[v % len(kinds)], absent, 60.0, airframes,
                    imaging.CONDITION_SETS["clear"],
                )  # fmt: skip
                gt = synth.read_sidecar(path) if path.is_file() else None
                truth = gt["frames"] if gt is not None else synth.write_video(path, spec, rng)
                tracker = Tracker(det, pipeline.tracker_params(cfg))
                src = sources.open_source(path)
                boxes, stages = [], []
                t_loop, c_loop = time.perf_counter(), time.process_time()
                for fr in sources.prefetch(src.frames):  # decoding on the other core, as the pipeline does
                    t0, c0, tc0 = time.perf_counter(), time.process_time(), time.thread_time()
                    res = tracker.step(fr.image)
                    step_wall[res.stage].append(time.perf_counter() - t0)
                    # stage 1 runs on OpenCV's threads (the process's CPU, the reader's decoding included);
                    # stage 2 on this thread alone (its CPU without the reader's)
                    step_cpu[res.stage].append(time.process_time() - c0 if res.stage == 1 else time.thread_time() - tc0)
                    boxes.append(res.box)
                    stages.append(res.stage)
                    acquisitions += res.state == "acquired"
                loop_wall += time.perf_counter() - t_loop
                loop_cpu += time.process_time() - c_loop
                loop_frames += len(boxes)
                tm = tracking_metrics(boxes, [[list(b) for b in fb] for fb in truth])
                succ.append(tm["success_rate"])
                all_err.extend(e for e in tm["centre_error_per_frame"] if np.isfinite(e))
                stuck += all(s == 1 for s, t in zip(stages, truth, strict=True) if t)
            tag = f"{int(lo)}_{int(hi)}"
            out[f"success_rate_{tag}"] = float(np.mean(succ))
            out[f"worst_video_success_{tag}"] = float(np.min(succ))
            out[f"videos_never_leaving_stage1_{tag}"] = int(stuck)
    out["min_bin_success_rate"] = min(out[f"success_rate_{int(lo)}_{int(hi)}"] for lo, hi in BINS)
    out["median_centre_error_px"] = float(np.median(all_err)) if all_err else float("nan")
    out["pipeline_fps"] = loop_frames / max(loop_wall, 1e-9)
    # CPU seconds of all threads: frames / CPU is the rate one free core would sustain (a lower bound for two)
    out["pipeline_fps_per_cpu_second"] = loop_frames / max(loop_cpu, 1e-9)
    out["pipeline_frames"] = loop_frames
    out["acquisitions"] = int(acquisitions)
    out["stage1_frames"] = len(step_wall[1])
    out["stage1_ms"] = float(np.median(step_wall[1]) * 1e3) if step_wall[1] else float("nan")
    out["tracking_stage_fps"] = float(1.0 / np.median(step_wall[2])) if step_wall[2] else float("nan")
    out["tracking_stage_fps_per_cpu_second"] = (
        1.0 / max(float(np.mean(step_cpu[2])), 1e-6) if step_cpu[2] else float("nan")
    )
    out["stage1_cpu_ms"] = float(np.median(step_cpu[1]) * 1e3) if step_cpu[1] else float("nan")
    out["threads"] = threads
    return out


def stage1_bands(classifier: Path, frames: list[Any], threads: int) -> list[dict[str, Any]]:
    """Wall ms of one stage-1 pass (scale factor 1.05) per band of window sizes (median over frames)."""
    cv2.setNumThreads(threads)
    cc = cv2.CascadeClassifier(str(classifier))
    rows = []
    for lo, hi in ((16, 30), (31, 70), (71, 160), (161, 220), (16, 220)):
        ms, cpu = [], []
        for gray, _ in frames:
            t0, c0 = time.perf_counter(), time.process_time()
            cc.detectMultiScale2(gray, 1.05, 1, 0, (lo, lo), (hi, hi))
            ms.append((time.perf_counter() - t0) * 1e3)
            cpu.append((time.process_time() - c0) * 1e3)
        rows.append(
            {"band_px": f"{lo}-{hi}", "ms": float(np.median(ms)), "cpu_ms": float(np.median(cpu)), "threads": threads}
        )
    return rows


def geolocation(n_runs: int, seed: int) -> dict[str, float]:
    """Monte Carlo geolocation RMSE at 12 m (2.5 px centre noise, 10 % size error), after 20 frames of 100."""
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
    ap.add_argument("--classifiers", default="outdoor,outdoor-small,sky")
    ap.add_argument("--baseline", type=Path, default=None)
    ap.add_argument("--scale", type=float, default=1.0, help="share of the frames (0.5: half of every set)")
    ap.add_argument("--cache", type=Path, default=None, help="folder to keep the rendered frames in")
    ap.add_argument("--quick", action="store_true", help="a fifth of the frames (smoke test, not written)")
    a = ap.parse_args()
    q = 5.0 if a.quick else 1.0 / a.scale
    names = a.classifiers.split(",")
    res: dict[str, Any] = {"protocol": __doc__.split("\n\n")[1].replace("\n", " "), "classifiers": {}}
    sets: dict[tuple[str, str, str], list[Any]] = {}
    plan = [
        ("held-out", "clear", 120, 15, 101),
        ("in-family", "clear", 60, 6, 102),
        ("held-out", "blur-noise", 60, 6, 103),
    ]
    plan += [
        ("held-out", c, 16, 0, 110 + i)
        for i, c in enumerate(imaging.CONDITION_SETS)
        if c not in ("clear", "blur-noise")
    ]
    cv2.setNumThreads(2)
    for name in names:
        split = families.SPLITS[name]
        split_key = "sky" if split is families.SKY else "outdoor"
        clf = pipeline.classifier_path(name)
        entry: dict[str, Any] = {"file": clf.name, "sets": {}, "baseline": {}}
        det = CascadeDetector(str(clf))
        base = CascadeDetector(str(a.baseline / clf.name)) if a.baseline else None
        for which, cond, n_pos, n_empty, seed in plan:
            key = (split_key, which, cond)
            if key not in sets:
                sets[key] = render_set(
                    split, which.replace("in-family", "train"), cond, int(n_pos / q), int(n_empty / q), seed, a.cache
                )
            tag = f"{which}/{cond}"
            entry["sets"][tag] = detection_figures(det, sets[key], CONFIG)
            if base is not None and cond in ("clear", "blur-noise") and which == "held-out":
                entry["baseline"][tag] = detection_figures(base, sets[key], CONFIG)
        entry["tracking"] = tracking_videos(clf, split, max(1, int(2 / q)), int(120 / min(q, 1.2)), 120, 2, a.cache)
        entry["stage1_bands"] = stage1_bands(clf, sets[(split_key, "held-out", "clear")][:20], 2)
        entry["stage1_bands_one_core"] = stage1_bands(clf, sets[(split_key, "held-out", "clear")][:20], 1)
        cv2.setNumThreads(2)
        h = entry["sets"]["held-out/clear"]
        fig = {
            **{k: h[k] for k in ("precision_s2", "recall_s2", "ap50", "fp_per_frame_s1", "recall_s1_16_30")},
            "min_bin_recall_s2": min(h[f"recall_s2_{int(lo)}_{int(hi)}"] for lo, hi in BINS),
            "ap50_blur_noise": entry["sets"]["held-out/blur-noise"]["ap50"],
            **{
                k: entry["tracking"][k]
                for k in ("min_bin_success_rate", "median_centre_error_px", "pipeline_fps", "tracking_stage_fps")
            },
        }
        entry["figures"] = fig
        entry["met"] = {k: bool(fig[k] >= v if op == ">=" else fig[k] <= v) for k, (op, v) in TARGETS.items()}
        res["classifiers"][name] = entry
        report(name, entry)
    res["geolocation"] = geolocation(max(2, int(50 / q)), seed=9003)
    print("geolocation (12 m): " + ", ".join(f"{k} {v:.3f}" for k, v in res["geolocation"].items()))
    res["targets"] = {k: f"{op} {v}" for k, (op, v) in TARGETS.items()}
    if not a.quick:  # classifiers benchmarked in other runs keep their entries
        if RESULTS.is_file():
            old = json.loads(RESULTS.read_text(encoding="utf-8"))
            res["classifiers"] = {**old.get("classifiers", {}), **res["classifiers"]}
        atomic_write_json(RESULTS, res)
        print(f"wrote {RESULTS}")


def report(name: str, e: dict[str, Any]) -> None:
    print(f"\n=== {name} ({e['file']}) ===")
    cols = (
        "precision_s2",
        "recall_s2",
        "ap50",
        "fp_per_frame_s1",
        "recall_s1",
        "recall_s1_flat15",
        "fp_per_frame_s1_flat15",
    )
    print(f"{'set':<24}" + "".join(f"{c:>14}" for c in cols))
    for tag, m in e["sets"].items():
        print(f"{tag:<24}" + "".join(f"{m[c]:>14.3f}" for c in cols))
    for tag, m in e["baseline"].items():
        print(f"{'baseline ' + tag:<24}" + "".join(f"{m[c]:>14.3f}" for c in cols))
    h = e["sets"]["held-out/clear"]
    for kind in ("recall_s2", "precision_s2", "recall_s1", "recall_s1_flat15"):
        print(
            f"held-out {kind:<18}"
            + "".join(f"{f'{int(lo)}-{int(hi)} px':>10}{h[f'{kind}_{int(lo)}_{int(hi)}']:>7.3f}" for lo, hi in BINS)
        )
    t = e["tracking"]
    print(
        "tracking (held-out): "
        + ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in t.items())
    )
    for rows in (e["stage1_bands"], e["stage1_bands_one_core"]):
        print(
            "stage-1 pass wall ms (CPU ms): "
            + ", ".join(f"{r['band_px']} px {r['ms']:.1f} ({r['cpu_ms']:.1f})" for r in rows)
            + f" ({rows[0]['threads']} thread(s))"
        )
    print(f"{'figure':<26}{'value':>10}   target")
    for k, (op, v) in TARGETS.items():
        print(f"{k:<26}{e['figures'][k]:>10.3f}   {op} {v:<8} {'yes' if e['met'][k] else 'NO'}")


if __name__ == "__main__":
    main()
