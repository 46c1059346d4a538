"""The sweep spec: strict fields, dotted paths checked against the base, a fixed and seeded expansion."""

from __future__ import annotations

from pathlib import Path

import pytest

from masc.core.errors import ScenarioError
from masc.sweeps.spec import MAX_RUNS, check_path, load_sweep, run_key, set_path


def _spec(tmp_path: Path, text: str, name: str = "sweep.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


BASE = "kind: formation\nshorten: true\n"


def _problems(path: Path) -> list[str]:
    with pytest.raises(ScenarioError) as err:
        load_sweep(path)
    return [str(p) for p in err.value.problems]


def test_unknown_fields_are_errors_naming_the_field(tmp_path: Path) -> None:
    p = _spec(tmp_path, BASE + "gird: {comms.loss_prob: [0.1]}\n")
    [problem] = _problems(p)
    assert problem.startswith(f"{p}: gird: unknown field")
    p = _spec(tmp_path, BASE + "random: {samples: 2, parameters: {avoidance.gain: {unifrom: [1, 2]}}}\n")
    assert any("random.parameters.avoidance.gain.unifrom: unknown field" in x for x in _problems(p))


def test_a_dotted_field_that_the_scenario_lacks_is_named(tmp_path: Path) -> None:
    p = _spec(tmp_path, BASE + "grid: {comms.loss_prb: [0.1]}\n")
    [problem] = _problems(p)
    assert "grid.comms.loss_prb: is not a field of the scenario: 'comms' has no 'loss_prb'" in problem
    p = _spec(tmp_path, BASE + "grid: {uavs.7.state.x_m: [1.0]}\n")
    assert "grid.uavs.7.state.x_m: is not a field of the scenario: 'uavs' is a list of 3" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "overrides: {duration_ss: 10}\n")
    assert "overrides.duration_ss: is not a field" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "grid: {seed: [1, 2]}\n")
    assert "grid.seed: the seed is swept by seeds" in _problems(p)[0]


def test_bad_override_values_and_inconsistent_specs_are_refused(tmp_path: Path) -> None:
    p = _spec(tmp_path, BASE + "overrides: {duration_s: -5}\n")
    assert "overrides (duration_s)" in _problems(p)[0]
    assert "give kind" in _problems(_spec(tmp_path, "seeds: [1]\n"))[0]
    assert "unknown kind 'formations'" in _problems(_spec(tmp_path, "kind: formations\n"))[0]
    p = _spec(
        tmp_path,
        BASE + "grid: {avoidance.gain: [1]}\nrandom: {samples: 1, parameters: {avoidance.gain: {uniform: [1, 2]}}}\n",
    )
    assert "avoidance.gain: is in both grid and random.parameters" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "random: {samples: 1, parameters: {avoidance.gain: {uniform: [3, 2]}}}\n")
    assert "must not exceed high" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "runs: {plots: true}\n")
    assert "runs: " in _problems(p)[0] and "keep: true" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "seeds: [1, 1]\n")
    assert "seeds: a seed is listed twice" in _problems(p)[0]
    p = _spec(tmp_path, BASE + "grid: {avoidance.gain: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\nseeds: {count: 200000}\n")
    assert f"over the limit of {MAX_RUNS:,}" in _problems(p)[0]


def test_a_base_file_relative_to_the_spec_and_its_kind(tmp_path: Path) -> None:
    (tmp_path / "scen").mkdir()
    (tmp_path / "scen" / "f.yaml").write_text("kind: formation\nduration_s: 77.0\n", encoding="utf-8")
    sweep = load_sweep(_spec(tmp_path, "base: scen/f.yaml\n"))
    assert sweep.toolbox.name == "formation" and sweep.base["duration_s"] == 77.0
    p = _spec(tmp_path, "kind: search\nbase: scen/f.yaml\n")
    assert "kind: is 'search', but the base scen/f.yaml is a formation scenario" in _problems(p)[0]
    assert "file not found" in _problems(_spec(tmp_path, "base: nothere.yaml\n"))[0]


def test_expansion_order_counts_and_seeded_draws(tmp_path: Path) -> None:
    text = (
        BASE + "grid: {comms.loss_prob: [0.0, 0.2], avoidance.enabled: [true, false]}\n"
        "random: {samples: 3, seed: 5, parameters: {avoidance.gain: {uniform: [1, 5]}, "
        "comms.delay_steps: {integers: [0, 2]}, model: {choice: [sbiii, guidance]}}}\n"
        "seeds: {start: 100, count: 2}\n"
    )
    sweep = load_sweep(_spec(tmp_path, text))
    tasks = sweep.tasks()
    assert len(tasks) == 2 * 2 * 3 * 2
    assert [t.index for t in tasks] == list(range(len(tasks)))
    assert [t.seed for t in tasks[:4]] == [100, 101, 100, 101]
    assert tasks[0].parameters["comms.loss_prob"] == 0.0 and tasks[0].parameters["avoidance.enabled"] is True
    assert tasks[-1].parameters["comms.loss_prob"] == 0.2 and tasks[-1].parameters["avoidance.enabled"] is False
    gains = [t.parameters["avoidance.gain"] for t in tasks]
    assert all(1 <= g <= 5 for g in gains) and len(set(gains)) == 3
    assert {t.parameters["model"] for t in tasks} <= {"sbiii", "guidance"}
    assert len({t.key for t in tasks}) == len(tasks)
    again = load_sweep(_spec(tmp_path, text, "again.yaml")).tasks()
    assert [t.parameters for t in again] == [t.parameters for t in tasks]
    other = load_sweep(_spec(tmp_path, text.replace("seed: 5", "seed: 6"), "other.yaml")).tasks()
    assert [t.parameters["avoidance.gain"] for t in other] != gains


def test_run_keys_and_dotted_paths() -> None:
    assert run_key("formation", {"a.b": 1.0}, 3) == run_key("formation", {"a.b": 1.0}, 3)
    assert run_key("formation", {"a.b": 1.0}, 3) != run_key("formation", {"a.b": 1.0}, 4)
    assert run_key("formation", {"a.b": 1.0}, 3) != run_key("formation", {"a.b": 2.0}, 3)
    assert run_key("formation", {"a.b": 1.0}, 3) != run_key("search", {"a.b": 1.0}, 3)
    data = {"a": {"b": [1, {"c": 2}]}}
    assert check_path(data, "a.b.1.c") is None
    assert "is a value" in (check_path(data, "a.b.0.c") or "")
    assert "dotted field name" in (check_path(data, "a..b") or "")
    set_path(data, "a.b.1.c", [5])
    assert data == {"a": {"b": [1, {"c": [5]}]}}
