"""The reduced guidance model never leaves the envelope, whatever it is commanded."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.vehicles import guidance
from masc.vehicles.envelope import envelope_violations
from masc.vehicles.limits import FixedWingLimits


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from([0.05, 0.1, 0.25]))
def test_random_commands_stay_in_envelope(seed: int, dt: float) -> None:
    rng = np.random.default_rng(seed)
    n, steps = 4, 300
    params = guidance.GuidanceParams()
    s = guidance.initial_state(
        rng.uniform(-100, 100, n), rng.uniform(-100, 100, n), 300.0, 14.4, rng.uniform(-np.pi, np.pi, n)
    )
    trace = [s]
    for k in range(steps):
        if k % 20 == 0:
            cmd = np.column_stack([rng.uniform(0, 40, n), rng.uniform(0, 800, n), rng.uniform(-10, 10, n)])
        wind = rng.uniform(-5, 5, 2)
        s = guidance.step(s, cmd, dt, params, rng, wind=wind)
        trace.append(s)
    tr = np.stack(trace)
    t = np.arange(steps + 1) * dt
    v = envelope_violations(
        t,
        tr[:, :, guidance.V],
        tr[:, :, guidance.PSI],
        params.limits,
        phi=tr[:, :, guidance.PHI],
        gamma=tr[:, :, guidance.GAMMA],
    )
    assert v == {"airspeed": 0, "acceleration": 0, "yaw_rate": 0, "bank": 0, "climb": 0}


def test_turns_at_the_limit_and_holds_heading_once_reached() -> None:
    params = guidance.GuidanceParams()
    s = guidance.initial_state(np.zeros(1), np.zeros(1), 300.0, 14.4, 0.0)
    cmd = np.array([[14.4, 300.0, np.pi / 2]])
    psis = []
    for _ in range(400):
        s = guidance.step(s, cmd, 0.1, params)
        psis.append(s[0, guidance.PSI])
    rate = np.diff(psis) / 0.1
    assert rate.max() <= params.limits.yaw_rate_max_rad_s * (1 + 1e-9)
    assert rate.max() > 0.9 * params.limits.yaw_rate_max_rad_s
    assert abs(psis[-1] - np.pi / 2) < 1e-3


def test_wind_drifts_ground_track() -> None:
    params = guidance.GuidanceParams()
    s = guidance.initial_state(np.zeros(1), np.zeros(1), 300.0, 14.4, 0.0)
    cmd = np.array([[14.4, 300.0, 0.0]])
    for _ in range(100):
        s = guidance.step(s, cmd, 0.1, params, wind=np.array([3.0, 0.0]))
    assert s[0, guidance.X] > 29.0 and abs(s[0, guidance.Y] - 144.0) < 1e-6


def test_limits_reject_nonsense() -> None:
    import pytest

    with pytest.raises(ValueError):
        FixedWingLimits(v_min_m_s=20.0, v_max_m_s=10.0)
