"""The standard layout of a toolbox page: scenario and parameters on the left, Run, results on the right.

Specialised pages pass hooks: an editor class (a different form layout), extra cards on the left (random
instances, parameter files) and extra result sections (schedule downloads, live views).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from nicegui import ui

from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui.context import UiConfig
from masc.ui.files import resolve_run_dir
from masc.ui.jobs import RunJob


@dataclass
class PageParts:
    """What a page built: its editor, results view and Run panel (for hooks and tests)."""

    editor: c.ScenarioEditor
    results: c.ResultsView
    run_panel: c.RunPanel | None = None
    extra: dict[str, object] = field(default_factory=dict)


def standard_page(
    config: UiConfig,
    tb: Toolbox,
    run: str | None,
    *,
    subtitle: str | None = None,
    editor: c.ScenarioEditor | None = None,
    left_top: Callable[[PageParts], None] | None = None,
    left_bottom: Callable[[PageParts], None] | None = None,
    right_top: Callable[[PageParts], None] | None = None,
    results_extra: Callable[[Path], None] | None = None,
    plot_titles: dict[str, str] | None = None,
    gif_titles: dict[str, str] | None = None,
    animate_default: bool = True,
    left_width: str = "w-5/12",
) -> PageParts:
    c.header(config, tb.name)
    c.page_title(
        tb.title,
        subtitle
        or f"Load or upload a {tb.name} scenario, edit its parameters, run it; "
        "the results are read from the run folder.",
    )
    parts = PageParts(
        editor or c.ScenarioEditor(config, tb),
        c.ResultsView(config, tb, tb.summary_keys or None, plot_titles, results_extra, gif_titles),
    )

    def done(job: RunJob) -> None:
        if job.state == "done" and job.folder is not None:
            parts.results.show(job.folder)
        else:
            parts.results.show_error(job.error or "the run failed")

    with ui.row().classes("w-full no-wrap items-start gap-4"):
        with ui.column().classes(f"{left_width} min-w-[28rem] gap-3"):
            if left_top is not None:
                left_top(parts)
            parts.editor.build()
            if left_bottom is not None:
                left_bottom(parts)
            parts.run_panel = c.RunPanel(config, tb, parts.editor.scenario, done, animate_default=animate_default)
            parts.run_panel.build()
        with ui.column().classes("flex-1 gap-3 min-w-0"):
            if right_top is not None:
                right_top(parts)
            parts.results.build()
    open_initial(config, parts.editor, parts.results, run)
    return parts


def open_initial(config: UiConfig, editor: c.ScenarioEditor, results: c.ResultsView, run: str | None) -> None:
    """Load the run's scenario and results when ``run`` names a run folder, else the default scenario."""
    if run:
        run_dir = resolve_run_dir(config.runs_root, run)
        if run_dir is None:
            editor.load_shipped(None)
            results.show_error(f"no run folder {run!r} under the runs root {config.runs_root}")
            return
        if not editor.load_file(run_dir / "scenario.yaml", f"{run}/scenario.yaml"):
            editor.load_shipped(None)
        results.show(run_dir)
        return
    editor.load_shipped(None)
