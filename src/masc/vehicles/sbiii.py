"""SB-III point-mass model of a small fixed-wing UAV, flown through its own autopilot.

The seed's UAV model (``DoPrimitive.m``) is not published; this module writes it down from standard
point-mass flight mechanics (Stevens & Lewis, *Aircraft Control and Simulation*, ch. 2-3; Beard & McLain,
*Small Unmanned Aircraft*, 2012, ch. 4 and 9) with the seed's ten states and three commands.

States (columns of an ``(n, 10)`` array, one row per UAV)
    ``x`` East (m), ``y`` North (m), ``h`` height (m), ``v`` airspeed (m/s), ``gamma`` flight-path angle (rad),
    ``psi`` yaw = heading of the air velocity, clockwise from North (rad, as :mod:`masc.core.geometry`),
    ``phi`` bank (rad, right wing down > 0), ``omega`` roll rate (rad/s), ``Cl`` lift coefficient (-),
    ``T`` thrust (N).
Commands (columns of ``(n, 3)``)
    ``airspeed`` (m/s), ``altitude`` (m), ``yaw`` (rad).
Wind
    ``[wx, wy, ax, ay]``: velocity (m/s) and acceleration (m/s^2) of the air mass, East and North.

Equations (air-relative point mass; ``u`` = unit air velocity, ``n_up`` and ``n_r`` its up and right normals)::

    q = rho v^2 / 2,   L = q S Cl,   D = q S (CD0 + k Cl^2)
    dx/dt = v cos(gamma) sin(psi) + wx,   dy/dt = v cos(gamma) cos(psi) + wy,   dh/dt = v sin(gamma)
    dv/dt          = (T - D)/m - g sin(gamma) - A_u
    v dgamma/dt    = L cos(phi)/m - g cos(gamma) - A_up
    v cos(gamma) dpsi/dt = L sin(phi)/m - A_r
    dphi/dt = omega,   domega/dt = (k_phi (phi_c - phi) - omega) / tau_omega
    dCl/dt  = (Cl_c - Cl) / tau_Cl,    dT/dt = (T_c - T) / tau_T

with ``A_u = cos(gamma)(ax sin(psi) + ay cos(psi))``, ``A_up = -sin(gamma)(ax sin(psi) + ay cos(psi))`` and
``A_r = ax cos(psi) - ay sin(psi)`` the wind acceleration projected on ``u``, ``n_up``, ``n_r``: the air-relative
velocity of a vehicle in an accelerating air mass changes by ``-dW/dt`` (inertial term), while its ground
velocity is the air velocity plus ``W``.

Autopilot (inner loops, each commanding only a fraction ``margin`` of its envelope limit)::

    a_v     = clip(k_v (clip(v_cmd, v_min + dv, v_max - dv) - v), +-margin a_max)
    T_c     = clip(D + m g sin(gamma) + m a_v + m A_u, T_min, T_max)
    hdot_c  = clip(k_h (h_cmd - h), -v sin(gamma_down), v sin(margin gamma_max)),  gamma_c = asin(hdot_c / v)
    n_z     = g cos(gamma) + v k_gamma (gamma_c - gamma) + A_up              (normal load wanted, m/s^2)
    r_c     = clip(k_psi wrap(psi_cmd - psi), +-margin r_max)                  (turn rate wanted)
    n_y     = v cos(gamma) r_c + A_r
    phi_c   = clip(atan2(n_y, n_z), +-margin phi_max)
    Cl_c    = clip(m n_z / (q S cos(phi)), Cl_min, Cl_max)                     (with the updated bank)

so that in steady flight ``dv/dt = a_v``, ``dgamma/dt = k_gamma (gamma_c - gamma)`` and ``dpsi/dt = r_c``: the
autopilot inverts the point-mass dynamics (feedback linearisation) and its commands stay inside the envelope
of :class:`~masc.vehicles.limits.FixedWingLimits` (airspeed, forward acceleration, yaw rate, bank, climb).
The roll loop is a critically-overdamped second-order system (no overshoot), so the bank stays inside the
bank command's range; thrust and lift lags are first order (no overshoot).

Integration, per step ``dt``: the thrust and lift lags are solved exactly (``exp(-dt/tau)``), the linear roll
loop by its exact zero-order-hold transition matrix; then ``v``, ``gamma``, ``psi`` by explicit Euler from the
updated actuator states (semi-implicit), then the position. Stable for ``dt <= 0.5 s``; the formation
toolbox uses ``dt = 1/3 s`` (``loopnum = 3`` sub-steps of a 1 s control period).

Assumptions: thrust along the air velocity, no sideslip (coordinated turns), constant air density (ISA at
300 m), flat non-rotating Earth, the autopilot measures its own air data and the wind acceleration (air-data
plus inertial navigation). Descent is limited to ``gamma_down_deg`` so that airspeed can be held with the
available reverse thrust; the envelope's climb limit bounds ascent.

Parameters (SB-III class: a ~4 kg, 2 m span electric fixed wing; the SB-III data sheet is not public, so the
airframe numbers are estimates for that class): mass 4.0 kg, wing area 0.55 m^2 (span 2.0 m, aspect ratio
7.3), CD0 0.03 and Oswald factor 0.8 (k = 1/(pi e AR) = 0.055), typical of small UAV airframes (Beard &
McLain, table E.2 "Aerosonde": CD0 0.043, e 0.9); Cl in [-0.5, 1.2]; thrust -6..25 N (a windmilling
propeller and reverse pitch give a little braking, T/W 0.64 climbs 13 deg while accelerating); actuator lags
0.3 s (thrust) and 0.1 s (lift); roll loop ``k_phi`` 2.5 1/s, ``tau_omega`` 0.08 s. The envelope is the seed's.

Symbols -> names: ``m`` mass_kg, ``S`` wing_area_m2, ``CD0`` cd0, ``k`` k_induced, ``rho`` rho_kg_m3,
``k_v`` k_v_1_s, ``k_h`` k_h_1_s, ``k_gamma`` k_gamma_1_s, ``k_psi`` k_psi_1_s, ``k_phi`` k_phi_1_s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from masc.core.geometry import wrap_pi
from masc.core.units import DEG, G0_M_S2
from masc.vehicles.limits import FixedWingLimits

X, Y, H, V, GAMMA, PSI, PHI, OMEGA, CL, T = range(10)
STATE_FIELDS = ("x", "y", "h", "v", "gamma", "psi", "phi", "omega", "Cl", "T")
AIRSPEED, ALTITUDE, YAW = range(3)
COMMAND_FIELDS = ("airspeed", "altitude", "yaw")
N_STATES = 10


@dataclass(frozen=True)
class SBIIIParams:
    """Airframe, actuators and autopilot of an SB-III class UAV (SI units; sources in the module docstring)."""

    limits: FixedWingLimits = field(default_factory=FixedWingLimits)
    mass_kg: float = 4.0
    wing_area_m2: float = 0.55
    cd0: float = 0.03
    k_induced: float = 0.055
    rho_kg_m3: float = 1.19
    cl_min: float = -0.5
    cl_max: float = 1.2
    thrust_min_n: float = -6.0
    thrust_max_n: float = 25.0
    tau_thrust_s: float = 0.2
    tau_cl_s: float = 0.1
    k_phi_1_s: float = 2.5
    tau_omega_s: float = 0.08
    k_v_1_s: float = 0.5
    k_psi_1_s: float = 0.6
    k_h_1_s: float = 0.25
    k_gamma_1_s: float = 1.0
    gamma_down_deg: float = 8.0
    margin: float = 0.95
    airspeed_margin_m_s: float = 0.3
    speed_protect_m_s: float = 1.0
    turn_protect: float = 0.98

    def __post_init__(self) -> None:
        for name in (
            "mass_kg",
            "wing_area_m2",
            "rho_kg_m3",
            "tau_thrust_s",
            "tau_cl_s",
            "k_phi_1_s",
            "tau_omega_s",
            "k_v_1_s",
            "k_psi_1_s",
            "k_h_1_s",
            "k_gamma_1_s",
            "gamma_down_deg",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0")
        if not 0 < self.margin <= 1:
            raise ValueError("margin must be in (0, 1]")
        if not self.thrust_min_n < self.thrust_max_n or not self.cl_min < self.cl_max:
            raise ValueError("need thrust_min_n < thrust_max_n and cl_min < cl_max")

    def trim_cl(self, v_m_s: float) -> float:
        """Lift coefficient of level flight at airspeed ``v``."""
        return self.mass_kg * G0_M_S2 / (0.5 * self.rho_kg_m3 * v_m_s**2 * self.wing_area_m2)

    def trim_thrust(self, v_m_s: float) -> float:
        """Thrust (N) of level unaccelerated flight at airspeed ``v``."""
        cl = self.trim_cl(v_m_s)
        return 0.5 * self.rho_kg_m3 * v_m_s**2 * self.wing_area_m2 * (self.cd0 + self.k_induced * cl**2)


KNOWN_ROLL_TRANSITIONS: dict[tuple[float, float, float], tuple[float, ...]] = {
    # (dt, k_phi, tau_omega): scipy.linalg.expm's result, bit for bit, for the shipped airframe at the formation
    # toolbox's sub-step (1 s / 3); a run with these values skips importing scipy.linalg (a fifth to half a
    # second of start-up). tests/formation/test_formation_sbiii.py checks every entry against scipy.
    (1.0 / 3.0, 2.5, 0.08): tuple(
        float.fromhex(x)
        for x in (
            "0x1.ecba3ff61eb9cp-2",
            "0x1.8760cb662e9d8p-5",
            "-0x1.7e3486a1c9858p+0",
            "-0x1.db33f766286f0p-4",
            "0x1.09a2e004f0a32p-1",
            "0x1.7e3486a1c9858p+0",
        )
    ),
}


@lru_cache(maxsize=64)
def _roll_transition(dt: float, k_phi: float, tau_omega: float) -> tuple[float, ...]:
    """Exact ZOH discretisation of ``[phi, omega]' = A [phi, omega] + B phi_c``: (a11, a12, a21, a22, b1, b2)."""
    known = KNOWN_ROLL_TRANSITIONS.get((dt, k_phi, tau_omega))
    if known is not None:
        return known
    return _roll_transition_expm(dt, k_phi, tau_omega)


