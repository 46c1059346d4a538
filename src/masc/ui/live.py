"""Live VisDet view: the vision library's detector-tracker over a source, frame by frame, for the page to stream.

A :class:`LiveSession` runs in a worker thread and calls the same library functions as ``masc vision run``
(``masc.vision.sources.open_source``, ``masc.vision.detector.Tracker.step``, ``masc.vision.pipeline.annotate``
and ``masc.vision.evaluate.match_frame``); it keeps only what the page shows: the latest annotated frame as
JPEG, the status lines (stage, state, box per frame) and the counters (frames, fps, frames with a detection,
true/false positives and misses of the tracker's box against the ground truth, precision, recall). It writes
nothing: the run folder comes from the page's Run (``execute``).
"""

from __future__ import annotations

import collections
import threading
import time
from dataclasses import dataclass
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
    fn: int = 0
    has_truth: bool = False

    @property
    def processing_fps(self) -> float:
        """Frames per second of the detector-tracker alone (the shown rate is paced for viewing)."""
        return self.frames / self.processing_s if self.processing_s > 0 else 0.0

    @property
    def precision(self) -> float | None:
        return self.tp / (self.tp + self.fp) if self.has_truth and self.tp + self.fp else None

    @property
    def recall(self) -> float | None:
        return self.tp / (self.tp + self.fn) if self.has_truth and self.tp + self.fn else None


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

        from masc.vision.detector import CascadeDetector, Tracker
        from masc.vision.evaluate import match_frame
        from masc.vision.pipeline import annotate, classifier_path, tracker_params
        from masc.vision.sources import open_source

        tracker = Tracker(CascadeDetector(str(classifier_path(self.classifier))), tracker_params(self.config))
        src = open_source(self.source, self.max_frames)
        c = self.counters
        c.has_truth = src.has_truth
        self._say(f"source: {src.kind} {src.label}" + (" (with ground truth)" if src.has_truth else ""))
        started = time.perf_counter()
        for fr in src.frames:
            if self._stop.is_set():
                self._say("stopped")
                break
            t0 = time.perf_counter()
            res = tracker.step(fr.image)
            c.processing_s += time.perf_counter() - t0
            ann = annotate(fr.image, res, fr.truth)
            ok, buf = cv2.imencode(".jpg", ann, [int(cv2.IMWRITE_JPEG_QUALITY), self.jpeg_quality])
            c.frames += 1
            if res.box is not None and res.detected:
                c.detections += 1
            if fr.truth is not None:
                dets = np.array([res.box], float) if res.box is not None and res.detected else np.zeros((0, 4))
                tp = int(match_frame(dets, np.ones(len(dets)), fr.truth).sum())
                c.tp += tp
                c.fp += len(dets) - tp
                c.fn += len(fr.truth) - tp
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
