"""Agent nodes of the formation: the leader flies its path; each follower runs the control law.

Both follow the agent contract ``act(t, own, sensed, inbox) -> (command, outbox)``: ``own`` is the node's own
vehicle state row, ``sensed`` its own GPS ground velocity (3,), ``inbox`` the messages the network delivered.

Broadcasts (one per control step, to every UAV within Rc):

* leader: a :class:`LeaderBroadcast`: time, position, ground velocity, acceleration (finite difference over
  the last control step of the velocity it controls: ground velocity when ground-referenced, air velocity
  otherwise, so that gusts do not enter it; the mean over the step, which a bank-angle estimate sampled at the
  step instant is not when commands are held between steps), the turn rate of its flight plan (rad/s) and,
  when air-referenced, its wind estimate: the follower adds the change from that wind to the wind it measures
  now (a uniform air mass) to the leader's velocity. Followers rotate the formation frame at the planned rate
  (for an air-referenced leader converted to its ground-track rate): it announces a turn as it is commanded,
  about one autopilot lag before the leader's track bends, which is the lag with which a follower realises the
  slot's new velocity; the turn-entry error peak drops from 4.4 m to 0.8 m;
* follower: a :class:`FollowerBroadcast`: time, position, ground velocity and the freshest leader broadcast
  it knows (with the leader's time stamp): a relay, so that a follower beyond Rc from the leader still hears
  it through a neighbour (multi-hop, one control step per hop).

A follower extrapolates the last leader broadcast to its own time (``p + v dt + a dt^2/2``, ``v + a dt``),
which also covers network delay and lost packets; neighbour broadcasts older than ``stale_s`` are ignored.
Before ``Ts`` (and while it has never heard the leader) a follower flies its initial command; collision
avoidance is active from t = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from masc.comms.network import Message
from masc.formation.control import (
    AvoidParams,
    LawParams,
    apply_gain,
    avoidance_velocity,
    desired_velocity_of,
    inner_loop_of,
    slot_terms,
    to_commands,
    track_rate,
)
from masc.formation.schedules import ShapeSchedule, YawSchedule

Vec3 = tuple[float, float, float]

FLOAT_BYTES = 8
"""Every field of a formation broadcast goes on the wire as one float64."""


@dataclass(frozen=True)
class LeaderBroadcast:
    """The leader's broadcast of one control step (13 floats on the wire)."""

    t_s: float
    pos_m: Vec3
    ground_vel_m_s: Vec3
    acc_m_s2: Vec3
    plan_turn_rate_rad_s: float
    wind_m_s: tuple[float, float]
    """The leader's wind estimate when it flies air-referenced; (0, 0) when it rejects the wind itself."""

    size_bytes = 13 * FLOAT_BYTES


@dataclass(frozen=True)
class FollowerBroadcast:
    """A follower's broadcast: its own time, position and ground velocity, and the freshest leader broadcast it
    knows (relayed; ``None`` before it has heard one). 7 floats on the wire, 20 with the relay."""

    t_s: float
    pos_m: Vec3
    ground_vel_m_s: Vec3
    leader: LeaderBroadcast | None

    @property
    def size_bytes(self) -> int:
        return 7 * FLOAT_BYTES + (LeaderBroadcast.size_bytes if self.leader is not None else 0)


Broadcast = LeaderBroadcast | FollowerBroadcast


@dataclass(frozen=True)
class StateColumns:
    """Where a vehicle model keeps position, airspeed, flight-path angle and yaw in its state row."""

    x: int
    y: int
    h: int
    v: int
    gamma: int
    psi: int
    phi: int


def _air_velocity(own: list[float], c: StateColumns) -> tuple[float, float, float]:
    """Air velocity (East, North, up) of a state row given as floats."""
    v, g, psi = own[c.v], own[c.gamma], own[c.psi]
    return (v * math.cos(g) * math.sin(psi), v * math.cos(g) * math.cos(psi), v * math.sin(g))