def _roll_transition_expm(dt: float, k_phi: float, tau_omega: float) -> tuple[float, ...]:
    """:func:`_roll_transition` by the matrix exponential of the augmented system (scipy)."""
    import scipy.linalg  # here, not at the top: scipy costs start-up time, and this runs once per step size

    a = np.array([[0.0, 1.0, 0.0], [-k_phi / tau_omega, -1.0 / tau_omega, k_phi / tau_omega], [0.0, 0.0, 0.0]])
    e = scipy.linalg.expm(a * dt)
    return (float(e[0, 0]), float(e[0, 1]), float(e[1, 0]), float(e[1, 1]), float(e[0, 2]), float(e[1, 2]))


def initial_state(
    x: np.ndarray,
    y: np.ndarray,
    h: np.ndarray | float,
    v: np.ndarray | float,
    psi: np.ndarray | float,
    params: SBIIIParams | None = None,
    trimmed: bool = True,
) -> np.ndarray:
    """State array (n, 10) of level, wings-level flight; ``trimmed`` sets Cl and T to their trim values."""
    x = np.asarray(x, dtype=float)
    n = x.shape[0]
    s = np.zeros((n, N_STATES))
    s[:, X] = x
    s[:, Y] = np.asarray(y, dtype=float)
    s[:, H] = np.broadcast_to(h, n)
    s[:, V] = np.broadcast_to(v, n)
    s[:, PSI] = np.broadcast_to(psi, n)
    if trimmed:
        p = params or SBIIIParams()
        s[:, CL] = [p.trim_cl(float(vi)) for vi in s[:, V]]
        s[:, T] = [p.trim_thrust(float(vi)) for vi in s[:, V]]
    return s


