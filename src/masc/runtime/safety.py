"""The safety layer: separation assurance and hard geofences between every planner and its vehicle.

Every agent of a toolbox runs inside a :class:`GuardedAgent`. Each control step the planner proposes a
command (airspeed, altitude, yaw); the guard has the last word on it, from only what the agent itself knows:
its own vehicle state and the :class:`SafetyBeacon` its neighbours broadcast (state, intent, time stamp).

Method: sampled-control velocity obstacles for a non-holonomic vehicle, the *generalized velocity obstacle*
of Wilkie, van den Berg and Manocha (IROS 2009), with the rules of the air as right of way. A candidate
command ``u`` (a yaw to turn to at the largest rate, an airspeed, an altitude) is predicted over the horizon
``H`` with the autopilot's own response (:mod:`masc.runtime.predict`), so no candidate asks the vehicle for
more than its envelope; every neighbour ``j`` is predicted the same way from its last beacon and intent, from
the beacon's time stamp (its age ``a_j`` included). The candidate's *intrusion* is

    I(u) = sum_k sum_j max(0, R_req + sigma_j - ||p_u(t_k) - p_j(t_k)||) dt
         + sum_k max(0, m - c(p_u(t_k))) dt + max(0, R_turn + m - max(c(o_left), c(o_right)))

with ``R_req = Ra + buffer``, ``sigma_j = 1/2 a_lat a_j^2`` the growth of a neighbour's position uncertainty
with the age of what is known of it (``a_lat = v_max r_max``, the largest lateral acceleration), ``c`` the
geofence clearance, ``m`` its margin, and ``o_left, o_right`` the centres of the loiter circles the UAV could
enter at the end of the horizon: the last term asks that it can still turn away from the fence at the end,
so it turns before it must. The planner's command is kept when ``I = 0``; otherwise the guard flies the
safe candidate (``I = 0``) nearest to it, with a small bias for turns to the right (both UAVs of a head-on
pair turn right, as pilots do) and for holding the manoeuvre it chose last step (no chatter); when no
candidate is safe, the one of least intrusion.

Stale or missing data: a teammate not heard for ``stale_s`` (or never heard, once the run is ``stale_s``
old) is *lost*: while a lost teammate could be within reach, the UAV flies its own altitude band
``h_i = h + (i - (n - 1) / 2) band_spacing`` (raised as a whole above ``min_altitude_m``). Bands are the
plan's fallback: they keep UAVs apart when nothing is known, since every UAV's band is its own.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from masc.comms.network import Message
from masc.core.geometry import wrap_pi
from masc.runtime.contract import AgentNode
from masc.runtime.geofence import Geofence
from masc.runtime.predict import Envelope, predict, turn_rate_of

BEACON_BYTES = 44  # id 4 + time 4 + state 6 x 4 + intent 3 x 4
HEADING_OFFSETS_DEG = (0.0, 20.0, -20.0, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0)
RIGHT_BIAS = 0.02  # cost of a left turn over the same right turn
STICKY_BONUS = 0.05  # cost taken off last step's manoeuvre while it stays safe


@dataclass(frozen=True)
class SafetyParams:
    """Settings of the safety layer (SI units). ``radius_m`` is Ra, the separation every run counts."""

    enabled: bool = True
    radius_m: float = 20.0
    buffer_m: float = 15.0
    horizon_s: float = 30.0
    step_s: float = 0.5
    stale_s: float = 6.0
    band_spacing_m: float = 30.0
    min_altitude_m: float = 30.0
    fence_margin_m: float = 10.0

    def __post_init__(self) -> None:
        for name in ("radius_m", "horizon_s", "step_s", "stale_s", "band_spacing_m"):
            if not getattr(self, name) > 0:
                raise ValueError(f"safety.{name} must be > 0, got {getattr(self, name)}")


@dataclass(frozen=True)
class SafetyBeacon:
    """What the safety layer of UAV ``uav_id`` broadcasts every step: ``state`` (6,) float32 x, y, h (m),
    v (m/s), psi (rad), turn rate (rad/s) at time ``t`` (s), and ``intent`` (3,) the command it flies."""

    uav_id: int
    t: float
    state: np.ndarray
    intent: np.ndarray
    # the predicted track, a function of the message alone: computed once per message by its first
    # receiver in a process and shared by the others (never sent: not in BEACON_BYTES)
    _track: list[np.ndarray] = field(default_factory=list, compare=False, repr=False)

    def track(self, times: np.ndarray, env: Envelope) -> np.ndarray:
        """Positions (1 + len(times), 3): where the sender was at ``t``, then where it will be at ``t + times``
        if it holds its intent."""
        if not self._track or self._track[0].shape[0] != len(times) + 1:
            st = np.asarray(self.state, dtype=float)
            ahead = predict(st, np.asarray(self.intent, dtype=float)[None, :], times, env)[0]
            self._track[:] = [np.vstack([st[:3], ahead])]
        return self._track[0]


def altitude_bands(n: int, altitude_m: float, p: SafetyParams) -> np.ndarray:
    """The fallback altitude of each of ``n`` UAVs, m: distinct, ``band_spacing_m`` apart, centred on the
    mission altitude and raised as a whole when the lowest would be under ``min_altitude_m``."""
    bands = altitude_m + (np.arange(n) - (n - 1) / 2.0) * p.band_spacing_m
    return bands + max(0.0, p.min_altitude_m - float(bands.min()))


@dataclass
class _Track:
    t: float
    path: np.ndarray  # (L + 1, 3) positions at t + step * (0 .. L): where it was, then where it will be


@dataclass
class GuardStats:
    steps: int = 0
    interventions: int = 0
    band_steps: int = 0


class SeparationGuard:
    """The per-UAV resolver (see the module docstring). ``fence`` may be ``None`` (no geofence).

    ``env`` is the own vehicle's envelope; ``team`` (one per UAV, the roster every UAV knows) the envelopes
    its neighbours are predicted with, for a fleet of mixed types (default: all as ``env``)."""

    def __init__(
        self,
        me: int,
        n: int,
        env: Envelope,
        params: SafetyParams,
        band_m: float,
        fence: Geofence | None,
        team: Sequence[Envelope] | None = None,
    ) -> None:
        self.me, self.n, self.env, self.p, self.band_m, self.fence = me, n, env, params, band_m, fence
        self.team = list(team) if team is not None else [env] * n
        if len(self.team) != n:
            raise ValueError(f"need one envelope per UAV ({n}), got {len(self.team)}")
        # the fastest teammate bounds how quickly a gap can close and how far a lost one can have gone
        self.v_team_max = max(e.limits.v_max_m_s for e in self.team)
        self.times = params.step_s * np.arange(1, int(round(params.horizon_s / params.step_s)) + 1)
        n_track = int(np.ceil((params.stale_s + params.horizon_s) / params.step_s)) + 2
        self._track_times = params.step_s * np.arange(1, n_track + 1)
        self.tracks: dict[int, _Track] = {}
        self.last_choice: tuple[float, float, float] | None = None
        self.stats = GuardStats()
        self.a_lat = max(e.limits.v_max_m_s * e.r_max for e in self.team)

    # ----------------------------------------------------------------- what is known of the neighbours
    def hear(self, beacon: SafetyBeacon) -> None:
        old = self.tracks.get(beacon.uav_id)
        if beacon.uav_id == self.me or (old is not None and old.t >= beacon.t):
            return
        self.tracks[beacon.uav_id] = _Track(beacon.t, beacon.track(self._track_times, self.team[beacon.uav_id]))

    def _neighbours_at(self, t: float, here: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
        """Predicted positions (J, M, 3) over the horizon from ``t`` of the neighbours that could come within
        reach of ``here`` (3,), their uncertainty (J,), and whether a lost teammate could be within reach
        (which calls for the altitude-band fallback)."""
        p = self.p
        m = len(self.times)
        reach = (self.env.limits.v_max_m_s + self.v_team_max) * p.horizon_s + p.radius_m + p.buffer_m
        paths, sig = [], []
        lost_near = False
        for j in range(self.n):
            if j == self.me:
                continue
            tr = self.tracks.get(j)
            if tr is None:  # never heard: lost once the team has had time to hear each other
                lost_near |= t > p.stale_s
                continue
            age = max(0.0, t - tr.t)
            if age > p.stale_s:  # where it is now is unknown beyond a disc that grows at top speed
                gap = tr.path[0] - here
                unknown = math.sqrt(gap @ gap) - self.v_team_max * age
                lost_near |= unknown < reach
                continue
            # positions at t + times: the track sampled from the beacon's time, shifted by the beacon's age
            f = age / p.step_s
            i0 = int(np.floor(f))
            w = f - i0
            gap = tr.path[i0] - here
            if math.sqrt(gap @ gap) > reach:
                continue
            seg = tr.path[i0 + 1 : i0 + m + 2]
            pts = (1.0 - w) * seg[:-1] + w * seg[1:]
            paths.append(pts)
            sig.append(0.5 * self.a_lat * age * age)
        if not paths:
            return np.zeros((0, m, 3)), np.zeros(0), lost_near
        return np.stack(paths), np.asarray(sig), lost_near

    # ----------------------------------------------------------------- scoring candidates
    def _intrusion(self, own: np.ndarray, nb: np.ndarray, sig: np.ndarray) -> np.ndarray:
        """I(u) of the module docstring, per candidate (K,), for predicted own positions (K, M, 3)."""
        p, dt = self.p, self.p.step_s
        cost = np.zeros(own.shape[0])
        if nb.shape[0]:
            diff = own[:, None, :, :] - nb[None, :, :, :]
            d = np.sqrt(np.einsum("kjmc,kjmc->kjm", diff, diff))  # (K, J, M)
            need = p.radius_m + p.buffer_m + sig[None, :, None]
            cost += np.clip(need - d, 0.0, None).sum(axis=(1, 2)) * dt
        if self.fence is not None:
            c = self.fence.clearance(own[:, :, 0], own[:, :, 1])
            cost += np.clip(p.fence_margin_m - c, 0.0, None).sum(axis=1) * dt
            cost += self._terminal(own)
        return cost

    def _terminal(self, own: np.ndarray) -> np.ndarray:
        """Room to loiter at the end of the horizon: 0 when a full turn one way or the other stays inside."""
        assert self.fence is not None
        end, before = own[:, -1, :2], own[:, -2, :2]
        heading = end - before
        norm = np.linalg.norm(heading, axis=1, keepdims=True)
        heading = heading / np.maximum(norm, 1e-9)
        right = np.column_stack([heading[:, 1], -heading[:, 0]])  # 90 deg clockwise of the heading
        r = self.env.turn_radius_m
        best = np.maximum(
            self.fence.clearance(*(end + r * right).T),
            self.fence.clearance(*(end - r * right).T),
        )
        return np.clip(r + self.p.fence_margin_m - best, 0.0, None)

    # ----------------------------------------------------------------- the guard's decision
    def filter(self, t: float, own_state: np.ndarray, command: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The command to fly, and the 6-state to broadcast. ``own_state`` is the guidance row
        (x, y, h, v, psi, phi, gamma); ``command`` the planner's (airspeed, altitude, yaw)."""
        s = np.asarray(own_state, dtype=float)
        r0 = turn_rate_of(float(s[3]), float(s[5]), self.env.r_max)
        st = np.array([s[0], s[1], s[2], s[3], s[4], r0])
        self.stats.steps += 1
        nominal = np.asarray(command, dtype=float).copy()
        nb, sig, lost_near = self._neighbours_at(t, st[:3])
        if lost_near:
            nominal[1] = self.band_m
            self.stats.band_steps += 1
        if nb.shape[0] == 0 and self._fence_out_of_reach(st):  # I = 0 for every command: no need to predict
            self.last_choice = None
            return nominal, st
        own = predict(st, nominal[None, :], self.times, self.env)
        if self._intrusion(own, nb, sig)[0] <= 0.0:
            self.last_choice = None
            return nominal, st
        cands = self._candidates(st, nominal)
        pos = predict(st, cands, self.times, self.env)
        intr = self._intrusion(pos, nb, sig)
        dev = self._deviation(cands, nominal, float(s[4]))
        safe = intr <= 0.0
        pick = int(np.argmin(np.where(safe, dev, np.inf))) if safe.any() else int(np.lexsort((dev, intr))[0])
        chosen = cands[pick]
        self.last_choice = (float(chosen[0]), float(chosen[1]), float(chosen[2]))
        self.stats.interventions += 1
        return chosen, st

    def _fence_out_of_reach(self, st: np.ndarray) -> bool:
        """Whether no command can bring a fence term of ``I`` above 0: every predicted point lies within
        ``D = max(v, v_max) H`` of here and every loiter centre within ``D + R_turn``, so a clearance here of
        ``D + 2 R_turn + m`` (plus the raster's slack) leaves each of them its margin."""
        if self.fence is None:
            return True
        reach = max(float(st[3]), self.env.limits.v_max_m_s) * self.p.horizon_s + 2.0 * self.env.turn_radius_m
        need = reach + self.p.fence_margin_m + 2.0 * self.fence.slack_m
        return float(self.fence.clearance(np.array([st[0]]), np.array([st[1]]))[0]) >= need

    def _candidates(self, st: np.ndarray, nominal: np.ndarray) -> np.ndarray:
        lim = self.env.limits
        psi = float(st[4])
        yaws = [float(nominal[2])] + [psi + np.radians(d) for d in HEADING_OFFSETS_DEG]
        speeds = sorted({float(np.clip(nominal[0], lim.v_min_m_s, lim.v_max_m_s)), lim.v_min_m_s, lim.v_max_m_s})
        alts = sorted({float(nominal[1]), float(self.band_m)})
        return np.array(np.meshgrid(speeds, alts, yaws, indexing="ij")).reshape(3, -1).T

    def _deviation(self, cands: np.ndarray, nominal: np.ndarray, psi: float) -> np.ndarray:
        lim = self.env.limits
        dyaw = np.abs(np.asarray(wrap_pi(cands[:, 2] - nominal[2]))) / np.pi
        span = max(lim.v_max_m_s - lim.v_min_m_s, 1e-9)
        dv = np.abs(cands[:, 0] - nominal[0]) / span
        dh = np.abs(cands[:, 1] - nominal[1]) / self.p.band_spacing_m
        turn = np.asarray(wrap_pi(cands[:, 2] - psi))
        cost = dyaw + 0.3 * dv + 0.5 * np.minimum(dh, 1.0) + RIGHT_BIAS * (turn < -1e-6)
        if self.last_choice is not None:
            v, h, yaw = self.last_choice
            same = (
                (np.abs(cands[:, 0] - v) < 1e-6)
                & (np.abs(cands[:, 1] - h) < 1e-6)
                & (np.abs(np.asarray(wrap_pi(cands[:, 2] - yaw))) < np.radians(12.0))
            )
            cost = cost - STICKY_BONUS * same
        return cost


