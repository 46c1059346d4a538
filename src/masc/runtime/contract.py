"""The agent contract: a decision from what the agent could know, and a typed report of what others may see.

An agent node is ``act(t, own, sensed, inbox) -> (command, outbox)``: ``own`` is its own vehicle state,
``sensed`` what its own sensors measured, ``inbox`` the messages the network delivered. It holds its own memory
but no handle to the world or to another agent, so the same node runs in the simulator and as its own process.

What a runner, a plot or a ground station needs from an agent comes through ``report()``: a frozen dataclass
(the agent's telemetry) built from the agent's own memory. Nothing outside an agent reads its attributes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Protocol, runtime_checkable

from masc.comms.network import Message


class AgentNode(Protocol):
    """The contract of an agent: a pure decision from what it could know, plus its own memory."""

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        """Return this step's command for its own vehicle and the messages to send."""
        ...


@runtime_checkable
class ReportingNode(Protocol):
    """An agent node that also publishes typed telemetry after each decision."""

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]: ...

    def report(self) -> Any:
        """A frozen dataclass: what this agent lets a runner, a plot or a ground station see, now."""
        ...


def report_methods(agents: Sequence[Any]) -> list[Callable[[], Any] | None]:
    """Each agent's bound ``report`` method, or ``None`` for an agent that publishes no reports."""
    return [getattr(agent, "report", None) if isinstance(agent, ReportingNode) else None for agent in agents]
