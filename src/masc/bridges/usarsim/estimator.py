"""Pose of a stock AirRobot from its own sensors: a small Kalman filter over GPS, IMU, compass and altitude.

The stock AirRobot has no GroundTruth (``DefaultUSAR.ini``); its pose comes from:

* **GPS** (every 0.2 s, no time stamp): latitude/longitude -> North/East in m through the map's GPS datum
  (:class:`masc.bridges.usarsim.sensors.GpsDatum`), noise sigma ``sigma_gps`` per axis (0.54 m at 8 satellites);
* **IMU** (0.2 s): ``Rotation`` gives roll, pitch, yaw (UDK reports them without noise); ``XYZAcceleration`` (body
  frame, the mean acceleration since the IMU's previous reading) gives the velocity change over that interval,
  ``dv = R(yaw) a dt_imu``, applied as ``v <- v + dv``, ``p <- p + dv dt_imu / 2`` (the INS part) when no
  commanded velocity was fused in that interval (the command already holds that change);
* **MagneticCompass**: heading, used only without an IMU (UDK's compass reads 0, see the sensors module);
* **AltitudeSensor**: ``relativeAltitude`` above the spawn point gives z (down) ``= z_spawn - h``;
* the **commanded velocity** (the DRIVE the controller sent, rotated to North/East) as the control input: the
  AirRobot sets its body velocity to the command (``AerialVehicle.uc``), so at each DRIVE the velocity states
  are replaced by it, ``v <- v_cmd``, with covariance ``sigma_cmd^2 I`` and no correlation with the position
  (the new velocity says nothing about the position error so far).

Horizontal state ``x = [p_N, p_E, v_N, v_E]`` with covariance ``P``, predicted over ``dt`` with a constant
velocity and white acceleration noise ``sigma_a`` (larger without an IMU)::

    F = [[I, dt I], [0, I]]        Q = sigma_a^2 [[dt^4/4 I, dt^3/2 I], [dt^3/2 I, dt^2 I]]
    x <- F x                       P <- F P F^T + Q

and each GPS fix ``z = H x + n``, ``H = [I 0]``, ``n ~ N(0, sigma_gps^2 I)`` is fused with the Kalman gain in
Joseph form::

    S = H P H^T + R      K = P H^T S^-1      x <- x + K (z - H x)      P <- (I - K H) P (I - K H)^T + K R K^T

A GPS fix whose innovation has ``d^2 = nu^T S^-1 nu > gate`` (100: ten standard deviations) is rejected as an
outlier, unless ``max_rejects`` (3) in a row were (then the filter has lost track and takes it). The gate is wide
on purpose: a DRIVE that reaches the robot a tick late makes the prediction wrong by up to ``dv dt`` (1 m at
2 m/s and 0.5 s), and a tight gate would then throw away the very fixes that correct it.
Reference: Welch & Bishop, *An Introduction to the Kalman Filter*, UNC TR 95-041 (2006), eqs. 1.9-1.13.

Symbols -> names: x ``x``, P ``P``, sigma_gps ``gps_sigma_m``, sigma_a ``accel_sigma_m_s2``,
sigma_cmd ``command_sigma_m_s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from masc.bridges.usarsim.protocol import Message, Vec3, parse_vector
from masc.bridges.usarsim.sensors import GpsDatum, gps_sigma_m, parse_lat_lon


@dataclass(frozen=True)
class FilterParams:
    """Noise of the filter's models (SI units)."""

    gps_sigma_m: float = gps_sigma_m(8)
    accel_sigma_m_s2: float = 0.05
    accel_sigma_no_imu_m_s2: float = 3.0
    command_sigma_m_s: float = 0.05
    initial_sigma_m: float = 0.05
    gate_d2: float = 100.0
    max_rejects: int = 3


