"""The scenario editor: load (default, shipped example, upload) and edit a scenario, validate it with its model."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import events, ui

from masc.core.errors import MascError, Problem
from masc.scenario.base import ScenarioBase
from masc.sim.registry import Toolbox, scenario_resource
from masc.ui import forms
from masc.ui.components.inputs import field_input, problems_text, safe_file_name, save_upload, upload_button
from masc.ui.components.layout import error_box
from masc.ui.context import UiConfig
from masc.ui.files import package_root


def example_scenarios(toolbox: Toolbox) -> list[str]:
    """Shipped scenario files of a toolbox: its default and ``<name>-*.yaml`` beside it."""
    folder = scenario_resource(toolbox.default_scenario).parent
    names = {toolbox.default_scenario, *(p.name for p in folder.glob(f"{toolbox.name}-*.yaml"))}
    return sorted(n for n in names if (folder / n).is_file())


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
