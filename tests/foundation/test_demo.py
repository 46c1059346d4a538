"""`masc demo --quick` runs every discovered toolbox and writes a complete run folder for each."""

from __future__ import annotations

import json
from pathlib import Path

from conftest import MascCli
from masc.sim.registry import discover


def test_demo_quick_writes_a_run_folder_per_toolbox(masc_cli: MascCli, tmp_path: Path) -> None:
    r = masc_cli("demo", "--quick", "--no-animate", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    (root,) = list(tmp_path.glob("demo-*"))
    names = set(discover())
    assert names, "no toolbox discovered"
    assert {p.name for p in root.iterdir()} == names
    for name in names:
        run = root / name
        metrics = json.loads((run / "metrics.json").read_text())
        meta = json.loads((run / "meta.json").read_text())
        assert meta["toolbox"] == name
        assert metrics, f"{name}: empty metrics"
        assert (run / "scenario.yaml").is_file()
        assert list(run.glob("*.png")), f"{name}: no plot written"
        assert name in r.stdout or discover()[name].title in r.stdout.replace("\n", " ")
    assert not list(tmp_path.glob(".*")), "staging folders left behind"
