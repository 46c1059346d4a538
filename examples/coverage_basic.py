"""Distributed air-net coverage: run the seed's example (or a variant) and print its figures.

PYTHONPATH=src python examples/coverage_basic.py
"""

from __future__ import annotations

from typing import Any

from masc.coverage.runner import simulate
from masc.coverage.toolbox import TOOLBOX
from masc.scenario.coverage import CoverageScenario


def run(**defaults: Any) -> dict[str, Any]:
    """Simulate the default coverage scenario with fields overridden by ``defaults``; returns its metrics.

    Example: ``run(horizon_s=120, n_uavs=5)`` or ``run(mode="matlab", ...)``.
    """
    base = TOOLBOX.load_default()
    assert isinstance(base, CoverageScenario)
    scenario = CoverageScenario.model_validate({**base.model_dump(), **defaults})
    metrics = simulate(scenario).metrics
    metrics.pop("coverage_vs_time")
    return metrics


if __name__ == "__main__":
    for key, value in run(horizon_s=300.0).items():
        print(f"{key:24s} {value}")
