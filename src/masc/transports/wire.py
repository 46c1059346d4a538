"""What travels between the world process and the agent processes (see :mod:`masc.transports.keys`).

Each message is a frozen dataclass, pickled with protocol 5. Pickle carries the toolboxes' own typed messages
(:class:`~masc.comms.network.Message` with its payload dataclass) and reports unchanged, so the agent code is
the same in process and over zenoh. Pickle executes code when loading: a zenoh network carrying a run must be
one you trust (loopback by default; see docs/transports.md for several hosts).
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass
from typing import Any

from masc.comms.network import Message

PROTOCOL = 5


@dataclass(frozen=True)
class Ready:
    """An agent process is connected and subscribed to its step key."""

    agent: int
    pid: int


@dataclass(frozen=True)
class StepRequest:
    """Step ``k`` at time ``t`` (s): the agent's own state, its sensing and the messages the network delivered.

    ``want_report``: whether the world needs the agent's report in the reply (its runner listens to reports)."""

    k: int
    t: float
    own: Any
    sensed: Any
    inbox: list[Message]
    want_report: bool


@dataclass(frozen=True)
class StepReply:
    """Agent ``agent``'s answer to step ``k``: its command, its outbox, (when asked) its typed report, and how
    long its ``act`` and ``report`` took: ``act_s`` wall time, ``act_cpu_s`` the process's CPU time, s (the
    transport's overhead is the rest of a step's wait)."""

    agent: int
    k: int
    command: Any
    outbox: list[Message]
    report: Any
    act_s: float = 0.0
    act_cpu_s: float = 0.0


@dataclass(frozen=True)
class AgentError:
    """The agent's ``act`` or ``report`` raised at step ``k``; the process ends after sending this."""

    agent: int
    k: int
    reason: str


@dataclass(frozen=True)
class Finish:
    """The run is over: send the agent's final memory (``FinalState``) and exit."""


@dataclass(frozen=True)
class FinalState:
    """The agent object as it is at the end of the run (pickled once more, inside ``blob``)."""

    agent: int
    blob: bytes


@dataclass(frozen=True)
class Telemetry:
    """What an outside program (a ground station, a logger) hears: the agent's report after step ``k``."""

    agent: int
    k: int
    t: float
    own: Any
    report: Any


def encode(message: Any) -> bytes:
    return pickle.dumps(message, protocol=PROTOCOL)


def decode(payload: bytes) -> Any:
    return pickle.loads(payload)
