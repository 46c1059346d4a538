"""The stock AirRobot sensors as the UDK server reports them: formats, rates and noise.

Sources (hrnr/robocup-usarsim): ``UDKGame/Config/DefaultUSAR.ini`` and ``Development/Src/USARSensor/classes``.

========================  ==========  =========  ===========================================================
sensor (ItemType, Name)   interval    Time seg.  data segments; noise
========================  ==========  =========  ===========================================================
GroundTruth (GndTruth)    0.1 s       yes        ``{Location x,y,z} {Orientation r,p,y}``; none (only if fitted)
GPS (GPS)                 0.2 s       no         ``{Latitude d,m.mmmm,N} {Longitude d,m.mmmm,W} {Fix 1}
                                                 {Satellites n}``; Gaussian per axis, sigma below; no fix
                                                 (``{Fix 0} {Satellites n}``) with fewer than 4 satellites
IMU (IMU)                 0.2 s       yes        ``{XYZAcceleration ax,ay,az} {AngularVel ..} {AngularAccel ..}
                                                 {Rotation r,p,y}`` (body-frame accelerations, finite
                                                 differences between readings); none
AltitudeSensor (GPS)      0.2 s       yes        ``{relativeAltitude h} {absoluteAltitude H}``: up from the
                                                 spawn point, and ``ASL + h`` (ASL 111 m, clipped at 0); none
MagneticCompass (Compass) 0.2 s       yes        ``{MagneticAngle a}``, heading from North (rad); see below
MissionTime (Time)        0.2 s       yes        ``{Minutes m}`` since spawn
========================  ==========  =========  ===========================================================

GPS (``GPSSensor.uc``): latitude minutes ``= zero_lat_min + x_N / (ScaleLatitude / 60)``, longitude minutes
``= zero_lon_min + y_E / (ScaleLongitude / 60)`` with ``ScaleLatitude = 111200`` and ``ScaleLongitude = 71670``
m/degree and the reference ``ZeroZeroLocation`` (39 deg 8.0273' N, 77 deg 12.998' W) of ``DefaultUSAR.ini``; the
noise added to each axis (m) is Gaussian with ``sigma = (slope n + b) / 3``, ``slope = (max - min) / -8``,
``b = max - 4 slope`` for ``n`` satellites (``maxNoise`` 2.5 m, ``minNoise`` 0.75 m): 0.83 m at 4 satellites,
0.54 m at 8, 0.25 m at 12.

Compass: the UDK ``MagneticCompass.uc`` converts an angle that is already in radians once more and stores it in
an ``int``, so it reports 0 whatever the heading; this simulator reports the heading the sensor is meant to
(clockwise from North, rad). A controller should take its heading from the IMU's ``Rotation`` (which UDK
reports correctly) and the compass only as a fallback; MASC's does.

Randomness only through the ``numpy.random.Generator`` given to :class:`SensorSuite` (seeded per robot).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from masc.bridges.usarsim.frames import wrap_angle
from masc.bridges.usarsim.protocol import Message, fmt_float, fmt_vector
from masc.bridges.usarsim.world import SensorSpec

INTERVAL_S = {
    "GroundTruth": 0.1,
    "GPS": 0.2,
    "IMU": 0.2,
    "AltitudeSensor": 0.2,
    "MagneticCompass": 0.2,
    "MissionTime": 0.2,
}
"""Scan intervals of ``DefaultUSAR.ini`` (``[USARSensor.Sensor] ScanInterval=.2``, GroundTruth ``.1``, GPS ``0.2``)."""

ASL_M = 111.0
"""``AltitudeSensor.uc`` default above-sea-level altitude of the map's origin (m)."""


