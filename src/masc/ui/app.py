"""The MASC web UI: one NiceGUI app with a page per discovered toolbox, a Runs page and guarded file routes.

``register(config)`` adds the routes and pages to NiceGUI's app (tests call it inside a simulated app);
``serve(config, host, port)`` registers them and runs the server (``masc ui``), bound to 127.0.0.1 unless told
otherwise. Files are served from the runs root and the shipped package data only; any other path is a 404.
"""

from __future__ import annotations

import logging
import urllib.parse
from collections.abc import Callable
from pathlib import Path
from typing import Any

from fastapi import HTTPException
from fastapi.responses import FileResponse, Response
from nicegui import app, ui

from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui.context import UiConfig
from masc.ui.files import MAX_PATH_CHARS, list_runs, resolve_inside, resolve_package_data, resolve_run_dir, zip_run
from masc.ui.upload_limit import UploadLimitMiddleware, nicegui_limit_of

log = logging.getLogger(__name__)

PageBuilder = Callable[[UiConfig, Toolbox, str | None], None]


def page_builder(name: str) -> PageBuilder:
    """The page of toolbox ``name``: its specialised page when there is one, else the generic page."""
    from masc.ui.pages import special_builder

    return special_builder(name) or generic_page


def register(config: UiConfig) -> None:
    """Add the upload limit, the file routes and every page to NiceGUI's app."""
    if not any(m.cls is UploadLimitMiddleware for m in app.user_middleware):
        app.add_middleware(
            UploadLimitMiddleware,  # type: ignore[arg-type]
            limit_of=nicegui_limit_of,
            default_limit=config.max_upload_bytes,
        )

    @app.get("/files/runs/{path:path}")
    def _run_file(path: str) -> FileResponse:
        _refuse_long(path)
        target = resolve_inside(config.runs_root, path)
        if target is None:
            raise HTTPException(status_code=404, detail="not found")
        return FileResponse(target)

    @app.get("/files/data/{path:path}")
    def _data_file(path: str) -> FileResponse:
        _refuse_long(path)
        target = resolve_package_data(path)
        if target is None:
            raise HTTPException(status_code=404, detail="not found")
        return FileResponse(target)

    @app.get("/download/runs/{path:path}")
    def _run_zip(path: str) -> Response:
        _refuse_long(path)
        run_dir = resolve_run_dir(config.runs_root, path)
        if run_dir is None:
            raise HTTPException(status_code=404, detail="not found")
        name = urllib.parse.quote(f"{run_dir.name}.zip")
        return Response(
            zip_run(run_dir),
            media_type="application/zip",
            headers={"Content-Disposition": f"attachment; filename*=UTF-8''{name}"},
        )

    @ui.page("/")
    def _home() -> None:
        home_page(config)

    @ui.page("/runs")
    def _runs() -> None:
        runs_page(config)

    @ui.page("/usarsim")
    def _usarsim(run: str | None = None) -> None:
        from masc.ui.pages.usarsim import page as usarsim_page

        usarsim_page(config, run)

    @ui.page("/toolbox/{name}")
    def _toolbox(name: str, run: str | None = None) -> None:
        tb = config.toolboxes.get(name)
        if tb is None:
            c.header(config)
            ui.label(f"no toolbox named {name!r} (installed: {', '.join(config.toolboxes) or 'none'})").classes(
                "text-negative"
            )
            return
        page_builder(name)(config, tb, run)


def _refuse_long(path: str) -> None:
    """414 for a path longer than any file the server could hold (the file system would refuse it too)."""
    if len(path) > MAX_PATH_CHARS:
        raise HTTPException(status_code=414, detail=f"path longer than {MAX_PATH_CHARS} characters")


def serve(config: UiConfig, host: str = "127.0.0.1", port: int = 8080, show: bool = False) -> None:
    """Run the server until interrupted."""
    register(config)
    ui.run(
        host=host,
        port=port,
        title="MASC",
        reload=False,
        show=show,
        show_welcome_message=False,
        favicon="\u2708",
        uvicorn_logging_level="warning",
    )


# ----------------------------------------------------------------------------------------------------- pages


