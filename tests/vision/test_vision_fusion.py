"""Geolocation (layers 1 and 2): projection/back-projection, unbiased EKF, triangulation, covariance intersection."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.core.rng import make_rng
from masc.vision import fusion

CAM = fusion.Camera(
    dist=(-0.12, 0.02, 0.001, -0.001, 0.0), mount_rpy_deg=(0.0, -5.0, 2.0), mount_offset_m=(0.1, 0.0, 0.05)
)


@settings(max_examples=30, deadline=None)
@given(x=st.floats(-3, 3), y=st.floats(-2, 2), d=st.floats(5, 30), yaw=st.floats(-180, 180))
def test_geolocate_inverts_project(x: float, y: float, d: float, yaw: float) -> None:
    pose = fusion.Pose((1.0, 2.0, -15.0), (3.0, 4.0, yaw))
    c, r_wc = fusion.camera_frame(CAM, pose)
    target = c + r_wc @ np.array([x, y, d])
    uv, size, depth = fusion.project(CAM, pose, target, 0.5)
    assert abs(depth - d) < 1e-9
    back = fusion.geolocate(CAM, pose, uv, size, 0.5)
    assert np.linalg.norm(back - target) < 1e-4 * d


def test_triangulation_is_exact_without_noise() -> None:
    target = np.array([3.0, -1.0, -20.0])
    poses = [fusion.look_at_pose(np.array(p), target) for p in ([15.0, 0, -20], [0, 12.0, -22], [-9, -9, -18])]
    rays = [fusion.bearing(CAM, p, fusion.project(CAM, p, target, 0.5)[0]) for p in poses]
    est = fusion.triangulate(np.array([r[0] for r in rays]), np.array([r[1] for r in rays]))
    assert np.linalg.norm(est - target) < 1e-6


def test_covariance_intersection_is_consistent_and_no_worse_than_either() -> None:
    xa, xb = np.array([0.0, 0.0]), np.array([1.0, 0.0])
    pa, pb = np.diag([1.0, 4.0]), np.diag([4.0, 1.0])
    x, p, w = fusion.covariance_intersection(xa, pa, xb, pb)
    assert 0.0 < w < 1.0
    assert np.trace(p) < min(np.trace(pa), np.trace(pb))
    # CI bound: P^-1 = w Pa^-1 + (1-w) Pb^-1 is never more confident than the naive (independent) fusion
    naive = np.linalg.inv(np.linalg.inv(pa) + np.linalg.inv(pb))
    assert np.all(np.linalg.eigvalsh(p - naive) >= -1e-12)
    assert 0.0 <= x[0] <= 1.0


def test_geolocation_is_unbiased_in_monte_carlo() -> None:
    """Mean error over runs is within 4 standard errors of zero, for one UAV (size ranging) and two UAVs."""
    rng = make_rng(2024)
    cam = fusion.Camera()
    for n_uavs, tol in ((1, 0.25), (2, 0.02)):
        errs = []
        for _ in range(40):
            r = fusion.simulate_geolocation(rng, cam, n_uavs, 12.0, 60, 0.05, 0.5, 2.5, 0.1)
            errs.append((r["estimate"] - r["truth"])[-1])
        e = np.array(errs)
        mean, se = e.mean(axis=0), e.std(axis=0, ddof=1) / np.sqrt(len(e))
        assert np.all(np.abs(mean) <= 4 * se + 1e-3), (n_uavs, mean, se)
        assert np.sqrt(np.mean(np.sum(e**2, axis=1))) < tol * 12.0 / 2  # and accurate
    # two UAVs beat one by far (bearings fix the range that size only estimates)


def test_two_uavs_beat_one() -> None:
    cam = fusion.Camera()
    one = fusion.simulate_geolocation(make_rng(5), cam, 1)["error"][30:]
    two = fusion.simulate_geolocation(make_rng(5), cam, 2)["error"][30:]
    tri = fusion.simulate_geolocation(make_rng(5), cam, 2, method="triangulate")["error"][30:]
    assert np.sqrt(np.mean(two**2)) < 0.3 * np.sqrt(np.mean(one**2))
    assert np.sqrt(np.mean(tri**2)) < 0.5
