"""NiceGUI main file of the page-logic tests: the app with the toy toolbox, runs root from MASC_UI_TEST_RUNS."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from nicegui import ui

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.modules.pop("ui_toy_toolbox", None)  # the simulation drops masc from sys.modules after each test: re-import

import ui_toy_toolbox  # noqa: E402

from masc.sim.registry import discover  # noqa: E402
from masc.ui.app import register  # noqa: E402
from masc.ui.context import UiConfig  # noqa: E402

register(
    UiConfig(
        runs_root=Path(os.environ["MASC_UI_TEST_RUNS"]),
        toolboxes={**discover(), "toy": ui_toy_toolbox.TOOLBOX},
        max_upload_bytes=4000,
    )
)
ui.run(reload=False, show=False)
