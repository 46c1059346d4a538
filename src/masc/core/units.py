"""Physical constants and unit conversions.

Quantities carry their unit in their name (``range_m``, ``turn_rate_max_deg_s``); angles inside the algorithms
are radians, angles in scenarios are degrees where the seed uses degrees.
"""

from __future__ import annotations

import math

G0_M_S2 = 9.80665
"""Standard gravity, m/s^2."""

DEG = math.pi / 180.0
"""Radians per degree: ``angle_rad = angle_deg * DEG``."""

RHO0_KG_M3 = 1.225
"""Sea-level air density of the standard atmosphere, kg/m^3."""


def deg2rad(x: float) -> float:
    return x * DEG


def rad2deg(x: float) -> float:
    return x / DEG
