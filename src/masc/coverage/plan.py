"""Deployment plan from the start cluster: the distributed iteration run ahead, on board every UAV.

At the start the UAVs fly close together and every one hears the whole cluster (its diameter is below
the link range). Each UAV then runs, on board, the same distributed station iteration
(:class:`~masc.coverage.agent.StationPlanner`) for every member of the cluster, with synchronous virtual
message rounds in which a station hears the stations within link range, for ``iterations`` rounds. The
inputs (the broadcast positions and headings) and the algorithm are the same on every UAV, so all of them
obtain the same plan without further messages, and each flies straight to its own station instead of
chasing a moving plan. The virtual rounds keep the link-preserving constraints, so the planned stations
form a connected graph with links ``<= range - margin``.
The iteration only reaches a local optimum, so the whole station set is then optimised on board as well
(:func:`~masc.coverage.stations.optimise_stations`, phase-averaged coverage under the MST reach, from ring
starts; the better of it and the iteration's result is kept, :func:`_best_set`) and assigned to the UAVs
(least longest move). :func:`survivor_station_sets` gives the candidate sets for the survivors of a
failure.

How the cluster flies there is planned on board too (:func:`flight_plan`, :mod:`masc.coverage.deploy`):
the loiter clock ``psi_ref0``, the (possibly swapped) assignment and every UAV's track, verified connected
at every control step; :func:`recovery_plan` does the same from the survivors' planned poses after a
failure. With ``deployment: direct`` the clock is instead :func:`choose_phase`: among ``n_phases``
candidates, the one that minimises the latest (then the mean) on-time Dubins rendezvous.

The plan is a pure function of its inputs; identical inputs are computed once per process (a cache),
which changes nothing but the run time of a simulation that hosts all UAVs in one process.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from masc.coverage.deploy import DeploymentPlan, DeployParams, plan_deployment, plan_score
from masc.coverage.params import CoverageBeacon, CoverageParams
from masc.coverage.phasing import desynchronised_plans
from masc.coverage.rendezvous import plan_rendezvous
from masc.coverage.station_planner import StationPlanner
from masc.coverage.stations import assign, contract_to_reach, mst_longest, optimise_stations, phase_coverage
from masc.coverage.voronoi import coverage_grid


def _key(tag: str, params: CoverageParams, rows: Sequence[tuple[float, ...]], extra: tuple[float, ...] = ()) -> tuple:
    return (tag, params.area.wkb, repr(replace(params, area=None)), tuple(rows), extra)  # type: ignore[arg-type]


def _cached(params: CoverageParams, key: tuple, fn: Any) -> Any:
    """``fn()``, or its result for the same key from this run's :class:`~masc.coverage.params.PlanMemo`."""
    return params.memo.get(key, fn)


def deployment_plan(
    params: CoverageParams,
    poses: dict[int, tuple[np.ndarray, float]],
    iterations: int = 300,
) -> dict[int, np.ndarray]:
    """Stations (id -> (2,)) for a cluster from its members' positions (2,) and yaws (rad)."""
    ids = sorted(poses)
    rows = [(float(i), float(poses[i][0][0]), float(poses[i][0][1]), float(poses[i][1])) for i in ids]

    def compute() -> dict[int, np.ndarray]:
        step = 0.01 * float(np.sqrt(params.area.area))
        vparams = replace(params, dt=1.0, plan_speed=step)
        planners = {i: StationPlanner(i, np.asarray(poses[i][0], float), vparams) for i in ids}
        centres = {
            i: np.asarray(poses[i][0], float)
            + params.loiter_radius * np.array([np.cos(poses[i][1]), -np.sin(poses[i][1])])
            for i in ids
        }
        heard: dict[int, tuple[int, ...]] = {i: tuple(j for j in ids if j != i) for i in ids}
        for _ in range(iterations + 1):
            snap = {i: planners[i].station.copy() for i in ids}
            payload = {i: CoverageBeacon(snap[i], snap[i], np.zeros(2), heard[i], planners[i].cell_radius) for i in ids}
            for i in ids:
                neigh = {j: payload[j] for j in heard[i]}
                planners[i].update(neigh, centres[i], poses[i][1])
            st = np.array([planners[i].station for i in ids])
            d = np.hypot(st[:, None, 0] - st[None, :, 0], st[:, None, 1] - st[None, :, 1])
            heard = {
                i: tuple(ids[b] for b in np.flatnonzero(d[a] <= params.link_range) if b != a) for a, i in enumerate(ids)
            }
        out = {i: planners[i].station.copy() for i in ids}
        if not params.optimise_plan or len(ids) < 4:
            return out
        # the whole-cluster optimisation (the same on every UAV)
        opt = _best_set(params, np.array([out[i] for i in ids]))
        perm = assign(np.array([poses[i][0] for i in ids]), opt)
        return {i: np.asarray(opt[perm[k]], float).copy() for k, i in enumerate(ids)}

    return dict(_cached(params, _key("plan", params, rows, (float(iterations),)), compute))


