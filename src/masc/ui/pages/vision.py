"""VisDet page, after the seed's GUI: source, classifier, DetUAVConfig parameters, Run with live tracking.

Step 1, a source: the seeded synthetic video of the scenario, uploaded images (with their ground-truth
sidecar ``.json`` files if any), an uploaded ``.avi`` (and its ``.json``), a camera index, or a path on this
machine. Step 2, a classifier: one of the three shipped cascades or an uploaded OpenCV XML. The DetUAVConfig
parameters are a table (a ``DetUAVConfig.text`` can be uploaded). Step 3, **Run live**: the detector-tracker
runs frame by frame (:class:`masc.ui.live.LiveSession`), the annotated frames (truth green, track red, coasting
orange) stream into the page over its WebSocket as JPEG, with the status window and live counters (fps,
detections, precision and recall when there is ground truth). **Run** writes the run folder with
``execute`` (metrics, plots, annotated video, tracks.csv) shown below.
"""

from __future__ import annotations

import base64
import importlib
from pathlib import Path
from typing import Any

from nicegui import events, ui

from masc.core.errors import MascError
from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui import forms
from masc.ui.context import UiConfig
from masc.ui.live import LiveSession
from masc.ui.pages.standard import PageParts, standard_page

SEED_CONFIG = (
    ("bFrame_320_240", "config.frame_320_240"),
    ("MIN_NEIGHBORS_S1", "config.min_neighbors_s1"),
    ("MIN_NEIGHBORS_S2", "config.min_neighbors_s2"),
    ("scaleFactor_S1", "config.scale_factor_s1"),
    ("scaleFactor_S2", "config.scale_factor_s2"),
    ("minSizeHaarWindow", "config.min_size_px"),
    ("maxSizeHaarWindow", "config.max_size_px"),
    ("M_TrackSigma", "config.track_sigma_px"),
)
CLASSIFIERS = {
    "outdoor": "Quadrotor, outdoor (3000 positive / 11000 negative)",
    "outdoor-small": "Quadrotor, outdoor (1600 / 6000)",
    "sky": "Quadrotor, sky background (3000 / 7000)",
}
PLOTS = {
    "tracking.png": "Per-frame tracking against the ground truth",
    "pr_curve.png": "Precision-recall curve (AP50)",
    "contact_sheet.png": "Annotated frames",
    "geolocation.png": "Geolocation error (data fusion)",
}
SOURCE_KINDS = {"synthetic": "synthetic video", "upload": "upload", "camera": "camera", "path": "path"}


class VisionEditor(c.ScenarioEditor):
    """Scenario editor with the DetUAVConfig parameters first, under the seed's names."""

    def render_form(self) -> None:
        if self.form_box is None:
            return
        self.form_box.clear()
        self.inputs = {}
        by_key = {f.key: f for f in self.fields}
        with self.form_box:
            ui.label("DetUAVConfig parameters (the seed's Table 5.2)").classes("font-bold text-sm")
            with ui.grid(columns=2).classes("w-full gap-x-3 gap-y-1").mark("detuav-table"):
                for seed, key in SEED_CONFIG:
                    spec = by_key.get(key)
                    if spec is not None:
                        self.inputs[key] = c.field_input(
                            spec,
                            forms.display_value(spec, forms.get_path(self.values, spec.path)),
                            label=f"{seed} ({spec.title})",
                        )
            rest = [f for f in self.fields if f.key not in self.inputs and f.key not in {"source", "classifier"}]
            self._grouped_expansion("Camera, synthetic video, fusion and run options", rest)

    def set_field(self, key: str, value: Any) -> None:
        """Set a scenario value outside the form (source, classifier, config) by dotted key."""
        path = tuple(key.split("."))
        forms.set_path(self.values, path, value)

    def get_field(self, key: str) -> Any:
        try:
            return forms.get_path(self.values, tuple(key.split(".")))
        except (KeyError, TypeError):
            return None