class PoseFilter:
    """The filter of the module doc, in the RightHand frame (x North, y East, z down)."""

    def __init__(
        self,
        spawn_xyz: Vec3,
        spawn_yaw_rad: float = 0.0,
        params: FilterParams | None = None,
        datum: GpsDatum | None = None,
    ) -> None:
        self.p = params or FilterParams()
        self.datum = datum or GpsDatum()
        self.x = np.array([spawn_xyz[0], spawn_xyz[1], 0.0, 0.0])
        s0 = self.p.initial_sigma_m
        self.P = np.diag([s0**2, s0**2, 0.01, 0.01])
        self.z_spawn = spawn_xyz[2]
        self.z = spawn_xyz[2]
        self.rpy = (0.0, 0.0, spawn_yaw_rad)
        self.t: float | None = None
        self.rejects = 0
        self.gps_fixes = 0
        self._imu_t: float | None = None
        self._commanded = False
        self._has_imu = False

    @property
    def location(self) -> Vec3:
        return (float(self.x[0]), float(self.x[1]), float(self.z))

    @property
    def sigma_m(self) -> float:
        """Horizontal position uncertainty, sqrt(trace of the position block of P)."""
        return float(math.sqrt(self.P[0, 0] + self.P[1, 1]))

    def predict(self, t_s: float) -> None:
        if self.t is None:
            self.t = t_s
            return
        dt = t_s - self.t
        if dt <= 0:
            return
        sa = self.p.accel_sigma_m_s2 if self._has_imu else self.p.accel_sigma_no_imu_m_s2
        F = np.eye(4)
        F[0, 2] = F[1, 3] = dt
        q = sa * sa
        Q = np.zeros((4, 4))
        for i in range(2):
            Q[i, i] = q * dt**4 / 4
            Q[i, i + 2] = Q[i + 2, i] = q * dt**3 / 2
            Q[i + 2, i + 2] = q * dt**2
        self.x = F @ self.x
        self.P = F @ self.P @ F.T + Q
        self.t = t_s

    def _update(self, z: np.ndarray, H: np.ndarray, R: np.ndarray, gate: bool) -> bool:
        nu = z - H @ self.x
        S = H @ self.P @ H.T + R
        Sinv = np.linalg.inv(S)
        if gate and float(nu @ Sinv @ nu) > self.p.gate_d2 and self.rejects < self.p.max_rejects:
            self.rejects += 1
            return False
        K = self.P @ H.T @ Sinv
        self.x = self.x + K @ nu
        IKH = np.eye(4) - K @ H
        self.P = IKH @ self.P @ IKH.T + K @ R @ K.T
        return True

    def update_gps(self, north_m: float, east_m: float) -> bool:
        H = np.zeros((2, 4))
        H[0, 0] = H[1, 1] = 1.0
        ok = self._update(np.array([north_m, east_m]), H, np.eye(2) * self.p.gps_sigma_m**2, gate=True)
        if ok:
            self.rejects = 0
            self.gps_fixes += 1
        return ok

    def update_command(self, v_north_m_s: float, v_east_m_s: float) -> None:
        """The commanded world velocity as control input (see module doc)."""
        self.x[2:] = (v_north_m_s, v_east_m_s)
        self.P[2:, 2:] = np.eye(2) * self.p.command_sigma_m_s**2
        self.P[:2, 2:] = 0.0
        self.P[2:, :2] = 0.0
        self._commanded = True

    # ------------------------------------------------------------------------------------------ sensor lines
    def on_gps(self, m: Message) -> bool:
        if (m.get("Fix") or "").strip() != "1":
            return False
        lat = parse_lat_lon(m.get("Latitude") or "")
        lon = parse_lat_lon(m.get("Longitude") or "")
        if lat is None or lon is None:
            return False
        n, e = self.datum.to_local(lat, lon)
        return self.update_gps(n, e)

    def on_imu(self, m: Message, t_s: float) -> None:
        rot = m.get("Rotation")
        if rot is not None:
            self.rpy = parse_vector(rot, "IMU Rotation")
        self._has_imu = True
        acc = m.get("XYZAcceleration")
        if acc is not None and self._imu_t is not None and t_s > self._imu_t and not self._commanded:
            dt = t_s - self._imu_t
            ax, ay, _ = parse_vector(acc, "IMU XYZAcceleration")
            c, s = math.cos(self.rpy[2]), math.sin(self.rpy[2])
            dv = np.array([c * ax - s * ay, s * ax + c * ay]) * dt
            self.x[2:] += dv
            self.x[:2] += dv * dt / 2.0
        self._imu_t = t_s
        self._commanded = False

    def on_altitude(self, m: Message) -> None:
        rel = m.get("relativeAltitude")
        if rel is not None:
            self.z = self.z_spawn - float(parse_vector(rel, "relativeAltitude")[0])

    def on_compass(self, m: Message) -> None:
        if not self._has_imu and m.get("MagneticAngle") is not None:
            yaw = m.number("MagneticAngle")
            self.rpy = (self.rpy[0], self.rpy[1], yaw)
