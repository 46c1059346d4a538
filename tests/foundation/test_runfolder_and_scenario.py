from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from pydantic import Field

from masc.core.errors import ScenarioError
from masc.core.io import atomic_write_json
from masc.scenario.base import ScenarioBase, StrictModel, load_scenario_file
from masc.sim.runfolder import RunFolder


class Inner(StrictModel):
    range_m: float = Field(100.0, gt=0)


class Demo(ScenarioBase):
    kind: str = "demo"
    n_uav: int = Field(3, ge=1)
    link: Inner = Inner()


def test_run_folder_is_atomic(tmp_path: Path) -> None:
    target = tmp_path / "run"
    with RunFolder(target) as rf:
        rf.write_json("metrics.json", {"a": np.float64(1.5), "b": np.arange(3), "c": float("nan")})
        rf.save_timeseries({"t": np.arange(5.0)})
        assert not target.exists()
        rf.commit()
    assert json.loads((target / "metrics.json").read_text()) == {"a": 1.5, "b": [0, 1, 2], "c": None}
    assert np.load(target / "timeseries.npz")["t"].shape == (5,)
    assert [p.name for p in tmp_path.iterdir()] == ["run"]


def test_failed_run_leaves_nothing(tmp_path: Path) -> None:
    target = tmp_path / "run"
    with pytest.raises(RuntimeError), RunFolder(target) as rf:
        rf.write_json("metrics.json", {})
        raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_rerun_replaces_old_folder(tmp_path: Path) -> None:
    target = tmp_path / "run"
    for value in (1, 2):
        with RunFolder(target) as rf:
            rf.write_json("metrics.json", {"v": value})
            rf.commit()
    assert json.loads((target / "metrics.json").read_text()) == {"v": 2}
    assert [p.name for p in tmp_path.iterdir()] == ["run"]


def test_atomic_json_never_nan(tmp_path: Path) -> None:
    p = atomic_write_json(tmp_path / "x.json", {"inf": float("inf")})
    assert json.loads(p.read_text()) == {"inf": None}


@pytest.mark.parametrize(
    ("text", "field", "reason"),
    [
        ("kind: demo\nn_uavv: 3\n", "n_uavv", "unknown field"),
        ("kind: demo\nn_uav: 0\n", "n_uav", "greater than or equal to 1"),
        ("kind: demo\nn_uav: three\n", "n_uav", "valid integer"),
        ("kind: demo\nlink: {range_m: -1}\n", "link.range_m", "greater than 0"),
        ("kind: demo\nlink: {rnage_m: 5}\n", "link.rnage_m", "unknown field"),
        ("kind: demo\nseed: -3\n", "seed", "greater than or equal to 0"),
        ("kind: demo\n  bad: [\n", "line", "YAML syntax error"),
        ("- 1\n- 2\n", "", "mapping"),
    ],
)
def test_bad_fields_name_file_field_and_reason(tmp_path: Path, text: str, field: str, reason: str) -> None:
    f = tmp_path / "s.yaml"
    f.write_text(text)
    with pytest.raises(ScenarioError) as exc:
        load_scenario_file(f, Demo)
    msg = str(exc.value)
    assert str(f) in msg and field in msg and reason in msg


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="file not found"):
        load_scenario_file(tmp_path / "nope.yaml", Demo)


def test_the_fast_yaml_dump_writes_what_pyyaml_writes() -> None:
    import yaml

    from masc.scenario.base import dump_yaml
    from masc.sim.registry import load_any_scenario

    shipped = sorted((Path(__file__).resolve().parents[2] / "src" / "masc" / "scenarios").glob("*.yaml"))
    assert len(shipped) > 10
    for path in shipped:
        _, scenario = load_any_scenario(path)
        assert dump_yaml(scenario) == yaml.safe_dump(scenario.model_dump(mode="json"), sort_keys=False), path.name
