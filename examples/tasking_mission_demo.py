"""A tasking mission: the shipped example, then a random 12-UAV / 30-request instance with 20 % loss.

Run: ``PYTHONPATH=src python examples/tasking_mission_demo.py``
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from masc.scenario.base import load_scenario_file
from masc.scenario.tasking import TaskingScenario
from masc.sim.registry import RunOptions, execute, scenario_resource
from masc.tasking.mission_instances import mission_instance, to_scenario
from masc.tasking.toolbox import TOOLBOX

KEYS = (
    "requests_serviced",
    "requests_total",
    "baseline_requests_serviced",
    "variations",
    "replan_changes",
    "replan_changes_from_scratch",
    "csg_constraint_met",
    "rounds",
    "messages",
)


def run(
    out: str | Path = "runs/tasking-mission", n_uav: int = 12, n_req: int = 30, seed: int = 1, loss: float = 0.2
) -> dict[str, Any]:
    """Run the shipped mission and a random one (2 UAVs lost at 900 s); returns both metrics dicts."""
    out = Path(out)
    shipped = load_scenario_file(scenario_resource("tasking-mission.yaml"), TaskingScenario)
    _, m1 = execute(TOOLBOX, shipped, out / "shipped", RunOptions())
    inst = mission_instance(n_uav=n_uav, n_req=n_req, seed=seed, area_m=8000.0, n_obstacles=4)
    lost = [int(inst.fleet.ids[0]), int(inst.fleet.ids[-1])]
    sc = to_scenario(inst, loss=loss, seed=seed, max_depth=12, replan_events=[{"t_s": 900.0, "lose_uavs": lost}])
    _, m2 = execute(TOOLBOX, sc, out / "random", RunOptions())
    return {"shipped": m1, "random": m2}


if __name__ == "__main__":
    for name, metrics in run().items():
        print(name, {k: metrics[k] for k in KEYS})
