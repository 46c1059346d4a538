"""Detector-tracker with the shipped outdoor classifier on synthetic videos."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from masc.core.rng import make_rng
from masc.scenario.detuav_config import DetUAVConfig
from masc.vision import pipeline, synth
from masc.vision.detector import CascadeDetector, DetectParams, Tracker, TrackerParams


@pytest.fixture(scope="module")
def video(tmp_path_factory: pytest.TempPathFactory) -> Path:
    p = tmp_path_factory.mktemp("video") / "clip.avi"
    synth.write_video(
        p, synth.VideoSpec(n_frames=45, size_px=(30.0, 50.0), absent=(15, 25), background="sky"), make_rng(31)
    )
    return p


def test_detect_track_lose_reacquire(video: Path, tmp_path: Path) -> None:
    rr, m = pipeline.run_source(video, pipeline.classifier_path("outdoor"), DetUAVConfig(), tmp_path)
    states = [r.state for r in rr.results]
    stages = [r.stage for r in rr.results]
    first = states.index("acquired")
    assert first < 5  # detected in the first frames by stage 1
    assert stages[first + 1 : 15].count(2) == len(stages[first + 1 : 15])  # then tracked by stage 2
    assert "lost" in states[15:25]  # the drone hides at frame 15: coasting, then lost after max_misses
    lost_at = 15 + states[15:].index("lost")
    assert all(s == "coasting" for s in states[15:lost_at])
    reacq = [i for i, s in enumerate(states) if s == "acquired" and i > lost_at]
    assert reacq and reacq[0] < 30  # stage 1 finds it again soon after it reappears at frame 25
    assert m["losses"] >= 1 and m["reacquisitions"] >= 2
    visible = [i for i in range(45) if rr.truth[i] and rr.results[i].detected]
    assert len(visible) >= 28
    assert (tmp_path / "annotated.avi").is_file() and (tmp_path / "tracks.csv").is_file()


def test_320x240_shrinks_small_drones_below_the_minimum_window(tmp_path: Path) -> None:
    """bFrame_320_240 halves the frame: a 24 px drone becomes 12 px, below the 16 px Haar window, and is lost;
    a 48 px drone (24 px after halving) is still found. Small targets need the 640x480 mode."""
    det = CascadeDetector(str(pipeline.classifier_path("outdoor")))
    found = {}
    for size in (24.0, 48.0):
        rng = make_rng(5)
        bg = synth.make_background(rng, 640, 480, "sky")
        pose = synth.DronePose(300.0, 200.0, size, yaw_deg=30.0, elevation_deg=15.0, design="quad_x", grey=30.0)
        img = synth.render_frame(bg, [pose], rng, blur_px=0.3, noise=1.5)
        for small in (False, True):
            tr = Tracker(det, TrackerParams(s1=DetectParams(1.05, 3), downscale=2 if small else 1))
            res = tr.step(img)
            hit = res.box is not None and synth.iou(tuple(res.box), pose.box()) >= 0.5  # type: ignore[arg-type]
            found[(size, small)] = hit
    assert found[(24.0, False)] and not found[(24.0, True)]
    assert found[(48.0, False)] and found[(48.0, True)]


def test_any_cascade_xml_can_be_loaded_and_bad_ones_are_clear_errors(tmp_path: Path) -> None:
    from masc.core.errors import InputFileError

    for name in ("outdoor", "outdoor-small", "sky"):
        assert CascadeDetector(str(pipeline.classifier_path(name))).window == (16, 16)
    bad = tmp_path / "bad.xml"
    bad.write_text("<opencv_storage><cascade>nonsense", encoding="utf-8")
    with pytest.raises(InputFileError, match="bad.xml"):
        CascadeDetector(str(bad))
    with pytest.raises(InputFileError, match="classifier not found"):
        pipeline.classifier_path(str(tmp_path / "none.xml"))
    assert np.isfinite(0.0)


def test_stage2_on_colour_frames_converts_only_its_crops_and_matches_grey_frames(video: Path) -> None:
    import cv2

    from masc.vision.sources import open_source

    det = CascadeDetector(str(pipeline.classifier_path("outdoor")))
    colour, grey = (Tracker(det, pipeline.tracker_params(DetUAVConfig())) for _ in range(2))
    stages = []
    for fr in open_source(video, max_frames=12).frames:
        a = colour.step(fr.image)
        b = grey.step(cv2.cvtColor(fr.image, cv2.COLOR_BGR2GRAY))
        stages.append(a.stage)
        assert a.state == b.state
        assert (a.box is None and b.box is None) or np.array_equal(a.box, b.box)
    assert stages.count(2) >= 8
