"""The scenario's local frame (ENU metres around a home point) and WGS84, and MAVLink's integer units.

A scenario's x East, y North, z up (m) are the East-North-Up coordinates of the local tangent plane at the home
point ``(lat0, lon0, h0)`` on the WGS84 ellipsoid. The conversion is the exact one (geodetic -> ECEF -> ENU,
no flat-earth approximation), done by `pymap3d <https://github.com/geospace-code/pymap3d>`_::

    ECEF(lat, lon, h) = ((N + h) cos(lat) cos(lon), (N + h) cos(lat) sin(lon), (N (1 - e^2) + h) sin(lat)),
    N = a / sqrt(1 - e^2 sin^2(lat))                      (a = 6378137 m, f = 1 / 298.257223563)
    ENU = R(lat0, lon0) (ECEF - ECEF(lat0, lon0, h0))

Heights: MAVLink altitudes are above mean sea level (``GLOBAL_POSITION_INT.alt``) or above home
(``relative_alt``); the home altitude ``h0`` is taken as both the ellipsoid height of the tangent point and the
home's MSL altitude, so a height above home is exact and the geoid undulation (tens of metres, constant over a
mission area) cancels out. Far from home the tangent plane drops below the ellipsoid (``d^2 / 2R``: 0.08 m at
1 km, 7.8 m at 10 km): an ENU ``z`` is a height above the plane, as the scenario means it.

Units on the wire: latitude and longitude in 1e-7 degrees (``int32``), altitudes in mm, speeds in cm/s, headings
in cdeg. Yaw is clockwise from North in both MAVLink (NED) and the scenario, so it carries over unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pymap3d

E7 = 1.0e7
"""MAVLink's integer degrees: ``lat_int = round(lat_deg * 1e7)``."""


@dataclass(frozen=True)
class Home:
    """The home point: origin of the scenario's ENU frame (degrees, m above mean sea level)."""

    lat_deg: float = 47.397742
    lon_deg: float = 8.545594
    alt_m: float = 488.0

    def __post_init__(self) -> None:
        if not -90.0 <= self.lat_deg <= 90.0 or not -180.0 <= self.lon_deg <= 180.0:
            raise ValueError(
                f"home must be within lat -90..90 and lon -180..180 deg, got {self.lat_deg}, {self.lon_deg}"
            )
        if not -1000.0 <= self.alt_m <= 10000.0:
            raise ValueError(f"home altitude must be within -1000..10000 m, got {self.alt_m}")

    def to_geodetic(self, enu_m: np.ndarray) -> np.ndarray:
        """(..., 3) ENU (m) -> (..., 3) latitude (deg), longitude (deg), altitude (m MSL)."""
        enu = np.asarray(enu_m, dtype=float)
        lat, lon, h = pymap3d.enu2geodetic(
            enu[..., 0], enu[..., 1], enu[..., 2], self.lat_deg, self.lon_deg, self.alt_m
        )
        return np.stack([np.asarray(lat), np.asarray(lon), np.asarray(h)], axis=-1)

    def to_enu(self, lla: np.ndarray) -> np.ndarray:
        """(..., 3) latitude (deg), longitude (deg), altitude (m MSL) -> (..., 3) ENU (m)."""
        g = np.asarray(lla, dtype=float)
        e, n, u = pymap3d.geodetic2enu(g[..., 0], g[..., 1], g[..., 2], self.lat_deg, self.lon_deg, self.alt_m)
        return np.stack([np.asarray(e), np.asarray(n), np.asarray(u)], axis=-1)

    def to_wire(self, enu_m: np.ndarray) -> np.ndarray:
        """(..., 3) ENU (m) -> (..., 3) int64 lat (1e-7 deg), lon (1e-7 deg), altitude above home (mm)."""
        lla = self.to_geodetic(enu_m)
        out = np.empty(lla.shape, dtype=np.int64)
        out[..., 0] = np.round(lla[..., 0] * E7)
        out[..., 1] = np.round(lla[..., 1] * E7)
        out[..., 2] = np.round((lla[..., 2] - self.alt_m) * 1000.0)
        return out

    def from_wire(self, lat_e7: np.ndarray, lon_e7: np.ndarray, rel_alt_m: np.ndarray) -> np.ndarray:
        """Integer latitude/longitude (1e-7 deg) and altitude above home (m) -> (..., 3) ENU (m)."""
        lat = np.asarray(lat_e7, dtype=float) / E7
        lon = np.asarray(lon_e7, dtype=float) / E7
        alt = np.asarray(rel_alt_m, dtype=float) + self.alt_m
        return self.to_enu(np.stack([lat, lon, alt], axis=-1))


def parse_home(text: str) -> Home:
    """``"LAT,LON,ALT"`` (deg, deg, m MSL) -> :class:`Home`; ValueError naming what is wrong."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 3:
        raise ValueError(f"home must be LAT,LON,ALT (three numbers), got {text!r}")
    try:
        lat, lon, alt = (float(p) for p in parts)
    except ValueError:
        raise ValueError(f"home must be LAT,LON,ALT (three numbers), got {text!r}") from None
    if not all(np.isfinite([lat, lon, alt])):
        raise ValueError(f"home must be finite numbers, got {text!r}")
    return Home(lat, lon, alt)
