"""``masc``: the command-line interface.

Global commands: ``--version``, ``demo``, ``validate FILE``, ``schema KIND``. Every discovered toolbox adds a
command group (``masc formation run ...``).
"""

from __future__ import annotations

import datetime as dt
import importlib
import json
import signal
from pathlib import Path

import typer

from masc import __version__
from masc.cli.common import (
    Interrupted,
    add_standard_run,
    console,
    err_console,
    fail,
    interruptible,
    progress_bar,
    raise_interrupted,
)
from masc.core.errors import MascError
from masc.sim.registry import RunOptions, discover, execute, load_any_scenario

app = typer.Typer(
    name="masc",
    help="MASC: cooperative teams of UAVs (formation, vision, tasking, search, coverage).",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)


def _version(value: bool) -> None:
    if value:
        console.print(f"masc {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version"),
) -> None:
    """MASC command-line interface."""


@app.command()
def demo(
    out: Path = typer.Option(Path("runs"), "--out", "-o", help="Folder under which demo-<timestamp>/ is written"),
    quick: bool = typer.Option(False, "--quick", help="Shortened scenarios (seconds instead of minutes)"),
    animate: bool = typer.Option(True, "--animate/--no-animate", help="Write each toolbox's animation"),
) -> None:
    """Run the default scenario of every toolbox and print a summary."""
    toolboxes = discover()
    stamp = dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    root = out / f"demo-{stamp}"
    rows = []
    for name, tb in toolboxes.items():
        try:
            scenario = tb.load_default()
            if quick and tb.shorten is not None:
                scenario = tb.shorten(scenario)
            with interruptible(root / name), progress_bar(f"{name:<10}") as progress:
                folder, metrics = execute(tb, scenario, root / name, RunOptions(animate=animate, progress=progress))
        except MascError as err:
            fail(err)
        rows.append((tb, folder, metrics))
    from rich.table import Table

    table = Table(title=f"MASC demo: {root}", header_style="bold")
    table.add_column("toolbox")
    table.add_column("key metrics", overflow="fold")
    for tb, _folder, metrics in rows:
        keys = tb.summary_keys or tuple(metrics)[:5]
        from masc.cli.common import format_value

        table.add_row(tb.title, "; ".join(f"{k} = {format_value(metrics[k])}" for k in keys if k in metrics))
    console.print(table)
    if not rows:
        console.print("no toolboxes are installed")


@app.command()
def validate(files: list[Path] = typer.Argument(..., help="Scenario YAML files")) -> None:
    """Check scenario files: exit 0, or exit 2 with one line per problem (file: field: reason)."""
    problems: list[str] = []
    for f in files:
        try:
            tb, _ = load_any_scenario(f)
            console.print(f"{f}: valid {tb.name} scenario")
        except MascError as err:
            problems.append(str(err))
    if problems:
        fail("\n".join(problems))


@app.command()
def schema(kind: str = typer.Argument(..., help="Toolbox name, e.g. formation")) -> None:
    """Print the JSON Schema of a toolbox's scenario."""
    toolboxes = discover()
    if kind not in toolboxes:
        fail(f"unknown kind {kind!r} (one of {sorted(toolboxes)})")
    console.print_json(json.dumps(toolboxes[kind].scenario_model.model_json_schema()))


def _add_toolbox_groups() -> None:
    for name, tb in discover().items():
        group = typer.Typer(help=f"{tb.title}.", no_args_is_help=True)
        if tb.standard_run_command:
            add_standard_run(group, tb)
        if tb.cli_module:
            importlib.import_module(tb.cli_module).register(group)
        app.add_typer(group, name=name)


_add_toolbox_groups()
importlib.import_module("masc.cli.ui").register(app)
importlib.import_module("masc.cli.sweep").register(app)

from masc.cli.usarsim import app as usarsim_app  # noqa: E402  (a bridge, not a scenario toolbox)

app.add_typer(usarsim_app, name="usarsim")

from masc.cli.mavlink import app as mavlink_app  # noqa: E402  (a bridge, not a scenario toolbox)

app.add_typer(mavlink_app, name="mavlink")


def main() -> None:
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, raise_interrupted)
    try:
        app()
    except Interrupted as stop:  # outside a run (a run says which folder it did not write)
        err_console.print("interrupted: nothing written", highlight=False)
        raise SystemExit(stop.exit_code) from None
    except MascError as err:  # raised outside a command's own handling
        try:
            fail(err)
        except typer.Exit as exit_:
            raise SystemExit(exit_.exit_code) from None