def loiter_offsets(radius: float, phases: int = 12) -> np.ndarray:
    """Common offsets (phases, 2) of phase-synchronised loiters of ``radius`` (m) at evenly spaced phases:
    ``R_n u(psi)``, ``u(psi) = (-cos psi, sin psi)`` as in :class:`~masc.coverage.deploy.LoiterClock`."""
    ang = 2 * np.pi * np.arange(phases) / phases
    return radius * np.column_stack([-np.cos(ang), np.sin(ang)])


def _best_set(params: CoverageParams, candidate: np.ndarray) -> np.ndarray:
    """The better (phase-averaged coverage) of ``candidate`` (n, 2) and the ring-started optimum for n UAVs.

    The ring-started optimum depends on the area, the parameters and ``n`` only, so it is computed once
    per process and never depends on which run asked first.
    """
    n = len(candidate)
    if n < 4:
        return np.asarray(candidate, float)
    r_n = params.loiter_radius * params.loiter_slack
    centre = np.tile(np.asarray(params.area.representative_point().coords[0], float), (n, 1))
    rings = _cached(
        params,
        _key("stations", params, [(float(n),)]),
        lambda: optimise_stations(params.area, centre, params.coverage_radius, params.reach, r_n),
    )
    scale = float(np.sqrt(params.area.area))
    grid = coverage_grid(params.area, 0.02 * scale)
    offsets = loiter_offsets(r_n)
    cand = contract_to_reach(candidate, params.reach)
    covered = [phase_coverage(s, grid, params.coverage_radius, offsets) for s in (rings, cand)]
    return np.asarray(rings if covered[0] >= covered[1] - 1e-9 else cand, float)


def choose_phase(
    params: CoverageParams,
    poses: dict[int, tuple[np.ndarray, float]],
    stations: dict[int, np.ndarray],
    t: float,
    n_phases: int = 12,
) -> float:
    """Common loiter phase ``psi_ref0`` (rad) minimising the latest, then the mean, rendezvous time."""
    ids = sorted(poses)
    rows = [(float(i), *map(float, poses[i][0]), float(poses[i][1]), *map(float, stations[i])) for i in ids]

    def compute() -> float:
        best, best_cost = 0.0, (np.inf, np.inf)
        for psi0 in np.linspace(0.0, 2 * np.pi, n_phases, endpoint=False):
            taus = [
                plan_rendezvous(
                    poses[i][0],
                    poses[i][1],
                    stations[i],
                    t,
                    float(psi0),
                    params.speed / (params.loiter_radius * params.loiter_slack),
                    params.speed,
                    params.loiter_radius * params.loiter_slack,
                    params.dt,
                    r_turn=params.loiter_radius * params.turn_margin,
                ).tau_s
                for i in ids
            ]
            cost = (max(taus), float(np.mean(taus)))
            if cost < best_cost:
                best, best_cost = float(psi0), cost
        return best

    return float(_cached(params, _key("phase", params, rows, (t, float(n_phases))), compute))


def survivor_station_sets(params: CoverageParams, current: dict[int, np.ndarray]) -> list[dict[int, np.ndarray]]:
    """Candidate stations (id -> (2,)) for the survivors of a failure, from their current stations.

    Two sets for ``len(current)`` UAVs: the current stations optimised locally, and the better of that
    and the ring-started optimum (:func:`_best_set`); each is assigned to the survivors minimising the
    longest, then the total, move. The result depends only on the inputs, so every survivor obtains the
    same candidates.
    """
    ids = sorted(current)
    first = np.array([current[i] for i in ids], float)
    rows = [(float(i), float(current[i][0]), float(current[i][1])) for i in ids]
    r_n = params.loiter_radius * params.loiter_slack

    def compute() -> list[dict[int, np.ndarray]]:
        local = optimise_stations(params.area, first, params.coverage_radius, params.reach, r_n, local=True)
        out: list[dict[int, np.ndarray]] = []
        for opt in (_best_set(params, local), local):
            perm = assign(first, opt)
            cand = {i: np.asarray(opt[perm[k]], float).copy() for k, i in enumerate(ids)}
            if not any(all(np.allclose(cand[i], o[i]) for i in ids) for o in out):
                out.append(cand)
        return out

    return [{i: s.copy() for i, s in c.items()} for c in _cached(params, _key("survivors", params, rows), compute)]


