"""The telemetry example: an outside session hears every agent's reports of a run over zenoh."""

from __future__ import annotations

import importlib.util
import multiprocessing as mp
from pathlib import Path

import pytest

pytest.importorskip("zenoh")

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "zenoh_telemetry.py"


def test_the_telemetry_example_hears_every_agent() -> None:
    spec = importlib.util.spec_from_file_location("zenoh_telemetry_example", EXAMPLE)
    assert spec is not None and spec.loader is not None
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    heard = example.run(n_uavs=3, horizon_s=20.0)
    assert heard["steps"] == 20
    assert sorted(heard["samples"]) == [0, 1, 2]
    # an agent publishes once per step; the subscription may miss the first steps while it reaches the agents
    assert all(1 <= count <= 20 for count in heard["samples"].values())
    assert all(0 <= k <= 19 for k in heard["last_step"].values()) and max(heard["last_step"].values()) >= 10
    assert mp.active_children() == []
