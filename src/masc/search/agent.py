"""The search agent: one UAV's node, ``act(t, own, sensed, inbox) -> (command, outbox)``.

Every control step, in the seed's order (Part IV, "Algorithm Procedure"):

1. read the inbox: neighbours' states, claims, and their map information (records / maps);
2. fuse it into the own map (``fusion``), age the map for moving targets (``belief.relax``);
3. add the own camera look (``belief.observation_delta``) and latch new declarations (P >= p_declare);
4. plan: the team plan of lane passes (``teamplan``) and the lane auction, the lawnmower baseline, or the
   seed's Voronoi centroid / max-uncertainty goal (``planner``, ``voronoi``);
5. command (airspeed, altitude, yaw) to the guidance model, which enforces turn-rate, bank and airspeed limits;
6. broadcast state, claims and map information. Separation from the other UAVs and the geofence are the
   safety layer's (``masc.runtime.safety``), which has the last word on the command.

The agent holds its map, its record store and what it heard; it never sees the world.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.core.geometry import wrap_pi
from masc.search import belief
from masc.search.fusion import RecordStore, metropolis_weights
from masc.search.grid import SearchGrid
from masc.search.planner import (
    Segment,
    bearing,
    line_follow_yaw,
    pursue,
)
from masc.search.teamplan import own_passes
from masc.search.voronoi import GeodesicGraph, centroid_goal, density, line_clear, max_uncertainty_goal
from masc.search.world import Look
from masc.vehicles.dubins import dubins_length, sample_path

CLAIM_TIMEOUT_S = 30.0
NEIGHBOUR_TIMEOUT_S = 10.0
PLAN_RADIUS_FACTOR = 1.08  # Dubins approaches are planned with a turn radius 8 % above the smallest
LEAD_IN_M = 25.0  # straight flight before a pass starts, m
PROTECT_S = 10.0  # a claim held this long can no longer be taken over by a lower-id UAV
SETTLED_LOOKS = 3  # net missed looks after which a pass may count a cell as done (a target: 1 in 1000)
PLAN_WAIT_S = 2.0  # the team plan waits this long for every teammate's first beacon
RELAY_CLAIMS_EVERY = 4  # steps between two relays of the teammates' claims (a UAV's own claim goes every step)


@dataclass(frozen=True)
class AgentParams:
    """Parameters of one search agent (SI units)."""

    n: int
    me: int
    pd: float
    pf: float
    q0: float
    p_declare: float
    p_clear: float
    airspeed_m_s: float
    altitude_m: float
    turn_radius_m: float
    planner: str
    fusion: str
    eta_k: float
    replan_period_s: float
    dt_s: float
    spread: float = 0.0
    decay: float = 0.0
    delay_steps: int = 0
    settle_s: float = 1.0
    targets: int = 1  # the expected number of targets (prior x free cells), the team plan's k


@dataclass
class Claim:
    seg: int
    t: float
    entered: bool
    asof: float


@dataclass(frozen=True)
class Task:
    """A straight pass: from (ax, ay) with yaw ``yaw`` for ``length_m``; a lane segment or a spot (a cell)."""

    key: int
    ax: float
    ay: float
    yaw: float
    length_m: float
    seg: Segment | None

    def progress(self, x: float, y: float) -> tuple[float, float]:
        """(distance along the pass from its start, absolute cross-track error), m."""
        de, dn = np.sin(self.yaw), np.cos(self.yaw)
        rx, ry = x - self.ax, y - self.ay
        return float(rx * de + ry * dn), float(abs(de * ry - dn * rx))


@dataclass(frozen=True)
class SearchBeacon:
    """What a search UAV broadcasts every control step.

    ``uav_id``; ``state`` (5,) float32 its (x m, y m, h m, v m/s, psi rad); ``degree`` how many UAVs it heard
    last step (Metropolis weights); ``claims`` the pass claims it knows (uav id -> Claim, timed out ones left
    out); then by fusion mode: ``have`` (n,) the record prefix it holds and ``records`` the look records it
    sends (``increments``), or ``map`` (grid shape, float32) its own evidence (``full_map``) or its fused map
    (``consensus``). ``wire_bytes``: id 1 + state 20 + degree 1 + 11 per claim + 4 per UAV of ``have`` + the
    records' own sizes + 4 per map cell.
    """

    uav_id: int
    state: np.ndarray
    degree: int
    claims: dict[int, Claim]
    have: np.ndarray | None = None
    records: tuple[Any, ...] = ()
    map: np.ndarray | None = None

    @property
    def wire_bytes(self) -> int:
        size = 1 + 20 + 1 + 11 * len(self.claims)
        if self.have is not None:
            size += 4 * int(self.have.size) + sum(r.size_bytes() for r in self.records)
        if self.map is not None:
            size += int(self.map.nbytes)
        return size


@dataclass(frozen=True)
class SearchReport:
    """A search UAV's telemetry after a decision.

    ``declared`` : cells (row, col) it declared as targets in this step
    ``log_odds`` : its fused map ``q`` (grid shape), read-only, valid until its next ``act``
    """

    declared: tuple[tuple[int, int], ...]
    log_odds: np.ndarray


@dataclass
class SearchAgent:
    """One UAV's search node. ``grid``, ``graph`` and ``segments`` are the shared a-priori map of the area."""

    p: AgentParams
    grid: SearchGrid
    graph: GeodesicGraph
    segments: list[Segment]
    fly_graph: GeodesicGraph | None = None  # cells at least 50 m from any no-fly cell (transit around zones)
    q: np.ndarray = field(init=False)
    step: int = 0
    declarations: list[tuple[float, int, int]] = field(default_factory=list)
    new_declarations: list[tuple[int, int]] = field(default_factory=list)

    def __post_init__(self) -> None:
        g = self.grid
        self.q = np.full(g.free.shape, self.p.q0)
        self.latched = np.zeros(g.free.shape, dtype=bool)
        self.last_change = np.zeros(g.free.shape)
        self.store = RecordStore(
            self.p.n, self.p.me, wait_steps=2 + 2 * self.p.delay_steps, resend_steps=6 + 2 * self.p.delay_steps
        )
        self.own_l = np.zeros(g.free.shape)
        self.latest_l: dict[int, np.ndarray] = {}
        self.nbrs: dict[int, tuple[float, np.ndarray]] = {}
        self.claims: dict[int, Claim] = {}
        self.task: Task | None = None
        self.entered = False
        self.path: np.ndarray | None = None
        self.path_idx = 0
        self.goal: tuple[int, int] | None = None
        self.waypoint: tuple[float, float] | None = None
        self.next_plan_t = 0.0
        self.next_check_t = 0.0
        self.degree = 0
        self.pos_l, self.neg_l = belief.look_increments(self.p.pd, self.p.pf)
        self.q_declare = float(belief.logit(self.p.p_declare))
        self.q_clear = float(belief.logit(self.p.p_clear))
        self.plan: list[tuple[int, int]] | None = None  # own planned passes (segment, direction 0 N / 1 S)
        self.plan_pos = 0
        self.first_pose: dict[int, tuple[float, float, float]] = {}  # each UAV's pose in its first beacon
        cat = [s.cells for s in self.segments]
        self._seg_cells = np.concatenate(cat) if cat else np.zeros(0, dtype=np.int64)
        self._seg_starts = np.cumsum([0] + [c.size for c in cat[:-1]]).astype(np.int64)

    # ------------------------------------------------------------------ fusion
    def _apply(self, win: Any, seen: np.ndarray, detected: np.ndarray, target: np.ndarray) -> None:
        if seen.size == 0:
            return
        rs, cs = win.slices
        target[rs, cs] += belief.observation_delta(seen, detected, self.p.pd, self.p.pf)

    def _read_inbox(self, t: float, inbox: list[Message]) -> None:
        maps: list[tuple[np.ndarray, int]] = []
        beacons = [m.payload for m in inbox if isinstance(m.payload, SearchBeacon)]
        direct = {pl.uav_id for pl in beacons} | {self.p.me}
        for pl in beacons:
            j = pl.uav_id
            self.nbrs[j] = (t, np.asarray(pl.state, dtype=float))
            if j not in self.first_pose:
                st0 = np.asarray(pl.state, dtype=float)
                self.first_pose[j] = (float(st0[0]), float(st0[1]), float(st0[4]))
            # the sender's own claim is the freshest of it; a relayed claim can only matter for a UAV not heard
            # directly in this step (set difference first: a beacon of a large team carries many claims)
            own_claim = pl.claims.get(j)
            if own_claim is not None:
                self._merge_claim(j, own_claim)
            if len(pl.claims) > 1:
                for u in pl.claims.keys() - direct:
                    self._merge_claim(u, pl.claims[u])
            if self.p.fusion == "increments":
                assert pl.have is not None
                self.store.heard(j, pl.have, self.step)
                for rec in pl.records:
                    if self.store.add(rec, self.step):
                        self._apply(rec.window, rec.seen, rec.detected, self.q)
            elif self.p.fusion == "full_map":
                assert pl.map is not None
                self.latest_l[j] = pl.map
            else:
                assert pl.map is not None
                maps.append((pl.map, pl.degree))
        self.degree = len({pl.uav_id for pl in beacons})
        if self.p.fusion == "consensus" and maps:
            w_ii, w = metropolis_weights(self.degree, [d for _, d in maps])
            fused = w_ii * self.q
            for (m, _), wij in zip(maps, w, strict=True):
                fused = fused + wij * m
            self.q = fused

    def _merge_claim(self, u: int, c: Claim) -> None:
        if u == self.p.me:
            return
        old = self.claims.get(u)
        if old is None or c.asof > old.asof:
            self.claims[u] = c

    def _own_look(self, look: Look) -> Any:
        if self.p.fusion == "increments":
            rec = self.store.new_own(look.t, look.window, look.seen, look.detected, self.step)
            self._apply(look.window, look.seen, look.detected, self.q)
            return rec
        if self.p.fusion == "full_map":
            self._apply(look.window, look.seen, look.detected, self.own_l)
        else:
            self._apply(look.window, look.seen, look.detected, self.q)
        return None

    def report(self) -> SearchReport:
        view = self.q.view()
        view.flags.writeable = False
        return SearchReport(tuple(self.new_declarations), view)

    # ------------------------------------------------------------------ act
    def act(self, t: float, own: np.ndarray, sensed: Look | None, inbox: list[Message]) -> tuple[Any, list[Message]]:
        """One control step; ``own`` is the guidance state (x, y, h, v, psi, phi, gamma)."""
        q_prev = self.q.copy()
        self._read_inbox(t, inbox)
        if sensed is not None:
            self._own_look(sensed)
        if self.p.fusion == "full_map":
            self.q = self.p.q0 + self.own_l
            for m in self.latest_l.values():
                self.q = self.q + m
        belief.clip_q(self.q)
        # a cell is declared once its evidence has settled (no look changed it for settle_s): the decision is
        # taken on a whole pass of looks, not on the first lucky streak of false alarms
        self.last_change[np.abs(self.q - q_prev) > 0.05] = t
        newly = (self.q >= self.q_declare) & ~self.latched & self.grid.free & (t - self.last_change >= self.p.settle_s)
        self.new_declarations = []
        if newly.any():
            rr, cc = np.nonzero(newly)
            self.latched |= newly
            for r, c in zip(rr.tolist(), cc.tolist(), strict=True):
                self.declarations.append((t, r, c))
                self.new_declarations.append((r, c))
        if self.p.spread > 0 or self.p.decay > 0:
            self.latched &= self.q > self.q_clear  # re-arm cells a moving target has left
            # the map ages between steps: decay toward the prior and spread to the neighbours
            if self.p.fusion == "full_map":
                self.own_l *= 1.0 - self.p.decay
            else:
                self.q = belief.relax(self.q, self.p.q0, self.grid.free, self.p.spread, self.p.decay)

        x, y, psi = float(own[0]), float(own[1]), float(own[4])
        if self.p.planner in ("sweep", "lawnmower"):
            yaw = self._sweep(t, x, y, psi)
        else:
            yaw = self._voronoi_goal(t, x, y, psi)
        command = np.array([self.p.airspeed_m_s, self.p.altitude_m, yaw])
        self.step += 1
        return command, [self._message(t, own)]

    # ------------------------------------------------------------------ messages
    def _message(self, t: float, own: np.ndarray) -> Message:
        me = self.p.me
        seg = self.task.key if self.task is not None else -1
        mine = self.claims.get(me)
        if mine is None or mine.seg != seg or mine.entered != self.entered:
            mine = Claim(seg, t, self.entered, t)
        else:
            mine = Claim(mine.seg, mine.t, mine.entered, t)
        self.claims[me] = mine
        if self.step % RELAY_CLAIMS_EVERY == 0:
            active = {u: c for u, c in self.claims.items() if t - c.asof <= CLAIM_TIMEOUT_S}
        else:
            active = {me: mine}  # the others' claims are relayed every RELAY_CLAIMS_EVERY steps (2 s)
        state = own[[0, 1, 2, 3, 4]].astype(np.float32)
        if me not in self.first_pose:
            self.first_pose[me] = (float(state[0]), float(state[1]), float(state[4]))
        if self.p.fusion == "increments":
            recs = self.store.outgoing(self.step)
            beacon = SearchBeacon(me, state, self.degree, active, have=self.store.prefix.copy(), records=tuple(recs))
        elif self.p.fusion == "full_map":
            beacon = SearchBeacon(me, state, self.degree, active, map=self.own_l.astype(np.float32))
        else:
            beacon = SearchBeacon(me, state, self.degree, active, map=self.q.astype(np.float32))
        return Message(sender=me, payload=beacon, t_sent=t, size_bytes=beacon.wire_bytes)

    # ------------------------------------------------------------------ planning
    def needs(self) -> np.ndarray:
        """(ny, nx) bool: free cells neither declared nor cleared in the own map."""
        declared, cleared = belief.resolved(self.q, self.p.q0, self.p.p_declare, self.p.p_clear, self.neg_l)
        return self.grid.free & ~declared & ~cleared

    def settled(self) -> np.ndarray:
        """(ny, nx) bool: cells declared, cleared by at least ``SETTLED_LOOKS`` net missed looks, or not free."""
        declared = self.q >= self.q_declare
        cleared = self.q - self.p.q0 <= SETTLED_LOOKS * self.neg_l * 0.999
        return declared | cleared | ~self.grid.free

    def _seg_unresolved(self) -> np.ndarray:
        if not self.segments:
            return np.zeros(0)
        flat = self.needs().ravel().astype(np.int64)
        return np.add.reduceat(flat[self._seg_cells], self._seg_starts)

    def _taken(self, t: float, binding_only: bool = False) -> dict[int, tuple[int, Claim]]:
        """Tasks claimed by other UAVs: key -> (owner, claim); ``binding_only``: claims this UAV must respect."""
        out = {}
        for u, c in self.claims.items():
            if u == self.p.me or c.seg < 0 or t - c.asof > CLAIM_TIMEOUT_S:
                continue
            if binding_only and u > self.p.me and not (c.entered or t - c.t >= PROTECT_S):
                continue
            out[c.seg] = (u, c)
        return out

    def _choose(self, t: float, x: float, y: float, psi: float) -> None:
        """Pick the task of best value rate: expected targets in its unresolved cells / time to fly it."""
        unresolved = self._seg_unresolved()
        taken = self._taken(t, binding_only=True)
        v = self.p.airspeed_m_s
        best: Task | None = None
        best_score = 0.0
        # the sweep front: the first n fresh segments in lane order (west to east) that no one claims
        fresh = [
            seg for seg in self.segments if seg.index not in taken and unresolved[seg.index] >= 0.5 * seg.cells.size
        ]
        if self.plan is not None:
            # the team plan first: the next planned pass that is still fresh and no one else flies
            fresh_ids = {seg.index for seg in fresh}
            while self.plan_pos < len(self.plan):
                k, h = self.plan[self.plan_pos]
                self.plan_pos += 1
                if k in fresh_ids:
                    seg = self.segments[k]
                    ex, ey, eyaw = seg.entry(1 if h == 0 else -1)
                    self._take(t, Task(k, ex, ey, eyaw, seg.length_m, seg))
                    return
            if self.p.planner == "lawnmower":
                fresh = []  # the baseline flies its own block only, then mops up
        if self.p.spread > 0:
            # moving targets: the map ages, so take the pass of most probability mass per second anywhere
            pflat = np.asarray(belief.prob(self.q)).ravel()
            mass = np.add.reduceat(pflat[self._seg_cells], self._seg_starts)
            cands = sorted(fresh, key=lambda sg: -mass[sg.index])[: 2 * self.p.n]
        else:
            # after the plan: any fresh pass, the soonest flown first (helping the teammates still busy)
            cands = fresh if self.plan is not None else fresh[: self.p.n]
        entries = np.array([seg.entry(d) for seg in cands for d in (1, -1)]).reshape(-1, 3)
        t_go_all = dubins_length(x, y, psi, entries[:, 0], entries[:, 1], entries[:, 2], self.p.turn_radius_m) / v
        for j, seg in enumerate(cands):
            # static targets: fresh passes are worth the same, the time to fly them decides
            value = float(mass[seg.index]) if self.p.spread > 0 else 1.0
            for h in range(2):
                ex, ey, eyaw = (float(c) for c in entries[2 * j + h])
                score = value / (float(t_go_all[2 * j + h]) + seg.length_m / v)
                if score > best_score:
                    best, best_score = Task(seg.index, ex, ey, eyaw, seg.length_m, seg), score
        if best is None:
            # the mop-up: single cells, the most probable (suspicious) first
            best, _ = self._choose_spot(t, x, y, psi, taken, suspicious_only=False)
        self._take(t, best)

    def _take(self, t: float, task: Task | None) -> None:
        self.task = task
        self.entered = False
        self.path = None
        if task is not None:
            self.claims[self.p.me] = Claim(task.key, t, False, t)

    def _make_plan(self, t: float) -> bool:
        """The team plan (``teamplan``) from the poses heard, once every teammate was heard or PLAN_WAIT_S passed."""
        if len(self.first_pose) < self.p.n and t < PLAN_WAIT_S:
            return False
        # every UAV plans from the poses of the first beacons (float32, as sent), its own included, so that
        # teammates that heard each other plan from the same inputs and agree
        self.plan = own_passes(
            self.segments,
            self.first_pose,
            self.p.me,
            self.p.n,
            self.p.planner == "lawnmower",
            self.p.turn_radius_m,
            self.p.airspeed_m_s,
            self.p.targets,
        )
        self.plan_pos = 0
        return True

    def _choose_spot(
        self, t: float, x: float, y: float, psi: float, taken: dict[int, tuple[int, Claim]], suspicious_only: bool
    ) -> tuple[Task | None, float]:
        """The best short pass over one unresolved cell, and its value rate."""
        g = self.grid
        need = self.needs()
        n_seg = len(self.segments)
        for key in taken:
            if key >= n_seg:  # keep 150 m away from the spots others fly to
                r, c = divmod(key - n_seg, g.nx)
                rr0, rr1 = max(0, r - 6), min(g.ny, r + 7)
                cc0, cc1 = max(0, c - 6), min(g.nx, c + 7)
                need[rr0:rr1, cc0:cc1] = False
            else:
                need.ravel()[self.segments[key].cells] = False
        if suspicious_only:
            need &= self.q > self.p.q0 + self.pos_l * 0.999
        rr, cc = np.nonzero(need)
        if rr.size == 0:
            return None, 0.0
        px, py = g.xs[cc], g.ys[rr]
        pv = np.asarray(belief.prob(self.q[rr, cc]))
        near = np.argsort(np.hypot(px - x, py - y) / pv, kind="stable")[:16]
        best: Task | None = None
        best_score = 0.0
        r_plan = self.p.turn_radius_m * PLAN_RADIUS_FACTOR
        v = self.p.airspeed_m_s
        passes: list[tuple[int, float, float, float]] = []
        for k in near.tolist():
            for yaw in (0.0, np.pi):  # a short north or south pass over the cell
                ax, ay = float(px[k] - 100 * np.sin(yaw)), float(py[k] - 100 * np.cos(yaw))
                if self._nofly_clear(
                    ax - LEAD_IN_M * np.sin(yaw),
                    ay - LEAD_IN_M * np.cos(yaw),
                    ax + 200 * np.sin(yaw),
                    ay + 200 * np.cos(yaw),
                ):
                    passes.append((k, ax, ay, yaw))
        if not passes:
            return None, 0.0
        _, axs, ays, yaws = (np.array(col) for col in zip(*passes, strict=True))
        costs = dubins_length(x, y, psi, axs - LEAD_IN_M * np.sin(yaws), ays - LEAD_IN_M * np.cos(yaws), yaws, r_plan)
        for (k, ax, ay, yaw), cost in zip(passes, costs.tolist(), strict=True):
            score = float(pv[k]) / ((cost + 200.0) / v)
            if score > best_score:
                best_score = score
                best = Task(n_seg + int(rr[k]) * g.nx + int(cc[k]), ax, ay, yaw, 200.0, None)
        return best, best_score

    def _lost_claim(self, t: float) -> bool:
        if self.task is None:
            return False
        mine = self.claims.get(self.p.me)
        other = self._taken(t).get(self.task.key)
        if other is None or mine is None:
            return False
        owner, oc = other
        # a claim is protected once its UAV is on the pass or has held it for PROTECT_S; then the lower id wins
        mine_p = mine.entered or t - mine.t >= PROTECT_S
        other_p = oc.entered or t - oc.t >= PROTECT_S
        return (not other_p, owner) < (not mine_p, self.p.me)

    def _task_done(self) -> bool:
        task = self.task
        assert task is not None
        if task.seg is not None:
            # a pass ends early only when every cell of it is settled: a target missed once (1 - pd) must not
            # end a pass whose end cells the camera has seen a single time
            flat = self.settled().ravel()
            return bool(flat[task.seg.cells].all())
        r, c = divmod(task.key - len(self.segments), self.grid.nx)
        return not bool(self.needs()[r, c])

    def _sweep(self, t: float, x: float, y: float, psi: float) -> float:
        if self.task is not None:
            s, _ = self.task.progress(x, y)
            if s >= self.task.length_m or self._lost_claim(t):
                self.task = None
            elif t >= self.next_check_t:
                self.next_check_t = t + 4.0
                if self._task_done():
                    self.task = None
        if self.plan is None and self.p.planner in ("sweep", "lawnmower") and self.p.spread <= 0 and self.segments:
            if not self._make_plan(t):
                return psi  # hold the heading until the teammates' first beacons arrive
        if self.task is None:
            self._choose(t, x, y, psi)
        if self.task is None:
            return self._voronoi_goal(t, x, y, psi, only_needed=True)
        task = self.task
        s, e = task.progress(x, y)
        if not self.entered and (s >= -5.0 and e < 20.0 or s >= 0 and self.path is None):
            self.entered = True
        if self.entered:
            return line_follow_yaw(x, y, task.ax, task.ay, task.yaw)
        r = self.p.turn_radius_m * PLAN_RADIUS_FACTOR
        if self.path is not None and self.path_idx < len(self.path) - 2:
            dev = float(np.hypot(*(self.path[self.path_idx] - (x, y))))
            if dev > 60.0:
                self.path = None
        if self.path is None:
            # a Dubins approach to a point LEAD_IN_M before the entry, aligned with the task's line
            sx, sy = task.ax - LEAD_IN_M * np.sin(task.yaw), task.ay - LEAD_IN_M * np.cos(task.yaw)
            self.path = sample_path((x, y, psi), (sx, sy, task.yaw), r, step_m=15.0)[:, :2]
            self.path_idx = 0
        if self.path_idx >= len(self.path) - 2:
            return line_follow_yaw(x, y, task.ax, task.ay, task.yaw)
        if self.grid.no_fly.any() and self._path_hits_nofly(self.path[self.path_idx :]):
            return self._path_yaw(x, y, float(self.path[-1, 0]), float(self.path[-1, 1]))
        yaw, self.path_idx = pursue(x, y, self.path, self.path_idx)
        return yaw

    def _path_hits_nofly(self, pts: np.ndarray) -> bool:
        r, c = self.grid.cells_of(pts)
        return bool(self.grid.no_fly[r, c].any())

    def _nofly_clear(self, x: float, y: float, tx: float, ty: float) -> bool:
        if not self.grid.no_fly.any():
            return True
        n = max(2, int(np.hypot(tx - x, ty - y) / (self.grid.cell_m / 2)) + 1)
        s = np.linspace(0.0, 1.0, n)
        r, c = self.grid.cells_of(np.column_stack([x + (tx - x) * s, y + (ty - y) * s]))
        return not bool(self.grid.no_fly[r, c].any())

    def _path_yaw(self, x: float, y: float, tx: float, ty: float) -> float:
        """Yaw along the shortest path that keeps clear of no-fly zones (``fly_graph``)."""
        graph = self.fly_graph if self.fly_graph is not None else self.graph
        r0, c0 = self.grid.cell_of(x, y)
        rt, ct = self.grid.cell_of(tx, ty)
        _, _, pred = graph.voronoi([(r0, c0)])
        rn, cn = int(graph.nearest_free[0, rt, ct]), int(graph.nearest_free[1, rt, ct])
        path = graph.path_to(pred, rn, cn)
        return self._follow_path(x, y, path, tx, ty, graph.free)

    def _follow_path(
        self, x: float, y: float, path: list[tuple[int, int]], tx: float, ty: float, mask: np.ndarray | None = None
    ) -> float:
        g = self.grid
        mask = g.free if mask is None else mask
        if not path:
            return bearing(x, y, tx, ty)
        pick = path[min(len(path) - 1, 1)]
        for k in range(len(path) - 1, 0, -max(1, len(path) // 12)):
            if line_clear(mask, x, y, path[k][0], path[k][1], g.x0, g.y0, g.cell_m):
                pick = path[k]
                break
        return bearing(x, y, float(g.xs[pick[1]]), float(g.ys[pick[0]]))

    def _voronoi_goal(self, t: float, x: float, y: float, psi: float, only_needed: bool = False) -> float:
        g = self.grid
        if t >= self.next_plan_t or self.waypoint is None:
            self.next_plan_t = t + self.p.replan_period_s
            me = self.p.me
            ids = [me] + [j for j, (tt, _) in sorted(self.nbrs.items()) if t - tt < NEIGHBOUR_TIMEOUT_S and j != me]
            pts = [(x, y)] + [(float(self.nbrs[j][1][0]), float(self.nbrs[j][1][1])) for j in ids[1:]]
            sources = [g.cell_of(px, py) for px, py in pts]
            label, dist, pred = self.graph.voronoi(sources)
            own = label == 0
            eta = density(self.q, self.p.eta_k)
            if only_needed:
                need = self.needs()
                own = own & need if (own & need).any() else need
                if not own.any():
                    own = label == 0
            if self.p.planner == "centroid" and not only_needed:
                goal = centroid_goal(own, eta, g.xs, g.ys)
            else:
                # ties (all unobserved cells share eta) go to the cheapest to reach for a fixed wing: geodesic
                # distance plus the turn, R |heading change|
                brg = np.arctan2(g.xs[None, :] - x, g.ys[:, None] - y)
                turn = np.abs(wrap_pi(brg - psi))
                goal = max_uncertainty_goal(own, eta, dist + self.p.turn_radius_m * turn)
            if goal is None:
                self.waypoint = (x + 100 * np.sin(psi), y + 100 * np.cos(psi))
                return bearing(x, y, *self.waypoint)
            self.goal = goal
            path = self.graph.path_to(pred, *goal) if label[goal] == 0 else []
            tx, ty = float(g.xs[goal[1]]), float(g.ys[goal[0]])
            if path:
                yaw = self._follow_path(x, y, path, tx, ty)
                self.waypoint = (x + 200 * np.sin(yaw), y + 200 * np.cos(yaw))
                if line_clear(g.free, x, y, goal[0], goal[1], g.x0, g.y0, g.cell_m):
                    self.waypoint = (tx, ty)
            else:
                self.waypoint = (tx, ty)
        return bearing(x, y, *self.waypoint)
