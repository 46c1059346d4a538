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

    def record_track(
        self,
        t: np.ndarray,
        positions: np.ndarray,
        distances: np.ndarray | None = None,
        alive: np.ndarray | None = None,
    ) -> None:
        """A whole recorded track at once: the same figures as :meth:`record` at every row, in order.

        ``t`` (T,) times, ``positions`` (T, n, 2 or 3) the true positions; ``distances`` (T, P), when the
        runner has them already, the pair distances in ``np.triu_indices(n, 1)`` order (as :meth:`record` takes
        them); ``alive`` (T, n) masks as :meth:`record` (then the distances are computed here, per row)."""
        t = np.asarray(t, dtype=float)
        p = np.asarray(positions, dtype=float)
        if alive is not None or len(t) == 0:
            for k in range(len(t)):
                self.record(float(t[k]), p[k], None if alive is None else alive[k])
            return
        n = p.shape[1]
        if n > 1:
            i, j = np.triu_indices(n, 1)
            d = np.linalg.norm(p[:, i] - p[:, j], axis=2) if distances is None else np.asarray(distances, dtype=float)
            if d.shape != (len(t), len(i)):
                raise ValueError(f"distances must be (T, P) = ({len(t)}, {len(i)}), got {d.shape}")
            self.min_separation_m = min(self.min_separation_m, float(d.min()))
            close = d < self.radius_m
            self.separation_violations += int(close.sum())
            room = MAX_EVENTS - len(self.events)
            if room > 0:
                rows, cols = np.nonzero(close)  # row-major: step by step, pairs in order, as record() meets them
                for k, c in zip(rows[:room].tolist(), cols[:room].tolist(), strict=True):
                    mid = 0.5 * (p[k, i[c], :2] + p[k, j[c], :2])
                    self.events.append((float(t[k]), float(mid[0]), float(mid[1])))
        if self.fence is not None and n:
            # step lengths as record() takes them: 0 for the first row of a fresh monitor
            dts = np.diff(t, prepend=t[0] if self._last_t is None else self._last_t)
            out = self.fence.outside(p[..., 0].ravel(), p[..., 1].ravel()).reshape(len(t), n).sum(axis=1)
            for k in np.flatnonzero((out > 0) & (dts > 0)).tolist():
                self.geofence_violations += int(out[k])
                self.geofence_violation_s += int(out[k]) * float(dts[k])
        self._last_t = float(t[-1])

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
