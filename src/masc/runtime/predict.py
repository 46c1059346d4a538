"""Short-horizon prediction of a fixed-wing UAV under an (airspeed, altitude, yaw) command.

The safety layer asks one question many times a step: where will this UAV be over the next ``H`` seconds if
it holds this command? The answer must be cheap (dozens of candidate commands, every agent, every step) and
close to what the autopilot of :mod:`masc.vehicles.guidance` actually flies, so it is the autopilot's response
in closed form rather than a numerical integration of the full model:

* heading: the current turn rate ``r0`` is held for the bank lag ``tau_lag``; then the UAV turns at the
  largest rate ``r_max`` toward the commanded yaw and holds it (a turn-then-straight, the CS word of a
  Dubins path):  ``psi(t) = psi0 + r0 min(t, tau_lag) + sign(d) min(r_max (t - tau_lag)^+, |d|)``,
  ``d = wrap(psi_c - psi0 - r0 tau_lag)``;
* airspeed ramps at the acceleration limit toward the command clipped to the envelope:
  ``v(t) = v0 + sign(dv) min(a_max t, |dv|)``;
* altitude follows the autopilot's lag ``dh/dt = clip((h_c - h) / tau_h, +-v sin(gamma_max))``: a climb at
  the largest rate until the error is ``climb tau_h``, then an exponential approach;
* position is the sum of the ground velocity over the sample steps (midpoint headings).

All of it is vectorised over candidates: one call predicts every candidate command of one UAV.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from masc.core.geometry import wrap_pi
from masc.core.units import G0_M_S2
from masc.vehicles.limits import FixedWingLimits


@dataclass(frozen=True)
class Envelope:
    """What the predictor needs of a vehicle: its envelope and autopilot lags (s)."""

    limits: FixedWingLimits
    tau_lag_s: float = 0.6  # bank lag plus the yaw loop's onset
    tau_h_s: float = 4.0

    @property
    def r_max(self) -> float:
        """The turn rate the vehicle holds at any airspeed: the yaw-rate limit, or the bank limit at top speed."""
        lim = self.limits
        return min(lim.yaw_rate_max_rad_s, G0_M_S2 * np.tan(lim.bank_max_rad) / lim.v_max_m_s)

    @property
    def turn_radius_m(self) -> float:
        """The widest turn the vehicle may fly at the largest rate (at its top speed), m."""
        return self.limits.v_max_m_s / self.r_max


def turn_rate_of(v: float, phi: float, r_max: float) -> float:
    """The turn rate a coordinated bank ``phi`` gives at airspeed ``v``: ``g tan(phi) / v``, clipped."""
    return float(np.clip(G0_M_S2 * np.tan(phi) / max(v, 1e-6), -r_max, r_max))


def predict(
    state: np.ndarray,
    commands: np.ndarray,
    times: np.ndarray,
    env: Envelope,
) -> np.ndarray:
    """Positions (K, M, 3) East, North, up at ``times`` (M,) (s, increasing, > 0) for K commands.

    Parameters
    ----------
    state : (6,) x, y, h (m), v (m/s), psi (rad, clockwise from North), r0 (rad/s, current turn rate)
    commands : (K, 3) airspeed (m/s), altitude (m), yaw (rad)
    times : (M,) prediction times after the state's time
    env : envelope and lags
    """
    x0, y0, h0, v0, psi0, r0 = (float(s) for s in state)
    c = np.atleast_2d(np.asarray(commands, dtype=float))
    lim = env.limits
    t = np.asarray(times, dtype=float)[None, :]
    dt = np.diff(np.concatenate([[0.0], t[0]]))[None, :]
    tm = t - 0.5 * dt  # midpoints of the sample steps

    lag = env.tau_lag_s
    psi_lag = psi0 + r0 * lag
    d = np.asarray(wrap_pi(c[:, 2] - psi_lag))[:, None]
    turned = np.sign(d) * np.minimum(env.r_max * np.clip(tm - lag, 0.0, None), np.abs(d))
    heading = np.where(tm < lag, psi0 + r0 * tm, psi_lag + turned)

    dv = np.clip(c[:, 0], lim.v_min_m_s, lim.v_max_m_s)[:, None] - v0
    speed = v0 + np.sign(dv) * np.minimum(lim.a_max_m_s2 * tm, np.abs(dv))

    out = np.empty((c.shape[0], t.shape[1], 3))
    out[:, :, 0] = x0 + np.cumsum(speed * np.sin(heading) * dt, axis=1)
    out[:, :, 1] = y0 + np.cumsum(speed * np.cos(heading) * dt, axis=1)

    climb = lim.v_min_m_s * np.sin(lim.climb_angle_max_rad)
    e0 = (c[:, 1] - h0)[:, None]
    t_lin = np.clip((np.abs(e0) - climb * env.tau_h_s) / climb, 0.0, None)  # time at the largest climb rate
    e_lin = np.abs(e0) - climb * np.minimum(t, t_lin)
    e_exp = np.minimum(np.abs(e0), climb * env.tau_h_s) * np.exp(-np.clip(t - t_lin, 0.0, None) / env.tau_h_s)
    err = np.sign(e0) * np.where(t < t_lin, e_lin, e_exp)
    out[:, :, 2] = c[:, 1][:, None] - err
    return out
