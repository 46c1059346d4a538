"""Connectivity-verified deployment: the joint flight plan of the start cluster, computed on board.

At the start every UAV hears the whole cluster, so every UAV can compute the same plan for all of them
(same inputs, same deterministic algorithm, no further messages), as :mod:`masc.coverage.plan` does for
the stations. This module plans *how* the cluster flies out to its stations so that the communication
graph stays connected at every step, under the fixed-wing limits (constant speed ``v``, turn radius
``r_turn``).

Loiter clock. Every UAV ends on the clockwise circle of radius ``R_n`` around its station, at the point
``T_i(t) = s_i + R_n u(psi(t))``, ``u(psi) = (-cos psi, sin psi)``, ``psi(t) = psi_0 + (v / R_n) t``. All
reference points share the offset ``R_n u(psi(t))``, so synchronised UAVs are exactly as far apart as their
stations. The root UAV fixes ``psi_0``: it is the phase in which its own shortest Dubins path reaches its
circle, so the root joins its loiter as early as it can.

Legs. A leg is the earliest on-time Dubins rendezvous with the synchronised point of a station,
``min tau  s.t.  L(x_0, T_i(t + tau), psi(t + tau)) <= v tau`` (Dubins length ``L``), sampled at the control
period. A UAV's track is one direct leg to its station, or a leg to a hold point ``g`` (loiter there in
phase, i.e. stay put relative to the synchronised cluster), then, from ``t_d``, a leg to its station.

Joint search (:func:`_joint_direct`, tried first). For each of ``clocks`` phases ``psi_0`` every UAV's
direct leg to every station is planned; every assignment is ranked by the number of unsafe control steps,
at which the planned positions are disconnected at ``R'`` or two of them have lost separation
(``d_ij < min(R_s, max_{t' <= t} d_ij(t'))``, ``R_s`` = safety radius + tracking margin, :func:`conflict_mask`:
a plan that brings two UAVs within the safety radius is wrong whatever its coverage), then by the planned
time to 95 % coverage, then by the last arrival (:func:`plan_score` ranks a finished plan the same way).

Induction on connectivity (the fallback when no assignment stays connected). UAVs are added to the plan
one at a time. If the planned UAVs are connected at
every sample time and the new UAV is within ``R'`` of at least one planned UAV at every sample time, the
enlarged set is connected at every sample time. For the next UAV the planner tries its direct leg, then
hold points ``g = s_k + lambda (s_i - s_k)`` on the way from the nearest planned station ``s_k`` and
departure times ``t_d`` in steps of ``depart_step_s``, and keeps the earliest final arrival that satisfies
the condition; among the UAVs that can be added it adds the earliest. Every UAV is tried as the root (it
fixes ``psi_0``) and the best plan by :func:`plan_score` wins. ``R' = range - track_margin``
leaves room for the autopilot's tracking error. A UAV flies its track with a lag-compensated tracker
(:func:`track_yaw`) and joins the loiter controller when its last leg ends.

Symbols -> names: ``s_i`` ``stations``; ``R_n`` ``LoiterClock.radius``; ``psi_0`` ``LoiterClock.psi0``;
``g`` hold point; ``t_d`` ``t_depart``; ``R'`` ``check_range``; ``R_s`` ``separation_m``.
Reference: L. E. Dubins, Amer. J. Math. 79, 1957; for the inductive connectivity argument, e.g.
M. M. Zavlanos, M. B. Egerstedt, G. J. Pappas, "Graph-theoretic connectivity control of mobile robot
networks", Proc. IEEE 99(9), 2011.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from itertools import permutations

import numpy as np

from masc.core.compiled import compiled_or_none
from masc.core.geometry import wrap_pi
from masc.coverage.rendezvous import loiter_point
from masc.vehicles.dubins import WORDS, DubinsPaths, advance, poses_along, shortest, word_table, yaw_to_theta

TAU_STEP_S = 0.5
RADIUS_SCALES = (1.0, 1.25, 1.6)
LOOPS = (0, 1)


@dataclass(frozen=True)
class LoiterClock:
    """The shared loiter reference: yaw ``psi0 + omega t`` on circles of ``radius`` around the stations."""

    psi0: float
    omega: float
    radius: float

    def yaw(self, t: np.ndarray | float) -> np.ndarray:
        return np.asarray(self.psi0 + self.omega * np.asarray(t, float))

    def point(self, station: np.ndarray, t: np.ndarray | float) -> np.ndarray:
        return loiter_point(station, self.yaw(t), self.radius)


@dataclass(frozen=True)
class Leg:
    """One rendezvous: from ``t_start`` the UAV flies ``xy``/``yaw`` (sampled every ``dt``) until ``t_arrive``."""

    t_start: float
    t_arrive: float
    station: np.ndarray
    xy: np.ndarray  # (m, 2)
    yaw: np.ndarray  # (m,)
    dt: float
    on_time: bool = True


@dataclass(frozen=True)
class Track:
    """A UAV's planned flight: legs, with synchronised holds at each leg's station in between."""

    legs: tuple[Leg, ...]
    clock: LoiterClock

    @property
    def t_end(self) -> float:
        return self.legs[-1].t_arrive

    @property
    def station(self) -> np.ndarray:
        return self.legs[-1].station

    @property
    def on_time(self) -> bool:
        return all(leg.on_time for leg in self.legs)

    def pose(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Planned positions (k, 2) and yaws (k,) at ``times`` (k,)."""
        times = np.asarray(times, float)
        xy = np.empty((len(times), 2))
        yaw = np.empty(len(times))
        starts = np.array([leg.t_start for leg in self.legs])
        which = np.clip(np.searchsorted(starts, times + 1e-9, side="right") - 1, 0, len(self.legs) - 1)
        for k, leg in enumerate(self.legs):
            sel = which == k
            if not sel.any():
                continue
            tt = times[sel]
            moving = tt < leg.t_arrive
            j = np.clip(np.round((tt - leg.t_start) / leg.dt).astype(int), 0, len(leg.xy) - 1)
            hold_xy = self.clock.point(leg.station, tt)
            xy[sel] = np.where(moving[:, None], leg.xy[j], hold_xy)
            yaw[sel] = np.where(moving, leg.yaw[j], self.clock.yaw(tt))
        return xy, yaw


