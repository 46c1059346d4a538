"""ENU <-> WGS84 around a home point, against points computed by hand from the WGS84 constants."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.bridges.mavlink.frames import Home, parse_home

A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def test_east_on_the_equator() -> None:
    # ECEF of ENU (1000, 0, 0) at (0, 0, 0) is (a, 1000, 0): lon = atan(1000 / a), h = sqrt(a^2 + 1000^2) - a
    lat, lon, h = Home(0.0, 0.0, 0.0).to_geodetic(np.array([1000.0, 0.0, 0.0]))
    assert lat == pytest.approx(0.0, abs=1e-12)
    assert lon == pytest.approx(math.degrees(math.atan(1000.0 / A)), abs=1e-11)
    assert h == pytest.approx(math.hypot(A, 1000.0) - A, abs=1e-6)  # 0.0784 m: the plane leaves the ellipsoid


def test_north_on_the_equator() -> None:
    # ECEF (a, 0, 1000): to first order lat = 1000 / M, M = a (1 - e^2) the meridian radius at the equator
    lat, lon, _h = Home(0.0, 0.0, 0.0).to_geodetic(np.array([0.0, 1000.0, 0.0]))
    assert lat == pytest.approx(math.degrees(1000.0 / (A * (1 - E2))), abs=1e-9)
    assert lon == pytest.approx(0.0, abs=1e-12)


def test_east_at_45_degrees_and_up() -> None:
    home = Home(45.0, 10.0, 200.0)
    n = A / math.sqrt(1 - E2 * math.sin(math.radians(45.0)) ** 2)  # prime-vertical radius, 6388838.29 m
    lat, lon, _h = home.to_geodetic(np.array([1000.0, 0.0, 0.0]))
    # the East unit vector is normal to the meridian plane, at (N + h) cos(lat) from the polar axis
    assert lon - 10.0 == pytest.approx(
        math.degrees(math.atan(1000.0 / ((n + 200.0) * math.cos(math.radians(45.0))))), abs=1e-10
    )
    assert lat == pytest.approx(45.0, abs=2e-6)  # the tangent plane drifts off the parallel by d^2 tan(lat) / 2N
    assert home.to_geodetic(np.array([0.0, 0.0, 100.0])) == pytest.approx([45.0, 10.0, 300.0], abs=1e-9)


def test_round_trip_and_wire_units() -> None:
    rng = np.random.default_rng(7)
    home = Home(47.397742, 8.545594, 488.0)
    enu = rng.uniform([-10000, -10000, 0], [10000, 10000, 500], size=(200, 3))
    back = home.to_enu(home.to_geodetic(enu))
    assert np.abs(back - enu).max() < 1e-6
    wire = home.to_wire(enu)
    assert wire.dtype == np.int64
    again = home.from_wire(wire[:, 0], wire[:, 1], wire[:, 2] / 1000.0)
    # 1e-7 deg is 1.1 cm of latitude; the height above home is carried in mm
    assert np.abs(again[:, :2] - enu[:, :2]).max() < 0.012
    assert np.abs(again[:, 2] - enu[:, 2]).max() < 0.003


def test_home_is_checked() -> None:
    assert parse_home(" 1.5, -2 ,3") == Home(1.5, -2.0, 3.0)
    for bad in ("1,2", "a,b,c", "nan,0,0", "91,0,0", "0,181,0"):
        with pytest.raises(ValueError, match="home"):
            parse_home(bad)
