"""Position-target laws of the simulated autopilot: a point to fly to becomes the vehicle model's command.

The simulated vehicles (and the in-process reference flight that the bridge is compared with) turn a target
point ``p_t`` (ENU, m) and a speed ``s`` into the commands of the project's vehicle models.

*Fixed wing* (:mod:`masc.vehicles.guidance`, commands airspeed, altitude, yaw): fly to the point and circle it
clockwise at radius ``R`` (as ArduPlane loiters at a guided target): :func:`masc.vehicles.guidance.plane_command`,
whose docstring gives the law (the tasking flights fly the same law in process).

*Multirotor* (:mod:`masc.vehicles.quad`, commands velocity and yaw): go straight at the point, slowing so as to
stop on it::

    v_h = min(s, k_p d, sqrt(2 a_brake d)) * (p_t - p)_h / d,     v_z = clip(k_z (z_t - z), -v_down, v_up)

with ``a_brake`` half the model's horizontal acceleration limit, and yaw along the path while ``d > 2 m``.
"""

from __future__ import annotations

import math

import numpy as np

from masc.vehicles import quad
from masc.vehicles.guidance import loiter_radius_m, plane_command
from masc.vehicles.quad import QuadParams

__all__ = ["loiter_radius_m", "plane_command", "quad_command"]

QUAD_POSITION_GAIN_1_S = 0.8
QUAD_ALTITUDE_GAIN_1_S = 1.0


def quad_command(
    state: np.ndarray, target_xyz: np.ndarray, speed_m_s: float, params: QuadParams
) -> tuple[float, float, float, float]:
    """(vE, vN, vU m/s, yaw rad) toward ``target_xyz`` for one quad-model state row."""
    ex = float(target_xyz[0]) - float(state[quad.X])
    ey = float(target_xyz[1]) - float(state[quad.Y])
    d = math.hypot(ex, ey)
    v_h = min(speed_m_s, QUAD_POSITION_GAIN_1_S * d, math.sqrt(params.a_h_max_m_s2 * d))
    vx, vy = (v_h * ex / d, v_h * ey / d) if d > 1e-6 else (0.0, 0.0)
    vz = min(
        max(QUAD_ALTITUDE_GAIN_1_S * (float(target_xyz[2]) - float(state[quad.H])), -params.v_down_max_m_s),
        params.v_up_max_m_s,
    )
    yaw = math.atan2(ex, ey) if d > 2.0 else float(state[quad.PSI])
    return vx, vy, vz, yaw