@dataclass(frozen=True)
class GpsDatum:
    """The GPS reference of ``DefaultUSAR.ini`` / ``GPSSensor.uc`` (degrees and minutes; m per degree)."""

    lat_deg: int = 39
    lat_min: float = 8.0273
    lon_deg: int = -77
    lon_min: float = -12.998  # UDK makes the minute negative with a negative degree
    scale_lat_m_per_deg: float = 111200.0
    scale_lon_m_per_deg: float = 71670.0

    def to_degrees(self, x_north_m: float, y_east_m: float) -> tuple[float, float]:
        """Signed decimal degrees (latitude N+, longitude E+) of a RightHand position."""
        lat = self.lat_deg + (self.lat_min + x_north_m / (self.scale_lat_m_per_deg / 60.0)) / 60.0
        lon = self.lon_deg + (self.lon_min + y_east_m / (self.scale_lon_m_per_deg / 60.0)) / 60.0
        return lat, lon

    def to_local(self, lat: float, lon: float) -> tuple[float, float]:
        """Inverse of :meth:`to_degrees`: RightHand (x North, y East) in m."""
        x = ((lat - self.lat_deg) * 60.0 - self.lat_min) * (self.scale_lat_m_per_deg / 60.0)
        y = ((lon - self.lon_deg) * 60.0 - self.lon_min) * (self.scale_lon_m_per_deg / 60.0)
        return x, y


def format_lat_lon(lat: float, lon: float) -> tuple[str, str]:
    """``d,m.mmmm,N`` and ``d,m.mmmm,W`` (degrees, minutes with 4 decimals, hemisphere), as ``GPSString``."""

    def one(v: float, pos: str, neg: str) -> str:
        a = abs(v)
        d = int(a)
        m = (a - d) * 60.0
        if round(m, 4) >= 60.0:
            d, m = d + 1, 0.0
        return f"{d},{m:.4f},{pos if v >= 0 else neg}"

    return one(lat, "N", "S"), one(lon, "E", "W")


