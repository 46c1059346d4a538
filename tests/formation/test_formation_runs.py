"""Runs: determinism, metrics, the CLI on the shortened scenario, bad scenario fields."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import MascCli
from masc.formation.runner import simulate
from masc.formation.toolbox import TOOLBOX, shorten
from masc.runtime.monitor import SAFETY_METRIC_KEYS
from masc.scenario.base import dump_yaml
from masc.scenario.formation import FormationScenario
from masc.sim.registry import is_timing_metric

METRIC_KEYS = {
    "rms_error_m",
    "convergence_time_s",
    "time_inside_Ra_s",
    "saturation_fraction",
    "connected_fraction",
    "wall_time_s",
    "realtime_factor",
    "lost_agents",  # agents whose process stopped answering (runtime.transport: zenoh); empty in process
} | SAFETY_METRIC_KEYS
WALL = {"wall_time_s", "realtime_factor"}


def _short(**update: object) -> FormationScenario:
    s = shorten(TOOLBOX.load_default())  # type: ignore[arg-type]
    return s.model_copy(update=update) if update else s


def test_short_default_converges_and_meets_the_envelope() -> None:
    m = simulate(_short()).metrics
    assert set(m) == METRIC_KEYS
    assert m["limit_violations"] == 0 and m["separation_violations"] == 0
    assert m["min_separation_m"] > 20.0
    assert m["convergence_time_s"]["start"] is not None and m["convergence_time_s"]["start"] < 130
    assert m["rms_error_m"]["turn"] is not None and m["rms_error_m"]["turn"] < 3.0
    assert m["connected_fraction"] == 1.0
    assert set(m["saturation_fraction"]) == {"airspeed", "yaw_rate", "acceleration", "climb"}


def test_same_seed_same_metrics_with_gusts_and_packet_loss() -> None:
    s = _short(seed=7)
    s = FormationScenario.model_validate(
        {**s.model_dump(), "wind": {"gusts": {"sigma_m_s": 1.0}}, "comms": {"loss_prob": 0.2}}
    )
    a, b = simulate(s), simulate(s)
    ma = {k: v for k, v in a.metrics.items() if k not in WALL}
    mb = {k: v for k, v in b.metrics.items() if k not in WALL}
    assert ma == mb
    assert np.array_equal(a.arrays["state"], b.arrays["state"])
    c = simulate(s.model_copy(update={"seed": 8}))
    assert not np.array_equal(a.arrays["state"], c.arrays["state"])


def test_ground_referenced_leader_holds_its_ground_track_in_wind() -> None:
    s = FormationScenario.model_validate(
        {
            **_short().model_dump(),
            "leader_path": "ground",
            "wind": {"steady_m_s": [3.0, 0.0]},
            "leader_yaw": [{"start_s": 0}],
        }
    )
    run = simulate(s)
    v = run.arrays["ground_velocity"][50:, 1]
    assert np.allclose(v[:, 0], 0.0, atol=0.05) and np.allclose(v[:, 1], 14.4, atol=0.05)
    air = FormationScenario.model_validate({**s.model_dump(), "leader_path": "air"})
    assert np.allclose(simulate(air).arrays["ground_velocity"][50:, 1, 0], 3.0, atol=0.05)


def test_cli_run_writes_the_run_folder(masc_cli: MascCli, tmp_path: Path) -> None:
    scn = tmp_path / "short.yaml"
    scn.write_text(dump_yaml(_short()), encoding="utf-8")
    out = tmp_path / "run"
    r = masc_cli("formation", "run", str(scn), "--out", str(out), "--seed", "3", "--animate")
    assert r.returncode == 0, r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert set(metrics) == METRIC_KEYS
    for name in (
        "trajectories.png",
        "formation_error.png",
        "separation.png",
        "commands.png",
        "formation.gif",
        "timeseries.npz",
        "scenario.yaml",
        "meta.json",
    ):
        assert (out / name).stat().st_size > 1000 or name.endswith(".json") or name.endswith(".yaml"), name
    assert yaml.safe_load((out / "scenario.yaml").read_text())["seed"] == 3
    with np.load(out / "timeseries.npz") as z:
        assert z["state"].shape == (401, 3, 10) and z["error_m"].shape == (401, 3)


@pytest.mark.parametrize(
    ("patch", "expected"),
    [
        ({"spacing": 100}, "spacing: unknown field"),
        ({"num_uav": "three"}, "num_uav"),
        ({"num_uav": 4}, "uavs: has 3 entries but num_uav is 4"),
        ({"leader_id": 5}, "leader_id: 5 is not one of the 3 UAVs"),
        ({"kv": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}, "kv: must be negative definite"),
        ({"envelope": {"v_min_m_s": 17.0}}, "envelope: v_min_m_s: 17.0 must not exceed v_max_m_s"),
        ({"v_min_m_s": 12.0}, "'v_min_m_s' has moved: set envelope.v_min_m_s"),
        ({"shapes": [{"start_s": 0, "offsets": [[0, 0, 0]]}]}, "shapes[0].offsets: has 1 offsets"),
        ({"wind": {"segments": [{"start_s": 10, "end_s": 5}]}}, "end_s (5.0) must be after start_s"),
        ({"model": "f16"}, "model"),
        ({"uavs": [{"state": {"x_m": 0, "bank": 3}}, {}, {}]}, "uavs[0].state.bank: unknown field"),
    ],
)
def test_bad_scenario_fields_exit_2_naming_the_field(
    masc_cli: MascCli, tmp_path: Path, patch: dict, expected: str
) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump({"kind": "formation", "duration_s": 10, **patch}), encoding="utf-8")
    r = masc_cli("validate", str(f))
    err = " ".join(r.stderr.split())
    assert r.returncode == 2
    assert "bad.yaml" in err and expected in err, err
    assert "Traceback" not in r.stderr


DEFAULT_METRICS = Path(__file__).parent / "fixtures" / "default_run_metrics.json"


def test_default_run_keeps_its_recorded_metrics() -> None:
    """The shipped default's metrics, recorded before the run loop was made faster: the speed work changed no
    result (bit for bit on the machine that recorded them; a few ulps of slack for other CPUs' libm)."""
    want = json.loads(DEFAULT_METRICS.read_text(encoding="utf-8"))
    got = {k: v for k, v in simulate(TOOLBOX.load_default()).metrics.items() if not is_timing_metric(k)}
    assert set(got) == set(want)

    def same(a: object, b: object) -> bool:
        if isinstance(a, dict) and isinstance(b, dict):
            return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
        if isinstance(a, float) and isinstance(b, float):
            return a == pytest.approx(b, rel=1e-9, abs=1e-12)
        return a == b

    assert all(same(got[k], want[k]) for k in want), {k: (got[k], want[k]) for k in want if not same(got[k], want[k])}


def test_animation_shows_the_run_frame_by_frame(tmp_path: Path) -> None:
    """The blitted GIF: every frame, the UAVs where the run had them (their dots move between frames), a white
    background kept white by the shared palette, and the time in the title changing."""
    from PIL import Image, ImageSequence

    from masc.formation import plots

    s = _short()
    run = simulate(s)
    path = plots.animation(run.arrays, s, tmp_path / "f.gif", frames=12)
    with Image.open(path) as gif:
        frames = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(gif)]
        assert gif.info["loop"] == 0 and gif.info["duration"] == 100
    assert len(frames) == 12 and frames[0].shape == (480, 480, 3)
    assert tuple(frames[0][2, 2]) == (255, 255, 255) and tuple(frames[-1][2, 2]) == (255, 255, 255)
    changed = [int(np.any(a != b, axis=2).sum()) for a, b in zip(frames, frames[1:], strict=False)]
    assert all(c > 50 for c in changed), changed  # the title and the dots move every frame
    assert not (tmp_path / ".f.tmp.gif").exists()