@dataclass(frozen=True)
class DeploymentPlan:
    """The cluster's plan: the loiter clock and each UAV's track (its quality: :func:`plan_score`)."""

    clock: LoiterClock
    tracks: dict[int, Track]


def rendezvous_leg(
    xy: np.ndarray,
    yaw: float,
    t_start: float,
    station: np.ndarray,
    clock: LoiterClock,
    v: float,
    r_turn: float,
    dt: float,
    horizon_s: float = 200.0,
    tol_m: float = 1.5,
) -> Leg:
    """The earliest on-time Dubins leg from pose (``xy`` (2,), ``yaw``) at ``t_start`` to ``station``'s point."""
    here = clock.point(station, t_start)
    heading_error = abs(float(wrap_pi(yaw - float(clock.yaw(t_start)))))
    if np.hypot(*(np.asarray(xy, float) - here)) <= tol_m and heading_error < 0.02:
        # already on the synchronised point (a survivor that keeps its station and the clock): no leg
        return Leg(t_start, t_start, np.asarray(station, float).copy(), here[None, :], np.array([yaw]), dt)
    taus = np.arange(1, int(horizon_s / TAU_STEP_S) + 1) * TAU_STEP_S
    psi_g = clock.yaw(t_start + taus)
    goals = np.column_stack([clock.point(station, t_start + taus), yaw_to_theta(psi_g)])
    start = np.array([xy[0], xy[1], float(yaw_to_theta(yaw))])
    # on time: the path is exactly as long as the time allows (a fixed-wing UAV cannot wait). Each Dubins
    # word's length varies continuously with the moving goal (the shortest word jumps), and longer paths
    # fill the gaps: wider turn radii, and a full circle flown first on the initial turn circle. For each
    # (radius, loop, word) the gap ``L(tau) + loop - v tau`` is scanned for sign changes, each refined by
    # bisection and kept only if it is a true crossing (``|gap| <= tol_m``); the earliest wins.
    best: tuple[float, float, int, int] | None = None
    crossings: list[tuple[float, int, float, int, int, float]] = []
    for scale in RADIUS_SCALES:
        radius = r_turn * scale
        lengths = word_table(start, goals, radius, compiled=True)[0]  # (6, T)
        for loops in LOOPS:
            extra = loops * 2 * np.pi * r_turn
            gap = lengths + extra - v * taus[None, :]
            fin = np.isfinite(gap[:, :-1]) & np.isfinite(gap[:, 1:])
            for word, k in zip(*np.nonzero(fin & (gap[:, :-1] > 0) & (gap[:, 1:] <= 0)), strict=True):
                crossings.append((float(taus[k]), int(k), radius, loops, int(word), extra))
    for tau_k, k, radius, loops, word, extra in sorted(crossings, key=lambda c: c[:2]):
        tau = _crossing(start, station, t_start, clock, radius, word, extra, v, tau_k, float(taus[k + 1]), tol_m)
        if tau is not None:
            best = (tau, radius, loops, word)
            break
    on_time = best is not None
    if best is None:  # no on-time path within the horizon: the closest one (flagged)
        sp = shortest(start, goals, r_turn, compiled=True)
        k = int(np.argmin(np.abs(sp.length - v * taus)))
        best = (float(taus[k]), r_turn, 0, int(sp.word[k]))
    tau, radius, loops, word = best
    goal = np.array([*clock.point(station, t_start + tau), float(yaw_to_theta(clock.yaw(t_start + tau)))])
    lengths, segs = word_table(start, goal[None, :], radius, compiled=True)
    if not np.isfinite(lengths[word, 0]):  # the off-time fallback: its shortest word
        word = int(np.argmin(lengths[:, 0]))
    paths = DubinsPaths(lengths[word], np.array([word]), segs[word])
    k = 0
    length = float(paths.length[k])
    m = max(1, int(np.ceil(tau / dt - 1e-9)))
    s = v * dt * np.arange(m)
    kind = int(paths.word[k])
    if loops:
        loop = 2 * np.pi * r_turn * loops
        first = WORDS[kind][0] if WORDS[kind][0] != "S" else "R"
        x, y, th = advance(
            np.full(m, start[0]),
            np.full(m, start[1]),
            np.full(m, start[2]),
            first,
            np.minimum(s, loop) / r_turn,
            r_turn,
        )
        poses = np.column_stack([x, y, th])
        rest = s >= loop
        poses[rest] = poses_along(start, kind, paths.seg[k], radius, np.minimum(s[rest] - loop, length))
    else:
        poses = poses_along(start, kind, paths.seg[k], radius, np.minimum(s, length))
    return Leg(
        t_start, t_start + tau, np.asarray(station, float).copy(), poses[:, :2], np.pi / 2 - poses[:, 2], dt, on_time
    )


