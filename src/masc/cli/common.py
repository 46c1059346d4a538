"""Helpers every CLI command uses: progress bars, error reporting, the standard ``run`` command."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from masc.core.errors import MascError
from masc.sim.registry import RunOptions, Toolbox, execute

console = Console()
err_console = Console(stderr=True)

EXIT_BAD_INPUT = 2


def fail(err: MascError | str) -> None:
    """Print one clear error and exit with code 2."""
    err_console.print(f"[bold red]error:[/] {err}", highlight=False, markup=True, soft_wrap=True)
    raise typer.Exit(EXIT_BAD_INPUT)


class StageBars:
    """One rich progress row per stage of a run, in the order the stages are reported.

    Called as ``bars(stage, fraction)`` (the library's :data:`~masc.sim.registry.StageProgressFn`; a None
    fraction shows the stage busy with its elapsed time) or as ``bars(fraction)`` for work of one stage
    (a trainer's progress). A stage is completed when the next one begins, and all at the end."""

    def __init__(self, prog: Progress, label: str) -> None:
        self.prog = prog
        self.label = label
        self.tasks: dict[str, TaskID] = {}
        self.current: str | None = None

    def __call__(self, stage_or_fraction: str | float, fraction: float | None = None) -> None:
        if isinstance(stage_or_fraction, str):
            stage = stage_or_fraction
        else:
            stage, fraction = "", float(stage_or_fraction)
        if stage != self.current:
            self._finish_current()
            self.current = stage
            if stage not in self.tasks:
                name = f"{self.label}: {stage}" if stage else self.label
                self.tasks[stage] = self.prog.add_task(name, total=None if fraction is None else 1.0)
        task = self.tasks[stage]
        if fraction is None:
            self.prog.update(task, total=None)
        else:
            self.prog.update(task, total=1.0, completed=min(1.0, max(0.0, float(fraction))))

    def _finish_current(self) -> None:
        if self.current is not None:
            self.prog.update(self.tasks[self.current], total=1.0, completed=1.0)

    def finish(self) -> None:
        self._finish_current()
        self.current = None


@contextlib.contextmanager
def progress_bar(label: str) -> Iterator[StageBars]:
    """Rich progress rows for a run (one per stage) or a single piece of work; yields the callback."""
    quiet = not sys.stderr.isatty() and not sys.stdout.isatty()
    with Progress(
        TextColumn("[bold]{task.description:<28}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=err_console,
        disable=quiet,
        transient=False,
    ) as prog:
        bars = StageBars(prog, label)
        yield bars
        bars.finish()


def format_value(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, dict):
        return ", ".join(f"{k}={format_value(x)}" for k, x in list(v.items())[:4])
    if isinstance(v, list):
        return f"[{len(v)} values]" if len(v) > 4 else ", ".join(format_value(x) for x in v)
    return str(v)


def metrics_table(title: str, metrics: dict[str, Any], keys: tuple[str, ...] | None = None) -> Table:
    table = Table(title=title, show_header=True, header_style="bold")
    table.add_column("metric")
    table.add_column("value", overflow="fold")
    for k in keys or tuple(metrics):
        if k in metrics:
            table.add_row(k, format_value(metrics[k]))
    return table


def run_and_report(
    toolbox: Toolbox, scenario_path: Path | None, out: Path, seed: int | None, animate: bool
) -> dict[str, Any]:
    """Load, run with a progress bar, publish the run folder and print the summary."""
    try:
        scenario = toolbox.load(scenario_path)
        with progress_bar(f"{toolbox.name} run") as progress:
            folder, metrics = execute(toolbox, scenario, out, RunOptions(seed=seed, animate=animate, progress=progress))
    except MascError as err:
        fail(err)
    console.print(metrics_table(f"{toolbox.title}: {folder}", metrics, toolbox.summary_keys or None))
    return metrics


def add_standard_run(app: typer.Typer, toolbox: Toolbox) -> None:
    """``masc <name> run [SCENARIO] --out DIR [--seed N] [--animate]``."""

    def run(
        scenario: Path | None = typer.Argument(None, help="Scenario YAML (default: the embedded default)"),
        out: Path = typer.Option(Path(f"runs/{toolbox.name}"), "--out", "-o", help="Run folder to write"),
        seed: int | None = typer.Option(None, "--seed", help="Override the scenario's seed"),
        animate: bool = typer.Option(False, "--animate", help="Also write an animation"),
    ) -> None:
        run_and_report(toolbox, scenario, out, seed, animate)

    run.__doc__ = f"Run a {toolbox.title} scenario and write its run folder."
    app.command("run")(run)
