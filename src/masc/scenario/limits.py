"""The limits every scenario is checked against at validation (stated here, documented in docs/limits.md).

Two kinds:

* **Numbers.** Every number of every scenario is finite (no NaN, no infinity) unless its field allows an
  infinite value (then it means "unlimited", e.g. a link range), and its magnitude is at most
  :data:`MAX_ABS` unless the field states a narrower range (``masc schema KIND`` shows each field's bounds).
* **Sizes.** Before a run the work and memory a scenario asks for are estimated from its fields (grid cells,
  simulation steps, agent-task pairs); a scenario over a limit is refused with the field and the limit named.
  The limits are far above the shipped scenarios (x100 or more) and keep a run within minutes to about an
  hour and within about 2 GiB of memory on one core.
"""

from __future__ import annotations

import math

MAX_ABS = 1e9
"""Largest magnitude of any number in a scenario (m, s, m/s, rewards, gains)."""

MAX_GRID_CELLS = 1_000_000
"""Cells of a probability (search) or coverage grid: the bounding box of the area over the cell size squared."""

MAX_SEARCH_CELL_UAVS = 5_000_000
"""Search: grid cells x UAVs (every UAV keeps its own belief maps)."""

MAX_SEARCH_STEPS = 1_000_000
"""Search: control steps x vehicle sub-steps (duration_s / dt_s x vehicle_substeps)."""

MAX_CAMERA_TICKS = 10_000_000
"""Search: camera clock ticks (duration_s / sensing.sensor_period_s)."""

MAX_COVERAGE_STEPS = 200_000
"""Coverage: control steps (horizon_s / dt_s)."""

MAX_COVERAGE_WORK = 1_000_000_000
"""Coverage: grid cells x control steps (the coverage map is evaluated on the grid as the UAVs move)."""

MAX_FORMATION_STEPS = 2_000_000
"""Formation: vehicle-model steps (duration_s / control_dt_s x loopnum)."""

MAX_FORMATION_UAV_STEPS = 20_000_000
"""Formation: vehicle-model steps x UAVs (the recorded time series grow with it)."""

MAX_TASKING_AGENTS = 2_000
"""Tasking: agents (explicit, random, or added by replanning events)."""

MAX_TASKING_TASKS = 5_000
"""Tasking: tasks or requests."""

MAX_TASKING_PAIRS = 1_000_000
"""Tasking: agents x tasks (CBBA keeps several agent-task tables)."""

MAX_MISSION_HORIZON_S = 864_000.0
"""Tasking missions: the horizon (10 days); trajectories are sampled every 10 s over it."""


def steps(duration: float, step: float) -> float:
    """Number of steps of ``step`` in ``duration`` (as a float: it may be astronomically large)."""
    return math.ceil(duration / step) if duration / step < 1e18 else math.inf


def over(what: str, value: float, limit: float, fields: str) -> str:
    """The problem text for a size over its limit, naming the fields that make it."""
    shown = f"{value:.3g}" if math.isfinite(value) else "an unbounded number"
    return f"{fields}: asks for {shown} {what}, over the limit of {limit:,.0f} (see docs/limits.md)"
