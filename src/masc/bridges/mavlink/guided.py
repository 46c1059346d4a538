"""Position-target laws of the simulated autopilot: a point to fly to becomes the vehicle model's command.

The simulated vehicles (and the in-process reference flight that the bridge is compared with) turn a target
point ``p_t`` (ENU, m) and a speed ``s`` into the commands of the project's vehicle models.

*Fixed wing* (:mod:`masc.vehicles.guidance`, commands airspeed, altitude, yaw): fly to the point and circle it
clockwise at radius ``R`` (as ArduPlane loiters at a guided target). With ``d`` the horizontal distance to the
point and ``beta`` the bearing from the point to the vehicle::

    yaw_c = beta + 90 deg + 90 deg * clip((d - R) / (w R), -1, 1)

the clockwise tangent on the circle, turning to point straight at the centre when ``d >= (1 + w) R`` and straight
out when ``d <= (1 - w) R``; ``w = 0.5``. Altitude command: the target's height; airspeed: ``s``.

*Multirotor* (:mod:`masc.vehicles.quad`, commands velocity and yaw): go straight at the point, slowing so as to
stop on it::

    v_h = min(s, k_p d, sqrt(2 a_brake d)) * (p_t - p)_h / d,     v_z = clip(k_z (z_t - z), -v_down, v_up)

with ``a_brake`` half the model's horizontal acceleration limit, and yaw along the path while ``d > 2 m``.
"""

from __future__ import annotations

import math

import numpy as np

from masc.core.geometry import wrap_pi
from masc.vehicles import guidance, quad
from masc.vehicles.guidance import GuidanceParams
from masc.vehicles.quad import QuadParams

CIRCLE_BLEND = 0.5
QUAD_POSITION_GAIN_1_S = 0.8
QUAD_ALTITUDE_GAIN_1_S = 1.0


def loiter_radius_m(params: GuidanceParams, speed_m_s: float | None = None) -> float:
    """Default loiter radius: 1.25 times the tightest turn at the given airspeed (default ``v_max``)."""
    v = params.limits.v_max_m_s if speed_m_s is None else speed_m_s
    return 1.25 * v / params.limits.yaw_rate_max_rad_s


def plane_command(
    state: np.ndarray, target_xyz: np.ndarray, speed_m_s: float, radius_m: float
) -> tuple[float, float, float]:
    """(airspeed m/s, altitude m, yaw rad) toward and around ``target_xyz`` for one guidance-model state row."""
    dx = float(state[guidance.X]) - float(target_xyz[0])
    dy = float(state[guidance.Y]) - float(target_xyz[1])
    d = math.hypot(dx, dy)
    if d < 1e-6:
        yaw = float(state[guidance.PSI])
    else:
        beta = math.atan2(dx, dy)  # bearing from the target to the vehicle, clockwise from North
        blend = min(max((d - radius_m) / (CIRCLE_BLEND * radius_m), -1.0), 1.0)
        yaw = float(wrap_pi(beta + math.pi / 2.0 + blend * math.pi / 2.0))
    return speed_m_s, float(target_xyz[2]), yaw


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
