"""Leader-follower formation control law with collision avoidance (the seed's D8 algorithm, written out).

Formation (per follower i, leader L; positions p, ground velocities v, all (3,) East/North/up, m and m/s)::

    d_i   = TT(chi_L) (h_i - h_L)                         slot offset from the leader, m
    e_i   = p_i - p_L - d_i                                formation error, m
    v_d   = v_L + dd_i/dt - Kf e_i + u_avoid               outer loop (desired velocity), m/s
    a_i   = a_ff + Kv (v_i - v_d)                          inner loop (desired acceleration), m/s^2
    a_ff  = a_L + d2d_i/dt2                                slot acceleration feed-forward (optional)

``TT(chi)`` rotates the formation frame (right, forward, up) into East/North/up by the leader's ground track
``chi_L`` (or is the identity for a fixed frame), so ``dd_i/dt = chi_L' dTT/dchi (h_i - h_L)`` and
``d2d_i/dt2 = -chi_L'^2 d_i`` (horizontal part) for a steady turn. With ``v_i = v_d`` the error obeys
``de_i/dt = -Kf e_i``: exponential convergence at rate Kf (0.012 1/s: 83 s time constant).

The desired horizontal ground track is kept within ``max_track_offset`` of the leader's (a fixed-wing UAV
cannot fly backwards; far-away slots are reached by flying slower or sideways, not by turning around).

Collision avoidance: a Lyapunov avoidance function (Stipanovic, Hokayem, Spong, Siljak, "Cooperative
avoidance control for multiagent systems", ASME J. Dyn. Sys. Meas. Control 129(5), 2007), evaluated on the
*predicted* miss distance, because a UAV with a 100 m turn radius must react before it is close::

    r = p_i - p_j,   w = v_i - v_j,   tau* = clip(-r.w / |w|^2, 0, T_h),   q = r + w tau*,   d = |q|
    V_ij(d) = ( min(0, (d^2 - R^2) / (max(d^2 - rho^2, 0) + eps)) )^2
    u_ij    = -k_a dV_ij/dd * dir_ij,       |u_avoid| = |sum_j u_ij| <= u_max

``V_ij`` is zero for ``d >= R`` (R = ``activation``), grows without bound as ``d -> rho`` (``rhoa``; the
regulariser ``epsa`` keeps it finite at and inside rho, where the push is held at its value at rho, i.e. at
``u_max``), and its gradient is continuous at R. Followers take
full responsibility for the leader (the leader flies its path). The direction
``dir_ij = normalise(q/|q| + b_r right(w) + b_z s_ij e_up)`` adds a pass-on-the-right component (``right(w)``
is the horizontal unit vector to the right of the relative velocity, so both of a head-on pair veer right)
and a vertical split (``s_ij = +1`` when ``i < j``: the lower id climbs). These break the symmetric head-on
deadlock in which the pure gradient is anti-parallel to the formation attraction. ``Ra`` itself is the
protected radius the metrics check.

Commands: the desired acceleration is realised through the vehicle's autopilot, whose airspeed, yaw and
altitude loops behave as first-order lags ``tau_v, tau_psi, tau_h``. Over a control period ``dt`` the wanted
changes are ``dv = a_long dt`` and ``dpsi = r dt`` (``a_long`` along the air velocity, ``r = a_lat / v``) and the
commands invert the zero-order-hold response of the lags::

    v_cmd   = v + dv / (1 - exp(-dt / tau_v)),     psi_cmd = psi + dpsi / (1 - exp(-dt / tau_psi))
    h_cmd   = h + tau_h (v_z + a_z dt)

each clipped to the limits (amax, dpsimax, vmin..vmax, climb angle); a clip counts as a saturation.
Air-relative acceleration = ground acceleration minus the estimated wind acceleration.

Symbols -> names: Kf kf, Kv kv, epsa eps, rhoa rho, R activation, T_h horizon, k_a gain, b_r right_bias,
b_z vertical_bias, u_max max_speed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from masc.core.geometry import rotation_en, wrap_pi

SAT_AIRSPEED, SAT_YAW_RATE, SAT_ACCEL, SAT_CLIMB = range(4)
SAT_CHANNELS = ("airspeed", "yaw_rate", "acceleration", "climb")


@dataclass(frozen=True)
class AvoidParams:
    rho: float = 19.9
    eps: float = 0.1
    activation: float = 60.0
    horizon: float = 15.0
    gain: float = 3.0
    max_speed: float = 10.0
    right_bias: float = 0.5
    vertical_bias: float = 0.5
    enabled: bool = True


@dataclass(frozen=True)
class LawParams:
    """Gains, limits and autopilot lags of a follower's control law (SI units, angles in rad)."""

    kv: np.ndarray
    kf: np.ndarray
    dt: float = 1.0
    feedforward: bool = True
    v_min: float = 12.4
    v_max: float = 16.4
    a_max: float = 3.0
    r_max: float = 7.1 * math.pi / 180
    climb_max: float = 13.0 * math.pi / 180
    tau_v: float = 2.0
    tau_psi: float = 1.67
    tau_h: float = 4.0
    max_track_offset: float = math.pi / 3
    frame_fixed: bool = False
    kv_diagonal: tuple[float, float, float] | None = field(init=False, default=None, repr=False, compare=False)
    kf_diagonal: tuple[float, float, float] | None = field(init=False, default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "kv_diagonal", _diagonal(self.kv))
        object.__setattr__(self, "kf_diagonal", _diagonal(self.kf))


