"""Page layout pieces: the header, page titles, metric formatting, error boxes, run file URLs."""

from __future__ import annotations

import urllib.parse
from typing import Any

from nicegui import ui

from masc.ui.context import UiConfig

NAV_LABELS = {"vision": "VisDet", "tasking": "Tasking (CBBA)"}


def header(config: UiConfig, active: str = "") -> None:
    """The top bar: product name and one link per toolbox page, plus Runs."""
    ui.colors(primary="#1f4e79", secondary="#2e7d32", accent="#c77700")
    ui.query("body").classes("bg-grey-1")
    ui.add_css(
        ".ag-layout-auto-height .ag-center-cols-viewport, .ag-layout-auto-height .ag-center-cols-container "
        "{ min-height: 2.5rem !important; }"
    )
    with ui.header(elevated=True).classes("items-center gap-1 py-1 px-4 bg-primary"):
        ui.link("MASC", "/").classes("text-xl font-bold text-white no-underline mr-4")
        for name, tb in config.toolboxes.items():
            label = NAV_LABELS.get(name, name.replace("_", " ").capitalize())
            btn = ui.button(label, on_click=lambda n=name: ui.navigate.to(f"/toolbox/{n}")).props("flat no-caps")
            btn.classes("text-white" + (" bg-blue-9" if name == active else "")).tooltip(tb.title)
        usarsim = ui.button("USARSim", on_click=lambda: ui.navigate.to("/usarsim")).props("flat no-caps")
        usarsim.classes("text-white" + (" bg-blue-9" if active == "usarsim" else "")).tooltip(
            "USARSim simulator: fly the tasking schedules"
        )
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
