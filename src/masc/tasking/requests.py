"""The seed's request model (3.1.1) turned into CBBA tasks: k UAVs, first-visit window, visit duration, revisits.

A request ``r`` asks for ``k_r`` UAVs at location ``q_r``, a first visit starting in ``[e_r, l_r]``, each
visit lasting at least ``d_r`` and, when it has a maximum interval ``I_r`` between visits, visits repeated
until the horizon ``H_r`` (persistent surveillance). It is expanded into sub-tasks ``(r, v, s)``: visit
``v = 0 .. V_r - 1``, slot ``s = 0 .. k_r - 1`` (one UAV each), all at ``q_r`` with duration ``d_r``.

Revisit chains are decoupled by time windows that make the interval constraint hold for *any* start times
inside them (no coordination between the UAVs of consecutive visits is then needed)::

    w_r   = min(l_r - e_r, rho I_r)                      (first-visit window width, rho = ``first_window_fraction``)
    a_v   = e_r + v (I_r - w_r),   b_v = a_v + w_r       (window of visit v: earliest, latest start)
    => t_v - t_{v-1} <= b_v - a_{v-1} = I_r              for all t_v in [a_v, b_v], t_{v-1} in [a_{v-1}, b_{v-1}]
    V_r   = 1 + ceil(max(0, H_r - I_r - e_r) / (I_r - w_r))   (the last start is >= H_r - I_r)

A request without ``I_r`` has one visit with window ``[e_r, l_r]``. The k slots of one visit must overlap in
time by at least ``f d_r`` (``f`` = ``overlap_fraction``), i.e. ``max_s t_s - min_s t_s <= (1 - f) d_r``; that
coupling and the all-or-nothing rule are enforced by :mod:`masc.tasking.coupled`.

Values: with the objective ``requests_first`` (lexicographic: count, then score) every sub-task carries
``(B + c_r) / (k_r sqrt(V_r))`` with ``B`` (``count_weight``) larger than any score, so a bundle prefers
completing requests to shaving fuel; with ``score`` it carries ``c_r / (k_r sqrt(V_r))``. Dividing by ``k_r``
makes a request needing three UAVs as attractive as three single-UAV requests; dividing by ``sqrt(V_r)``
rather than ``V_r`` keeps the later visits of a revisit chain (often flown by the same UAV, which stays
near the place) attractive enough to complete the chain (a choice measured on the benchmark family).

:class:`MissionScore` is the CBBA score function (the pluggable hook of :mod:`masc.tasking.scoring`) with
travel lengths from a :class:`TravelModel` (straight lines or Dubins paths, :mod:`masc.vehicles.dubins`), the
MIT rule otherwise (reward discounted from the earliest start, fuel from the start position), plus an
optional stickiness bonus ``beta`` for the sub-tasks an agent held in a previous plan (used when replanning
to minimise changes). Every term is constant per agent-task pair or decreasing in the start time, so
marginal gains still diminish and CBBA's convergence holds.

Symbols -> names: k_r ``k``, q_r ``xyz``, e_r ``earliest_s``, l_r ``latest_s``, d_r ``duration_s``, I_r
``interval_s``, H_r ``horizon_s``, c_r ``value``.

Reference: L. Whitten, H.-L. Choi, L. Johnson, J. P. How, "Decentralized task allocation with coupled
constraints in complex missions", ACC 2011 (CCBBA); Choi, Brunet & How, IEEE T-RO 2009 (CBBA).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from masc.tasking.problem import Problem
from masc.tasking.travel import travel_matrices

STATION_TYPE = "CSG"
"""Agent type of the ground station when it takes part in the consensus as a relay node (it never bids)."""


@dataclass(frozen=True)
class Request:
    """One request for service (seed 3.1.1). Times in s, positions in m, heading in rad clockwise from North."""

    id: int
    xyz: tuple[float, float, float]
    k: int = 1
    earliest_s: float = 0.0
    latest_s: float = 3600.0
    duration_s: float = 60.0
    interval_s: float | None = None
    horizon_s: float | None = None
    value: float = 100.0
    lam: float = 0.0
    uav_types: tuple[str, ...] | None = None
    heading_rad: float | None = None
    kind: str = "request"

    def __post_init__(self) -> None:
        if self.k < 1:
            raise ValueError(f"request {self.id}: k must be >= 1")
        if self.latest_s < self.earliest_s:
            raise ValueError(f"request {self.id}: latest_s < earliest_s")
        if self.interval_s is not None and self.interval_s <= 0:
            raise ValueError(f"request {self.id}: interval_s must be > 0")

    def with_changes(self, **changes: object) -> Request:
        return replace(self, **changes)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Fleet:
    """The UAVs: ids, types, start poses, speeds, fuel, availability, minimum turn radii (N each)."""

    ids: np.ndarray
    types: tuple[str, ...]
    xyz: np.ndarray
    psi: np.ndarray
    vel: np.ndarray
    fuel: np.ndarray
    avail: np.ndarray
    radius_m: np.ndarray

    @property
    def n(self) -> int:
        return len(self.ids)

    def subset(self, rows: np.ndarray | list[int]) -> Fleet:
        r = np.asarray(rows, dtype=np.int64)
        return Fleet(
            self.ids[r],
            tuple(self.types[i] for i in r),
            self.xyz[r],
            self.psi[r],
            self.vel[r],
            self.fuel[r],
            self.avail[r],
            self.radius_m[r],
        )


@dataclass(frozen=True)
class ExpansionParams:
    """How requests become sub-tasks (see the module docstring)."""

    overlap_fraction: float = 0.5
    first_window_fraction: float = 0.5
    objective: str = "requests_first"
    count_weight: float = 1000.0
    max_visits: int = 50


@dataclass
class Expansion:
    """Sub-tasks of a list of requests; arrays of length K (sub-tasks)."""

    requests: list[Request]
    req: np.ndarray
    visit: np.ndarray
    slot: np.ndarray
    xyz: np.ndarray
    psi: np.ndarray
    start: np.ndarray
    end: np.ndarray
    duration: np.ndarray
    value: np.ndarray
    lam: np.ndarray
    groups: list[np.ndarray] = field(default_factory=list)
    visit_groups: list[list[np.ndarray]] = field(default_factory=list)

    @property
    def n(self) -> int:
        return int(self.req.size)

    def key(self, j: int) -> tuple[int, int, int]:
        """Stable identity of sub-task ``j``: (request id, visit, slot)."""
        return (self.requests[int(self.req[j])].id, int(self.visit[j]), int(self.slot[j]))


def visit_windows(r: Request, params: ExpansionParams) -> list[tuple[float, float]]:
    """``[(a_v, b_v)]`` windows of the visits of request ``r`` (latest *start* times)."""
    e, l_ = r.earliest_s, r.latest_s
    if r.interval_s is None:
        return [(e, l_)]
    interval = r.interval_s
    w = min(l_ - e, params.first_window_fraction * interval)
    step = interval - w
    horizon = r.horizon_s if r.horizon_s is not None else e
    n_vis = 1 + math.ceil(max(0.0, horizon - interval - e) / step - 1e-9)
    n_vis = max(1, min(n_vis, params.max_visits))
    return [(e + v * step, e + v * step + w) for v in range(n_vis)]


def default_heading(xyz: tuple[float, float, float], centre: tuple[float, float]) -> float:
    """Pass heading of a request without one: radial from the area centre (rad, clockwise from North)."""
    dx, dy = xyz[0] - centre[0], xyz[1] - centre[1]
    return 0.0 if dx == 0 and dy == 0 else float(math.atan2(dx, dy))


def expand(requests: list[Request], params: ExpansionParams, centre: tuple[float, float] = (0.0, 0.0)) -> Expansion:
    """Sub-tasks (r, v, s) of every request, with the decoupled windows and the objective's values."""
    cols: dict[str, list[float]] = {
        k: [] for k in ("req", "visit", "slot", "x", "y", "z", "psi", "a", "b", "d", "c", "lam")
    }
    groups: list[np.ndarray] = []
    vgroups: list[list[np.ndarray]] = []
    for ri, r in enumerate(requests):
        wins = visit_windows(r, params)
        n_sub = r.k * math.sqrt(len(wins))
        psi = r.heading_rad if r.heading_rad is not None else default_heading(r.xyz, centre)
        value = (params.count_weight + r.value) / n_sub if params.objective == "requests_first" else r.value / n_sub
        first = len(cols["req"])
        vg: list[np.ndarray] = []
        for v, (a, b) in enumerate(wins):
            vfirst = len(cols["req"])
            for s in range(r.k):
                for key, val in (
                    ("req", ri),
                    ("visit", v),
                    ("slot", s),
                    ("x", r.xyz[0]),
                    ("y", r.xyz[1]),
                    ("z", r.xyz[2]),
                    ("psi", psi),
                    ("a", a),
                    ("b", b),
                    ("d", r.duration_s),
                    ("c", value),
                    ("lam", r.lam),
                ):
                    cols[key].append(float(val))
            vg.append(np.arange(vfirst, len(cols["req"])))
        groups.append(np.arange(first, len(cols["req"])))
        vgroups.append(vg)
    f = {k: np.asarray(v, float) for k, v in cols.items()}
    return Expansion(
        requests=list(requests),
        req=f["req"].astype(np.int64),
        visit=f["visit"].astype(np.int64),
        slot=f["slot"].astype(np.int64),
        xyz=np.c_[f["x"], f["y"], f["z"]].reshape(-1, 3),
        psi=f["psi"],
        start=f["a"],
        end=f["b"],
        duration=f["d"],
        value=f["c"],
        lam=f["lam"],
        groups=groups,
        visit_groups=vgroups,
    )


