"""Our cascade trainer's XML loads in cv2.CascadeClassifier and cv2 decides exactly as our evaluator."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from masc.core.rng import make_rng
from masc.vision import haar, train


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> tuple[haar.Cascade, Path, train.TrainReport]:
    cascade, report = train.train(train.preset("tiny"))
    path = tmp_path_factory.mktemp("cascade") / "tiny.xml"
    haar.write_cascade(cascade, path)
    return cascade, path, report


def _patches(n_pos: int = 150, n_neg: int = 350) -> np.ndarray:
    p = train.preset("tiny")
    rng = make_rng(99)
    pos = train.make_positives(p, n_pos, rng)
    neg, _ = train.mine_negatives(haar.Cascade(16, 16), p, n_neg, train.MiningFrames(p, rng, 3))
    return np.concatenate([pos, neg])


def test_trained_stages_meet_their_targets(tiny: tuple[haar.Cascade, Path, train.TrainReport]) -> None:
    cascade, _, report = tiny
    assert len(cascade.stages) == 3
    for st in report.stages:
        assert st["hit_rate"] >= 0.995
    assert report.final_hit_rate > 0.9
    assert report.final_false_alarm < 0.05  # three stages of <= 0.4 each, on unseen frames


def test_xml_loads_in_opencv_and_decisions_match_ours(tiny: tuple[haar.Cascade, Path, train.TrainReport]) -> None:
    cascade, path, _ = tiny
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty()
    assert tuple(cc.getOriginalWindowSize()) == (16, 16)
    pats = _patches()
    ours, _, _ = haar.evaluate_patches(cascade, pats)
    theirs = np.array([len(cc.detectMultiScale(p, 1.1, 0, 0, (16, 16), (16, 16))) > 0 for p in pats])
    assert 0.1 < ours.mean() < 0.9  # both decisions occur
    assert np.array_equal(ours, theirs)


def test_xml_round_trip_keeps_every_decision(tiny: tuple[haar.Cascade, Path, train.TrainReport]) -> None:
    cascade, path, _ = tiny
    again = haar.read_cascade(path)
    pats = _patches(40, 80)
    assert np.array_equal(haar.evaluate_patches(cascade, pats)[0], haar.evaluate_patches(again, pats)[0])


def test_flat_windows_are_rejected_like_opencv(tiny: tuple[haar.Cascade, Path, train.TrainReport]) -> None:
    cascade, _, _ = tiny
    flat = np.full((1, 16, 16), 128, np.uint8)
    low = (128 + 8 * (np.indices((16, 16)).sum(0) % 2)).astype(np.uint8)[None]  # sigma 4 grey levels
    assert not haar.evaluate_patches(cascade, flat)[0][0]
    assert not haar.evaluate_patches(cascade, low)[0][0]


def test_feature_matrix_equals_direct_rect_sums() -> None:
    rng = np.random.default_rng(0)
    p = rng.integers(0, 256, (5, 16, 16)).astype(np.uint8)
    feats = haar.generate_features(16, 16)[::997]
    vals = haar.feature_matrix(feats, 16, 16)
    ii, _ = haar.integrals(p)
    raw = ii.reshape(5, -1).astype(np.float32) @ vals
    for j, f in enumerate(feats):
        direct = sum(wt * p[:, y : y + h, x : x + w].astype(float).sum(axis=(1, 2)) for x, y, w, h, wt in f.rects)
        np.testing.assert_allclose(raw[:, j], direct, rtol=1e-6, atol=1e-3)


def test_training_is_reproducible_from_the_preset(tiny: tuple[haar.Cascade, Path, train.TrainReport]) -> None:
    cascade, path, _ = tiny
    again, _ = train.train(train.preset("tiny"))
    assert haar.cascade_to_xml(again) == path.read_text(encoding="utf-8")