def ground_speed_for(chi: float, speed: float, wind: np.ndarray, airspeed_range: tuple[float, float]) -> float:
    """Ground speed along track ``chi`` nearest ``speed`` whose airspeed lies in ``airspeed_range`` in ``wind``.

    Along the unit track ``u``, airspeed ``|g u - w| = v`` gives ``g = w.u + sqrt(v^2 - w_c^2)`` (``w_c`` the
    crosswind); the ground speed is clamped between the values for the two ends of the range.
    """
    u = (math.sin(chi), math.cos(chi))
    w_u = float(wind[0] * u[0] + wind[1] * u[1])
    w_c2 = max(float(wind[0] ** 2 + wind[1] ** 2) - w_u * w_u, 0.0)
    lo, hi = airspeed_range
    g_lo = w_u + math.sqrt(max(lo * lo - w_c2, 0.0))
    g_hi = w_u + math.sqrt(max(hi * hi - w_c2, 0.0))
    return min(max(speed, g_lo), g_hi)


def feasible_ground_speed(
    chi: float,
    chi_rate: float,
    speed: float,
    wind: np.ndarray,
    rel_offsets: np.ndarray,
    leader: int,
    own_range: tuple[float, float],
    slot_range: tuple[float, float],
    fixed_frame: bool = False,
) -> float:
    """Leader ground speed nearest ``speed`` along track ``chi`` for which the formation is flyable.

    Slot i moves at ``V_L + chi' dTT/dchi (h_i - h_L)`` over the ground; its airspeed ``|V_i - w|`` must lie in
    ``slot_range``, and the leader's own airspeed in ``own_range`` (narrower: room for the followers to
    reconfigure). Candidates on a 0.1 m/s grid within +-8 m/s of ``speed``; when none is feasible, the one with
    the smallest excess. ``rel_offsets`` (n, 3) are ``h_i - h_L`` in metres (formation frame).
    """
    g = speed + np.arange(-80, 81) * 0.1
    g = g[g > 0.5]
    c, s = math.cos(chi), math.sin(chi)
    if fixed_frame:
        slot_rel = np.zeros((len(rel_offsets), 2))
    else:
        # dTT/dchi applied to the (right, forward) offsets: (-s r + c f, -c r - s f).
        r, f = rel_offsets[:, 0], rel_offsets[:, 1]
        slot_rel = chi_rate * np.column_stack([-s * r + c * f, -c * r - s * f])
    air = g[:, None, None] * np.array([s, c])[None, None, :] + slot_rel[None] - np.asarray(wind)[None, None, :2]
    sp = np.linalg.norm(air, axis=2)
    lo = np.full(len(rel_offsets), slot_range[0])
    hi = np.full(len(rel_offsets), slot_range[1])
    lo[leader], hi[leader] = own_range
    excess = np.maximum(np.maximum(lo[None] - sp, sp - hi[None]), 0.0).max(axis=1)
    ok = excess <= 0.0
    if ok.any():
        cand = g[ok]
        return float(cand[np.argmin(np.abs(cand - speed))])
    return float(g[np.argmin(excess)])


