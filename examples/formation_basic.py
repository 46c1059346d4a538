"""Formation control example: run the seed's scenario (optionally shortened) and print the key metrics.

PYTHONPATH=src python examples/formation_basic.py
"""

from __future__ import annotations

from typing import Any

from masc.formation.runner import simulate
from masc.formation.toolbox import TOOLBOX, shorten
from masc.scenario.formation import FormationScenario


def run(short: bool = True, model: str = "sbiii", seed: int = 0, **fields: Any) -> dict[str, Any]:
    """Simulate the default scenario (``short``: the 400 s variant) with ``fields`` overridden; return metrics."""
    scenario = TOOLBOX.load_default()
    assert isinstance(scenario, FormationScenario)
    if short:
        scenario = shorten(scenario)
    scenario = FormationScenario.model_validate({**scenario.model_dump(), "model": model, "seed": seed, **fields})
    return simulate(scenario).metrics


if __name__ == "__main__":
    m = run(short=False)
    print(f"RMS error straight {m['rms_error_m']['straight']:.2f} m, turn {m['rms_error_m']['turn']:.2f} m")
    print(f"convergence times (s): {m['convergence_time_s']}")
    print(
        f"min separation {m['min_separation_m']:.1f} m, limit violations {m['limit_violations']}, "
        f"{m['realtime_factor']:.0f}x real time"
    )