def compatibility(fleet: Fleet, exp: Expansion, type_compat: dict[str, list[str]] | None = None) -> np.ndarray:
    """(N, K) whether each UAV may take each sub-task: its type is allowed by the request (all if unset)."""
    out = np.zeros((fleet.n, exp.n), dtype=bool)
    for ri, r in enumerate(exp.requests):
        cols = exp.groups[ri]
        for i, ty in enumerate(fleet.types):
            ok = ty != STATION_TYPE and (r.uav_types is None or ty in r.uav_types)
            if type_compat is not None and r.kind in type_compat:
                ok = ok and ty in type_compat[r.kind]
            out[i, cols] = ok
    return out


def build_problem(
    fleet: Fleet,
    exp: Expansion,
    compat: np.ndarray,
    max_depth: int,
    start: np.ndarray | None = None,
    end: np.ndarray | None = None,
) -> Problem:
    """The CBBA :class:`Problem` of the sub-tasks (windows ``start``/``end`` default to the expansion's)."""
    return Problem(
        agent_ids=np.asarray(fleet.ids, dtype=np.int64),
        agent_types=tuple(fleet.types),
        agent_xyz=np.asarray(fleet.xyz, float).reshape(-1, 3),
        nom_vel=np.asarray(fleet.vel, float),
        avail=np.asarray(fleet.avail, float),
        fuel=np.asarray(fleet.fuel, float),
        task_ids=np.arange(1, exp.n + 1, dtype=np.int64),
        task_types=tuple(exp.requests[int(r)].kind for r in exp.req),
        task_xyz=exp.xyz,
        value=exp.value,
        start=exp.start if start is None else start,
        end=exp.end if end is None else end,
        duration=exp.duration,
        lam=exp.lam,
        compat=np.asarray(compat, bool).reshape(fleet.n, exp.n),
        max_depth=int(max_depth),
    )


