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


def _mutations(text: str) -> dict[str, tuple[str, str]]:
    """Named damaged copies of a cascade XML and the words the error must contain."""
    first_node = text.index("<internalNodes>") + len("<internalNodes>")
    return {
        "truncated": (text[: len(text) // 2], "not a valid XML file"),
        "stage count": (text.replace("<stageNum>", "<stageNum>9", 1), "stageNum says"),
        "weak count": (
            text.replace("<maxWeakCount>1</maxWeakCount>", "<maxWeakCount>3</maxWeakCount>", 1),
            "stage 0: maxWeakCount says 3",
        ),
        "not a number": (text[:first_node] + "0 -1 x" + text[first_node + 6 :], "is not a number"),
        "feature index": (
            text[:first_node] + "0 -1 999999 " + text[first_node:].split(" ", 3)[3],
            "feature index 999999",
        ),
        "no features": (
            text[: text.index("<features>")] + "<features></features></cascade></opencv_storage>",
            "no features",
        ),
        "rect outside": (
            text.replace("<rects><_>", "<rects><_>30 30 ", 1).replace("30 30 0 ", "30 30 ", 1),
            "feature 0",
        ),
        "wrong stage type": (text.replace("<stageType>BOOST", "<stageType>TREE"), "stageType must be BOOST"),
        "entity": ('<?xml version="1.0"?><!DOCTYPE x [<!ENTITY a "aaaa">]>' + text.split("?>", 1)[1], "entities"),
        "wrong root": (text.replace("opencv_storage", "storage"), "root element is <storage>"),
        "nan threshold": (
            text.replace("<stageThreshold>", "<stageThreshold>nan", 1).replace("nan0", "nan", 1),
            "finite",
        ),
    }


def test_malformed_cascade_xml_says_what_is_wrong(tmp_path: Path) -> None:
    from masc.core.errors import InputFileError
    from masc.vision.detector import CascadeDetector
    from masc.vision.pipeline import classifier_path

    good = classifier_path("sky").read_text(encoding="utf-8")
    haar.check_cascade_xml(classifier_path("sky"))  # the shipped ones pass
    for name, (text, words) in _mutations(good).items():
        p = tmp_path / f"{name.replace(' ', '_')}.xml"
        p.write_text(text, encoding="utf-8")
        with pytest.raises(InputFileError) as err:
            CascadeDetector(str(p))
        msg = str(err.value)
        assert words in msg and p.name in msg and "exception set" not in msg, (name, msg)


def test_randomly_damaged_cascades_load_or_fail_clearly(tmp_path: Path) -> None:
    from masc.core.errors import InputFileError
    from masc.vision.detector import CascadeDetector
    from masc.vision.pipeline import classifier_path

    good = classifier_path("sky").read_text(encoding="utf-8")
    rng = np.random.default_rng(17)
    loaded = failed = 0
    for k in range(40):
        chars = list(good)
        for _ in range(int(rng.integers(1, 4))):
            i = int(rng.integers(len(chars)))
            chars[i] = str(rng.choice(list("0123456789<>/_ -.xe")))
        p = tmp_path / f"m{k}.xml"
        p.write_text("".join(chars), encoding="utf-8")
        try:
            CascadeDetector(str(p))
            loaded += 1
        except InputFileError as err:
            assert "exception set" not in str(err) and p.name in str(err)
            failed += 1
    assert loaded + failed == 40 and failed > 0
