"""Extra ``masc formation`` commands: ``import`` of the seed's Matlab parameter files."""

from __future__ import annotations

from pathlib import Path

import typer

from masc.cli.common import console, fail
from masc.core.errors import MascError
from masc.core.io import atomic_write_text
from masc.scenario.base import dump_yaml


def register(app: typer.Typer) -> None:
    @app.command("import")
    def import_(
        uavinit: Path = typer.Argument(..., help="UAVinit.m (parameters, initial states and commands)"),
        parametersetting: Path = typer.Argument(..., help="parametersetting.m (formation shape, disturbance)"),
        flightpath: Path = typer.Argument(..., help="flightpath.m (leader's yaw command)"),
        out: Path = typer.Option(Path("scenario.yaml"), "--out", "-o", help="Scenario YAML to write"),
    ) -> None:
        """Convert the seed's Matlab files into a formation scenario YAML."""
        from masc.scenario.legacy_matlab import import_matlab

        try:
            scenario = import_matlab(uavinit, parametersetting, flightpath)
        except MascError as err:
            fail(err)
        names = ", ".join(p.name for p in (uavinit, parametersetting, flightpath))
        header = f"# imported by `masc formation import` from {names}\n"
        atomic_write_text(out, header + dump_yaml(scenario))
        console.print(f"wrote {out}")
