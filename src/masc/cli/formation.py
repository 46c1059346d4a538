"""Extra ``masc formation`` commands: ``import`` of the seed's Matlab parameter files."""

from __future__ import annotations

from pathlib import Path

import typer

from masc.cli.common import check_file_output, console, fail
from masc.core.errors import MascError
from masc.core.io import atomic_write_text
from masc.scenario.base import dump_yaml

IMPORT_HEADER = "# imported by `masc formation import`"


def register(app: typer.Typer) -> None:
    @app.command("import")
    def import_(
        uavinit: Path = typer.Argument(..., help="UAVinit.m (parameters, initial states and commands)"),
        parametersetting: Path = typer.Argument(..., help="parametersetting.m (formation shape, disturbance)"),
        flightpath: Path = typer.Argument(..., help="flightpath.m (leader's yaw command)"),
        out: Path = typer.Option(Path("scenario.yaml"), "--out", "-o", help="Scenario YAML to write"),
        force: bool = typer.Option(False, "--force", help="Replace --out even if it is not an earlier import"),
    ) -> None:
        """Convert the seed's Matlab files into a formation scenario YAML."""
        from masc.scenario.legacy_matlab import import_matlab

        check_file_output(out, force, IMPORT_HEADER)
        try:
            scenario = import_matlab(uavinit, parametersetting, flightpath)
        except MascError as err:
            fail(err)
        names = ", ".join(p.name for p in (uavinit, parametersetting, flightpath))
        header = f"{IMPORT_HEADER} from {names}\n"
        try:
            atomic_write_text(out, header + dump_yaml(scenario))
        except OSError as err:
            fail(f"{out}: cannot write ({err.strerror})")
        console.print(f"wrote {out}")