def step(
    state: np.ndarray,
    command: np.ndarray,
    dt: float,
    params: SBIIIParams,
    rng: np.random.Generator | None = None,
    wind: np.ndarray | None = None,
) -> np.ndarray:
    """Advance every UAV by ``dt`` seconds; returns a new (n, 10) array.

    Parameters
    ----------
    state : (n, 10) states (see the module docstring for the columns)
    command : (n, 3) airspeed (m/s), altitude (m), yaw (rad)
    dt : time step, s (<= 0.5)
    params : airframe, actuators, autopilot, envelope
    rng : unused (the model is deterministic); accepted for the common signature
    wind : None, (2,) or (4,) ``[wx, wy, ax, ay]`` shared by all, or (n, 2) / (n, 4) per UAV

    Teams of up to :data:`SMALL_TEAM` UAVs are stepped row by row in plain floats (:func:`_step_rows`), where
    numpy's fixed cost per operation would dominate; both ways give the same numbers, bit for bit.
    """
    s = np.asarray(state, dtype=float)
    if s.ndim == 2 and s.shape[0] <= SMALL_TEAM and s.shape[1] == N_STATES:
        rows = _step_rows(s, np.asarray(command, dtype=float), float(dt), params, wind)
        if rows is not None:
            return rows
    return _step_arrays(s, command, dt, params, wind)


