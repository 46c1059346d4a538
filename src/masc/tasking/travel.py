"""Travel-time matrices of flyable fixed-wing schedules: Dubins legs (:mod:`masc.vehicles.dubins`) with climbs.

Altitude changes are flown as a helix over the planar path: ``L3 = sqrt(L^2 + dz^2)``, which is never shorter
than the straight 3-D segment because ``L`` is never shorter than the planar distance.

The minimum turn radius of a fixed-wing UAV is ``v / yaw_rate_max``
(:meth:`masc.vehicles.limits.FixedWingLimits.min_turn_radius_m`).
"""

from __future__ import annotations

import numpy as np

from masc.vehicles.dubins import dubins_length


def travel_matrices(
    agent_xy: np.ndarray,
    agent_z: np.ndarray,
    agent_psi: np.ndarray,
    agent_radius_m: np.ndarray,
    task_xy: np.ndarray,
    task_z: np.ndarray,
    task_psi: np.ndarray,
) -> tuple[np.ndarray, dict[float, np.ndarray]]:
    """Dubins leg lengths: agent start -> task ``(N, M)`` and, per distinct radius, task -> task ``(M, M)``, m.

    Each task is passed through at its heading ``task_psi`` (rad, clockwise from North): the UAV arrives at
    the task point at that heading and, after its loiter (a circle through the point), leaves it at the same
    heading. Legs include the helical climb ``sqrt(L^2 + dz^2)``.
    """
    ax, ay = agent_xy[:, 0][:, None], agent_xy[:, 1][:, None]
    tx, ty = task_xy[:, 0][None, :], task_xy[:, 1][None, :]
    m = task_xy.shape[0]
    at = np.zeros((agent_xy.shape[0], m))
    for i in range(agent_xy.shape[0]):
        planar = dubins_length(ax[i], ay[i], agent_psi[i], tx[0], ty[0], task_psi, float(agent_radius_m[i]))
        at[i] = np.sqrt(planar**2 + (task_z - agent_z[i]) ** 2)
    tt: dict[float, np.ndarray] = {}
    for r in sorted({float(v) for v in agent_radius_m}):
        planar = dubins_length(
            task_xy[:, 0][:, None], task_xy[:, 1][:, None], task_psi[:, None], tx, ty, task_psi[None, :], r
        )
        tt[r] = np.sqrt(planar**2 + (task_z[:, None] - task_z[None, :]) ** 2)
    return at, tt
