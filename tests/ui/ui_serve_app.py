"""Start the UI server for the browser tests: ``python ui_serve_app.py PORT RUNS_ROOT`` (adds the toy toolbox)."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from ui_toy_toolbox import TOOLBOX as TOY  # noqa: E402

from masc.sim.registry import discover  # noqa: E402
from masc.ui.app import serve  # noqa: E402
from masc.ui.context import UiConfig  # noqa: E402

if __name__ in {"__main__", "__mp_main__"}:
    port, runs = int(sys.argv[1]), Path(sys.argv[2])
    serve(UiConfig(runs_root=runs, toolboxes={**discover(), "toy": TOY}), host="127.0.0.1", port=port)