def _step_arrays(
    state: np.ndarray, command: np.ndarray, dt: float, params: SBIIIParams, wind: np.ndarray | None
) -> np.ndarray:
    """:func:`step` on whole columns (numpy)."""
    p = params
    lim = p.limits
    s = np.asarray(state, dtype=float)
    c = np.asarray(command, dtype=float)
    n = s.shape[0]
    g = G0_M_S2
    m = p.mass_kg
    qs_half = 0.5 * p.rho_kg_m3 * p.wing_area_m2

    wx: float | np.ndarray
    wy: float | np.ndarray
    ax: float | np.ndarray
    ay: float | np.ndarray
    if wind is None:
        wx = wy = ax = ay = 0.0
        has_acc = False
    else:
        w = np.asarray(wind, dtype=float)
        if w.ndim == 1:
            wx, wy = float(w[0]), float(w[1])
            ax, ay = (float(w[2]), float(w[3])) if w.shape[0] >= 4 else (0.0, 0.0)
            has_acc = ax != 0.0 or ay != 0.0
        else:
            w = np.broadcast_to(w, (n, w.shape[1]))
            wx, wy = w[:, 0], w[:, 1]
            ax, ay = (w[:, 2], w[:, 3]) if w.shape[1] >= 4 else (0.0, 0.0)
            has_acc = w.shape[1] >= 4

    v = s[:, V]
    gam = s[:, GAMMA]
    psi = s[:, PSI]
    sg, cg = np.sin(gam), np.cos(gam)
    sp, cp = np.sin(psi), np.cos(psi)
    q = qs_half * v * v
    if has_acc:
        a_horiz = ax * sp + ay * cp
        a_u = cg * a_horiz
        a_up = -sg * a_horiz
        a_r = ax * cp - ay * sp
    else:
        a_u = a_up = a_r = 0.0

    # Airspeed loop -> thrust command.
    v_lo = lim.v_min_m_s + p.airspeed_margin_m_s
    v_hi = lim.v_max_m_s - p.airspeed_margin_m_s
    a_lim = p.margin * lim.a_max_m_s2
    v_c = np.minimum(np.maximum(c[:, AIRSPEED], v_lo), v_hi)
    a_v = np.minimum(np.maximum(p.k_v_1_s * (v_c - v), -a_lim), a_lim)
    cl0 = s[:, CL]
    drag0 = q * (p.cd0 + p.k_induced * cl0 * cl0)
    t_c = np.minimum(np.maximum(drag0 + m * (g * sg + a_v + a_u), p.thrust_min_n), p.thrust_max_n)

    # Altitude loop -> flight-path angle command -> normal load.
    hdot_c = p.k_h_1_s * (c[:, ALTITUDE] - s[:, H])
    # Speed protection: no climb at the low airspeed limit, no descent at the high one.
    up = np.minimum(np.maximum((v - lim.v_min_m_s) / p.speed_protect_m_s, 0.0), 1.0)
    down = np.minimum(np.maximum((lim.v_max_m_s - v) / p.speed_protect_m_s, 0.0), 1.0)
    hdot_c = np.minimum(
        np.maximum(hdot_c, -v * math.sin(p.gamma_down_deg * DEG) * down),
        v * math.sin(p.margin * lim.climb_angle_max_rad) * up,
    )
    gam_c = np.arcsin(hdot_c / v)
    n_z = g * cg + v * p.k_gamma_1_s * (gam_c - gam) + a_up

    # Yaw loop -> turn-rate command -> bank command (coordinated turn).
    err = np.asarray(wrap_pi(c[:, YAW] - psi))
    r_lim = p.margin * lim.yaw_rate_max_rad_s
    r_c = np.minimum(np.maximum(p.k_psi_1_s * err, -r_lim), r_lim)
    n_y = v * cg * r_c + a_r
    phi_lim = p.margin * lim.bank_max_rad
    phi_c = np.minimum(np.maximum(np.arctan2(n_y, n_z), -phi_lim), phi_lim)

    # Actuators: exact first-order lags and the exact roll loop.
    e_t = math.exp(-dt / p.tau_thrust_s)
    thrust = t_c + (s[:, T] - t_c) * e_t
    a11, a12, a21, a22, b1, b2 = _roll_transition(float(dt), p.k_phi_1_s, p.tau_omega_s)
    phi0, om0 = s[:, PHI], s[:, OMEGA]
    phi = a11 * phi0 + a12 * om0 + b1 * phi_c
    omega = a21 * phi0 + a22 * om0 + b2 * phi_c
    cphi = np.cos(phi)
    sphi = np.sin(phi)
    # Turn-rate protection: while banked, lift may not turn faster than the yaw-rate limit.
    n_z_turn = (v * cg * p.turn_protect * lim.yaw_rate_max_rad_s + np.abs(a_r)) / np.maximum(np.abs(sphi), 1e-9)
    n_z_eff = np.minimum(n_z / cphi, n_z_turn)
    cl_c = np.minimum(np.maximum(m * n_z_eff / q, p.cl_min), p.cl_max)
    e_c = math.exp(-dt / p.tau_cl_s)
    cl = cl_c + (cl0 - cl_c) * e_c

    # Point-mass dynamics from the updated actuator states.
    lift = q * cl
    drag = q * (p.cd0 + p.k_induced * cl * cl)
    vdot = (thrust - drag) / m - g * sg - a_u
    gdot = (lift * cphi / m - g * cg - a_up) / v
    pdot = (lift * sphi / m - a_r) / (v * cg)

    out = np.empty_like(s)
    v_new = v + vdot * dt
    gam_new = gam + gdot * dt
    psi_new = np.asarray(wrap_pi(psi + pdot * dt))
    horiz = v_new * np.cos(gam_new)
    out[:, X] = s[:, X] + (horiz * np.sin(psi_new) + wx) * dt
    out[:, Y] = s[:, Y] + (horiz * np.cos(psi_new) + wy) * dt
    out[:, H] = s[:, H] + v_new * np.sin(gam_new) * dt
    out[:, V] = v_new
    out[:, GAMMA] = gam_new
    out[:, PSI] = psi_new
    out[:, PHI] = phi
    out[:, OMEGA] = omega
    out[:, CL] = cl
    out[:, T] = thrust
    return out


