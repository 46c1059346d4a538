"""CBBA on the seed's Example 2, then on a random MainTestScript-like instance over a ring network.

Run: ``PYTHONPATH=src python examples/tasking_basic.py``
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from masc.scenario.base import load_scenario_file
from masc.scenario.tasking import NetworkSpec, TaskingScenario
from masc.sim.registry import RunOptions, execute, scenario_resource
from masc.tasking.toolbox import TOOLBOX


def run(
    out: str | Path = "runs/tasking-example", n_agents: int = 8, n_tasks: int = 20, seed: int = 3, animate: bool = False
) -> dict[str, Any]:
    """Run Example 2 and a random instance; returns both metrics dicts."""
    out = Path(out)
    example2 = load_scenario_file(scenario_resource("tasking-example2.yaml"), TaskingScenario)
    _, m2 = execute(TOOLBOX, example2, out / "example2", RunOptions(animate=animate))
    rand = TaskingScenario(seed=seed, random_agents=n_agents, random_tasks=n_tasks, network=NetworkSpec(graph="ring"))
    _, mr = execute(TOOLBOX, rand, out / "random-ring", RunOptions(animate=animate))
    return {"example2": m2, "random_ring": mr}


if __name__ == "__main__":
    result = run()
    for name, metrics in result.items():
        print(name, {k: metrics[k] for k in ("total_score", "real_score", "assigned_tasks", "rounds", "converged")})
