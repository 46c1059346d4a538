"""The CLI as a user runs it: run folder contents, schedules contract, bad input, determinism, random scenarios."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import scipy.io
import yaml

from conftest import MascCli
from masc.scenario.base import load_scenario_file
from masc.scenario.tasking import TaskingScenario
from masc.sim.registry import RunOptions, execute
from masc.tasking.schedules import SCHEDULE_FIELDS, read_schedule_json
from masc.tasking.toolbox import TOOLBOX

METRIC_KEYS = {
    "total_score",
    "real_score",
    "rounds",
    "converged",
    "assigned_tasks",
    "conflicts",
    "messages",
    "wall_time_s",
}


def test_cli_run_default_scenario_writes_the_run_folder(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    r = masc_cli("tasking", "run", "--out", str(out), "--animate")
    assert r.returncode == 0, r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert METRIC_KEYS <= set(metrics)
    assert metrics["converged"] is True and metrics["conflicts"] == 0
    assert metrics["assigned_tasks"] == 5 and metrics["total_score"] > 400
    for png in ("map.png", "map3d.png", "gantt.png", "animation.gif", "consensus_rounds.gif"):
        assert (out / png).stat().st_size > 5000
    index = json.loads((out / "schedules" / "index.json").read_text())
    assert len(index["schedules"]) == 5 and index["world"]["x_min_m"] == -2.0
    assignment = json.loads((out / "assignment.json").read_text())
    n_sched = 0
    for entry in index["schedules"]:
        js = read_schedule_json(out / "schedules" / entry["json"])
        mat = scipy.io.loadmat(out / "schedules" / entry["mat"])
        k = len(js["task_types"])
        n_sched += k
        assert set(SCHEDULE_FIELDS) <= set(js)
        assert js["path_xyz_m"].shape == (k + 1, 3) and js["task_xyz_m"].shape == (k, 3)
        assert np.allclose(js["path_xyz_m"][0], js["start_xyz_m"][0])
        assert int(mat["agent_id"][0, 0]) == js["agent_id"] == entry["agent_id"]
        assert str(mat["agent_type"][0]) == js["agent_type"]
        if k:
            assert np.allclose(mat["start_times_s"], js["start_times_s"])
            assert np.allclose(mat["path_xyz_m"], js["path_xyz_m"])
            assert np.array_equal(mat["task_ids"].ravel(), js["task_ids"].ravel())
            assert (js["start_times_s"] >= js["window_start_s"] - 1e-9).all()
            assert (js["start_times_s"] <= js["window_end_s"] + 1e-9).all()
    assert n_sched == len(assignment["assignment"]) == metrics["assigned_tasks"]


def test_shipped_examples_run(tmp_path: Path) -> None:
    for name, expect in (("tasking-tethered.yaml", 3), ("tasking-example2.yaml", 7)):
        from masc.sim.registry import scenario_resource

        sc = load_scenario_file(scenario_resource(name), TaskingScenario)
        _, metrics = execute(TOOLBOX, sc, tmp_path / name)
        assert metrics["converged"] and metrics["assigned_tasks"] == expect and metrics["conflicts"] == 0
    report = json.loads((tmp_path / "tasking-tethered.yaml" / "assignment.json").read_text())
    assert sorted(len(a["path"]) for a in report["agents"]) == [1, 1, 1]  # one UAV per location


def test_same_seed_same_metrics(tmp_path: Path) -> None:
    sc = TaskingScenario(seed=4, random_agents=6, random_tasks=12)
    _, a = execute(TOOLBOX, sc, tmp_path / "a")
    _, b = execute(TOOLBOX, sc, tmp_path / "b")
    _, c = execute(TOOLBOX, sc, tmp_path / "c", RunOptions(seed=5))
    a.pop("wall_time_s")
    b.pop("wall_time_s")
    c.pop("wall_time_s")
    assert a == b and a != c
    assert (tmp_path / "a" / "assignment.json").read_text() == (tmp_path / "b" / "assignment.json").read_text()


def test_bad_scenario_names_the_field(masc_cli: MascCli, tmp_path: Path) -> None:
    base = yaml.safe_load((Path(__file__).parents[2] / "src/masc/scenarios/tasking-example2.yaml").read_text())
    cases = {
        "agents[1].type": lambda d: d["agents"][1].update(type="BOAT"),
        "compatibility.TYPE1": lambda d: d["compatibility"].update(TYPE1=["NOPE"]),
        "max_dept": lambda d: d.update(max_dept=2),
        "tasks[0].end_s": lambda d: d["tasks"][0].update(end_s=-5.0),
        "network.loss_prob": lambda d: d["network"].update(loss_prob=1.5),
    }
    for field, mutate in cases.items():
        data = json.loads(json.dumps(base))
        mutate(data)
        f = tmp_path / "bad.yaml"
        f.write_text(yaml.safe_dump(data))
        r = masc_cli("tasking", "run", str(f), "--out", str(tmp_path / "out"))
        assert r.returncode == 2, (field, r.stderr)
        err = r.stderr.replace("\n", " ")
        assert field in err and "bad.yaml" in err and "Traceback" not in r.stderr, (field, err)
    assert not (tmp_path / "out").exists()


def test_random_command_writes_a_valid_reproducible_scenario(masc_cli: MascCli, tmp_path: Path) -> None:
    f1, f2 = tmp_path / "a.yaml", tmp_path / "b.yaml"
    assert masc_cli("tasking", "random", "--agents", "4", "--tasks", "9", "--seed", "3", "-o", str(f1)).returncode == 0
    assert masc_cli("tasking", "random", "--agents", "4", "--tasks", "9", "--seed", "3", "-o", str(f2)).returncode == 0
    assert f1.read_text() == f2.read_text()
    sc = load_scenario_file(f1, TaskingScenario)
    assert [a.type for a in sc.agents] == ["QUAD", "QUAD", "CAR", "CAR"]
    assert [t.type for t in sc.tasks].count("TRACK") == 4
    for t in sc.tasks:
        assert 0 <= t.start_s <= 100 and t.end_s is not None
        assert sc.world.x_min_m <= t.x_m <= sc.world.x_max_m
    r = masc_cli("tasking", "random", "--agents", "0", "--tasks", "3", "-o", str(tmp_path / "c.yaml"))
    assert r.returncode == 2 and "--agents" in r.stderr and "Traceback" not in r.stderr
    assert masc_cli("validate", str(f1)).returncode == 0


def test_example_runs(tmp_path: Path) -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "tasking_basic", Path(__file__).parents[2] / "examples/tasking_basic.py"
    )
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    res = mod.run(out=tmp_path, n_agents=4, n_tasks=8)
    assert res["example2"]["assigned_tasks"] == 7 and res["random_ring"]["converged"]
    assert res["random_ring"]["diameter"] == 2


def test_disconnected_network_reports_each_component(tmp_path: Path) -> None:
    from masc.sim.registry import scenario_resource

    sc = load_scenario_file(scenario_resource("tasking-example2.yaml"), TaskingScenario)
    net = sc.network.model_copy(update={"graph": "edges", "edges": [(1, 3), (2, 4)]})  # {1,3}, {2,4}, {5}
    _, metrics = execute(TOOLBOX, sc.model_copy(update={"network": net}), tmp_path / "run")
    report = json.loads((tmp_path / "run" / "assignment.json").read_text())
    groups = sorted(c["agent_ids"] for c in report["components"])
    assert groups == [[1, 3], [2, 4], [5]] and metrics["components"] == 3
    assert all(c["agree"] for c in report["components"]) and metrics["converged"]
    # type-2 agents 3, 4 and 5 sit in three components and all want type-2 tasks: some are double-booked
    assert metrics["conflicts"] == len(report["tasks_claimed_by_several_components"]) > 0
    assert sum(len(c["tasks"]) for c in report["components"]) == len(report["assignment"])
    assert metrics["assigned_tasks"] == len({e["task_id"] for e in report["assignment"]})


def test_shipped_scenarios_validate(masc_cli: MascCli) -> None:
    root = Path(__file__).parents[2] / "src/masc/scenarios"
    files = sorted(str(p) for p in root.glob("tasking*.yaml"))
    assert len(files) >= 3  # tasking.yaml, -tethered, -example2 (and tasking-mission.yaml of the mission model)
    r = masc_cli("validate", *files)
    assert r.returncode == 0 and r.stdout.count("valid tasking scenario") == len(files)


def test_agent_without_tasks_gets_an_empty_schedule_and_instance_is_written(tmp_path: Path) -> None:
    from masc.sim.registry import scenario_resource

    sc = load_scenario_file(scenario_resource("tasking-example2.yaml"), TaskingScenario)
    sc = sc.model_copy(update={"compatibility": {"TYPE1": ["TYPE1"], "TYPE2": []}})
    _, metrics = execute(TOOLBOX, sc, tmp_path / "r")
    assert metrics["assigned_tasks"] == 3
    mat = scipy.io.loadmat(tmp_path / "r/schedules/uav_4.mat")
    assert mat["task_xyz_m"].shape == (0, 3) and mat["path_xyz_m"].shape == (1, 3) and mat["task_ids"].size == 0
    js = read_schedule_json(tmp_path / "r/schedules/uav_4.json")
    assert js["task_types"] == [] and js["path_xyz_m"].shape == (1, 3)
    # a random scenario's drawn instance is written out and reproduces the run
    _, m1 = execute(TOOLBOX, TaskingScenario(seed=9), tmp_path / "rand")
    inst = load_scenario_file(tmp_path / "rand/instance.yaml", TaskingScenario)
    assert len(inst.agents) == 5 and len(inst.tasks) == 7
    _, m2 = execute(TOOLBOX, inst, tmp_path / "again")
    assert m1["total_score"] == m2["total_score"] and m1["assigned_tasks"] == m2["assigned_tasks"]
