"""The real-time parts of the pipeline: frames read ahead by a thread, stage 2 searching near the prediction first."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from masc.core.errors import InputFileError
from masc.vision.detector import DetectParams, KalmanTrack, Tracker, TrackerParams
from masc.vision.sources import Frame, prefetch


def _frames(n: int, fail_after: int | None = None, closed: list[bool] | None = None) -> Iterator[Frame]:
    try:
        for i in range(n):
            if fail_after is not None and i == fail_after:
                raise InputFileError(f"clip.avi: read {i} of the {n} frames expected")
            yield Frame(i, np.full((4, 4), i, np.uint8), f"clip#{i}", None)
    finally:
        if closed is not None:
            closed.append(True)


def test_prefetch_keeps_the_order_and_raises_the_sources_error_at_its_frame() -> None:
    assert [f.index for f in prefetch(_frames(25), depth=2)] == list(range(25))
    got: list[int] = []
    with pytest.raises(InputFileError, match="read 7 of the 10"):
        for f in prefetch(_frames(10, fail_after=7)):
            got.append(f.index)
    assert got == list(range(7))
    with pytest.raises(ValueError, match="depth"):
        next(prefetch(_frames(3), depth=0))


def test_closing_prefetch_early_stops_the_reader_and_closes_the_source() -> None:
    closed: list[bool] = []
    it = prefetch(_frames(10_000, closed=closed), depth=3)
    assert [next(it).index for _ in range(4)] == [0, 1, 2, 3]
    it.close()  # joins the reader thread
    assert closed == [True]


class _Scripted:
    """Stands in for a cascade: records the crops searched, finds a box only in crops larger than ``min_side``."""

    def __init__(self, min_side: int) -> None:
        self.min_side = min_side
        self.crops: list[tuple[int, int, int, int]] = []

    def detect_at(self, img: np.ndarray, p: DetectParams, x0: int, y0: int) -> tuple[np.ndarray, np.ndarray]:
        self.crops.append((x0, y0, img.shape[1], img.shape[0]))
        if img.ndim != 2:
            raise AssertionError("stage 2 must hand the cascade grey crops")
        if min(img.shape) < self.min_side:
            return np.zeros((0, 4)), np.zeros(0)
        return np.array([[300.0, 220.0, 40.0, 40.0]]), np.array([9.0])


def _tracker(det: Any) -> Tracker:
    tr = Tracker(det, TrackerParams())
    tr.track = KalmanTrack.start(np.array([300.0, 220.0, 40.0, 40.0]), 10.0, 4.0)
    return tr


def test_stage2_searches_near_the_prediction_first_and_widens_only_when_that_finds_nothing() -> None:
    frame = np.zeros((480, 640, 3), np.uint8)
    near = _Scripted(min_side=0)
    res = _tracker(near).step(frame)
    assert res.state == "tracking" and len(near.crops) == 1
    sd = KalmanTrack.start(np.zeros(4), 10.0, 4.0)
    sd.predict()
    # first region: 1.3 box sides plus half a predicted sd on each side, centred on the prediction
    assert near.crops[0][2] == pytest.approx(1.3 * 40 + sd.position_sd(), abs=2)
    wide = _Scripted(min_side=near.crops[0][2] + 5)
    res = _tracker(wide).step(frame)
    assert res.state == "tracking" and len(wide.crops) == 2
    assert wide.crops[1][2] == pytest.approx(2.0 * 40 + 6 * sd.position_sd(), abs=2)  # the whole region
    none = _Scripted(min_side=10_000)
    res = _tracker(none).step(frame)
    assert res.state == "coasting" and len(none.crops) == 2
