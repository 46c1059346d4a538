"""Formation page, after the seed's LF_GUI2: three parameter files, the Kf and Kv tables, the parameter table.

Workflow of the seed: choose ``flightpath.m``, ``parametersetting.m`` and ``UAVinit.m`` (or a YAML scenario);
the Kf and Kv tables and the parameter table (the seed's 21 parameters) are filled; edit values; "Load values"
checks them with the scenario model; "Run" simulates (``masc.sim.registry.execute``) and the trajectory, error,
separation and command plots, the metrics and the animation are read from the run folder. The Matlab files are
read by the formation toolbox's importer (``masc.scenario.legacy_matlab.import_matlab``), as
``masc formation import`` does.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from nicegui import events, ui

from masc.core.errors import MascError
from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui import forms
from masc.ui.context import UiConfig
from masc.ui.pages.standard import PageParts, standard_page

MATLAB_FILES = ("flightpath.m", "parametersetting.m", "UAVinit.m")
"""In the order of the seed's three "Select File" buttons."""

# (seed name, field key, unit, meaning); structured entries are edited in their own tables
SEED_PARAMETERS: tuple[tuple[str, str, str, str], ...] = (
    ("NumUAV", "num_uav", "", "Number of UAVs"),
    ("T", "duration_s", "s", "Simulation time"),
    ("Ts", "formation_start_s", "s", "Start time of formation control"),
    ("loopnum", "loopnum", "", "Iteration times (vehicle-model sub-steps per control step)"),
    ("LeaderID", "leader_id", "", "Leader's identity number"),
    ("amax", "envelope.a_max_m_s2", "m/s^2", "Maximum acceleration"),
    ("dpsimax", "envelope.turn_rate_max_deg_s", "deg/s", "Maximum yaw rate"),
    ("vmax", "envelope.v_max_m_s", "m/s", "Maximum velocity"),
    ("vmin", "envelope.v_min_m_s", "m/s", "Minimum velocity"),
    ("spacing", "spacing_m", "m", "Spacing between UAVs"),
    ("Kf", "kf", "1/s", "Outer-loop formation control gain (table Kf)"),
    ("Kv", "kv", "1/s", "Inner-loop formation control gain (table Kv)"),
    ("epsa", "eps_a_m2", "m^2", "Small scalar used in collision avoidance"),
    ("rhoa", "rho_a_m", "m", "Parameter used in collision avoidance"),
    ("Ra", "r_a_m", "m", "Collision detection distance"),
    ("Rc", "comms.range_m", "m", "Maximum communication distance"),
    ("formation shape", "shapes", "", "Shape schedule (parametersetting.m)"),
    ("disturbance", "wind", "m/s", "Wind disturbance (parametersetting.m)"),
    ("initial states", "uavs", "", "Initial state of each UAV (UAVinit.m)"),
    ("initial commands", "uavs", "", "Initial command of each UAV (UAVinit.m)"),
    ("flight path", "leader_yaw", "deg", "Leader's yaw command schedule (flightpath.m)"),
)

PLOTS = {
    "trajectories.png": "Trajectories (East/North) with the leader's path",
    "formation_error.png": "Formation error against time, with the shape switches",
    "separation.png": "Separation against time, against Ra",
    "commands.png": "Commands against their limits",
}


def _fmt(v: Any) -> str:
    return c.format_value(float(v)) if isinstance(v, int | float) and not isinstance(v, bool) else str(v)


