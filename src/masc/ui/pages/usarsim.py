"""USARSim page: fly the tasking toolbox's per-UAV schedules over the USARSim protocol and watch the UAVs.

The workflow of ``masc usarsim mission`` (seed Part III 3.2, ``start.bat``), as a page: Step 1, the schedules
(the ``schedules/`` of a tasking run folder, the shipped tasking scenario planned now by the tasking toolbox,
or uploaded ``uav_<id>.mat`` / ``.json`` files); Step 2, the simulator's settings; **Fly** starts the
protocol simulator in-process on 127.0.0.1 on a free port and one control program per UAV
(:func:`masc.bridges.usarsim.mission.run_mission_async`, exactly as the CLI calls it). The map follows the
UAVs from the snapshots the mission reports (flown trails over the planned, dashed, paths), with a table of
their phases; at the end the run folder is written by :func:`masc.bridges.usarsim.report.write_run_folder`
(under ``<runs root>/usarsim/``) and shown. The simulator stops when the mission ends, on **Stop**, or when
the page's browser disconnects (the mission task is cancelled; the mission's own cleanup stops the server).
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from nicegui import background_tasks, events, run, ui

from masc.bridges.usarsim.kinematics import AirRobotLimits
from masc.bridges.usarsim.mission import (
    SUMMARY_KEYS,
    AgentSnapshot,
    MissionConfig,
    MissionResult,
    feasible_end_s,
    run_mission_async,
)
from masc.bridges.usarsim.schedule import Schedule, load_schedules
from masc.core.errors import MascError
from masc.ui import components as c
from masc.ui.context import UiConfig
from masc.ui.files import list_runs, resolve_run_dir
from masc.ui.jobs import RunJob, exclusive, new_run_dir

log = logging.getLogger(__name__)

PLOTS = {
    "paths.png": "Planned (dashed) and flown paths; o: task reached, X: task missed",
    "altitude.png": "Altitude flown and the planned service intervals",
    "lateness.png": "Service start lateness per task",
}
KEYS = SUMMARY_KEYS
UAV_COLOURS = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#bcbd22",
    "#17becf",
    "#7f7f7f",
)
"""The colours of the run folder's figures (matplotlib's tab10, as ``masc.sim.plotting.UAV_COLOURS``)."""


@dataclass
class MissionState:
    """What the page holds between its events."""

    schedules: list[Schedule] = field(default_factory=list)
    source: str = ""
    rows: list[AgentSnapshot] = field(default_factory=list)
    trails: dict[int, list[list[float]]] = field(default_factory=dict)
    task: asyncio.Task[Any] | None = None
    drawn: int = 0

    @property
    def flying(self) -> bool:
        return self.task is not None and not self.task.done()


def schedule_folders(config: UiConfig) -> dict[str, str]:
    """Tasking run folders under the runs root that hold per-UAV schedules (path -> label), newest first."""
    out: dict[str, str] = {}
    for r in list_runs(config.runs_root):
        if r.toolbox == "tasking" and (r.path / "schedules").is_dir():
            out[str(r.path)] = f"{r.relative}  ({r.created_utc.replace('T', ' ')[:19]})"
    return out


def page(config: UiConfig, run_folder: str | None) -> None:
    c.header(config, "usarsim")
    c.page_title(
        "USARSim: fly the tasking schedules",
        "As the seed's start.bat: the control program flies every UAV's schedule over the USARSim protocol "
        "against the simulator (started here on 127.0.0.1, a free port); watch the UAVs, then the report.",
    )
    state = MissionState()
    ui_refs: dict[str, Any] = {}

    # ------------------------------------------------------------------------------------- schedules
    def set_schedules(folder: Path, label: str) -> bool:
        try:
            scheds = load_schedules(folder)
        except MascError as err:
            c.error_box(ui_refs["errors"], c.problems_text(err, {str(config.runs_root): "runs"}))
            return False
        if not scheds:
            c.error_box(ui_refs["errors"], [f"{label}: no uav_<id>.mat or .json schedule found"])
            return False
        c.error_box(ui_refs["errors"], [])
        state.schedules, state.source = scheds, str(folder)
        ui_refs["source"].set_text(f"schedules: {label} ({len(scheds)} UAVs)")
        show_schedule_table()
        reset_map()
        ui_refs["fly"].enable()
        return True

    def show_schedule_table() -> None:
        v = float(ui_refs["speed"].value or 2.0)
        rows = [
            {
                "uav": f"UAV{s.agent_id}",
                "type": s.agent_type,
                "tasks": s.n_tasks,
                "speed": f"{s.nom_vel_m_s:g}",
                "end": f"{feasible_end_s(s, v):.0f}",
            }
            for s in state.schedules
        ]
        table = ui_refs["schedule_table"]
        table.rows = rows
        table.update()
        end = max((feasible_end_s(s, v) for s in state.schedules), default=0.0)
        scale = float(ui_refs["time_scale"].value or 1.0)
        ui_refs["estimate"].set_text(
            f"mission of about {end:.0f} s simulated, ~{end / scale:.0f} s here at time scale {scale:g}"
        )

    async def plan_shipped() -> None:
        tasking = config.toolboxes.get("tasking")
        if tasking is None:
            c.error_box(ui_refs["errors"], ["the tasking toolbox is not installed: upload schedules instead"])
            return
        ui_refs["source"].set_text("planning the shipped tasking scenario (CBBA)...")
        job = RunJob(tasking, tasking.load_default(), new_run_dir(config.runs_root, "tasking"), animate=False)
        await run.io_bound(lambda: job.start().wait())
        if job.state != "done" or job.folder is None:
            c.error_box(ui_refs["errors"], [job.error or "the tasking run failed"])
            return
        folders = schedule_folders(config)
        ui_refs["folder_select"].set_options(folders, value=str(job.folder))
        set_schedules(job.folder, f"{job.folder.relative_to(config.runs_root).as_posix()} (just planned)")

    async def on_upload(e: events.MultiUploadEventArguments) -> None:
        try:
            folder = await c.save_uploads(config, e.files, config.max_upload_bytes)
        except MascError as err:
            c.error_box(ui_refs["errors"], c.problems_text(err))
            return
        set_schedules(folder, f"{len(e.files)} uploaded files")

    def on_folder(value: str | None) -> None:
        if value:
            set_schedules(Path(value), Path(value).relative_to(config.runs_root).as_posix())

    # ------------------------------------------------------------------------------------------ flying
    def mission_config() -> MissionConfig | None:
        try:
            v = float(ui_refs["speed"].value)
            limits = AirRobotLimits(v, v, v, float(ui_refs["rotation"].value))
            cfg = MissionConfig(
                host=None,  # the simulator in-process, on 127.0.0.1
                port=0,  # a free port
                time_scale=float(ui_refs["time_scale"].value),
                tick_hz=float(ui_refs["tick_hz"].value),
                limits=limits,
                tolerance_m=float(ui_refs["tolerance"].value),
            )
        except (TypeError, ValueError) as err:
            c.error_box(ui_refs["errors"], [f"simulator settings: {err}"])
            return None
        for name in ("time_scale", "tick_hz", "tolerance_m"):
            value = getattr(cfg, name)
            if not (0 < value < 1e6):
                c.error_box(ui_refs["errors"], [f"simulator settings: {name} must be > 0 and < 1e6, got {value:g}"])
                return None
        return cfg

    def fly() -> None:
        if state.flying:
            return
        if not state.schedules:
            c.error_box(ui_refs["errors"], ["choose the schedules first (Step 1)"])
            return
        cfg = mission_config()
        if cfg is None:
            return
        c.error_box(ui_refs["errors"], [])
        reset_map()
        state.rows = []
        ui_refs["fly"].disable()
        ui_refs["stop"].enable()
        ui_refs["status"].set_text("starting the simulator on 127.0.0.1 and connecting the UAVs...")
        state.task = background_tasks.create(fly_mission(list(state.schedules), cfg, state.source), name="usarsim")
        timer.activate()

    async def fly_mission(schedules: list[Schedule], cfg: MissionConfig, source: str) -> None:
        try:
            result = await run_mission_async(schedules, cfg, on_snapshot)
        except asyncio.CancelledError:
            ui_refs["status"].set_text("stopped: the simulator was shut down, no run folder written")
            raise
        except MascError as err:
            c.error_box(ui_refs["errors"], c.problems_text(err))
            ui_refs["status"].set_text("failed: see the message")
            return
        finally:
            ui_refs["fly"].enable()
            ui_refs["stop"].disable()
        if result.agents and all(a.phase == "failed" and not a.t_s.size for a in result.agents):
            c.error_box(ui_refs["errors"], [f"no UAV could fly: {result.agents[0].failure}"])
            ui_refs["status"].set_text("failed: see the message")
            return
        ui_refs["status"].set_text("mission flown; writing the run folder (plots)...")
        out = new_run_dir(config.runs_root, "usarsim")
        written = await run.io_bound(write_folder, result, out, bool(ui_refs["animate"].value), source)
        if written is None:  # the server is shutting down
            return
        folder, m = written
        ui_refs["status"].set_text(
            f"done: {m['tasks_reached']}/{m['tasks_total']} tasks reached, max lateness "
            f"{m['max_lateness_s']:.1f} s, in {m['wall_time_s']:.1f} s: {folder}"
        )
        results.show(folder)

    def on_snapshot(rows: list[AgentSnapshot]) -> None:
        state.rows = rows
        for r in rows:
            if r.position_w is not None:
                trail = state.trails.setdefault(r.agent_id, [])
                point = [round(r.position_w[0], 3), round(r.position_w[1], 3)]
                if not trail or trail[-1] != point:
                    trail.append(point)

    def stop() -> None:
        if state.task is not None and not state.task.done():
            state.task.cancel()

    # ---------------------------------------------------------------------------------------- the view
    def reset_map() -> None:
        state.trails = {s.agent_id: [] for s in state.schedules}
        state.drawn = -1
        draw()

    def draw() -> None:
        chart = ui_refs["chart"]
        series: list[dict[str, Any]] = []
        xs: list[float] = []
        ys: list[float] = []
        for k, s in enumerate(state.schedules):
            col = UAV_COLOURS[k % len(UAV_COLOURS)]
            planned = [[float(p[0]), float(p[1])] for p in s.path_xyz_m]
            tasks = [[float(p[0]), float(p[1])] for p in s.task_xyz_m]
            trail = state.trails.get(s.agent_id, [])
            xs += [p[0] for p in planned + trail]
            ys += [p[1] for p in planned + trail]
            name = f"UAV{s.agent_id}"
            series += [
                {
                    "name": name,
                    "type": "line",
                    "data": planned,
                    "showSymbol": False,
                    "lineStyle": {"type": "dashed", "width": 1, "color": col},
                    "itemStyle": {"color": col},
                    "silent": True,
                },
                {
                    "name": name,
                    "type": "scatter",
                    "data": tasks,
                    "symbol": "diamond",
                    "symbolSize": 11,
                    "itemStyle": {"color": "white", "borderColor": col, "borderWidth": 2},
                },
                {
                    "name": name,
                    "type": "line",
                    "data": trail,
                    "showSymbol": False,
                    "lineStyle": {"width": 3, "color": col},
                    "itemStyle": {"color": col},
                },
                {
                    "name": name,
                    "type": "scatter",
                    "data": trail[-1:],
                    "symbolSize": 14,
                    "itemStyle": {"color": col, "borderColor": "black", "borderWidth": 1},
                },
            ]
        if xs and ys:  # the same span on both axes: the map is not stretched
            cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
            half = max(max(xs) - min(xs), max(ys) - min(ys), 1.0) * 0.55
            for axis, centre in (("xAxis", cx), ("yAxis", cy)):
                chart.options[axis].update(min=round(centre - half, 1), max=round(centre + half, 1))
        chart.options["series"] = series
        chart.update()

    def tick() -> None:
        points = sum(len(t) for t in state.trails.values())
        if points != state.drawn:
            state.drawn = points
            draw()
        styles = {"failed": "text-negative", "done": "text-positive"}
        table = ui_refs["live_table"]
        table.rows = [
            {
                "uav": r.name,
                "phase": r.phase,
                "task": f"{min(r.task_index + 1, r.n_tasks)}/{r.n_tasks}",
                "xyz": "-" if r.position_w is None else ", ".join(f"{v:.1f}" for v in r.position_w),
                "to_go": "-" if r.distance_m is None else f"{r.distance_m:.1f}",
                "t": "-" if r.mission_time_s is None else f"{r.mission_time_s:.1f}",
                "late": f"{r.max_lateness_s:.1f}",
                "note": r.note,
                "style": styles.get(r.phase, ""),
            }
            for r in state.rows
        ]
        table.update()
        if state.flying and state.rows:
            t = max((r.mission_time_s or 0.0) for r in state.rows)
            done = sum(r.phase in ("done", "failed") for r in state.rows)
            ui_refs["status"].set_text(f"flying: mission time {t:.0f} s, {done}/{len(state.rows)} UAVs finished")
        if not state.flying and state.task is not None:
            timer.deactivate()

    with ui.row().classes("w-full no-wrap items-start gap-4"):
        with ui.column().classes("w-5/12 min-w-[28rem] gap-3"):
            with ui.card().classes("w-full"):
                ui.label("Step 1: schedules").classes("text-lg font-bold")
                ui.label(
                    "The per-UAV schedules the tasking toolbox writes (schedules/uav_<id>.mat and .json): "
                    "a tasking run folder, the shipped tasking scenario planned now, or your files."
                ).classes("text-xs text-grey-7")
                folders = schedule_folders(config)
                ui_refs["folder_select"] = (
                    ui.select(folders, label="tasking run folder", on_change=lambda e: on_folder(e.value))
                    .props("dense outlined")
                    .classes("w-full")
                    .mark("schedule-folder")
                )
                with ui.row().classes("items-center gap-2"):
                    ui.button("Plan the shipped tasking scenario", icon="route", on_click=plan_shipped).props(
                        "outline dense no-caps"
                    ).mark("plan-shipped")
                    c.upload_button(
                        "Upload .mat / .json schedules",
                        ".mat,.json",
                        config.max_upload_bytes,
                        None,
                        lambda: c.error_box(
                            ui_refs["errors"], [f"the files are over the limit of {config.max_upload_bytes:,} bytes"]
                        ),
                        "upload-schedules",
                        multiple=True,
                        on_multi_upload=on_upload,
                    )
                ui_refs["source"] = (
                    ui.label("no schedules chosen").classes("text-xs font-mono text-grey-8").mark("schedule-source")
                )
                ui_refs["schedule_table"] = (
                    ui.table(
                        columns=[
                            {"name": "uav", "label": "UAV", "field": "uav", "align": "left"},
                            {"name": "type", "label": "type", "field": "type", "align": "left"},
                            {"name": "tasks", "label": "tasks", "field": "tasks", "align": "right"},
                            {"name": "speed", "label": "speed, m/s", "field": "speed", "align": "right"},
                            {"name": "end", "label": "feasible end, s", "field": "end", "align": "right"},
                        ],
                        rows=[],
                        row_key="uav",
                    )
                    .props("dense flat bordered hide-bottom :rows-per-page-options=[0]")
                    .classes("w-full")
                    .mark("schedule-table")
                )
                ui_refs["errors"] = ui.column().classes("w-full")
            with ui.card().classes("w-full"):
                ui.label("Step 2: simulator and control program").classes("text-lg font-bold")
                with ui.grid(columns=2).classes("w-full gap-x-3 gap-y-1"):
                    for key, label, value, lo, hi, tip in (
                        ("time_scale", "time scale", 20.0, 0.1, 1000.0, "simulated seconds per wall-clock second"),
                        ("tick_hz", "sensor rate, Hz", 10.0, 0.5, 200.0, "STA/SEN messages per wall-clock second"),
                        ("speed", "speed limit, m/s", 2.0, 0.1, 50.0, "AirRobot linear/lateral/vertical limit"),
                        ("rotation", "yaw-rate limit, deg/s", 100.0, 1.0, 1000.0, "AirRobot yaw-rate limit"),
                        ("tolerance", "arrival tolerance, m", 1.0, 0.05, 100.0, "error under which a task is reached"),
                    ):
                        ui_refs[key] = (
                            ui.number(label, value=value, min=lo, max=hi)
                            .props("dense outlined stack-label")
                            .tooltip(tip)
                            .mark(f"setting:{key}")
                        )
                    ui_refs["animate"] = ui.switch("animation (GIF)", value=False).mark("animate")
                ui_refs["estimate"] = ui.label("").classes("text-xs text-grey-7").mark("estimate")
                ui_refs["time_scale"].on_value_change(lambda _e: show_schedule_table() if state.schedules else None)
            with ui.card().classes("w-full"), ui.row().classes("w-full items-center gap-3"):
                ui_refs["fly"] = (
                    ui.button("Fly", icon="flight_takeoff", on_click=fly).props("unelevated no-caps").mark("fly")
                )
                ui_refs["fly"].disable()
                ui_refs["stop"] = ui.button("Stop", icon="stop", on_click=stop).props("outline no-caps").mark("stop")
                ui_refs["stop"].disable()
                ui_refs["status"] = ui.label("ready").classes("text-sm text-grey-8 flex-1").mark("mission-status")
        with ui.column().classes("flex-1 gap-3 min-w-0"):
            with ui.card().classes("w-full"):
                ui.label("The UAVs (x East, y North)").classes("text-lg font-bold")
                ui.label("Dashed: planned paths; diamonds: tasks; wide: flown so far; dot: the UAV now.").classes(
                    "text-xs text-grey-7"
                )
                ui_refs["chart"] = (
                    ui.echart(
                        {
                            "animation": False,
                            "grid": {"left": 50, "right": 20, "top": 40, "bottom": 40},
                            "legend": {"top": 0},
                            "tooltip": {"trigger": "item"},
                            "xAxis": {
                                "type": "value",
                                "name": "x East, m",
                                "nameLocation": "middle",
                                "nameGap": 25,
                                "axisLabel": {"showMinLabel": False, "showMaxLabel": False},
                            },
                            "yAxis": {
                                "type": "value",
                                "name": "y North, m",
                                "nameLocation": "middle",
                                "nameGap": 35,
                                "axisLabel": {"showMinLabel": False, "showMaxLabel": False},
                            },
                            "series": [],
                        }
                    )
                    .classes("w-full h-[30rem]")
                    .mark("mission-map")
                )
                ui_refs["live_table"] = (
                    ui.table(
                        columns=[
                            {"name": k, "label": label, "field": k, "align": "left", "style": "white-space: normal"}
                            for k, label in (
                                ("uav", "UAV"),
                                ("phase", "phase"),
                                ("task", "task"),
                                ("xyz", "x, y, z (m)"),
                                ("to_go", "to go (m)"),
                                ("t", "t (s)"),
                                ("late", "late (s)"),
                                ("note", "note"),
                            )
                        ],
                        rows=[],
                        row_key="uav",
                    )
                    .props("dense flat bordered hide-bottom :rows-per-page-options=[0]")
                    .classes("w-full")
                    .mark("mission-table")
                )
            results = c.ResultsView(config, None, KEYS, PLOTS, gif_titles={"mission.gif": "Mission"})
            results.build()

    timer = ui.timer(0.25, tick, active=False)
    client = ui.context.client
    client.on_disconnect(stop)  # a closed tab stops its simulator
    with contextlib.suppress(AttributeError):
        client.on_delete(stop)
    if folders:
        ui_refs["folder_select"].set_value(next(iter(folders)))
    if run_folder:
        run_dir = resolve_run_dir(config.runs_root, run_folder)
        if run_dir is None:
            results.show_error(f"no run folder {run_folder!r} under the runs root {config.runs_root}")
        else:
            results.show(run_dir)


def axis(name: str, gap: int) -> dict[str, Any]:
    """A value axis of the map (its end labels hidden: the ends are the map's margins, not round numbers)."""
    return {
        "type": "value",
        "name": name,
        "nameLocation": "middle",
        "nameGap": gap,
        "axisLabel": {"showMinLabel": False, "showMaxLabel": False},
    }


def write_folder(result: MissionResult, out: Path, animate: bool, source: str) -> tuple[Path, dict[str, Any]]:
    """The run folder of a flown mission (plots drawn one run at a time, as every run of the server)."""
    from masc.bridges.usarsim.report import write_run_folder

    with exclusive():
        return write_run_folder(result, out, animate=animate, server="in-process simulator (127.0.0.1)", source=source)