class TravelModel:
    """Leg lengths (m) for each UAV: start -> sub-task ``at (N, K)`` and sub-task -> sub-task per turn radius.

    ``mode="straight"``: Euclidean 3-D distances; ``mode="dubins"``: Dubins paths with each UAV's minimum turn
    radius and start heading, sub-tasks passed at their request's heading (:func:`travel_matrices`).
    UAVs are looked up by id, so the same model serves an agent node (which holds only its own row).
    """

    def __init__(self, fleet: Fleet, exp: Expansion, mode: str = "straight") -> None:
        if mode not in ("straight", "dubins"):
            raise ValueError(f"unknown travel mode {mode!r}")
        self.mode = mode
        self.index = {int(a): i for i, a in enumerate(fleet.ids)}
        self.vel = np.asarray(fleet.vel, float)
        self.radius = np.asarray(fleet.radius_m, float)
        if mode == "straight":
            d_at = fleet.xyz[:, None, :] - exp.xyz[None, :, :]
            d_tt = exp.xyz[:, None, :] - exp.xyz[None, :, :]
            self.at = np.sqrt((d_at**2).sum(-1))
            tt = np.sqrt((d_tt**2).sum(-1))
            self._tt = {0.0: tt}
            self._key = np.zeros(fleet.n)
        else:
            self.at, self._tt = travel_matrices(
                fleet.xyz[:, :2], fleet.xyz[:, 2], fleet.psi, self.radius, exp.xyz[:, :2], exp.xyz[:, 2], exp.psi
            )
            self._key = self.radius.copy()

    def tt(self, row: int) -> np.ndarray:
        """(K, K) sub-task -> sub-task lengths for UAV ``row`` (index into the fleet)."""
        return self._tt[float(self._key[row])]

    def row(self, agent_id: int) -> int:
        return self.index[int(agent_id)]

    def path_length(self, row: int, path: list[int]) -> float:
        """Length (m) of flying ``path`` (sub-task indices) from the UAV's start."""
        if not path:
            return 0.0
        tt = self.tt(row)
        return float(self.at[row, path[0]] + sum(tt[a, b] for a, b in zip(path[:-1], path[1:], strict=True)))