@dataclass
class LeaderNode:
    """Flies the yaw schedule at its commanded airspeed and altitude, air- or ground-referenced.

    Ground-referenced, the yaw schedule is the ground track and the airspeed command the ground speed; the
    leader estimates the wind (GPS minus air velocity) and flies the air velocity that gives that ground
    velocity. Its ground speed is the commanded one when its own airspeed lies in ``airspeed_range`` (the
    envelope shrunk by a margin that leaves the followers room to reconfigure) and every slot of the current
    shape can be flown within ``slot_airspeed_range``; otherwise the nearest speed for which they can
    (:func:`feasible_ground_speed`). Without ``shapes``, only its own airspeed is kept in range
    (:func:`ground_speed_for`).
    """

    index: int
    cols: StateColumns
    yaw: YawSchedule
    airspeed_m_s: float
    altitude_m: float
    dt: float
    ground_referenced: bool = False
    airspeed_range: tuple[float, float] = (12.4, 16.4)
    slot_airspeed_range: tuple[float, float] = (12.4, 16.4)
    shapes: ShapeSchedule | None = None
    fixed_frame: bool = False
    _prev_v: tuple[float, float, float] | None = None

    def act(self, t: float, own: np.ndarray, sensed: np.ndarray, inbox: list[Message]) -> tuple[np.ndarray, list]:
        c = self.cols
        o = np.asarray(own, dtype=float).tolist()
        gx, gy, gz = np.asarray(sensed, dtype=float).tolist()
        chi = self.yaw.yaw(t)
        rate = self.yaw.rate(t)
        air = _air_velocity(o, c)
        w = (gx - air[0], gy - air[1])  # wind estimate: GPS ground velocity minus air velocity
        # Acceleration of the part of the velocity the leader controls: its ground velocity when
        # ground-referenced, its air velocity otherwise (gusts then reach followers through their own wind).
        ref = (gx, gy, gz) if self.ground_referenced else air
        prev = self._prev_v
        if prev is None:
            acc = (0.0, 0.0, 0.0)
        else:
            acc = ((ref[0] - prev[0]) / self.dt, (ref[1] - prev[1]) / self.dt, (ref[2] - prev[2]) / self.dt)
        self._prev_v = ref
        if not self.ground_referenced:
            # The plan turns the air heading; the formation frame follows the ground track, which turns at
            # chi' = r V_a (V_a + w.u) / |V_g|^2 (u the unit air velocity).
            va = math.hypot(air[0], air[1])
            vg2 = float(gx**2 + gy**2)
            if va > 1e-6 and vg2 > 1e-6:
                rate = rate * va * (va + (w[0] * air[0] + w[1] * air[1]) / va) / vg2
        if self.ground_referenced:
            wind = np.array(w)
            if self.shapes is not None:
                offs = self.shapes.offsets_at(t)
                g = feasible_ground_speed(
                    chi,
                    rate,
                    self.airspeed_m_s,
                    wind,
                    offs - offs[self.index],
                    self.index,
                    self.airspeed_range,
                    self.slot_airspeed_range,
                    self.fixed_frame,
                )
            else:
                g = ground_speed_for(chi, self.airspeed_m_s, wind, self.airspeed_range)
            want = (g * math.sin(chi) - w[0], g * math.cos(chi) - w[1])
            cmd = np.array([math.hypot(want[0], want[1]), self.altitude_m, math.atan2(want[0], want[1])])
        else:
            cmd = np.array([self.airspeed_m_s, self.altitude_m, chi])
        w_pass = (0.0, 0.0) if self.ground_referenced else (float(w[0]), float(w[1]))
        bc = LeaderBroadcast(
            float(t),
            (o[c.x], o[c.y], o[c.h]),
            (gx, gy, gz),
            acc,
            float(rate),
            w_pass,
        )
        return cmd, [Message(sender=self.index, payload=bc, t_sent=t, size_bytes=bc.size_bytes)]


@dataclass(frozen=True)
class FollowerReport:
    """A follower's telemetry after a decision: which command channels saturated (``SAT_CHANNELS`` order)."""

    saturation: np.ndarray  # (4,) bool


