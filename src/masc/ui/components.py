"""Building blocks every toolbox page uses: the header, the scenario editor, the Run panel, the results view.

The scenario editor renders the form of :mod:`masc.ui.forms`; the Run panel starts a :class:`~masc.ui.jobs.RunJob`
(``masc.sim.registry.execute`` in a worker thread); the results view reads the published run folder (metrics,
PNG plots, the GIF animation) and offers it as a zip. The UI computes nothing itself.
"""

from __future__ import annotations

import re
import tempfile
import urllib.parse
from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import events, ui

from masc.core.errors import MascError, Problem, ScenarioError
from masc.scenario.base import ScenarioBase
from masc.sim.registry import Toolbox, scenario_resource
from masc.ui import forms
from masc.ui.context import UiConfig
from masc.ui.files import animation_frames, frame_times, package_root, read_run
from masc.ui.jobs import RunJob, new_run_dir

# ---------------------------------------------------------------------------------------------------- layout


NAV_LABELS = {"vision": "VisDet", "tasking": "Tasking (CBBA)"}


def header(config: UiConfig, active: str = "") -> None:
    """The top bar: product name and one link per toolbox page, plus Runs."""
    ui.colors(primary="#1f4e79", secondary="#2e7d32", accent="#c77700")
    ui.query("body").classes("bg-grey-1")
    ui.add_css(
        ".ag-layout-auto-height .ag-center-cols-viewport, .ag-layout-auto-height .ag-center-cols-container "
        "{ min-height: 0 !important; }"
    )
    with ui.header(elevated=True).classes("items-center gap-1 py-1 px-4 bg-primary"):
        ui.link("MASC", "/").classes("text-xl font-bold text-white no-underline mr-4")
        for name, tb in config.toolboxes.items():
            label = NAV_LABELS.get(name, name.replace("_", " ").capitalize())
            btn = ui.button(label, on_click=lambda n=name: ui.navigate.to(f"/toolbox/{n}")).props("flat no-caps")
            btn.classes("text-white" + (" bg-blue-9" if name == active else "")).tooltip(tb.title)
        ui.space()
        runs = ui.button("Runs", icon="folder_open", on_click=lambda: ui.navigate.to("/runs")).props("flat no-caps")
        runs.classes("text-white" + (" bg-blue-9" if active == "runs" else ""))


def page_title(title: str, subtitle: str = "") -> None:
    ui.page_title(f"MASC: {title}")
    with ui.column().classes("gap-0 mb-2"):
        ui.label(title).classes("text-2xl font-bold text-primary")
        if subtitle:
            ui.label(subtitle).classes("text-sm text-grey-8")


def format_value(v: Any) -> str:
    """A metric as text: floats to 4 significant digits, lists summarised."""
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, dict | list) and not v:
        return "none"
    if isinstance(v, dict):
        return ", ".join(f"{k}={format_value(x)}" for k, x in list(v.items())[:6])
    if isinstance(v, list):
        return f"[{len(v)} values]" if len(v) > 6 else ", ".join(format_value(x) for x in v)
    return str(v)


def error_box(container: ui.column, messages: list[str], title: str = "Please fix") -> None:
    """Show ``messages`` (one per problem) in a red box inside ``container`` (cleared first)."""
    container.clear()
    if not messages:
        return
    with container, ui.card().classes("w-full bg-red-1 border border-red-4 p-2").mark("error-box"):
        ui.label(title).classes("font-bold text-negative")
        for m in messages:
            ui.label(m).classes("text-sm text-negative whitespace-pre-wrap font-mono")


def run_url(relative: str, name: str = "") -> str:
    rel = urllib.parse.quote(f"{relative}/{name}" if name else relative)
    return f"/files/runs/{rel}"


# ------------------------------------------------------------------------------------------- scenario editor


def example_scenarios(toolbox: Toolbox) -> list[str]:
    """Shipped scenario files of a toolbox: its default and ``<name>-*.yaml`` beside it."""
    folder = scenario_resource(toolbox.default_scenario).parent
    names = {toolbox.default_scenario, *(p.name for p in folder.glob(f"{toolbox.name}-*.yaml"))}
    return sorted(n for n in names if (folder / n).is_file())


