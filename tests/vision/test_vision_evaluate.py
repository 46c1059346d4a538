"""Our evaluation: matching, precision/recall, AP50 and tracking metrics on hand-made cases."""

from __future__ import annotations

import numpy as np
import pytest

from masc.vision.evaluate import average_precision, detection_metrics, match_frame, tracking_metrics


def test_match_needs_iou_half_and_matches_each_truth_once() -> None:
    truth = [[10.0, 10.0, 20.0, 20.0]]
    dets = np.array([[10.0, 10.0, 20.0, 20.0], [11.0, 11.0, 20.0, 20.0], [40.0, 40.0, 20.0, 20.0]])
    tp = match_frame(dets, np.array([3.0, 5.0, 9.0]), truth)
    assert tp.tolist() == [False, True, False]  # highest-scoring overlapping box takes the truth


def test_ap_perfect_and_ranked() -> None:
    ap, _, _ = average_precision(np.array([3.0, 2.0, 1.0]), np.array([True, True, True]), 3)
    assert ap == pytest.approx(1.0)
    # a false positive ranked first: precision 1/2 at recall 1/2, then 2/3 at recall 1
    ap, rec, prec = average_precision(np.array([3.0, 2.0, 1.0]), np.array([False, True, True]), 2)
    assert ap == pytest.approx(0.5 * 2 / 3 + 0.5 * 2 / 3)
    assert rec.tolist() == [0.0, 0.5, 1.0]


def test_detection_metrics_counts() -> None:
    frames = [
        (np.array([[0.0, 0.0, 10.0, 10.0]]), np.array([5.0]), [[0.0, 0.0, 10.0, 10.0]]),
        (np.array([[50.0, 50.0, 10.0, 10.0]]), np.array([2.0]), []),
        (np.zeros((0, 4)), np.zeros(0), [[5.0, 5.0, 10.0, 10.0]]),
    ]
    m = detection_metrics(frames)
    assert m["precision"] == pytest.approx(0.5) and m["recall"] == pytest.approx(0.5)
    assert m["fp_per_frame"] == pytest.approx(1 / 3)
    m3 = detection_metrics(frames, min_score=3.0)
    assert m3["precision"] == 1.0 and m3["fp_per_frame"] == 0.0


def test_tracking_metrics() -> None:
    truth = [[[0.0, 0.0, 10.0, 10.0]], [[0.0, 0.0, 10.0, 10.0]], [], [[0.0, 0.0, 10.0, 10.0]]]
    boxes = [np.array([1.0, 0.0, 10.0, 10.0]), None, np.array([0.0, 0.0, 5.0, 5.0]), np.array([6.0, 0, 10, 10])]
    m = tracking_metrics(boxes, truth)
    assert m["frames_with_target"] == 3 and m["false_track_frames"] == 1
    assert m["success_rate"] == pytest.approx(1 / 3)
    assert m["median_centre_error_px"] == pytest.approx(3.5)
