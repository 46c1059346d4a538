"""The shipped sweep specs load, expand as their comments say, and the formation one runs."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from masc.sweeps.engine import run_sweep
from masc.sweeps.executors import LocalPool
from masc.sweeps.spec import load_sweep, sweep_from_spec

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "sweeps"


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.name)
def test_every_shipped_spec_loads(path: Path) -> None:
    sweep = load_sweep(path)
    runs = {"formation-gusts.yaml": 96, "search-detection.yaml": 60}[path.name]
    assert len(sweep.tasks()) == runs
    assert all(t.seed >= 100 for t in sweep.tasks()), "examples report on seeds 100 and up"


def test_the_formation_example_runs_and_loss_costs_separation(tmp_path: Path) -> None:
    sweep = load_sweep(EXAMPLES / "formation-gusts.yaml")
    spec = sweep.spec.model_copy(update={"seeds": [100, 101]})
    small = sweep_from_spec(spec, sweep.source, EXAMPLES)
    pool = LocalPool(2)
    try:
        outcome = run_sweep(small, tmp_path / "out", pool)
    finally:
        pool.close()
    assert (outcome.done, outcome.failed) == (24, 0)
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out" / "summary.csv").read_text(encoding="utf-8"))))
    sep = {
        r["value"]: float(r["mean"])
        for r in rows
        if r["parameter"] == "comms.loss_prob" and r["metric"] == "min_separation_m"
    }
    assert sep["0.0"] > sep["0.6"], "losing more messages brings the UAVs closer"
