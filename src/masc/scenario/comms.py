"""The ``comms:`` block: UAV-to-UAV radio links, spelled the same in every toolbox's scenario.

A toolbox takes the block whole (:func:`comms_field` sets only its default range) and builds its network model
from it (:meth:`Comms.network_params`, :meth:`Comms.silence`), so a range, a loss rate, a delay or a silent radio
means the same in formation, search, coverage and tasking. A UAV's failure is not a property of its radio and
stays with the toolbox's world events; a link budget in bits per second is not modelled (a message costs its
wire size in the counts, never time).
"""

from __future__ import annotations

from typing import Any

from pydantic import Field

from masc.comms.network import Network, NetworkParams
from masc.scenario.base import StrictModel


class Comms(StrictModel):
    """Radio links between UAVs."""

    range_m: float = Field(3000.0, gt=0, description="Largest link distance, m")
    loss_prob: float = Field(0.0, ge=0, lt=1, description="Probability that one delivery is lost")
    delay_steps: int = Field(0, ge=0, le=100, description="Extra delay of every message, control steps")
    silent_uavs: list[int] = Field(
        default_factory=list, max_length=100, description="UAVs whose radio is silent all run (they still fly)"
    )

    def network_params(self) -> NetworkParams:
        return NetworkParams(range_m=self.range_m, loss_prob=self.loss_prob, delay_steps=self.delay_steps)

    def silence(self, network: Network) -> Network:
        """Silence the radios of ``silent_uavs`` on ``network`` (returned, for chaining)."""
        for i in self.silent_uavs:
            network.silence(i)
        return network

    def uav_problems(self, n_uavs: int, count_field: str) -> list[str]:
        """What is wrong with ``silent_uavs`` for a team of ``n_uavs`` (0-based indices; ``count_field`` names the
        scenario's team size in the message)."""
        bad = [i for i in self.silent_uavs if not 0 <= i < n_uavs]
        if bad:
            return [f"comms.silent_uavs: no UAV {bad[0]} ({count_field} = {n_uavs}; UAVs are numbered from 0)"]
        return []


def comms_field(range_m: float, **defaults: Any) -> Any:
    """The ``comms`` field of a toolbox's scenario, with the toolbox's default range (and other defaults)."""
    return Field(
        default_factory=lambda: Comms(range_m=range_m, **defaults),
        description="Radio links between UAVs: range, loss, delay, silent radios",
    )
