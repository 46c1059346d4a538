"""Counting safety in every run: separation, losses of separation and time outside the geofence.

The monitor sees the true positions after every step (a runner's record hook feeds it), independently of
what any agent believed. Its figures go into every toolbox's metrics with the same names:

* ``min_separation_m``: the smallest 3-D distance between two live UAVs over the run;
* ``separation_violations``: pair-steps closer than the safety radius Ra;
* ``geofence_violation_s``: UAV-seconds outside the allowed set (out of the area or in a no-fly zone), counted
  as UAV-steps in ``limit_violations``;
* ``safety_interventions``: the fraction of agent-steps in which the safety layer changed the planner's
  command, and ``safety_band_fraction`` the fraction flown on the altitude-band fallback.

Both violation counts are part of ``limit_violations``, with the vehicle-envelope count, which stays on its own
as ``envelope_violations`` (:func:`add_to_metrics`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.runtime.geofence import Geofence
from masc.runtime.safety import GuardedAgent

MAX_EVENTS = 2000  # losses of separation kept for the plots
SAFETY_METRIC_KEYS = frozenset(
    {
        "min_separation_m",
        "separation_violations",
        "geofence_violation_s",
        "safety_interventions",
        "safety_band_fraction",
        "envelope_violations",
        "limit_violations",
    }
)
"""The keys :func:`add_to_metrics` puts into every run's metrics."""


@dataclass
class SafetyMonitor:
    """Accumulates the safety figures of one run; ``radius_m`` is Ra, ``fence`` the geofence (or None)."""

    radius_m: float
    fence: Geofence | None = None
    min_separation_m: float = float("inf")
    separation_violations: int = 0
    geofence_violation_s: float = 0.0
    geofence_violations: int = 0  # UAV-steps outside the allowed set
    events: list[tuple[float, float, float]] = field(default_factory=list)  # (t, x, y) midpoints of losses
    _last_t: float | None = None

    def record(self, t: float, positions: np.ndarray, alive: np.ndarray | None = None) -> None:
        """True positions (n, 2 or 3) at time ``t``; ``alive`` masks the UAVs still flying a mission."""
        p = np.asarray(positions, dtype=float)
        if alive is not None:
            p = p[np.asarray(alive, dtype=bool)]
        dt = 0.0 if self._last_t is None else t - self._last_t
        self._last_t = t
        n = p.shape[0]
        if n > 1:
            i, j = np.triu_indices(n, 1)
            d = np.linalg.norm(p[i] - p[j], axis=1)
            self.min_separation_m = min(self.min_separation_m, float(d.min()))
            close = d < self.radius_m
            if close.any():
                self.separation_violations += int(close.sum())
                for a, b in zip(i[close], j[close], strict=True):
                    if len(self.events) < MAX_EVENTS:
                        mid = 0.5 * (p[a, :2] + p[b, :2])
                        self.events.append((t, float(mid[0]), float(mid[1])))
        if self.fence is not None and n and dt > 0:
            out = int(self.fence.outside(p[:, 0], p[:, 1]).sum())
            self.geofence_violations += out
            self.geofence_violation_s += out * dt

    def metrics(self, agents: Sequence[Any] = ()) -> dict[str, Any]:
        guards = [a.guard.stats for a in agents if isinstance(a, GuardedAgent)]
        steps = sum(g.steps for g in guards)
        return {
            "min_separation_m": self.min_separation_m if np.isfinite(self.min_separation_m) else None,
            "separation_violations": self.separation_violations,
            "geofence_violation_s": round(self.geofence_violation_s, 3),
            "safety_interventions": sum(g.interventions for g in guards) / steps if steps else 0.0,
            "safety_band_fraction": sum(g.band_steps for g in guards) / steps if steps else 0.0,
        }


def add_to_metrics(metrics: dict[str, Any], monitor: SafetyMonitor, agents: Sequence[Any] = ()) -> None:
    """Put the safety figures into a run's metrics; both violation counts join ``limit_violations``."""
    metrics.update(monitor.metrics(agents))
    envelope = int(metrics.get("limit_violations", 0))
    metrics["envelope_violations"] = envelope
    metrics["limit_violations"] = envelope + monitor.separation_violations + monitor.geofence_violations