class GuardAdapter(Protocol):
    """How a guard reads an agent whose vehicle is not the guidance model (a MAVLink autopilot flown by
    guided targets, say): the own state as a guidance row, the planner's command as the (airspeed, altitude,
    yaw) the vehicle will fly for it, and the guard's choice back as a command the vehicle takes."""

    def clock(self, t: float, own: Any) -> float:
        """The time (s) the own state is at: the loop's ``t``, or the vehicle's clock when the vehicle runs on
        its own (its beacons carry that time, so their ages stay right when the loop lags the vehicles)."""
        ...

    def state_row(self, t: float, own: Any) -> np.ndarray:
        """(7,) x, y, h (m), v (m/s), psi (rad), phi (rad), gamma (rad) of the own vehicle."""
        ...

    def nominal(self, row: np.ndarray, command: Any) -> np.ndarray:
        """(3,) airspeed (m/s), altitude (m), yaw (rad) that ``command`` makes the vehicle fly now."""
        ...

    def command(self, row: np.ndarray, flown: np.ndarray, planned: Any, changed: bool) -> Any:
        """The vehicle command for the guard's ``flown`` (3,); ``planned`` itself when not ``changed``."""
        ...


@dataclass
class GuardedAgent:
    """An agent node with the safety layer between its planner and its vehicle.

    It takes the :class:`SafetyBeacon` messages out of the inbox (the planner never sees them), lets the
    planner act, filters its command through the :class:`SeparationGuard`, and broadcasts its own beacon
    with the command it will fly. Everything else the planner sends or reports passes through unchanged.
    With an ``adapter`` the own state and the commands are translated for the guard (:class:`GuardAdapter`).
    """

    inner: AgentNode
    guard: SeparationGuard
    adapter: GuardAdapter | None = None

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        rest: list[Message] = []
        for m in inbox:
            if isinstance(m.payload, SafetyBeacon):
                self.guard.hear(m.payload)
            else:
                rest.append(m)
        command, outbox = self.inner.act(t, own, sensed, rest)
        if command is None:
            return command, outbox
        if self.adapter is None:
            flown, st = self.guard.filter(t, own, command)
            out = flown
        else:
            t = self.adapter.clock(t, own)
            row = self.adapter.state_row(t, own)
            nominal = np.asarray(self.adapter.nominal(row, command), dtype=float)
            flown, st = self.guard.filter(t, row, nominal)
            out = self.adapter.command(row, flown, command, not np.array_equal(flown, nominal))
        beacon = SafetyBeacon(self.guard.me, t, st.astype(np.float32), flown.astype(np.float32))
        return out, [*outbox, Message(self.guard.me, beacon, t_sent=t, size_bytes=BEACON_BYTES)]

    def report(self) -> Any:
        rep = getattr(self.inner, "report", None)
        return rep() if rep is not None else None


def guard_agents(
    agents: Sequence[AgentNode],
    env: Envelope | Sequence[Envelope],
    params: SafetyParams,
    altitude_m: float,
    fence: Geofence | None,
    adapters: Sequence[GuardAdapter | None] | None = None,
) -> list[AgentNode]:
    """Every agent wrapped in its own guard (or the agents unchanged when the layer is disabled); agent i's
    state and commands pass through ``adapters[i]`` when given. ``env`` is every UAV's envelope, or one per
    UAV for a fleet of mixed types (each guard then predicts each neighbour with that neighbour's)."""
    if not params.enabled:
        return list(agents)
    n = len(agents)
    envs = [env] * n if isinstance(env, Envelope) else list(env)
    if len(envs) != n:
        raise ValueError(f"need one envelope per agent ({n}), got {len(envs)}")
    bands = altitude_bands(n, altitude_m, params)
    ad = list(adapters) if adapters is not None else [None] * n
    if len(ad) != n:
        raise ValueError(f"need one adapter per agent ({n}), got {len(ad)}")
    return [
        GuardedAgent(a, SeparationGuard(i, n, envs[i], params, float(bands[i]), fence, envs), ad[i])
        for i, a in enumerate(agents)
    ]
