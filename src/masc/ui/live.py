"""Live VisDet view: the vision library's detector-tracker over a source, frame by frame, for the page to stream.

A :class:`LiveSession` runs in a worker thread and calls the same library functions as ``masc vision run``
(``masc.vision.sources.open_source``, ``masc.vision.detector.Tracker.step``, ``masc.vision.pipeline.annotate``
and ``masc.vision.evaluate.match_frame``); it keeps only what the page shows: the latest annotated frame as
JPEG, the status lines (stage, state, box per frame) and the counters. It writes nothing: the run folder
comes from the page's Run (``execute``).

The counters score the source as ``masc vision eval`` does (:func:`masc.vision.pipeline.run_source` and
:func:`~masc.vision.pipeline.summarise`): precision and recall are the detector's, at the stage-2 settings
(``scaleFactor_S2``, scores above ``MIN_NEIGHBORS_S2``), matched to the ground truth at IoU 0.5; the track
success is the share of frames with ground truth whose tracker box matches one. A folder of unrelated
images (sidecars marked ``independent``) resets the tracker before every image, as the pipeline does, so
the tracker never coasts from one image into the next.
"""

from __future__ import annotations

import collections
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from masc.core.errors import MascError


@dataclass
class LiveCounters:
    frames: int = 0
    fps: float = 0.0
    processing_s: float = 0.0
    detections: int = 0
    tp: int = 0
    fp: int = 0
    n_truth: int = 0
    track_hits: int = 0
    truth_frames: int = 0
    has_truth: bool = False

    @property
    def processing_fps(self) -> float:
        """Frames per second of the detector-tracker alone (the shown rate is paced for viewing)."""
        return self.frames / self.processing_s if self.processing_s > 0 else 0.0

    @property
    def precision(self) -> float | None:
        """Detector precision TP/(TP+FP) at the stage-2 settings (1.0 with no detection, as the evaluation)."""
        if not self.has_truth or not self.frames:
            return None
        return self.tp / (self.tp + self.fp) if self.tp + self.fp else 1.0

    @property
    def recall(self) -> float | None:
        """Detector recall TP/N_truth at the stage-2 settings."""
        return self.tp / self.n_truth if self.has_truth and self.n_truth else None

    @property
    def track_success(self) -> float | None:
        """Share of the frames with ground truth whose tracker box has IoU >= 0.5 with a truth box."""
        return self.track_hits / self.truth_frames if self.has_truth and self.truth_frames else None


class LiveSession:
    """Detect and track over ``source`` in a thread; paced to ``max_fps`` so a viewer can follow."""

    def __init__(
        self,
        source: str,
        classifier: str,
        config: Any,
        max_frames: int | None = None,
        max_fps: float = 15.0,
        jpeg_quality: int = 80,
    ):
        self.source = source
        self.classifier = classifier
        self.config = config
        self.max_frames = max_frames
        self.max_fps = max_fps
        self.jpeg_quality = jpeg_quality
        self.counters = LiveCounters()
        self.status: collections.deque[str] = collections.deque(maxlen=500)
        self.new_status: list[str] = []
        self.jpeg: bytes | None = None
        self.frame_no = -1
        self.state = "new"  # new -> running -> done | stopped | failed
        self.error: str | None = None
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None

    def start(self) -> LiveSession:
        self.state = "running"
        self._thread = threading.Thread(target=self._work, name="masc-ui-live", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()

    def wait(self, timeout: float | None = None) -> None:
        if self._thread is not None:
            self._thread.join(timeout)

    @property
    def active(self) -> bool:
        return self.state == "running"

    def take_status(self) -> list[str]:
        """Status lines added since the last call."""
        with self._lock:
            out, self.new_status = self.new_status, []
        return out

    def _say(self, line: str) -> None:
        with self._lock:
            self.status.append(line)
            self.new_status.append(line)

    def _work(self) -> None:
        try:
            self._loop()
            self.state = "stopped" if self._stop.is_set() else "done"
        except MascError as err:
            self.error = str(err)
            self.state = "failed"
        except Exception as err:  # a bug in the library: show it, keep the server alive
            self.error = f"internal error: {type(err).__name__}: {err}"
            self.state = "failed"

    def _loop(self) -> None:
        import cv2
        import numpy as np

        from masc.scenario.detuav_config import DetUAVConfig
        from masc.vision.detector import CascadeDetector, DetectParams, Tracker
        from masc.vision.evaluate import match_frame
        from masc.vision.pipeline import annotate, classifier_path, tracker_params
        from masc.vision.sources import open_source
        from masc.vision.synth import read_sidecar

        cfg = self.config if self.config is not None else DetUAVConfig()
        detector = CascadeDetector(str(classifier_path(self.classifier)))
        tracker = Tracker(detector, tracker_params(cfg))
        src = open_source(self.source, self.max_frames)
        c = self.counters
        c.has_truth = src.has_truth
        self._say(f"source: {src.kind} {src.label}" + (" (with ground truth)" if src.has_truth else ""))
        # the evaluation's detector settings (masc.vision.pipeline.run_source / summarise)
        k_down = 2 if cfg.frame_320_240 else 1
        eval_params = DetectParams(cfg.scale_factor_s2, 1, cfg.min_size_px, cfg.max_size_px)
        min_score = cfg.min_neighbors_s2 + 1
        independent = False
        started = time.perf_counter()
        for fr in src.frames:
            if self._stop.is_set():
                self._say("stopped")
                break
            if src.kind == "folder" and fr.index == 0:  # unrelated images: no track across them
                gt = read_sidecar(Path(src.label) / fr.name)
                independent = bool(gt and gt.get("independent", False))
                if independent:
                    self._say("independent images: the tracker starts afresh on every image")
            if independent:
                tracker.reset()
            t0 = time.perf_counter()
            res = tracker.step(fr.image)
            c.processing_s += time.perf_counter() - t0
            ann = annotate(fr.image, res, fr.truth)
            ok, buf = cv2.imencode(".jpg", ann, [int(cv2.IMWRITE_JPEG_QUALITY), self.jpeg_quality])
            c.frames += 1
            if res.box is not None and res.detected:
                c.detections += 1
            if src.has_truth:
                truth = fr.truth or []
                gray = cv2.cvtColor(fr.image, cv2.COLOR_BGR2GRAY)
                if k_down > 1:
                    gray = cv2.resize(gray, (gray.shape[1] // 2, gray.shape[0] // 2), interpolation=cv2.INTER_AREA)
                boxes, scores = detector.detect(gray, eval_params)
                keep = np.asarray(scores) >= min_score
                tpk = match_frame(np.asarray(boxes)[keep] * k_down, np.asarray(scores)[keep], truth)
                c.tp += int(tpk.sum())
                c.fp += int((~tpk).sum())
                c.n_truth += len(truth)
                if truth:
                    c.truth_frames += 1
                    track_box = np.array([res.box], float) if res.box is not None else np.zeros((0, 4))
                    c.track_hits += int(match_frame(track_box, np.ones(len(track_box)), truth).any())
            c.fps = c.frames / max(time.perf_counter() - started, 1e-9)
            box = "none" if res.box is None else "(" + ", ".join(f"{v:.0f}" for v in res.box) + ")"
            self._say(f"frame {fr.index:4d} {fr.name}: stage S{res.stage}, {res.state}, box {box}")
            if ok:
                self.jpeg = buf.tobytes()
                self.frame_no = fr.index
            pause = 1.0 / self.max_fps - (time.perf_counter() - t0)
            if pause > 0:
                self._stop.wait(pause)
        self._say(f"end: {c.frames} frames, {c.detections} with a detection")