Vec3 = tuple[float, float, float]
Vector = Sequence[float] | np.ndarray
"""A 3-vector as floats or as an array (the node works in floats, the tests and notebooks in arrays)."""


def _diagonal(k: np.ndarray) -> Vec3 | None:
    """The diagonal of a (3, 3) gain that has nothing off it, else None."""
    k = np.asarray(k, dtype=float)
    if k.shape != (3, 3) or np.any(k - np.diag(np.diagonal(k))):
        return None
    d = np.diagonal(k).tolist()
    return (d[0], d[1], d[2])


def apply_gain(k: np.ndarray, diagonal: Vec3 | None, x: Vector) -> Vec3:
    """``K x`` for a (3, 3) gain. A diagonal gain (the seed's) multiplies component by component, which gives
    the values of the matrix product (the off-diagonal terms add exact zeros); any other takes numpy's."""
    if diagonal is not None:
        return (diagonal[0] * x[0], diagonal[1] * x[1], diagonal[2] * x[2])
    r = (np.asarray(k, dtype=float) @ np.array(x, dtype=float)).tolist()
    return (r[0], r[1], r[2])


def frame_rotation(chi: float, fixed: bool) -> np.ndarray:
    """TT: (3, 3) rotation of the formation frame for leader track ``chi`` (rad); identity when fixed."""
    return np.eye(3) if fixed else rotation_en(chi)


def slot_terms(chi: float, chi_dot: float, rel_offset: np.ndarray, fixed: bool) -> tuple[np.ndarray, ...]:
    """Slot offset d (3,), its rate dd/dt and acceleration d2d/dt2 for ``rel_offset = h_i - h_L`` (3,)."""
    d = frame_rotation(chi, fixed) @ rel_offset
    if fixed:
        z = np.zeros(3)
        return d, z, z
    c, s = math.cos(chi), math.sin(chi)
    dr = np.array([[-s, c, 0.0], [-c, -s, 0.0], [0.0, 0.0, 0.0]])
    dd = chi_dot * (dr @ rel_offset)
    ddd = np.array([-chi_dot * chi_dot * d[0], -chi_dot * chi_dot * d[1], 0.0])
    return d, dd, ddd


def track_rate(v: Vector, a: Vector) -> float:
    """Rate (rad/s, clockwise > 0) of the ground track of velocity ``v`` under acceleration ``a`` (East, North)."""
    den = v[0] * v[0] + v[1] * v[1]
    return 0.0 if den < 1e-9 else float((a[0] * v[1] - a[1] * v[0]) / den)


def limit_track(v_d: np.ndarray, chi_ref: float, max_offset: float) -> np.ndarray:
    """Rotate the horizontal part of ``v_d`` to within ``max_offset`` (rad) of track ``chi_ref``; keeps its speed."""
    return np.array(list(limit_track_of((float(v_d[0]), float(v_d[1]), float(v_d[2])), chi_ref, max_offset)))


