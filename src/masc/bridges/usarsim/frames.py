"""The one mapping between MASC's world frame and USARSim's RightHand frame.

MASC (the tasking toolbox, the plots) uses a local East-North-Up frame: ``x`` East, ``y`` North, ``z`` up, heading
``psi`` counter-clockwise from East. USARSim with ``RightHand=true`` reports a right-handed frame with ``z`` down in
every vector; we take its ``x`` axis North and ``y`` East (North-East-Down), yaw clockwise from North seen from
above::

    x_u = y_w          y_u = x_w          z_u = -z_w          yaw_u = pi/2 - psi_w

The map is its own inverse for positions (swap x/y, negate z), which keeps the round trip exact.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray


def world_to_usar(xyz_w: ArrayLike) -> NDArray[np.float64]:
    """World (x East, y North, z up) to USARSim RightHand (x North, y East, z down).

    Parameters
    ----------
    xyz_w : array_like, shape (3,) or (N, 3)
        Positions in metres.

    Returns
    -------
    ndarray, same shape
        Positions in metres in the USARSim frame.
    """
    a = np.asarray(xyz_w, dtype=float)
    out = np.empty_like(a)
    out[..., 0] = a[..., 1]
    out[..., 1] = a[..., 0]
    out[..., 2] = -a[..., 2]
    return out


def usar_to_world(xyz_u: ArrayLike) -> NDArray[np.float64]:
    """Inverse of :func:`world_to_usar` (the same permutation and sign flip)."""
    return world_to_usar(xyz_u)


def heading_world_to_usar(psi_w_rad: float) -> float:
    """Heading counter-clockwise from East (rad) to USARSim yaw clockwise from North (rad), wrapped to (-pi, pi]."""
    return wrap_angle(math.pi / 2 - psi_w_rad)


def wrap_angle(a_rad: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    w = math.remainder(a_rad, 2 * math.pi)
    return math.pi if w == -math.pi else w