def safe_file_name(name: str) -> str:
    base = Path(name or "upload").name
    return re.sub(r"[^A-Za-z0-9._-]+", "_", base)[:120] or "upload"


async def save_upload(config: UiConfig, file: Any, limit: int) -> Path:
    """Store an uploaded file under the uploads folder; raise ScenarioError when it is over ``limit`` bytes."""
    name = safe_file_name(file.name)
    size = int(file.size())
    if size > limit:
        raise ScenarioError.single(name, "", f"file is {size} bytes, larger than the upload limit of {limit} bytes")
    config.uploads_dir.mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(dir=config.uploads_dir))
    path = folder / name
    await file.save(path)
    return path


def problems_text(err: MascError, replace: dict[str, str] | None = None) -> list[str]:
    lines = [str(p) for p in err.problems] if isinstance(err, ScenarioError) else [str(err)]
    for old, new in (replace or {}).items():
        lines = [line.replace(old, new) for line in lines]
    return lines


def upload_button(
    label: str,
    accept: str,
    limit: int,
    on_upload: Callable[..., Any],
    on_rejected: Callable[[], None],
    marker: str,
    multiple: bool = False,
) -> ui.upload:
    """A compact upload: a button opening the file chooser of a hidden uploader (size-limited in the browser
    by ``max_file_size``; the handler checks the size again on the server)."""
    up = (
        ui.upload(
            auto_upload=True, max_file_size=limit, multiple=multiple, on_upload=on_upload, on_rejected=on_rejected
        )
        .props(f'accept="{accept}"')
        .classes("hidden")
        .mark(marker)
    )
    ui.button(label, icon="upload_file", on_click=lambda: up.run_method("pickFiles")).props(
        "outline dense no-caps"
    ).mark(f"{marker}-button")
    return up


def field_input(spec: forms.FieldSpec, value: Any, label: str | None = None) -> Any:
    """The input element of one form field, showing ``value`` (as :func:`forms.display_value` gives it)."""
    title = label or spec.title
    tip = spec.description or spec.key
    el: Any
    if spec.kind == "table":
        return TableInput(spec, value, title)
    if spec.kind == "matrix":
        return MatrixInput(spec, value, title)
    if spec.kind in {"number", "integer"} and not isinstance(value, str):
        el = ui.number(
            title, value=value, min=spec.minimum, max=spec.maximum, precision=0 if spec.kind == "integer" else None
        )
    elif spec.kind == "boolean":
        el = ui.switch(title, value=bool(value))
    elif spec.kind == "enum":
        el = ui.select(spec.options, value=value, label=title)
    elif spec.kind == "yaml" and len(str(value)) > 40:
        el = ui.textarea(title, value=value).props("autogrow").classes("col-span-2 font-mono")
    else:
        el = ui.input(title, value="" if value is None else str(value))
        if spec.kind == "yaml":
            el.classes("font-mono")
    if spec.kind != "boolean":
        el.props("dense outlined stack-label")
    el.mark(f"field:{spec.key}")
    el.tooltip(tip)
    return el


