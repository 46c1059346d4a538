"""The quad model's envelope, the position-target laws, and the simulator's vectorised stepping."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.bridges.mavlink.autopilot import Autopilot, AutopilotConfig, step_together
from masc.bridges.mavlink.guided import plane_command
from masc.vehicles import quad
from masc.vehicles.quad import QuadParams


def test_quad_stays_in_its_envelope_and_never_overshoots() -> None:
    p = QuadParams()
    rng = np.random.default_rng(3)
    s = quad.initial_state(np.zeros(50), np.zeros(50), 10.0)
    for _ in range(200):
        cmd = np.column_stack([rng.uniform(-40, 40, (50, 3)), rng.uniform(-4, 4, 50)])
        new = quad.step(s, cmd, 0.1, p)
        u = quad.saturate_velocity(cmd[:, :3], p)
        v0, v1 = s[:, quad.VX : quad.VZ + 1], new[:, quad.VX : quad.VZ + 1]
        assert np.all(np.hypot(v1[:, 0], v1[:, 1]) <= p.v_h_max_m_s + 1e-9)
        assert np.all(v1[:, 2] <= p.v_up_max_m_s + 1e-9) and np.all(v1[:, 2] >= -p.v_down_max_m_s - 1e-9)
        # each velocity component moves toward its command and stops there
        assert np.all(np.abs(v1 - u) <= np.abs(v0 - u) + 1e-9)
        dpsi = np.abs((new[:, quad.PSI] - s[:, quad.PSI] + math.pi) % (2 * math.pi) - math.pi)
        assert np.all(dpsi <= math.radians(p.yaw_rate_max_deg_s) * 0.1 + 1e-9)
        s = new
    with pytest.raises(ValueError, match="tau_v_s"):
        QuadParams(tau_v_s=0.0)


def test_plane_law_points_at_a_far_target_and_circles_a_near_one() -> None:
    state = np.array([0.0, 0.0, 100.0, 15.0, 0.0, 0.0, 0.0])
    _v, _h, yaw = plane_command(state, np.array([1000.0, 0.0, 120.0]), 15.0, 100.0)
    assert yaw == pytest.approx(math.pi / 2)  # due East, straight at it
    _v, _h, yaw = plane_command(state, np.array([100.0, 0.0, 100.0]), 15.0, 100.0)
    assert yaw == pytest.approx(0.0, abs=1e-9)  # on the circle, West of the centre: clockwise is North


@pytest.mark.parametrize("model", ["quad", "sbiii"])
def test_vectorised_stepping_gives_each_vehicles_own_results(model: str) -> None:
    def fleet() -> list[Autopilot]:
        aps = [
            Autopilot(
                AutopilotConfig(model=model, airborne=True, start_xyz_m=(30.0 * k, 0.0, 50.0), start_yaw_rad=0.3 * k)
            )
            for k in range(5)
        ]
        for k, ap in enumerate(aps):
            ap.guided_target(np.array([400.0 - 90 * k, 300.0 + 50 * k, 60.0 + k]))
        return aps

    together, alone = fleet(), fleet()
    for _ in range(40):
        step_together(together, 0.5)
        for ap in alone:
            ap.step(0.5)
    for a, b in zip(together, alone, strict=True):
        assert np.array_equal(a.state, b.state) and a.time_s == b.time_s