def replan_survivors(params: CoverageParams, current: dict[int, np.ndarray]) -> dict[int, np.ndarray]:
    """The survivors' stations with the best phase-averaged coverage (the first of the candidates)."""
    return survivor_station_sets(params, current)[0]


def _deploy_params(
    params: CoverageParams,
    clocks: tuple[float, ...],
    objective: str = "t95",
    uniform_clocks: int = 24,
    deadline: float | None = None,
) -> DeployParams:
    return DeployParams(
        v=params.speed,
        r_turn=params.loiter_radius * params.turn_margin,
        loiter_radius=params.loiter_radius * params.loiter_slack,
        check_range=params.link_range - params.track_margin_m,
        dt=params.dt,
        grid=coverage_grid(params.area, 0.025 * float(np.sqrt(params.area.area))),
        coverage_radius=params.coverage_radius,
        extra_clocks=clocks,
        objective=objective,
        clocks=uniform_clocks,
        deadline=deadline,
        settle_share=params.recovery_share,
        separation_m=params.plan_separation_m,
    )


def flight_plan(
    params: CoverageParams,
    poses: dict[int, tuple[np.ndarray, float]],
    stations: dict[int, np.ndarray],
    t: float,
    clocks: tuple[float, ...] = (),
    objective: str = "t95",
    uniform_clocks: int = 24,
) -> DeploymentPlan:
    """The connectivity-verified flight of the cluster to its stations (:mod:`masc.coverage.deploy`).

    ``clocks``: loiter clock phases (rad) tried besides the uniform ones (a recovery keeps the current one
    if it is best). ``objective``: the coverage term that ranks the candidates, ``t95`` (the deployment:
    first reach of 95 %) or ``settle`` (a recovery: from when 95 % is held). ``uniform_clocks``: how many
    evenly spaced clock phases are tried besides ``clocks`` (0: only ``clocks``).
    """
    ids = sorted(poses)
    rows = [(float(i), *map(float, poses[i][0]), float(poses[i][1]), *map(float, stations[i])) for i in ids]
    deadline = t + params.recovery_deadline_s if objective == "settle" else None
    prm = _deploy_params(params, clocks, objective, uniform_clocks, deadline)
    key = _key(f"flight-{objective}-{uniform_clocks}", params, rows, (t, *clocks))
    plan: DeploymentPlan = _cached(params, key, lambda: plan_deployment(poses, stations, t, prm))
    return plan


def repair_sets(
    params: CoverageParams, current: dict[int, np.ndarray], vacated: Sequence[np.ndarray], keep: int = 8
) -> list[dict[int, np.ndarray]]:
    """Station sets that move one survivor only, connected (MST link ``<= reach``), best worst-phase first.

    The mover goes a share ``lambda`` in {1/4, 1/2, 3/4} of the way towards another survivor's station, or
    {1/4, ..., 1} of the way to a station the failed UAVs ``vacated``. When the failed UAV was a cut vertex
    the rest often still covers the area: one survivor closing the gap joins the group again while the
    others keep covering, which no re-optimised set does (it moves everybody). Ranked by the covered share
    in the worst of 12 loiter phases, then by the length of the move; the ``keep`` best are returned.
    """
    ids = sorted(current)
    rows = [(float(i), float(current[i][0]), float(current[i][1])) for i in ids]
    rows += [(-1.0, float(v[0]), float(v[1])) for v in vacated]

    def compute() -> list[np.ndarray]:
        base = np.array([current[i] for i in ids], float)
        grid = coverage_grid(params.area, 0.03 * float(np.sqrt(params.area.area)))
        offsets = loiter_offsets(params.loiter_radius * params.loiter_slack)
        targets: list[tuple[np.ndarray, tuple[float, ...]]] = [(b, (0.25, 0.5, 0.75)) for b in base]
        targets += [(np.asarray(v, float), (0.25, 0.5, 0.75, 1.0)) for v in vacated]
        scored: list[tuple[float, float, int, np.ndarray]] = []
        for a in range(len(ids)):
            for goal, shares in targets:
                step = goal - base[a]
                if np.hypot(*step) < 1.0:
                    continue
                for lam in shares:
                    s = base.copy()
                    s[a] = base[a] + lam * step
                    if mst_longest(s) > params.reach:
                        continue
                    worst = min(phase_coverage(s, grid, params.coverage_radius, o[None, :]) for o in offsets)
                    scored.append((-worst, lam * float(np.hypot(*step)), len(scored), s))
        scored.sort(key=lambda c: c[:3])
        return [c[3] for c in scored[:keep]]

    # every survivor asks for the same repairs: computed once per process
    sets = _cached(params, _key("repairs", params, rows, (float(keep),)), compute)
    return [{i: st[k].copy() for k, i in enumerate(ids)} for st in sets]