@dataclass
class FollowerNode:
    """Runs the formation law from what reaches it: the leader's and neighbours' broadcasts."""

    index: int
    cols: StateColumns
    leader: int
    shapes: ShapeSchedule
    law: LawParams
    avoid: AvoidParams
    initial_command: np.ndarray
    formation_start_s: float
    stale_s: float = 5.0
    planned_turn_rate: bool = True
    leader_msg: LeaderBroadcast | None = None
    neighbours: dict[int, Broadcast] = field(default_factory=dict)
    last_flags: np.ndarray = field(default_factory=lambda: np.zeros(4, dtype=bool))
    _rel_offsets: dict[int, np.ndarray] = field(default_factory=dict)

    def act(self, t: float, own: np.ndarray, sensed: np.ndarray, inbox: list[Message]) -> tuple[np.ndarray, list]:
        # Plain floats throughout (numpy's cost per operation on 3-vectors was most of a step); numpy is left for
        # the slot rotation's matrix products, so that every rounding is the one of the array formulation.
        c = self.cols
        law = self.law
        for m in inbox:
            bc: Broadcast = m.payload
            lead = bc if isinstance(bc, LeaderBroadcast) else bc.leader
            if lead is not None and (self.leader_msg is None or lead.t_s > self.leader_msg.t_s):
                self.leader_msg = lead
            self.neighbours[m.sender] = bc
        o = np.asarray(own, dtype=float).tolist()
        ground = np.asarray(sensed, dtype=float).tolist()
        gx, gy, gz = ground
        air = _air_velocity(o, c)
        # The wind acceleration is not fed forward: its finite-difference estimate is one step old, and gust
        # increments are uncorrelated from step to step, so compensating it adds noise (benchmark: the RMS
        # error in 1 m/s OU gusts drops from 6.8 m to 5.8 m without it).
        wind_now = (gx - air[0], gy - air[1])
        p_i = (o[c.x], o[c.y], o[c.h])

        ids, ps, vs = [], [], []
        for j, nb in self.neighbours.items():
            (x, y, h), (vx, vy, vz) = nb.pos_m, nb.ground_vel_m_s
            age = t - nb.t_s
            if age > self.stale_s:
                continue
            ids.append(j)
            ps.append((x + vx * age, y + vy * age, h + vz * age))
            vs.append((vx, vy, vz))
        ux, uy, uz = avoidance_velocity(self.index, p_i, ground, ids, ps, vs, self.avoid).tolist()
        avoiding = ux != 0.0 or uy != 0.0 or uz != 0.0

        a: tuple[float, float, float]
        if t < self.formation_start_s or self.leader_msg is None:
            if not avoiding:
                self.last_flags = np.zeros(4, dtype=bool)
                return self.initial_command.copy(), self._broadcast(t, p_i, ground)
            v_d = (gx + ux, gy + uy, gz + uz)
            a = apply_gain(law.kv, law.kv_diagonal, (gx - v_d[0], gy - v_d[1], gz - v_d[2]))
        else:
            lb = self.leader_msg
            age = t - lb.t_s
            alx, aly, alz = lb.acc_m_s2
            (lx, ly, lh), (lvx, lvy, lvz) = lb.pos_m, lb.ground_vel_m_s
            wl = lb.wind_m_s
            # Wind the leader does not reject (air-referenced leader): the air mass moved on since it sent,
            # and this follower measures the wind now (uniform wind field).
            dw = (wind_now[0] - wl[0], wind_now[1] - wl[1], 0.0) if wl[0] or wl[1] else (0.0, 0.0, 0.0)
            v_l = (lvx + alx * age + dw[0], lvy + aly * age + dw[1], lvz + alz * age + dw[2])
            p_l = (
                lx + lvx * age + 0.5 * alx * age * age + 0.5 * dw[0] * age,
                ly + lvy * age + 0.5 * aly * age * age + 0.5 * dw[1] * age,
                lh + lvz * age + 0.5 * alz * age * age + 0.5 * dw[2] * age,
            )
            chi = math.atan2(v_l[0], v_l[1])
            # The leader's planned turn rate anticipates its turn by about its own autopilot lag, which
            # matches this follower's lag in realising the slot motion (see the module docstring).
            chi_dot = lb.plan_turn_rate_rad_s if self.planned_turn_rate else track_rate(v_l, (alx, aly, alz))
            d, dd, ddd = slot_terms(chi, chi_dot, self._rel_offset(t), law.frame_fixed)
            v_f = desired_velocity_of(p_i, p_l, v_l, d.tolist(), dd.tolist(), law)
            v_d = (v_f[0] + ux, v_f[1] + uy, v_f[2] + uz)
            f_x, f_y, f_z = ddd.tolist()
            a = inner_loop_of(ground, v_d, (alx + f_x, aly + f_y, alz + f_z), law)
        cmd, flags = to_commands(a, o[c.v], o[c.psi], o[c.gamma], o[c.h], gz, (0.0, 0.0), law)
        self.last_flags = flags
        return cmd, self._broadcast(t, p_i, ground)

    def _rel_offset(self, t: float) -> np.ndarray:
        """``h_i - h_L`` (3,) of the shape active at ``t`` (one array per shape, made once)."""
        k = self.shapes.index(t)
        rel = self._rel_offsets.get(k)
        if rel is None:
            offs = self.shapes.offsets[k]
            rel = self._rel_offsets[k] = offs[self.index] - offs[self.leader]
        return rel

    def report(self) -> FollowerReport:
        return FollowerReport(saturation=self.last_flags.copy())

    def _broadcast(self, t: float, p: Vec3, v: list[float]) -> list[Message]:
        bc = FollowerBroadcast(float(t), p, (v[0], v[1], v[2]), self.leader_msg)
        return [Message(sender=self.index, payload=bc, t_sent=t, size_bytes=bc.size_bytes)]
