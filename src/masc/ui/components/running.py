"""The Run panel: starts a :class:`~masc.ui.jobs.RunJob` and follows it."""

from __future__ import annotations

from collections.abc import Callable

from nicegui import ui

from masc.scenario.base import ScenarioBase
from masc.sim.registry import Toolbox
from masc.ui.context import UiConfig
from masc.ui.jobs import RunJob, new_run_dir


class RunPanel:
    """The Run button, a progress bar and a status line; polls the job and calls ``on_done`` once."""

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
        self.status.set_text("queued behind another run...")
        self.timer.activate()

    def _poll(self) -> None:
        job = self.job
        if job is None:
            return
        self.bar.set_value(job.fraction)
        if job.state == "running":
            self.status.set_text(f"running: {100 * job.fraction:.0f}% ({job.elapsed_s:.1f} s)")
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