def _crossing(
    start: np.ndarray,
    station: np.ndarray,
    t_start: float,
    clock: LoiterClock,
    radius: float,
    word: int,
    extra: float,
    v: float,
    lo: float,
    hi: float,
    tol_m: float,
) -> float | None:
    """``tau`` in ``[lo, hi]`` with ``L_word(tau) + extra = v tau`` (a fine scan), or None if the gap jumps."""

    fine = np.linspace(lo, hi, 33)
    goals = np.column_stack([clock.point(station, t_start + fine), yaw_to_theta(clock.yaw(t_start + fine))])
    gap = word_table(start, goals, radius, compiled=True)[0][word] + extra - v * fine
    k = int(np.argmax(~(gap > 0)))  # the first sample at or below zero
    if k == 0 or not np.isfinite(gap[k]) or abs(gap[k]) > tol_m or abs(gap[k - 1]) > tol_m + 1.0:
        return None  # the gap jumps across zero: no on-time path of this word here
    return float(fine[k])


def root_clock(
    xy: np.ndarray, yaw: float, t0: float, station: np.ndarray, v: float, r_turn: float, radius: float
) -> LoiterClock:
    """The clock in which the root's shortest Dubins path to its loiter circle arrives in phase."""
    phases = np.linspace(0.0, 2 * np.pi, 144, endpoint=False)
    goals = np.column_stack([loiter_point(station, phases, radius), yaw_to_theta(phases)])
    paths = shortest(np.array([xy[0], xy[1], float(yaw_to_theta(yaw))]), goals, r_turn, compiled=True)
    k = int(np.argmin(paths.length))
    omega = v / radius
    t_arrive = t0 + float(paths.length[k]) / v
    return LoiterClock(float(wrap_pi(phases[k] - omega * t_arrive)), omega, radius)