def home_page(config: UiConfig) -> None:
    c.header(config)
    c.page_title(
        "MASC: cooperative teams of UAVs",
        "Choose a toolbox: load or edit its scenario, run it, and look at the results.",
    )
    if not config.toolboxes:
        ui.label("No toolboxes are installed.").classes("text-grey-7")
    with ui.grid(columns=3).classes("w-full gap-4"):
        for name, tb in config.toolboxes.items():
            with (
                ui.card()
                .classes("cursor-pointer hover:shadow-lg")
                .on("click", lambda n=name: ui.navigate.to(f"/toolbox/{n}"))
                .mark(f"card:{name}")
            ):
                ui.label(tb.title).classes("text-lg font-bold text-primary")
                ui.label(f"masc {name} run  |  default scenario {tb.default_scenario}").classes("text-xs font-mono")
                doc = (tb.scenario_model.__doc__ or "").strip().splitlines()
                if doc:
                    ui.label(doc[0]).classes("text-sm text-grey-8")
    runs = list_runs(config.runs_root)
    with ui.row().classes("items-center mt-6 gap-3"):
        ui.label("Recent runs").classes("text-lg font-bold text-primary")
        ui.link(f"all {len(runs)} run folders under {config.runs_root}", "/runs").classes("text-sm")
    with ui.column().classes("gap-1").mark("recent-runs"):
        for r in runs[:8]:
            run_tb = config.toolboxes.get(r.toolbox)
            text = f"{r.relative}  ({run_tb.title if run_tb else r.toolbox}, {r.created_utc.replace('T', ' ')})"
            if run_tb is not None:
                ui.link(text, f"/toolbox/{r.toolbox}?run={urllib.parse.quote(r.relative)}").classes("text-sm")
            else:
                ui.label(text).classes("text-sm text-grey-7")
        if not runs:
            ui.label("none yet").classes("text-sm text-grey-7")


def runs_page(config: UiConfig) -> None:
    c.header(config, "runs")
    c.page_title("Runs", f"Run folders under {config.runs_root}, newest first; open one in its toolbox's page.")
    runs = list_runs(config.runs_root)
    if not runs:
        ui.label("No run folders yet: run a scenario from a toolbox page (or `masc <toolbox> run --out ...`).").classes(
            "text-grey-7"
        ).mark("no-runs")
        return
    rows = []
    for r in runs:
        tb = config.toolboxes.get(r.toolbox)
        keys = tb.summary_keys if tb and tb.summary_keys else tuple(r.metrics)[:4]
        rows.append(
            {
                "run": r.relative,
                "toolbox": tb.title if tb else r.toolbox,
                "created": r.created_utc.replace("T", " ").replace("+00:00", " UTC"),
                "seed": r.seed,
                "metrics": "; ".join(f"{k} = {c.format_value(r.metrics[k])}" for k in keys if k in r.metrics),
                "open": _open_url(r.toolbox, r.relative, tb is not None),
            }
        )
    columns: list[dict[str, Any]] = [
        {"name": "run", "label": "run folder", "field": "run", "align": "left", "sortable": True},
        {"name": "toolbox", "label": "toolbox", "field": "toolbox", "align": "left", "sortable": True},
        {"name": "created", "label": "created", "field": "created", "align": "left", "sortable": True},
        {"name": "seed", "label": "seed", "field": "seed", "align": "right"},
        {
            "name": "metrics",
            "label": "key metrics",
            "field": "metrics",
            "align": "left",
            "style": "white-space: normal",
            "classes": "text-xs",
        },
        {"name": "open", "label": "", "field": "open", "align": "center"},
    ]
    table = (
        ui.table(columns=columns, rows=rows, row_key="run", pagination=25)
        .classes("w-full")
        .props("dense bordered")
        .mark("runs-table")
    )
    table.add_slot(
        "body-cell-open",
        """
        <q-td :props="props">
          <q-btn v-if="props.value" :href="props.value" label="Open" dense flat no-caps color="primary"
                 icon="open_in_new" />
        </q-td>""",
    )


def _open_url(toolbox: str, relative: str, installed: bool) -> str:
    """Where the Runs page opens a run folder: its toolbox's page, the USARSim page, or nowhere."""
    if toolbox == "usarsim":
        return f"/usarsim?run={urllib.parse.quote(relative)}"
    return f"/toolbox/{toolbox}?run={urllib.parse.quote(relative)}" if installed else ""


def generic_page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    """Any toolbox: scenario (default, shipped, upload) + schema form, Run with progress, results from the folder."""
    from masc.ui.pages.standard import standard_page

    standard_page(config, tb, run)


def default_config(runs_root: str | Path = "runs") -> UiConfig:
    return UiConfig(runs_root=Path(runs_root))
