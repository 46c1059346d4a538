"""Distributed target search: the seed's example (2 km square, 3 UAVs from a corner, 5 static targets).

PYTHONPATH=src python examples/search_basic.py
"""

from __future__ import annotations

from typing import Any

from masc.scenario.search import SearchScenario
from masc.search.runner import simulate


def run(
    uavs: int = 3, seed: int = 0, planner: str = "sweep", fusion: str = "increments", duration_s: float = 1800.0
) -> dict[str, Any]:
    """Run one search and return its metrics (``t_all_found_s``, ``found``, ``bytes_per_uav_per_s``, ...)."""
    sc = SearchScenario(
        seed=seed, uavs={"count": uavs}, planning={"planner": planner, "fusion": fusion}, duration_s=duration_s
    )
    return simulate(sc).metrics


if __name__ == "__main__":
    m = run()
    t = m["t_all_found_s"]
    print(f"{m['found']}/{m['targets']} targets found" + (f", all by {t / 60:.1f} min" if t is not None else ""))
    print(
        f"false declarations {m['false_declarations']}, {m['bytes_per_uav_per_s']:.0f} bytes per UAV per s, "
        f"min separation {m['min_separation_m']:.0f} m, limit violations {m['limit_violations']}"
    )
