"""Scenario of the tasking toolbox (CBBA), mirroring the seed's MainTestScript.m and CBBA_Init.m.

The seed's Matlab fields map to these YAML fields (units in the names)::

    WORLD.XMIN .. ZMAX            world.{x,y,z}_{min,max}_m
    CBBA_Params.AGENT_TYPES       agent_types: {QUAD: {nom_vel_m_s, fuel_per_m}, ...}  (any names)
    CBBA_Params.TASK_TYPES        task_types:  {TRACK: {value, start_s, end_s, duration_s, lambda_per_s}, ...}
    CBBA_Params.CM                compatibility: {QUAD: [TRACK], CAR: [RESCUE]}       (by names)
    CBBA_Params.MAX_DEPTH         max_depth
    agents(n).{id,type,avail,x,y,z,nom_vel,fuel}   agents[n].{id,type,avail_s,x_m,y_m,z_m,nom_vel_m_s,fuel_per_m}
    tasks(m).{id,type,value,start,end,duration,lambda,x,y,z}
                                  tasks[m].{id,type,value,start_s,end_s,duration_s,lambda_per_s,x_m,y_m,z_m}

Fields of an agent or task left out take the value of its type (the seed's ``agent_quad = agent_default``
pattern). ``end_s`` is the latest *start* time of the task, as in Scoring_CalcScore.m. When ``agents`` and
``tasks`` are both empty, the instance is drawn from the seed the way MainTestScript.m does
(:func:`random_instance`).
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import Field, model_validator

from masc.core.rng import make_rng
from masc.scenario import limits
from masc.scenario.base import ScenarioBase, StrictModel
from masc.scenario.runtime import RuntimeBlock
from masc.scenario.safety import Safety
from masc.scenario.tasking_mission import (
    CsgSpec,
    LinkSpec,
    MissionSpec,
    ObstacleSpec,
    ReplanEventSpec,
    RequestSpec,
)


class WorldBounds(StrictModel):
    """The world box (MainTestScript.m ``WORLD``), m."""

    x_min_m: float = Field(-2.0, description="West edge, m")
    x_max_m: float = Field(2.5, description="East edge, m")
    y_min_m: float = Field(-1.5, description="South edge, m")
    y_max_m: float = Field(5.5, description="North edge, m")
    z_min_m: float = Field(0.0, description="Lowest altitude, m")
    z_max_m: float = Field(2.0, description="Highest altitude, m")

    @model_validator(mode="after")
    def _ordered(self) -> WorldBounds:
        for ax in "xyz":
            if getattr(self, f"{ax}_max_m") < getattr(self, f"{ax}_min_m"):
                raise ValueError(f"{ax}_max_m must be >= {ax}_min_m")
        return self

    @property
    def max_distance_m(self) -> float:
        """WORLD.MAX_DISTANCE: the box diagonal, m."""
        return math.dist((self.x_min_m, self.y_min_m, self.z_min_m), (self.x_max_m, self.y_max_m, self.z_max_m))


class AgentType(StrictModel):
    """Defaults of one agent type (``agent_quad``, ``agent_car``)."""

    nom_vel_m_s: float = Field(2.0, gt=0, description="Cruise speed, m/s")
    fuel_per_m: float = Field(1.0, ge=0, description="Fuel penalty per metre")
    avail_s: float = Field(0.0, ge=0, description="Time the agent becomes available, s")


class TaskType(StrictModel):
    """Defaults of one task type (``task_track``, ``task_rescue``)."""

    value: float = Field(100.0, description="Reward of the task")
    start_s: float = Field(0.0, description="Earliest start time, s")
    end_s: float = Field(3000.0, description="Latest start time (expiry), s")
    duration_s: float = Field(200.0, ge=0, description="Service duration, s")
    lambda_per_s: float = Field(0.1, ge=0, description="Exponential discount of the reward, 1/s")


class AgentSpec(StrictModel):
    """One agent (UAV or ground vehicle); unset fields come from its type."""

    id: int = Field(description="Agent id (unique)")
    type: str = Field(description="Name of an entry of agent_types")
    x_m: float = Field(0.0, description="Start position East, m")
    y_m: float = Field(0.0, description="Start position North, m")
    z_m: float = Field(0.0, description="Start altitude, m")
    avail_s: float | None = Field(None, ge=0, description="Availability time, s (default: the type's)")
    nom_vel_m_s: float | None = Field(None, gt=0, description="Cruise speed, m/s (default: the type's)")
    fuel_per_m: float | None = Field(None, ge=0, description="Fuel penalty per metre (default: the type's)")


class TaskSpec(StrictModel):
    """One task; unset fields come from its type."""

    id: int = Field(description="Task id (unique)")
    type: str = Field(description="Name of an entry of task_types")
    x_m: float = Field(0.0, description="Position East, m")
    y_m: float = Field(0.0, description="Position North, m")
    z_m: float = Field(0.0, description="Altitude, m")
    value: float | None = Field(None, description="Reward (default: the type's)")
    start_s: float | None = Field(None, description="Earliest start, s (default: the type's)")
    end_s: float | None = Field(None, description="Latest start, s (default: the type's)")
    duration_s: float | None = Field(None, ge=0, description="Duration, s (default: the type's)")
    lambda_per_s: float | None = Field(None, ge=0, description="Reward discount, 1/s (default: the type's)")


class NetworkSpec(StrictModel):
    """Communication graph of the consensus phase."""

    graph: Literal["full", "range", "ring", "line", "star", "edges"] = Field(
        "full",
        description="full (MainTestScript's ~eye(N)), range (from start positions and range_m), "
        "ring/line/star (in agent order), or edges (the list below)",
    )
    range_m: float = Field(
        float("inf"),
        gt=0,
        json_schema_extra={"allow_inf": True},
        description="Link range for graph=range, m (.inf: any)",
    )
    edges: list[tuple[int, int]] = Field(default_factory=list, description="Undirected links by agent id (graph=edges)")
    loss_prob: float = Field(0.0, ge=0, lt=1, description="Probability that one delivery is lost")


class CbbaSpec(StrictModel):
    """Algorithm options."""

    mode: Literal["default", "mit"] = Field(
        "default",
        description="mit: stop when no bid was added for N rounds (CBBA_Main.m); default: stop after "
        "diameter + 1 rounds without any change of winners, bids or bundles",
    )
    score: Literal["mit", "path_fuel"] = Field(
        "mit",
        description="mit: Scoring_CalcScore.m (constant fuel per agent-task pair); path_fuel: marginal path "
        "length times fuel (not diminishing: use with bid_warping)",
    )
    bid_warping: bool = Field(False, description="Bid min(marginal gain, previous bid in the bundle)")
    engine: Literal["auto", "nodes", "fast"] = Field(
        "auto",
        description="nodes: one agent node per agent over the network model; fast: the vectorised "
        "synchronous engine (same results); auto: the vectorised engine (the faster at every size measured) in "
        "process, the agent nodes over another runtime.transport",
    )
    max_rounds: int = Field(1000, ge=1, le=100_000, description="Give up (converged = false) after this many rounds")
    quiet_rounds: int | None = Field(None, ge=1, description="Override the quiet rounds of the stop rule")


class TaskingScenario(ScenarioBase):
    """CBBA distributed tasking: heterogeneous agents, tasks with time windows, reward minus fuel."""

    kind: Literal["tasking"] = "tasking"
    world: WorldBounds = Field(default_factory=WorldBounds, description="World box")
    agent_types: dict[str, AgentType] = Field(
        default_factory=lambda: {"QUAD": AgentType(), "CAR": AgentType()}, description="Agent types by name"
    )
    task_types: dict[str, TaskType] = Field(
        default_factory=lambda: {"TRACK": TaskType(), "RESCUE": TaskType(end_s=2000.0, duration_s=600.0)},
        description="Task types by name",
    )
    compatibility: dict[str, list[str]] = Field(
        default_factory=lambda: {"QUAD": ["TRACK"], "CAR": ["RESCUE"]},
        description="Which task types each agent type can service (CBBA_Params.CM)",
    )
    max_depth: int = Field(3, ge=1, le=limits.MAX_TASKING_TASKS, description="Maximum bundle length (MAX_DEPTH)")
    random_agents: int = Field(
        5, ge=1, le=limits.MAX_TASKING_AGENTS, description="N of the random instance drawn when agents/tasks are empty"
    )
    random_tasks: int = Field(
        7, ge=1, le=limits.MAX_TASKING_TASKS, description="M of the random instance drawn when agents/tasks are empty"
    )
    agents: list[AgentSpec] = Field(
        default_factory=list, max_length=limits.MAX_TASKING_AGENTS, description="Agents (empty: random instance)"
    )
    tasks: list[TaskSpec] = Field(
        default_factory=list, max_length=limits.MAX_TASKING_TASKS, description="Tasks (empty: random instance)"
    )
    network: NetworkSpec = Field(default_factory=NetworkSpec, description="Communication graph")
    cbba: CbbaSpec = Field(default_factory=CbbaSpec, description="Algorithm options")
    # mission sections (masc.scenario.tasking_mission); unused, and plain CBBA unchanged, while requests is empty
    requests: list[RequestSpec] = Field(
        default_factory=list, max_length=limits.MAX_TASKING_TASKS, description="Requests for service (a mission)"
    )
    obstacles: list[ObstacleSpec] = Field(default_factory=list, description="Obstacles blocking line of sight")
    csg: CsgSpec | None = Field(None, description="Ground station and its link constraint")
    links: LinkSpec = Field(default_factory=LinkSpec, description="Air-to-air links of a mission")
    mission: MissionSpec = Field(default_factory=MissionSpec, description="Mission planner options")
    replan_events: list[ReplanEventSpec] = Field(default_factory=list, description="Changes during the mission")
    runtime: RuntimeBlock = Field(
        default_factory=RuntimeBlock,
        description="How the CBBA agent nodes are hosted: in process or each in its own process",
    )
    safety: Safety = Field(
        default_factory=Safety,
        description="Separation assurance and geofence of the flown mission (its flights through the safety layer)",
    )

    @model_validator(mode="after")
    def _check_names(self) -> TaskingScenario:
        problems: list[str] = []
        if self.runtime.transport != "inprocess" and self.cbba.engine == "fast":
            problems.append(
                f"cbba.engine: fast runs no agent nodes, so it cannot run over runtime.transport "
                f"{self.runtime.transport}; use nodes (or auto, which picks nodes there)"
            )
        if bool(self.agents) != bool(self.tasks) and not self.requests:
            problems.append("agents/tasks: give both lists, or neither (then a random instance is drawn)")
        for a_name, t_names in self.compatibility.items():
            if a_name not in self.agent_types:
                problems.append(f"compatibility.{a_name}: unknown agent type (known: {sorted(self.agent_types)})")
            for t in t_names:
                if t not in self.task_types:
                    problems.append(
                        f"compatibility.{a_name}: unknown task type {t!r} (known: {sorted(self.task_types)})"
                    )
        listed: tuple[tuple[str, list[tuple[int, str]], list[str]], ...] = (
            ("agents", [(a.id, a.type) for a in self.agents], list(self.agent_types)),
            ("tasks", [(t.id, t.type) for t in self.tasks], list(self.task_types)),
        )
        for label, items, types in listed:
            seen: set[int] = set()
            for i, (ident, ty) in enumerate(items):
                if ty not in types:
                    problems.append(f"{label}[{i}].type: unknown type {ty!r} (known: {sorted(types)})")
                if ident in seen:
                    problems.append(f"{label}[{i}].id: duplicate id {ident}")
                seen.add(ident)
        ids = {a.id for a in self.agents}
        if self.network.graph == "edges":
            for i, (a, b) in enumerate(self.network.edges):
                if a not in ids or b not in ids:
                    problems.append(f"network.edges[{i}]: unknown agent id in ({a}, {b})")
        for i, task in enumerate(self.tasks):
            if task.type in self.task_types:
                r = self.resolved_task(task)
                if r["end_s"] < r["start_s"]:
                    problems.append(f"tasks[{i}].end_s: latest start {r['end_s']} is before start_s {r['start_s']}")
        n_agents = len(self.agents) or self.random_agents
        n_tasks = len(self.tasks) or (0 if self.requests else self.random_tasks)
        if n_agents * n_tasks > limits.MAX_TASKING_PAIRS:
            problems.append(
                limits.over("agent-task pairs", n_agents * n_tasks, limits.MAX_TASKING_PAIRS, "agents, tasks")
            )
        problems += mission_problems(self)
        if problems:
            raise ValueError("; ".join(problems))
        return self

    def resolved_agent(self, a: AgentSpec) -> dict[str, Any]:
        """Agent fields with the type's defaults filled in."""
        ty = self.agent_types[a.type]
        return {
            "id": a.id,
            "type": a.type,
            "x_m": a.x_m,
            "y_m": a.y_m,
            "z_m": a.z_m,
            "avail_s": ty.avail_s if a.avail_s is None else a.avail_s,
            "nom_vel_m_s": ty.nom_vel_m_s if a.nom_vel_m_s is None else a.nom_vel_m_s,
            "fuel_per_m": ty.fuel_per_m if a.fuel_per_m is None else a.fuel_per_m,
        }

    def resolved_task(self, t: TaskSpec) -> dict[str, Any]:
        """Task fields with the type's defaults filled in."""
        ty = self.task_types[t.type]
        out: dict[str, Any] = {"id": t.id, "type": t.type, "x_m": t.x_m, "y_m": t.y_m, "z_m": t.z_m}
        for f in ("value", "start_s", "end_s", "duration_s", "lambda_per_s"):
            v = getattr(t, f)
            out[f] = getattr(ty, f) if v is None else v
        return out

    def instance(self) -> TaskingScenario:
        """This scenario with explicit agents and tasks (the random instance drawn if both lists are empty)."""
        if self.agents:
            return self
        agents, tasks = random_instance(self.random_agents, self.random_tasks, self.seed, self)
        return self.model_copy(update={"agents": agents, "tasks": tasks})


