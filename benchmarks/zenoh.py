"""Agents as processes over zenoh (issue 18): lockstep against in process, 6-UAV coverage and 3-UAV search.

Run from a checkout::

    PYTHONPATH=src python benchmarks/zenoh.py [--seed 100]

Each default scenario (coverage: 6 UAVs, 600 s; search: 3 UAVs, up to 1800 s) runs twice on the same seed:
in process (``runtime.transport: inprocess``) and with every agent its own OS process in lockstep over zenoh on
loopback (``transport: zenoh``). Figures:

* identical: the time series and every metric that does not time the machine are equal (yes/no);
* overhead per step: the mean over steps of (request-to-last-answer wait - the longest agent's act), i.e.
  what the transport adds to a step beyond the agents' own work (serialisation, zenoh, waking 6 processes);
* overhead beyond the agents' work on the cores: the mean of (the wait - the agents' CPU time of the step
  spread over the machine's cores): with 6 agents on 2 cores they wait for a core in turn;
* agents' CPU: their ``act`` and ``report`` CPU times added up, in process and over zenoh (each agent process
  computes the plans that in process one cached computation serves to every agent);
* loop difference per step: (lockstep loop wall - in-process loop wall) / steps, everything included (the
  agents act in parallel over zenoh but each agent process plans its deployment itself, where in process one
  cached plan serves all);
* start: starting the agent processes until all are connected (spawn, imports, unpickling the agents);
* wall ratio: total run time over zenoh / in process;
* null (``--part null``): 6 agents that do nothing for 2,000 steps, in process and over zenoh: the loop's own
  cost per step, the transport's overhead without any agent work or machine-load-inflated acts;
* kill (``--part kill``, also in the default ``all``): the 6-UAV coverage over zenoh while an outside session
  follows agent 1's telemetry and kills its process (SIGKILL) once it reports t >= 300 s; the recovery (back to
  95 % coverage and held) after that failure, against the in-process run with UAV 1 failing at 300 s.

Targets: identical metrics; overhead <= 1 ms per step for 6 agents; wall ratio <= 2; after the kill, coverage
back at 95 % within 60 s, the bound of the in-process failure benchmark (benchmarks/coverage.py).
The machine has 2 cores shared with other work (its load average is printed and stored): timings vary with
that load. Reported on seed 100 (the scenarios' default seeds are 0, the development seeds).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path
from typing import Any

# this script's own folder comes first on the path and its name is the package's: drop it, so that
# `import zenoh` finds eclipse-zenoh (here and in the agent processes, which inherit the path)
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np  # noqa: E402

import masc.transports  # noqa: E402, F401  (registers zenoh; replaced below by an instrumented loop)
from masc.core.io import atomic_write_json  # noqa: E402
from masc.coverage.runner import simulate as simulate_coverage  # noqa: E402
from masc.runtime.loop import LoopFn  # noqa: E402
from masc.runtime.transport import register_transport  # noqa: E402
from masc.scenario.coverage import CoverageScenario  # noqa: E402
from masc.scenario.search import SearchScenario  # noqa: E402
from masc.search.runner import simulate as simulate_search  # noqa: E402
from masc.sim.registry import is_timing_metric, load_packaged_scenario  # noqa: E402
from masc.transports.lockstep import LockstepSettings, LockstepStats, lockstep_loop  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "zenoh.json"
OVERHEAD_TARGET_MS = 1.0
WALL_RATIO_TARGET = 2.0
RECOVERY_TARGET_S = 60.0
KILL_AT_S = 300.0
VICTIM = 1


class TimedAgent:
    """An in-process agent whose ``act`` and ``report`` are timed (as an agent process times its own)."""

    def __init__(self, inner: Any, clock: Timed) -> None:
        self.inner = inner
        self.clock = clock

    def act(self, *args: Any) -> Any:
        began = time.process_time()
        out = self.inner.act(*args)
        self.clock.act_cpu_s += time.process_time() - began
        return out

    def report(self) -> Any:
        began = time.process_time()
        rep = getattr(self.inner, "report", lambda: None)()
        self.clock.act_cpu_s += time.process_time() - began
        return rep


class Timed:
    """Wraps a loop to time it (the whole loop call, as the runner sees it); ``time_agents``: also the agents'
    ``act`` and ``report`` (in process; an agent process reports its own)."""

    def __init__(self, loop: LoopFn, time_agents: bool) -> None:
        self.loop = loop
        self.time_agents = time_agents
        self.wall_s = 0.0
        self.act_cpu_s = 0.0
        self.steps = 0

    def __call__(self, world: Any, agents: Any, *args: Any) -> Any:
        if self.time_agents:
            agents = [TimedAgent(a, self) for a in agents]
        began = time.perf_counter()
        result = self.loop(world, agents, *args)
        self.wall_s = time.perf_counter() - began
        self.steps = result.steps
        return result


def hosted(scenario: Any, transport: str) -> Any:
    return scenario.model_copy(update={"runtime": scenario.runtime.model_copy(update={"transport": transport})})


def figures(metrics: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in metrics.items() if not is_timing_metric(k)}


def series_of(kind: str, result: Any) -> dict[str, np.ndarray]:
    return result.arrays() if kind == "coverage" else result.series


def measure(kind: str, scenario: Any) -> dict[str, Any]:
    from masc.runtime.loop import run_loop

    simulate = simulate_coverage if kind == "coverage" else simulate_search
    runs: dict[str, Any] = {}
    timers: dict[str, Timed] = {}
    stats = LockstepStats()
    for transport in ("inprocess", "zenoh"):
        if transport == "inprocess":
            timers[transport] = Timed(run_loop, time_agents=True)
        else:
            timers[transport] = Timed(lockstep_loop(LockstepSettings(), stats), time_agents=False)
        timer = timers[transport]
        register_transport(transport, lambda settings, timer=timer: timer)
        began = time.perf_counter()
        runs[transport] = (simulate(hosted(scenario, transport)), time.perf_counter() - began)
    (ref, ref_wall), (got, got_wall) = runs["inprocess"], runs["zenoh"]
    a, b = series_of(kind, ref), series_of(kind, got)
    same_series = a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
    fa, fb = figures(ref.metrics), figures(got.metrics)
    same_metrics = fa == fb
    differing = sorted(k for k in fa.keys() | fb.keys() if fa.get(k) != fb.get(k))
    steps = timers["zenoh"].steps
    return {
        "n_agents": len(scenario_agents(kind, scenario)),
        "steps": steps,
        "identical": bool(same_series and same_metrics),
        "identical_series": bool(same_series),
        "identical_metrics": bool(same_metrics),
        "differing_metrics": differing,
        "overhead_ms_per_step": 1e3 * stats.overhead_per_step_s(),
        "overhead_ms_per_step_median": 1e3 * float(np.median(np.subtract(stats.exchange_s, stats.act_s))),
        "overhead_on_cores_ms_per_step": 1e3 * stats.overhead_on_cores_per_step_s(os.cpu_count() or 1),
        "agents_cpu_s": {"inprocess": timers["inprocess"].act_cpu_s, "zenoh": float(np.sum(stats.act_cpu_s))},
        "loop_difference_ms_per_step": 1e3 * (timers["zenoh"].wall_s - timers["inprocess"].wall_s) / max(1, steps),
        "start_s": stats.start_s,
        "finish_s": stats.finish_s,
        "loop_wall_s": {"inprocess": timers["inprocess"].wall_s, "zenoh": timers["zenoh"].wall_s},
        "wall_s": {"inprocess": ref_wall, "zenoh": got_wall},
        "wall_ratio": got_wall / ref_wall,
    }


class NullAgent:
    """An agent with no work: it holds still and broadcasts its position (the transport's cost alone)."""

    def __init__(self, me: int) -> None:
        self.me = me

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Any]) -> tuple[Any, list[Any]]:
        from masc.comms.network import Message

        return np.zeros(2), [Message(self.me, np.asarray(own[:2], dtype=float), t_sent=t)]


