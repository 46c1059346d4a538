"""Time schedules of a formation run: shapes, the leader's yaw command, and the wind.

The seed programs them as ``if glob.tim < ...`` chains; here each is piecewise data:

* shapes: offsets ``h_i`` (right, forward, up; metres) active from ``start_k`` until ``start_{k+1}``;
* leader yaw: ``psi_c(t) = yaw_k + rate_k (t - start_k)`` on ``[start_k, start_{k+1})``;
* wind: ``W(t) = W_steady + sum_k f_k(t) W_k + W_gust(t)``, ``f_k`` a trapezoid (linear ramps of ``ramp_k``
  seconds in and out of ``start_k < t < end_k``, a box when the ramp is 0), and its acceleration
  ``dW/dt = sum_k f_k'(t) W_k + A_k [inside] + dW_gust/dt``.

Gusts are an Ornstein-Uhlenbeck process per axis, sampled exactly on the control grid (period ``dt``)::

    w_{k+1} = w_k exp(-dt/tau) + sigma sqrt(1 - exp(-2 dt/tau)) xi_k,    xi_k ~ N(0, 1)

and linearly interpolated in between, so that the acceleration seen by the vehicle model is the piecewise
constant ``(w_{k+1} - w_k) / dt`` (finite, unlike the derivative of the continuous OU path).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class ShapeSchedule:
    """Shapes in time. ``starts`` (S,), s; ``offsets`` (S, n, 3) in metres in the formation frame."""

    starts: np.ndarray
    offsets: np.ndarray
    names: tuple[str, ...] = ()
    _starts: list[float] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_starts", np.asarray(self.starts, dtype=float).tolist())

    def index(self, t: float) -> int:
        """The shape active at ``t`` (the first before it starts); a node asks every step, so no numpy."""
        return max(0, bisect.bisect_right(self._starts, t) - 1)

    def offsets_at(self, t: float) -> np.ndarray:
        """(n, 3) offsets active at ``t``."""
        return self.offsets[self.index(t)]


@dataclass(frozen=True)
class YawSchedule:
    """Piecewise-linear yaw command. ``starts`` (S,) s, ``yaw0_rad`` (S,), ``rate_rad_s`` (S,)."""

    starts: np.ndarray
    yaw0_rad: np.ndarray
    rate_rad_s: np.ndarray
    _lists: tuple[list[float], list[float], list[float]] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        lists = tuple(np.asarray(a, dtype=float).tolist() for a in (self.starts, self.yaw0_rad, self.rate_rad_s))
        object.__setattr__(self, "_lists", lists)

    def _k(self, t: float) -> int:
        return max(0, bisect.bisect_right(self._lists[0], t) - 1)

    def yaw(self, t: float) -> float:
        """Yaw command (rad) at ``t``; before the first segment: its start value."""
        starts, yaw0, rate = self._lists
        if not starts:
            return 0.0
        k = self._k(t)
        return float(yaw0[k] + rate[k] * max(0.0, t - starts[k]))

    def rate(self, t: float) -> float:
        """Commanded yaw rate (rad/s) at ``t``."""
        starts, _, rate = self._lists
        if not starts or t < starts[0]:
            return 0.0
        return float(rate[self._k(t)])

    def rates(self, t: np.ndarray) -> np.ndarray:
        """:meth:`rate` at every time of ``t`` (T,), at once."""
        t = np.asarray(t, dtype=float)
        if len(self.starts) == 0:
            return np.zeros(t.shape)
        k = np.maximum(np.searchsorted(self.starts, t, side="right") - 1, 0)
        return np.where(t < self.starts[0], 0.0, np.asarray(self.rate_rad_s, dtype=float)[k])


@dataclass(frozen=True)
class WindSegmentSpec:
    start_s: float
    end_s: float
    velocity: tuple[float, float]
    acceleration: tuple[float, float]
    ramp_s: float


class WindField:
    """Wind velocity and acceleration ``[wx, wy, ax, ay]`` at any time of a run (uniform in space).

    Parameters
    ----------
    steady : (2,) constant wind East, North, m/s
    segments : wind segments
    gust_sigma_m_s, gust_tau_s : OU gusts (sigma 0 = none)
    dt : control period the gusts are sampled on, s
    duration_s : run length, s
    rng : generator of the gusts
    """

    def __init__(
        self,
        steady: tuple[float, float] = (0.0, 0.0),
        segments: tuple[WindSegmentSpec, ...] = (),
        gust_sigma_m_s: float = 0.0,
        gust_tau_s: float = 20.0,
        dt: float = 1.0,
        duration_s: float = 0.0,
        rng: np.random.Generator | None = None,
    ) -> None:
        self.steady = np.asarray(steady, dtype=float)
        self.segments = tuple(segments)
        self.dt = float(dt)
        self.gusts: np.ndarray | None = None
        if gust_sigma_m_s > 0:
            if rng is None:
                raise ValueError("gusts need a random generator")
            k = int(math.ceil(duration_s / dt)) + 2
            phi = math.exp(-dt / gust_tau_s)
            scale = gust_sigma_m_s * math.sqrt(1.0 - phi * phi)
            xi = rng.standard_normal((k, 2))
            g = np.empty((k, 2))
            g[0] = gust_sigma_m_s * xi[0]
            for j in range(1, k):
                g[j] = phi * g[j - 1] + scale * xi[j]
            self.gusts = g
        self.is_calm = not self.segments and self.gusts is None and not np.any(self.steady)

    def at(self, t: float) -> np.ndarray:
        """``[wx, wy, ax, ay]`` at ``t`` (m/s, m/s^2)."""
        out = np.zeros(4)
        out[:2] = self.steady
        for s in self.segments:
            if not s.start_s < t < s.end_s:
                continue
            if s.ramp_s > 0:
                up = (t - s.start_s) / s.ramp_s
                down = (s.end_s - t) / s.ramp_s
                f = min(1.0, up, down)
                df = (1.0 / s.ramp_s) if up < min(1.0, down) else ((-1.0 / s.ramp_s) if down < 1.0 else 0.0)
            else:
                f, df = 1.0, 0.0
            out[0] += f * s.velocity[0]
            out[1] += f * s.velocity[1]
            out[2] += df * s.velocity[0] + s.acceleration[0]
            out[3] += df * s.velocity[1] + s.acceleration[1]
        if self.gusts is not None:
            k = min(int(t / self.dt), len(self.gusts) - 2)
            frac = t / self.dt - k
            g0, g1 = self.gusts[k], self.gusts[k + 1]
            out[:2] += g0 + (g1 - g0) * frac
            out[2:] += (g1 - g0) / self.dt
        return out
