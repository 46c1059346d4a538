"""The body of one agent's OS process: receive a step, act, answer, until the world says finish.

The process holds one agent node (unpickled from what the world sent it at start) and nothing else of the run.
Per step it gets ``(t, own, sensed, inbox)`` on ``masc/<run>/agent/<i>/step``, calls
``act(t, own, sensed, inbox) -> (command, outbox)`` and, when asked, ``report()``, and answers on
``masc/<run>/agent/<i>/command``. A repeated request for a step it has answered gets the same answer again (the
world repeats a request it has waited long for), so a step is acted on exactly once.

It ends on ``Finish`` (after sending its final memory), when ``act`` raises (after sending the error), or when
its parent is gone (checked every :data:`PARENT_CHECK_S` while idle): no agent process outlives its world.
SIGINT is ignored: Ctrl-C in a terminal reaches the whole process group, and the world ends its agents itself.
"""

from __future__ import annotations

import os
import queue
import signal
import time
import traceback
from typing import Any

import masc.transports.keys as keys
import masc.transports.wire as wire
from masc.transports.session import join_session

PARENT_CHECK_S = 0.5
"""How often an idle agent process checks that its world process is still alive, s."""
READY_EVERY_S = 0.1
"""How often an agent process repeats its ``Ready`` until the first step arrives, s."""


def agent_main(agent_index: int, run: str, world_endpoint: str, agent_blob: bytes, parent_pid: int) -> None:
    """Run agent ``agent_index`` of run ``run`` until finished; ``agent_blob`` is the pickled agent node."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    agent = wire.decode(agent_blob)
    report = getattr(agent, "report", None)
    session = join_session(world_endpoint)
    inbox: queue.SimpleQueue[bytes] = queue.SimpleQueue()
    try:
        sub = session.declare_subscriber(keys.step(run, agent_index), lambda s: inbox.put(s.payload.to_bytes()))
        replies = session.declare_publisher(keys.command(run, agent_index))
        telemetry = session.declare_publisher(keys.telemetry(run, agent_index))
        ready = wire.encode(wire.Ready(agent_index, os.getpid()))
        raw = _first_request(session, keys.ready(run, agent_index), ready, inbox, parent_pid)
        last_k, last_reply = -1, b""
        while raw is not None:
            msg = wire.decode(raw)
            if isinstance(msg, wire.Finish):
                final = wire.FinalState(agent_index, wire.encode(agent))
                session.put(keys.final(run, agent_index), wire.encode(final))
                break
            if isinstance(msg, wire.StepRequest) and msg.k <= last_k:
                replies.put(last_reply)  # a repeated request: the same answer, not a second act
            elif isinstance(msg, wire.StepRequest):
                heard = bool(telemetry.matching_status.matching)
                answer, rep = _act(agent_index, agent, report, msg, heard)
                encoded = wire.encode(answer)
                replies.put(encoded)
                if isinstance(answer, wire.AgentError):
                    break
                last_k, last_reply = msg.k, encoded
                if heard:
                    telemetry.put(wire.encode(wire.Telemetry(agent_index, msg.k, msg.t, msg.own, rep)))
            raw = _next(inbox, parent_pid)
        del sub
    finally:
        session.close()


def _act(
    agent_index: int, agent: Any, report: Any, msg: wire.StepRequest, heard: bool
) -> tuple[wire.StepReply | wire.AgentError, Any]:
    """The agent's answer to one step (and its report, also when only telemetry listens), or its error."""
    began, began_cpu = time.perf_counter(), time.process_time()
    try:
        command, outbox = agent.act(msg.t, msg.own, msg.sensed, msg.inbox)
        rep = report() if report is not None and (msg.want_report or heard) else None
    except Exception as err:  # the agent's own fault: the world fails this UAV and goes on
        reason = f"{type(err).__name__}: {err}\n{traceback.format_exc(limit=8)}"
        return wire.AgentError(agent_index, msg.k, reason), None
    kept = rep if msg.want_report else None
    wall, cpu = time.perf_counter() - began, time.process_time() - began_cpu
    return wire.StepReply(agent_index, msg.k, command, list(outbox), kept, act_s=wall, act_cpu_s=cpu), rep


def _parent_alive(parent_pid: int) -> bool:
    return os.getppid() == parent_pid


def _next(inbox: queue.SimpleQueue[bytes], parent_pid: int) -> bytes | None:
    """The next request, or None once the world process is gone."""
    while True:
        try:
            return inbox.get(timeout=PARENT_CHECK_S)
        except queue.Empty:
            if not _parent_alive(parent_pid):
                return None


def _first_request(
    session: Any, ready_key: str, ready: bytes, inbox: queue.SimpleQueue[bytes], parent_pid: int
) -> bytes | None:
    """Announce ``Ready`` until the first request arrives (the world may not hear the first announcement)."""
    waited = 0.0
    while True:
        session.put(ready_key, ready)
        try:
            return inbox.get(timeout=READY_EVERY_S)
        except queue.Empty:
            waited += READY_EVERY_S
            if waited >= PARENT_CHECK_S:
                waited = 0.0
                if not _parent_alive(parent_pid):
                    return None
