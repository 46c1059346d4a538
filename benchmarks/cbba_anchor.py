"""Side-by-side runs of an independent CBBA implementation on our instances (benchmark use only).

The reference is a pure-Python port of MIT's CBBA (zehuilu/CBBA-Python, MIT licence), kept outside the
project at ``../shared/anchors/CBBA-Python`` (relative to the repository root's parent) or wherever
``MASC_CBBA_ANCHOR`` points. The project never imports it; this benchmark loads it from there when it is
present and skips the comparison, saying so, when it is not.

Mapping of our :class:`~masc.tasking.problem.Problem` onto the reference's inputs:

* agents and tasks keep their 0-based index as ``agent_id`` / ``task_id`` (the reference compares winners
  with agent indices, so ids must equal indices);
* the reference knows two agent types (``quad``, ``car``) and two task types (``track``, ``rescue``); the
  first type of our instance maps onto the first of each, the second onto the second, and the reference's
  compatibility matrix is set from our ``compat`` (it must be a function of the two type pairs);
* the reference has no fuel penalty (its last commit removed it). For instances with fuel, the benchmark
  uses a subclass whose score subtracts ``fuel_i * |p_i - q_j|`` after the reference's own reward, which is
  the MIT Matlab release's Scoring_CalcScore.m penalty (the one the reference's comment describes).

Agreement is exact: the same paths, the same planned start times and the same path scores, compared with
``==`` on the floats (bitwise), and the same winners.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from masc.tasking import CbbaOptions, MitScore, run_cbba
from masc.tasking.problem import Problem

DEFAULT_ANCHOR = Path(__file__).resolve().parents[2] / "shared" / "anchors" / "CBBA-Python"


def anchor_dir() -> Path | None:
    """Folder of the reference implementation, or None when it is absent."""
    candidates = [Path(os.environ["MASC_CBBA_ANCHOR"])] if os.environ.get("MASC_CBBA_ANCHOR") else []
    candidates += [DEFAULT_ANCHOR, Path("/work/shared/anchors/CBBA-Python")]
    for c in candidates:
        if (c / "lib" / "CBBA.py").is_file():
            return c
    return None


def load_anchor() -> dict[str, Any] | None:
    """The reference's classes (CBBA, Agent, Task, WorldInfo) and a fuel-charging CBBA subclass, or None."""
    root = anchor_dir()
    if root is None:
        return None
    lib = str(root / "lib")
    if lib not in sys.path:
        sys.path.insert(0, lib)
    import matplotlib

    matplotlib.use("Agg")  # the reference imports pyplot at module level
    from Agent import Agent  # type: ignore[import-not-found]
    from CBBA import CBBA  # type: ignore[import-not-found]
    from Task import Task  # type: ignore[import-not-found]
    from WorldInfo import WorldInfo  # type: ignore[import-not-found]

    class CBBAWithFuel(CBBA):  # type: ignore[misc, valid-type]
        """The reference with the MIT Matlab release's fuel penalty, fuel_i * |p_i - q_j|."""

        def scoring_compute_score(self, idx_agent, task_current, task_prev, time_prev, task_next, time_next):  # type: ignore[no-untyped-def]
            score, min_start, max_start = super().scoring_compute_score(
                idx_agent, task_current, task_prev, time_prev, task_next, time_next
            )
            a = self.AgentList[idx_agent]
            dist = math.sqrt((a.x - task_current.x) ** 2 + (a.y - task_current.y) ** 2 + (a.z - task_current.z) ** 2)
            return score - a.fuel * dist, min_start, max_start

    return {"CBBA": CBBA, "CBBAWithFuel": CBBAWithFuel, "Agent": Agent, "Task": Task, "WorldInfo": WorldInfo}


def _types(names: tuple[str, ...]) -> np.ndarray:
    order = list(dict.fromkeys(names))
    if len(order) > 2:
        raise ValueError("the reference knows two agent and two task types")
    return np.array([order.index(x) for x in names], dtype=int)