class TableInput:
    """A list of objects as an editable AG Grid (one row per item); rows can be added and removed."""

    def __init__(self, spec: forms.FieldSpec, rows: list[dict[str, Any]], title: str):
        self.spec = spec
        self.rows = [dict(r) for r in rows]
        with ui.column().classes("w-full gap-1 col-span-2"):
            with ui.row().classes("w-full items-center gap-2"):
                ui.label(title).classes("font-bold text-sm")
                if spec.description:
                    ui.label(spec.description).classes("text-xs text-grey-7")
                ui.space()
                ui.button(icon="add", on_click=self.add_row).props("flat dense round size=sm").tooltip(
                    "add a row (a copy of the last one)"
                ).mark(f"add-row:{spec.key}")
                ui.button(icon="remove", on_click=self.remove_row).props("flat dense round size=sm").tooltip(
                    "remove the last row"
                ).mark(f"remove-row:{spec.key}")
            cols = []
            for c in spec.columns:
                col: dict[str, Any] = {
                    "field": c.column_key,
                    "headerName": c.key,
                    "editable": True,
                    "headerTooltip": c.description or c.key,
                    "minWidth": 70,
                    "flex": 1,
                }
                if c.kind in {"number", "integer"}:
                    col["cellDataType"] = "number"
                elif c.kind == "boolean":
                    col["cellDataType"] = "boolean"
                elif c.kind == "enum":
                    col["cellEditor"] = "agSelectCellEditor"
                    col["cellEditorParams"] = {"values": c.options}
                cols.append(col)
            self.grid = (
                ui.aggrid(
                    {
                        "columnDefs": cols,
                        "overlayNoRowsTemplate": "<span style='font-size: 12px'>no rows: + adds one</span>",
                        "rowData": self.rows,
                        "singleClickEdit": True,
                        "stopEditingWhenCellsLoseFocus": True,
                        "domLayout": "autoHeight" if len(self.rows) <= 10 else "normal",
                        "defaultColDef": {
                            "resizable": True,
                            "sortable": False,
                            "wrapHeaderText": True,
                            "autoHeaderHeight": True,
                        },
                    }
                )
                .classes("w-full" + ("" if len(self.rows) <= 10 else " h-80"))
                .style("height: auto" if len(self.rows) <= 10 else "")
                .mark(f"field:{spec.key}")
            )
            self.rows = self.grid.options["rowData"]  # the grid's own list (the element may copy its options)
            self.grid.on("cellValueChanged", self._changed)

    @property
    def value(self) -> list[dict[str, Any]]:
        return self.rows

    def set_rows(self, rows: list[dict[str, Any]]) -> None:
        self.rows = [dict(r) for r in rows]
        self.grid.options["rowData"] = self.rows
        self.grid.update()

    def add_row(self) -> None:
        template = (
            dict(self.rows[-1])
            if self.rows
            else {c.column_key: forms._cell_display(c, self.spec.item_default) for c in self.spec.columns}
        )
        if "id" in template and all(isinstance(r.get("id"), int) for r in self.rows):
            template["id"] = max((int(r["id"]) for r in self.rows), default=0) + 1
        self.set_rows([*self.rows, template])

    def remove_row(self) -> None:
        if self.rows:
            self.set_rows(self.rows[:-1])

    def _changed(self, e: events.GenericEventArguments) -> None:
        args = e.args if isinstance(e.args, dict) else {}
        index, data = args.get("rowIndex"), args.get("data")
        if isinstance(index, int) and 0 <= index < len(self.rows) and isinstance(data, dict):
            self.rows[index] = {c.column_key: data.get(c.column_key) for c in self.spec.columns}


class MatrixInput:
    """A small matrix (``Kf``, ``Kv``) as a grid of number inputs."""

    def __init__(self, spec: forms.FieldSpec, rows: list[list[float]], title: str):
        self.spec = spec
        self.cells: list[list[ui.number]] = []
        with ui.column().classes("gap-1").mark(f"field:{spec.key}"):
            ui.label(title).classes("font-bold text-sm").tooltip(spec.description or spec.key)
            with ui.grid(columns=len(rows[0]) if rows else 1).classes("gap-1"):
                for i, r in enumerate(rows):
                    self.cells.append(
                        [
                            ui.number(value=x)
                            .props("dense outlined")
                            .classes("w-24")
                            .mark(f"cell:{spec.key}[{i}][{j}]")
                            for j, x in enumerate(r)
                        ]
                    )

    @property
    def value(self) -> list[list[Any]]:
        return [[c.value for c in r] for r in self.cells]

    def set_value(self, rows: list[list[float]]) -> None:
        for r, vals in zip(self.cells, rows, strict=False):
            for c, v in zip(r, vals, strict=False):
                c.set_value(v)


