"""Extra commands of ``masc tasking``: ``random`` writes a seeded random scenario the way MainTestScript.m does."""

from __future__ import annotations

from pathlib import Path

import typer
import yaml

from masc.cli.common import check_file_output, check_range, check_seed, console, fail
from masc.core.errors import MascError
from masc.core.io import atomic_write_text

RANDOM_HEADER = "# written by `masc tasking random`"


def register(app: typer.Typer) -> None:
    @app.command("random")
    def random_cmd(
        agents: int = typer.Option(5, "--agents", "-n", help="Number of agents N (first half QUAD, rest CAR)"),
        tasks: int = typer.Option(7, "--tasks", "-m", help="Number of tasks M (first half TRACK, rest RESCUE)"),
        seed: int = typer.Option(0, "--seed", "-s", help="Seed of the instance"),
        max_depth: int = typer.Option(3, "--max-depth", help="Maximum bundle length (MAX_DEPTH)"),
        out: Path = typer.Option(..., "--out", "-o", help="Scenario YAML to write"),
        force: bool = typer.Option(False, "--force", help="Replace --out even if this command did not write it"),
    ) -> None:
        """Write a random scenario (agents and tasks uniform in the seed's world box, as MainTestScript.m)."""
        from masc.scenario.limits import MAX_TASKING_AGENTS, MAX_TASKING_TASKS
        from masc.scenario.tasking import TaskingScenario, random_instance

        check_range("--agents", agents, 1, MAX_TASKING_AGENTS)
        check_range("--tasks", tasks, 1, MAX_TASKING_TASKS)
        check_seed(seed)
        check_range("--max-depth", max_depth, 1, MAX_TASKING_TASKS)
        check_file_output(out, force, RANDOM_HEADER)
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
            atomic_write_text(
                out,
                f"{RANDOM_HEADER} --agents {agents} --tasks {tasks} --seed {seed}\n"
                + yaml.safe_dump(data, sort_keys=False),
            )
        except OSError as err:
            fail(f"{out}: cannot write ({err.strerror})")
        console.print(f"wrote {out}: {agents} agents, {tasks} tasks, seed {seed}")
