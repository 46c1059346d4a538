"""Whole runs: every target found in a small region, limits, determinism, the CLI, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import MascCli
from masc.scenario.search import SearchScenario
from masc.search.runner import simulate
from masc.search.toolbox import TOOLBOX

SMALL = [(0.0, 0.0), (500.0, 0.0), (500.0, 500.0), (0.0, 500.0)]


def _small(**kw: object) -> SearchScenario:
    base: dict[str, object] = {
        "kind": "search",
        "region": {"outer": SMALL},
        "targets": {"count": 3},
        "uavs": {"count": 2},
        "duration_s": 900.0,
    }
    for k, v in kw.items():
        base[k] = {**base.get(k, {}), **v} if isinstance(v, dict) and isinstance(base.get(k), dict) else v
    return SearchScenario.model_validate(base)


@pytest.mark.parametrize("pd,pf,seed", [(0.9, 0.1, 0), (0.7, 0.3, 1), (0.6, 0.2, 2)])
def test_every_static_target_is_found_in_a_small_region(pd: float, pf: float, seed: int) -> None:
    m = simulate(_small(sensing={"pd": pd, "pf": pf}, seed=seed)).metrics
    assert m["found"] == m["targets"] == 3
    assert m["t_all_found_s"] is not None and m["t_all_found_s"] < 900
    assert m["limit_violations"] == 0


@pytest.mark.parametrize(
    "planning",
    [
        {"planner": "centroid", "fusion": "consensus"},
        {"planner": "max_uncertainty", "fusion": "full_map"},
        {"planner": "sweep", "fusion": "consensus"},
    ],
)
def test_other_modes_run_within_limits(planning: dict[str, str]) -> None:
    m = simulate(_small(planning=planning, duration_s=200.0, stop_when_all_found=False)).metrics
    assert m["limit_violations"] == 0 and m["t_sim_s"] == 200.0
    frac = [f for _, f in m["resolved_fraction_vs_time"]]
    assert frac[-1] > frac[0]  # the team learns something
    assert all(0.0 <= f <= 1.0 for f in frac)


def test_default_square_sweep_no_false_declarations_and_limits() -> None:
    m = simulate(SearchScenario(seed=3)).metrics
    assert m["found"] == 5 and m["false_declarations"] == 0
    assert m["t_all_found_s"] < 15 * 60
    assert m["limit_violations"] == 0
    assert m["min_separation_m"] > 10.0
    # exact fusion of increments costs a few hundred bytes per second, the whole map 25.6 kB per step
    assert m["bytes_per_uav_per_s"] < 1000


def test_moving_targets_run_and_declare_near_targets() -> None:
    sc = _small(targets={"count": 2, "motion": "moving", "speed_m_s": 2.0}, duration_s=600.0)
    m = simulate(sc).metrics
    assert m["found"] >= 1 and m["false_declarations"] <= 1


def test_determinism() -> None:
    sc = TOOLBOX.shorten(SearchScenario(seed=4))  # type: ignore[misc]
    a = simulate(sc).metrics
    b = simulate(sc).metrics
    for key in ("wall_time_s", "speedup_vs_real_time"):
        a.pop(key)
        b.pop(key)
    assert a == b


def test_cli_run_writes_the_run_folder(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    r = masc_cli("search", "run", "--out", str(out), "--seed", "1", "--animate", str(_write_short(tmp_path)))
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    for key in (
        "t_all_found_s",
        "found",
        "targets",
        "false_declarations",
        "resolved_fraction_vs_time",
        "entropy_vs_time",
        "min_separation_m",
        "limit_violations",
        "bytes_per_uav_per_s",
        "wall_time_s",
    ):
        assert key in m
    for name in (
        "search_map.png",
        "probability_snapshots.png",
        "found_vs_time.png",
        "search.gif",
        "timeseries.npz",
        "scenario.yaml",
    ):
        assert (out / name).stat().st_size > 0


def _write_short(tmp_path: Path) -> Path:
    import yaml

    sc = TOOLBOX.shorten(TOOLBOX.load_default())  # type: ignore[misc]
    p = tmp_path / "short.yaml"
    p.write_text(yaml.safe_dump(sc.model_dump(mode="json")))
    return p


@pytest.mark.parametrize(
    "text,field",
    [
        ("kind: search\nuavs: {cuont: 3}\n", "uavs.cuont"),
        ("kind: search\nsensing: {pd: 1.5}\n", "sensing.pd"),
        ("kind: search\nsensing: {pd: 0.1, pf: 0.2}\n", "sensing"),
        ("kind: search\ntargets: {count: 2, positions: [[5000, 5000], [10, 10]]}\n", "targets.positions"),
        ("kind: search\nuavs: {count: 2, starts: [[0, 0]]}\n", "uavs"),
    ],
)
def test_bad_input_exits_2_naming_the_field(masc_cli: MascCli, tmp_path: Path, text: str, field: str) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text(text + "duration_s: 30\n")
    r = masc_cli("search", "run", str(f), "--out", str(tmp_path / "o"))
    assert r.returncode == 2, r.stderr
    assert field in r.stderr and "Traceback" not in r.stderr


def test_missing_file_exits_2(masc_cli: MascCli, tmp_path: Path) -> None:
    r = masc_cli("search", "run", str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "o"))
    assert r.returncode == 2 and "nope.yaml" in r.stderr and "Traceback" not in r.stderr


def test_heterogeneous_team_shares_one_lane_set_and_finds_all() -> None:
    sc = _small(
        uavs={"count": 2, "airspeed_m_s": [16.4, 13.0], "cameras": [{"footprint_m": 150}, {"fov_deg": 60}]}, seed=5
    )
    m = simulate(sc).metrics
    assert m["found"] == 3 and m["limit_violations"] == 0
