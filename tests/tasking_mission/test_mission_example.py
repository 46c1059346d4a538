"""The example script runs headless and reports the mission figures."""

from __future__ import annotations

import importlib.util
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "tasking_mission_demo.py"


def test_example_runs(tmp_path: Path) -> None:
    spec = importlib.util.spec_from_file_location("tasking_mission_demo", EXAMPLE)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = mod.run(out=tmp_path, n_uav=8, n_req=10, seed=0, loss=0.2)
    for name in ("shipped", "random"):
        m = out[name]
        assert 0 < m["requests_serviced"] <= m["requests_total"]
        assert m["conflicts"] == 0
        assert (tmp_path / name / "map.png").exists()
    assert out["random"]["requests_total"] == 10 and out["random"]["components"] == 1
