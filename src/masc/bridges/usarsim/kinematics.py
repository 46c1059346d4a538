"""AirRobot kinematics and DRIVE semantics, as USARSim for UDK applies them to aerial vehicles.

A DRIVE is a set-point held until the next one; only the fields present change. With ``Normalized`` true the
values of that DRIVE are percent of the maximum, clamped to +-100; otherwise they are SI and clamped to the limits.
``RotationalVelocity`` is in deg/s and truncated to an integer (UDK stores it in an ``int``).

State in the RightHand frame (x North, y East, z down), yaw ``psi`` clockwise from North. With body set-points
linear ``u``, lateral ``v`` (m/s, yaw frame, lateral positive to the right), altitude velocity ``w`` (m/s, positive
up) and yaw rate ``r`` (rad/s) held over ``dt`` the motion is integrated exactly::

    psi(t) = psi0 + r t
    x(dt) = x0 + [u (sin psi1 - sin psi0) + v (cos psi1 - cos psi0)] / r
    y(dt) = y0 + [-u (cos psi1 - cos psi0) + v (sin psi1 - sin psi0)] / r
    z(dt) = z0 - w dt                                            (floor: z <= floor_z_m)

(and the straight-line limit ``r -> 0``). Roll and pitch stay 0: the stabilised AirRobot flies level.

Symbols -> names: u ``linear_m_s``, v ``lateral_m_s``, w ``altitude_m_s``, r ``rotation_deg_s`` (in deg/s),
psi ``yaw_rad``.

Limits: the UDK source gives the AirRobot 2 m/s linear, lateral and vertical and 100 deg/s rotation (the seed's
manual quotes 5 m/s and 1.5708 rad/s from an older version); they are parameters of :class:`AirRobotLimits`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from masc.bridges.usarsim.frames import wrap_angle
from masc.bridges.usarsim.protocol import Drive


@dataclass(frozen=True)
class AirRobotLimits:
    """Maximum set-points of the AirRobot (UDK values by default)."""

    linear_m_s: float = 2.0
    lateral_m_s: float = 2.0
    altitude_m_s: float = 2.0
    rotation_deg_s: float = 100.0

    def __post_init__(self) -> None:
        for name in ("linear_m_s", "lateral_m_s", "altitude_m_s", "rotation_deg_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"AirRobotLimits.{name} must be a positive number, got {v!r}")


@dataclass(frozen=True)
class SetPoint:
    """The held DRIVE set-point (after clamping): m/s and integer deg/s."""

    linear_m_s: float = 0.0
    lateral_m_s: float = 0.0
    altitude_m_s: float = 0.0
    rotation_deg_s: int = 0


@dataclass(frozen=True)
class RobotState:
    """Pose in the RightHand frame: position (m) and roll, pitch, yaw (rad)."""

    x_m: float
    y_m: float
    z_m: float
    yaw_rad: float = 0.0
    roll_rad: float = 0.0
    pitch_rad: float = 0.0

    @property
    def location(self) -> tuple[float, float, float]:
        return (self.x_m, self.y_m, self.z_m)

    @property
    def orientation(self) -> tuple[float, float, float]:
        return (self.roll_rad, self.pitch_rad, self.yaw_rad)


def _clamp(x: float, hi: float) -> float:
    return max(-hi, min(hi, x))


def apply_drive(sp: SetPoint, drive: Drive, limits: AirRobotLimits) -> SetPoint:
    """The set-point after a DRIVE: present fields replace, absent ones keep their value.

    Parameters
    ----------
    sp : SetPoint
        The set-point held so far.
    drive : Drive
        The command; ``normalized`` true scales this command's values as percent of the limits.
    limits : AirRobotLimits
        Maxima used for clamping and normalisation.
    """
    norm = bool(drive.normalized)

    def conv(value: float, lim: float) -> float:
        return _clamp(value, 100.0) / 100.0 * lim if norm else _clamp(value, lim)

    out = sp
    if drive.linear_velocity is not None:
        out = replace(out, linear_m_s=conv(drive.linear_velocity, limits.linear_m_s))
    if drive.lateral_velocity is not None:
        out = replace(out, lateral_m_s=conv(drive.lateral_velocity, limits.lateral_m_s))
    if drive.altitude_velocity is not None:
        out = replace(out, altitude_m_s=conv(drive.altitude_velocity, limits.altitude_m_s))
    if drive.rotational_velocity is not None:
        r = conv(drive.rotational_velocity, limits.rotation_deg_s)
        out = replace(out, rotation_deg_s=int(r))  # truncation towards zero, as UDK's int conversion
    return out


def step(state: RobotState, sp: SetPoint, dt_s: float, floor_z_m: float | None = 0.0) -> RobotState:
    """Advance the pose by ``dt_s`` seconds under a constant set-point (exact integration, see module doc).

    Parameters
    ----------
    state : RobotState
        Pose at the start of the step.
    sp : SetPoint
        Held set-point.
    dt_s : float
        Step (s of simulated time), >= 0.
    floor_z_m : float or None
        Ground level in the z-down frame: the robot never goes below it (``z <= floor_z_m``); None disables.
    """
    r = math.radians(sp.rotation_deg_s)
    psi0 = state.yaw_rad
    psi1 = psi0 + r * dt_s
    u, v = sp.linear_m_s, sp.lateral_m_s
    if abs(r * dt_s) < 1e-9:
        c, s = math.cos(psi0), math.sin(psi0)
        dx = (u * c - v * s) * dt_s
        dy = (u * s + v * c) * dt_s
    else:
        ds = math.sin(psi1) - math.sin(psi0)
        dc = math.cos(psi1) - math.cos(psi0)
        dx = (u * ds + v * dc) / r
        dy = (-u * dc + v * ds) / r
    z = state.z_m - sp.altitude_m_s * dt_s
    if floor_z_m is not None:
        z = min(z, floor_z_m)
    return replace(state, x_m=state.x_m + dx, y_m=state.y_m + dy, z_m=z, yaw_rad=wrap_angle(psi1))