def random_instance(
    n_agents: int, n_tasks: int, seed: int, base: TaskingScenario | None = None
) -> tuple[list[AgentSpec], list[TaskSpec]]:
    """Draw agents and tasks as MainTestScript.m does.

    Agent ``n`` (1-based) is of the first agent type when ``n / N <= 1/2``, else of the second; its x, y are
    uniform in the world box and z = 0. Task ``m`` is of the first task type when ``m / M <= 1/2``, else of
    the second; ``start = U(0, 100)`` s, ``end = start + duration`` (latest start), x, y, z uniform in the box.
    With one type only, every agent (task) gets it.
    """
    base = base or TaskingScenario()
    w = base.world
    rng = make_rng(int(seed))
    a_types = list(base.agent_types)
    t_types = list(base.task_types)
    agents: list[AgentSpec] = []
    for n in range(1, n_agents + 1):
        ty = a_types[0] if (n / n_agents <= 0.5 or len(a_types) == 1) else a_types[1]
        x = rng.random() * (w.x_max_m - w.x_min_m) + w.x_min_m
        y = rng.random() * (w.y_max_m - w.y_min_m) + w.y_min_m
        agents.append(AgentSpec(id=n, type=ty, x_m=round(x, 6), y_m=round(y, 6), z_m=0.0))
    tasks: list[TaskSpec] = []
    for m in range(1, n_tasks + 1):
        ty = t_types[0] if (m / n_tasks <= 0.5 or len(t_types) == 1) else t_types[1]
        start = rng.random() * 100.0
        x = rng.random() * (w.x_max_m - w.x_min_m) + w.x_min_m
        y = rng.random() * (w.y_max_m - w.y_min_m) + w.y_min_m
        z = rng.random() * (w.z_max_m - w.z_min_m) + w.z_min_m
        dur = base.task_types[ty].duration_s
        tasks.append(
            TaskSpec(
                id=m,
                type=ty,
                x_m=round(x, 6),
                y_m=round(y, 6),
                z_m=round(z, 6),
                start_s=round(start, 6),
                end_s=round(start + dur, 6),
            )
        )
    return agents, tasks


