"""Counting envelope violations in a recorded trajectory.

A violation is one (time step, vehicle, channel) where a recorded quantity leaves its limit by more than a
small tolerance (numerical slack of the integrator). Channels: airspeed range, forward acceleration, yaw
rate, bank angle, climb angle. Used by every toolbox's ``limit_violations`` metric.
"""

from __future__ import annotations

import numpy as np

from masc.core.geometry import wrap_pi
from masc.vehicles.limits import FixedWingLimits

REL_TOL = 1e-3


def envelope_violations(
    t: np.ndarray,
    v: np.ndarray,
    psi: np.ndarray,
    limits: FixedWingLimits,
    phi: np.ndarray | None = None,
    gamma: np.ndarray | None = None,
) -> dict[str, int]:
    """Violations per channel.

    Parameters
    ----------
    t : (T,) times, s
    v, psi : (T, n) airspeed (m/s) and yaw (rad)
    phi, gamma : optional (T, n) bank and flight-path angles (rad)
    """
    t = np.asarray(t, dtype=float)
    v = np.asarray(v, dtype=float)
    psi = np.asarray(psi, dtype=float)
    dt = np.diff(t)[:, None]
    tol = 1.0 + REL_TOL
    out = {
        "airspeed": int(((v < limits.v_min_m_s / tol) | (v > limits.v_max_m_s * tol)).sum()),
        "acceleration": 0,
        "yaw_rate": 0,
        "bank": 0,
        "climb": 0,
    }
    if len(t) > 1:
        accel = np.diff(v, axis=0) / dt
        out["acceleration"] = int((np.abs(accel) > limits.a_max_m_s2 * tol).sum())
        yaw_rate = np.asarray(wrap_pi(np.diff(psi, axis=0))) / dt
        out["yaw_rate"] = int((np.abs(yaw_rate) > limits.yaw_rate_max_rad_s * tol).sum())
    if phi is not None:
        out["bank"] = int((np.abs(np.asarray(phi)) > limits.bank_max_rad * tol).sum())
    if gamma is not None:
        out["climb"] = int((np.abs(np.asarray(gamma)) > limits.climb_angle_max_rad * tol).sum())
    return out
