"""DetUAVConfig.text: the seed's keys and defaults, round trip, and errors that name the line."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.core.errors import ScenarioError
from masc.scenario.detuav_config import DetUAVConfig, format_config, parse_config, read_config, write_config

SEED_FILE = """bFrame_320_240 0
MIN_NEIGHBORS_S1 15
MIN_NEIGHBORS_S2 4
scaleFactor_S1 1.05
scaleFactor_S2 1.05
minSizeHaarWindow 16
minSizeHaarWindow 220
M_TrackSigma 10
"""


def test_seed_file_gives_the_seed_defaults_and_second_min_is_the_maximum() -> None:
    cfg = parse_config(SEED_FILE)
    assert cfg == DetUAVConfig()
    assert (cfg.min_size_px, cfg.max_size_px) == (16, 220)
    assert (cfg.min_neighbors_s1, cfg.min_neighbors_s2, cfg.track_sigma_px) == (15, 4, 10.0)
    assert cfg.frame_320_240 is False


def test_write_then_read_round_trips(tmp_path: Path) -> None:
    cfg = DetUAVConfig(frame_320_240=True, min_neighbors_s1=9, max_size_px=180, camera_k1=-0.12, target_span_m=0.7)
    p = write_config(cfg, tmp_path / "DetUAVConfig.text")
    assert read_config(p) == cfg
    assert format_config(cfg).count("minSizeHaarWindow") == 2


@settings(max_examples=40, deadline=None)
@given(
    n1=st.integers(0, 50),
    n2=st.integers(0, 50),
    sf=st.floats(1.01, 2.0),
    lo=st.integers(1, 100),
    extra=st.integers(0, 300),
    sigma=st.floats(0.1, 100.0),
    small=st.booleans(),
)
def test_round_trip_property(n1: int, n2: int, sf: float, lo: int, extra: int, sigma: float, small: bool) -> None:
    cfg = DetUAVConfig(
        min_neighbors_s1=n1,
        min_neighbors_s2=n2,
        scale_factor_s1=sf,
        scale_factor_s2=sf,
        min_size_px=lo,
        max_size_px=lo + extra,
        track_sigma_px=sigma,
        frame_320_240=small,
    )
    assert parse_config(format_config(cfg)) == cfg


@pytest.mark.parametrize(
    ("text", "where", "what"),
    [
        ("MIN_NEIGHBORS_S1 15\nMIN_NEIGHBOURS_S2 4\n", "line 2", "unknown key 'MIN_NEIGHBOURS_S2'"),
        ("scaleFactor_S1 fast\n", "line 1", "scaleFactor_S1"),
        ("scaleFactor_S1 0.9\n", "line 1", "greater than or equal to 1.001"),
        ("scaleFactor_S1 inf\n", "line 1", "scaleFactor_S1"),
        ("M_TrackSigma inf\n", "line 1", "M_TrackSigma: Input should be a finite number"),
        ("M_TrackSigma nan\n", "line 1", "M_TrackSigma: Input should be a finite number"),
        ("M_TrackSigma 1e200\n", "line 1", "M_TrackSigma: Input should be less than or equal to 1000"),
        ("M_TrackSigma 0\n", "line 1", "M_TrackSigma: Input should be greater than or equal to 0.01"),
        ("MIN_NEIGHBORS_S1 1e200\n", "line 1", "MIN_NEIGHBORS_S1"),
        ("MIN_NEIGHBORS_S2 100000\n", "line 1", "less than or equal to 1000"),
        ("maxSizeHaarWindow 1e9\n", "line 1", "minSizeHaarWindow (maximum)"),
        ("camera_fx -inf\n", "line 1", "camera_fx"),
        ("mount_x_m 1e300\n", "line 1", "mount_x_m: Input should be less than or equal to 100"),
        ("camera_k1 nan\n", "line 1", "camera_k1"),
        ("bFrame_320_240 2\n", "line 1", "must be 0 or 1"),
        ("# comment\n\nM_TrackSigma 10 px\n", "line 3", "expected 'key value'"),
        ("minSizeHaarWindow 64\nminSizeHaarWindow 32\n", "line 2", "below the minimum"),
        ("M_TrackSigma 10\nM_TrackSigma 12\n", "line 2", "given twice"),
    ],
)
def test_bad_lines_are_errors_naming_the_line(text: str, where: str, what: str) -> None:
    with pytest.raises(ScenarioError) as err:
        parse_config(text, "cfg.text")
    msg = str(err.value)
    assert f"cfg.text: {where}" in msg and what in msg


def test_comments_and_separators_are_accepted() -> None:
    cfg = parse_config("MIN_NEIGHBORS_S1 = 7  // detection\nM_TrackSigma: 3 # px\n")
    assert cfg.min_neighbors_s1 == 7 and cfg.track_sigma_px == 3.0


def test_missing_file_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="file not found"):
        read_config(tmp_path / "nope.text")