@dataclass(frozen=True)
class DeployParams:
    """Planner settings (SI units)."""

    v: float
    r_turn: float
    loiter_radius: float
    check_range: float
    dt: float
    horizon_s: float = 420.0
    hold_fractions: tuple[float, ...] = (0.75, 0.5)
    own_fractions: tuple[float, ...] = (0.6, 0.3, 0.0)
    depart_step_s: float = 5.0
    depart_max_s: float = 160.0
    clocks: int = 24
    extra_clocks: tuple[float, ...] = ()  # clock phases psi_0 tried first (e.g. the current one), rad
    grid: np.ndarray | None = None  # (G, 2) coverage grid points for the planned t95, m
    coverage_radius: float = 0.0
    t95_candidates: int = 12
    # coverage term of the score: "t95" (first reach), "held" (the deployment: from when 95 % is held, connectivity
    # first) or "settle" (a recovery: held, traded against seconds of a cut group)
    objective: str = "t95"
    deadline: float | None = None  # settle: time (s) by which the planned coverage should have settled
    settle_share: float = 0.95  # settle: the covered share the planned coverage must reach and hold
    separation_m: float = 0.0  # planned tracks closer than this count as bad samples, like a cut group (0: off)


def _excess(xy: np.ndarray, planned: list[np.ndarray], reach: float) -> float:
    """Largest excess (m) over ``reach`` of the distance from ``xy`` (K, 2) to the nearest planned track."""
    if not planned:
        return 0.0
    p = np.stack(planned)  # (m, K, 2)
    d = np.hypot(p[:, :, 0] - xy[None, :, 0], p[:, :, 1] - xy[None, :, 1]).min(axis=0)
    return float(max(0.0, (d - reach).max()))


def _options(
    pose: tuple[np.ndarray, float],
    station: np.ndarray,
    t0: float,
    clock: LoiterClock,
    prm: DeployParams,
    planned_stations: list[np.ndarray],
    excess: Callable[[Track], float],
    direct_only: bool,
) -> list[tuple[float, Track]]:
    """Scored candidate tracks ``(excess m, track)``: the direct leg, then holds on the way to the station.

    A hold point is skipped when holding there for ever already breaks the condition.
    """
    leg = rendezvous_leg(pose[0], pose[1], t0, station, clock, prm.v, prm.r_turn, prm.dt)
    direct = Track((leg,), clock)
    out = [(excess(direct), direct)]
    if direct_only or not planned_stations:
        return out
    near = min(planned_stations, key=lambda s: float(np.hypot(*(s - station))))
    own = np.asarray(pose[0], float) - clock.point(np.zeros(2), t0)  # where it is in the synchronised frame
    holds = [near + lam * (station - near) for lam in prm.hold_fractions]
    holds += [own + lam * (station - own) for lam in prm.own_fractions]
    for g in holds:
        first = rendezvous_leg(pose[0], pose[1], t0, g, clock, prm.v, prm.r_turn, prm.dt)
        if excess(Track((first,), clock)) > 0.0:
            continue
        for extra in np.arange(0.0, prm.depart_max_s + 1e-9, prm.depart_step_s):
            t_d = t0 + float(np.ceil((first.t_arrive + extra - t0) / prm.dt - 1e-9)) * prm.dt
            second = rendezvous_leg(
                clock.point(g, t_d), float(clock.yaw(t_d)), t_d, station, clock, prm.v, prm.r_turn, prm.dt
            )
            tr = Track((first, second), clock)
            e = excess(tr)
            out.append((e, tr))
            if e == 0.0:
                break  # later departures arrive later
    return out


