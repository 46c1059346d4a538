"""Helpers every CLI command uses: progress bars, error reporting, the standard ``run`` command."""

from __future__ import annotations

import contextlib
import logging
import math
import os
import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from types import FrameType
from typing import Any

import typer
from rich.console import Console
from rich.logging import RichHandler
from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

import masc.transports  # noqa: F401  (registers the zenoh transport for --transport and runtime.transport)
from masc.core.errors import MascError
from masc.scenario.base import parse_scenario
from masc.sim.registry import RunOptions, Toolbox, execute
from masc.sim.runfolder import RunFolder

console = Console()
err_console = Console(stderr=True)

EXIT_BAD_INPUT = 2
SEED_MAX = 2**63 - 1
INTERRUPT_GRACE_S = 0.6
"""After SIGINT/SIGTERM the run has this long to unwind; then the staging is removed and the process exits."""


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


def check_range(
    name: str, value: float | None, lo: float | None = None, hi: float | None = None, *, lo_open: bool = False
) -> None:
    """Exit 2 with one line unless ``value`` is a finite number in ``[lo, hi]`` (``(lo, hi]`` when ``lo_open``)."""
    if value is None:
        return
    low_ok = lo is None or (value > lo if lo_open else value >= lo)
    if math.isfinite(value) and low_ok and (hi is None or value <= hi):
        return
    left = "(" if lo_open else "["
    bounds = f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]"
    fail(f"{name}: must be a finite number in {bounds}, got {value:g}")


def check_seed(seed: int | None) -> None:
    if seed is not None and not 0 <= seed <= SEED_MAX:
        fail(f"--seed: must be an integer in [0, 2^63 - 1], got {seed}")


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived during a run (a BaseException, so that no ``except Exception`` swallows it)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.exit_code = 128 + signum


def raise_interrupted(signum: int, frame: FrameType | None) -> None:
    """Signal handler: raise :class:`Interrupted` in the main thread."""
    raise Interrupted(signum)


def _interrupt_line(out: Path) -> str:
    return f"interrupted: nothing written to {out}"


@contextlib.contextmanager
def interruptible(out: Path) -> Iterator[None]:
    """Stop a run on SIGINT/SIGTERM: one line, staging removed, exit 130 (SIGINT) or 143 (SIGTERM).

    The signal handler raises :class:`Interrupted` in the main thread, so the run unwinds and its staging
    folder is discarded. A run stuck in one long native call (numpy, shapely) only sees the signal when the
    call returns: a watchdog thread, woken through ``signal.set_wakeup_fd``, then removes the staging itself
    and exits after :data:`INTERRUPT_GRACE_S`.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    read_fd, write_fd = os.pipe()
    os.set_blocking(write_fd, False)
    unwound = threading.Event()

    def watchdog() -> None:
        while True:
            try:
                data = os.read(read_fd, 1)
            except OSError:
                return
            if not data or unwound.is_set():
                return
            if data[0] in (signal.SIGINT, signal.SIGTERM):
                break
        if unwound.wait(INTERRUPT_GRACE_S):
            return
        for folder in list(RunFolder.active):
            folder.discard()
        err_console.print(_interrupt_line(out), highlight=False, soft_wrap=True)
        sys.stderr.flush()
        os._exit(128 + data[0])

    previous = {sig: signal.signal(sig, raise_interrupted) for sig in (signal.SIGINT, signal.SIGTERM)}
    previous_fd = signal.set_wakeup_fd(write_fd, warn_on_full_buffer=False)
    thread = threading.Thread(target=watchdog, name="masc-interrupt-watchdog", daemon=True)
    thread.start()
    try:
        yield
    except Interrupted as stop:
        unwound.set()
        err_console.print(_interrupt_line(out), highlight=False, soft_wrap=True)
        raise typer.Exit(stop.exit_code) from None
    finally:
        unwound.set()
        signal.set_wakeup_fd(previous_fd)
        for sig, old in previous.items():
            signal.signal(sig, old)
        os.close(write_fd)
        thread.join(1.0)
        os.close(read_fd)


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
    toolbox: Toolbox,
    scenario_path: Path | None,
    out: Path,
    seed: int | None,
    animate: bool,
    force: bool = False,
    transport: str | None = None,
) -> dict[str, Any]:
    """Load, run with a progress bar, publish the run folder and print the summary.

    ``transport`` (``--transport``) replaces the scenario's ``runtime.transport``."""
    check_seed(seed)
    if transport is not None and transport not in TRANSPORTS:
        fail(f"--transport: {transport!r} is not one of {list(TRANSPORTS)}")
    try:
        scenario = toolbox.load(scenario_path)
        if transport is not None:
            runtime = scenario.runtime.model_copy(update={"transport": transport})  # type: ignore[attr-defined]
            # validated again: a scenario may allow a transport only with some of its settings
            fields = {**dict(scenario), "runtime": runtime}
            scenario = parse_scenario(
                fields, type(scenario), f"{scenario_path or 'the default scenario'} with --transport"
            )
        with interruptible(out), progress_bar(f"{toolbox.name} run") as progress:
            options = RunOptions(seed=seed, animate=animate, progress=progress, force=force)
            folder, metrics = execute(toolbox, scenario, out, options)
    except MascError as err:
        fail(err)
    if folder != out.absolute().resolve():
        err_console.print(f"{out} is not a run folder of ours: the run was written to {folder}", highlight=False)
    console.print(metrics_table(f"{toolbox.title}: {folder}", metrics, toolbox.summary_keys or None))
    return metrics