def limit_track_of(v_d: Vec3, chi_ref: float, max_offset: float) -> Vec3:
    """:func:`limit_track` in floats (what the follower node runs every step)."""
    sp = math.hypot(v_d[0], v_d[1])
    if sp < 1e-9:
        return v_d
    chi = math.atan2(v_d[0], v_d[1])
    off = float(wrap_pi(chi - chi_ref))
    if abs(off) <= max_offset:
        return v_d
    chi2 = chi_ref + math.copysign(max_offset, off)
    return (sp * math.sin(chi2), sp * math.cos(chi2), v_d[2])


def avoidance_velocity(
    own_id: int,
    p_i: Vector,
    v_i: Vector,
    ids: Sequence[int] | np.ndarray,
    p: Sequence[Vector] | np.ndarray,
    v: Sequence[Vector] | np.ndarray,
    prm: AvoidParams,
) -> np.ndarray:
    """Avoidance velocity u_avoid (3,) of UAV ``own_id`` from neighbours ``ids`` at ``p``, ``v`` (m, 3): arrays,
    or lists of rows (the follower node's, which keeps the common far-apart case free of numpy)."""
    if not prm.enabled or len(ids) == 0:
        return np.zeros(3)
    big = prm.activation * prm.activation
    # Cheap screening in plain floats (the common case: nobody is predicted within the activation radius).
    px, py, pz = float(p_i[0]), float(p_i[1]), float(p_i[2])
    vx, vy, vz = float(v_i[0]), float(v_i[1]), float(v_i[2])
    near = False
    rows_p = p.tolist() if isinstance(p, np.ndarray) else p
    rows_v = v.tolist() if isinstance(v, np.ndarray) else v
    for (qx, qy, qz), (ux, uy, uz) in zip(rows_p, rows_v, strict=True):
        rx, ry, rz = px - qx, py - qy, pz - qz
        wx, wy, wz = vx - ux, vy - uy, vz - uz
        ww = wx * wx + wy * wy + wz * wz
        tau = min(max(-(rx * wx + ry * wy + rz * wz) / ww, 0.0), prm.horizon) if ww > 1e-9 else 0.0
        if (rx + wx * tau) ** 2 + (ry + wy * tau) ** 2 + (rz + wz * tau) ** 2 < big:
            near = True
            break
    if not near:
        return np.zeros(3)
    p_i, v_i = np.asarray(p_i, dtype=float), np.asarray(v_i, dtype=float)
    p, v = np.asarray(p, dtype=float).reshape(-1, 3), np.asarray(v, dtype=float).reshape(-1, 3)
    ids = np.asarray(ids, dtype=int)
    r = p_i[None, :] - p
    w = v_i[None, :] - v
    ww = np.einsum("ij,ij->i", w, w)
    rw = np.einsum("ij,ij->i", r, w)
    tau = np.clip(-rw / np.maximum(ww, 1e-9), 0.0, prm.horizon)
    q = r + w * tau[:, None]
    d2 = np.einsum("ij,ij->i", q, q)
    act = d2 < big
    if not act.any():
        return np.zeros(3)
    q, d2, w, r = q[act], d2[act], w[act], r[act]
    other = ids[act]
    d = np.sqrt(d2)
    # |dV/dd|, evaluated no closer than rho (inside rho the regularised V is flat; keep its largest push).
    dg = np.maximum(d, prm.rho)
    den = np.maximum(dg * dg - prm.rho * prm.rho, 0.0) + prm.eps
    f = (dg * dg - big) / den
    grad = 4.0 * np.abs(f) * dg * (big - prm.rho * prm.rho) / (den * den)
    mag = np.minimum(prm.gain * grad, prm.max_speed)
    n = np.where(d[:, None] > 1e-6, q / np.maximum(d, 1e-6)[:, None], 0.0)
    # Right of the relative velocity (fall back to the right of the bearing when moving together).
    base = np.where((np.abs(w[:, 0]) + np.abs(w[:, 1]))[:, None] > 1e-3, w[:, :2], -r[:, :2])
    right = np.column_stack([base[:, 1], -base[:, 0], np.zeros(len(d))])
    right /= np.maximum(np.linalg.norm(right, axis=1), 1e-9)[:, None]
    up = np.where(own_id < other, 1.0, -1.0)
    direction = n + prm.right_bias * right
    direction[:, 2] += prm.vertical_bias * up
    direction /= np.maximum(np.linalg.norm(direction, axis=1), 1e-9)[:, None]
    u = (mag[:, None] * direction).sum(axis=0)
    norm = float(np.linalg.norm(u))
    if norm > prm.max_speed:
        u *= prm.max_speed / norm
    return np.asarray(u)