def _plan_from_root(
    root: int,
    poses: dict[int, tuple[np.ndarray, float]],
    stations: dict[int, np.ndarray],
    t0: float,
    prm: DeployParams,
) -> DeploymentPlan:
    times = t0 + prm.dt * np.arange(int(prm.horizon_s / prm.dt))
    rp = poses[root]
    clock = root_clock(rp[0], rp[1], t0, stations[root], prm.v, prm.r_turn, prm.loiter_radius)
    tracks: dict[int, Track] = {}
    planned: list[np.ndarray] = []

    def excess(tr: Track) -> float:
        return _excess(tr.pose(times)[0], planned, prm.check_range)

    root_leg = rendezvous_leg(rp[0], rp[1], t0, stations[root], clock, prm.v, prm.r_turn, prm.dt)
    tracks[root] = Track((root_leg,), clock)
    planned.append(tracks[root].pose(times)[0])
    remaining = [i for i in sorted(poses) if i != root]
    while remaining:
        best: tuple[float, float, int] | None = None
        best_track: Track | None = None
        known = [tr.station for tr in tracks.values()]
        # only UAVs whose station links to a planned station can be connected once all have arrived
        linked = [
            i for i in remaining if min(float(np.hypot(*(stations[i] - k))) for k in known) <= prm.check_range
        ] or remaining
        for direct_only in (True, False):
            for i in linked:
                for e, tr in _options(poses[i], stations[i], t0, clock, prm, known, excess, direct_only):
                    key = (e if tr.on_time else e + 1e6, tr.t_end, i)
                    if best is None or key < best:
                        best, best_track = key, tr
            if best is not None and best[0] == 0.0:
                break
        assert best is not None and best_track is not None
        tracks[best[2]] = best_track
        planned.append(best_track.pose(times)[0])
        remaining.remove(best[2])
    return DeploymentPlan(clock, tracks)


def disconnected_mask(xy: np.ndarray, reach: float) -> np.ndarray:
    """(P, K) bool: whether each of P candidate sets of n tracks, sampled at K times (``xy`` (P, n, K, 2)),
    is disconnected at ``reach`` at each sample: a search from node 0 along the links ``<= reach``, compiled
    when numba is installed (:mod:`masc.coverage._connectivity_jit`), else :func:`disconnected_mask_numpy`."""
    kernel = compiled_or_none("masc.coverage._connectivity_jit", "disconnected_mask_compiled")
    if kernel is None:
        return disconnected_mask_numpy(xy, reach)
    return np.asarray(kernel(np.ascontiguousarray(xy, dtype=float), float(reach)))


def disconnected_mask_numpy(xy: np.ndarray, reach: float) -> np.ndarray:
    """:func:`disconnected_mask` in numpy (the reference): reachability from node 0 grown ``n - 1`` times."""
    p, n, k, _ = xy.shape
    d = np.hypot(xy[:, :, None, :, 0] - xy[:, None, :, :, 0], xy[:, :, None, :, 1] - xy[:, None, :, :, 1])
    adj = d <= reach  # (P, n, n, K)
    reach_set = np.zeros((p, n, k), bool)
    reach_set[:, 0] = True
    for _ in range(n - 1):
        reach_set = reach_set | np.any(reach_set[:, :, None, :] & adj, axis=1)
    return np.asarray(~reach_set.all(axis=1))


CONFLICT_SLACK_M = 0.5
"""A pair that started closer than the separation may not close in by more than this (m) below its widest gap."""


def conflict_mask(xy: np.ndarray, separation: float) -> np.ndarray:
    """(P, K) bool: whether some pair of each of P candidate sets of n tracks (``xy`` (P, n, K, 2)) loses
    separation at each sample: ``d_k < min(separation, max_{k' <= k} d_k') - slack``. A pair launched closer
    than the separation cannot part at once, but it may not close in; once apart it must stay apart. All False
    when ``separation`` is 0. Compiled when numba is installed, else :func:`conflict_mask_numpy`."""
    if separation <= 0:
        return np.zeros(xy.shape[:1] + xy.shape[2:3], bool)
    kernel = compiled_or_none("masc.coverage._connectivity_jit", "conflict_mask_compiled")
    if kernel is None:
        return conflict_mask_numpy(xy, separation)
    return np.asarray(kernel(np.ascontiguousarray(xy, dtype=float), float(separation), CONFLICT_SLACK_M))


