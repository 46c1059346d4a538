"""Data fusion: geolocation of the detected quadrotor from one or several observer UAVs (layers 1 and 2).

Frames: world NED (north, east, down, metres); body FRD (forward, right, down) with attitude
:math:`R_{wb} = R_z(\\psi) R_y(\\theta) R_x(\\phi)`; camera (x right, y down, z optical axis) mounted with
:math:`R_{bc} = R_{mount} R_{bc,0}`, where :math:`R_{bc,0}` maps the optical axis to body forward.

Layer 1 (one UAV). A detection's centre pixel ``(u, v)`` is undistorted (OpenCV's Brown-Conrady model
``k1, k2, p1, p2, k3``) to normalised coordinates :math:`(x_n, y_n)`; the ray is :math:`d_c = (x_n, y_n, 1)`.
The depth follows from the apparent size :math:`s` (pixels) and the target span :math:`S` (metres),
:math:`Z = f S / s`, so :math:`p = c + R_{wc} Z d_c` with :math:`c` the camera position.
An EKF over :math:`x = (p, v)` (constant velocity, white acceleration of standard deviation ``accel_m_s2``)
uses the measurement :math:`z = (x_n, y_n, s/f)` with :math:`h(x) = (X/Z, Y/Z, S/Z)`,
:math:`(X, Y, Z) = R_{cw}(p - c)`, noise :math:`R = \\mathrm{diag}(\\sigma_{px}^2/f^2, \\sigma_{px}^2/f^2,
(\\sigma_s s/f)^2)`; the Jacobian is :math:`\\partial h/\\partial p = J R_{cw}` with
:math:`J = \\frac{1}{Z}\\begin{bmatrix}1&0&-X/Z\\\\0&1&-Y/Z\\\\0&0&-S/Z\\end{bmatrix}`.

Layer 2 (several UAVs). Bearings from several UAVs are triangulated (least squares intersection of rays,
:math:`p = (\\sum_i A_i)^{-1} \\sum_i A_i c_i`, :math:`A_i = I - d_i d_i^T`), or all measurements update one
shared EKF; when two UAVs' local estimates have unknown correlation they are fused by covariance intersection
(Julier and Uhlmann, 1997): :math:`P^{-1} = \\omega P_a^{-1} + (1-\\omega) P_b^{-1}`,
:math:`\\hat x = P(\\omega P_a^{-1} x_a + (1-\\omega) P_b^{-1} x_b)`, with :math:`\\omega` minimising
:math:`\\mathrm{tr}\\,P`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from masc.core.rng import Generator


def rot_zyx(roll_deg: float, pitch_deg: float, yaw_deg: float) -> np.ndarray:
    """:math:`R_z(\\psi) R_y(\\theta) R_x(\\phi)`: body (or mount) to parent frame, (3, 3)."""
    r, p, y = np.radians([roll_deg, pitch_deg, yaw_deg])
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return np.asarray(rz @ ry @ rx)


R_BC0 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
"""Camera axes (right, down, optical) in body axes (forward, right, down) for a forward-looking camera."""


@dataclass(frozen=True)
class Camera:
    """Pinhole camera with Brown-Conrady distortion, and its mount on the UAV."""

    fx: float = 554.0
    fy: float = 554.0
    cx: float = 320.0
    cy: float = 240.0
    dist: tuple[float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0)
    mount_rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    mount_offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])

    @property
    def f(self) -> float:
        return 0.5 * (self.fx + self.fy)

    def r_bc(self) -> np.ndarray:
        return np.asarray(rot_zyx(*self.mount_rpy_deg) @ R_BC0)


@dataclass(frozen=True)
class Pose:
    """Observer UAV pose: position NED (m) and attitude roll/pitch/yaw (deg)."""

    position_m: tuple[float, float, float]
    rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)


def camera_frame(cam: Camera, pose: Pose) -> tuple[np.ndarray, np.ndarray]:
    """Camera centre in the world (3,) and :math:`R_{wc}` (3, 3)."""
    r_wb = rot_zyx(*pose.rpy_deg)
    c = np.asarray(pose.position_m, float) + r_wb @ np.asarray(cam.mount_offset_m, float)
    return c, r_wb @ cam.r_bc()


def undistort(cam: Camera, uv: np.ndarray) -> np.ndarray:
    """Pixels (n, 2) -> normalised image coordinates (n, 2)."""
    pts = np.asarray(uv, np.float64).reshape(-1, 1, 2)
    out = cv2.undistortPoints(pts, cam.K, np.asarray(cam.dist, np.float64))
    return np.asarray(out.reshape(-1, 2))


def project(cam: Camera, pose: Pose, p_world: np.ndarray, span_m: float) -> tuple[np.ndarray, float, float]:
    """Pixel (2,) of a world point with distortion, its apparent size (px) and depth (m)."""
    c, r_wc = camera_frame(cam, pose)
    pc = r_wc.T @ (np.asarray(p_world, float) - c)
    rvec = np.zeros(3)
    img, _ = cv2.projectPoints(pc.reshape(1, 1, 3), rvec, np.zeros(3), cam.K, np.asarray(cam.dist, np.float64))
    return img.reshape(2), cam.f * span_m / pc[2], float(pc[2])


def geolocate(cam: Camera, pose: Pose, uv: np.ndarray, size_px: float, span_m: float) -> np.ndarray:
    """Single-frame position (3,) from the box centre pixel and apparent size."""
    xn = undistort(cam, np.asarray(uv).reshape(1, 2))[0]
    c, r_wc = camera_frame(cam, pose)
    depth = cam.f * span_m / size_px
    return np.asarray(c + r_wc @ (depth * np.array([xn[0], xn[1], 1.0])))


def bearing(cam: Camera, pose: Pose, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Camera centre (3,) and unit ray (3,) in the world of a pixel."""
    xn = undistort(cam, np.asarray(uv).reshape(1, 2))[0]
    c, r_wc = camera_frame(cam, pose)
    d = r_wc @ np.array([xn[0], xn[1], 1.0])
    return c, d / np.linalg.norm(d)


