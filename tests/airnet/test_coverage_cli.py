"""The CLI as a user runs it: a shortened default run, and bad input."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from conftest import MascCli
from masc.coverage.toolbox import TOOLBOX


def test_cli_run_on_the_shortened_default(masc_cli: MascCli, tmp_path: Path) -> None:
    short = TOOLBOX.shorten(TOOLBOX.load_default())  # type: ignore[misc]
    f = tmp_path / "short.yaml"
    f.write_text(yaml.safe_dump(short.model_dump(mode="json")))
    out = tmp_path / "run"
    r = masc_cli("coverage", "run", str(f), "--out", str(out))
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    for key in (
        "coverage_vs_time",
        "t95_s",
        "t99_s",
        "mean_coverage_300_600",
        "connected_fraction",
        "min_lambda2",
        "recovery_time_s",
        "min_separation_m",
        "limit_violations",
        "wall_time_s",
    ):
        assert key in m
    assert 0.5 < m["coverage_vs_time"]["coverage"][-1] <= 1.0
    for png in ("coverage_snapshots.png", "trajectories.png", "coverage_vs_time.png"):
        assert (out / png).stat().st_size > 10_000
    assert (out / "timeseries.npz").is_file()


def test_unknown_field_exits_2_and_names_it(masc_cli: MascCli, tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("kind: coverage\ncoverage_radius: 380\n")
    r = masc_cli("coverage", "run", str(f), "--out", str(tmp_path / "x"))
    assert r.returncode == 2
    assert "coverage_radius" in r.stderr and "bad.yaml" in r.stderr
    assert "Traceback" not in r.stderr


def test_failure_of_a_missing_uav_is_rejected(masc_cli: MascCli, tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("kind: coverage\nn_uavs: 3\nfailures: [{uav: 5, t_s: 10}]\n")
    r = masc_cli("coverage", "run", str(f), "--out", str(tmp_path / "x"))
    assert r.returncode == 2 and "uav 5" in r.stderr and "Traceback" not in r.stderr


def test_bad_polygon_is_rejected(masc_cli: MascCli, tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("kind: coverage\narea_m: [[0, 0], [1000, 1000], [1000, 0], [0, 1000]]\n")
    r = masc_cli("coverage", "run", str(f), "--out", str(tmp_path / "x"))
    assert r.returncode == 2 and "area_m" in r.stderr
