"""Overlapping clusters of one target are merged into the best one; separate targets stay."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.vision.detector import suppress_overlaps


def test_a_larger_box_around_a_detection_is_suppressed_and_separate_ones_kept() -> None:
    boxes = np.array([[100, 100, 40, 40], [92, 95, 60, 60], [300, 100, 40, 40], [138, 100, 40, 40]], float)
    scores = np.array([12.0, 6.0, 5.0, 3.0])
    keep = suppress_overlaps(boxes, scores)
    # box 1 contains box 0's centre; box 3 touches box 0 but neither centre is inside the other
    assert keep.tolist() == [0, 2, 3]
    # the better one wins, whichever order they come in
    assert suppress_overlaps(boxes[[1, 0]], scores[[1, 0]]).tolist() == [1]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 600), st.floats(0, 440), st.floats(16, 120), st.integers(2, 40)), max_size=12))
def test_suppression_commutes_with_a_score_threshold(dets: list[tuple[float, float, float, int]]) -> None:
    boxes = np.array([[x, y, s, s] for x, y, s, _ in dets], float).reshape(-1, 4)
    scores = np.array([n for *_, n in dets], float)
    kept = set(suppress_overlaps(boxes, scores).tolist())
    for thr in (5, 16):
        idx = np.nonzero(scores >= thr)[0]
        after = {int(idx[i]) for i in suppress_overlaps(boxes[idx], scores[idx])}
        assert after == {i for i in kept if scores[i] >= thr}
    # no kept pair has a centre inside the other's box
    k = sorted(kept)
    c = boxes[:, :2] + boxes[:, 2:] / 2
    for i in k:
        for j in k:
            if i != j:
                inside = (
                    boxes[j, 0] <= c[i, 0] <= boxes[j, 0] + boxes[j, 2]
                    and boxes[j, 1] <= c[i, 1] <= boxes[j, 1] + boxes[j, 3]
                )
                assert not inside


def test_a_part_inside_a_larger_detection_is_merged_into_it() -> None:
    from masc.vision.detector import merge_parts

    drone = [100.0, 100.0, 120.0, 120.0]
    rotor = [110.0, 112.0, 31.0, 31.0]  # 0.26 x the drone, inside it, and stronger
    near = [95.0, 98.0, 80.0, 80.0]  # inside too but 0.67 x: a tight box, not a part (left to suppress_overlaps)
    other = [400.0, 100.0, 30.0, 30.0]
    boxes = np.array([rotor, drone, near, other])
    scores = np.array([30.0, 9.0, 7.0, 12.0])
    kept, ks = merge_parts(boxes, scores)
    assert kept.tolist() == [drone, near, other]
    assert ks.tolist() == [30.0, 7.0, 12.0]  # the target takes the part's count
    # a box that sticks out of the larger one is not its part
    out, _ = merge_parts(np.array([drone, [200.0, 200.0, 40.0, 40.0]]), np.array([5.0, 9.0]))
    assert len(out) == 2


def test_neighbour_threshold_scales_below_the_small_window() -> None:
    from masc.vision.detector import DetectParams, neighbour_threshold

    flat = DetectParams(1.05, 15)
    assert neighbour_threshold(flat, np.array([16.0, 200.0])).tolist() == [15.0, 15.0]
    p = DetectParams(1.05, 15, small_window_px=40, min_neighbors_floor=4)
    assert neighbour_threshold(p, np.array([16.0, 20.0, 40.0, 100.0])).tolist() == [6.0, 8.0, 15.0, 15.0]
    p2 = DetectParams(1.05, 15, small_window_px=200, min_neighbors_floor=4)
    assert neighbour_threshold(p2, np.array([16.0])).tolist() == [4.0]  # never below the floor