def summary(name: str, values: dict[str, Any]) -> str:
    """One-line text of a structured seed parameter (shown in the parameter table)."""
    try:
        if name == "formation shape":
            return "; ".join(
                f"{s.get('name') or 'shape'} from {_fmt(s.get('start_s', 0))} s" for s in values.get("shapes", [])
            )
        if name == "disturbance":
            w = values.get("wind", {})
            steady = ", ".join(_fmt(x) for x in w.get("steady_m_s", []))
            segs = "; ".join(
                f"({', '.join(_fmt(x) for x in s.get('velocity_m_s', []))}) m/s "
                f"{_fmt(s.get('start_s'))}-{_fmt(s.get('end_s'))} s"
                for s in w.get("segments", [])
            )
            gust = w.get("gusts", {}).get("sigma_m_s", 0)
            return (
                f"steady ({steady}) m/s" + (f"; {segs}" if segs else "") + (f"; gusts {_fmt(gust)} m/s" if gust else "")
            )
        if name == "initial states":
            return "; ".join(
                f"UAV{i + 1} ({_fmt(u['state'].get('x_m'))}, {_fmt(u['state'].get('y_m'))}) m, "
                f"{_fmt(u['state'].get('v_m_s'))} m/s"
                for i, u in enumerate(values.get("uavs", []))
            )
        if name == "initial commands":
            return "; ".join(
                f"UAV{i + 1} {_fmt(u['command'].get('airspeed_m_s'))} m/s, "
                f"{_fmt(u['command'].get('altitude_m'))} m, {_fmt(u['command'].get('yaw_deg'))} deg"
                for i, u in enumerate(values.get("uavs", []))
            )
        if name == "flight path":
            return "; ".join(
                f"{_fmt(s.get('yaw_deg'))} deg + {_fmt(s.get('rate_deg_s'))} deg/s from {_fmt(s.get('start_s'))} s"
                for s in values.get("leader_yaw", [])
            )
    except (AttributeError, KeyError, TypeError):
        return "(see the tables below)"
    return ""


class ParamCell:
    """One editable value of the parameter table, standing in for the field's input in the editor."""

    def __init__(self, table: ParamTable, key: str):
        self.table = table
        self.key = key

    @property
    def value(self) -> Any:
        return self.table.values.get(self.key)


class ParamTable:
    """The seed's parameter table: scalar values editable; structured ones summarised (edited below)."""

    def __init__(self, fields: dict[str, forms.FieldSpec], values: dict[str, Any]):
        self.values: dict[str, Any] = {}
        rows = []
        for i, (seed, key, unit, meaning) in enumerate(SEED_PARAMETERS, start=1):
            spec = fields.get(key)
            scalar = spec is not None and spec.kind in forms.SCALAR_KINDS
            if scalar and spec is not None:
                v = forms.display_value(spec, forms.get_path(values, spec.path))
                self.values[key] = v
                shown: Any = v
            elif key in {"kf", "kv"}:
                shown = f"see table {seed}"
            else:
                shown = summary(seed, values)
            rows.append(
                {
                    "n": i,
                    "seed": seed,
                    "value": shown,
                    "unit": unit,
                    "meaning": meaning,
                    "field": key,
                    "editable": scalar,
                }
            )
        self.rows = rows
        self.grid = (
            ui.aggrid(
                {
                    "columnDefs": [
                        {"field": "n", "headerName": "#", "width": 55, "flex": 0},
                        {"field": "seed", "headerName": "parameter", "width": 130, "flex": 0},
                        {
                            "field": "value",
                            "headerName": "value",
                            "flex": 1,
                            "minWidth": 120,
                            ":editable": "params => params.data.editable",
                            "cellDataType": False,
                            "cellClassRules": {
                                "bg-blue-50": "data.editable",
                                "text-grey-8 text-xs leading-4 py-1": "!data.editable",
                            },
                            "tooltipField": "value",
                        },
                        {"field": "unit", "headerName": "unit", "width": 80, "flex": 0},
                        {
                            "field": "meaning",
                            "headerName": "meaning",
                            "flex": 2,
                            "minWidth": 160,
                            "tooltipField": "meaning",
                        },
                    ],
                    "rowData": rows,
                    "domLayout": "autoHeight",
                    "singleClickEdit": True,
                    "stopEditingWhenCellsLoseFocus": True,
                    "defaultColDef": {"resizable": True},
                }
            )
            .classes("w-full")
            .style("height: auto")
            .mark("param-table")
        )
        self.rows = self.grid.options["rowData"]  # the grid's own list (the element may copy its options)
        self.grid.on("cellValueChanged", self._changed)

    def _changed(self, e: events.GenericEventArguments) -> None:
        data = e.args.get("data") if isinstance(e.args, dict) else None
        if isinstance(data, dict) and data.get("editable"):
            self.set(str(data.get("field")), data.get("value"))

    def set(self, key: str, value: Any) -> None:
        """Set a value (as the user types it); the table shows it."""
        self.values[key] = value
        for r in self.rows:
            if r["field"] == key and r["editable"]:
                r["value"] = value
        self.grid.update()


