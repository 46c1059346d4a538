"""AirRobot kinematics and DRIVE semantics, as USARSim for UDK applies them (``USARBot/AerialVehicle.uc``).

**DRIVE.** A set-point held until the next DRIVE; only the fields present change, in the order altitude,
linear, lateral, pitch, roll, yaw, then ``Spin1``/``Spin2``. ``Normalized`` is true only when its value is exactly
``true`` (UnrealScript ``==``, case-sensitive) and applies to that DRIVE only. Normalized values are percent of
the AirRobot's maximum: above 100 (below -100) is the maximum (its negative), otherwise ``v * 0.01 * max``.
**Raw SI values are not clamped** (m/s; deg/s; deg): the real server applies what it is sent.

* ``LinearVelocity`` (m/s, forward) also sets the pitch target: ``-maxPitch`` when positive (nose down),
  ``+maxPitch`` when negative, 0 when 0; ``LateralVelocity`` (m/s, right) sets the roll target ``+maxRoll`` /
  ``-maxRoll`` / 0. The pitch/roll call passes the DRIVE's ``Normalized`` on, so with ``Normalized true`` the
  target is ``maxPitch * 0.01 * maxPitch`` (6.25 deg for 25 deg), a quirk of the source kept here.
* ``PitchAngle`` / ``RollAngle`` (deg) set the targets directly (after the velocities, so they win).
* ``RotationalVelocity`` (deg/s) and the angle targets pass through ``AngleFromDeg(int deg)``: truncated to whole
  degrees, then to whole Unreal angle units (``AngleToUU``: ``int(rad * 10430.378)``, 65536 per turn).
* ``Spin1`` / ``Spin2`` set the propeller speeds; the first DRIVE of a robot switches its propellers on at
  ``propellerConstantSpeed`` (7), overriding that DRIVE's spins (the source checks ``isOn`` after them).

**Attitude.** Pitch and roll move toward their targets at ``pitchVelocity`` = ``rollVelocity`` = 7000 UU/s
(38.45 deg/s) and hold there; ``maxPitchAngle`` = ``maxRollAngle`` = 25 deg. They do not change the
translation (the source sets the body's linear velocity directly, in the yaw frame).

**Translation.** State in the RightHand frame (x North, y East, z down), yaw ``psi`` clockwise from North. With
linear ``u``, lateral ``v`` (m/s, yaw frame), altitude velocity ``w`` (m/s, up) and yaw rate ``r`` (rad/s) held
over ``dt``, integrated exactly::

    psi(t) = psi0 + r t
    x(dt) = x0 + [u (sin psi1 - sin psi0) + v (cos psi1 - cos psi0)] / r
    y(dt) = y0 + [-u (cos psi1 - cos psi0) + v (sin psi1 - sin psi0)] / r
    z(dt) = min(z0 - w dt, floor(x, y))          floor: the ground, -h(x, y) of the map's height field

(and the straight-line limit ``r -> 0``).

Symbols -> names: u ``linear_m_s``, v ``lateral_m_s``, w ``altitude_m_s``, r ``rotation_rad_s``, psi ``yaw_rad``.

Limits (``USARBot/AirRobot.uc``): 2 m/s linear, lateral and vertical, 100 deg/s rotation, 25 deg pitch and roll;
the seed's manual quotes 5 m/s and 1.5708 rad/s from an older version. They scale normalized values.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

from masc.bridges.usarsim.frames import wrap_angle
from masc.bridges.usarsim.protocol import Drive

UU_PER_RAD = 10430.3783505
"""``C_AngleToURot`` of ``DefaultUSAR.ini``: Unreal angle units per radian (65536 per turn)."""

ATTITUDE_RATE_DEG_S = 7000.0 / UU_PER_RAD * 180.0 / math.pi
"""``pitchVelocity`` = ``rollVelocity`` = 7000 UU/s of ``AirRobot.uc``, in deg/s (38.45)."""

PROPELLER_CONSTANT_SPEED = 7.0


@dataclass(frozen=True)
class AirRobotLimits:
    """Maxima of the AirRobot (``AirRobot.uc`` values by default)."""

    linear_m_s: float = 2.0
    lateral_m_s: float = 2.0
    altitude_m_s: float = 2.0
    rotation_deg_s: float = 100.0
    pitch_deg: float = 25.0
    roll_deg: float = 25.0

    def __post_init__(self) -> None:
        for name in ("linear_m_s", "lateral_m_s", "altitude_m_s", "rotation_deg_s", "pitch_deg", "roll_deg"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"AirRobotLimits.{name} must be a positive number, got {v!r}")


@dataclass(frozen=True)
class DriveCommand:
    """The fields of one DRIVE after number conversion (None: not sent)."""

    altitude_velocity: float | None = None
    linear_velocity: float | None = None
    lateral_velocity: float | None = None
    rotational_velocity: float | None = None
    pitch_angle: float | None = None
    roll_angle: float | None = None
    spin1: float | None = None
    spin2: float | None = None
    normalized: bool = False


@dataclass(frozen=True)
class SetPoint:
    """The held set-point: m/s, rad/s (quantised as UDK does), target attitude (deg), propeller speeds."""

    linear_m_s: float = 0.0
    lateral_m_s: float = 0.0
    altitude_m_s: float = 0.0
    rotation_rad_s: float = 0.0
    pitch_target_deg: float = 0.0
    roll_target_deg: float = 0.0
    spin1: float = 0.0
    spin2: float = 0.0
    propellers_on: bool = False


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


def _normalize(v: float, vmax: float, norm: bool) -> float:
    if not norm:
        return v
    if v > 100.0:
        return vmax
    if v < -100.0:
        return -vmax
    return v * 0.01 * vmax


def _angle_deg_udk(deg: float) -> float:
    """``AngleToUU(AngleFromDeg(int deg))`` back in degrees: whole degrees, then whole angle units."""
    uu = int(math.radians(float(int(deg))) * UU_PER_RAD)
    return math.degrees(uu / UU_PER_RAD)


def apply_drive(sp: SetPoint, cmd: DriveCommand | Drive, limits: AirRobotLimits) -> SetPoint:
    """The set-point after a DRIVE (see module doc); present fields replace, absent ones keep their value.

    ``cmd`` is the server's converted :class:`DriveCommand` or a client-side
    :class:`~masc.bridges.usarsim.protocol.Drive`.
    """
    norm = bool(cmd.normalized)
    out = sp
    pitch_max, roll_max = limits.pitch_deg, limits.roll_deg
    if cmd.altitude_velocity is not None:
        out = replace(out, altitude_m_s=_normalize(cmd.altitude_velocity, limits.altitude_m_s, norm))
    if cmd.linear_velocity is not None:
        u = _normalize(cmd.linear_velocity, limits.linear_m_s, norm)
        tilt = -pitch_max if u > 0 else (pitch_max if u < 0 else 0.0)
        out = replace(out, linear_m_s=u, pitch_target_deg=_angle_deg_udk(_normalize(tilt, pitch_max, norm)))
    if cmd.lateral_velocity is not None:
        v = _normalize(cmd.lateral_velocity, limits.lateral_m_s, norm)
        tilt = roll_max if v > 0 else (-roll_max if v < 0 else 0.0)
        out = replace(out, lateral_m_s=v, roll_target_deg=_angle_deg_udk(_normalize(tilt, roll_max, norm)))
    if cmd.pitch_angle is not None:
        out = replace(out, pitch_target_deg=_angle_deg_udk(_normalize(cmd.pitch_angle, pitch_max, norm)))
    if cmd.roll_angle is not None:
        out = replace(out, roll_target_deg=_angle_deg_udk(_normalize(cmd.roll_angle, roll_max, norm)))
    if cmd.rotational_velocity is not None:
        r_deg = _angle_deg_udk(_normalize(cmd.rotational_velocity, limits.rotation_deg_s, norm))
        out = replace(out, rotation_rad_s=math.radians(r_deg))
    if cmd.spin1 is not None:
        out = replace(out, spin1=cmd.spin1)
    if cmd.spin2 is not None:
        out = replace(out, spin2=cmd.spin2)
    if not out.propellers_on:
        out = replace(out, spin1=PROPELLER_CONSTANT_SPEED, spin2=PROPELLER_CONSTANT_SPEED, propellers_on=True)
    return out


def _toward(current_rad: float, target_deg: float, dt_s: float) -> float:
    target = math.radians(target_deg)
    step_max = math.radians(ATTITUDE_RATE_DEG_S) * dt_s
    err = target - current_rad
    return target if abs(err) <= step_max else current_rad + math.copysign(step_max, err)


FloorFn = Callable[[float, float], float]


def step(state: RobotState, sp: SetPoint, dt_s: float, floor_z_m: float | FloorFn | None = 0.0) -> RobotState:
    """Advance the pose by ``dt_s`` seconds under a constant set-point (exact integration, see module doc).

    Parameters
    ----------
    state : RobotState
        Pose at the start of the step.
    sp : SetPoint
        Held set-point.
    dt_s : float
        Step (s of simulated time), >= 0.
    floor_z_m : float, callable or None
        The ground in the z-down frame: a level (``z <= floor_z_m``), a function ``floor(x, y)`` of the
        RightHand position (a height field), or None for no ground.
    """
    r = sp.rotation_rad_s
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
    x, y = state.x_m + dx, state.y_m + dy
    z = state.z_m - sp.altitude_m_s * dt_s
    if callable(floor_z_m):
        z = min(z, floor_z_m(x, y))
    elif floor_z_m is not None:
        z = min(z, floor_z_m)
    return RobotState(
        x,
        y,
        z,
        yaw_rad=wrap_angle(psi1),
        roll_rad=_toward(state.roll_rad, sp.roll_target_deg, dt_s),
        pitch_rad=_toward(state.pitch_rad, sp.pitch_target_deg, dt_s),
    )


def world_velocity(state: RobotState, sp: SetPoint) -> tuple[float, float, float]:
    """The RightHand velocity (m/s, z down) of the held set-point at the current yaw."""
    c, s = math.cos(state.yaw_rad), math.sin(state.yaw_rad)
    u, v = sp.linear_m_s, sp.lateral_m_s
    return (u * c - v * s, u * s + v * c, -sp.altitude_m_s)
