"""The results view of a published run folder (metrics, plots, zip) and the playback of its animations."""

from __future__ import annotations

import urllib.parse
from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import ui

from masc.sim.registry import Toolbox
from masc.ui.components.layout import error_box, format_value, run_url
from masc.ui.context import UiConfig
from masc.ui.files import animation_frames, frame_times, read_run


def plot_caption(file_name: str) -> str:
    """A caption for a plot without a title of its page: ``coverage_vs_time.png`` -> ``Coverage vs time``."""
    words = Path(file_name).stem.replace("_", " ").replace("-", " ").split()
    text = " ".join(words) or file_name
    return text[0].upper() + text[1:]


class ResultsView:
    """Metrics, plots and animation of a run folder, read from disk; a zip download of the folder."""

    def __init__(
        self,
        config: UiConfig,
        toolbox: Toolbox | None,
        keys: tuple[str, ...] | None = None,
        plot_titles: dict[str, str] | None = None,
        extra: Callable[[Path], None] | None = None,
        gif_titles: dict[str, str] | None = None,
    ):
        self.config = config
        self.toolbox = toolbox
        self.keys = keys
        self.plot_titles = plot_titles or {}
        self.gif_titles = gif_titles or {}
        self.extra = extra
        self.run_dir: Path | None = None

    def build(self) -> None:
        with ui.card().classes("w-full"):
            with ui.row().classes("w-full items-center"):
                ui.label("Results").classes("text-lg font-bold")
                ui.space()
                self.download = (
                    ui.button("Download run folder (.zip)", icon="download")
                    .props("outline dense no-caps tag=a")
                    .mark("download")
                )
                self.download.visible = False
            self.error = ui.column().classes("w-full")
            self.box = ui.column().classes("w-full gap-2")
            with self.box:
                ui.label("Run the scenario (or open a run from the Runs page) to see its results here.").classes(
                    "text-grey-7"
                )

    def show_error(self, message: str) -> None:
        error_box(self.error, [message], title="The run failed")

    def show(self, run_dir: Path) -> None:
        """Show the published run folder ``run_dir`` (inside the runs root)."""
        self.run_dir = run_dir
        error_box(self.error, [])
        info = read_run(self.config.runs_root, run_dir)
        stamp = int(max((p.stat().st_mtime for p in run_dir.iterdir()), default=0))
        self.download.props(f'href="/download/runs/{urllib.parse.quote(info.relative)}"')
        self.download.visible = True
        self.box.clear()
        with self.box:
            seed = "" if info.seed is None else f"seed {info.seed}, "
            ui.label(f"run folder: {info.relative}   ({seed}{info.created_utc})").classes(
                "text-xs font-mono text-grey-7"
            ).mark("run-folder")
            self.metrics_table(info.metrics)
            pngs, gifs = info.pngs, info.gifs
            first = [n for n in self.plot_titles if n in pngs]
            pngs = first + [n for n in pngs if n not in first]
            if self.extra is not None:
                self.extra(run_dir)
            if pngs:
                ui.label("Plots").classes("font-bold mt-2")
                with ui.grid(columns=2 if len(pngs) > 1 else 1).classes("w-full gap-2"):
                    for name in pngs:
                        with ui.column().classes("gap-0 items-center"):
                            url = f"{run_url(info.relative, name)}?v={stamp}"
                            ui.image(url).classes("w-full max-h-[30rem] border cursor-zoom-in").props(
                                "fit=contain"
                            ).mark(f"plot:{name}").tooltip("click: open full size").on(
                                "click", lambda u=url: ui.navigate.to(u, new_tab=True)
                            )
                            ui.label(self.plot_titles.get(name) or plot_caption(name)).classes(
                                "text-xs text-grey-8 text-center"
                            ).mark(f"caption:{name}")
            for name in gifs:
                title = self.gif_titles.get(name, f"Animation {name}")
                ui.label(f"{title}: step through the recorded frames").classes("font-bold mt-2")
                Playback(self.config, run_dir, name).build()

    def metrics_table(self, metrics: dict[str, Any]) -> None:
        keys = [k for k in (self.keys or tuple(metrics)) if k in metrics]
        keys += [k for k in metrics if k not in keys]
        rows = [{"metric": k, "value": format_value(metrics[k])} for k in keys]
        ui.label("Metrics").classes("font-bold")
        wrap = "white-space: normal; overflow-wrap: anywhere"  # long values wrap instead of being cut off
        ui.table(
            columns=[
                {"name": "metric", "label": "metric", "field": "metric", "align": "left"},
                {"name": "value", "label": "value", "field": "value", "align": "left", "style": wrap},
            ],
            rows=rows,
            row_key="metric",
        ).props("dense flat bordered hide-bottom :rows-per-page-options=[0]").classes("w-full").mark("metrics")


class Playback:
    """The frames of a run's animation with a time slider and play/pause (frames read from the GIF)."""

    def __init__(self, config: UiConfig, run_dir: Path, gif_name: str, fps: float = 8.0):
        self.config = config
        self.run_dir = run_dir
        self.gif_name = gif_name
        self.fps = fps
        self.urls: list[str] = []
        self.times: list[float] | None = None

    def build(self) -> None:
        with ui.column().classes("w-full gap-1").mark(f"animation:{self.gif_name}"):
            self.image = (
                ui.image("")
                .classes("w-full max-w-3xl border")
                .props("fit=contain no-transition")
                .mark("playback-frame")
            )
            with ui.row().classes("w-full max-w-3xl items-center gap-2 no-wrap"):
                self.play = (
                    ui.button(icon="play_arrow", on_click=self.toggle).props("flat dense round").mark("playback-play")
                )
                self.slider = (
                    ui.slider(min=0, max=1, value=0, on_change=self._show).classes("flex-1").mark("playback-slider")
                )
                self.label = (
                    ui.label("loading frames...").classes("text-xs font-mono w-40 text-right").mark("playback-time")
                )
            rel = self.run_dir.resolve().relative_to(self.config.runs_root).as_posix()
            ui.link(f"download {self.gif_name}", run_url(rel, self.gif_name)).classes("text-xs")
        self.timer = ui.timer(1.0 / self.fps, self._tick, active=False)
        ui.timer(0.05, self._load, once=True)

    async def _load(self) -> None:
        from nicegui import run

        frames = await run.io_bound(animation_frames, self.config.runs_root, self.run_dir, self.gif_name)
        if not frames:
            self.label.set_text("no frames")
            return
        root = self.config.runs_root
        self.urls = [run_url(p.relative_to(root).as_posix()) for p in frames]
        self.times = frame_times(self.run_dir, len(frames))
        self.slider.props(f"max={len(frames) - 1}")
        self.slider.update()
        self.slider.set_value(0)
        self._show()

    def _show(self) -> None:
        if not self.urls:
            return
        k = int(self.slider.value or 0)
        k = max(0, min(k, len(self.urls) - 1))
        self.image.set_source(self.urls[k])
        text = f"frame {k + 1}/{len(self.urls)}"
        if self.times is not None:
            text += f"  t = {self.times[k]:.1f} s"
        self.label.set_text(text)

    def toggle(self) -> None:
        if self.timer.active:
            self.timer.deactivate()
            self.play.props("icon=play_arrow")
        else:
            if int(self.slider.value or 0) >= len(self.urls) - 1:
                self.slider.set_value(0)
            self.timer.activate()
            self.play.props("icon=pause")

    def _tick(self) -> None:
        if not self.urls:
            return
        k = int(self.slider.value or 0) + 1
        if k >= len(self.urls):
            self.toggle()
            return
        self.slider.set_value(k)