def desired_velocity(
    p_i: np.ndarray,
    p_l: np.ndarray,
    v_l: np.ndarray,
    d: np.ndarray,
    dd: np.ndarray,
    law: LawParams,
) -> np.ndarray:
    """Outer loop without avoidance: ``v_L + dd/dt - Kf e``, its track limited around the leader's."""
    return np.array(list(desired_velocity_of(p_i, p_l, v_l, d, dd, law)))


def desired_velocity_of(
    p_i: Vector,
    p_l: Vector,
    v_l: Vector,
    d: Vector,
    dd: Vector,
    law: LawParams,
) -> Vec3:
    """:func:`desired_velocity` in floats."""
    e = (p_i[0] - p_l[0] - d[0], p_i[1] - p_l[1] - d[1], p_i[2] - p_l[2] - d[2])
    ke = apply_gain(law.kf, law.kf_diagonal, e)
    v_d = (v_l[0] + dd[0] - ke[0], v_l[1] + dd[1] - ke[1], v_l[2] + dd[2] - ke[2])
    chi_l = math.atan2(v_l[0], v_l[1])
    return limit_track_of(v_d, chi_l, law.max_track_offset)


def inner_loop(v_i: np.ndarray, v_d: np.ndarray, a_ff: np.ndarray, law: LawParams) -> np.ndarray:
    """``a = a_ff + Kv (v_i - v_d)`` (3,), m/s^2."""
    return np.array(list(inner_loop_of(v_i, v_d, a_ff, law)))


def inner_loop_of(v_i: Vector, v_d: Vector, a_ff: Vector, law: LawParams) -> Vec3:
    """:func:`inner_loop` in floats."""
    kx = apply_gain(law.kv, law.kv_diagonal, (v_i[0] - v_d[0], v_i[1] - v_d[1], v_i[2] - v_d[2]))
    if not law.feedforward:
        return (0.0 + kx[0], 0.0 + kx[1], 0.0 + kx[2])
    return (a_ff[0] + kx[0], a_ff[1] + kx[1], a_ff[2] + kx[2])


def to_commands(
    a: Vector,
    v_air: float,
    psi: float,
    gamma: float,
    h: float,
    v_z: float,
    wind_acc: Vector,
    law: LawParams,
) -> tuple[np.ndarray, np.ndarray]:
    """Airspeed (m/s), altitude (m), yaw (rad) command (3,) realising acceleration ``a``; saturation flags (4,)."""
    flags = np.zeros(4, dtype=bool)
    ae = a[0] - wind_acc[0]
    an = a[1] - wind_acc[1]
    sp, cp = math.sin(psi), math.cos(psi)
    a_long = ae * sp + an * cp
    a_lat = ae * cp - an * sp
    if abs(a_long) > law.a_max:
        flags[SAT_ACCEL] = True
        a_long = math.copysign(law.a_max, a_long)
    vh = max(v_air * math.cos(gamma), 1.0)
    r = a_lat / vh
    if abs(r) > law.r_max:
        flags[SAT_YAW_RATE] = True
        r = math.copysign(law.r_max, r)
    v_next = v_air + a_long * law.dt
    if v_next < law.v_min or v_next > law.v_max:
        flags[SAT_AIRSPEED] = True
        v_next = min(max(v_next, law.v_min), law.v_max)
    v_cmd = v_air + (v_next - v_air) / (1.0 - math.exp(-law.dt / law.tau_v))
    v_cmd = min(max(v_cmd, law.v_min), law.v_max)
    psi_cmd = psi + r * law.dt / (1.0 - math.exp(-law.dt / law.tau_psi))
    vz_lim = v_air * math.sin(0.95 * law.climb_max)
    vz_next = v_z + a[2] * law.dt
    if abs(vz_next) > vz_lim:
        flags[SAT_CLIMB] = True
        vz_next = math.copysign(vz_lim, vz_next)
    h_cmd = h + law.tau_h * vz_next
    psi_cmd = float(wrap_pi(psi_cmd))
    return np.array([v_cmd, h_cmd, psi_cmd]), flags
