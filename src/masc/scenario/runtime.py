"""The ``runtime:`` block: which transport carries a run's observations, commands and messages.

``transport: inprocess`` (the default) runs every agent in the simulator's process; ``transport: zenoh`` runs
every agent as its own OS process that talks to the world process over eclipse-zenoh, in lockstep (the same
results as in process for the same seed; see docs/transports.md).
"""

from __future__ import annotations

import re
from typing import Any, Literal

from pydantic import Field, field_validator

from masc.scenario.base import StrictModel

ENDPOINT_PATTERN = r"^(tcp|udp|tls|quic)/(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.-]+):[0-9]{1,5}$"


class ZenohSettings(StrictModel):
    """Where the world process listens, what it connects to, and how long it waits for an agent process."""

    listen: str = Field(
        "tcp/127.0.0.1:0",
        pattern=ENDPOINT_PATTERN,
        description="Endpoint the world process listens on (port 0: a free port); agent processes connect to it",
    )
    connect: list[str] = Field(
        default_factory=list,
        max_length=16,
        description="More endpoints for the world to connect to, e.g. a zenoh router (tcp/10.0.0.2:7447)",
    )
    run_id: str = Field(
        "",
        pattern=r"^[A-Za-z0-9_-]{0,64}$",
        description="Key-expression segment of this run (masc/<run_id>/...); empty: a random one",
    )
    step_timeout_s: float = Field(
        600.0,
        gt=0,
        le=3600,
        description="An agent process that has not answered a step within this is failed, s (one that exits is "
        "failed at once): room for on-board planning on a loaded machine",
    )
    start_timeout_s: float = Field(
        120.0, gt=0, le=3600, description="Time for every agent process to start and connect, s"
    )

    @field_validator("connect")
    @classmethod
    def _endpoints(cls, value: list[str]) -> list[str]:
        for i, ep in enumerate(value):
            if not re.match(ENDPOINT_PATTERN, ep):
                raise ValueError(f"[{i}] {ep!r} is not an endpoint like tcp/127.0.0.1:7447")
        return value


class RuntimeBlock(StrictModel):
    """How a run's agents are hosted."""

    transport: Literal["inprocess", "zenoh"] = Field(
        "inprocess", description="inprocess: one process; zenoh: one OS process per agent, lockstep over zenoh"
    )
    zenoh: ZenohSettings = Field(default_factory=ZenohSettings, description="Settings of the zenoh transport")

    def settings(self) -> dict[str, Any]:
        """The chosen transport's settings, as :func:`masc.runtime.transport.transport_loop` takes them."""
        return self.zenoh.model_dump() if self.transport == "zenoh" else {}