def parse_lat_lon(text: str) -> float | None:
    """``d,m.mmmm,H`` to signed decimal degrees; None when malformed."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 3 or parts[2].upper() not in ("N", "S", "E", "W"):
        return None
    try:
        d, m = float(parts[0]), float(parts[1])
    except ValueError:
        return None
    if not (math.isfinite(d) and math.isfinite(m)):
        return None
    v = abs(d) + m / 60.0
    return -v if parts[2].upper() in ("S", "W") else v


def gps_sigma_m(satellites: int, max_noise_m: float = 2.5, min_noise_m: float = 0.75) -> float:
    """Per-axis noise sigma of ``GPSSensor.Noise`` for ``satellites`` in view (see module doc)."""
    slope = (max_noise_m - min_noise_m) / -8.0
    b = max_noise_m - 4.0 * slope
    return (slope * satellites + b) / 3.0


@dataclass
class _ImuMemory:
    t_s: float
    vel_world: np.ndarray
    rot: np.ndarray
    ang_vel: np.ndarray


class SensorSuite:
    """The sensors of one robot: which fire at time ``t`` and the lines they send (RightHand frame)."""

    def __init__(
        self,
        spec: SensorSpec,
        spawn_xyz: tuple[float, float, float],
        rng: np.random.Generator,
        datum: GpsDatum | None = None,
        t0_s: float = 0.0,
    ) -> None:
        self.spec = spec
        self.rng = rng
        self.datum = datum or GpsDatum()
        self.spawn_z = spawn_xyz[2]
        self.t0 = t0_s
        self._next: dict[str, float] = {name: t0_s for name in self.fitted}
        self._imu: _ImuMemory | None = None
        self.gps_sigma_m = gps_sigma_m(spec.gps_satellites)

    @property
    def fitted(self) -> list[str]:
        s = self.spec
        out = [
            name
            for name, on in (
                ("GroundTruth", s.ground_truth),
                ("GPS", s.gps),
                ("AltitudeSensor", s.altitude),
                ("MagneticCompass", s.compass),
                ("MissionTime", s.mission_time),
                ("IMU", s.imu),  # last of a tick: a controller keyed on it has the tick's other readings
            )
            if on
        ]
        return out

    def conf_name(self, item_type: str) -> str | None:
        """ItemName of the fitted sensor of ``item_type`` (case-insensitive), as in ``DefaultUSAR.ini``."""
        names = {
            "groundtruth": "GndTruth",
            "gps": "GPS",
            "imu": "IMU",
            "altitudesensor": "GPS",
            "magneticcompass": "Compass",
            "missiontime": "Time",
        }
        for f in self.fitted:
            if f.lower() == item_type.lower():
                return names[f.lower()]
        return None

    def readings(
        self, t_s: float, xyz: tuple[float, float, float], rpy: tuple[float, float, float], vel_world: np.ndarray
    ) -> list[Message]:
        """The SEN lines of the sensors due at simulated time ``t_s`` (each fires at most once per call)."""
        out: list[Message] = []
        for name in self.fitted:
            if t_s + 1e-9 < self._next[name]:
                continue
            self._next[name] = max(self._next[name] + INTERVAL_S[name], t_s)
            out.append(self._reading(name, t_s, xyz, rpy, vel_world))
        return out

    def _reading(
        self,
        name: str,
        t: float,
        xyz: tuple[float, float, float],
        rpy: tuple[float, float, float],
        vel_world: np.ndarray,
    ) -> Message:
        head: list[tuple[str, str]] = [] if name == "GPS" else [("Time", fmt_float(t))]
        head.append(("Type", name))
        if name == "GroundTruth":
            data = [("Name", "GndTruth"), ("Location", fmt_vector(xyz)), ("Orientation", fmt_vector(rpy))]
        elif name == "GPS":
            n = self.spec.gps_satellites
            if n < 4:
                data = [("Name", "GPS"), ("Fix", "0"), ("Satellites", str(n))]
            else:
                nx, ny = self.rng.normal(0.0, self.gps_sigma_m, 2)
                lat, lon = self.datum.to_degrees(xyz[0] + nx, xyz[1] + ny)
                lat_s, lon_s = format_lat_lon(lat, lon)
                data = [
                    ("Name", "GPS"),
                    ("Latitude", lat_s),
                    ("Longitude", lon_s),
                    ("Fix", "1"),
                    ("Satellites", str(n)),
                ]
        elif name == "IMU":
            data = [("Name", "IMU"), *self._imu_data(t, rpy, vel_world)]
        elif name == "AltitudeSensor":
            rel = self.spawn_z - xyz[2]  # z is down: climbing raises the relative altitude
            data = [
                ("Name", "GPS"),
                ("relativeAltitude", fmt_float(rel)),
                ("absoluteAltitude", fmt_float(max(0.0, ASL_M + rel))),
            ]
        elif name == "MagneticCompass":
            data = [("Name", "Compass"), ("MagneticAngle", fmt_float(wrap_angle(rpy[2])))]
        else:  # MissionTime
            data = [("Name", "Time"), ("Minutes", str(int((t - self.t0) // 60.0)))]
        return Message("SEN", tuple(head + data))

    def _imu_data(self, t: float, rpy: tuple[float, float, float], vel_world: np.ndarray) -> list[tuple[str, str]]:
        rot = np.asarray(rpy, dtype=float)
        mem = self._imu
        if mem is None or t <= mem.t_s:
            acc_b = np.zeros(3)
            ang_vel = np.zeros(3)
            ang_acc = np.zeros(3)
        else:
            dt = t - mem.t_s
            acc_w = (vel_world - mem.vel_world) / dt
            yaw = rpy[2]
            c, s = math.cos(yaw), math.sin(yaw)
            # body frame of the yaw (x forward, y right, z down), as IMU.uc rotates into the robot's frame
            acc_b = np.array([c * acc_w[0] + s * acc_w[1], -s * acc_w[0] + c * acc_w[1], acc_w[2]])
            d_rot = np.array([wrap_angle(float(a - b)) for a, b in zip(rot, mem.rot, strict=True)])
            ang_vel = d_rot / dt
            ang_acc = (ang_vel - mem.ang_vel) / dt
        self._imu = _ImuMemory(t, np.array(vel_world, dtype=float), rot, ang_vel)
        return [
            ("XYZAcceleration", fmt_vector(acc_b)),
            ("AngularVel", fmt_vector(ang_vel)),
            ("AngularAccel", fmt_vector(ang_acc)),
            ("Rotation", fmt_vector(rot)),
        ]