class MissionScore:
    """CBBA score with the travel model's leg lengths and an optional stickiness bonus (see module docstring).

    Parameters
    ----------
    travel : leg lengths per UAV (by id)
    bonus : optional (N, K) bonus per (fleet row, sub-task), added to the bid (replanning stickiness)
    """

    name = "mission"
    diminishing = True

    def __init__(self, travel: TravelModel, bonus: np.ndarray | None = None) -> None:
        self.travel = travel
        self.bonus = bonus

    def insertion(
        self, prob: Problem, agent: int, cand: np.ndarray, prev: int, t_prev: float, nxt: int, t_next: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        row = self.travel.row(int(prob.agent_ids[agent]))
        v = prob.nom_vel[agent]
        tt = self.travel.tt(row)
        if prev < 0:
            arrival = prob.avail[agent] + self.travel.at[row, cand] / v
        else:
            arrival = t_prev + prob.duration[prev] + tt[prev, cand] / v
        min_start = np.maximum(prob.start[cand], arrival)
        if nxt < 0:
            max_start = prob.end[cand].astype(float)
        else:
            max_start = np.minimum(prob.end[cand], t_next - prob.duration[cand] - tt[cand, nxt] / v)
        score = self.reward(prob, cand, min_start) - prob.fuel[agent] * self.travel.at[row, cand]
        if self.bonus is not None:
            score = score + self.bonus[row, cand]
        return score, min_start, max_start

    def reward(self, prob: Problem, tasks: np.ndarray, start_s: np.ndarray) -> np.ndarray:
        return np.asarray(prob.value[tasks] * np.exp(-prob.lam[tasks] * (start_s - prob.start[tasks])))


def schedule_feasible(
    travel: TravelModel,
    row: int,
    avail: float,
    vel: float,
    path: list[int],
    times: list[float],
    exp: Expansion,
    start: np.ndarray,
    end: np.ndarray,
    tol: float = 1e-6,
) -> bool:
    """True when UAV ``row`` can fly ``path`` at ``times``: windows hold and every leg fits between visits."""
    tt = travel.tt(row)
    t_free = avail
    prev = -1
    for j, t in zip(path, times, strict=True):
        leg = travel.at[row, j] if prev < 0 else tt[prev, j]
        if t + tol < t_free + leg / vel or t + tol < start[j] or t > end[j] + tol:
            return False
        t_free = t + exp.duration[j]
        prev = j
    return True
