"""``masc vision``: the run folder of the shortened default scenario, determinism, and clear errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import MascCli
from masc.sim.registry import RunOptions, discover, execute

WALL_KEYS = {
    "fps",
    "detection_stage_ms",
    "tracking_stage_fps",
    "detection_stage_ms_cpu",
    "tracking_stage_fps_cpu",
    "wall_time_s",
}


def _short_yaml(tmp_path: Path, frames: int = 30) -> Path:
    # seed 7, the default scenario's: in the video of seed 3 the shipped outdoor cascade finds the drone with
    # the S1 setting (16 neighbours) only from frame 20 on, which leaves too few frames to check the tracking
    p = tmp_path / "short.yaml"
    p.write_text(
        f"kind: vision\nseed: 7\nvideo:\n  n_frames: {frames}\n  absent_from_frame: 12\n  absent_to_frame: 18\n"
        "geolocation:\n  n_runs: 2\n  n_frames: 30\n",
        encoding="utf-8",
    )
    return p


def test_cli_run_writes_the_run_folder(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    r = masc_cli("vision", "run", str(_short_yaml(tmp_path)), "--out", str(out), "--animate")
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    for k in (
        "precision",
        "recall",
        "ap50",
        "success_rate",
        "median_centre_error_px",
        "fps",
        "geolocation_rmse_one_uav_m",
        "geolocation_rmse_two_uavs_m",
    ):
        assert k in m and m[k] is not None, k
    assert m["frames"] == 30 and m["recall"] > 0.5 and m["success_rate"] > 0.5
    for f in (
        "contact_sheet.png",
        "tracking.png",
        "pr_curve.png",
        "geolocation.png",
        "tracking.gif",
        "annotated.avi",
        "tracks.csv",
        "timeseries.npz",
        "scenario.yaml",
        "meta.json",
    ):
        assert (out / f).is_file(), f
    rows = (out / "tracks.csv").read_text().splitlines()
    assert len(rows) == 31 and rows[0].startswith("frame,name,stage,state")


def test_same_scenario_and_seed_give_the_same_metrics(tmp_path: Path) -> None:
    tb = discover()["vision"]
    s = tb.load(_short_yaml(tmp_path, frames=12))
    _, m1 = execute(tb, s, tmp_path / "a", RunOptions())
    _, m2 = execute(tb, s, tmp_path / "b", RunOptions())
    # JSON text, so that a metric that is NaN in both runs (no centre error without a box) compares equal
    strip = lambda m: json.dumps({k: v for k, v in m.items() if k not in WALL_KEYS}, sort_keys=True)  # noqa: E731
    assert strip(m1) == strip(m2)
    _, m3 = execute(tb, s, tmp_path / "c", RunOptions(seed=4))
    assert strip(m3) != strip(m1)


def test_shorten_is_short() -> None:
    tb = discover()["vision"]
    s = tb.shorten(tb.load_default())  # type: ignore[misc]
    assert s.video.n_frames <= 40 and s.geolocation.n_runs <= 3


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--source", "{tmp}/missing.avi"], "missing.avi: source not found"),
        (["--source", "{tmp}/corrupt.avi"], "corrupt.avi: cannot read the video"),
        (["--source", "{tmp}/corrupt.png"], "corrupt.png: cannot decode the image"),
        (["--source", "7"], "camera 7: no camera"),
        (["--source", "{tmp}/corrupt.png", "--classifier", "{tmp}/nope.xml"], "nope.xml: classifier not found"),
        (["--config", "{tmp}/bad.text"], "bad.text: line 2: unknown key 'MIN_NEIGBORS_S2'"),
    ],
)
def test_bad_inputs_exit_2_with_one_clear_line(masc_cli: MascCli, tmp_path: Path, args: list[str], needle: str) -> None:
    (tmp_path / "corrupt.avi").write_bytes(b"RIFF\x00\x00not really a video" * 10)
    (tmp_path / "corrupt.png").write_bytes(b"\x89PNG\r\n\x1a\n garbage")
    (tmp_path / "bad.text").write_text("MIN_NEIGHBORS_S1 15\nMIN_NEIGBORS_S2 4\n")
    r = masc_cli("vision", "run", *[a.replace("{tmp}", str(tmp_path)) for a in args], "--out", str(tmp_path / "o"))
    assert r.returncode == 2, r.stdout + r.stderr
    assert needle in r.stderr.replace("\n", "")
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()


def test_synth_then_eval(masc_cli: MascCli, tmp_path: Path) -> None:
    r = masc_cli(
        "vision",
        "synth",
        "--out",
        str(tmp_path / "set"),
        "--images",
        "4",
        "--empty",
        "1",
        "--video-frames",
        "6",
        "--seed",
        "2",
    )
    assert r.returncode == 0, r.stderr
    assert len(list((tmp_path / "set" / "images").glob("*.png"))) == 5
    assert (tmp_path / "set" / "video.json").is_file()
    r = masc_cli("vision", "eval", "--source", str(tmp_path / "set" / "images"), "--out", str(tmp_path / "m.json"))
    assert r.returncode == 0, r.stderr
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["frames"] == 5 and 0.0 <= m["precision"] <= 1.0


def test_a_truncated_or_damaged_video_fails_naming_the_frames_read(masc_cli: MascCli, tmp_path: Path) -> None:
    from masc.core.errors import InputFileError
    from masc.core.rng import make_rng
    from masc.scenario.detuav_config import DetUAVConfig
    from masc.vision import pipeline, sources, synth

    v = tmp_path / "full.avi"
    synth.write_video(v, synth.VideoSpec(n_frames=30, width=320, height=240), make_rng(4))
    data = v.read_bytes()
    cut = tmp_path / "cut.avi"
    cut.write_bytes(data[: len(data) // 2])
    (tmp_path / "cut.json").write_text((tmp_path / "full.json").read_text())
    with pytest.raises(InputFileError, match=r"read 1\d of the 30 frames expected"):
        pipeline.run_source(cut, pipeline.classifier_path("outdoor"), DetUAVConfig(), tmp_path)
    # the CLI says so and exits 2
    r = masc_cli("vision", "eval", "--source", str(cut))
    assert r.returncode == 2 and "truncated or damaged" in r.stderr.replace("\n", "") and "Traceback" not in r.stderr
    # max_frames below the damage is fine: only the frames asked for are expected
    assert len(list(sources.open_source(cut, max_frames=5).frames)) == 5
    # a sidecar that lists another number of frames than the video holds is refused up front
    (tmp_path / "full.json").write_text('{"frames": [[]]}')
    with pytest.raises(InputFileError, match="holds 30 frames but its ground truth"):
        sources.open_source(v)
