"""Running a sweep into its output folder, resumably.

The output folder holds::

    sweep.json       what was swept: toolbox, the base scenario's hash, the spec (the mark that the folder is ours)
    results.csv      the table (masc.sweeps.table); results.parquet beside it when pyarrow is installed
    summary.csv      each metric's mean and 95 % interval over seeds, per value of each swept field
    plots/*.png      each metric against each swept field (masc.sweeps.plots)
    runs/<run>/      each run's folder, when the spec says runs: {keep: true}

Resume: a run whose key (hash of toolbox, parameters and seed) is in the table is not run again (a failed one
is with ``retry_failed``). The table is rewritten (atomically) every :data:`FLUSH_S` seconds and when the sweep
ends, however it ends (an interrupt included), so an interrupted sweep loses at most the runs finished in
those last seconds. Nothing that is not ours is touched: a folder that is neither empty nor a sweep folder is
refused, and so is a sweep folder of another base scenario.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from masc import __version__
from masc.core.errors import OutputError
from masc.core.io import atomic_write_json, atomic_write_text
from masc.sweeps.executors import Executor, LocalPool
from masc.sweeps.spec import Sweep
from masc.sweeps.summary import curves, summary_csv
from masc.sweeps.table import Table, row_cells

FLUSH_S = 2.0
TABLE = "results.csv"
MARKER = "sweep.json"

SweepProgressFn = Callable[[int, int, dict[str, Any] | None], None]
"""``progress(done, total, row)``: after each completed run (``row`` its worker's result), and once at the
start with ``(0, total, None)``; ``total`` counts the runs to do now (those in the table are skipped)."""


@dataclass
class SweepOutcome:
    out: Path
    table_path: Path
    total: int
    skipped: int
    done: int = 0
    failed: int = 0
    errors: list[str] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)


def check_output(out: Path, sweep: Sweep) -> Table:
    """The table already in ``out`` (empty for a new sweep); an :class:`OutputError` when ``out`` is not ours."""
    if out.is_symlink() and not out.exists():
        raise OutputError(f"{out}: is a dangling symbolic link; choose another --out folder")
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: is a file, not a folder; --out names the sweep's folder")
    if not out.exists() or not any(out.iterdir()):
        return Table()
    marker = out / MARKER
    try:
        meta = json.loads(marker.read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        meta = None
    if not isinstance(meta, dict) or "masc_version" not in meta or "base_sha256" not in meta:
        raise OutputError(
            f"{out}: is a folder that is not a MASC sweep folder (no {MARKER} of a sweep); a sweep never writes "
            "into a folder it did not make. Choose a fresh --out folder"
        )
    if meta.get("kind") != sweep.toolbox.name or meta.get("base_sha256") != sweep.base_sha256:
        raise OutputError(
            f"{out}: holds a sweep of another base scenario ({meta.get('kind')}, base {str(meta['base_sha256'])[:12]}"
            f"...); its results would not compare. Choose another --out folder"
        )
    table_path = out / TABLE
    return Table.read_csv(table_path) if table_path.exists() else Table()


def _write_marker(out: Path, sweep: Sweep) -> None:
    atomic_write_json(
        out / MARKER,
        {
            "masc_version": __version__,
            "kind": sweep.toolbox.name,
            "base_sha256": sweep.base_sha256,
            "source": sweep.source,
            "spec": sweep.spec.model_dump(mode="json"),
            "parameters": sweep.spec.parameter_names(),
        },
    )


def run_sweep(
    sweep: Sweep,
    out: str | Path,
    executor: Executor | None = None,
    progress: SweepProgressFn | None = None,
    retry_failed: bool = False,
    summary: bool = True,
) -> SweepOutcome:
    """Run every run of ``sweep`` not yet in ``out``'s table; write the table, the summary and its plots.

    ``executor``: a :class:`~masc.sweeps.executors.LocalPool` of all cores when None (closed at the end; one
    given is left open for its owner). A failed run is a row with its error; only bad output raises.
    """
    out = Path(out).absolute()
    table = check_output(out, sweep)
    out.mkdir(parents=True, exist_ok=True)
    _write_marker(out, sweep)
    table_path = out / TABLE
    tasks = sweep.tasks(out / "runs")
    todo = []
    for t in tasks:
        row = table.get(t.key)
        if row is None or (retry_failed and row.get("status") != "ok"):
            todo.append(t)
    outcome = SweepOutcome(out=out, table_path=table_path, total=len(todo), skipped=len(tasks) - len(todo))
    own = executor is None
    ex: Executor = LocalPool() if executor is None else executor
    # rows are kept in the sweep's order (not the order runs finished in), so the table is the same whichever
    # executor ran it; rows of earlier sweeps into this folder stay first
    order = {t.key: t.index for t in tasks}
    fresh: dict[str, dict[str, str]] = {}

    def flush() -> None:
        nonlocal table
        for row in fresh.values():
            table.put(row)
        fresh.clear()
        earlier = [r for r in table.rows if r["run"] not in order]
        table = Table([*earlier, *sorted((r for r in table.rows if r["run"] in order), key=lambda r: order[r["run"]])])
        table.write(table_path)

    if progress is not None:
        progress(0, outcome.total, None)
    last = time.monotonic()
    try:
        for result in ex.run(todo):
            fresh[result["run"]] = row_cells(result)
            outcome.done += 1
            if result["status"] != "ok":
                outcome.failed += 1
                values = ", ".join(f"{k}={v!r}" for k, v in result["parameters"].items())
                outcome.errors.append(
                    f"run {result['run']} (seed {result['seed']}; {values or 'the base'}): {result['error']}"
                )
            if progress is not None:
                progress(outcome.done, outcome.total, result)
            if time.monotonic() - last >= FLUSH_S:
                flush()
                last = time.monotonic()
    finally:
        try:
            flush()
        finally:
            if own:
                ex.close()
    outcome.files.append(table_path)
    if summary:
        outcome.files.extend(write_summary(table, sweep.spec.parameter_names(), out))
    return outcome


def write_summary(table: Table, parameters: list[str], out: Path) -> list[Path]:
    """Write ``summary.csv`` and one figure per swept field under ``plots/``; returns the files written."""
    found = curves(table, parameters)
    try:
        files = [atomic_write_text(out / "summary.csv", summary_csv(found))]
        if found:
            from masc.sweeps import plots  # matplotlib: imported only when there is something to draw

            files.extend(plots.summary_figures(found, out / "plots"))
    except OSError as err:  # a file of the user's named plots, a full disk: the table is written already
        raise OutputError(f"{err.filename or out}: the summary cannot be written ({err.strerror or err})") from None
    return files
