"""Wiring of a formation scenario to the one run loop (:func:`masc.runtime.loop.run_loop`).

Per control step (``control_dt_s``): sense (each UAV's own GPS ground velocity) -> act (leader and follower
nodes) -> deliver (``masc.comms.Network``, range Rc, loss, delay) -> step (the vehicle model, ``loopnum``
sub-steps, wind at each sub-step's midpoint) -> record.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.comms.network import Network
from masc.core.rng import streams
from masc.core.units import DEG
from masc.formation.agents import FollowerNode, FollowerReport, LeaderNode, StateColumns
from masc.formation.control import AvoidParams, LawParams
from masc.formation.metrics import compute_metrics
from masc.formation.schedules import ShapeSchedule, WindField, WindSegmentSpec, YawSchedule
from masc.runtime import ArrayWorld, Hooks
from masc.runtime.monitor import SafetyMonitor, add_to_metrics
from masc.runtime.transport import transport_loop
from masc.scenario.formation import FormationScenario
from masc.sim.registry import StageProgressFn
from masc.vehicles import guidance, sbiii
from masc.vehicles.limits import FixedWingLimits


@dataclass
class FormationRun:
    """Everything a run produced: time series (``arrays``), metrics, schedules for plotting."""

    arrays: dict[str, np.ndarray]
    metrics: dict[str, Any]
    shapes: ShapeSchedule
    limits: FixedWingLimits
    sim_wall_s: float
    cpu_s: float = 0.0


def limits_of(s: FormationScenario) -> FixedWingLimits:
    return s.envelope.limits()


def shape_schedule(s: FormationScenario) -> ShapeSchedule:
    return ShapeSchedule(
        starts=np.array([x.start_s for x in s.shapes]),
        offsets=np.array([x.offsets for x in s.shapes], dtype=float) * s.spacing_m,
        names=tuple(x.name for x in s.shapes),
    )


def yaw_schedule(s: FormationScenario) -> YawSchedule:
    return YawSchedule(
        starts=np.array([y.start_s for y in s.leader_yaw]),
        yaw0_rad=np.array([y.yaw_deg * DEG for y in s.leader_yaw]),
        rate_rad_s=np.array([y.rate_deg_s * DEG for y in s.leader_yaw]),
    )


def wind_field(s: FormationScenario, rng: np.random.Generator) -> WindField:
    segs = tuple(
        WindSegmentSpec(w.start_s, w.end_s, w.velocity_m_s, w.acceleration_m_s2, w.ramp_s) for w in s.wind.segments
    )
    return WindField(
        steady=s.wind.steady_m_s,
        segments=segs,
        gust_sigma_m_s=s.wind.gusts.sigma_m_s,
        gust_tau_s=s.wind.gusts.tau_s,
        dt=s.control_dt_s,
        duration_s=s.duration_s,
        rng=rng,
    )


def _vehicle(s: FormationScenario, limits: FixedWingLimits) -> tuple[Any, Any, StateColumns, np.ndarray, tuple]:
    """(step function, params, columns, initial state, autopilot lags (tau_v, tau_psi, tau_h))."""
    st = [u.state for u in s.uavs]
    x = np.array([u.x_m for u in st])
    y = np.array([u.y_m for u in st])
    h = np.array([u.h_m for u in st])
    v = np.array([u.v_m_s for u in st])
    psi = np.array([u.psi_deg * DEG for u in st])
    if s.model == "sbiii":
        prm = sbiii.SBIIIParams(limits=limits)
        s0 = sbiii.initial_state(x, y, h, v, psi, prm)
        s0[:, sbiii.GAMMA] = [u.gamma_deg * DEG for u in st]
        s0[:, sbiii.PHI] = [u.phi_deg * DEG for u in st]
        s0[:, sbiii.OMEGA] = [u.omega_deg_s * DEG for u in st]
        s0[:, sbiii.CL] += [u.cl_delta for u in st]
        s0[:, sbiii.T] += [u.thrust_delta_n for u in st]
        cols = StateColumns(sbiii.X, sbiii.Y, sbiii.H, sbiii.V, sbiii.GAMMA, sbiii.PSI, sbiii.PHI)
        lags = (1.0 / prm.k_v_1_s + prm.tau_thrust_s, 1.0 / prm.k_psi_1_s - 0.2, 1.0 / prm.k_h_1_s)
        return sbiii.step, prm, cols, s0, lags
    gp = guidance.GuidanceParams(limits=limits)
    g0 = guidance.initial_state(x, y, h, v, psi)
    g0[:, guidance.GAMMA] = [u.gamma_deg * DEG for u in st]
    g0[:, guidance.PHI] = [u.phi_deg * DEG for u in st]
    cols = StateColumns(guidance.X, guidance.Y, guidance.H, guidance.V, guidance.GAMMA, guidance.PSI, guidance.PHI)
    return guidance.step, gp, cols, g0, (gp.tau_v_s, gp.tau_psi_s + gp.tau_phi_s, gp.tau_h_s)


def build_agents(s: FormationScenario, cols: StateColumns, lags: tuple, limits: FixedWingLimits) -> list[Any]:
    shapes = shape_schedule(s)
    lead = s.leader_index
    law = LawParams(
        kv=np.asarray(s.kv, dtype=float),
        kf=np.asarray(s.kf, dtype=float),
        dt=s.control_dt_s,
        feedforward=s.feedforward,
        v_min=limits.v_min_m_s,
        v_max=limits.v_max_m_s,
        a_max=limits.a_max_m_s2,
        r_max=limits.yaw_rate_max_rad_s,
        climb_max=limits.climb_angle_max_rad,
        tau_v=lags[0],
        tau_psi=lags[1],
        tau_h=lags[2],
        max_track_offset=s.max_track_offset_deg * DEG,
        frame_fixed=s.frame == "fixed",
    )
    a = s.avoidance
    avoid = AvoidParams(
        rho=s.rho_a_m,
        eps=s.eps_a_m2,
        activation=a.activation_m,
        horizon=a.horizon_s,
        gain=a.gain,
        max_speed=a.max_speed_m_s,
        right_bias=a.right_bias,
        vertical_bias=a.vertical_bias,
        enabled=a.enabled,
    )
    agents: list[Any] = []
    for i, u in enumerate(s.uavs):
        c = u.command
        if i == lead:
            agents.append(
                LeaderNode(
                    i,
                    cols,
                    yaw_schedule(s),
                    c.airspeed_m_s,
                    c.altitude_m,
                    s.control_dt_s,
                    ground_referenced=s.leader_path == "ground",
                    airspeed_range=(
                        limits.v_min_m_s + s.leader_speed_margin_m_s,
                        limits.v_max_m_s - s.leader_speed_margin_m_s,
                    ),
                    slot_airspeed_range=(
                        limits.v_min_m_s + s.slot_speed_margin_m_s,
                        limits.v_max_m_s - s.slot_speed_margin_m_s,
                    ),
                    shapes=shapes,
                    fixed_frame=s.frame == "fixed",
                )
            )
        else:
            agents.append(
                FollowerNode(
                    i,
                    cols,
                    lead,
                    shapes,
                    law,
                    avoid,
                    np.array([c.airspeed_m_s, c.altitude_m, c.yaw_deg * DEG]),
                    s.formation_start_s,
                )
            )
    return agents


def simulate(s: FormationScenario, progress: StageProgressFn | None = None) -> FormationRun:
    """Run a scenario; no files are written (see :mod:`masc.formation.toolbox` for the run folder).

    ``progress(stage, fraction)`` hears ``simulate`` (the loop) and ``metrics``."""
    started = time.perf_counter()
    started_cpu = time.process_time()
    rngs = streams(s.seed, ["wind", "network", "vehicle"])
    limits = limits_of(s)
    step_fn, prm, cols, state0, lags = _vehicle(s, limits)
    wind = wind_field(s, rngs["wind"])
    agents = build_agents(s, cols, lags, limits)
    n = s.num_uav
    dt = s.control_dt_s
    n_steps = int(round(s.duration_s / dt))
    network = s.comms.silence(Network(n, s.comms.network_params(), rng=rngs["network"]))
    pos_cols = [cols.x, cols.y, cols.h]
    clock = [0.0]
    calm = wind.is_calm

    def vehicle_step(state: np.ndarray, cmd: np.ndarray, h: float, rng: np.random.Generator) -> np.ndarray:
        w = None if calm else wind.at(clock[0] + 0.5 * h)
        clock[0] += h
        return np.asarray(step_fn(state, cmd, h, prm, rng, wind=w))

    ground_cache: dict[str, Any] = {"t": None, "v": None}

    def ground_velocity(state: np.ndarray, t: float) -> np.ndarray:
        # row by row in floats (a handful of UAVs: numpy's cost per operation would dominate)
        wx, wy = (0.0, 0.0) if calm else wind.at(t)[:2].tolist()
        rows = []
        for r in state.tolist():
            v, g, psi = r[cols.v], r[cols.gamma], r[cols.psi]
            east, north = v * math.cos(g) * math.sin(psi), v * math.cos(g) * math.cos(psi)
            rows.append((east if calm else east + wx, north if calm else north + wy, v * math.sin(g)))
        return np.array(rows)

    def sense(t: float, state: np.ndarray, i: int) -> np.ndarray:
        if ground_cache["t"] != t:
            ground_cache["t"] = t
            ground_cache["v"] = ground_velocity(state, t)
        return np.asarray(ground_cache["v"][i])

    states = np.empty((n_steps + 1, n, state0.shape[1]))
    cmds = np.zeros((n_steps + 1, n, 3))
    states[0] = state0

    def before_step(k: int, t: float, state: np.ndarray) -> np.ndarray:
        clock[0] = t
        return state

    # a UAV whose agent is lost (its process died) holds its last (airspeed, altitude, yaw) command, as an
    # autopilot does when its mission computer goes quiet; before its first command, what it is flying
    held = np.column_stack([state0[:, cols.v], state0[:, cols.h], state0[:, cols.psi]]).astype(float)

    def stack(commands: list[Any]) -> np.ndarray:
        for i, c in enumerate(commands):
            if c is not None:
                held[i] = c
        return held.copy()

    world = ArrayWorld(
        state0,
        vehicle_step,
        lambda st: st[:, pos_cols],
        rngs["vehicle"],
        sense=sense,
        stack_commands=stack,
        events=before_step,
        substeps=s.loopnum,
    )
    follower_rows = [i for i, a in enumerate(agents) if isinstance(a, FollowerNode)]
    flags = np.zeros((n_steps, len(follower_rows), 4), dtype=bool)

    def reports(k: int, t: float, reps: list[Any]) -> None:
        for j, i in enumerate(follower_rows):
            rep = reps[i]
            if isinstance(rep, FollowerReport):
                flags[k, j] = rep.saturation

    def record(k: int, t: float, commands: list[Any]) -> None:
        states[k + 1] = world.state
        cmds[k] = world.last_commands

    on_step = None if progress is None else (lambda f: progress("simulate", f))
    loop = transport_loop(s.runtime.transport, s.runtime.settings())
    lost = loop(world, agents, network, dt, n_steps, Hooks(reports=reports, record=record, progress=on_step)).faults
    cmds[-1] = cmds[-2] if n_steps else cmds[-1]
    t = np.arange(n_steps + 1) * dt
    winds = np.array([wind.at(float(tk)) for tk in t]) if not calm else np.zeros((n_steps + 1, 4))
    v_all, g_all, p_all = states[:, :, cols.v], states[:, :, cols.gamma], states[:, :, cols.psi]
    horiz = v_all * np.cos(g_all)
    vel = np.stack([horiz * np.sin(p_all), horiz * np.cos(p_all), v_all * np.sin(g_all)], axis=2)
    vel[:, :, :2] += winds[:, None, :2]
    yaw = yaw_schedule(s)
    turning = yaw.rates(t) != 0.0
    shapes = shape_schedule(s)
    phi = states[:, :, cols.phi]
    gamma = states[:, :, cols.gamma]
    sim_done = time.perf_counter()
    if progress is not None:
        progress("metrics", None)
    metrics, series = compute_metrics(
        t,
        states[:, :, pos_cols],
        vel,
        states[:, :, cols.v],
        states[:, :, cols.psi],
        phi,
        gamma,
        flags,
        s.leader_index,
        shapes,
        s.frame == "fixed",
        turning,
        s.formation_start_s,
        s.duration_s,
        limits,
        s.r_a_m,
        s.comms.range_m,
    )
    # The same safety figures as every toolbox, from the true positions of every step: the monitor reads the
    # recorded track once, with the pair distances the metrics computed (one computation, not one per step and
    # one for the metrics). Formation's own avoidance is the seed's potential term inside the control law
    # (rho_a, eps_a), so it needs no separate guard, and it flies no geofence.
    monitor = SafetyMonitor(s.r_a_m)
    monitor.record_track(t, states[:, :, pos_cols], distances=series["pair_distance_m"])
    add_to_metrics(metrics, monitor)
    metrics["lost_agents"] = [{"uav": x.agent, "t_s": x.t_s, "reason": x.reason.splitlines()[0]} for x in lost]
    wall = time.perf_counter() - started
    metrics["wall_time_s"] = wall
    metrics["realtime_factor"] = s.duration_s / wall if wall > 0 else math.inf
    arrays = {
        "t": t,
        "state": states,
        "command": cmds,
        "position": states[:, :, pos_cols],
        "ground_velocity": vel,
        "airspeed": states[:, :, cols.v],
        "yaw": states[:, :, cols.psi],
        "bank": phi,
        "gamma": gamma,
        "wind": winds,
        "saturation": flags,
        "turning": turning,
        **series,
    }
    return FormationRun(
        arrays=arrays,
        metrics=metrics,
        shapes=shapes,
        limits=limits,
        sim_wall_s=sim_done - started,
        cpu_s=time.process_time() - started_cpu,
    )
