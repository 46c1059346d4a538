"""The one loop with every agent in its own OS process, over zenoh, in lockstep.

The world process (the caller's) keeps everything :func:`masc.runtime.loop.run_loop` keeps: the world (vehicles,
sensing, world events), the network model, the hooks (recording, reports, stop). Each agent runs in a process
of its own (:mod:`masc.transports.agent_process`, started with multiprocessing's ``spawn``) that holds its
node and nothing else. Per control step k the order is run_loop's::

    events   world.begin_step(k, t)
    deliver  inbox_i = network.deliver(k)
    sense    publish (k, t, own_i, sensed_i, inbox_i) on masc/<run>/agent/<i>/step      every live agent
    act      wait for (command_i, outbox_i, report_i) on masc/<run>/agent/<i>/command   every live agent
    report   hooks.reports(k, t, reports)
    send     network.send(k, outboxes, world.positions())
    step     world.apply(commands, dt)
    record, stop   as run_loop

The world advances step k only when every live agent's step-k answer has arrived (lockstep), and the network
model decides every delivery exactly as in process, so a run gives the in-process results for the same seed.
Agent-to-agent messages travel agent -> world -> agent over zenoh; the world relays them because the network
model, the only code that sees every position, decides who hears what.

Faults: an agent whose process exits (killed, crashed), whose ``act`` raises, or that does not answer within
``step_timeout_s`` is failed from that step on (``network.fail``, as a scheduled failure event would): it no
longer acts, sends or receives, its command is ``None``, and the result lists it in ``faults``. Every agent
process is ended when the run ends, raises or is interrupted.

At the end of a run every agent process still running sends its final memory, which replaces the world
process's copy of the agent (``vars(agent).update(...)``): a runner that reads agents after the loop (the
safety layer's counters) sees what it would in process. A lost agent's copy keeps its state at the start.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import secrets
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields
from multiprocessing.process import BaseProcess
from typing import Any

import masc.transports.keys as keys
import masc.transports.wire as wire
from masc.comms.network import Links, Message
from masc.runtime.contract import AgentNode
from masc.runtime.loop import AgentFault, Hooks, LoopFn, LoopResult, check_loop_arguments
from masc.runtime.world import World
from masc.transports.agent_process import agent_main
from masc.transports.session import TransportError, open_session, resolve_listen

POLL_S = 0.05
"""While waiting, how often the world looks for agent processes that have exited, s."""


@dataclass(frozen=True)
class LockstepSettings:
    """Endpoints and deadlines of a lockstep run (the scenario's ``runtime.zenoh`` block).

    listen : the world's endpoint (port 0: a free one); agent processes connect to it
    connect : further endpoints for the world (a zenoh router, for outside programs on other hosts)
    run_id : the ``<run>`` of every key expression; empty: random
    step_timeout_s : an agent that has not answered a step within this is failed
    start_timeout_s : time for every agent process to start, connect and subscribe
    resend_after_s : a step request not answered within this is sent again (the agent answers it once)
    finish_timeout_s : time for the agents' final memories at the end
    """

    listen: str = "tcp/127.0.0.1:0"
    connect: tuple[str, ...] = ()
    run_id: str = ""
    step_timeout_s: float = 600.0
    start_timeout_s: float = 120.0
    resend_after_s: float = 2.0
    finish_timeout_s: float = 60.0

    def __post_init__(self) -> None:
        for name in ("step_timeout_s", "start_timeout_s", "resend_after_s", "finish_timeout_s"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")

    @classmethod
    def from_mapping(cls, settings: Mapping[str, Any]) -> LockstepSettings:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(settings) - known)
        if unknown:
            raise ValueError(f"unknown zenoh settings {unknown} (known: {sorted(known)})")
        values = dict(settings)
        if "connect" in values:
            values["connect"] = tuple(values["connect"])
        return cls(**values)


@dataclass
class LockstepStats:
    """Where a lockstep run's time went (for the benchmark), s.

    start_s : starting the agent processes until every one is connected
    exchange_s : per step, from publishing the first request to the last answer
    act_s : per step, the longest ``act`` (+ ``report``) of the agents (they act in parallel)
    act_cpu_s : per step, the agents' ``act`` (+ ``report``) CPU times added up (their work)
    answers : per step, how many agents answered
    finish_s : collecting the final memories and ending the processes
    """

    start_s: float = 0.0
    exchange_s: list[float] = field(default_factory=list)
    act_s: list[float] = field(default_factory=list)
    act_cpu_s: list[float] = field(default_factory=list)
    answers: list[int] = field(default_factory=list)
    finish_s: float = 0.0

    def overhead_per_step_s(self) -> float:
        """The mean of (exchange - longest act): what the transport adds to a step beyond the agents' work."""
        if not self.exchange_s:
            return 0.0
        return sum(e - a for e, a in zip(self.exchange_s, self.act_s, strict=True)) / len(self.exchange_s)

    def overhead_on_cores_per_step_s(self, cores: int) -> float:
        """The mean of (exchange - the least time the agents' work needs on ``cores`` cores): their CPU time
        spread over the cores (with more agents than cores they wait for a core in turn)."""
        if not self.exchange_s:
            return 0.0
        need = [w / min(cores, max(1, n)) for w, n in zip(self.act_cpu_s, self.answers, strict=True)]
        return sum(e - x for e, x in zip(self.exchange_s, need, strict=True)) / len(self.exchange_s)


def lockstep_loop(settings: LockstepSettings | None = None, stats: LockstepStats | None = None) -> LoopFn:
    """A loop with :func:`~masc.runtime.loop.run_loop`'s signature that runs over zenoh with ``settings``
    (``stats``, when given, collects where the time went)."""
    chosen = settings or LockstepSettings()

    def loop(
        world: World,
        agents: Sequence[AgentNode],
        network: Links,
        dt: float,
        n_steps: int,
        hooks: Hooks | None = None,
    ) -> LoopResult:
        return run_lockstep(world, agents, network, dt, n_steps, hooks, chosen, stats)

    return loop


def run_lockstep(
    world: World,
    agents: Sequence[AgentNode],
    network: Links,
    dt: float,
    n_steps: int,
    hooks: Hooks | None = None,
    settings: LockstepSettings | None = None,
    stats: LockstepStats | None = None,
) -> LoopResult:
    """Run at most ``n_steps`` steps of period ``dt`` (s) with agent i in its own process driving vehicle i."""
    check_loop_arguments(world, agents, network, dt, n_steps)
    hooks = hooks or Hooks()
    settings = settings or LockstepSettings()
    n = len(agents)
    want_reports = hooks.reports is not None
    report_every = max(1, n_steps // 100)
    run = settings.run_id or secrets.token_hex(4)
    listen = resolve_listen(settings.listen)
    session = open_session(listen=[listen], connect=settings.connect)
    try:
        team = AgentTeam(session, run, n, settings)
    except BaseException:
        session.close()
        raise
    faults: list[AgentFault] = []
    steps, stopped, finished = n_steps, False, False
    stats = stats if stats is not None else LockstepStats()
    try:
        began = time.perf_counter()
        team.start(agents, listen)
        stats.start_s = time.perf_counter() - began
        for k in range(n_steps):
            t = k * dt
            world.begin_step(k, t)
            inboxes = network.deliver(k)
            observed = [(i, world.own(i), world.sense(t, i)) for i in range(n) if network.alive[i]]
            asked: dict[int, bytes] = {}
            began = time.perf_counter()  # the exchange: encoding, zenoh both ways, the agents' work, decoding
            for i, own, sensed in observed:
                asked[i] = wire.encode(wire.StepRequest(k, t, own, sensed, inboxes[i], want_reports))
                team.request(i, asked[i])
            replies, lost = team.collect(k, asked)
            stats.exchange_s.append(time.perf_counter() - began)
            stats.act_s.append(max((r.act_s for r in replies.values()), default=0.0))
            stats.act_cpu_s.append(sum(r.act_cpu_s for r in replies.values()))
            stats.answers.append(len(replies))
            for i in sorted(lost):
                network.fail(i)
                faults.append(AgentFault(agent=i, step=k, t_s=t, reason=lost[i]))
            commands: list[Any] = [replies[i].command if i in replies else None for i in range(n)]
            outboxes: list[list[Message]] = [replies[i].outbox if i in replies else [] for i in range(n)]
            if hooks.reports is not None:
                hooks.reports(k, t, [replies[i].report if i in replies else None for i in range(n)])
            network.send(k, outboxes, world.positions())
            world.apply(commands, dt)
            if hooks.record is not None:
                hooks.record(k, t + dt, commands)
            if hooks.progress is not None and (k % report_every == 0 or k == n_steps - 1):
                hooks.progress((k + 1) / n_steps)
            if hooks.stop is not None and hooks.stop(k, t + dt):
                steps, stopped = k + 1, True
                break
        finished = True
        began = time.perf_counter()
        team.finish(agents)
    finally:
        try:
            team.end(grace_s=2.0 if finished else 0.0)
        finally:
            session.close()
    stats.finish_s = time.perf_counter() - began
    return LoopResult(steps=steps, stopped=stopped, faults=tuple(faults))


class AgentTeam:
    """The agent processes of one run, seen from the world process: start, ask, collect, finish, end."""

    def __init__(self, session: Any, run: str, n: int, settings: LockstepSettings) -> None:
        self.session = session
        self.run = run
        self.n = n
        self.settings = settings
        self.procs: list[BaseProcess] = []
        self.running: set[int] = set()
        self._replies: queue.SimpleQueue[bytes] = queue.SimpleQueue()
        self._ready: queue.SimpleQueue[bytes] = queue.SimpleQueue()
        self._finals: queue.SimpleQueue[bytes] = queue.SimpleQueue()
        put = _enqueue
        self._subs = [
            session.declare_subscriber(keys.command(run, "*"), put(self._replies)),
            session.declare_subscriber(keys.ready(run, "*"), put(self._ready)),
            session.declare_subscriber(keys.final(run, "*"), put(self._finals)),
        ]
        self._step_pubs = [session.declare_publisher(keys.step(run, i)) for i in range(n)]

    def start(self, agents: Sequence[AgentNode], endpoint: str) -> None:
        """Start one process per agent and wait until each is connected and subscribed."""
        blobs = []
        for i, agent in enumerate(agents):
            try:
                blobs.append(wire.encode(agent))
            except Exception as err:
                raise TransportError(
                    f"agent {i} ({type(agent).__name__}) cannot be sent to its process: {err}"
                ) from None
        ctx = mp.get_context("spawn")
        for i, blob in enumerate(blobs):
            proc = ctx.Process(
                target=agent_main, args=(i, self.run, endpoint, blob, os.getpid()), name=f"masc-agent-{i}", daemon=True
            )
            proc.start()
            self.procs.append(proc)
        pending = set(range(self.n))
        deadline = time.monotonic() + self.settings.start_timeout_s
        while pending:
            try:
                msg = wire.decode(self._ready.get(timeout=POLL_S))
            except queue.Empty:
                for i in sorted(pending):
                    if self.procs[i].exitcode is not None:
                        raise TransportError(
                            f"agent {i}'s process exited with code {self.procs[i].exitcode} before it connected"
                        ) from None
                if time.monotonic() > deadline:
                    raise TransportError(
                        f"agents {sorted(pending)} did not connect within runtime.zenoh.start_timeout_s = "
                        f"{self.settings.start_timeout_s} s"
                    ) from None
                continue
            if isinstance(msg, wire.Ready):
                pending.discard(msg.agent)
        self.running = set(range(self.n))

    def request(self, i: int, payload: bytes) -> None:
        self._step_pubs[i].put(payload)

    def collect(self, k: int, asked: Mapping[int, bytes]) -> tuple[dict[int, wire.StepReply], dict[int, str]]:
        """Every asked agent's answer to step ``k``, and why each of the others is lost."""
        replies: dict[int, wire.StepReply] = {}
        lost: dict[int, str] = {}
        pending = set(asked)
        started = time.monotonic()
        resend_at = started + self.settings.resend_after_s
        while pending:
            try:
                msg = wire.decode(self._replies.get(timeout=POLL_S))
            except queue.Empty:
                for i in sorted(pending):
                    code = self.procs[i].exitcode
                    if code is not None:
                        lost[i] = f"agent process exited with code {code}"
                pending -= set(lost)
                now = time.monotonic()
                if now - started > self.settings.step_timeout_s:
                    for i in pending:
                        lost[i] = f"no answer to step {k} within {self.settings.step_timeout_s} s"
                    pending.clear()
                elif now >= resend_at:
                    for i in pending:
                        self.request(i, asked[i])
                    resend_at = now + self.settings.resend_after_s
                continue
            if not isinstance(msg, wire.StepReply | wire.AgentError) or msg.k != k or msg.agent not in pending:
                continue  # a repeated answer, or one from an agent already lost
            pending.discard(msg.agent)
            if isinstance(msg, wire.StepReply):
                replies[msg.agent] = msg
            else:
                lost[msg.agent] = f"the agent raised at step {k}: {msg.reason}"
        for i in lost:
            self.running.discard(i)
            _end(self.procs[i], grace_s=0.0)
        return replies, lost

    def finish(self, agents: Sequence[AgentNode]) -> None:
        """Ask every running agent for its final memory and adopt it into the world process's agent objects."""
        for i in sorted(self.running):
            self.request(i, wire.encode(wire.Finish()))
        pending = set(self.running)
        deadline = time.monotonic() + self.settings.finish_timeout_s
        while pending and time.monotonic() < deadline:
            try:
                msg = wire.decode(self._finals.get(timeout=POLL_S))
            except queue.Empty:
                pending = {i for i in pending if self.procs[i].exitcode is None}
                continue
            if isinstance(msg, wire.FinalState) and msg.agent in pending:
                pending.discard(msg.agent)
                _adopt(agents[msg.agent], wire.decode(msg.blob))

    def end(self, grace_s: float) -> None:
        """End every agent process: wait ``grace_s`` for them to exit, then terminate, then kill."""
        deadline = time.monotonic() + grace_s
        for proc in self.procs:
            proc.join(max(0.0, deadline - time.monotonic()))
        for proc in self.procs:
            if proc.exitcode is None:
                proc.terminate()
        for proc in self.procs:
            _end(proc, grace_s=1.0)
        self.running.clear()
        for sub in self._subs:
            sub.undeclare()
        for pub in self._step_pubs:
            pub.undeclare()


def _enqueue(q: queue.SimpleQueue[bytes]) -> Any:
    def put(sample: Any) -> None:
        q.put(sample.payload.to_bytes())

    return put


def _end(proc: BaseProcess, grace_s: float) -> None:
    """Make sure ``proc`` has exited: join, terminate, kill (each bounded)."""
    if proc.exitcode is None and grace_s > 0:
        proc.join(grace_s)
    if proc.exitcode is None:
        proc.terminate()
        proc.join(1.0)
    if proc.exitcode is None:
        proc.kill()
        proc.join(1.0)


def _adopt(target: Any, final: Any) -> None:
    """Give the world's copy of an agent the memory its process ended with."""
    if type(final) is type(target) and hasattr(target, "__dict__"):
        vars(target).update(vars(final))