def triangulate(centres: np.ndarray, rays: np.ndarray) -> np.ndarray:
    """Least-squares intersection (3,) of rays (n, 3) from centres (n, 3); n >= 2, not parallel."""
    a = np.zeros((3, 3))
    b = np.zeros(3)
    for c, d in zip(np.asarray(centres), np.asarray(rays), strict=True):
        m = np.eye(3) - np.outer(d, d)
        a += m
        b += m @ c
    return np.asarray(np.linalg.solve(a, b))


def covariance_intersection(
    xa: np.ndarray, pa: np.ndarray, xb: np.ndarray, pb: np.ndarray, n_grid: int = 101
) -> tuple[np.ndarray, np.ndarray, float]:
    """Fuse two estimates of unknown correlation; returns (x, P, omega)."""
    ia, ib = np.linalg.inv(pa), np.linalg.inv(pb)
    best = (np.inf, 0.5)
    for w in np.linspace(0.0, 1.0, n_grid):
        tr = float(np.trace(np.linalg.inv(w * ia + (1 - w) * ib)))
        if tr < best[0]:
            best = (tr, float(w))
    w = best[1]
    p = np.linalg.inv(w * ia + (1 - w) * ib)
    return p @ (w * ia @ xa + (1 - w) * ib @ xb), p, w


@dataclass
class GeoEKF:
    """EKF over the target's position and velocity (NED, m and m/s)."""

    span_m: float
    pixel_sigma_px: float = 2.5
    size_sigma: float = 0.1
    accel_m_s2: float = 1.0
    x: np.ndarray = field(default_factory=lambda: np.zeros(6))
    P: np.ndarray = field(default_factory=lambda: np.eye(6) * 1e6)
    initialised: bool = False

    def predict(self, dt: float) -> None:
        F = np.eye(6)
        F[:3, 3:] = dt * np.eye(3)
        G = np.vstack([0.5 * dt * dt * np.eye(3), dt * np.eye(3)])
        self.x = F @ self.x
        self.P = F @ self.P @ F.T + self.accel_m_s2**2 * (G @ G.T)

    def update(self, cam: Camera, pose: Pose, uv: np.ndarray, size_px: float | None) -> None:
        """Correct with one detection (centre pixel, apparent size; size None = bearing only)."""
        xn = undistort(cam, np.asarray(uv).reshape(1, 2))[0]
        c, r_wc = camera_frame(cam, pose)
        f = cam.f
        if not self.initialised:
            if size_px is None:
                return
            p0 = geolocate(cam, pose, uv, size_px, self.span_m)
            depth = f * self.span_m / size_px
            sd_lat = depth * self.pixel_sigma_px / f
            pc = np.diag([sd_lat**2, sd_lat**2, (depth * self.size_sigma) ** 2])
            self.x = np.r_[p0, 0.0, 0.0, 0.0]
            self.P = np.zeros((6, 6))
            self.P[:3, :3] = r_wc @ pc @ r_wc.T
            self.P[3:, 3:] = np.eye(3) * 4.0
            self.initialised = True
            return
        pc_ = r_wc.T @ (self.x[:3] - c)
        X, Y, Z = pc_
        if Z <= 0.1:
            return
        jac = np.array([[1 / Z, 0, -X / Z**2], [0, 1 / Z, -Y / Z**2], [0, 0, -self.span_m / Z**2]])
        h = np.array([X / Z, Y / Z, self.span_m / Z])
        z = np.array([xn[0], xn[1], (size_px or 0.0) / f])
        R = np.diag([(self.pixel_sigma_px / f) ** 2] * 2 + [(self.size_sigma * (size_px or 0.0) / f) ** 2])
        H = np.zeros((3, 6))
        H[:, :3] = jac @ r_wc.T
        if size_px is None:
            H, z, h, R = H[:2], z[:2], h[:2], R[:2, :2]
        S = H @ self.P @ H.T + R
        K = self.P @ H.T @ np.linalg.inv(S)
        self.x = self.x + K @ (z - h)
        self.P = (np.eye(6) - K @ H) @ self.P


