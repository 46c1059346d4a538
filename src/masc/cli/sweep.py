"""``masc sweep SPEC.yaml --out DIR [--workers N | --scheduler tcp://HOST:8786]``: many runs, one table."""

from __future__ import annotations

import logging
import re
import sys
from pathlib import Path
from typing import Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from masc.cli.common import Interrupted, console, err_console, fail
from masc.core.errors import MascError

MAX_WORKERS = 1024
SCHEDULER_RE = re.compile(r"^(tcp|tls|ucx)://[^\s/]+:\d{1,5}$")
ERRORS_SHOWN = 5


def _check_options(workers: int | None, scheduler: str | None) -> None:
    if workers is not None and scheduler is not None:
        fail("--workers and --scheduler: give one (the cluster's workers are set where the cluster is started)")
    if workers is not None and not 1 <= workers <= MAX_WORKERS:
        fail(f"--workers: must be an integer in [1, {MAX_WORKERS}], got {workers}")
    if scheduler is not None and not SCHEDULER_RE.match(scheduler):
        fail(f"--scheduler: must be an address like tcp://HOST:8786, got {scheduler!r}")


def _executor(workers: int | None, scheduler: str | None) -> Any:
    from masc.sweeps.executors import DaskCluster, LocalPool

    if scheduler is None:
        return LocalPool(workers)
    # the cluster's own log lines (connections, retiring workers) are not the sweep's: keep the screen to progress
    for name in ("distributed", "distributed.client", "distributed.worker"):
        logging.getLogger(name).setLevel(logging.ERROR)
    return DaskCluster(scheduler)


def sweep(
    spec: Path = typer.Argument(..., help="Sweep spec (YAML); see docs/sweeps.md"),
    out: Path = typer.Option(..., "--out", "-o", help="Sweep folder: created, or resumed when it holds this sweep"),
    workers: int | None = typer.Option(None, "--workers", "-w", help="Local worker processes (default: all cores)"),
    scheduler: str | None = typer.Option(None, "--scheduler", help="Run on a Dask cluster: tcp://HOST:8786"),
    retry_failed: bool = typer.Option(False, "--retry-failed", help="Run the failed runs in the table again"),
    plots: bool = typer.Option(True, "--plots/--no-plots", help="Write summary.csv and the summary figures"),
) -> None:
    """Run a scenario over a parameter grid or random draws and seeds; one table of parameters and metrics."""
    from masc.sweeps.engine import TABLE, check_output, run_sweep
    from masc.sweeps.spec import load_sweep

    _check_options(workers, scheduler)
    try:
        loaded = load_sweep(spec)
        check_output(out.absolute(), loaded)  # refuse a folder that is not ours before starting any worker
        executor = _executor(workers, scheduler)
    except MascError as err:
        fail(err)
        return
    quiet = not sys.stderr.isatty() and not sys.stdout.isatty()
    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    failed = 0
    label = f"sweep ({executor.name}, {executor.workers} workers)"
    try:
        with Progress(*columns, console=err_console, disable=quiet, transient=False) as prog:
            task = prog.add_task(label, total=None)

            def progress(done: int, total: int, row: dict[str, Any] | None) -> None:
                nonlocal failed
                if row is not None and row["status"] != "ok":
                    failed += 1
                suffix = f", [red]{failed} failed[/]" if failed else ""
                prog.update(task, total=total, completed=done, description=f"{label}{suffix}")

            outcome = run_sweep(loaded, out, executor, progress=progress, retry_failed=retry_failed, summary=plots)
    except Interrupted as stop:
        err_console.print(
            f"interrupted: the runs that finished are in {out / TABLE}; run the same command again to resume",
            highlight=False,
            soft_wrap=True,
        )
        raise typer.Exit(stop.exit_code) from None
    except MascError as err:
        fail(err)
        return
    finally:
        executor.close()
    summary = Table(title=f"Sweep {loaded.spec.name or spec.name}: {outcome.out}", show_header=False)
    summary.add_column("")
    summary.add_column("", overflow="fold")
    summary.add_row("runs", f"{outcome.done} run now, {outcome.skipped} already in the table")
    summary.add_row("failed", str(outcome.failed))
    for f in outcome.files:
        summary.add_row("wrote", str(f))
    console.print(summary)
    for line in outcome.errors[:ERRORS_SHOWN]:
        err_console.print(f"[red]failed:[/] {line}", highlight=False, soft_wrap=True)
    if len(outcome.errors) > ERRORS_SHOWN:
        err_console.print(f"... and {len(outcome.errors) - ERRORS_SHOWN} more (column error of the table)")


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)