def null_run(n_agents: int = 6, steps: int = 2000) -> dict[str, Any]:
    """The loop's own cost per step with ``n_agents`` agents that do nothing: in process and over zenoh."""
    from masc.comms.network import Network
    from masc.runtime import ArrayWorld
    from masc.runtime.loop import run_loop

    walls = {}
    stats = LockstepStats()
    for transport, loop in (("inprocess", run_loop), ("zenoh", lockstep_loop(LockstepSettings(), stats))):
        world = ArrayWorld(np.zeros((n_agents, 2)), lambda s, c, h, rng: s + h * c, lambda s: s, None)
        began = time.perf_counter()
        loop(world, [NullAgent(i) for i in range(n_agents)], Network(n_agents), 0.1, steps)
        walls[transport] = time.perf_counter() - began
    loop_zenoh = walls["zenoh"] - stats.start_s - stats.finish_s
    return {
        "n_agents": n_agents,
        "steps": steps,
        "ms_per_step": {"inprocess": 1e3 * walls["inprocess"] / steps, "zenoh": 1e3 * loop_zenoh / steps},
        "overhead_ms_per_step": 1e3 * (loop_zenoh - walls["inprocess"]) / steps,
        "exchange_ms_median": 1e3 * float(np.median(stats.exchange_s)),
        "start_s": stats.start_s,
    }


