"""The one run loop shared by every multi-agent toolbox.

Each control step k (time ``t = k dt``) does, in this order::

    events   world.begin_step(k, t)                       failures, wind, target motion
    deliver  inbox_i = network.deliver(k)                 what the network lets through to step k
    sense    sensed_i = world.sense(t, i)                 what agent i's own sensors measure
    act      command_i, outbox_i = agent_i.act(t, own_i, sensed_i, inbox_i)     (live agents only)
    report   hooks.reports(k, t, [agent_i.report()])      typed telemetry, for runners and plots
    send     network.send(k, outboxes, world.positions()) inbox_j for step k+1 (+ delay) decided now
    step     world.apply(commands, dt)                    vehicles move
    record   hooks.record(k, t + dt, commands)
    stop     hooks.stop(k, t + dt)                        the run may end early (all targets found, ...)

An agent node sees only ``own`` (its own vehicle state), ``sensed`` (its sensors) and ``inbox`` (messages that
the network delivered to it). It never receives the world or another agent's object: decentralisation by
construction. The network model is the only other code that sees every position.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from masc.comms.network import Links, Message
from masc.runtime.contract import AgentNode, report_methods
from masc.runtime.world import World

ProgressFn = Callable[[float], None]


@dataclass(frozen=True)
class Hooks:
    """Optional calls into the loop, each at its place in the step (see the module docstring).

    reports : ``(k, t, reports)`` after every agent has acted; ``reports[i]`` is agent i's typed report
        (``None`` for a dead agent or one without reports)
    record : ``(k, t_after, commands)`` after the vehicles moved
    stop : ``(k, t_after) -> bool``; True ends the run after step k
    progress : the completed fraction, at most about 100 times a run
    """

    reports: Callable[[int, float, list[Any]], None] | None = None
    record: Callable[[int, float, list[Any]], None] | None = None
    stop: Callable[[int, float], bool] | None = None
    progress: ProgressFn | None = None


@dataclass(frozen=True)
class AgentFault:
    """An agent that stopped answering during a run (its process died, crashed or missed its deadline).

    The loop fails the UAV from ``step`` on (``Network.fail``), as a scheduled failure event would: it no longer
    acts, sends or receives. ``t_s`` is the time of that step, ``reason`` says what happened."""

    agent: int
    step: int
    t_s: float
    reason: str


@dataclass(frozen=True)
class LoopResult:
    """How the loop ended: ``steps`` control steps were run; ``stopped`` is True when ``hooks.stop`` ended it;
    ``faults`` lists the agents that stopped answering (always empty in process: an agent there cannot die
    without ending the run)."""

    steps: int
    stopped: bool
    faults: tuple[AgentFault, ...] = ()


class LoopFn(Protocol):
    """Anything that runs the loop with :func:`run_loop`'s signature and semantics (a transport's loop)."""

    def __call__(
        self,
        world: World,
        agents: Sequence[AgentNode],
        network: Links,
        dt: float,
        n_steps: int,
        hooks: Hooks | None = None,
    ) -> LoopResult: ...


def run_loop(
    world: World,
    agents: Sequence[AgentNode],
    network: Links,
    dt: float,
    n_steps: int,
    hooks: Hooks | None = None,
) -> LoopResult:
    """Run at most ``n_steps`` control steps of period ``dt`` (s); agent i drives vehicle i of ``world``."""
    check_loop_arguments(world, agents, network, dt, n_steps)
    hooks = hooks or Hooks()
    report_every = max(1, n_steps // 100)
    reporters = report_methods(agents) if hooks.reports is not None else []
    for k in range(n_steps):
        t = k * dt
        world.begin_step(k, t)
        inboxes = network.deliver(k)
        commands: list[Any] = []
        outboxes: list[list[Message]] = []
        for i, agent in enumerate(agents):
            if not network.alive[i]:
                commands.append(None)
                outboxes.append([])
                continue
            sensed = world.sense(t, i)
            cmd, out = agent.act(t, world.own(i), sensed, inboxes[i])
            commands.append(cmd)
            outboxes.append(out)
        if hooks.reports is not None:
            alive = network.alive
            hooks.reports(k, t, [rep() if rep is not None and alive[i] else None for i, rep in enumerate(reporters)])
        network.send(k, outboxes, world.positions())
        world.apply(commands, dt)
        if hooks.record is not None:
            hooks.record(k, t + dt, commands)
        if hooks.progress is not None and (k % report_every == 0 or k == n_steps - 1):
            hooks.progress((k + 1) / n_steps)
        if hooks.stop is not None and hooks.stop(k, t + dt):
            return LoopResult(steps=k + 1, stopped=True)
    return LoopResult(steps=n_steps, stopped=False)


def check_loop_arguments(world: World, agents: Sequence[Any], network: Links, dt: float, n_steps: int) -> None:
    """The checks every loop makes before its first step (a transport's loop makes the same)."""
    if n_steps < 0 or not dt > 0:
        raise ValueError(f"need n_steps >= 0 and dt > 0, got n_steps={n_steps}, dt={dt}")
    n = len(agents)
    if world.n != n or network.n != n:
        raise ValueError(f"agents ({n}), world vehicles ({world.n}) and network size ({network.n}) must agree")