def conflict_mask_numpy(xy: np.ndarray, separation: float) -> np.ndarray:
    """:func:`conflict_mask` in numpy (the reference)."""
    d = np.hypot(xy[:, :, None, :, 0] - xy[:, None, :, :, 0], xy[:, :, None, :, 1] - xy[:, None, :, :, 1])
    n = xy.shape[1]
    upper = np.triu(np.ones((n, n), bool), 1)[None, :, :, None]
    widest = np.maximum.accumulate(d, axis=-1)
    return np.asarray((upper & (d < np.minimum(separation, widest) - CONFLICT_SLACK_M)).any(axis=(1, 2)))


def disconnected_steps(xy: np.ndarray, reach: float) -> np.ndarray:
    """Number of sample times at which each candidate set is disconnected at ``reach`` (see
    :func:`disconnected_mask`; ``xy`` (P, n, K, 2))."""
    return np.asarray(disconnected_mask(xy, reach).sum(axis=1))


def planned_coverage(xy: np.ndarray, times: np.ndarray, prm: DeployParams) -> tuple[np.ndarray, np.ndarray]:
    """Planned covered share of the grid, about once a second: times (K',) and shares (K',).

    ``xy`` (n, K, 2) planned positions at ``times`` (K,).
    """
    assert prm.grid is not None
    stride = max(1, int(round(1.0 / prm.dt)))
    pts = xy[:, ::stride]  # (n, K', 2)
    r2 = prm.coverage_radius**2
    gx, gy = prm.grid[None, :, 0], prm.grid[None, :, 1]
    covered = np.zeros((pts.shape[1], len(prm.grid)), bool)  # (K', G): a grid point within some UAV's disk
    for p in pts:
        dx, dy = p[:, 0:1] - gx, p[:, 1:2] - gy
        covered |= dx * dx + dy * dy <= r2
    return times[::stride], covered.mean(axis=1)


def planned_t95(xy: np.ndarray, times: np.ndarray, prm: DeployParams, share: float = 0.95) -> float:
    """First time (s) at which planned positions ``xy`` (n, K, 2) at ``times`` (K,) cover ``share`` of the grid."""
    tt, cov = planned_coverage(xy, times, prm)
    hit = np.flatnonzero(cov >= share)
    return float(tt[hit[0]]) if len(hit) else float(times[-1]) + 1e3


def planned_settle(
    xy: np.ndarray, times: np.ndarray, prm: DeployParams, share: float = 0.95, periodic_from: float | None = None
) -> tuple[float | None, float]:
    """Settling time (s) from which the planned coverage stays ``>= share`` to the end of ``times``, and the
    mean shortfall below ``share`` (ranks the plans that never settle).

    From ``periodic_from`` on (the last arrival) every UAV loiters in phase, so the coverage repeats with
    the loiter period; ``times`` must reach one period beyond it. A dip below ``share`` in that last
    stretch recurs in every period: the plan never settles (None), although it may be above ``share`` at
    the very end."""
    tt, cov = planned_coverage(xy, times, prm)
    below = np.flatnonzero(cov < share)
    shortfall = float(np.clip(share - cov, 0.0, None).mean())
    if len(below) == 0:
        return float(tt[0]), shortfall
    if below[-1] == len(tt) - 1 or (periodic_from is not None and tt[below[-1]] >= periodic_from - 1e-9):
        return None, shortfall
    return float(tt[below[-1] + 1]), shortfall


LATE_WEIGHT = 10.0
"""Score (s) of each second by which a recovery settles after its deadline (``DeployParams.deadline``)."""
NEVER_SETTLES_S = 1e3
"""Score (s) of a recovery whose planned coverage is still below 95 % at the end, plus 1000 x its shortfall."""
ENDS_DISCONNECTED_S = 1e4
"""Score (s) added to a recovery whose planned group is still disconnected at the end (it never joins)."""


