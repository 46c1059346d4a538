"""The phase-synchronised loiter rendezvous of a fixed-wing UAV.

Loiter and rendezvous. At its station ``s`` a UAV circles clockwise (yaw ``psi`` increasing at ``omega``) on
the circle of radius ``r`` around ``s``; its position there is ``s + r u(psi)`` with
``u(psi) = (-cos psi, sin psi)`` (the centre lies to the right of the heading). All UAVs share the reference
yaw ``psi_ref(t) = psi_0 + omega t`` (a common clock, no messages), so loitering UAVs keep the same offset
``r u(psi_ref)``: their relative positions equal their stations' and loitering does not stretch a link.
To join, a UAV flies the shortest Dubins path (:mod:`masc.vehicles.dubins`) to the moving loiter point
``T(t + tau)`` with heading ``psi_ref(t + tau)``, for the smallest ``tau`` with ``length(tau) <= v tau + tol``
(it arrives on time); this is re-planned every control step and only the first segment is flown (receding
horizon).

Frames: planning uses the mathematical frame (``theta`` counter-clockwise from East); yaw ``psi`` is
clockwise from North, so ``theta = pi/2 - psi`` and a yaw-increasing turn is an ``R`` arc.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from masc.vehicles.dubins import WORDS, shortest, yaw_to_theta


def loiter_point(station: np.ndarray, psi: np.ndarray | float, r: float) -> np.ndarray:
    """Position(s) on the clockwise loiter circle of ``station`` where the yaw is ``psi``; shape (..., 2)."""
    psi = np.asarray(psi, float)
    return np.asarray(station, float) + r * np.stack([-np.cos(psi), np.sin(psi)], axis=-1)


@dataclass(frozen=True)
class Rendezvous:
    """Plan to join the synchronised loiter: arrival in ``tau_s`` seconds; first segment to fly."""

    tau_s: float
    length_m: float
    first: str  # "L", "R" or "S"
    first_amount: float  # angle (rad) for arcs, metres for straight
    found: bool


def plan_rendezvous(
    position: np.ndarray,
    psi: float,
    station: np.ndarray,
    t: float,
    psi_ref0: float,
    omega: float,
    v: float,
    r: float,
    dt: float,
    horizon_s: float = 180.0,
    tol_m: float = 12.0,
    turn_margin: float = 1.2,
    r_turn: float | None = None,
) -> Rendezvous:
    """Earliest on-time Dubins rendezvous with the synchronised loiter point of ``station``.

    Parameters
    ----------
    position : (2,) UAV position, m; ``psi`` its yaw, rad
    station : (2,) loiter centre, m
    t : now, s; ``psi_ref0`` reference yaw at t = 0 (rad) and ``omega`` its rate (rad/s)
    v : speed, m/s; ``r`` turn (loiter) radius, m; ``dt`` spacing of candidate arrival times, s
    tol_m : accepted arrival lag, m
    turn_margin : the paths are planned with turn radius ``turn_margin * r`` so that the autopilot's lags
        leave it turn authority to stay on them; the loiter itself is flown at the tightest turn
    r_turn : turn radius of the paths, m (overrides ``turn_margin``); the loiter circle of radius ``r``
        is then flown at the angular rate ``omega`` (``v = omega r`` for an on-time reference point)
    """
    taus = np.arange(1, int(horizon_s / dt) + 1) * dt
    psi_g = psi_ref0 + omega * (t + taus)
    pts = loiter_point(station, psi_g, r)
    goals = np.column_stack([pts, yaw_to_theta(psi_g)])
    start = np.array([position[0], position[1], float(yaw_to_theta(psi))])
    rt = turn_margin * r if r_turn is None else r_turn
    paths = shortest(start, goals, rt, compiled=True)
    ok = paths.length <= v * taus + tol_m
    if ok.any():
        k = int(np.argmax(ok))
        found = True
    else:
        k = int(np.argmin(paths.length - v * taus))
        found = False
    types = WORDS[int(paths.word[k])]
    seg = paths.seg[k]
    j = 0
    while j < 2 and seg[j] * rt < 1e-6:
        j += 1
    amount = float(seg[j] * rt) if types[j] == "S" else float(seg[j])
    return Rendezvous(float(taus[k]), float(paths.length[k]), types[j], amount, found)