def page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    editor = VisionEditor(config, tb)
    state: dict[str, Any] = {"session": None, "upload_dir": None}

    def source_card(parts: PageParts) -> None:
        with ui.card().classes("w-full"):
            ui.label("Step 1: source").classes("text-lg font-bold")
            kind = ui.toggle(SOURCE_KINDS, value="synthetic").props("dense no-caps").mark("source-kind")
            with ui.column().classes("w-full gap-1") as box_upload:
                c.upload_button(
                    "Upload images / .avi / ground-truth .json",
                    ".jpg,.jpeg,.bmp,.png,.avi,.json",
                    config.max_media_upload_bytes,
                    None,
                    lambda: editor.show_errors(
                        [f"the files are larger than the upload limit of {config.max_media_upload_bytes:,} bytes"]
                    ),
                    "upload-media",
                    multiple=True,
                    on_multi_upload=on_media,
                )
                ui.label("Choose the frames and their .json sidecars together: one selection is one source.").classes(
                    "text-xs text-grey-7"
                )
            camera = (
                ui.number("camera index", value=0, min=0, max=63, precision=0)
                .props("dense outlined")
                .classes("w-40")
                .mark("camera-index")
            )
            path = (
                ui.input("image, folder or .avi on this machine")
                .props("dense outlined")
                .classes("w-full")
                .mark("source-path")
            )
            chosen = ui.label("").classes("text-xs font-mono text-grey-7").mark("source-chosen")
            state["chosen"] = chosen

            def show(kind_value: str) -> None:
                box_upload.visible = kind_value == "upload"
                camera.visible = kind_value == "camera"
                path.visible = kind_value == "path"
                apply_source()

            def apply_source() -> None:
                k = kind.value
                if k == "synthetic":
                    src = None
                elif k == "upload":
                    src = _upload_source(state.get("upload_dir"))
                elif k == "camera":
                    src = str(int(camera.value or 0))
                else:
                    src = (path.value or "").strip() or None
                editor.set_field("source", src)
                chosen.set_text(_source_text(src, state.get("upload_dir") if k == "upload" else None))

            state["apply_source"] = apply_source
            kind.on_value_change(lambda e: show(e.value))
            camera.on_value_change(lambda _e: apply_source())
            path.on_value_change(lambda _e: apply_source())
            show("synthetic")

        with ui.card().classes("w-full"):
            ui.label("Step 2: classifier").classes("text-lg font-bold")
            with ui.row().classes("items-center gap-2 w-full"):
                sel = (
                    ui.select(CLASSIFIERS, value="outdoor", label="shipped classifier")
                    .props("dense outlined")
                    .classes("min-w-[20rem]")
                    .mark("classifier")
                )
                c.upload_button(
                    "Upload XML",
                    ".xml",
                    config.max_media_upload_bytes,
                    on_xml,
                    lambda: editor.show_errors(["the XML is too large"]),
                    "upload-xml",
                )
                c.upload_button(
                    "Upload DetUAVConfig.text",
                    ".text,.txt,.cfg",
                    config.max_upload_bytes,
                    on_cfg,
                    lambda: editor.show_errors(["the file is too large"]),
                    "upload-config",
                )
            state["classifier_select"] = sel
            sel.on_value_change(lambda e: editor.set_field("classifier", e.value) if e.value else None)

    async def on_media(e: events.MultiUploadEventArguments) -> None:
        """One selection (frames with their sidecars, or a video and its sidecar) into one new folder."""
        try:
            folder = await c.save_uploads(config, e.files, config.max_media_upload_bytes)
        except MascError as err:
            editor.show_errors(c.problems_text(err))
            return
        editor.show_errors([])
        state["upload_dir"] = folder
        state["apply_source"]()

    async def on_xml(e: events.UploadEventArguments) -> None:
        try:
            p = await c.save_upload(config, e.file, config.max_media_upload_bytes)
        except MascError as err:
            editor.show_errors(c.problems_text(err))
            return
        editor.set_field("classifier", str(p))
        sel = state["classifier_select"]
        sel.set_options({**CLASSIFIERS, str(p): f"uploaded: {p.name}"}, value=str(p))

    async def on_cfg(e: events.UploadEventArguments) -> None:
        try:
            p = await c.save_upload(config, e.file, config.max_upload_bytes)
            cfg = importlib.import_module("masc.scenario.detuav_config").read_config(p)
        except MascError as err:
            editor.show_errors(c.problems_text(err, {str(p) if "p" in locals() else "": e.file.name}))
            return
        current = editor.scenario()
        if current is None:
            return
        editor.set_scenario(current.model_copy(update={"config": cfg}), f"{editor.source} + {e.file.name}")

    def live_card(parts: PageParts) -> None:
        with ui.card().classes("w-full"):
            with ui.row().classes("w-full items-center gap-3"):
                ui.label("Step 3: run").classes("text-lg font-bold")
                ui.space()
                start = (
                    ui.button("Run live", icon="videocam", on_click=lambda: start_live(parts))
                    .props("unelevated no-caps color=secondary")
                    .mark("run-live")
                )
                stop = (
                    ui.button("Stop", icon="stop", on_click=lambda: stop_live())
                    .props("outline no-caps")
                    .mark("stop-live")
                )
                stop.disable()
            ui.label(
                "Run live streams the detection and tracking of the source here; Run (below) writes a run "
                "folder with the metrics, plots and annotated video."
            ).classes("text-xs text-grey-7")
            state["start"], state["stop"] = start, stop

    def start_live(parts: PageParts) -> None:
        old = state.get("session")
        if isinstance(old, LiveSession) and old.active:
            return
        state["apply_source"]()
        scenario = editor.scenario()
        if scenario is None:
            return
        source = getattr(scenario, "source", None)
        if source is None:  # the scenario's synthetic video, rendered by the vision library
            try:
                source = _synthetic_video(config, scenario)
            except MascError as err:
                editor.show_errors(c.problems_text(err))
                return
        session = LiveSession(
            str(source),
            str(getattr(scenario, "classifier", "outdoor")),
            getattr(scenario, "config", None),
            getattr(scenario, "max_frames", None),
        ).start()
        state["session"] = session
        state["frame"].set_source("")  # never leave the frame of an earlier source on screen
        state["frame_note"].set_text(f"waiting for the first frame of {source}")
        state["frame_note"].classes(remove="text-negative")
        state["frame_note"].visible = True
        state["log"].clear()
        state["start"].disable()
        state["stop"].enable()
        live_timer.activate()

    def stop_live() -> None:
        s = state.get("session")
        if isinstance(s, LiveSession):
            s.stop()

    def tick() -> None:
        s = state.get("session")
        if not isinstance(s, LiveSession):
            return
        if s.jpeg is not None and state.get("shown") != (id(s), s.frame_no):
            state["shown"] = (id(s), s.frame_no)
            state["frame"].set_source("data:image/jpeg;base64," + base64.b64encode(s.jpeg).decode("ascii"))
            state["frame_note"].visible = False
        for line in s.take_status():
            state["log"].push(line)
        k = s.counters
        counters["frames"].set_text(str(k.frames))
        counters["fps"].set_text(f"{k.processing_fps:.0f} (shown {k.fps:.1f})")
        counters["detections"].set_text(str(k.detections))
        counters["precision"].set_text("n/a" if k.precision is None else f"{k.precision:.3f}")
        counters["recall"].set_text("n/a" if k.recall is None else f"{k.recall:.3f}")
        counters["track"].set_text("n/a" if k.track_success is None else f"{k.track_success:.3f}")
        if not s.active:
            live_timer.deactivate()
            state["start"].enable()
            state["stop"].disable()
            if s.error:
                state["log"].push(f"error: {s.error}")
                editor.show_errors([s.error])
                state["frame"].set_source("")  # the last frame shown is not what the source shows now
                state["frame_note"].set_text(f"no frame: {s.error}")
                state["frame_note"].classes(add="text-negative")
                state["frame_note"].visible = True

    def live_view(parts: PageParts) -> None:
        with ui.card().classes("w-full"):
            ui.label("Live detection and tracking").classes("text-lg font-bold")
            with ui.row().classes("w-full no-wrap gap-3 items-start"):
                with ui.column().classes("w-2/3 gap-1"):
                    state["frame_note"] = (
                        ui.label("Run live shows the annotated frames here.")
                        .classes("text-sm text-grey-8")
                        .mark("live-frame-note")
                    )
                    state["frame"] = (
                        ui.interactive_image("").classes("w-full border bg-black min-h-[12rem]").mark("live-frame")
                    )
                with ui.column().classes("flex-1 gap-1"):
                    for key, label in (
                        ("frames", "frames"),
                        ("fps", "fps (tracker)"),
                        ("detections", "detections"),
                        ("precision", "precision (detector)"),
                        ("recall", "recall (detector)"),
                        ("track", "track success"),
                    ):
                        with ui.row().classes("w-full justify-between no-wrap"):
                            ui.label(label).classes("text-sm text-grey-8")
                            counters[key] = (
                                ui.label("0" if key in {"frames", "detections"} else "n/a")
                                .classes("text-sm font-mono font-bold")
                                .mark(f"live-{key}")
                            )
            ui.label("Status window").classes("text-sm font-bold")
            state["log"] = ui.log(max_lines=300).classes("w-full h-40 text-xs").mark("status-window")

    counters: dict[str, ui.label] = {}
    standard_page(
        config,
        tb,
        run,
        editor=editor,
        left_top=source_card,
        left_bottom=live_card,
        right_top=live_view,
        plot_titles=PLOTS,
        gif_titles={"tracking.gif": "Tracking"},
        animate_default=False,
        subtitle="As the seed's VisDet: open images, a video or a camera, open a classifier, run: "
        "detection and tracking are shown live with the status window and counters.",
    )
    live_timer = ui.timer(0.1, tick, active=False)
    current = editor.get_field("classifier")
    if isinstance(current, str) and current in CLASSIFIERS:
        state["classifier_select"].set_value(current)


