"""CBBA tasking page: agents and tasks as editable tables, a random instance, map and Gantt chart, schedules.

The random instance is drawn by the tasking library (:func:`masc.scenario.tasking.random_instance`, the seed's
MainTestScript.m draw); the run is :func:`masc.sim.registry.execute`; the map, Gantt chart, assignment and the
per-UAV ``.mat`` schedules are read from the run folder.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from nicegui import ui

from masc.core.errors import MascError
from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui.context import UiConfig
from masc.ui.files import read_run
from masc.ui.pages.standard import PageParts, standard_page

PLOTS = {
    "map.png": "Map: agents' paths to their tasks",
    "gantt.png": "Gantt chart: schedules against the tasks' time windows",
    "map3d.png": "Paths in space and time",
}
GIFS = {"animation.gif": "Agents flying their schedules", "consensus_rounds.gif": "CBBA consensus, round by round"}


def page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    def random_card(parts: PageParts) -> None:
        with ui.card().classes("w-full"):
            ui.label("Random instance").classes("text-lg font-bold")
            ui.label(
                "Draw agents and tasks uniformly in the world box, as the seed's MainTestScript.m does; "
                "the tables below are filled and stay editable."
            ).classes("text-xs text-grey-7")
            with ui.row().classes("items-center gap-2"):
                n = (
                    ui.number("agents (N)", value=5, min=1, max=500, precision=0)
                    .props("dense outlined")
                    .classes("w-28")
                    .mark("random-n")
                )
                m = (
                    ui.number("tasks (M)", value=7, min=1, max=2000, precision=0)
                    .props("dense outlined")
                    .classes("w-28")
                    .mark("random-m")
                )
                seed = (
                    ui.number("seed", value=1, min=0, precision=0)
                    .props("dense outlined")
                    .classes("w-24")
                    .mark("random-seed")
                )
                ui.button(
                    "Generate", icon="casino", on_click=lambda: generate(parts, n.value, m.value, seed.value)
                ).props("outline no-caps").mark("random-generate")

    standard_page(
        config,
        tb,
        run,
        left_top=random_card,
        results_extra=lambda d: schedules(config, d),
        plot_titles=PLOTS,
        gif_titles=GIFS,
        subtitle="Agents and tasks (edit the tables, load a scenario or draw a random instance); Run "
        "solves CBBA; the map, Gantt chart and per-UAV schedules come from the run folder.",
    )


def generate(parts: PageParts, n: Any, m: Any, seed: Any) -> None:
    from masc.scenario.tasking import TaskingScenario, random_instance

    base = parts.editor.scenario()
    if base is None:
        return
    assert isinstance(base, TaskingScenario)
    try:
        n_i, m_i, s_i = int(n or 1), int(m or 1), int(seed or 0)
        agents, tasks = random_instance(n_i, m_i, s_i, base)
        scenario = base.model_copy(
            update={"agents": agents, "tasks": tasks, "random_agents": n_i, "random_tasks": m_i, "seed": s_i}
        )
        scenario = type(base).model_validate(scenario.model_dump())
    except (MascError, ValueError) as err:
        parts.editor.show_errors([str(err)])
        return
    parts.editor.set_scenario(scenario, f"random instance N={n_i}, M={m_i}, seed {s_i}")


def _read(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def schedules(config: UiConfig, run_dir: Path) -> None:
    """The assignment table and the per-UAV schedule files (.mat for Matlab, .json) of a run folder."""
    info = read_run(config.runs_root, run_dir)
    index = _read(run_dir / "schedules" / "index.json")
    assignment = _read(run_dir / "assignment.json").get("assignment", [])
    if assignment:
        ui.label("Assignment").classes("font-bold mt-2")
        rows = [
            {
                "task": a.get("task_id"),
                "agent": a.get("agent_id"),
                "start": c.format_value(a.get("start_s")),
                "end": c.format_value(a.get("end_service_s")),
            }
            for a in assignment
        ]
        cols = [
            {"name": k, "label": label, "field": k, "align": "left", "style": "white-space: normal"}
            for k, label in [
                ("task", "task"),
                ("agent", "agent (UAV)"),
                ("start", "service start, s"),
                ("end", "service end, s"),
            ]
        ]
        ui.table(columns=cols, rows=rows, row_key="task").props("dense flat bordered hide-bottom").props(
            ":rows-per-page-options=[0]"
        ).classes("w-full").mark("assignment")
    entries = index.get("schedules", [])
    if not entries:
        return
    ui.label("Per-UAV schedules (the seed's per-UAV .mat files)").classes("font-bold mt-2")
    with ui.row().classes("gap-2 flex-wrap").mark("schedules"):
        for e in entries:
            for kind in ("mat", "json"):
                name = e.get(kind)
                if not name:
                    continue
                url = c.run_url(info.relative, f"schedules/{name}")
                ui.button(
                    f"UAV {e.get('agent_id')} ({e.get('agent_type', '')}, {e.get('n_tasks', 0)} tasks) .{kind}",
                    icon="download",
                ).props(f'outline dense no-caps size=sm href="{url}" tag=a download').mark(f"schedule:{name}")