def mission_problems(sc: TaskingScenario) -> list[str]:
    """Cross-field problems of the mission sections (names of types and ids)."""
    out: list[str] = []
    if not sc.requests:
        if sc.replan_events:
            out.append("replan_events: only used with requests")
        return out
    if not sc.agents:
        out.append("agents: a mission with requests needs explicit agents")
    types = set(sc.agent_types)
    ids = {a.id for a in sc.agents}
    seen: set[int] = set()

    def check_req(label: str, r: RequestSpec) -> None:
        for t in r.uav_types or []:
            if t not in types:
                out.append(f"{label}.uav_types: unknown agent type {t!r} (known: {sorted(types)})")
        if r.id in seen:
            out.append(f"{label}.id: duplicate request id {r.id}")
        seen.add(r.id)

    for i, r in enumerate(sc.requests):
        check_req(f"requests[{i}]", r)
    for name in sc.mission.vehicles:
        if name not in types:
            out.append(f"mission.vehicles.{name}: unknown agent type (known: {sorted(types)})")
    for aid in sc.mission.headings_deg:
        if aid not in ids:
            out.append(f"mission.headings_deg.{aid}: unknown agent id")
    for p_i, part in enumerate(sc.links.partitions):
        for g in part.groups:
            for aid in g:
                if aid not in ids:
                    out.append(f"links.partitions[{p_i}].groups: unknown agent id {aid}")
    out += _mission_size_problems(sc)
    last = 0.0
    for e_i, ev in enumerate(sc.replan_events):
        if ev.t_s < last:
            out.append(f"replan_events[{e_i}].t_s: events must be in time order")
        last = ev.t_s
        for aid in ev.lose_uavs:
            if aid not in ids:
                out.append(f"replan_events[{e_i}].lose_uavs: unknown agent id {aid}")
        for u in ev.add_uavs:
            if u.type not in types:
                out.append(f"replan_events[{e_i}].add_uavs: unknown agent type {u.type!r}")
            if u.id in ids:
                out.append(f"replan_events[{e_i}].add_uavs: duplicate agent id {u.id}")
            ids.add(u.id)
        for j, r in enumerate(ev.add_requests):
            check_req(f"replan_events[{e_i}].add_requests[{j}]", r)
        if ev.csg_restored and sc.csg is None:
            out.append(f"replan_events[{e_i}].csg_restored: the scenario has no csg")
    return out


