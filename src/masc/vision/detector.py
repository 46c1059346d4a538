"""Two-stage detection and image tracking of one quadrotor (layer 0 of the fusion: the image-plane filter).

Stage 1 (detection) runs the Haar cascade over the whole frame with the S1 parameters (scale factor,
minimum neighbours, window sizes ``minSizeHaarWindow..maxSizeHaarWindow``) and takes the detection with the
most neighbours. Stage 2 (tracking) predicts the target with a constant-velocity Kalman filter, searches
only a region of interest around the prediction with the S2 parameters and window sizes near the last box,
takes the detection nearest the prediction and corrects the filter; after ``max_misses`` frames without a
detection the tracker falls back to stage 1.

OpenCV groups the raw windows of each pass into clusters (``groupRectangles``: rectangles within 20 % of each
other, a cluster kept when it has more than ``minNeighbors`` members; its count is the detection's score). Two
clusters can still describe one target (a tight box and a larger one around it); :func:`suppress_overlaps`
keeps, best score first, only detections whose centre is outside every kept box and whose box contains no kept
centre. It only removes detections below a better one, so it commutes with a later threshold on the score.

Kalman filter (per frame, :math:`\\Delta t = 1` frame), state :math:`x = (c_x, c_y, v_x, v_y)` in pixels:

.. math:: x_{k+1} = F x_k + w,\\; F = \\begin{bmatrix} I & I \\\\ 0 & I \\end{bmatrix},\\;
          Q = q^2 \\begin{bmatrix} I/4 & I/2 \\\\ I/2 & I \\end{bmatrix};\\qquad
          z_k = H x_k + v,\\; H = [I\\;0],\\; R = \\sigma^2 I

with :math:`\\sigma` = ``M_TrackSigma`` (pixels) and :math:`q` = ``accel_px_frame2``. The region of interest is
the predicted box enlarged by ``roi_scale`` plus three standard deviations of the predicted position. It is
searched in two steps: first the predicted box enlarged by ``roi_scale_first`` (1.3) plus half a standard
deviation (``roi_sd_first``), where the target is in most frames, and only when that finds nothing the whole
region. The cascade's work grows with the area searched: a 20 px drone's full region is about 110 px square
(the steady-state prediction sd is 12 px at ``M_TrackSigma`` 10), the first one about 40 px. On development
videos half a sd beat one sd and none (success per size bin and median centre error). The box reported in a
frame is the detection when there is one, else the prediction (marked ``coasting``). Stage 2 converts only
its region to grey, not the whole frame. With ``single_thread_s2`` it runs OpenCV on one thread (its regions
are too small to gain from a second one, which measured 10 % slower on the shared 2-core machine) and leaves
the other core to the frame reader (:func:`masc.vision.sources.prefetch`); stage 1 keeps the thread count
OpenCV had when the tracker was made.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from masc.core.errors import InputFileError
from masc.vision.haar import check_cascade_xml

BoxArray = np.ndarray
"""Boxes ``(k, 4)`` float: ``x, y, w, h`` in pixels."""


@dataclass(frozen=True)
class DetectParams:
    """Parameters of one ``detectMultiScale`` pass. ``small_window_px`` > 0 scales the neighbour threshold
    down for windows smaller than it (:func:`neighbour_threshold`); 0 keeps one threshold for every size."""

    scale_factor: float = 1.05
    min_neighbors: int = 4
    min_size_px: int = 16
    max_size_px: int = 220
    small_window_px: int = 0
    min_neighbors_floor: int = 4


@dataclass(frozen=True)
class TrackerParams:
    s1: DetectParams = DetectParams(1.05, 15)
    s2: DetectParams = DetectParams(1.05, 4)
    sigma_px: float = 10.0
    accel_px_frame2: float = 4.0
    max_misses: int = 5
    roi_scale: float = 2.0
    size_ratio: float = 1.2
    downscale: int = 1
    roi_scale_first: float = 1.3
    roi_sd_first: float = 0.5
    roi_sd: float = 3.0
    single_thread_s2: bool = False


PART_RATIO = 2.0
"""A detection at most ``1 / PART_RATIO`` the side of a larger one that holds it is a part of that target."""


def neighbour_threshold(p: DetectParams, side_px: np.ndarray) -> np.ndarray:
    """Neighbours a detection of side ``side_px`` needs (kept when its count is above it).

    A drone of side :math:`s` is hit by fewer windows than a large one: the windows within OpenCV's grouping
    tolerance (about :math:`0.2 s`) at a pyramid step of 2 level pixels number about :math:`(0.2 s / 2)^2`
    per level below scale 2, so small drones reach fewer neighbours for the same evidence. With
    ``small_window_px`` :math:`s_0 > 0` the threshold is
    :math:`n(s) = \\max(n_{floor}, \\lceil n_{S} \\min(1, s / s_0) \\rceil)` (``n_S`` = ``min_neighbors``,
    ``n_floor`` = ``min_neighbors_floor``), else :math:`n_S` for every size.
    """
    side = np.asarray(side_px, float)
    if p.small_window_px <= 0:
        return np.full(side.shape, float(p.min_neighbors))
    scaled = np.ceil(p.min_neighbors * np.minimum(1.0, side / p.small_window_px))
    return np.maximum(scaled, float(min(p.min_neighbors_floor, p.min_neighbors)))


def merge_parts(boxes: BoxArray, scores: np.ndarray, ratio: float = PART_RATIO) -> tuple[BoxArray, np.ndarray]:
    """Merge part-detections into the target they belong to.

    A detection whose box lies inside a larger detection's box (within 10 % of the larger side) and whose side
    is at most ``1 / ratio`` of it is a part of that target (a rotor, an arm, the body found as a small drone):
    it is dropped, and the larger detection takes the higher of the two neighbour counts, so that a strong
    part no longer reports the target at a quarter of its size. Largest boxes are considered first, so a
    chain of parts merges into the outermost. Returns the kept boxes and their scores (the larger box's
    order).
    """
    b = np.asarray(boxes, float).reshape(-1, 4)
    sc = np.asarray(scores, float).reshape(-1).copy()
    alive = np.ones(len(b), bool)
    for j in np.argsort(-b[:, 2], kind="stable"):
        if not alive[j]:
            continue
        tol = 0.1 * b[j, 2]
        inside = (
            alive
            & (b[:, 2] * ratio <= b[j, 2])
            & (b[:, 0] >= b[j, 0] - tol)
            & (b[:, 1] >= b[j, 1] - tol)
            & (b[:, 0] + b[:, 2] <= b[j, 0] + b[j, 2] + tol)
            & (b[:, 1] + b[:, 3] <= b[j, 1] + b[j, 3] + tol)
        )
        inside[j] = False
        if inside.any():
            sc[j] = max(sc[j], float(sc[inside].max()))
            alive &= ~inside
    return b[alive], sc[alive]


def suppress_overlaps(boxes: BoxArray, scores: np.ndarray) -> np.ndarray:
    """Indices of the detections kept, best score first (stable for ties): a detection is dropped when its
    centre lies inside a kept box or a kept centre lies inside it. ``boxes`` (k, 4), ``scores`` (k,)."""
    order = np.argsort(-np.asarray(scores, float), kind="stable")
    b = np.asarray(boxes, float).reshape(-1, 4)
    c = b[:, :2] + b[:, 2:] / 2
    kept: list[int] = []
    for i in order:
        if kept:
            k = np.array(kept)
            inside = (
                (b[k, 0] <= c[i, 0])
                & (c[i, 0] <= b[k, 0] + b[k, 2])
                & (b[k, 1] <= c[i, 1])
                & (c[i, 1] <= b[k, 1] + b[k, 3])
            )
            contains = (
                (b[i, 0] <= c[k, 0])
                & (c[k, 0] <= b[i, 0] + b[i, 2])
                & (b[i, 1] <= c[k, 1])
                & (c[k, 1] <= b[i, 1] + b[i, 3])
            )
            if (inside | contains).any():
                continue
        kept.append(int(i))
    return np.array(kept, int)


class CascadeDetector:
    """A ``cv2.CascadeClassifier`` loaded from any OpenCV cascade XML."""

    def __init__(self, xml_path: str) -> None:
        self.path = str(xml_path)
        check_cascade_xml(self.path)  # says what is wrong; OpenCV only says "returned a result with an exception set"
        try:
            self.cc = cv2.CascadeClassifier(self.path)
        except (cv2.error, SystemError) as err:  # malformed XML surfaces as SystemError in the bindings
            raise InputFileError(f"{xml_path}: cannot load the classifier ({str(err).strip()[:200]})") from None
        if self.cc.empty():
            raise InputFileError(f"{xml_path}: not a loadable OpenCV cascade classifier (missing or corrupt)")
        w, h = self.cc.getOriginalWindowSize()
        self.window = (int(w), int(h))

    def detect(
        self, gray: np.ndarray, p: DetectParams, roi: tuple[int, int, int, int] | None = None
    ) -> tuple[BoxArray, np.ndarray]:
        """Detections (k, 4) in frame pixels and their neighbour counts (k,), best first.

        OpenCV groups the raw windows at ``minNeighbors 1``; parts are merged into their target
        (:func:`merge_parts`), overlapping clusters of one target into the best (:func:`suppress_overlaps`), and
        only then is the neighbour threshold applied (:func:`neighbour_threshold`, per detection size). Since
        every threshold comes last, one pass at ``min_neighbors 1`` thresholded afterwards gives the same
        detections as a pass at the higher threshold."""
        if roi is None:
            return self.detect_at(gray, p, 0, 0)
        x0, y0, x1, y1 = roi
        return self.detect_at(gray[y0:y1, x0:x1], p, x0, y0)

    def detect_at(self, img: np.ndarray, p: DetectParams, x0: int, y0: int) -> tuple[BoxArray, np.ndarray]:
        """:meth:`detect` on a crop ``img`` whose top-left corner is at ``(x0, y0)`` of the frame."""
        lo = max(p.min_size_px, self.window[0])
        hi = max(p.max_size_px, lo)
        if img.shape[0] < lo or img.shape[1] < lo:
            return np.zeros((0, 4)), np.zeros(0)
        rects, counts = self.cc.detectMultiScale2(
            img, p.scale_factor, 1 if p.min_neighbors > 0 else 0, 0, (lo, lo), (hi, hi)
        )
        if len(rects) == 0:
            return np.zeros((0, 4)), np.zeros(0)
        boxes = np.asarray(rects, float).reshape(-1, 4)
        scores = np.asarray(counts, float).reshape(-1)
        boxes[:, 0] += x0
        boxes[:, 1] += y0
        boxes, scores = merge_parts(boxes, scores)
        keep = suppress_overlaps(boxes, scores)
        boxes, scores = boxes[keep], scores[keep]
        passed = scores > neighbour_threshold(p, boxes[:, 2])
        return boxes[passed], scores[passed]


_F = np.array([[1.0, 0, 1, 0], [0, 1, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]])
_G = np.array([[0.5, 0], [0, 0.5], [1, 0], [0, 1]])
_GGT = _G @ _G.T


@dataclass
class KalmanTrack:
    """Constant-velocity Kalman filter on the box centre, and a smoothed box size."""

    x: np.ndarray
    P: np.ndarray
    size: float
    sigma_px: float
    accel: float

    @classmethod
    def start(cls, box: np.ndarray, sigma_px: float, accel: float) -> KalmanTrack:
        c = np.array([box[0] + box[2] / 2, box[1] + box[3] / 2, 0.0, 0.0])
        P = np.diag([sigma_px**2, sigma_px**2, 100.0, 100.0])
        return cls(c, P, float(box[2]), sigma_px, accel)

    def predict(self) -> None:
        self.x = _F @ self.x
        self.P = _F @ self.P @ _F.T + self.accel**2 * _GGT

    def update(self, box: np.ndarray) -> None:
        z = np.array([box[0] + box[2] / 2, box[1] + box[3] / 2])
        S = self.P[:2, :2] + self.sigma_px**2 * np.eye(2)  # H P H^T + R with H = [I 0]
        K = self.P[:, :2] @ np.linalg.inv(S)  # P H^T S^-1
        self.x = self.x + K @ (z - self.x[:2])
        self.P = self.P - K @ self.P[:2, :]  # (I - K H) P
        self.size = 0.5 * self.size + 0.5 * float(box[2])

    def box(self) -> np.ndarray:
        return np.array([self.x[0] - self.size / 2, self.x[1] - self.size / 2, self.size, self.size])

    def position_sd(self) -> float:
        return float(np.sqrt(max(self.P[0, 0], self.P[1, 1])))


@dataclass
class FrameResult:
    """What the tracker did in one frame (boxes in the input frame's pixels)."""

    stage: int
    box: np.ndarray | None
    detected: bool
    coasting: bool
    state: str
    detections: BoxArray = field(default_factory=lambda: np.zeros((0, 4)))
    scores: np.ndarray = field(default_factory=lambda: np.zeros(0))
    filtered: np.ndarray | None = None


class Tracker:
    """Stage 1 / stage 2 detector-tracker of one target."""

    def __init__(self, detector: CascadeDetector, params: TrackerParams | None = None) -> None:
        self.detector = detector
        self.p = params or TrackerParams()
        self.track: KalmanTrack | None = None
        self.misses = 0
        self.threads = cv2.getNumThreads()

    def reset(self) -> None:
        self.track = None
        self.misses = 0

    def _stage1(self, gray: np.ndarray) -> FrameResult:
        boxes, scores = self.detector.detect(gray, self.p.s1)
        if len(boxes):
            self.track = KalmanTrack.start(boxes[0], self.p.sigma_px, self.p.accel_px_frame2)
            self.misses = 0
            return FrameResult(1, boxes[0].copy(), True, False, "acquired", boxes, scores, self.track.box())
        return FrameResult(1, None, False, False, "searching", boxes, scores)

    def _stage2(self, frame: np.ndarray) -> FrameResult:
        """Search around the prediction in ``frame`` (grey, or BGR: only the searched crops are converted)."""
        tr = self.track
        assert tr is not None
        tr.predict()
        pred = tr.box()
        h, w = frame.shape[:2]
        cx, cy = tr.x[0], tr.x[1]
        sd = tr.position_sd()
        s2 = DetectParams(
            self.p.s2.scale_factor,
            self.p.s2.min_neighbors,
            max(self.p.s1.min_size_px, int(tr.size / self.p.size_ratio)),
            min(self.p.s1.max_size_px, int(np.ceil(tr.size * self.p.size_ratio))),
        )
        boxes, scores = np.zeros((0, 4)), np.zeros(0)
        searched: tuple[int, int, int, int] | None = None
        first = (min(self.p.roi_scale_first, self.p.roi_scale), min(self.p.roi_sd_first, self.p.roi_sd))
        for scale, n_sd in (first, (self.p.roi_scale, self.p.roi_sd)):
            half = scale * tr.size / 2 + n_sd * sd
            roi = (int(max(cx - half, 0)), int(max(cy - half, 0)), int(min(cx + half, w)), int(min(cy + half, h)))
            if roi == searched or roi[2] <= roi[0] or roi[3] <= roi[1]:
                continue
            searched = roi
            x0, y0, x1, y1 = roi
            crop = frame[y0:y1, x0:x1]
            if crop.ndim == 3:
                crop = cv2.cvtColor(crop, cv2.COLOR_BGR2GRAY)
            boxes, scores = self.detector.detect_at(crop, s2, x0, y0)
            if len(boxes):
                break
        if len(boxes):
            centres = boxes[:, :2] + boxes[:, 2:] / 2
            d = np.hypot(centres[:, 0] - cx, centres[:, 1] - cy)
            best = int(np.argmin(d))
            tr.update(boxes[best])
            self.misses = 0
            return FrameResult(2, boxes[best].copy(), True, False, "tracking", boxes, scores, tr.box())
        self.misses += 1
        if self.misses > self.p.max_misses:
            self.reset()
            return FrameResult(2, None, False, False, "lost", boxes, scores)
        return FrameResult(2, pred, False, True, "coasting", boxes, scores, pred)

    def step(self, frame: np.ndarray) -> FrameResult:
        """Process one frame (BGR or grey)."""
        k = self.p.downscale
        if k > 1 or self.track is None or frame.ndim == 2:
            gray = frame if frame.ndim == 2 else cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
        else:
            gray = frame  # stage 2 at full size converts only the crops it searches
        if k > 1:
            gray = cv2.resize(gray, (gray.shape[1] // k, gray.shape[0] // k), interpolation=cv2.INTER_AREA)
        if self.track is None:
            res = self._stage1(gray)
        elif self.p.single_thread_s2:
            cv2.setNumThreads(1)
            try:
                res = self._stage2(gray)
            finally:
                cv2.setNumThreads(self.threads)
        else:
            res = self._stage2(gray)
        if k > 1:
            res.detections = res.detections * k
            if res.box is not None:
                res.box = res.box * k
            if res.filtered is not None:
                res.filtered = res.filtered * k
        return res