def kill_run(scenario: CoverageScenario) -> dict[str, Any]:
    """Kill agent VICTIM's process once it reports t >= KILL_AT_S; recovery against a scheduled failure."""
    import multiprocessing as mp
    import signal

    import masc.transports.keys as keys
    import masc.transports.wire as wire
    from masc.runtime.loop import run_loop
    from masc.scenario.coverage import Failure
    from masc.transports.session import join_session, resolve_listen

    register_transport("inprocess", lambda settings: run_loop)
    register_transport("zenoh", masc.transports.zenoh_transport)
    scheduled = scenario.model_copy(update={"failures": [Failure(uav=VICTIM, t_s=KILL_AT_S)]})
    ref = simulate_coverage(hosted(scheduled, "inprocess")).metrics["recovery_time_s"][0]
    listen = resolve_listen("tcp/127.0.0.1:0")
    zenoh_block = scenario.runtime.zenoh.model_copy(update={"listen": listen, "run_id": "kill"})
    runtime = scenario.runtime.model_copy(update={"transport": "zenoh", "zenoh": zenoh_block})
    killed: dict[str, float] = {}

    def on_telemetry(sample: Any) -> None:
        tel = wire.decode(sample.payload.to_bytes())
        if tel.t >= KILL_AT_S and not killed:
            for proc in mp.active_children():
                if proc.name == f"masc-agent-{VICTIM}" and proc.pid is not None:
                    os.kill(proc.pid, signal.SIGKILL)
                    killed["t_s"] = tel.t

    outside = join_session(listen)
    try:
        sub = outside.declare_subscriber(keys.telemetry("kill", VICTIM), on_telemetry)
        metrics = simulate_coverage(scenario.model_copy(update={"runtime": runtime})).metrics
        sub.undeclare()
    finally:
        outside.close()
    lost = metrics["lost_agents"]
    got = metrics["recovery_time_s"][0] if metrics["recovery_time_s"] else None
    return {
        "killed_at_t_s": killed.get("t_s"),
        "lost_agents": lost,
        "recovery_s": None if got is None else got["recovery_s"],
        "lowest_coverage": None if got is None else got["lowest_coverage"],
        "in_process_scheduled_failure": {"t_s": KILL_AT_S, "recovery_s": ref["recovery_s"]},
        "final_coverage": metrics["final_coverage"],
    }


