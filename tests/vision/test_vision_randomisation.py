"""Domain randomisation: background and airframe families, imaging conditions, the family split."""

from __future__ import annotations

import numpy as np
import pytest

from masc.core.rng import make_rng
from masc.vision import families, imaging, scenes, synth


@pytest.mark.parametrize("kind", scenes.BACKGROUNDS)
def test_every_background_family_is_seeded_and_distinct(kind: str) -> None:
    a = scenes.make_background(make_rng(4), 160, 120, kind)
    b = scenes.make_background(make_rng(4), 160, 120, kind)
    c = scenes.make_background(make_rng(5), 160, 120, kind)
    assert a.shape == (120, 160, 3) and a.dtype == np.float32
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert 0.0 <= a.min() and a.max() <= 255.0
    others = [scenes.make_background(make_rng(4), 160, 120, k) for k in scenes.BACKGROUNDS if k != kind]
    assert all(np.abs(a - o).mean() > 3.0 for o in others)


def test_urban_has_buildings_and_dusk_a_bright_sun() -> None:
    urban = scenes.make_background(make_rng(2), 320, 240, "urban").mean(axis=2)
    # facades with window grids: strong horizontal and vertical edges in the lower half
    low = urban[120:220]
    assert np.abs(np.diff(low, axis=1)).max() > 20 and np.abs(np.diff(low, axis=0)).max() > 20
    dusks = [scenes.make_background(make_rng(k), 320, 240, "dusk") for k in range(6)]
    assert sum(d.max() >= 250.0 for d in dusks) >= 3  # the sun disc saturates (unless behind hills or out of frame)
    assert all(d[-5:].mean() < 60.0 for d in dusks)  # dark hills at the bottom


def test_prop_guards_payload_and_colour_change_the_drone() -> None:
    base = synth.DronePose(60, 60, 80, yaw_deg=20, elevation_deg=25, design="quad_x")
    a0, _ = synth.render_drone(base)
    ag, _ = synth.render_drone(synth.DronePose(**{**base.__dict__, "guards": True}))
    ap, _ = synth.render_drone(synth.DronePose(**{**base.__dict__, "payload": True}))
    assert ag.sum() > a0.sum() * 1.05  # guard rings add ink
    assert ap.sum() > a0.sum() * 1.02  # so does the payload under the body
    img = np.full((130, 130, 3), 200.0, np.float32)
    synth.composite(img, synth.DronePose(**{**base.__dict__, "tint": (40.0, 40.0, 200.0)}))
    centre = img[55:65, 55:65].reshape(-1, 3).mean(axis=0)
    assert centre[2] > centre[0] + 50  # red body (BGR)


def test_camera_roll_turns_the_silhouette_and_keeps_the_box() -> None:
    p = synth.DronePose(60, 60, 80, yaw_deg=0, elevation_deg=0, design="quad_h")
    a0, _ = synth.render_drone(p)
    a1, _ = synth.render_drone(synth.DronePose(**{**p.__dict__, "image_roll_deg": 90.0}))
    ys0, xs0 = np.nonzero(a0 > 0.05)
    ys1, xs1 = np.nonzero(a1 > 0.05)
    assert np.ptp(xs0) > 2 * np.ptp(ys0)  # seen edge-on: wide and flat
    assert np.ptp(ys1) == pytest.approx(np.ptp(xs0), abs=3) and np.ptp(xs1) == pytest.approx(np.ptp(ys0), abs=3)
    assert not np.allclose(a0, a1, atol=0.2)
    assert np.allclose(a1.sum(), a0.sum(), rtol=0.1)


def test_occlusion_covers_the_drawn_fraction_of_the_box() -> None:
    img = np.full((100, 100, 3), 230.0, np.float32)
    imaging.occlude(img, (20.0, 20.0, 50.0, 50.0), 0.25, make_rng(1))
    covered = (img[20:70, 20:70].mean(axis=2) < 150).mean()
    assert covered == pytest.approx(0.25, abs=0.05)
    assert (img[:18].mean(axis=2) > 229).all()  # nothing outside the box