class ScenarioEditor:
    """Load (default, shipped example, upload) and edit a toolbox's scenario; validate it with its model."""

    def __init__(self, config: UiConfig, toolbox: Toolbox, on_loaded: Callable[[ScenarioBase], None] | None = None):
        self.config = config
        self.toolbox = toolbox
        self.on_loaded = on_loaded
        self.values: dict[str, Any] = {}
        self.fields: list[forms.FieldSpec] = []
        self.inputs: dict[str, Any] = {}
        self.source = ""
        self.source_label: ui.label | None = None
        self.errors: ui.column | None = None
        self.form_box: ui.column | None = None

    # -- building
    def build(self, with_form: bool = True) -> None:
        with ui.card().classes("w-full"):
            with ui.row().classes("w-full items-center"):
                ui.label("Scenario").classes("text-lg font-bold")
                ui.space()
                self.source_label = ui.label("").classes("text-xs text-grey-7 font-mono").mark("scenario-source")
            with ui.row().classes("w-full items-center gap-2"):
                examples = example_scenarios(self.toolbox)
                sel = (
                    ui.select(
                        examples, value=self.toolbox.default_scenario if examples else None, label="Shipped scenario"
                    )
                    .props("dense outlined")
                    .classes("min-w-[14rem]")
                )
                ui.button("Load", icon="file_open", on_click=lambda: self.load_shipped(sel.value)).props(
                    "outline dense no-caps"
                ).mark("load-shipped")
                upload_button(
                    "Upload YAML",
                    ".yaml,.yml",
                    self.config.max_upload_bytes,
                    self._on_upload,
                    self._on_rejected,
                    "upload-yaml",
                )
            self.errors = ui.column().classes("w-full")
        if with_form:
            with ui.card().classes("w-full"):
                ui.label("Parameters").classes("text-lg font-bold")
                ui.label("Every field of the scenario; hover a field for its description and unit.").classes(
                    "text-xs text-grey-7"
                )
                self.form_box = ui.column().classes("w-full gap-1")

    # -- loading
    def load_shipped(self, file_name: str | None) -> None:
        name = file_name or self.toolbox.default_scenario
        try:
            if name == self.toolbox.default_scenario:
                scenario = self.toolbox.load_default()
            else:
                scenario = self.toolbox.load(scenario_resource(name))
        except MascError as err:
            self.show_errors(problems_text(err, {str(package_root()): "masc"}))
            return
        self.set_scenario(scenario, f"masc/scenarios/{name}")

    def load_file(self, path: Path, display_name: str) -> bool:
        try:
            scenario = self.toolbox.load(path)
        except MascError as err:
            self.show_errors(problems_text(err, {str(path): display_name}))
            return False
        self.set_scenario(scenario, display_name)
        return True

    async def _on_upload(self, e: events.UploadEventArguments) -> None:
        if isinstance(e.sender, ui.upload):
            e.sender.reset()
        try:
            path = await save_upload(self.config, e.file, self.config.max_upload_bytes)
        except MascError as err:
            self.show_errors(problems_text(err))
            return
        self.load_file(path, safe_file_name(e.file.name))

    def _on_rejected(self) -> None:
        self.show_errors([f"the file is larger than the upload limit of {self.config.max_upload_bytes} bytes"])

    def set_scenario(self, scenario: ScenarioBase, source: str) -> None:
        self.values = scenario.model_dump(mode="json")
        self.fields = forms.form_fields(self.toolbox.scenario_model, self.values)
        self.source = source
        if self.source_label is not None:
            self.source_label.set_text(source)
        self.show_errors([])
        self.render_form()
        if self.on_loaded is not None:
            self.on_loaded(scenario)

    def show_errors(self, messages: list[str]) -> None:
        if self.errors is not None:
            error_box(self.errors, messages)

    # -- the form
    def render_form(self) -> None:
        if self.form_box is None:
            return
        self.form_box.clear()
        self.inputs = {}
        groups: dict[str, list[forms.FieldSpec]] = {}
        for spec in self.fields:
            groups.setdefault(spec.group, []).append(spec)
        with self.form_box:
            for group, specs in groups.items():
                if group:
                    with (
                        ui.expansion(group, value=len(specs) <= 12)
                        .classes("w-full border rounded")
                        .props("dense header-class=text-primary")
                    ):
                        self._grid(specs)
                else:
                    self._grid(specs)

    def _grid(self, specs: list[forms.FieldSpec]) -> None:
        with ui.grid(columns=2).classes("w-full gap-x-3 gap-y-1"):
            for spec in specs:
                if spec.kind not in {"table", "matrix"}:
                    self.inputs[spec.key] = self._input(spec)
        for spec in specs:
            if spec.kind in {"table", "matrix"}:
                self.inputs[spec.key] = self._input(spec)

    def _grouped_expansion(self, title: str, specs: list[forms.FieldSpec]) -> None:
        """A folded section with the remaining fields, grouped under their group labels."""
        with (
            ui.expansion(title, icon="tune", value=False)
            .classes("w-full border rounded mt-2")
            .props("dense header-class=text-primary")
            .mark("more-parameters")
        ):
            groups: dict[str, list[forms.FieldSpec]] = {}
            for spec in specs:
                groups.setdefault(spec.group, []).append(spec)
            for group, members in groups.items():
                if group:
                    ui.label(group).classes("font-bold text-sm text-primary mt-2")
                self._grid(members)

    def _input(self, spec: forms.FieldSpec) -> Any:
        return field_input(spec, forms.display_value(spec, forms.get_path(self.values, spec.path)))

    def raw_inputs(self) -> dict[str, Any]:
        return {key: el.value for key, el in self.inputs.items()}

    def scenario(self) -> ScenarioBase | None:
        """The edited scenario validated by the toolbox's model, or None with the problems shown."""
        if not self.values:
            self.show_errors(["no scenario is loaded"])
            return None
        scenario, problems = forms.validate_form(
            self.toolbox.scenario_model, self.values, self.fields, self.raw_inputs(), source="form"
        )
        by_field = forms.problems_by_field(self.fields, problems)
        for key, el in self.inputs.items():
            if not isinstance(el, ui.element) or isinstance(el, ui.switch):
                continue
            if key in by_field:
                el.props(f'error error-message="{"; ".join(by_field[key]).replace(chr(34), chr(39))}"')
            else:
                el.props(remove="error error-message")
        self.show_errors([str(p) for p in problems] if problems else [])
        return scenario

    def problems(self) -> list[Problem]:
        _, problems = forms.validate_form(self.toolbox.scenario_model, self.values, self.fields, self.raw_inputs())
        return problems