def _quality(xy: np.ndarray, times: np.ndarray, prm: DeployParams, last: float) -> tuple[float, bool]:
    """The coverage term of a plan's score, and whether the plan settles by ``prm.deadline`` (True when there
    is none): the planned t95 (``t95``, s) or the settling time counted from ``times[0]`` (``held`` and
    ``settle``, s; :data:`NEVER_SETTLES_S` plus the shortfall when it never settles; the UAVs loiter with a
    common rate after the ``last`` arrival), plus :data:`LATE_WEIGHT` times the seconds by which it settles
    after ``prm.deadline``."""
    if prm.grid is None:
        return 0.0, True
    if prm.objective in ("settle", "held"):
        settle, shortfall = planned_settle(xy, times, prm, prm.settle_share, periodic_from=last)
        if settle is None:
            return NEVER_SETTLES_S + 1e3 * shortfall, prm.deadline is None
        late = 0.0 if prm.deadline is None else max(0.0, settle - prm.deadline)
        return settle - float(times[0]) + LATE_WEIGHT * late, late == 0.0
    return planned_t95(xy, times, prm), True


def _rank(
    bad: int, ends_cut: bool, quality: tuple[float, bool], last: float, prm: DeployParams
) -> tuple[int, float, float]:
    """A plan's score, smaller is better. ``t95`` and ``held``: (unsafe sample times, coverage term,
    last arrival) in that order (the deployment must stay connected). ``settle`` (a recovery): first the
    plans that stay connected and settle by the deadline, ranked by settling time; only when there is none,
    (1, disconnected seconds + settling seconds, last arrival): after a failure of a cut vertex no plan is
    connected at first, and a plan that joins the group a few seconds later but keeps covering is the better
    recovery; a plan still cut at its end never joins (:data:`ENDS_DISCONNECTED_S`)."""
    value, on_deadline = quality
    if prm.objective == "settle":
        connected_in_time = bad == 0 and on_deadline
        return int(not connected_in_time), bad * prm.dt + value + (ENDS_DISCONNECTED_S if ends_cut else 0.0), last
    return bad, value, last


def _score_times(t0: float, last: float, prm: DeployParams) -> np.ndarray:
    """Sample times of a plan's score: to the last arrival, plus one loiter period for ``settle`` (the
    synchronised loiter's coverage varies with the phase)."""
    end = last + (2 * np.pi * prm.loiter_radius / prm.v if prm.objective in ("settle", "held") else 0.0)
    return t0 + prm.dt * np.arange(int((end - t0) / prm.dt) + 2)


def _joint_direct(
    poses: dict[int, tuple[np.ndarray, float]], stations: dict[int, np.ndarray], t0: float, prm: DeployParams
) -> tuple[tuple[int, float, float], DeploymentPlan]:
    """Direct legs only, searched over the loiter clock and the station assignment.

    For each of ``prm.clocks`` clock phases every UAV's direct leg to every station is planned; every
    assignment is then scored by the number of sample times its cluster is disconnected or has lost
    separation (unsafe samples), then (for the
    ``t95_candidates`` best) by the planned time to 95 % coverage of ``grid``, then by the last arrival.
    Returns the score and the best plan.
    """
    ids = sorted(poses)
    n = len(ids)
    sts = np.array([stations[i] for i in ids])
    perms = np.array(list(permutations(range(n)))) if n <= 6 else np.arange(n)[None, :]
    best: tuple[tuple[int, float, float], DeploymentPlan] | None = None
    for psi0 in [*prm.extra_clocks, *np.linspace(0.0, 2 * np.pi, prm.clocks, endpoint=False)]:
        clock = LoiterClock(float(psi0), prm.v / prm.loiter_radius, prm.loiter_radius)
        legs = [
            [rendezvous_leg(poses[i][0], poses[i][1], t0, sts[j], clock, prm.v, prm.r_turn, prm.dt) for j in range(n)]
            for i in ids
        ]
        arrive = np.array([[leg.t_arrive if leg.on_time else np.inf for leg in row] for row in legs])
        finite = arrive[np.isfinite(arrive)]
        times = _score_times(t0, finite.max() if len(finite) else t0, prm)
        xy = np.stack([np.stack([Track((leg,), clock).pose(times)[0] for leg in row]) for row in legs])
        cand = xy[np.arange(n)[None, :], perms]  # (P, n, K, 2)
        cut = disconnected_mask(cand, prm.check_range)
        bad = (cut | conflict_mask(cand, prm.separation_m)).sum(axis=1)
        last = arrive[np.arange(n)[None, :], perms].max(axis=1)
        bad = np.where(np.isfinite(last), bad, len(times) + 1)
        # the fewest unsafe times; among those, the earliest planned t95, then the last arrival
        order = np.lexsort((last, bad))[: prm.t95_candidates]
        if prm.objective in ("t95", "held"):
            order = order[bad[order] == bad[order[0]]]
        for k in order:
            end = float(last[k])
            score = _rank(int(bad[k]), bool(cut[k, -1]), _quality(cand[k], times, prm, end), end, prm)
            if best is None or score < best[0]:
                tracks = {i: Track((legs[a][int(perms[k][a])],), clock) for a, i in enumerate(ids)}
                best = (score, DeploymentPlan(clock, tracks))
    assert best is not None
    return best


