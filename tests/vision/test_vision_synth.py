"""Synthetic scenes: seeded, boxes inside the frame and on the drone, sidecars, MJPG video."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from masc.core.rng import make_rng
from masc.vision import synth


def test_frames_are_reproducible_from_the_seed() -> None:
    a, ba = synth.random_frame(make_rng(3), 320, 240)
    b, bb = synth.random_frame(make_rng(3), 320, 240)
    c, _ = synth.random_frame(make_rng(4), 320, 240)
    assert np.array_equal(a, b) and ba == bb
    assert not np.array_equal(a, c)


def test_boxes_are_inside_and_the_drone_is_in_its_box() -> None:
    rng = make_rng(8)
    for _ in range(5):
        pose = synth.random_pose(rng, 100.0, 80.0, float(rng.uniform(16, 120)))
        bg = np.full((200, 220, 3), 220.0, np.float32)
        img = bg.copy()
        synth.composite(img, pose)
        diff = np.abs(img - bg).sum(axis=2) > 30
        ys, xs = np.nonzero(diff)
        x, y, w, h = pose.box()
        assert xs.min() >= x - 2 and xs.max() <= x + w + 2
        assert ys.min() >= y - 2 and ys.max() <= y + h + 2
        assert max(xs.max() - xs.min(), ys.max() - ys.min()) >= 0.85 * pose.size_px  # box is tight on the span
    _, boxes = synth.random_frame(make_rng(1), 640, 480, (2, 2), (16, 120))
    for x, y, w, h in boxes:
        assert 0 <= x and 0 <= y and x + w <= 640 and y + h <= 480


def test_video_and_sidecar(tmp_path: Path) -> None:
    spec = synth.VideoSpec(n_frames=12, width=320, height=240, absent=(5, 8))
    boxes = synth.write_video(tmp_path / "v.avi", spec, make_rng(2))
    cap = cv2.VideoCapture(str(tmp_path / "v.avi"))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 12
    assert int(cap.get(cv2.CAP_PROP_FOURCC)) == cv2.VideoWriter_fourcc(*"MJPG")
    cap.release()
    gt = synth.read_sidecar(tmp_path / "v.avi")
    assert gt is not None and len(gt["frames"]) == 12
    assert [len(f) for f in gt["frames"]] == [1] * 5 + [0] * 3 + [1] * 4
    assert gt["frames"][0] == [list(boxes[0][0])]