def look_at_pose(position: np.ndarray, target: np.ndarray) -> Pose:
    """A level-ish pose whose forward camera points at ``target`` (yaw and pitch only)."""
    d = np.asarray(target, float) - np.asarray(position, float)
    yaw = np.degrees(np.arctan2(d[1], d[0]))
    pitch = np.degrees(np.arctan2(-d[2], np.hypot(d[0], d[1])))
    return Pose(tuple(map(float, position)), (0.0, float(pitch), float(yaw)))  # type: ignore[arg-type]


def simulate_geolocation(
    rng: Generator,
    cam: Camera,
    n_uavs: int = 1,
    range_m: float = 12.0,
    n_frames: int = 100,
    dt: float = 0.05,
    span_m: float = 0.5,
    pixel_sigma_px: float = 2.5,
    size_sigma: float = 0.1,
    method: str = "ekf",
) -> dict[str, np.ndarray]:
    """Monte Carlo run: a target moving about a point at ``range_m`` from the observers, noisy detections.

    ``method``: ``ekf`` (one shared EKF over every UAV's measurements, with size), ``triangulate`` (per-frame
    least-squares bearings, n_uavs >= 2), ``ci`` (one EKF per UAV, fused by covariance intersection).
    Returns true and estimated positions (n_frames, 3) and the per-frame error (n_frames,).
    """
    centre = np.array([0.0, 0.0, -20.0])
    angles = np.radians(rng.uniform(0, 360) + np.arange(n_uavs) * 90.0)
    observers = [centre + range_m * np.array([np.cos(a), np.sin(a), 0.0]) for a in angles]
    t = np.arange(n_frames) * dt
    omega = rng.uniform(0.3, 0.6)
    truth = centre + np.stack([0.8 * np.sin(omega * t), 0.8 * np.cos(omega * t) - 0.8, 0.3 * np.sin(2 * omega * t)], 1)
    poses = [look_at_pose(o, centre) for o in observers]
    filters = [GeoEKF(span_m, pixel_sigma_px, size_sigma) for _ in range(n_uavs if method == "ci" else 1)]
    est = np.zeros_like(truth)
    for k in range(n_frames):
        meas = []
        for pose in poses:
            uv, s, _ = project(cam, pose, truth[k], span_m)
            uv = uv + rng.normal(0, pixel_sigma_px, 2)
            s = s * (1.0 + rng.normal(0, size_sigma))
            meas.append((pose, uv, s))
        if method == "triangulate":
            cs, ds = zip(*(bearing(cam, p, uv) for p, uv, _ in meas), strict=True)
            est[k] = triangulate(np.array(cs), np.array(ds))
            continue
        for f in filters:
            if f.initialised:
                f.predict(dt)
        if method == "ci":
            for f, (pose, uv, s) in zip(filters, meas, strict=True):
                f.update(cam, pose, uv, s)
            x, P = filters[0].x, filters[0].P
            for f in filters[1:]:
                x, P, _ = covariance_intersection(x, P, f.x, f.P)
            est[k] = x[:3]
        else:
            for pose, uv, s in meas:
                filters[0].update(cam, pose, uv, s)
            est[k] = filters[0].x[:3]
    err = np.linalg.norm(est - truth, axis=1)
    return {"truth": truth, "estimate": est, "error": err}