def _source_text(src: str | None, folder: Path | None) -> str:
    if not src:
        return "source: the scenario's synthetic video" if folder is None else "source: nothing uploaded yet"
    if folder is None:
        return f"source: {src}"
    files = [p for p in folder.iterdir() if p.is_file()]
    sidecars = sum(p.suffix.lower() == ".json" for p in files)
    return f"source: {src} ({len(files) - sidecars} media files, {sidecars} ground-truth sidecars)"


def _upload_source(folder: Path | None) -> str | None:
    """The uploaded source: the one video if a video was uploaded, else the folder of images."""
    if folder is None or not folder.is_dir():
        return None
    videos = sorted(folder.glob("*.avi"))
    if videos:
        return str(videos[0])
    return str(folder)


def _synthetic_video(config: UiConfig, scenario: Any) -> Path:
    """Render the scenario's synthetic video (and its ground truth) with the vision library, once per settings."""
    import hashlib

    synth = importlib.import_module("masc.vision.synth")
    rng_mod = importlib.import_module("masc.core.rng")
    v = scenario.video
    key = hashlib.sha1(f"{v.model_dump_json()}|{scenario.seed}".encode()).hexdigest()[:12]
    path = config.uploads_dir / "synthetic" / f"video-{key}.avi"
    if path.is_file() and synth.sidecar_path(path).is_file():
        return path
    spec = importlib.import_module("masc.vision.toolbox").video_spec(v)
    synth.write_video(path, spec, rng_mod.streams(scenario.seed, ["video", "geolocation"])["video"])
    return path