def test_conditions_apply_their_effects_and_reject_bad_ranges() -> None:
    rng = make_rng(3)
    flat = np.full((60, 80, 3), 60.0, np.float32)
    flat[:, 40:] = 200.0
    sharp = imaging.apply(flat, imaging.sample(imaging.CONDITION_SETS["clear"], rng, 80, 60), rng)
    blurred = imaging.apply(flat, imaging.sample(imaging.CONDITION_SETS["blur-noise"], rng, 80, 60), rng)
    edge = lambda im: np.abs(np.diff(im.astype(float).mean(axis=2), axis=1)).max()  # noqa: E731
    assert edge(blurred) < edge(sharp)
    noisy = blurred[:, :30].astype(float).std()
    assert 4.0 < noisy < 8.0  # sd 6 grey levels
    with pytest.raises(ValueError, match="noise_sd"):
        imaging.Conditions(noise_sd=(5.0, 1.0))
    with pytest.raises(ValueError, match="glare_prob"):
        imaging.Conditions(glare_prob=1.5)
    with pytest.raises(ValueError, match="defocus_px"):
        imaging.Conditions(defocus_px=(0.0, float("inf")))


def test_randomised_frames_are_reproducible_and_boxes_stay_in_the_frame() -> None:
    for kind in scenes.BACKGROUNDS:
        a, ba = synth.random_frame(make_rng(9), 320, 240, (2, 2), (16, 60), kind, conditions=imaging.TRAINING)
        b, bb = synth.random_frame(make_rng(9), 320, 240, (2, 2), (16, 60), kind, conditions=imaging.TRAINING)
        assert np.array_equal(a, b) and ba == bb
        for x, y, w, h in ba:
            assert 0 <= x and 0 <= y and x + w <= 320 and y + h <= 240


def test_only_the_asked_airframes_are_drawn() -> None:
    rng = make_rng(6)
    seen = {synth.random_pose(rng, 0, 0, 20, ("hexa", "octo")).design for _ in range(40)}
    assert seen == {"hexa", "octo"}
    with pytest.raises(ValueError, match="airframe"):
        synth.random_pose(rng, 0, 0, 20, ("tricopter",))


def test_family_splits_are_disjoint_and_cover_known_families() -> None:
    for split in families.SPLITS.values():
        tb, ta = split.families("train")
        hb, ha = split.families("held-out")
        assert not set(tb) & set(hb) and not set(ta) & set(ha)
        assert set(tb) | set(hb) <= set(scenes.BACKGROUNDS) and set(ta) | set(ha) <= set(synth.DESIGNS)
    with pytest.raises(ValueError, match="cannot both"):
        families.Split(("sky",), ("hexa",), ("sky",), ("octo",))
    with pytest.raises(ValueError, match="families must be"):
        families.OUTDOOR.families("test")


def test_scenario_randomisation_ranges_are_validated_and_reach_the_video() -> None:
    from pydantic import ValidationError

    from masc.scenario.vision import RandomisationSettings, VideoSettings
    from masc.vision.toolbox import conditions_of

    r = RandomisationSettings(motion_blur_px=(7.0, 11.0), motion_blur_prob=1.0, camera_roll_deg=(-20.0, 20.0))
    c = conditions_of(r)
    assert c is not None and c.motion_blur_px == (7.0, 11.0) and c.camera_roll_deg == (-20.0, 20.0)
    assert conditions_of(None) is None
    for bad, field in (
        ({"noise_sd": (8.0, 2.0)}, "noise_sd"),
        ({"noise_sd": (1.0, float("inf"))}, "noise_sd"),
        ({"camera_roll_deg": (float("nan"), 1.0)}, "camera_roll_deg"),
        ({"jpeg_quality": (0.0, 50.0)}, "jpeg_quality"),
        ({"glare_prob": 2.0}, "glare_prob"),
    ):
        with pytest.raises(ValidationError, match=field):
            RandomisationSettings(**bad)  # type: ignore[arg-type]
    v = VideoSettings(background="urban", airframes=["hexa"], randomisation=r)
    assert v.airframes == ["hexa"]
    with pytest.raises(ValidationError):
        VideoSettings(airframes=["tricopter"])  # type: ignore[list-item]