def recovery_plan(
    params: CoverageParams,
    poses: dict[int, tuple[np.ndarray, float]],
    current: dict[int, np.ndarray],
    t: float,
    clock: float,
    vacated: Sequence[np.ndarray] = (),
    own_clocks: dict[int, float] | None = None,
) -> DeploymentPlan:
    """The survivors' flight to the best of their candidate station sets.

    Synchronised candidates (one clock for all): the re-optimised sets (:func:`survivor_station_sets`,
    8 more clock phases tried); staying on the current stations; moving one survivor onto a station the
    failed UAVs ``vacated``; and the one-mover repairs (:func:`repair_sets`). The last three keep the
    current ``clock``, so the survivors that keep their station need no leg. Desynchronised candidates
    (:func:`desynchronised_recoveries`): every UAV on its own clock within the slack of its links.
    Each candidate is flown from ``poses`` at ``t``; the plan with the least disconnected time plus time
    until the planned coverage settles at ``params.recovery_share`` (held from then on, through one loiter
    period after the last arrival), plus ten times any lateness past ``params.recovery_deadline_s``, then the
    earliest last arrival, wins: meeting the deadline may cost some seconds of a cut group. ``own_clocks``:
    each survivor's current clock phase (default ``clock`` for all). Identical inputs are ranked once per
    process (every survivor asks for the same recovery).
    """
    own = own_clocks if own_clocks is not None else {i: clock for i in current}
    ids = sorted(current)
    rows = [
        (float(i), *map(float, poses[i][0]), float(poses[i][1]), float(own[i]), *map(float, current[i])) for i in ids
    ]
    rows += [(-1.0, float(v[0]), float(v[1])) for v in vacated]

    def compute() -> DeploymentPlan:
        prm = _deploy_params(params, (clock,), "settle", deadline=t + params.recovery_deadline_s)
        stay = {i: np.asarray(s, float).copy() for i, s in current.items()}
        moved = [stay, *repair_sets(params, current, vacated)]
        for v in vacated:
            for k in sorted(current):
                moved.append({**stay, k: np.asarray(v, float).copy()})
        plans = [
            flight_plan(params, poses, st, t, (clock,), "settle", uniform_clocks=8)
            for st in survivor_station_sets(params, current)
        ]
        plans += [flight_plan(params, poses, st, t, (clock,), "settle", uniform_clocks=0) for st in moved]
        plans += desynchronised_recoveries(params, poses, current, own, t)
        return min(plans, key=lambda pl: plan_score(pl, t, prm))

    # every survivor asks for the same recovery: ranked once per process
    plan: DeploymentPlan = _cached(params, _key("recovery", params, rows, (t, clock)), compute)
    return plan


CONTRACTIONS = (0.92, 0.86)
"""Shares of the link reach to which the best re-optimised set is also contracted: the slack its links then
have lets the survivors take their own clocks (:mod:`masc.coverage.phasing`)."""


def desynchronised_recoveries(
    params: CoverageParams,
    poses: dict[int, tuple[np.ndarray, float]],
    current: dict[int, np.ndarray],
    own_clocks: dict[int, float],
    t: float,
) -> list[DeploymentPlan]:
    """Recovery flights with a clock per survivor (:func:`~masc.coverage.phasing.desynchronised_plans`).

    Station sets: the re-optimised ones, the best of them contracted to :data:`CONTRACTIONS` of the reach
    (links with slack), and the current stations (each UAV keeps its own clock: staying flies no leg).
    Computed once per process for the same inputs, as every survivor asks for the same plans.
    """
    ids = sorted(current)
    rows = [
        (float(i), *map(float, poses[i][0]), float(poses[i][1]), float(own_clocks[i]), *map(float, current[i]))
        for i in ids
    ]

    def compute() -> list[DeploymentPlan]:
        sets = [np.array([s[i] for i in ids]) for s in survivor_station_sets(params, current)]
        sets += [contract_to_reach(sets[0], params.reach * f) for f in CONTRACTIONS]
        sets.append(np.array([current[i] for i in ids], float))
        prm = _deploy_params(params, (), "settle")
        return desynchronised_plans(poses, own_clocks, sets, t, prm, keep=8)

    plans: list[DeploymentPlan] = _cached(params, _key("desync", params, rows, (t,)), compute)
    return plans