# ------------------------------------------------------------------------------------------------- running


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


# ------------------------------------------------------------------------------------------------- results


class ResultsView:
    """Metrics, plots and animation of a run folder, read from disk; a zip download of the folder."""

    def __init__(
        self,
        config: UiConfig,
        toolbox: Toolbox,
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
            ui.label(f"run folder: {info.relative}   (seed {info.seed}, {info.created_utc})").classes(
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
                            ui.label(self.plot_titles.get(name, name)).classes("text-xs text-grey-7")
            for name in gifs:
                title = self.gif_titles.get(name, f"Animation {name}")
                ui.label(f"{title}: step through the recorded frames").classes("font-bold mt-2")
                Playback(self.config, run_dir, name).build()

    def metrics_table(self, metrics: dict[str, Any]) -> None:
        keys = [k for k in (self.keys or tuple(metrics)) if k in metrics]
        keys += [k for k in metrics if k not in keys]
        rows = [{"metric": k, "value": format_value(metrics[k])} for k in keys]
        ui.label("Metrics").classes("font-bold")
        ui.table(
            columns=[
                {"name": "metric", "label": "metric", "field": "metric", "align": "left"},
                {"name": "value", "label": "value", "field": "value", "align": "left"},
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


class MainParamsEditor(ScenarioEditor):
    """A scenario editor showing a toolbox's main parameters first and every other field in an expansion."""

    def __init__(self, config: UiConfig, toolbox: Toolbox, main_keys: tuple[str, ...]):
        super().__init__(config, toolbox)
        self.main_keys = main_keys

    def render_form(self) -> None:
        if self.form_box is None:
            return
        self.form_box.clear()
        self.inputs = {}
        by_key = {f.key: f for f in self.fields}
        main = [by_key[k] for k in self.main_keys if k in by_key]
        with self.form_box:
            ui.label("Main parameters").classes("font-bold text-sm")
            with ui.grid(columns=2).classes("w-full gap-x-3 gap-y-1").mark("main-parameters"):
                for spec in main:  # labelled by their full path: uavs.count, targets.count
                    if spec.kind not in {"table", "matrix"}:
                        value = forms.display_value(spec, forms.get_path(self.values, spec.path))
                        self.inputs[spec.key] = field_input(spec, value, label=spec.key)
            for spec in main:
                if spec.kind in {"table", "matrix"}:
                    self.inputs[spec.key] = self._input(spec)
            rest = [f for f in self.fields if f.key not in self.inputs]
            self._grouped_expansion("All other parameters", rest)
