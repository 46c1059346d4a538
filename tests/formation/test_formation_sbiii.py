"""The SB-III point-mass model: envelope under random commands, turning, wind kinematics."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.vehicles import sbiii
from masc.vehicles.envelope import envelope_violations

NO_VIOLATIONS = {"airspeed": 0, "acceleration": 0, "yaw_rate": 0, "bank": 0, "climb": 0}


def _fly(seed: int, dt: float, steps: int, wind_max: float, hold_max: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    n = 4
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(
        rng.uniform(-100, 100, n),
        rng.uniform(-100, 100, n),
        300.0,
        rng.uniform(12.4, 16.4, n),
        rng.uniform(-np.pi, np.pi, n),
        p,
    )
    wind = np.array([*rng.uniform(-wind_max, wind_max, 2), 0.0, 0.0])
    trace = [s]
    cmd = np.zeros((n, 3))
    for k in range(steps):
        if k % int(rng.integers(1, hold_max + 1)) == 0:
            cmd = np.column_stack([rng.uniform(0, 40, n), rng.uniform(0, 800, n), rng.uniform(-10, 10, n)])
        s = sbiii.step(s, cmd, dt, p, rng, wind=wind)
        trace.append(s)
    return np.stack(trace), np.arange(steps + 1) * dt


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from([0.1, 0.25, 1.0 / 3.0]), st.sampled_from([1, 5, 40]))
def test_random_command_sequences_never_leave_the_envelope(seed: int, dt: float, hold: int) -> None:
    tr, t = _fly(seed, dt, int(120 / dt), wind_max=5.0, hold_max=hold)
    p = sbiii.SBIIIParams()
    v = envelope_violations(
        t, tr[:, :, sbiii.V], tr[:, :, sbiii.PSI], p.limits, phi=tr[:, :, sbiii.PHI], gamma=tr[:, :, sbiii.GAMMA]
    )
    assert v == NO_VIOLATIONS
    assert np.all(np.isfinite(tr))
    assert np.all((tr[:, :, sbiii.T] >= p.thrust_min_n - 1e-9) & (tr[:, :, sbiii.T] <= p.thrust_max_n + 1e-9))


def test_envelope_is_reached_not_just_respected() -> None:
    """The autopilot uses most of the envelope: max yaw rate, climb angle and both airspeed limits."""
    tr, t = _fly(3, 0.25, 2000, wind_max=0.0, hold_max=80)
    p = sbiii.SBIIIParams()
    yaw_rate = np.abs(np.diff(np.unwrap(tr[:, :, sbiii.PSI], axis=0), axis=0)) / 0.25
    assert yaw_rate.max() > 0.85 * p.limits.yaw_rate_max_rad_s
    assert tr[:, :, sbiii.GAMMA].max() > 0.8 * p.limits.climb_angle_max_rad
    assert tr[:, :, sbiii.V].max() > 16.0 and tr[:, :, sbiii.V].min() < 12.8


def test_level_trim_is_an_equilibrium() -> None:
    p = sbiii.SBIIIParams()
    s0 = sbiii.initial_state(np.zeros(2), np.zeros(2), 300.0, np.array([12.4, 16.4]), 0.0, p)
    s = s0
    for _ in range(30):
        s = sbiii.step(s, np.array([[12.4, 300.0, 0.0], [16.4, 300.0, 0.0]]), 1 / 3, p)
    assert np.allclose(s[:, sbiii.H], 300.0, atol=0.05)
    assert np.allclose(s[:, sbiii.PSI], 0.0, atol=1e-9)
    # Airspeed limits are approached only up to the autopilot's margin.
    assert abs(s[0, sbiii.V] - (12.4 + p.airspeed_margin_m_s)) < 0.05
    assert np.allclose(s[:, sbiii.Y], [10 * 12.4, 10 * 16.4], rtol=0.03)


def test_steady_wind_adds_to_ground_velocity_only() -> None:
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(np.zeros(1), np.zeros(1), 300.0, 14.4, 0.0, p)
    cmd = np.array([[14.4, 300.0, 0.0]])
    for _ in range(300):
        s = sbiii.step(s, cmd, 1 / 3, p, wind=np.array([3.0, 0.0, 0.0, 0.0]))
    assert abs(s[0, sbiii.V] - 14.4) < 1e-6  # airspeed unchanged
    assert abs(s[0, sbiii.X] - 300.0) < 1e-6  # drifted 3 m/s x 100 s East
    gv = sbiii.ground_velocity(s, np.array([3.0, 0.0]))
    assert np.allclose(gv[0], [3.0, 14.4, 0.0], atol=1e-6)


def test_wind_acceleration_is_an_inertial_term() -> None:
    """A tailwind that grows at 1 m/s^2 lowers the airspeed unless thrust compensates; the autopilot does."""
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(np.zeros(1), np.zeros(1), 300.0, 14.4, 0.0, p)
    # Open loop (thrust frozen at trim by a huge lag): airspeed falls by ~1 m/s per s.
    frozen = sbiii.SBIIIParams(tau_thrust_s=1e9)
    s1 = sbiii.step(s, np.array([[14.4, 300.0, 0.0]]), 0.1, frozen, wind=np.array([0.0, 0.0, 0.0, 1.0]))
    assert math.isclose((s1[0, sbiii.V] - 14.4) / 0.1, -1.0, rel_tol=0.05)
    # With the autopilot: it compensates and the airspeed stays near its command.
    for _ in range(30):
        s = sbiii.step(s, np.array([[14.4, 300.0, 0.0]]), 0.1, p, wind=np.array([0.0, 0.0, 0.0, 1.0]))
    assert abs(s[0, sbiii.V] - 14.4) < 0.2


def test_turn_to_a_new_heading_at_the_yaw_rate_limit() -> None:
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(np.zeros(1), np.zeros(1), 300.0, 14.4, 0.0, p)
    psis = []
    for _ in range(300):
        s = sbiii.step(s, np.array([[14.4, 300.0, math.pi / 2]]), 0.1, p)
        psis.append(s[0, sbiii.PSI])
    rate = np.diff(psis) / 0.1
    assert rate.max() <= p.limits.yaw_rate_max_rad_s
    assert rate.max() > 0.9 * p.limits.yaw_rate_max_rad_s
    assert abs(psis[-1] - math.pi / 2) < 0.01


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, sbiii.SMALL_TEAM), wind_kind=st.integers(0, 4))
def test_row_by_row_step_is_the_array_step_bit_for_bit(seed: int, n: int, wind_kind: int) -> None:
    """Small teams are stepped in floats, larger ones with numpy: the two give identical bits (signed zeros too),
    for every wind shape, including commands far outside the envelope."""
    rng = np.random.default_rng(seed)
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(
        rng.uniform(-500, 500, n), rng.uniform(-500, 500, n), 300.0, rng.uniform(12.4, 16.4, n), 0.0, p
    )
    s[:, sbiii.PSI] = rng.uniform(-np.pi, np.pi, n)
    s[:, sbiii.GAMMA] = rng.uniform(-0.2, 0.2, n)
    s[:, sbiii.PHI] = rng.uniform(-0.2, 0.2, n)
    s[:, sbiii.OMEGA] = rng.uniform(-0.5, 0.5, n)
    winds = [None, rng.normal(size=2), rng.normal(size=4), rng.normal(size=(n, 2)), rng.normal(size=(n, 4))]
    wind = winds[wind_kind]
    for _ in range(30):
        cmd = np.column_stack([rng.uniform(0, 40, n), rng.uniform(0, 800, n), rng.uniform(-10, 10, n)])
        rows = sbiii.step(s, cmd, 1.0 / 3.0, p, wind=wind)
        arrays = sbiii._step_arrays(s, cmd, 1.0 / 3.0, p, wind)
        assert rows.shape == arrays.shape == (n, sbiii.N_STATES)
        assert np.array_equal(rows.view(np.int64), arrays.view(np.int64))
        s = arrays


def test_large_teams_take_the_array_path_with_the_same_physics() -> None:
    """Above SMALL_TEAM the array path runs; each row moves as it would alone in a small team."""
    n = sbiii.SMALL_TEAM + 4
    p = sbiii.SBIIIParams()
    s = sbiii.initial_state(np.arange(n) * 50.0, np.zeros(n), 300.0, 14.4, 0.3, p)
    cmd = np.tile([15.0, 320.0, 0.8], (n, 1))
    big = sbiii.step(s, cmd, 0.25, p, wind=np.array([2.0, -1.0, 0.1, 0.0]))
    one = sbiii.step(s[:1], cmd[:1], 0.25, p, wind=np.array([2.0, -1.0, 0.1, 0.0]))
    assert np.array_equal(big[0], one[0])


def test_known_roll_transitions_are_scipys_bit_for_bit() -> None:
    """The roll loop's transition for the shipped sub-step is kept as a constant (no scipy import at start-up);
    it must be exactly what the matrix exponential gives."""
    assert sbiii.KNOWN_ROLL_TRANSITIONS
    for (dt, k_phi, tau), known in sbiii.KNOWN_ROLL_TRANSITIONS.items():
        assert sbiii._roll_transition_expm(dt, k_phi, tau) == known
    p = sbiii.SBIIIParams()
    assert (1.0 / 3.0, p.k_phi_1_s, p.tau_omega_s) in sbiii.KNOWN_ROLL_TRANSITIONS
    assert sbiii._roll_transition(0.25, p.k_phi_1_s, p.tau_omega_s) == sbiii._roll_transition_expm(
        0.25, p.k_phi_1_s, p.tau_omega_s
    )
