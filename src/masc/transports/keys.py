"""Key expressions of a run over zenoh: the public interface of the transport.

Every key starts with ``masc/<run>``, where ``<run>`` is the scenario's ``runtime.zenoh.run_id`` (a random hex
string when it is empty). ``<i>`` is the agent's index (0 .. n-1). Payloads are pickled (protocol 5) frozen
dataclasses of :mod:`masc.transports.wire`: an outside program that reads them needs ``masc`` importable.

================================  ===========  =========================================================
key                               publisher    payload
================================  ===========  =========================================================
``masc/<run>/agent/<i>/ready``    agent i      :class:`~masc.transports.wire.Ready`, until its first step
``masc/<run>/agent/<i>/step``     world        :class:`~masc.transports.wire.StepRequest` (or ``Finish``)
``masc/<run>/agent/<i>/command``  agent i      :class:`~masc.transports.wire.StepReply` (or ``AgentError``)
``masc/<run>/agent/<i>/final``    agent i      :class:`~masc.transports.wire.FinalState` after ``Finish``
``masc/<run>/telemetry/<i>``      agent i      :class:`~masc.transports.wire.Telemetry` after each step
================================  ===========  =========================================================

Telemetry is published only while someone subscribes to it (``masc/*/telemetry/*`` hears every run).
"""

from __future__ import annotations

ROOT = "masc"


def agent_key(run: str, i: int | str, leaf: str) -> str:
    """``masc/<run>/agent/<i>/<leaf>`` (``i`` may be ``*``)."""
    return f"{ROOT}/{run}/agent/{i}/{leaf}"


def ready(run: str, i: int | str) -> str:
    return agent_key(run, i, "ready")


def step(run: str, i: int | str) -> str:
    return agent_key(run, i, "step")


def command(run: str, i: int | str) -> str:
    return agent_key(run, i, "command")


def final(run: str, i: int | str) -> str:
    return agent_key(run, i, "final")


def telemetry(run: str, i: int | str) -> str:
    """``masc/<run>/telemetry/<i>``; ``telemetry("*", "*")`` is every agent of every run."""
    return f"{ROOT}/{run}/telemetry/{i}"
