"""The ``envelope:`` block: the fixed-wing flight envelope, spelled the same in every toolbox that flies one.

Its defaults are the SB-III limits of :class:`masc.vehicles.limits.FixedWingLimits` (the seed's parameter list
and constraint table), so the envelope is written once; a toolbox's runner takes :meth:`Envelope.limits`.
The seed's dpsimax (yaw rate) is ``turn_rate_max_deg_s`` here, as in every other block: in coordinated flight
the yaw rate is the turn rate.
"""

from __future__ import annotations

from pydantic import Field, model_validator

from masc.scenario.base import StrictModel
from masc.vehicles.limits import FixedWingLimits

_SBIII = FixedWingLimits()


class Envelope(StrictModel):
    """What the airframe can fly (defaults: SB-III)."""

    v_min_m_s: float = Field(_SBIII.v_min_m_s, gt=0, description="vmin: smallest airspeed, m/s")
    v_max_m_s: float = Field(_SBIII.v_max_m_s, gt=0, description="vmax: largest airspeed, m/s")
    a_max_m_s2: float = Field(_SBIII.a_max_m_s2, gt=0, description="amax: largest forward acceleration, m/s^2")
    turn_rate_max_deg_s: float = Field(
        _SBIII.yaw_rate_max_deg_s, ge=0.1, le=360, description="dpsimax: largest turn (yaw) rate, deg/s"
    )
    bank_max_deg: float = Field(_SBIII.bank_max_deg, gt=0, le=60, description="Largest bank angle, deg")
    climb_angle_max_deg: float = Field(
        _SBIII.climb_angle_max_deg, gt=0, le=60, description="Largest flight-path (climb) angle, deg"
    )

    @model_validator(mode="after")
    def _speeds_ordered(self) -> Envelope:
        if self.v_min_m_s > self.v_max_m_s:
            raise ValueError(f"v_min_m_s: {self.v_min_m_s} must not exceed v_max_m_s ({self.v_max_m_s})")
        return self

    def limits(self) -> FixedWingLimits:
        return FixedWingLimits(
            v_min_m_s=self.v_min_m_s,
            v_max_m_s=self.v_max_m_s,
            a_max_m_s2=self.a_max_m_s2,
            yaw_rate_max_deg_s=self.turn_rate_max_deg_s,
            bank_max_deg=self.bank_max_deg,
            climb_angle_max_deg=self.climb_angle_max_deg,
        )


ENVELOPE_MOVED = {
    name: f"envelope.{new} (the envelope block every fixed-wing toolbox shares)"
    for name, new in {
        "v_min_m_s": "v_min_m_s",
        "v_max_m_s": "v_max_m_s",
        "a_max_m_s2": "a_max_m_s2",
        "yaw_rate_max_deg_s": "turn_rate_max_deg_s",
        "turn_rate_max_deg_s": "turn_rate_max_deg_s",
        "bank_max_deg": "bank_max_deg",
        "climb_angle_max_deg": "climb_angle_max_deg",
    }.items()
}
"""Where each envelope field of the older scenarios lives now (for ``moved_fields``)."""