SMALL_TEAM = 16
"""Up to this many UAVs, :func:`step` runs row by row in floats (about 10x faster than numpy for 3 UAVs)."""


@lru_cache(maxsize=64)
def _row_constants(p: SBIIIParams, dt: float) -> tuple[float, ...]:
    """The parameter products :func:`_step_rows` needs, in the order of its unpacking (per params and dt)."""
    lim = p.limits
    a11, a12, a21, a22, b1, b2 = _roll_transition(float(dt), p.k_phi_1_s, p.tau_omega_s)
    return (
        0.5 * p.rho_kg_m3 * p.wing_area_m2,
        lim.v_min_m_s + p.airspeed_margin_m_s,
        lim.v_max_m_s - p.airspeed_margin_m_s,
        p.margin * lim.a_max_m_s2,
        math.sin(p.gamma_down_deg * DEG),
        math.sin(p.margin * lim.climb_angle_max_rad),
        p.margin * lim.yaw_rate_max_rad_s,
        p.margin * lim.bank_max_rad,
        math.exp(-dt / p.tau_thrust_s),
        math.exp(-dt / p.tau_cl_s),
        a11,
        a12,
        a21,
        a22,
        b1,
        b2,
        G0_M_S2,
        p.mass_kg,
        p.cd0,
        p.k_induced,
        lim.v_min_m_s,
        lim.v_max_m_s,
        p.speed_protect_m_s,
        p.k_v_1_s,
        p.k_h_1_s,
        p.k_gamma_1_s,
        p.k_psi_1_s,
        p.thrust_min_n,
        p.thrust_max_n,
        p.turn_protect,
        lim.yaw_rate_max_rad_s,
        p.cl_min,
        p.cl_max,
    )