def check_file_output(path: Path, force: bool, header: str) -> None:
    """Exit 2 unless ``path`` may be written: absent, a file this command wrote (it starts with ``header``),
    or any file with ``--force`` (the user's explicit choice to replace it). A folder is always refused."""
    if path.is_dir():
        fail(f"{path}: is a folder; --out names the file to write")
    if not path.exists() or force:
        return
    try:
        with path.open("rb") as fh:
            ours = fh.read(len(header.encode("utf-8"))) == header.encode("utf-8")
    except OSError as err:
        fail(f"{path}: cannot be read ({err.strerror})")
        return
    if not ours:
        fail(f"{path}: exists and was not written by this command; choose another --out, or add --force to replace it")


TRANSPORTS = ("inprocess", "zenoh")
TRANSPORT_HELP = (
    "Where the agents run: inprocess, or zenoh (each agent its own OS process, lockstep over eclipse-zenoh); "
    "replaces the scenario's runtime.transport"
)

FORCE_HELP = (
    "If --out is not empty and not a run folder of ours, write the run to a new timestamped folder beside it "
    "(nothing there is replaced); without --force that is refused"
)


def add_standard_run(app: typer.Typer, toolbox: Toolbox) -> None:
    """``masc <name> run [SCENARIO] --out DIR [--seed N] [--animate]``."""

    def run(
        scenario: Path | None = typer.Argument(None, help="Scenario YAML (default: the embedded default)"),
        out: Path = typer.Option(Path(f"runs/{toolbox.name}"), "--out", "-o", help="Run folder to write"),
        seed: int | None = typer.Option(None, "--seed", help="Override the scenario's seed"),
        animate: bool = typer.Option(False, "--animate", help="Also write an animation"),
        force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    ) -> None:
        run_and_report(toolbox, scenario, out, seed, animate, force)

    def run_hosted(
        scenario: Path | None = typer.Argument(None, help="Scenario YAML (default: the embedded default)"),
        out: Path = typer.Option(Path(f"runs/{toolbox.name}"), "--out", "-o", help="Run folder to write"),
        seed: int | None = typer.Option(None, "--seed", help="Override the scenario's seed"),
        animate: bool = typer.Option(False, "--animate", help="Also write an animation"),
        force: bool = typer.Option(False, "--force", help=FORCE_HELP),
        transport: str | None = typer.Option(None, "--transport", help=TRANSPORT_HELP),
    ) -> None:
        run_and_report(toolbox, scenario, out, seed, animate, force, transport)

    # a toolbox whose scenarios have a runtime block can host its agents elsewhere (docs/transports.md)
    chosen = run_hosted if "runtime" in toolbox.scenario_model.model_fields else run
    chosen.__doc__ = f"Run a {toolbox.title} scenario and write its run folder."
    app.command("run")(chosen)


LOG_LEVELS = {"debug": logging.DEBUG, "info": logging.INFO, "warning": logging.WARNING, "error": logging.ERROR}


def setup_logging(level: str) -> None:
    """Send the ``masc`` loggers (the bridges' servers and links) to stderr through rich, at ``--log-level``."""
    if level.lower() not in LOG_LEVELS:
        fail(f"--log-level: {level!r} is not one of {sorted(LOG_LEVELS)}")
    root = logging.getLogger("masc")
    root.handlers.clear()
    handler = RichHandler(console=err_console, show_path=False, rich_tracebacks=False, markup=False)
    handler.setFormatter(logging.Formatter("%(message)s"))
    root.addHandler(handler)
    root.setLevel(LOG_LEVELS[level.lower()])
    root.propagate = False
