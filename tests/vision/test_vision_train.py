"""The trainer's cascade shape: per-stage limits, one-stump rejector stages, bootstrapped negatives."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import cv2
import numpy as np
import pytest

from masc.core.rng import make_rng
from masc.vision import haar, train

SHAPED = {
    "n_stages": 4,
    "stage_max_weak": (1, 1),
    "stage_hit_rate": (0.99, 0.99),
    "stage_features": (2000, 2000),
    "seed": 7,
}


@pytest.fixture(scope="module")
def shaped(tmp_path_factory: pytest.TempPathFactory) -> tuple[train.Preset, haar.Cascade, Path, train.TrainReport]:
    p = train.preset("tiny", **SHAPED)
    cascade, report = train.train(p)
    path = tmp_path_factory.mktemp("shaped") / "shaped.xml"
    haar.write_cascade(cascade, path)
    return p, cascade, path, report


def test_preset_limits_fall_back_to_the_defaults() -> None:
    p = train.preset("tiny", stage_max_weak=(1, 4), stage_false_alarm=(0.7,), stage_features=(50,))
    assert p.limits(0) == (1, 0.7, p.min_hit_rate, 50)
    assert p.limits(1) == (4, p.max_false_alarm, p.min_hit_rate, p.n_features)
    assert p.limits(5) == (p.max_weak, p.max_false_alarm, p.min_hit_rate, p.n_features)


def test_per_stage_limits_are_respected_in_the_written_xml(
    shaped: tuple[train.Preset, haar.Cascade, Path, train.TrainReport],
) -> None:
    p, _, path, report = shaped
    stages = ET.parse(path).getroot().findall("cascade/stages/_")
    assert len(stages) == p.n_stages
    for s, node in enumerate(stages):
        cap, _, hit, _ = p.limits(s)
        n = len(node.findall("weakClassifiers/_"))
        assert n == int(node.findtext("maxWeakCount") or -1)
        assert 1 <= n <= cap
        assert report.stages[s]["n_weak"] == n and report.stages[s]["max_weak"] == cap
        assert report.stages[s]["hit_rate"] >= hit
    assert [len(node.findall("weakClassifiers/_")) for node in stages[:2]] == [1, 1]


def test_rejector_stage_keeps_the_hit_rate_and_rejects_the_most() -> None:
    rng = np.random.default_rng(3)
    n_pos, n_neg = 1000, 2000
    vals = rng.normal(0.0, 1.0, (3, n_pos + n_neg)).astype(np.float32)
    vals[1, n_pos:] -= 4.0  # feature 1: negatives lie low -> reject h < t
    vals[2, n_pos:] += 2.5  # feature 2: negatives lie high, but less apart
    stage, info = train.rejector_stage(vals, n_pos, 0.99)
    assert int(stage.feature[0]) == 1
    assert (float(stage.left[0]), float(stage.right[0]), stage.threshold) == (-1.0, 1.0, 0.0)
    kept = vals[1, :n_pos] >= stage.split[0]
    assert kept.mean() >= 0.99 and info["hit_rate"] == pytest.approx(kept.mean())
    fa = float(np.mean(vals[1, n_pos:] >= stage.split[0]))
    assert info["false_alarm"] == pytest.approx(fa) and fa < 0.15
    # one-sided the other way: negate the values
    stage2, info2 = train.rejector_stage(-vals, n_pos, 0.99)
    assert int(stage2.feature[0]) == 1 and (float(stage2.left[0]), float(stage2.right[0])) == (1.0, -1.0)
    assert info2["hit_rate"] >= 0.99 and info2["false_alarm"] == pytest.approx(fa, abs=2e-3)


def test_bootstrapped_negatives_pass_the_earlier_stages_and_the_next_stage_rejects_them(
    shaped: tuple[train.Preset, haar.Cascade, Path, train.TrainReport],
) -> None:
    p, cascade, _, report = shaped
    frames = train.MiningFrames(p, make_rng(77), 4)
    for s in (1, 2):
        head = haar.Cascade(cascade.width, cascade.height, cascade.features, cascade.stages[:s])
        neg, _ = train.mine_negatives(head, p, 400, frames)
        assert len(neg) >= 200
        assert haar.evaluate_patches(head, neg)[0].all()  # every one is accepted by stages 0..s-1
        nxt = haar.Cascade(cascade.width, cascade.height, cascade.features, cascade.stages[: s + 1])
        still = haar.evaluate_patches(nxt, neg)[0].mean()
        assert still < 0.97  # stage s rejects a share of them (on unseen frames)
        assert still == pytest.approx(report.stages[s]["false_alarm"], abs=0.2)


def test_opencv_decides_like_our_evaluator_on_rejector_stages(
    shaped: tuple[train.Preset, haar.Cascade, Path, train.TrainReport],
) -> None:
    p, cascade, path, _ = shaped
    cc = cv2.CascadeClassifier(str(path))
    rng = make_rng(5)
    pats = np.concatenate(
        [
            train.make_positives(p, 120, rng),
            train.mine_negatives(haar.Cascade(16, 16), p, 300, train.MiningFrames(p, rng, 3))[0],
        ]
    )
    for k in (1, 2, len(cascade.stages)):
        head = haar.Cascade(16, 16, cascade.features, cascade.stages[:k])
        sub = path.with_name(f"head{k}.xml")
        haar.write_cascade(head, sub)
        cc = cv2.CascadeClassifier(str(sub))
        ours = haar.evaluate_patches(head, pats)[0]
        theirs = np.array([len(cc.detectMultiScale(q, 1.1, 0, 0, (16, 16), (16, 16))) > 0 for q in pats])
        assert 0.05 < ours.mean() < 0.99
        assert np.array_equal(ours, theirs)
