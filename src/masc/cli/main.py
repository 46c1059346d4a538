"""``masc``: the command-line interface.

Global commands: ``--version``, ``demo``, ``validate FILE``, ``schema KIND``. Every discovered toolbox adds a
command group (``masc formation run ...``).

The toolbox groups, the bridges (``usarsim``, ``mavlink``), ``ui`` and ``sweep`` are built when first asked for
(:class:`LazyRoot`): ``masc formation run`` imports the formation toolbox and nothing of the others (their
imports, shapely, cv2, scipy's optimisers, cost seconds at start-up). ``masc --help`` builds them all.
"""

from __future__ import annotations

import datetime as dt
import importlib
import importlib.util
import json
import pkgutil
import signal
from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer
from typer._click import Command as TyperCommand
from typer.core import TyperGroup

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
from masc.sim.registry import RunOptions, Toolbox, discover, execute, load_any_scenario


def _toolbox(name: str) -> Toolbox | None:
    """The toolbox called ``name``, importing only its own package when it is ``masc.<name>`` (the usual case;
    a toolbox named otherwise is found by :func:`masc.sim.registry.discover`, which imports them all)."""
    import masc

    packages = {info.name for info in pkgutil.iter_modules(masc.__path__) if info.ispkg}
    if name in packages and importlib.util.find_spec(f"masc.{name}.toolbox") is not None:
        tb = importlib.import_module(f"masc.{name}.toolbox").TOOLBOX
        if isinstance(tb, Toolbox) and tb.name == name:
            return tb
    return discover().get(name)


def _toolbox_group(name: str) -> TyperCommand | None:
    """``masc <toolbox> ...``: the standard ``run`` and the toolbox's own commands."""
    tb = _toolbox(name)
    if tb is None:
        return None
    group = typer.Typer(help=f"{tb.title}.", no_args_is_help=True)
    if tb.standard_run_command:
        add_standard_run(group, tb)
    if tb.cli_module:
        importlib.import_module(tb.cli_module).register(group)
    return typer.main.get_group(group)


def _registered(module: str, name: str) -> Callable[[], TyperCommand]:
    """The command ``name`` that a CLI module adds to the root with ``register(app)`` (``ui``, ``sweep``)."""

    def build() -> TyperCommand:
        holder = typer.Typer()
        importlib.import_module(module).register(holder)
        return typer.main.get_group(holder).commands[name]

    return build


def _bridge(module: str) -> Callable[[], TyperCommand]:
    """A bridge's own command group (the ``app`` of its CLI module)."""
    return lambda: typer.main.get_group(importlib.import_module(module).app)


class LazyRoot(TyperGroup):
    """The root group: the global commands are built eagerly, the others when first looked up."""

    def list_commands(self, ctx: Any) -> list[str]:
        names = list(self.commands)
        return names + [n for n in [*discover(), *LAZY] if n not in names]

    def get_command(self, ctx: Any, cmd_name: str) -> TyperCommand | None:
        if cmd_name not in self.commands:
            built = _build(cmd_name)
            if built is not None:
                built.name = cmd_name
                self.commands[cmd_name] = built
        return self.commands.get(cmd_name)

    def resolve_command(self, ctx: Any, args: list[str]) -> tuple[str | None, TyperCommand | None, list[str]]:
        if args and self.get_command(ctx, args[0]) is None:
            for name in self.list_commands(ctx):  # an unknown name: build all, so the error suggests the nearest
                self.get_command(ctx, name)
        return super().resolve_command(ctx, args)


def _build(name: str) -> TyperCommand | None:
    """The command ``name``: a registered command, a bridge or a toolbox group; None if there is none."""
    return LAZY[name]() if name in LAZY else _toolbox_group(name)


app = typer.Typer(
    cls=LazyRoot,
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


LAZY: dict[str, Callable[[], TyperCommand]] = {
    "ui": _registered("masc.cli.ui", "ui"),
    "sweep": _registered("masc.cli.sweep", "sweep"),
    "usarsim": _bridge("masc.cli.usarsim"),  # a bridge, not a scenario toolbox
    "mavlink": _bridge("masc.cli.mavlink"),
}
"""Commands other than the toolbox groups that are built only when asked for, by the name they are called."""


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
