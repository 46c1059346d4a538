"""A simple multirotor model: velocity commands followed through a first-order lag, within an envelope.

The autopilot's inner loops are lumped into one lag per axis on the commanded velocity ``u`` (East, North, up)::

    a      = (u' - v) / tau_v,     |a_h| <= a_h_max,  |a_z| <= a_z_max      u' = u saturated: |u_h| <= v_h_max,
    v     += a dt                                                         -v_down_max <= u_z <= v_up_max
    p     += v dt + w dt                                                  (w: wind, East, North)
    psi   += clip(wrap(psi_c - psi), -r_max dt, r_max dt)

The horizontal acceleration is limited as a vector (its direction kept). Tilt follows from the acceleration of
a multirotor in level flight: ``roll = atan(a_right / g)``, ``pitch = -atan(a_forward / g)`` (nose down to
accelerate), reported for telemetry only.

State columns: ``x, y, h, vx, vy, vz, psi`` (m East, m North, m up, m/s, m/s, m/s, rad clockwise from North);
command columns: ``vx, vy, vz, yaw`` (m/s East, North, up; rad). No randomness: ``rng`` is accepted for the
common signature. Defaults are those of a small quadrotor (ArduCopter's default waypoint speed 10 m/s, climb
2.5 m/s, descent 1.5 m/s, yaw rate about 60 deg/s).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from masc.core.geometry import wrap_pi
from masc.core.units import DEG, G0_M_S2

X, Y, H, VX, VY, VZ, PSI = range(7)
STATE_FIELDS = ("x", "y", "h", "vx", "vy", "vz", "psi")
CMD_VX, CMD_VY, CMD_VZ, CMD_YAW = range(4)
COMMAND_FIELDS = ("vx", "vy", "vz", "yaw")


@dataclass(frozen=True)
class QuadParams:
    """Envelope and velocity-loop time constant of a small quadrotor (SI units)."""

    v_h_max_m_s: float = 12.0
    v_up_max_m_s: float = 2.5
    v_down_max_m_s: float = 1.5
    a_h_max_m_s2: float = 4.0
    a_z_max_m_s2: float = 2.5
    yaw_rate_max_deg_s: float = 60.0
    tau_v_s: float = 0.6

    def __post_init__(self) -> None:
        for name in self.__dataclass_fields__:
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0")


def initial_state(x: np.ndarray, y: np.ndarray, h: np.ndarray | float, psi: np.ndarray | float = 0.0) -> np.ndarray:
    """State array (n, 7) of vehicles at rest at the given positions and yaws."""
    x = np.asarray(x, dtype=float).reshape(-1)
    s = np.zeros((x.size, 7))
    s[:, X] = x
    s[:, Y] = np.asarray(y, dtype=float).reshape(-1)
    s[:, H] = np.broadcast_to(h, x.size)
    s[:, PSI] = np.broadcast_to(psi, x.size)
    return s


def saturate_velocity(u: np.ndarray, p: QuadParams) -> np.ndarray:
    """Commanded velocities (n, 3) inside the envelope: horizontal norm, climb and descent limits."""
    u = np.array(u, dtype=float, copy=True)
    speed = np.hypot(u[:, 0], u[:, 1])
    scale = np.where(speed > p.v_h_max_m_s, p.v_h_max_m_s / np.maximum(speed, 1e-12), 1.0)
    u[:, 0] *= scale
    u[:, 1] *= scale
    u[:, 2] = np.clip(u[:, 2], -p.v_down_max_m_s, p.v_up_max_m_s)
    return u


def step(
    state: np.ndarray,
    command: np.ndarray,
    dt: float,
    params: QuadParams,
    rng: np.random.Generator | None = None,
    wind: np.ndarray | None = None,
) -> np.ndarray:
    """Advance every vehicle by ``dt`` seconds; returns a new (n, 7) array (see the module docstring)."""
    s = np.asarray(state, dtype=float)
    c = np.asarray(command, dtype=float)
    u = saturate_velocity(c[:, :3], params)
    v = s[:, VX : VZ + 1]
    a = (u - v) / params.tau_v_s
    a_h = np.hypot(a[:, 0], a[:, 1])
    scale = np.where(a_h > params.a_h_max_m_s2, params.a_h_max_m_s2 / np.maximum(a_h, 1e-12), 1.0)
    a[:, 0] *= scale
    a[:, 1] *= scale
    a[:, 2] = np.clip(a[:, 2], -params.a_z_max_m_s2, params.a_z_max_m_s2)
    # never overshoot the commanded velocity within one step
    dv = a * dt
    dv = np.where(np.abs(dv) > np.abs(u - v), u - v, dv)
    v_new = v + dv
    out = np.empty_like(s)
    n = s.shape[0]
    w = np.zeros((n, 2)) if wind is None else np.broadcast_to(np.asarray(wind, float)[..., :2], (n, 2))
    out[:, X] = s[:, X] + (v_new[:, 0] + w[:, 0]) * dt
    out[:, Y] = s[:, Y] + (v_new[:, 1] + w[:, 1]) * dt
    out[:, H] = s[:, H] + v_new[:, 2] * dt
    out[:, VX : VZ + 1] = v_new
    r = params.yaw_rate_max_deg_s * DEG * dt
    err = np.asarray(wrap_pi(c[:, CMD_YAW] - s[:, PSI]))
    out[:, PSI] = np.asarray(wrap_pi(s[:, PSI] + np.clip(err, -r, r)))
    return out


def tilt(state: np.ndarray, previous: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Roll and pitch (rad) of level-flight multirotors from their acceleration over the last ``dt``."""
    a = (np.asarray(state)[:, VX : VY + 1] - np.asarray(previous)[:, VX : VY + 1]) / dt
    psi = np.asarray(state)[:, PSI]
    forward = a[:, 0] * np.sin(psi) + a[:, 1] * np.cos(psi)
    right = a[:, 0] * np.cos(psi) - a[:, 1] * np.sin(psi)
    return np.arctan(right / G0_M_S2), -np.arctan(forward / G0_M_S2)


def positions(state: np.ndarray) -> np.ndarray:
    """(n, 3) positions East, North, up."""
    return np.asarray(state)[:, [X, Y, H]]
