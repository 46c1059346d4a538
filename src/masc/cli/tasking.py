"""Extra commands of ``masc tasking``: ``random`` writes a seeded random scenario the way MainTestScript.m does."""

from __future__ import annotations

from pathlib import Path

import typer
import yaml

from masc.cli.common import console, fail
from masc.core.errors import MascError
from masc.core.io import atomic_write_text


def register(app: typer.Typer) -> None:
    @app.command("random")
    def random_cmd(
        agents: int = typer.Option(5, "--agents", "-n", help="Number of agents N (first half QUAD, rest CAR)"),
        tasks: int = typer.Option(7, "--tasks", "-m", help="Number of tasks M (first half TRACK, rest RESCUE)"),
        seed: int = typer.Option(0, "--seed", "-s", help="Seed of the instance"),
        max_depth: int = typer.Option(3, "--max-depth", help="Maximum bundle length (MAX_DEPTH)"),
        out: Path = typer.Option(..., "--out", "-o", help="Scenario YAML to write"),
    ) -> None:
        """Write a random scenario (agents and tasks uniform in the seed's world box, as MainTestScript.m)."""
        from masc.scenario.tasking import TaskingScenario, random_instance

        if agents < 1 or tasks < 1:
            fail(f"--agents and --tasks must be >= 1 (got {agents}, {tasks})")
        if seed < 0:
            fail(f"--seed must be >= 0 (got {seed})")
        if max_depth < 1:
            fail(f"--max-depth must be >= 1 (got {max_depth})")
        try:
            base = TaskingScenario(seed=seed, max_depth=max_depth)
            a, t = random_instance(agents, tasks, seed, base)
            sc = base.model_copy(update={"agents": a, "tasks": t, "name": f"random N={agents} M={tasks} seed={seed}"})
            sc = TaskingScenario.model_validate(sc.model_dump())
        except MascError as err:
            fail(err)
        data = sc.model_dump(mode="json", exclude_none=True)
        data.pop("random_agents", None)
        data.pop("random_tasks", None)
        try:
            atomic_write_text(out, yaml.safe_dump(data, sort_keys=False))
        except OSError as err:
            fail(f"{out}: cannot write ({err.strerror})")
        console.print(f"wrote {out}: {agents} agents, {tasks} tasks, seed {seed}")