class FormationEditor(c.ScenarioEditor):
    """The scenario editor laid out like LF_GUI2: Kf and Kv tables, the parameter table, then the rest."""

    def render_form(self) -> None:
        if self.form_box is None:
            return
        self.form_box.clear()
        self.inputs = {}
        by_key = {f.key: f for f in self.fields}
        with self.form_box:
            with ui.row().classes("w-full gap-6"):
                for key, title in (("kf", "Kf"), ("kv", "Kv")):
                    spec = by_key.get(key)
                    if spec is not None and spec.kind == "matrix":
                        self.inputs[key] = c.field_input(
                            spec,
                            forms.display_value(spec, forms.get_path(self.values, spec.path)),
                            label=f"Table {title}",
                        )
            ui.label("Parameter table (the seed's 21 parameters; blue cells are editable)").classes(
                "font-bold text-sm mt-2"
            )
            self.param_table = ParamTable(by_key, self.values)
            for key in self.param_table.values:
                self.inputs[key] = ParamCell(self.param_table, key)
            rest = [f for f in self.fields if f.key not in self.inputs]
            self._grouped_expansion("Initial states and commands, shapes, wind, flight path and model options", rest)


def _importer() -> Callable[..., Any] | None:
    try:
        return importlib.import_module("masc.scenario.legacy_matlab").import_matlab  # type: ignore[no-any-return]
    except (ImportError, AttributeError):
        return None


def page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    editor = FormationEditor(config, tb)
    chosen: dict[str, Path] = {}
    labels: dict[str, ui.label] = {}

    def matlab_card(parts: PageParts) -> None:
        with ui.card().classes("w-full"):
            ui.label("Parameter files").classes("text-lg font-bold")
            ui.label(
                "Select the seed's three Matlab files (or upload a YAML scenario below); the tables are "
                "filled when the three are chosen."
            ).classes("text-xs text-grey-7")
            for name in MATLAB_FILES:
                with ui.row().classes("items-center gap-2 w-full"):
                    c.upload_button(
                        f"Select {name}",
                        ".m",
                        config.max_upload_bytes,
                        lambda e, n=name: _chosen(e, n),
                        lambda: editor.show_errors([f"the file is larger than {config.max_upload_bytes} bytes"]),
                        f"upload-{name}",
                    )
                    labels[name] = (
                        ui.label("not chosen").classes("text-xs font-mono text-grey-7").mark(f"chosen-{name}")
                    )

    async def _chosen(e: events.UploadEventArguments, name: str) -> None:
        if isinstance(e.sender, ui.upload):
            e.sender.reset()
        try:
            path = await c.save_upload(config, e.file, config.max_upload_bytes)
        except MascError as err:
            editor.show_errors(c.problems_text(err))
            return
        chosen[name] = path
        labels[name].set_text(c.safe_file_name(e.file.name))
        if len(chosen) == len(MATLAB_FILES):
            import_files()

    def import_files() -> None:
        importer = _importer()
        if importer is None:
            editor.show_errors(
                [
                    "reading Matlab files needs the formation toolbox's importer "
                    "(masc.scenario.legacy_matlab), which is not installed"
                ]
            )
            return
        names = {str(p): p.name for p in chosen.values()}
        try:
            scenario = importer(chosen["UAVinit.m"], chosen["parametersetting.m"], chosen["flightpath.m"])
        except MascError as err:
            editor.show_errors(c.problems_text(err, names))
            return
        editor.set_scenario(scenario, " + ".join(p.name for p in chosen.values()))

    def load_values_card(parts: PageParts) -> None:
        with ui.row().classes("w-full items-center gap-3"):
            ui.button("Load values", icon="fact_check", on_click=lambda: load_values(parts)).props(
                "unelevated no-caps color=secondary"
            ).mark("load-values")
            status = ui.label("").classes("text-sm").mark("load-status")
            parts.extra["load_status"] = status

    def load_values(parts: PageParts) -> None:
        status = parts.extra["load_status"]
        assert isinstance(status, ui.label)
        scenario = editor.scenario()
        if scenario is None:
            status.set_text("the values have errors: see the messages above")
            status.classes(replace="text-sm text-negative")
            return
        editor.set_scenario(scenario, editor.source)
        status.set_text("values loaded and checked: ready to run")
        status.classes(replace="text-sm text-positive")

    standard_page(
        config,
        tb,
        run,
        editor=editor,
        left_top=matlab_card,
        left_bottom=load_values_card,
        plot_titles=PLOTS,
        gif_titles={"formation.gif": "Formation flight", "animation.gif": "Formation flight"},
        subtitle="As the seed's LF_GUI2: select the three parameter files (or a YAML scenario), check the "
        "Kf, Kv and parameter tables, edit values, Load values, Run.",
    )