def anchor_inputs(prob: Problem, anchor: dict[str, Any]) -> tuple[Any, list[Any], list[Any], Any, list[list[int]]]:
    """The reference's solver, agent list, task list, world and compatibility for ``prob``."""
    at, tt = _types(prob.agent_types), _types(prob.task_types)
    compat = [[0, 0], [0, 0]]
    for a in range(2):
        for t in range(2):
            block = prob.compat[np.ix_(at == a, tt == t)]
            if block.size and not (block.all() or not block.any()):
                raise ValueError("compatibility is not a function of the agent and task types")
            compat[a][t] = int(block.size > 0 and bool(block.all()))
    cfg = {
        "AGENT_TYPES": ["quad", "car"],
        "TASK_TYPES": ["track", "rescue"],
        "TRACK_DEFAULT": {"START_TIME": 0, "END_TIME": int(prob.end.max()) + 1, "DURATION": 1},
        "RESCUE_DEFAULT": {"START_TIME": 0, "END_TIME": int(prob.end.max()) + 1, "DURATION": 1},
    }
    fuel = bool(np.any(prob.fuel != 0))
    solver = (anchor["CBBAWithFuel"] if fuel else anchor["CBBA"])(cfg)
    solver.compatibility_mat = compat
    agents = [
        anchor["Agent"](
            agent_id=i,
            agent_type=int(at[i]),
            availability=float(prob.avail[i]),
            x=float(prob.agent_xyz[i, 0]),
            y=float(prob.agent_xyz[i, 1]),
            z=float(prob.agent_xyz[i, 2]),
            nom_velocity=float(prob.nom_vel[i]),
            fuel=float(prob.fuel[i]),
        )
        for i in range(prob.n_agents)
    ]
    tasks = [
        anchor["Task"](
            task_id=j,
            task_type=int(tt[j]),
            task_value=float(prob.value[j]),
            start_time=float(prob.start[j]),
            end_time=float(prob.end[j]),
            duration=float(prob.duration[j]),
            discount=float(prob.lam[j]),
            x=float(prob.task_xyz[j, 0]),
            y=float(prob.task_xyz[j, 1]),
            z=float(prob.task_xyz[j, 2]),
        )
        for j in range(prob.n_tasks)
    ]
    lo, hi = prob.task_xyz.min(axis=0), prob.task_xyz.max(axis=0)
    world = anchor["WorldInfo"](
        [float(lo[0]), float(hi[0])], [float(lo[1]), float(hi[1])], [float(lo[2]), float(hi[2])]
    )
    return solver, agents, tasks, world, compat


def run_anchor(prob: Problem, anchor: dict[str, Any]) -> dict[str, Any]:
    """Solve ``prob`` with the reference; CPU time and its paths, times, scores and winners."""
    solver, agents, tasks, world, _ = anchor_inputs(prob, anchor)
    t0 = time.process_time()
    paths, times = solver.solve(agents, tasks, world, prob.max_depth, time_window_flag=True)
    cpu = time.process_time() - t0
    return {
        "cpu_s": cpu,
        "paths": [list(map(int, p)) for p in paths],
        "times": [list(map(float, t)) for t in times],
        "scores": [list(map(float, s)) for s in solver.scores_list],
        "winners": [list(map(int, w)) for w in solver.winners_list],
    }


def run_ours(prob: Problem, mode: str, engine: str = "fast") -> dict[str, Any]:
    """Solve ``prob`` with :func:`masc.tasking.run_cbba`; CPU time and the same fields as :func:`run_anchor`."""
    t0 = time.process_time()
    res = run_cbba(prob, MitScore(), options=CbbaOptions(mode=mode), engine=engine)  # type: ignore[arg-type]
    cpu = time.process_time() - t0
    # the reference keeps a winner view per agent; after convergence every row is the same
    return {
        "cpu_s": cpu,
        "paths": [list(map(int, p.path)) for p in res.plans],
        "times": [list(map(float, p.times)) for p in res.plans],
        "scores": [list(map(float, p.scores)) for p in res.plans],
        "winners": res.winners.tolist(),
        "rounds": res.rounds,
        "converged": res.converged,
    }


def agreement(ours: dict[str, Any], ref: dict[str, Any]) -> dict[str, bool]:
    """Exact agreement field by field (floats compared with ``==``)."""
    return {k: ours[k] == ref[k] for k in ("paths", "times", "scores", "winners")}
