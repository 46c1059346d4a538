"""The fixed-wing flight envelope shared by every vehicle model and checker.

Defaults are the SB-III limits the seed gives (Part I parameter list, Part IV constraint table): airspeed
12.4-16.4 m/s, forward acceleration <= 3 m/s^2, turn (yaw) rate <= 7.1 deg/s, bank within +-12 deg,
flight-path (climb) angle <= 13 deg up. The seed marks the lower bounds on acceleration (0) and climb angle
(0) "TBC"; we allow deceleration down to ``-a_max`` and descent down to ``-gamma_max`` so that an altitude
command below the current height can be met.
"""

from __future__ import annotations

from dataclasses import dataclass

from masc.core.units import DEG


@dataclass(frozen=True)
class FixedWingLimits:
    """Envelope of a fixed-wing UAV (SI units; angles in degrees as in the seed)."""

    v_min_m_s: float = 12.4
    v_max_m_s: float = 16.4
    a_max_m_s2: float = 3.0
    yaw_rate_max_deg_s: float = 7.1
    bank_max_deg: float = 12.0
    climb_angle_max_deg: float = 13.0

    def __post_init__(self) -> None:
        if not 0 < self.v_min_m_s <= self.v_max_m_s:
            raise ValueError("need 0 < v_min_m_s <= v_max_m_s")
        for name in ("a_max_m_s2", "yaw_rate_max_deg_s", "bank_max_deg", "climb_angle_max_deg"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be > 0")

    @property
    def yaw_rate_max_rad_s(self) -> float:
        return self.yaw_rate_max_deg_s * DEG

    @property
    def bank_max_rad(self) -> float:
        return self.bank_max_deg * DEG

    @property
    def climb_angle_max_rad(self) -> float:
        return self.climb_angle_max_deg * DEG

    def min_turn_radius_m(self, v_m_s: float | None = None) -> float:
        """Smallest turn radius at airspeed ``v`` (default ``v_min``): ``v / r_max``."""
        v = self.v_min_m_s if v_m_s is None else v_m_s
        return v / self.yaw_rate_max_rad_s
