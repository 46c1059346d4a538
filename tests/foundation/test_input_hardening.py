"""Bad input gets one clear error naming the field, file or line: numbers, sizes, YAML, legacy files, CLI."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from conftest import MascCli
from masc.core.errors import ScenarioError
from masc.scenario.base import load_yaml_mapping, parse_scenario
from masc.scenario.legacy_matlab import import_matlab
from masc.sim.registry import discover, execute, load_any_scenario, scenario_resource
from masc.tasking.problem import make_problem

SHIPPED = sorted(p.name for p in scenario_resource("").glob("*.yaml"))
FIX = Path(__file__).resolve().parents[1] / "formation" / "fixtures"
SEED = (FIX / "UAVinit.m", FIX / "parametersetting.m", FIX / "flightpath.m")


def _plain(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_plain(v) for v in obj]
    return obj


def _numeric_leaves(obj: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    if isinstance(obj, dict):
        return [p for k, v in obj.items() for p in _numeric_leaves(v, (*path, k))]
    if isinstance(obj, list):
        return [p for i, v in enumerate(obj) for p in _numeric_leaves(v, (*path, i))]
    return [path] if isinstance(obj, int | float) and not isinstance(obj, bool) else []


def _set(data: Any, path: tuple[Any, ...], value: Any) -> None:
    for p in path[:-1]:
        data = data[p]
    data[path[-1]] = value


@pytest.mark.parametrize("fname", SHIPPED)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 1e300])
def test_every_number_of_every_shipped_scenario_must_be_finite_and_bounded(fname: str, bad: float) -> None:
    tb, sc = load_any_scenario(scenario_resource(fname))
    data = _plain(sc.model_dump())
    leaves = _numeric_leaves(data)
    assert leaves
    for path in leaves:
        if bad == math.inf and path[-2:] in (("network", "range_m"), ("links", "range_m")):
            continue  # .inf means unlimited there (test_the_unlimited_link_ranges_take_inf_but_not_nan)
        mutant = _plain(sc.model_dump())
        _set(mutant, path, bad)
        with pytest.raises(ScenarioError) as exc:
            parse_scenario(mutant, tb.scenario_model, fname)
        field = next(p for p in reversed(path) if isinstance(p, str))
        assert field in str(exc.value), (path, str(exc.value))


def test_the_unlimited_link_ranges_take_inf_but_not_nan() -> None:
    tb, sc = load_any_scenario(scenario_resource("tasking.yaml"))
    data = _plain(sc.model_dump())
    assert math.isinf(data["network"]["range_m"])
    data["network"]["range_m"] = math.nan
    with pytest.raises(ScenarioError, match=r"network\.range_m"):
        parse_scenario(data, tb.scenario_model)


@pytest.mark.parametrize(
    ("fname", "update", "fields"),
    [
        ("search.yaml", {"region": {"cell_m": 0.01}}, "outer, cell_m"),
        ("search.yaml", {"dt_s": 1e-6}, "duration_s, dt_s"),
        ("search.yaml", {"sensing": {"sensor_period_s": 1e-9}}, "sensing.sensor_period_s"),
        ("coverage.yaml", {"grid_cell_m": 1e-3}, "area_m, grid_cell_m"),
        ("coverage.yaml", {"area_m": [[0, 0], [1e8, 0], [1e8, 1e8], [0, 1e8]]}, "area_m, grid_cell_m"),
        ("coverage.yaml", {"dt_s": 1e-7}, "horizon_s, dt_s"),
        ("formation.yaml", {"duration_s": 1e8}, "duration_s, control_dt_s"),
        ("formation.yaml", {"control_dt_s": 1e-9}, "duration_s, control_dt_s"),
        ("tasking.yaml", {"random_agents": 2000, "random_tasks": 5000, "agents": [], "tasks": []}, "agents, tasks"),
    ],
)
def test_sizes_that_explode_are_refused_naming_fields_and_limit(
    fname: str, update: dict[str, Any], fields: str
) -> None:
    tb, sc = load_any_scenario(scenario_resource(fname))
    data = _plain(sc.model_dump())
    for k, v in update.items():
        if isinstance(v, dict):
            data[k].update(v)
        else:
            data[k] = v
    with pytest.raises(ScenarioError) as exc:
        parse_scenario(data, tb.scenario_model, fname)
    msg = str(exc.value)
    assert fields in msg and "over the limit" in msg and len(msg.splitlines()) == 1


def test_a_mission_asking_for_millions_of_visits_is_refused() -> None:
    tb, sc = load_any_scenario(scenario_resource("tasking-mission.yaml"))
    data = _plain(sc.model_dump())
    data["requests"][3]["max_interval_s"] = 0.001
    with pytest.raises(ScenarioError, match="visits"):
        parse_scenario(data, tb.scenario_model)


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("kind: " + "[" * 5000 + "]" * 5000 + "\n", "nest"),
        ("kind: search\nseed: 1\nseed: 2\n", "duplicate key 'seed'"),
        (
            "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
            + "".join(
                f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}" if k > 1 else "*a"] * 10) + "]\n" for k in range(1, 8)
            ),
            "aliases",
        ),
        ("a: &a [1, *a]\n", "contains it"),
        ("? [a, b]\n: 1\n", "plain value"),
    ],
)
def test_hostile_yaml_is_refused_with_one_line(tmp_path: Path, text: str, reason: str) -> None:
    f = tmp_path / "s.yaml"
    f.write_text(text)
    with pytest.raises(ScenarioError) as exc:
        load_yaml_mapping(f)
    assert reason in str(exc.value) and str(f) in str(exc.value) and len(str(exc.value).splitlines()) == 1


def test_oversized_yaml_is_refused_before_reading(tmp_path: Path) -> None:
    f = tmp_path / "big.yaml"
    f.write_text("name: " + "x" * (6 * 1024 * 1024) + "\n")
    with pytest.raises(ScenarioError, match="over the limit"):
        load_yaml_mapping(f)


@pytest.mark.parametrize("kind", ["[a, b]", "{x: 1}"])
def test_validate_names_a_kind_that_is_not_a_name(masc_cli: MascCli, tmp_path: Path, kind: str) -> None:
    f = tmp_path / "s.yaml"
    f.write_text(f"kind: {kind}\n")
    r = masc_cli("validate", str(f))
    assert r.returncode == 2 and "kind" in r.stderr and "Traceback" not in r.stderr and "unhashable" not in r.stderr


def test_the_library_validates_scenarios_built_without_pydantic(tmp_path: Path) -> None:
    tb = discover()["tasking"]
    sc = tb.load_default()
    first = sc.agents[0].model_copy(update={"x_m": math.nan})  # model_copy(update=) skips validation
    bad = sc.model_copy(update={"agents": [first, *sc.agents[1:]]})
    with pytest.raises(ScenarioError, match=r"agents\[0\]\.x_m"):
        execute(tb, bad, tmp_path / "run")
    with pytest.raises(ScenarioError, match="seed"):
        execute(tb, sc, tmp_path / "run2", options=__import__("masc.sim.registry").sim.registry.RunOptions(seed=-1))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("field", "value"),
    [("agent_xyz", np.nan), ("start", np.nan), ("lam", np.inf), ("duration", -1.0), ("nom_vel", np.inf)],
)
def test_cbba_problem_refuses_non_finite_and_negative_inputs(field: str, value: float) -> None:
    kw: dict[str, Any] = {"nom_vel": 2.0, "start": 0.0, "lam": 0.1, "duration": 10.0}
    agents = np.zeros((2, 3))
    if field == "agent_xyz":
        agents[1, 0] = value
    else:
        kw[field] = value
    with pytest.raises(ValueError, match=field):
        make_problem(agents, np.ones((3, 3)), np.ones((2, 3), bool), **kw)


@pytest.mark.parametrize(
    ("old", "new", "reason"),
    [
        ("glob.T=2800;", "glob.T=1/0;", "division by zero"),
        ("glob.T=2800;", "glob.T=" + "(" * 3000 + "1" + ")" * 3000 + ";", "nested more than"),
        ("glob.T=2800;", "glob.T=1e999;", "too large"),
        ("glob.NumUAV=3;", "glob.NumUAV=3.5;", "whole number"),
        ("state(1,1).x=100;", "state(1,7).x=100;", "no UAV 7"),
    ],
)
def test_legacy_files_refuse_what_would_be_truncated_or_crash(tmp_path: Path, old: str, new: str, reason: str) -> None:
    text = SEED[0].read_text()
    assert old in text
    f = tmp_path / "UAVinit.m"
    f.write_text(text.replace(old, new, 1))
    with pytest.raises(ScenarioError) as exc:
        import_matlab(f, SEED[1], SEED[2])
    msg = str(exc.value)
    assert reason in msg and str(f) in msg and "line" in msg and len(msg) < 400


@pytest.mark.parametrize("text", ["", "% only a comment\n", "Tp1=400;\n"])
def test_a_flightpath_that_says_nothing_is_refused(tmp_path: Path, text: str) -> None:
    f = tmp_path / "flightpath.m"
    f.write_text(text)
    with pytest.raises(ScenarioError, match=str(f)):
        import_matlab(SEED[0], SEED[1], f)


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("formation", "run", "--seed", "-1"), "--seed"),
        (("usarsim", "serve", "--time-scale", "inf"), "--time-scale"),
        (("usarsim", "serve", "--tick-hz", "1e-300"), "--tick-hz"),
        (("usarsim", "serve", "--speed-limit", "nan"), "--speed-limit"),
        (("tasking", "random", "--agents", "100000000", "--out", "x.yaml"), "--agents"),
    ],
)
def test_cli_options_out_of_range_give_one_line_and_exit_2(
    masc_cli: MascCli, tmp_path: Path, args: tuple[str, ...], option: str
) -> None:
    r = masc_cli(*args, cwd=tmp_path, timeout=60)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert option in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_search_invalid_polygon_message_names_the_field(tmp_path: Path) -> None:
    tb, sc = load_any_scenario(scenario_resource("search.yaml"))
    data = _plain(sc.model_dump())
    data["region"]["outer"] = [[0, 0], [100, 100], [100, 0], [0, 100]]  # a bow tie
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(ScenarioError, match=r"region\.outer.*(Self-intersection|simple polygon)"):
        load_any_scenario(f)
