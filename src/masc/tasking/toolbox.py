"""Wiring of the tasking toolbox: scenario -> problem and network -> CBBA -> run folder artefacts."""

from __future__ import annotations

from typing import Any

import numpy as np
import yaml

from masc.comms.network import Network, NetworkParams
from masc.core.rng import streams
from masc.runtime.transport import transport_loop
from masc.scenario.tasking import TaskingScenario
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder
from masc.tasking.engine import CbbaOptions, CbbaResult, adjacency_for, resolve_engine, run_cbba
from masc.tasking.problem import Problem
from masc.tasking.schedules import assignment_report, planned_positions, write_schedules
from masc.tasking.scoring import get_score, real_score


def to_problem(sc: TaskingScenario) -> Problem:
    """Arrays of the scenario's agents and tasks (types' defaults resolved, compatibility by names)."""
    agents = [sc.resolved_agent(a) for a in sc.agents]
    tasks = [sc.resolved_task(t) for t in sc.tasks]
    compat = np.array([[t["type"] in sc.compatibility.get(a["type"], []) for t in tasks] for a in agents], bool)
    return Problem(
        agent_ids=np.array([a["id"] for a in agents], dtype=np.int64),
        agent_types=tuple(a["type"] for a in agents),
        agent_xyz=np.array([[a["x_m"], a["y_m"], a["z_m"]] for a in agents], float).reshape(-1, 3),
        nom_vel=np.array([a["nom_vel_m_s"] for a in agents], float),
        avail=np.array([a["avail_s"] for a in agents], float),
        fuel=np.array([a["fuel_per_m"] for a in agents], float),
        task_ids=np.array([t["id"] for t in tasks], dtype=np.int64),
        task_types=tuple(t["type"] for t in tasks),
        task_xyz=np.array([[t["x_m"], t["y_m"], t["z_m"]] for t in tasks], float).reshape(-1, 3),
        value=np.array([t["value"] for t in tasks], float),
        start=np.array([t["start_s"] for t in tasks], float),
        end=np.array([t["end_s"] for t in tasks], float),
        duration=np.array([t["duration_s"] for t in tasks], float),
        lam=np.array([t["lambda_per_s"] for t in tasks], float),
        compat=compat.reshape(len(agents), len(tasks)),
        max_depth=sc.max_depth,
    )


def build_network(sc: TaskingScenario, prob: Problem) -> tuple[np.ndarray, Network]:
    """The communication graph (adjacency) and the network model that delivers the CBBA messages."""
    net = sc.network
    n = prob.n_agents
    index = {int(a): i for i, a in enumerate(prob.agent_ids)}
    edges = [(index[a], index[b]) for a, b in net.edges]
    adj = adjacency_for(net.graph, n, edges, prob.agent_xyz, net.range_m)
    rng = streams(sc.seed, ["network"])["network"]
    fixed = adj.copy()
    network = Network(n, NetworkParams(loss_prob=net.loss_prob), rng=rng, link_filter=lambda _p: fixed)
    return adj, network


def solve(sc: TaskingScenario, record_history: bool = True) -> tuple[Problem, CbbaResult]:
    """Run CBBA on a scenario (random instance drawn if it lists no agents)."""
    sc = sc.instance()
    prob = to_problem(sc)
    adj, network = build_network(sc, prob)
    engine = resolve_engine(sc.cbba.engine, sc.runtime.transport)
    # a lossless fixed graph is what run_cbba builds itself when given no network, and then it needs no
    # message objects (same deliveries, same counts)
    use_network = network if sc.network.loss_prob > 0 or engine == "nodes" else None
    opts = CbbaOptions(
        mode=sc.cbba.mode,
        bid_warping=sc.cbba.bid_warping,
        max_rounds=sc.cbba.max_rounds,
        quiet_rounds=sc.cbba.quiet_rounds,
        record_history=record_history,
    )
    loop = transport_loop(sc.runtime.transport, sc.runtime.settings())
    return prob, run_cbba(prob, get_score(sc.cbba.score), adj, use_network, opts, engine=engine, loop=loop)


