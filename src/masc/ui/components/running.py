"""The Run panel: starts a :class:`~masc.ui.jobs.RunJob` and follows it, one progress row per stage.

The run reports its stages (``simulate``, ``metrics``, ``plots``, ``animation``, or a toolbox's own such as
``planning``) through :data:`~masc.sim.registry.StageProgressFn`; the panel shows each with its own bar,
share and time, a stage whose share is unknown as a moving bar with its elapsed time.
"""

from __future__ import annotations

from collections.abc import Callable

from nicegui import ui

from masc.scenario.base import ScenarioBase
from masc.sim.registry import Toolbox
from masc.ui.context import UiConfig
from masc.ui.jobs import RunJob, StageState, new_run_dir


class RunPanel:
    """The Run button, the status line and one progress row per stage; polls the job, calls ``on_done`` once."""

    def __init__(
        self,
        config: UiConfig,
        toolbox: Toolbox,
        get_scenario: Callable[[], ScenarioBase | None],
        on_done: Callable[[RunJob], None],
        animate_default: bool = True,
        on_tick: Callable[[RunJob], None] | None = None,
    ):
        self.config = config
        self.toolbox = toolbox
        self.get_scenario = get_scenario
        self.on_done = on_done
        self.on_tick = on_tick
        self.animate_default = animate_default
        self.job: RunJob | None = None

    def build(self) -> None:
        with ui.card().classes("w-full"):
            with ui.row().classes("w-full items-center gap-3"):
                self.button = (
                    ui.button("Run", icon="play_arrow", on_click=self.start)
                    .props("unelevated no-caps")
                    .classes("px-6")
                    .mark("run")
                )
                self.animate = ui.switch("animation (GIF)", value=self.animate_default).mark("animate")
                ui.space()
                self.status = ui.label("ready").classes("text-sm text-grey-8").mark("run-status")
            self.bar = (
                ui.linear_progress(value=0.0, show_value=False, size="10px")
                .props("instant-feedback")
                .classes("w-full")
                .mark("progress")
            )
            self.stage_box = ui.column().classes("w-full gap-0").mark("stages")
            self.stage_rows: dict[str, tuple[ui.linear_progress, ui.label]] = {}
            self.timer = ui.timer(0.25, self._poll, active=False)

    def start(self) -> None:
        if self.job is not None and self.job.active:
            ui.notify("a run is already in progress", type="warning")
            return
        scenario = self.get_scenario()
        if scenario is None:
            self.status.set_text("the scenario has errors: see the messages above")
            return
        out = new_run_dir(self.config.runs_root, self.toolbox.name)
        self.job = RunJob(self.toolbox, scenario, out, animate=bool(self.animate.value)).start()
        self.button.disable()
        self.bar.set_value(0.0)
        self.bar.props(remove="indeterminate")
        self.stage_box.clear()
        self.stage_rows = {}
        self.status.set_text("queued behind another run...")
        self.timer.activate()

    def _poll(self) -> None:
        job = self.job
        if job is None:
            return
        stages = list(job.stages)
        for st in stages:
            self._show_stage(st)
        current = stages[-1] if stages else None
        if current is not None and current.fraction is None and job.active:
            self.bar.props("indeterminate")
        else:
            self.bar.props(remove="indeterminate")
            self.bar.set_value(1.0 if not job.active else (current.fraction or 0.0) if current else 0.0)
        if job.state == "running":
            doing = "starting" if current is None else f"{current.name} {_share(current)}"
            self.status.set_text(f"running: {doing} ({job.elapsed_s:.1f} s)")
        if self.on_tick is not None:
            self.on_tick(job)
        if job.active:
            return
        self.timer.deactivate()
        self.button.enable()
        if job.state == "done":
            self.status.set_text(f"done in {job.elapsed_s:.1f} s: {job.folder}")
        else:
            self.status.set_text("failed: see the message")
            ui.notify(job.error or "the run failed", type="negative", multi_line=True)
        self.on_done(job)

    def _show_stage(self, st: StageState) -> None:
        row = self.stage_rows.get(st.name)
        if row is None:
            with self.stage_box, ui.row().classes("w-full items-center gap-2 no-wrap").mark(f"stage:{st.name}"):
                ui.label(st.name).classes("text-xs w-32 text-grey-8")
                bar = ui.linear_progress(value=0.0, show_value=False, size="6px").props("instant-feedback")
                bar.classes("flex-1")
                text = ui.label("").classes("text-xs font-mono w-36 text-right").mark(f"stage-text:{st.name}")
            row = self.stage_rows[st.name] = (bar, text)
        bar, text = row
        if st.fraction is None and not st.done:
            bar.props("indeterminate")
        else:
            bar.props(remove="indeterminate")
            bar.set_value(1.0 if st.done else st.fraction or 0.0)
        state = "done" if st.done else _share(st)
        text.set_text(f"{state}  {st.elapsed_s:.1f} s")


def _share(st: StageState) -> str:
    return "busy" if st.fraction is None else f"{100 * st.fraction:.0f}%"