def scenario_agents(kind: str, scenario: Any) -> range:
    return range(scenario.n_uavs if kind == "coverage" else scenario.uavs.count)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=100, help="seed of both scenarios (report on 100-199)")
    parser.add_argument("--part", choices=("all", "lockstep", "null", "kill"), default="all")
    args = parser.parse_args()
    load_before = os.getloadavg()
    cases = {
        "coverage": load_packaged_scenario("coverage.yaml", CoverageScenario),
        "search": load_packaged_scenario("search.yaml", SearchScenario),
    }
    out: dict[str, Any] = {}
    for kind, scenario in cases.items() if args.part in ("all", "lockstep") else ():
        out[kind] = measure(kind, scenario.model_copy(update={"seed": args.seed}))
        r = out[kind]
        yes = {k: "yes" if r[k] else "no" for k in ("identical", "identical_series", "identical_metrics")}
        print(
            f"{kind:8s} {r['n_agents']} agents, {r['steps']} steps: identical {yes['identical']}"
            f" (series {yes['identical_series']}, metrics {yes['identical_metrics']}"
            f"{'' if r['identical_metrics'] else ', differing: ' + ', '.join(r['differing_metrics'])});"
            f" overhead {r['overhead_ms_per_step']:.3f} ms/step mean, {r['overhead_ms_per_step_median']:.3f} median"
            f", {r['overhead_on_cores_ms_per_step']:.3f} beyond the agents' work on {os.cpu_count()} cores"
            f" (target <= {OVERHEAD_TARGET_MS}); agents' CPU {r['agents_cpu_s']['inprocess']:.1f} s in process,"
            f" {r['agents_cpu_s']['zenoh']:.1f} s over zenoh;"
            f" loop difference {r['loop_difference_ms_per_step']:+.2f} ms/step; start {r['start_s']:.2f} s;"
            f" wall {r['wall_s']['inprocess']:.1f} s in process, {r['wall_s']['zenoh']:.1f} s over zenoh,"
            f" ratio {r['wall_ratio']:.2f} (target <= {WALL_RATIO_TARGET})",
            flush=True,
        )
    if args.part in ("all", "null"):
        z = out["null"] = null_run()
        print(
            f"null     {z['n_agents']} agents that do nothing, {z['steps']} steps: {z['ms_per_step']['inprocess']:.3f}"
            f" ms/step in process, {z['ms_per_step']['zenoh']:.3f} over zenoh (start excluded): overhead"
            f" {z['overhead_ms_per_step']:.3f} ms/step (target <= {OVERHEAD_TARGET_MS}), median exchange"
            f" {z['exchange_ms_median']:.3f} ms; start {z['start_s']:.2f} s",
            flush=True,
        )
    if args.part in ("all", "kill"):
        coverage = cases["coverage"]
        assert isinstance(coverage, CoverageScenario)
        k = out["kill"] = kill_run(coverage.model_copy(update={"seed": args.seed}))
        rec = k["recovery_s"]
        print(
            f"kill     agent {VICTIM} of 6 killed at t = {k['killed_at_t_s']} s, lost at"
            f" {[x['t_s'] for x in k['lost_agents']]} s: back to 95 % in"
            f" {'never' if rec is None else f'{rec:.1f} s'} (target <= {RECOVERY_TARGET_S});"
            f" in process, UAV {VICTIM} failing at {KILL_AT_S} s: {k['in_process_scheduled_failure']['recovery_s']} s",
            flush=True,
        )
    out["targets"] = {
        "overhead_ms_per_step": OVERHEAD_TARGET_MS,
        "wall_ratio": WALL_RATIO_TARGET,
        "recovery_after_kill_s": RECOVERY_TARGET_S,
    }
    out["machine"] = {
        "cpus": os.cpu_count(),
        "load_average_before": load_before,
        "load_average_after": os.getloadavg(),
        "python": platform.python_version(),
    }
    out["seed"] = args.seed
    if args.part != "all" and RESULTS.exists():  # one part: keep the other parts' last figures
        import json

        kept = json.loads(RESULTS.read_text(encoding="utf-8"))
        out = {**kept, **out, "machine": {**kept.get("machine", {}), args.part: out["machine"]}}
    atomic_write_json(RESULTS, out)
    print(f"load average {load_before[0]:.2f} before, {os.getloadavg()[0]:.2f} after; wrote {RESULTS}")


if __name__ == "__main__":
    main()
