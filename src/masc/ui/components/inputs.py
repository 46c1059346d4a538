"""Inputs: uploads (size-limited), form fields, editable tables (AG Grid) and small matrices."""

from __future__ import annotations

import re
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import events, ui

from masc.core.errors import MascError, ScenarioError
from masc.ui import forms
from masc.ui.context import UiConfig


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


async def save_uploads(config: UiConfig, files: list[Any], limit: int) -> Path:
    """Store one selection of uploaded files together in a new folder under the uploads folder.

    Every file is checked first (no file over ``limit`` bytes, ``limit`` in total, no two files with the same
    name), so a refused selection stores nothing; the folder is returned."""
    names = [safe_file_name(f.name) for f in files]
    sizes = [int(f.size()) for f in files]
    if not files:
        raise ScenarioError.single("upload", "", "no files were received")
    if sum(sizes) > limit:
        raise ScenarioError.single(
            names[0], "", f"the {len(files)} files are {sum(sizes):,} bytes, over the upload limit of {limit:,} bytes"
        )
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ScenarioError.single(dupes[0], "", "two files of the selection have this name")
    config.uploads_dir.mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(dir=config.uploads_dir))
    for f, name in zip(files, names, strict=True):
        await f.save(folder / name)
    return folder


def problems_text(err: MascError, replace: dict[str, str] | None = None) -> list[str]:
    lines = [str(p) for p in err.problems] if isinstance(err, ScenarioError) else [str(err)]
    for old, new in (replace or {}).items():
        lines = [line.replace(old, new) for line in lines]
    return lines


def upload_button(
    label: str,
    accept: str,
    limit: int,
    on_upload: Callable[..., Any] | None,
    on_rejected: Callable[[], None],
    marker: str,
    multiple: bool = False,
    on_multi_upload: Callable[..., Any] | None = None,
) -> ui.upload:
    """A compact upload: a button opening the file chooser of a hidden uploader.

    The size is limited in the browser by ``max_file_size``, on the server while the body arrives
    (:mod:`masc.ui.upload_limit` reads ``max-total-size``: 413 past it) and again by the handler;
    a refusal by the server (HTTP 413) reaches ``on_rejected`` as well."""
    up = (
        ui.upload(
            auto_upload=True,
            max_file_size=limit,
            max_total_size=limit,
            multiple=multiple,
            on_upload=on_upload,
            on_multi_upload=on_multi_upload,  # with ``multiple``: one request, one call for the whole selection
            on_rejected=on_rejected,
        )
        .props(f'accept="{accept}"')
        .classes("hidden")
        .mark(marker)
    )
    up.on("failed", lambda _e: on_rejected(), args=[])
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
                            "wrapText": True,  # long cells wrap (the row grows) instead of being cut off
                            "autoHeight": True,
                            "cellStyle": {"lineHeight": "1.4", "paddingTop": "4px", "paddingBottom": "4px"},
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
