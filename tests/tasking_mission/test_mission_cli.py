"""`masc tasking run` on a mission scenario: run folder, metrics, determinism, bad input, plain CBBA untouched."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from conftest import MascCli
from masc.runtime.monitor import SAFETY_METRIC_KEYS
from masc.scenario.base import load_scenario_file
from masc.scenario.tasking import TaskingScenario
from masc.scenario.tasking_mission import NewUavSpec, PartitionSpec, ReplanEventSpec
from masc.sim.registry import RunOptions, execute, scenario_resource
from masc.tasking.toolbox import TOOLBOX

MISSION_KEYS = {
    "requests_serviced",
    "requests_total",
    "variations",
    "replan_changes",
    "csg_constraint_met",
    "total_score",
    "real_score",
    "rounds",
    "converged",
    "assigned_tasks",
    "conflicts",
    "messages",
    "wall_time_s",
}


def _example() -> TaskingScenario:
    return load_scenario_file(scenario_resource("tasking-mission.yaml"), TaskingScenario)


def test_cli_runs_the_shipped_mission(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "run"
    r = masc_cli("tasking", "run", str(scenario_resource("tasking-mission.yaml")), "--out", str(out))
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert MISSION_KEYS <= set(m)
    assert m["requests_total"] == 13 and 8 <= m["requests_serviced"] <= 13
    assert m["conflicts"] == 0 and m["converged"] is True and m["csg_constraint_met"] is True
    assert m["replan_changes"] < m["replan_changes_from_scratch"]
    assert m["variations"] >= 1
    for png in ("map.png", "gantt.png", "csg_link.png"):
        assert (out / png).stat().st_size > 10_000
    mission = json.loads((out / "mission.json").read_text())
    served = [q for q in mission["requests"] if q["serviced"] and q["kind"] == "request"]
    assert len(served) == m["requests_serviced"]
    for q in served:
        assert len(q["uavs"]) >= q["k"]
    assert len(mission["replans"]) == 2 and mission["replans"][0]["kept_under_way"] > 0
    var = json.loads((out / "variations.json").read_text())["variations"]
    assert all(v["reason"] for v in var)
    sug = [v["suggested"] for v in var if v["suggested"]]
    assert sug and all(s["verified"] for s in sug)
    assert {s["scenario_field"] for s in sug} <= {
        "latest_first_visit_s",
        "min_duration_s",
        "max_interval_s",
        "uavs_required",
        "uav_types",
    }
    ts = np.load(out / "timeseries.npz")
    assert ts["uav_xyz_m"].shape[1:] == (8, 3) and ts["uavs_alive"][-1] == 7  # UAV 3 lost at 900 s
    # the plan flown through the safety layer: every run's safety figures, kept apart and inside the fence
    assert SAFETY_METRIC_KEYS <= set(m) and {"tasks_reached", "tasks_total", "shared_services"} <= set(m)
    assert m["min_separation_m"] >= 20.0 and m["separation_violations"] == 0 and m["geofence_violation_s"] == 0
    assert m["tasks_reached"] == m["tasks_total"] == len(json.loads((out / "flight_tasks.json").read_text()))
    assert ts["flight_xyz_m"].shape[1:] == (8, 3) and not ts["flight_alive"][-1, 2]  # UAV 3 no longer counted
    assert ts["separation_losses"].shape == (0, 3)


def test_mission_is_deterministic_and_plain_cbba_is_unchanged(tmp_path: Path) -> None:
    sc = _example().model_copy(update={"replan_events": []})
    sc = sc.model_copy(update={"mission": sc.mission.model_copy(update={"verify_variations": False})})
    _, a = execute(TOOLBOX, sc, tmp_path / "a", RunOptions())
    _, b = execute(TOOLBOX, sc, tmp_path / "b", RunOptions())
    a.pop("wall_time_s")
    b.pop("wall_time_s")
    assert a == b
    _, plain = execute(TOOLBOX, TOOLBOX.load_default(), tmp_path / "plain", RunOptions())
    assert "requests_total" not in plain and plain["assigned_tasks"] == 5


def test_mission_over_delayed_partitioned_links(tmp_path: Path) -> None:
    sc = _example()
    part = PartitionSpec(start_round=0, end_round=15, groups=[[1, 2, 3, 4], [5, 6, 7, 8]])
    links = sc.links.model_copy(update={"delay_max_rounds": 2, "partitions": [part]})
    mission = sc.mission.model_copy(update={"variations": False})
    # the plan is under test here (the guarded flight is the shipped mission's test): the guard off is faster
    sc = TaskingScenario.model_validate(
        {
            **sc.model_dump(),
            "links": links.model_dump(),
            "mission": mission.model_dump(),
            "replan_events": [],
            "safety": {"enabled": False},
        }
    )
    _, m = execute(TOOLBOX, sc, tmp_path / "run", RunOptions(animate=True))
    assert m["converged"] is True and m["conflicts"] == 0 and m["requests_serviced"] >= 8
    assert (tmp_path / "run" / "animation.gif").stat().st_size > 50_000


def test_csg_restored_and_new_uav_events(tmp_path: Path) -> None:
    sc = _example()
    events = [
        ReplanEventSpec(
            t_s=1000.0,
            csg_restored=True,
            add_uavs=[NewUavSpec(id=9, type="SLOW", x_m=3000.0, y_m=2500.0, heading_deg=90.0)],
        ),
    ]
    mission = sc.mission.model_copy(update={"variations": False})
    sc = TaskingScenario.model_validate(
        {
            **sc.model_dump(),
            "mission": mission.model_dump(),
            "replan_events": [e.model_dump() for e in events],
            "safety": {"enabled": False},  # the plan is under test here
        }
    )
    _, m = execute(TOOLBOX, sc, tmp_path / "run", RunOptions())
    sched = json.loads((tmp_path / "run" / "mission_schedules.json").read_text())
    relay = [v["start_s"] for vs in sched.values() for v in vs if v["label"] == "CSG"]
    assert relay and min(relay) >= 1000.0  # the CSG was unreachable before it was restored
    assert "9" in sched and all(v["start_s"] >= 1000.0 for v in sched["9"])
    horizon = max(r.latest_first_visit_s + r.min_duration_s for r in sc.requests)
    horizon = max([horizon] + [(r.revisit_until_s or 0) + r.min_duration_s for r in sc.requests])
    assert m["csg_windows"] == int(np.ceil((horizon - 1000.0) / 900.0)) and m["csg_constraint_met"] is True
    mj = json.loads((tmp_path / "run" / "mission.json").read_text())
    assert len(mj["replans"]) == 1 and mj["replans"][0]["changes"] <= mj["replans"][0]["from_scratch_changes"]


def _write(tmp_path: Path, data: dict) -> Path:
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


def test_bad_mission_input_exits_2_and_names_the_field(masc_cli: MascCli, tmp_path: Path) -> None:
    base = yaml.safe_load(scenario_resource("tasking-mission.yaml").read_text())
    cases = [
        ({**base, "requests": [{**base["requests"][0], "uav_types": ["HELI"]}]}, "requests[0].uav_types"),
        ({**base, "requests": [{**base["requests"][0], "uavs_needed": 2}]}, "uavs_needed"),
        ({**base, "requests": [{**base["requests"][0], "latest_first_visit_s": 10.0}]}, "requests[0]"),
        ({**base, "replan_events": [{"t_s": 100.0, "lose_uavs": [42]}]}, "lose_uavs"),
        ({**base, "agents": []}, "agents"),
    ]
    for data, needle in cases:
        r = masc_cli("tasking", "run", str(_write(tmp_path, data)), "--out", str(tmp_path / "o"))
        assert r.returncode == 2, (needle, r.stdout, r.stderr)
        text = r.stdout + r.stderr
        assert needle in text and "Traceback" not in text, text