def _visits(r: RequestSpec) -> float:
    """Visits a request expands to: one, or a chain every ``max_interval_s`` until ``revisit_until_s``."""
    if r.max_interval_s is None or r.revisit_until_s is None:
        return 1.0
    return 1.0 + max(0.0, r.revisit_until_s - r.earliest_first_visit_s) / r.max_interval_s


def _mission_size_problems(sc: TaskingScenario) -> list[str]:
    """The sizes a mission asks for: visits (sub-tasks), CSG relay visits, the horizon, and agents."""
    out: list[str] = []
    reqs = list(sc.requests) + [r for ev in sc.replan_events for r in ev.add_requests]
    ends = [max(r.latest_first_visit_s, r.revisit_until_s or 0.0) + r.min_duration_s for r in reqs]
    horizon = sc.mission.horizon_s if sc.mission.horizon_s is not None else max(ends, default=0.0)
    if horizon > limits.MAX_MISSION_HORIZON_S:
        out.append(
            limits.over(
                "seconds of mission", horizon, limits.MAX_MISSION_HORIZON_S, "requests (latest visits and durations)"
            )
        )
    visits = sum(_visits(r) * r.uavs_required for r in reqs)
    if sc.csg is not None and sc.csg.window_s is not None and sc.csg.plan_relay:
        visits += horizon / sc.csg.window_s
    if visits > limits.MAX_TASKING_TASKS:
        out.append(
            limits.over(
                "visits (revisit chains, k-UAV visits and CSG relays)",
                visits,
                limits.MAX_TASKING_TASKS,
                "requests.max_interval_s, requests.revisit_until_s, csg.window_s",
            )
        )
    n_agents = len(sc.agents) + sum(len(ev.add_uavs) for ev in sc.replan_events)
    if n_agents > limits.MAX_TASKING_AGENTS:
        out.append(limits.over("agents", n_agents, limits.MAX_TASKING_AGENTS, "agents, replan_events.add_uavs"))
    elif n_agents * visits > limits.MAX_TASKING_PAIRS:
        out.append(limits.over("agent-visit pairs", n_agents * visits, limits.MAX_TASKING_PAIRS, "agents, requests"))
    return out