_LAST_CONSTANTS: list[tuple[SBIIIParams | None, float, tuple[float, ...]]] = [(None, 0.0, ())]
"""``[(params, dt, constants)]`` of the last :func:`_step_rows` call (a run steps with one of each)."""


def _wind_rows(wind: np.ndarray | None, n: int) -> list[tuple[float, float, float, float, bool]] | None:
    """Per UAV ``(wx, wy, ax, ay, has_acc)`` as :func:`_step_arrays` reads ``wind``; None for a shape it does not
    take (the array path then raises its own error)."""
    if wind is None:
        return [(0.0, 0.0, 0.0, 0.0, False)] * n
    w = np.asarray(wind, dtype=float)
    if w.ndim == 1 and w.shape[0] >= 2:
        ax, ay = (float(w[2]), float(w[3])) if w.shape[0] >= 4 else (0.0, 0.0)
        return [(float(w[0]), float(w[1]), ax, ay, ax != 0.0 or ay != 0.0)] * n
    if w.ndim == 2 and w.shape[0] in (1, n) and w.shape[1] >= 2:
        rows = np.broadcast_to(w, (n, w.shape[1])).tolist()
        if w.shape[1] >= 4:
            return [(r[0], r[1], r[2], r[3], True) for r in rows]
        return [(r[0], r[1], 0.0, 0.0, False) for r in rows]
    return None


