"""Reduced guidance model of a fixed-wing UAV, for fast runs of many vehicles.

The autopilot follows the seed's three commands (airspeed ``v_c``, altitude ``h_c``, yaw ``psi_c``) through
first-order lags, saturated by the envelope of :class:`~masc.vehicles.limits.FixedWingLimits`:

    dv/dt   = clip((v_c' - v) / tau_v, -a_max, a_max),            v_c' = clip(v_c, v_min, v_max)
    r_d     = clip(wrap(psi_c - psi) / tau_psi, -r_max, r_max)     (desired turn rate)
    phi_d   = clip(atan(v r_d / g), -phi_max, phi_max)             (coordinated-turn bank)
    dphi/dt = (phi_d - phi) / tau_phi
    dpsi/dt = clip(g tan(phi) / v, -r_max, r_max)                  (turn rate from bank)
    dh/dt   = clip((h_c - h) / tau_h, -v sin(gamma_max), v sin(gamma_max)),   gamma = asin(dh/dt / v)
    dx/dt   = v cos(gamma) sin(psi) + w_x,   dy/dt = v cos(gamma) cos(psi) + w_y

x East, y North, h up; yaw clockwise from North. Wind ``w = (w_x, w_y)`` (m/s) moves the vehicle over the
ground; airspeed is relative to the air. Integration is explicit Euler with the bank lag solved exactly
(``phi += (phi_d - phi)(1 - exp(-dt/tau_phi))``), stable for any ``dt``; use ``dt <= 0.5 s``.

State columns: ``x, y, h, v, psi, phi, gamma`` (m, m, m, m/s, rad, rad, rad); command columns
``airspeed, altitude, yaw`` (m/s, m, rad). No randomness: ``rng`` is accepted for the common signature.

Flying to a point (:func:`plane_command`, the guided law of the simulated autopilot and of the tasking
flights): fly to the point and circle it clockwise at radius ``R`` (as ArduPlane loiters at a guided target).
With ``d`` the horizontal distance to the point and ``beta`` the bearing from the point to the vehicle::

    yaw_c = beta + 90 deg + 90 deg * clip((d - R) / (w R), -1, 1)

the clockwise tangent on the circle, turning to point straight at the centre when ``d >= (1 + w) R`` and
straight out when ``d <= (1 - w) R``; ``w = 0.5``. Altitude command: the point's height; airspeed: as asked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from masc.core.geometry import wrap_pi
from masc.core.units import G0_M_S2
from masc.vehicles.limits import FixedWingLimits

X, Y, H, V, PSI, PHI, GAMMA = range(7)
STATE_FIELDS = ("x", "y", "h", "v", "psi", "phi", "gamma")
AIRSPEED, ALTITUDE, YAW = range(3)
COMMAND_FIELDS = ("airspeed", "altitude", "yaw")
CIRCLE_BLEND = 0.5  # w of the circling law (module docstring)


@dataclass(frozen=True)
class GuidanceParams:
    """Envelope plus autopilot time constants (s). Lags are typical of small fixed-wing autopilots."""

    limits: FixedWingLimits = field(default_factory=FixedWingLimits)
    tau_v_s: float = 2.0
    tau_psi_s: float = 1.5
    tau_phi_s: float = 0.5
    tau_h_s: float = 4.0


def initial_state(
    x: np.ndarray, y: np.ndarray, h: np.ndarray | float, v: np.ndarray | float, psi: np.ndarray | float
) -> np.ndarray:
    """State array (n, 7) for level, wings-level flight at the given positions, airspeeds and yaws."""
    x = np.asarray(x, dtype=float)
    n = x.shape[0]
    s = np.zeros((n, 7))
    s[:, X] = x
    s[:, Y] = np.asarray(y, dtype=float)
    s[:, H] = np.broadcast_to(h, n)
    s[:, V] = np.broadcast_to(v, n)
    s[:, PSI] = np.broadcast_to(psi, n)
    return s


def step(
    state: np.ndarray,
    command: np.ndarray,
    dt: float,
    params: GuidanceParams,
    rng: np.random.Generator | None = None,
    wind: np.ndarray | None = None,
) -> np.ndarray:
    """Advance every vehicle by ``dt`` seconds; returns a new (n, 7) array.

    Parameters
    ----------
    state : (n, 7) current states
    command : (n, 3) airspeed (m/s), altitude (m), yaw (rad) commands
    dt : time step, s
    params : autopilot and envelope
    rng : unused (the model is deterministic)
    wind : (2,) or (n, 2) wind velocity East, North (m/s), or (.., 4) with accelerations (ignored here)
    """
    lim = params.limits
    s = np.asarray(state, dtype=float)
    c = np.asarray(command, dtype=float)
    v = s[:, V]
    v_c = np.clip(c[:, AIRSPEED], lim.v_min_m_s, lim.v_max_m_s)
    dv = np.clip((v_c - v) / params.tau_v_s, -lim.a_max_m_s2, lim.a_max_m_s2) * dt
    # Never overshoot the commanded airspeed within one step.
    v_new = np.where(np.abs(dv) > np.abs(v_c - v), v_c, v + dv)
    v_new = np.clip(v_new, lim.v_min_m_s, lim.v_max_m_s)

    r_max = lim.yaw_rate_max_rad_s
    r_d = np.clip(np.asarray(wrap_pi(c[:, YAW] - s[:, PSI])) / params.tau_psi_s, -r_max, r_max)
    phi_d = np.clip(np.arctan(v * r_d / G0_M_S2), -lim.bank_max_rad, lim.bank_max_rad)
    phi = s[:, PHI] + (phi_d - s[:, PHI]) * (1.0 - np.exp(-dt / params.tau_phi_s))
    r = np.clip(G0_M_S2 * np.tan(phi) / v_new, -r_max, r_max)
    # Do not turn past the commanded yaw within one step.
    err = np.asarray(wrap_pi(c[:, YAW] - s[:, PSI]))
    turn = np.where(np.abs(r * dt) > np.abs(err), err, r * dt)
    psi = np.asarray(wrap_pi(s[:, PSI] + turn))

    climb_max = v_new * np.sin(lim.climb_angle_max_rad)
    hdot = np.clip((c[:, ALTITUDE] - s[:, H]) / params.tau_h_s, -climb_max, climb_max)
    hdot = np.where(np.abs(hdot * dt) > np.abs(c[:, ALTITUDE] - s[:, H]), (c[:, ALTITUDE] - s[:, H]) / dt, hdot)
    gamma = np.arcsin(np.clip(hdot / v_new, -1.0, 1.0))

    ground = v_new * np.cos(gamma)
    out = np.empty_like(s)
    n = s.shape[0]
    w = np.zeros((n, 2)) if wind is None else np.broadcast_to(np.asarray(wind, float)[..., :2], (n, 2))
    out[:, X] = s[:, X] + (ground * np.sin(psi) + w[:, 0]) * dt
    out[:, Y] = s[:, Y] + (ground * np.cos(psi) + w[:, 1]) * dt
    out[:, H] = s[:, H] + hdot * dt
    out[:, V] = v_new
    out[:, PSI] = psi
    out[:, PHI] = phi
    out[:, GAMMA] = gamma
    return out


def positions(state: np.ndarray) -> np.ndarray:
    """(n, 3) positions East, North, up."""
    return np.asarray(state)[:, [X, Y, H]]


def loiter_radius_m(params: GuidanceParams, speed_m_s: float | None = None) -> float:
    """Default loiter radius: 1.25 times the tightest turn at the given airspeed (default ``v_max``)."""
    v = params.limits.v_max_m_s if speed_m_s is None else speed_m_s
    return 1.25 * v / params.limits.yaw_rate_max_rad_s


def plane_command(
    state: np.ndarray, target_xyz: np.ndarray, speed_m_s: float, radius_m: float
) -> tuple[float, float, float]:
    """(airspeed m/s, altitude m, yaw rad) toward and around ``target_xyz`` for one state row (module docstring)."""
    dx = float(state[X]) - float(target_xyz[0])
    dy = float(state[Y]) - float(target_xyz[1])
    d = math.hypot(dx, dy)
    if d < 1e-6:
        yaw = float(state[PSI])
    else:
        beta = math.atan2(dx, dy)  # bearing from the target to the vehicle, clockwise from North
        blend = min(max((d - radius_m) / (CIRCLE_BLEND * radius_m), -1.0), 1.0)
        yaw = float(wrap_pi(beta + math.pi / 2.0 + blend * math.pi / 2.0))
    return speed_m_s, float(target_xyz[2]), yaw
