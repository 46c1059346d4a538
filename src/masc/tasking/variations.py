"""Minimal variations of requests that could not be serviced (seed 3.1.1: "variations to request with minimal change").

For every request left unserviced, each kind of change is searched for its smallest step that makes the
request fit into the current plan *without moving anything already planned* (so the change is feasible by
construction: the inserted schedule is a witness):

==================  ==========================================  ============================================
kind                candidates (in increasing change)           relative change
==================  ==========================================  ============================================
later_latest        ``l + D``, D in 1, 2, 5, 10, 15, 20, 30,    ``D / max(l - e, d)``
                    45, 60 min
shorter_duration    ``d f``, f = 0.9, 0.75, 0.6, 0.5, 0.33,     ``1 - f``
                    0.25
longer_interval     ``I f``, f = 1.1, 1.25, 1.5, 2, 3           ``f - 1``
fewer_uavs          ``k' = k - 1 .. 1``                         ``(k - k') / k``
uav_type            another named type, or any type (for a      0.5
                    request limited to some types)
==================  ==========================================  ============================================

The insertion test is the one of the sequential-greedy baseline (:func:`masc.tasking.baseline.plan_visits`)
on the agreed plan; the suggested variation is the alternative with the smallest relative change. With a
``verify`` callback (apply the variation, re-plan, report whether it is serviced) the suggestion is checked
by a real re-run and, if that fails, the next alternative is tried.

The reason a request failed is read off the same data: no UAV of an allowed type; fewer allowed UAVs than
``k``; fewer than ``k`` UAVs able to reach it before the latest first visit (earliest arrival
``a_i + L(p_i, q_r) / v_i``); otherwise the UAVs that could fly it are committed elsewhere at those times.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from masc.tasking.baseline import plan_visits
from masc.tasking.requests import STATION_TYPE, Expansion, ExpansionParams, Fleet, Request, TravelModel, visit_windows

SCENARIO_FIELD = {
    "latest_s": "latest_first_visit_s",
    "duration_s": "min_duration_s",
    "interval_s": "max_interval_s",
    "k": "uavs_required",
    "uav_types": "uav_types",
}
"""Request field -> the field of ``requests[]`` in the scenario file."""

LATER_S = (60.0, 120.0, 300.0, 600.0, 900.0, 1200.0, 1800.0, 2700.0, 3600.0)
SHORTER = (0.9, 0.75, 0.6, 0.5, 0.33, 0.25)
LONGER = (1.1, 1.25, 1.5, 2.0, 3.0)


@dataclass
class Variation:
    """One concrete alternative: change ``field`` of request ``request_id`` from ``old`` to ``new``."""

    request_id: int
    kind: str
    field: str
    old: Any
    new: Any
    change: float
    description: str
    verified: bool | None = None

    def apply(self, r: Request) -> Request:
        return r.with_changes(**{self.field: self.new})


@dataclass
class VariationReport:
    """Why a request failed, its alternatives (one per kind that works) and the suggested one."""

    request_id: int
    reason: str
    alternatives: list[Variation] = field(default_factory=list)
    suggested: Variation | None = None

    def to_dict(self) -> dict[str, Any]:
        def one(v: Variation) -> dict[str, Any]:
            return {**asdict(v), "scenario_field": SCENARIO_FIELD[v.field]}

        return {
            "request_id": self.request_id,
            "reason": self.reason,
            "alternatives": [one(v) for v in self.alternatives],
            "suggested": None if self.suggested is None else one(self.suggested),
        }


def _allowed(fleet: Fleet, r: Request) -> np.ndarray:
    return np.array([t != STATION_TYPE and (r.uav_types is None or t in r.uav_types) for t in fleet.types], dtype=bool)


def fits(
    r: Request,
    proxy: int,
    fleet: Fleet,
    travel: TravelModel,
    exp: Expansion,
    paths: list[list[int]],
    times: list[list[float]],
    params: ExpansionParams,
    max_depth: int,
) -> bool:
    """True when request ``r`` (at sub-task ``proxy``'s place) can be inserted into the plan as it stands."""
    visits = [(a, b, r.k, r.duration_s) for a, b in visit_windows(r, params)]
    return (
        plan_visits(visits, proxy, _allowed(fleet, r), travel, fleet, exp.duration, paths, times, max_depth) is not None
    )


def failure_reason(r: Request, proxy: int, fleet: Fleet, travel: TravelModel, params: ExpansionParams) -> str:
    """A one-line reason why ``r`` cannot be serviced (see the module docstring)."""
    allowed = _allowed(fleet, r)
    if not allowed.any():
        return f"no UAV of the allowed types {list(r.uav_types or [])}"
    if allowed.sum() < r.k:
        return f"needs {r.k} UAVs, only {int(allowed.sum())} of the allowed types"
    first_end = visit_windows(r, params)[0][1]
    rows = np.flatnonzero(allowed)
    arrival = fleet.avail[rows] + travel.at[rows, proxy] / fleet.vel[rows]
    reach = int((arrival <= first_end + 1e-9).sum())
    if reach < r.k:
        k_th = float(np.sort(arrival)[r.k - 1])
        return (
            f"only {reach} of the {r.k} UAVs needed can arrive before the latest first visit "
            f"({k_th:.0f} s > {first_end:.0f} s)"
        )
    return "the UAVs that could fly it are committed to other requests at those times"


def candidates(r: Request, types: tuple[str, ...]) -> list[Variation]:
    """Every alternative of the table, in increasing change within each kind."""
    out: list[Variation] = []
    width = max(r.latest_s - r.earliest_s, r.duration_s)
    for dt in LATER_S:
        out.append(
            Variation(
                r.id,
                "later_latest",
                "latest_s",
                r.latest_s,
                r.latest_s + dt,
                dt / width,
                f"latest first visit {r.latest_s:.0f} s -> {r.latest_s + dt:.0f} s",
            )
        )
    for f in SHORTER:
        out.append(
            Variation(
                r.id,
                "shorter_duration",
                "duration_s",
                r.duration_s,
                round(r.duration_s * f, 3),
                1 - f,
                f"visit duration {r.duration_s:.0f} s -> {r.duration_s * f:.0f} s",
            )
        )
    if r.interval_s is not None:
        for f in LONGER:
            out.append(
                Variation(
                    r.id,
                    "longer_interval",
                    "interval_s",
                    r.interval_s,
                    round(r.interval_s * f, 3),
                    f - 1,
                    f"max interval {r.interval_s:.0f} s -> {r.interval_s * f:.0f} s",
                )
            )
    for k2 in range(r.k - 1, 0, -1):
        out.append(Variation(r.id, "fewer_uavs", "k", r.k, k2, (r.k - k2) / r.k, f"UAVs required {r.k} -> {k2}"))
    if r.uav_types is not None:  # a request open to every type gains nothing from naming one
        for t in sorted(set(types) - set(r.uav_types) - {STATION_TYPE}):
            out.append(Variation(r.id, "uav_type", "uav_types", r.uav_types, (t,), 0.5, f"UAV type -> {t}"))
        out.append(Variation(r.id, "uav_type", "uav_types", r.uav_types, None, 0.5, "UAV type -> any"))
    return out


def suggest_variations(
    unserviced: list[int],
    exp: Expansion,
    fleet: Fleet,
    travel: TravelModel,
    paths: list[list[int]],
    times: list[list[float]],
    params: ExpansionParams,
    max_depth: int,
    verify: Callable[[Variation], bool] | None = None,
    max_verify: int = 3,
) -> list[VariationReport]:
    """A :class:`VariationReport` for each unserviced request (indices into ``exp.requests``)."""
    reports = []
    for ri in unserviced:
        r = exp.requests[ri]
        proxy = int(exp.groups[ri][0])
        rep = VariationReport(r.id, failure_reason(r, proxy, fleet, travel, params))
        best_per_kind: dict[str, Variation] = {}
        for cand in candidates(r, fleet.types):
            if cand.kind in best_per_kind:
                continue
            if fits(cand.apply(r), proxy, fleet, travel, exp, paths, times, params, max_depth):
                best_per_kind[cand.kind] = cand
        rep.alternatives = sorted(best_per_kind.values(), key=lambda v: (v.change, v.kind))
        tried = 0
        for alt in rep.alternatives:
            if verify is None:
                rep.suggested = alt
                break
            if tried >= max_verify:
                break
            tried += 1
            alt.verified = bool(verify(alt))
            if alt.verified:
                rep.suggested = alt
                break
        reports.append(rep)
    return reports
