"""SIGTERM or SIGINT to `masc coverage run --transport zenoh`: the run stops, writes nothing, leaves no process."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("zenoh")
psutil = pytest.importorskip("psutil")

SRC = Path(__file__).resolve().parents[2] / "src"

SCENARIO = """\
kind: coverage
mode: matlab
area_m: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
n_uavs: 3
start: {centre_m: [0, 0], width_m: 0.5, heading: north}
speed_m_s: 0.1
coverage_radius_m: 0.6
comms:
  range_m: 1.0
link_margin_m: 0.0
horizon_s: 2000
dt_s: 1.0
grid_cell_m: 0.05
runtime: {transport: zenoh}
"""


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_an_interrupted_run_ends_every_agent_process(tmp_path: Path, signum: int) -> None:
    scenario = tmp_path / "coverage.yaml"
    scenario.write_text(SCENARIO, encoding="utf-8")
    out = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    proc = subprocess.Popen(
        [sys.executable, "-m", "masc", "coverage", "run", str(scenario), "--out", str(out)],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        parent = psutil.Process(proc.pid)
        agents: list[psutil.Process] = []
        deadline = time.monotonic() + 120.0
        while len(agents) < 3 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            agents = [c for c in parent.children(recursive=True) if "spawn_main" in " ".join(c.cmdline())]
        assert len(agents) == 3, "the agent processes did not start"
        time.sleep(1.0)  # into the loop
        proc.send_signal(signum)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate(timeout=10)
    assert proc.returncode == 128 + signum, err
    assert "interrupted: nothing written" in err and "Traceback" not in err
    assert not out.exists()
    gone, alive = psutil.wait_procs(agents, timeout=10)
    assert alive == []