def run(scenario: TaskingScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    """Solve, then write instance.yaml, assignment.json, schedules/, timeseries.npz, map.png, map3d.png, gantt.png
    (+ animation.gif and consensus_rounds.gif)."""
    if scenario.requests:  # a mission: the seed's full request model (masc.tasking.mission)
        from masc.tasking.mission_run.toolbox import run_mission

        return run_mission(scenario, folder, options)
    import masc.tasking.plots as plots

    sc = scenario.instance()
    options.report("simulate", None)  # CBBA rounds until consensus (their number is not known ahead)
    prob, res = solve(sc)
    options.report("metrics", None)
    score = get_score(sc.cbba.score)
    real, _rewards, lengths = real_score(prob, score, res.paths, res.times)
    instance = sc.model_dump(mode="json", exclude_none=True)
    instance.pop("random_agents", None)
    instance.pop("random_tasks", None)
    # the scenario with its agents and tasks listed (plain YAML: keeps .inf ranges)
    folder.path("instance.yaml").write_text(yaml.safe_dump(instance, sort_keys=False), encoding="utf-8")
    report = assignment_report(prob, res)
    folder.write_json("assignment.json", report)
    world = sc.world.model_dump()
    write_schedules(folder.path("schedules/index.json").parent, prob, res, world)
    assigned_per_round = np.array([len({j for p in h for j in p}) for h in res.history], dtype=np.int64)
    folder.save_timeseries(
        {
            "round": np.arange(1, res.rounds + 1, dtype=np.int64),
            "agents_changed": np.asarray(res.changes_per_round, dtype=np.int64),
            "assigned_tasks": assigned_per_round,
        }
    )
    assigned = len({e["task_id"] for e in report["assignment"]})
    title = f"CBBA: {assigned}/{prob.n_tasks} tasks, score {res.total_score:.1f}"
    if options.plots:
        done = options.steps("plots", 3)
        done(0)
        plots.plot_map(folder.path("map.png"), prob, res.paths, world, title)
        done(1)
        plots.plot_map_3d(folder.path("map3d.png"), prob, res.paths, res.times, title)
        done(2)
        plots.plot_gantt(folder.path("gantt.png"), prob, res.paths, res.times, "Schedules against time windows")
        done(3)
    if options.animate:
        ends = [t + prob.duration[j] for p in res.plans for j, t in zip(p.path, p.times, strict=True)]
        t_s = np.linspace(0.0, max([1.0, *ends]) * 1.02, 60)
        pos = planned_positions(prob, res, t_s)
        options.report("animation", 0.0)
        half = options.stage("animation")
        plots.animate_schedules(
            folder.path("animation.gif"),
            prob,
            res.paths,
            res.times,
            pos,
            t_s,
            world,
            progress=None if half is None else (lambda f: half(0.5 * f)),
        )
        plots.animate_rounds(
            folder.path("consensus_rounds.gif"),
            prob,
            res.history,
            world,
            progress=None if half is None else (lambda f: half(0.5 + 0.5 * f)),
        )
    bid_total = float(sum(res.winner_bids[i, j] for i, p in enumerate(res.plans) for j in p.bundle))
    return {
        "total_score": res.total_score,
        "real_score": real,
        "bid_total": bid_total,
        "rounds": res.rounds,
        "settle_round": res.settle_round,
        "converged": res.converged,
        "assigned_tasks": assigned,
        "conflicts": res.conflicts(),
        "messages": res.messages,
        "deliveries": res.deliveries,
        "bytes_sent": res.bytes_sent,
        "n_agents": prob.n_agents,
        "n_tasks": prob.n_tasks,
        "components": len(res.components),
        "diameter": res.diameter,
        "path_length_m": float(lengths.sum()),
        "mode": sc.cbba.mode,
        "wall_time_s": res.wall_time_s,
    }


def shorten(sc: TaskingScenario) -> TaskingScenario:
    """CBBA runs take well under a second already; the short variant is the same scenario."""
    return sc


TOOLBOX = Toolbox(
    name="tasking",
    title="CBBA distributed tasking",
    order=3,
    scenario_model=TaskingScenario,
    run=run,
    default_scenario="tasking.yaml",
    summary_keys=("total_score", "real_score", "assigned_tasks", "rounds", "converged", "conflicts", "messages")
    + ("requests_serviced", "requests_total", "variations", "replan_changes", "csg_constraint_met")  # missions
    + ("tasks_reached", "tasks_total", "min_separation_m", "separation_violations", "geofence_violation_s"),
    shorten=shorten,
    cli_module="masc.cli.tasking",
)
