"""Scenario of the formation-control toolbox (seed Part I).

Every parameter of the seed's ``UAVinit.m`` / ``parametersetting.m`` / ``flightpath.m`` is a field whose default
is the seed's value. Mapping (seed name -> field): NumUAV -> num_uav, T -> duration_s, Ts -> formation_start_s,
loopnum -> loopnum, LeaderID -> leader_id, amax -> envelope.a_max_m_s2, dpsimax -> envelope.turn_rate_max_deg_s,
vmax -> envelope.v_max_m_s, vmin -> envelope.v_min_m_s, spacing -> spacing_m, Kv -> kv, Kf -> kf, epsa -> eps_a_m2,
rhoa -> rho_a_m, Ra -> r_a_m, Rc -> comms.range_m, state(1,i) / cmd(1,i) -> uavs[i-1], the shape if/else of
parametersetting.m -> shapes, the disturbance vector and its if/else -> wind, the leader yaw if/else of
flightpath.m -> leader_yaw.

Meanings the seed leaves open, chosen here:

* ``loopnum``: vehicle-model sub-steps per control step. The controllers act every ``control_dt_s`` (1 s);
  the UAV model advances ``loopnum`` times by ``control_dt_s / loopnum`` (1/3 s) in between.
* ``Tf1``, ``Tf2`` (shape switch times, not given): 1100 s and 1900 s, so that the formation has converged
  (about 330 s after each event) and flown the 400-850 s turn in the first alongside segment.
* Initial states: the seed prints one UAV's block (x = 100, y = -100); UAV1 keeps it, the leader UAV2 starts
  at the origin and UAV3 mirrored at (-100, -100). ``glob.H0`` (not given) is 300 m, the altitude command.
  The seed's ``Cl = 0`` and ``T = 0`` are labelled "rates": they are read as deviations from trim (0 = the
  lift coefficient and thrust of steady level flight at the initial airspeed).
* Formation offsets are in the formation frame (right, forward, up) in multiples of ``spacing_m``, as the
  seed writes ``TT*[glob.spacing; 0; 0]``; ``TT`` rotates by the leader's ground track (frame ``leader``)
  or is the identity (frame ``fixed``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from masc.scenario import limits
from masc.scenario.base import ScenarioBase, StrictModel
from masc.scenario.comms import Comms, comms_field
from masc.scenario.envelope import ENVELOPE_MOVED, Envelope
from masc.scenario.runtime import RuntimeBlock

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]


class UAVState(StrictModel):
    """Initial state of one UAV (the seed's ``state(1,i)``)."""

    x_m: float = Field(0.0, description="East position, m")
    y_m: float = Field(0.0, description="North position, m")
    h_m: float = Field(300.0, description="Height, m (the seed's glob.H0)")
    v_m_s: float = Field(14.4, gt=0, description="Airspeed, m/s")
    gamma_deg: float = Field(0.0, ge=-13.0, le=13.0, description="Flight-path angle, deg")
    psi_deg: float = Field(0.0, description="Yaw, deg clockwise from North")
    phi_deg: float = Field(0.0, ge=-12.0, le=12.0, description="Bank angle, deg")
    omega_deg_s: float = Field(0.0, description="Roll rate, deg/s")
    cl_delta: float = Field(0.0, description="Lift coefficient minus its trim value (the seed's Cl = 0)")
    thrust_delta_n: float = Field(0.0, description="Thrust minus its trim value, N (the seed's T = 0)")


class UAVCommand(StrictModel):
    """Initial command of one UAV (the seed's ``cmd(1,i)``), flown until the formation starts."""

    airspeed_m_s: float = Field(14.4, gt=0, description="Airspeed command, m/s")
    altitude_m: float = Field(300.0, description="Altitude command, m")
    yaw_deg: float = Field(0.0, description="Yaw command, deg clockwise from North")


class UAVInit(StrictModel):
    state: UAVState = Field(default_factory=UAVState)
    command: UAVCommand = Field(default_factory=UAVCommand)


class ShapeSegment(StrictModel):
    """A formation shape flown from ``start_s`` until the next segment starts."""

    start_s: float = Field(0.0, ge=0, description="Time the shape becomes active, s")
    name: str = Field("", description="Label shown in plots")
    offsets: list[Vec3] = Field(
        description="Offset of each UAV (right, forward, up) in multiples of spacing_m, one per UAV"
    )


class WindSegment(StrictModel):
    """Wind ``[wx, wy, ax, ay]`` added during ``start_s < t < end_s`` (the seed's disturbance vector)."""

    start_s: float = Field(ge=0, description="Start, s")
    end_s: float = Field(description="End, s")
    velocity_m_s: tuple[float, float] = Field((0.0, 0.0), description="Wind velocity East, North, m/s")
    acceleration_m_s2: tuple[float, float] = Field((0.0, 0.0), description="Wind acceleration East, North, m/s^2")
    ramp_s: float = Field(0.0, ge=0, description="Linear ramp in and out, s (its acceleration is added)")

    @model_validator(mode="after")
    def _order(self) -> WindSegment:
        if self.end_s <= self.start_s:
            raise ValueError(f"end_s ({self.end_s}) must be after start_s ({self.start_s})")
        return self


class GustModel(StrictModel):
    """Ornstein-Uhlenbeck gusts, independent East and North: dw = -w/tau dt + sigma sqrt(2/tau) dW."""

    sigma_m_s: float = Field(0.0, ge=0, description="Standard deviation of each component, m/s (0 = off)")
    tau_s: float = Field(20.0, gt=0, description="Correlation time, s")


class WindModel(StrictModel):
    steady_m_s: tuple[float, float] = Field((0.0, 0.0), description="Constant wind East, North, m/s")
    segments: list[WindSegment] = Field(default_factory=list, description="Wind segments (seed disturbance)")
    gusts: GustModel = Field(default_factory=GustModel)


class YawSegment(StrictModel):
    """Leader yaw command from ``start_s``: ``yaw_deg + rate_deg_s * (t - start_s)`` until the next segment."""

    start_s: float = Field(0.0, ge=0, description="Start, s")
    yaw_deg: float = Field(0.0, description="Yaw command at start_s, deg clockwise from North")
    rate_deg_s: float = Field(0.0, description="Yaw command rate, deg/s (clockwise > 0)")


class AvoidanceModel(StrictModel):
    """Collision avoidance (see masc.formation.control)."""

    enabled: bool = Field(True, description="Add the avoidance velocity")
    activation_m: float = Field(60.0, gt=0, description="Predicted miss distance below which it acts, m")
    horizon_s: float = Field(15.0, ge=0, description="Look-ahead of the predicted closest approach, s")
    gain: float = Field(3.0, gt=0, description="Gain on the avoidance-function gradient, (m/s) per (1/m)")
    max_speed_m_s: float = Field(10.0, gt=0, description="Bound on the avoidance velocity, m/s")
    right_bias: float = Field(0.5, ge=0, description="Weight of the pass-on-the-right direction (deadlock)")
    vertical_bias: float = Field(0.5, ge=0, description="Weight of the vertical split (lower id climbs)")


def _alongside() -> list[Vec3]:
    return [(1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (-1.0, 0.0, 0.0)]


def _tandem() -> list[Vec3]:
    return [(0.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0)]


def default_shapes() -> list[ShapeSegment]:
    return [
        ShapeSegment(start_s=0.0, name="alongside", offsets=_alongside()),
        ShapeSegment(start_s=1100.0, name="tandem", offsets=_tandem()),
        ShapeSegment(start_s=1900.0, name="alongside", offsets=_alongside()),
    ]


def default_uavs() -> list[UAVInit]:
    return [
        UAVInit(state=UAVState(x_m=100.0, y_m=-100.0)),
        UAVInit(state=UAVState(x_m=0.0, y_m=0.0)),
        UAVInit(state=UAVState(x_m=-100.0, y_m=-100.0)),
    ]


def default_yaw() -> list[YawSegment]:
    return [YawSegment(start_s=0.0), YawSegment(start_s=400.0, rate_deg_s=0.8), YawSegment(start_s=850.0)]


I3: Mat3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def _scaled(k: float) -> Mat3:
    return tuple(tuple(k * x if x else 0.0 for x in row) for row in I3)  # type: ignore[return-value]


class FormationScenario(ScenarioBase):
    """Leader-follower formation of fixed-wing UAVs (seed Part I)."""

    kind: Literal["formation"] = "formation"
    runtime: RuntimeBlock = Field(
        default_factory=RuntimeBlock, description="How the agents are hosted: in process or each in its own process"
    )
    num_uav: int = Field(3, ge=1, le=50, description="NumUAV: number of UAVs")
    duration_s: float = Field(2800.0, gt=0, description="T: simulated time, s")
    formation_start_s: float = Field(60.0, ge=0, description="Ts: time formation control starts, s")
    loopnum: int = Field(3, ge=1, le=100, description="loopnum: vehicle-model sub-steps per control step")
    control_dt_s: float = Field(1.0, gt=0, le=2.0, description="Control (and broadcast) period, s")
    leader_id: int = Field(2, ge=1, description="LeaderID: 1-based id of the leader")
    envelope: Envelope = Field(
        default_factory=Envelope, description="Flight envelope (amax, dpsimax, vmax, vmin; SB-III by default)"
    )
    spacing_m: float = Field(100.0, gt=0, description="spacing: spacing between UAVs, m")
    kv: Mat3 = Field(_scaled(-1.0), description="Kv: inner-loop gain (3x3, negative definite), 1/s")
    kf: Mat3 = Field(_scaled(0.012), description="Kf: outer-loop gain (3x3, positive definite), 1/s")
    eps_a_m2: float = Field(0.1, gt=0, description="epsa: regulariser of the avoidance function, m^2")
    rho_a_m: float = Field(19.9, gt=0, description="rhoa: radius where the avoidance function is singular, m")
    r_a_m: float = Field(20.0, gt=0, description="Ra: collision (protected) radius, m")
    uavs: list[UAVInit] = Field(default_factory=default_uavs, description="Initial state and command per UAV")
    shapes: list[ShapeSegment] = Field(default_factory=default_shapes, description="Schedule of shapes")
    frame: Literal["leader", "fixed"] = Field("leader", description="Formation frame TT: leader track or fixed")
    wind: WindModel = Field(default_factory=WindModel)
    leader_yaw: list[YawSegment] = Field(default_factory=default_yaw, description="Leader yaw schedule")
    leader_path: Literal["air", "ground"] = Field(
        "air", description="Leader yaw/airspeed command air-referenced, or ground track/ground speed"
    )
    leader_speed_margin_m_s: float = Field(
        1.5, ge=0, description="Ground-referenced leader: its airspeed kept this far inside [vmin, vmax], m/s"
    )
    slot_speed_margin_m_s: float = Field(
        0.3, ge=0, description="Ground-referenced leader: every slot's airspeed kept this far inside, m/s"
    )
    model: Literal["sbiii", "guidance"] = Field("sbiii", description="Vehicle model (guidance: faster)")
    feedforward: bool = Field(True, description="Feed the slot's (leader's) acceleration forward")
    max_track_offset_deg: float = Field(
        60.0, gt=0, le=180, description="Desired ground track within this angle of the leader's, deg"
    )
    avoidance: AvoidanceModel = Field(default_factory=AvoidanceModel)
    comms: Comms = comms_field(1000.0)
    """Rc (the seed's maximum communication distance) is ``comms.range_m``."""
    moved_fields = {
        **ENVELOPE_MOVED,
        "r_c_m": "comms.range_m (Rc: the comms block every toolbox shares)",
        "network": "comms (loss_prob and delay_steps: the comms block every toolbox shares)",
    }

    @model_validator(mode="after")
    def _consistent(self) -> FormationScenario:
        problems = []
        n_steps = limits.steps(self.duration_s, self.control_dt_s) * self.loopnum
        if n_steps > limits.MAX_FORMATION_STEPS:
            problems.append(
                limits.over("vehicle steps", n_steps, limits.MAX_FORMATION_STEPS, "duration_s, control_dt_s, loopnum")
            )
        elif n_steps * self.num_uav > limits.MAX_FORMATION_UAV_STEPS:
            problems.append(
                limits.over(
                    "UAV steps (steps x UAVs)", n_steps * self.num_uav, limits.MAX_FORMATION_UAV_STEPS, "num_uav"
                )
            )
        if len(self.uavs) != self.num_uav:
            problems.append(f"uavs: has {len(self.uavs)} entries but num_uav is {self.num_uav}")
        problems += self.comms.uav_problems(self.num_uav, "num_uav")
        if self.leader_id > self.num_uav:
            problems.append(f"leader_id: {self.leader_id} is not one of the {self.num_uav} UAVs")
        env = self.envelope
        if env.v_min_m_s >= env.v_max_m_s:
            problems.append(f"envelope.v_min_m_s: {env.v_min_m_s} must be below envelope.v_max_m_s ({env.v_max_m_s})")
        if self.rho_a_m >= self.r_a_m:
            problems.append(f"rho_a_m: {self.rho_a_m} must be below r_a_m ({self.r_a_m})")
        if 2 * self.leader_speed_margin_m_s >= env.v_max_m_s - env.v_min_m_s:
            problems.append("leader_speed_margin_m_s: leaves no airspeed range for the leader")
        if self.avoidance.activation_m <= self.r_a_m:
            problems.append(f"avoidance.activation_m: must exceed r_a_m ({self.r_a_m})")
        if not self.shapes:
            problems.append("shapes: at least one shape is needed")
        starts = [s.start_s for s in self.shapes]
        if starts != sorted(starts) or len(set(starts)) != len(starts):
            problems.append("shapes: start_s must strictly increase")
        for k, s in enumerate(self.shapes):
            if len(s.offsets) != self.num_uav:
                problems.append(f"shapes[{k}].offsets: has {len(s.offsets)} offsets but num_uav is {self.num_uav}")
        ystarts = [s.start_s for s in self.leader_yaw]
        if ystarts != sorted(ystarts):
            problems.append("leader_yaw: start_s must increase")
        kv = np.asarray(self.kv)
        if np.any(np.linalg.eigvals(kv + kv.T).real >= 0):
            problems.append("kv: must be negative definite (a stable inner loop)")
        kf = np.asarray(self.kf)
        if np.any(np.linalg.eigvals(kf + kf.T).real <= 0):
            problems.append("kf: must be positive definite (a converging outer loop)")
        for k, u in enumerate(self.uavs):
            if not env.v_min_m_s <= u.state.v_m_s <= env.v_max_m_s:
                problems.append(
                    f"uavs[{k}].state.v_m_s: {u.state.v_m_s} is outside [envelope.v_min_m_s, envelope.v_max_m_s]"
                )
        if problems:
            raise ValueError("; ".join(problems))
        return self

    @property
    def leader_index(self) -> int:
        """0-based row of the leader."""
        return self.leader_id - 1

    def shape_times(self) -> list[float]:
        return [s.start_s for s in self.shapes]