def _step_rows(s: np.ndarray, c: np.ndarray, dt: float, p: SBIIIParams, wind: np.ndarray | None) -> np.ndarray | None:
    """:func:`step` one UAV at a time in floats: the same operations in the same order as
    :func:`_step_arrays` (so the same roundings); None when the inputs need the array path's handling
    (another wind shape, a value outside a function's domain). Clips are written as comparisons, which pick
    what ``np.minimum(np.maximum(x, lo), hi)`` picks and cost less than two builtin calls."""
    n = s.shape[0]
    winds = _wind_rows(wind, n)
    if winds is None or c.shape != (n, 3):
        return None
    entry = _LAST_CONSTANTS[0]  # read once: another thread may replace it meanwhile
    if entry[0] is not p or entry[1] != dt:  # hashing the parameters costs more than a row: keep the last ones
        entry = (p, dt, _row_constants(p, dt))
        _LAST_CONSTANTS[0] = entry
    k = entry[2]
    qs_half, v_lo, v_hi, a_lim, sin_down, sin_up, r_lim, phi_lim, e_t, e_c, a11, a12, a21, a22, b1, b2 = k[:16]
    g, m, cd0, k_ind, v_min, v_max, protect, k_v, k_h, k_gamma, k_psi, t_min, t_max, turn_protect, r_max = k[16:31]
    cl_min, cl_max = k[31:]
    two_pi = 2.0 * math.pi
    sin, cos, asin, atan2 = math.sin, math.cos, math.asin, math.atan2
    out = []
    try:
        for (x, y, h, v, gam, psi, phi0, om0, cl0, t0), (v_cmd, h_cmd, psi_cmd), (wx, wy, ax, ay, has_acc) in zip(
            s.tolist(), c.tolist(), winds, strict=True
        ):
            sg, cg = sin(gam), cos(gam)
            sp, cp = sin(psi), cos(psi)
            q = qs_half * v * v
            if has_acc:
                a_horiz = ax * sp + ay * cp
                a_u = cg * a_horiz
                a_up = -sg * a_horiz
                a_r = ax * cp - ay * sp
            else:
                a_u = a_up = a_r = 0.0
            v_c = v_cmd
            if v_lo > v_c:
                v_c = v_lo
            if v_hi < v_c:
                v_c = v_hi
            a_v = k_v * (v_c - v)
            if -a_lim > a_v:
                a_v = -a_lim
            if a_lim < a_v:
                a_v = a_lim
            drag0 = q * (cd0 + k_ind * cl0 * cl0)
            t_c = drag0 + m * (g * sg + a_v + a_u)
            if t_min > t_c:
                t_c = t_min
            if t_max < t_c:
                t_c = t_max
            hdot_c = k_h * (h_cmd - h)
            up = (v - v_min) / protect
            if 0.0 > up:
                up = 0.0
            if 1.0 < up:
                up = 1.0
            down = (v_max - v) / protect
            if 0.0 > down:
                down = 0.0
            if 1.0 < down:
                down = 1.0
            lo = -v * sin_down * down
            if lo > hdot_c:
                hdot_c = lo
            hi = v * sin_up * up
            if hi < hdot_c:
                hdot_c = hi
            gam_c = asin(hdot_c / v)
            n_z = g * cg + v * k_gamma * (gam_c - gam) + a_up
            err = (psi_cmd - psi + math.pi) % two_pi - math.pi
            r_c = k_psi * err
            if -r_lim > r_c:
                r_c = -r_lim
            if r_lim < r_c:
                r_c = r_lim
            n_y = v * cg * r_c + a_r
            phi_c = atan2(n_y, n_z)
            if -phi_lim > phi_c:
                phi_c = -phi_lim
            if phi_lim < phi_c:
                phi_c = phi_lim
            thrust = t_c + (t0 - t_c) * e_t
            phi = a11 * phi0 + a12 * om0 + b1 * phi_c
            omega = a21 * phi0 + a22 * om0 + b2 * phi_c
            cphi = cos(phi)
            sphi = sin(phi)
            abs_sphi = abs(sphi)
            n_z_turn = (v * cg * turn_protect * r_max + abs(a_r)) / (1e-9 if 1e-9 > abs_sphi else abs_sphi)
            n_z_eff = n_z / cphi
            if n_z_turn < n_z_eff:
                n_z_eff = n_z_turn
            cl_c = m * n_z_eff / q
            if cl_min > cl_c:
                cl_c = cl_min
            if cl_max < cl_c:
                cl_c = cl_max
            cl = cl_c + (cl0 - cl_c) * e_c
            lift = q * cl
            drag = q * (cd0 + k_ind * cl * cl)
            vdot = (thrust - drag) / m - g * sg - a_u
            gdot = (lift * cphi / m - g * cg - a_up) / v
            pdot = (lift * sphi / m - a_r) / (v * cg)
            v_new = v + vdot * dt
            gam_new = gam + gdot * dt
            psi_new = (psi + pdot * dt + math.pi) % two_pi - math.pi
            horiz = v_new * cos(gam_new)
            out.append(
                (
                    x + (horiz * sin(psi_new) + wx) * dt,
                    y + (horiz * cos(psi_new) + wy) * dt,
                    h + v_new * sin(gam_new) * dt,
                    v_new,
                    gam_new,
                    psi_new,
                    phi,
                    omega,
                    cl,
                    thrust,
                )
            )
    except (ValueError, ZeroDivisionError, OverflowError):  # nan/inf territory: the array path's semantics
        return None
    return np.array(out, dtype=float).reshape(n, N_STATES)


def positions(state: np.ndarray) -> np.ndarray:
    """(n, 3) positions East, North, up."""
    return np.asarray(state)[:, [X, Y, H]]


def ground_velocity(state: np.ndarray, wind: np.ndarray | None = None) -> np.ndarray:
    """(n, 3) ground velocity East, North, up (m/s): air velocity plus wind."""
    s = np.asarray(state)
    horiz = s[:, V] * np.cos(s[:, GAMMA])
    out = np.column_stack([horiz * np.sin(s[:, PSI]), horiz * np.cos(s[:, PSI]), s[:, V] * np.sin(s[:, GAMMA])])
    if wind is not None:
        w = np.asarray(wind, dtype=float)
        out[:, :2] += w[..., :2]
    return out