def plan_score(plan: DeploymentPlan, t0: float, prm: DeployParams) -> tuple[int, float, float]:
    """(unsafe sample times: disconnected at ``check_range`` or lost separation, coverage term
    (:func:`_quality`), last arrival)."""
    ids = sorted(plan.tracks)
    last = max(tr.t_end for tr in plan.tracks.values())
    times = _score_times(t0, last, prm)
    xy = np.stack([plan.tracks[i].pose(times)[0] for i in ids])[None]
    late = sum(not tr.on_time for tr in plan.tracks.values()) * (len(times) + 1)
    cut = disconnected_mask(xy, prm.check_range)[0]
    unsafe = cut | conflict_mask(xy, prm.separation_m)[0]
    return _rank(int(unsafe.sum()) + late, bool(cut[-1]), _quality(xy[0], times, prm, float(last)), float(last), prm)


def plan_deployment(
    poses: dict[int, tuple[np.ndarray, float]], stations: dict[int, np.ndarray], t0: float, prm: DeployParams
) -> DeploymentPlan:
    """The cluster's deployment plan (the stations may be re-assigned among the UAVs).

    First direct legs searched over clock and assignment (:func:`_joint_direct`); if no candidate stays
    connected, the sequential planner with holds (every UAV tried as the root) may do better; the plan
    with the fewest disconnected sample times, then the earliest last arrival, wins.

    Parameters
    ----------
    poses : id -> (position (2,), yaw rad) at ``t0``
    stations : id -> assigned station (2,)
    t0 : plan start (the time of the poses), s
    """
    best_key, best = _joint_direct(poses, stations, t0, prm)
    connected = best_key[0] == 0 or plan_score(best, t0, replace(prm, separation_m=0.0))[0] == 0
    if connected or prm.objective == "settle":
        # a recovery is ranked among many station sets by its caller; the sequential planner with holds
        # serves the deployment, whose plan must stay connected (it is tried for connectivity: among the
        # direct legs the ranking already found the fewest losses of separation it can)
        return best
    for root in sorted(poses):
        plan = _plan_from_root(root, poses, stations, t0, prm)
        key = plan_score(plan, t0, prm)
        if key < best_key:
            best, best_key = plan, key
    return best


def track_yaw(track: Track, t: float, pos: np.ndarray, lead_s: float, lateral_m: float) -> float:
    """Yaw command that follows the planned track: the reference yaw ``lead_s`` ahead plus a lateral term.

    ``psi_c = psi_r(t + lead) + atan(e_lat / lateral_m)``, ``e_lat`` the offset of the reference position
    ``p_r(t)`` to the right of the reference heading; the lead compensates the autopilot's yaw and bank lags.
    """
    xy_now, yaw_now = track.pose(np.array([t]))
    _, yaw_lead = track.pose(np.array([t + lead_s]))
    e = xy_now[0] - np.asarray(pos, float)
    right = np.array([np.cos(yaw_now[0]), -np.sin(yaw_now[0])])
    # the reference yaw is continuous along a track: unwrap the lead against the current reference
    lead = float(yaw_now[0] + wrap_pi(float(yaw_lead[0] - yaw_now[0])))
    return lead + float(np.arctan(float(e @ right) / lateral_m))
