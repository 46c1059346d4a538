"""The search agent: one UAV's node, ``act(t, own, sensed, inbox) -> (command, outbox)``.

Every control step, in the seed's order (Part IV, "Algorithm Procedure"):

1. read the inbox: neighbours' states, claims, and their map information (records / maps);
2. fuse it into the own map (``fusion``), age the map for moving targets (``belief.relax``);
3. add the own camera look (``belief.observation_delta``) and latch new declarations (P >= p_declare);
4. plan: the sweep lane auction, or the seed's Voronoi centroid / max-uncertainty goal (``planner``,
   ``voronoi``);
5. command (airspeed, altitude, yaw) to the guidance model, which enforces turn-rate, bank and airspeed limits;
6. collision avoidance inside the safety radius; broadcast state, claims and map information.

The agent holds its map, its record store and what it heard; it never sees the world.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.search import belief
from masc.search.fusion import RecordStore, metropolis_weights
from masc.search.grid import SearchGrid
from masc.search.planner import (
    Segment,
    along_track,
    avoid,
    bearing,
    dubins_length,
    dubins_points,
    line_follow_yaw,
    pursue,
)
from masc.search.voronoi import GeodesicGraph, centroid_goal, density, line_clear, max_uncertainty_goal
from masc.search.world import Look

CLAIM_TIMEOUT_S = 30.0
NEIGHBOUR_TIMEOUT_S = 10.0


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
    safety_radius_m: float
    planner: str
    fusion: str
    eta_k: float
    replan_period_s: float
    dt_s: float
    spread: float = 0.0
    decay: float = 0.0
    delay_steps: int = 0


@dataclass
class Claim:
    seg: int
    t: float
    entered: bool
    asof: float


@dataclass
class SearchAgent:
    """One UAV's search node. ``grid``, ``graph`` and ``segments`` are the shared a-priori map of the area."""

    p: AgentParams
    grid: SearchGrid
    graph: GeodesicGraph
    segments: list[Segment]
    q: np.ndarray = field(init=False)
    step: int = 0
    declarations: list[tuple[float, int, int]] = field(default_factory=list)
    new_declarations: list[tuple[int, int]] = field(default_factory=list)

    def __post_init__(self) -> None:
        g = self.grid
        self.q = np.full(g.free.shape, self.p.q0)
        self.latched = np.zeros(g.free.shape, dtype=bool)
        self.store = RecordStore(self.p.n, self.p.me, wait_steps=2 + 2 * self.p.delay_steps,
                                 resend_steps=6 + 2 * self.p.delay_steps)
        self.own_l = np.zeros(g.free.shape)
        self.latest_l: dict[int, np.ndarray] = {}
        self.nbrs: dict[int, tuple[float, np.ndarray]] = {}
        self.claims: dict[int, Claim] = {}
        self.seg: Segment | None = None
        self.direction = 1
        self.entered = False
        self.path: np.ndarray | None = None
        self.path_idx = 0
        self.goal: tuple[int, int] | None = None
        self.waypoint: tuple[float, float] | None = None
        self.next_plan_t = 0.0
        self.next_check_t = 0.0
        self.degree = 0
        self.avoiding = 0
        self.pos_l, self.neg_l = belief.look_increments(self.p.pd, self.p.pf)
        self.q_declare = float(belief.logit(self.p.p_declare))
        self.q_clear = float(belief.logit(self.p.p_clear))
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
        for msg in inbox:
            pl = msg.payload
            j = int(pl["id"])
            self.nbrs[j] = (t, np.asarray(pl["state"], dtype=float))
            for u, c in pl["claims"].items():
                if u == self.p.me:
                    continue
                old = self.claims.get(u)
                if old is None or c.asof > old.asof:
                    self.claims[u] = c
            if self.p.fusion == "increments":
                self.store.heard(j, pl["have"], self.step)
                for rec in pl["records"]:
                    if self.store.add(rec, self.step):
                        self._apply(rec.window, rec.seen, rec.detected, self.q)
            elif self.p.fusion == "full_map":
                self.latest_l[j] = pl["map"]
            else:
                maps.append((pl["map"], int(pl["deg"])))
        self.degree = len({int(m.payload["id"]) for m in inbox})
        if self.p.fusion == "consensus" and maps:
            w_ii, w = metropolis_weights(self.degree, [d for _, d in maps])
            fused = w_ii * self.q
            for (m, _), wij in zip(maps, w, strict=True):
                fused = fused + wij * m
            self.q = fused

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

    # ------------------------------------------------------------------ act
    def act(self, t: float, own: np.ndarray, sensed: Look | None, inbox: list[Message]) -> tuple[Any, list[Message]]:
        """One control step; ``own`` is the guidance state (x, y, h, v, psi, phi, gamma)."""
        self._read_inbox(t, inbox)
        if self.p.spread > 0 or self.p.decay > 0:
            if self.p.fusion == "full_map":
                self.own_l *= 1.0 - self.p.decay
            else:
                self.q = belief.relax(self.q, self.p.q0, self.grid.free, self.p.spread, self.p.decay)
        if sensed is not None:
            self._own_look(sensed)
        if self.p.fusion == "full_map":
            self.q = self.p.q0 + self.own_l
            for m in self.latest_l.values():
                self.q = self.q + m
        belief.clip_q(self.q)
        newly = (self.q >= self.q_declare) & ~self.latched & self.grid.free
        self.new_declarations = []
        if newly.any():
            rr, cc = np.nonzero(newly)
            self.latched |= newly
            for r, c in zip(rr.tolist(), cc.tolist(), strict=True):
                self.declarations.append((t, r, c))
                self.new_declarations.append((r, c))
        if self.p.spread > 0:
            self.latched &= self.q > self.q_clear  # re-arm cells a moving target has left

        x, y, psi = float(own[0]), float(own[1]), float(own[4])
        if self.p.planner == "sweep":
            yaw = self._sweep(t, x, y, psi)
        else:
            yaw = self._voronoi_goal(t, x, y, psi)
        v = float(own[3])
        # collision avoidance: yield to every neighbour of lower id whose track comes too close
        lag = self.p.dt_s
        for j, (tt, sj) in self.nbrs.items():
            if j >= self.p.me or t - tt > 2.0:
                continue
            age = t - tt + lag
            ox, oy = sj[0] + sj[3] * np.sin(sj[4]) * age, sj[1] + sj[3] * np.cos(sj[4]) * age
            other = [(float(ox), float(oy), float(sj[3] * np.sin(sj[4])), float(sj[3] * np.cos(sj[4])))]
            if avoid(x, y, v * np.sin(psi), v * np.cos(psi), other, self.p.safety_radius_m):
                yaw = bearing(float(ox), float(oy), x, y)
                self.avoiding += 1
                break
        command = np.array([self.p.airspeed_m_s, self.p.altitude_m, yaw])
        self.step += 1
        return command, [self._message(t, own)]

    # ------------------------------------------------------------------ messages
    def _message(self, t: float, own: np.ndarray) -> Message:
        me = self.p.me
        seg = self.seg.index if self.seg is not None else -1
        mine = self.claims.get(me)
        if mine is None or mine.seg != seg or mine.entered != self.entered:
            mine = Claim(seg, t, self.entered, t)
        else:
            mine = Claim(mine.seg, mine.t, mine.entered, t)
        self.claims[me] = mine
        active = {u: c for u, c in self.claims.items() if t - c.asof <= CLAIM_TIMEOUT_S}
        payload: dict[str, Any] = {"id": me, "state": own[[0, 1, 2, 3, 4]].astype(np.float32), "deg": self.degree,
                                   "claims": active}
        size = 1 + 20 + 1 + 11 * len(active)
        if self.p.fusion == "increments":
            recs = self.store.outgoing(self.step)
            payload["have"] = self.store.prefix.copy()
            payload["records"] = recs
            size += 4 * self.p.n + sum(r.size_bytes() for r in recs)
        elif self.p.fusion == "full_map":
            payload["map"] = self.own_l.astype(np.float32)
            size += int(payload["map"].nbytes)
        else:
            payload["map"] = self.q.astype(np.float32)
            size += int(payload["map"].nbytes)
        return Message(sender=me, payload=payload, t_sent=t, size_bytes=size)

    # ------------------------------------------------------------------ planning
    def needs(self) -> np.ndarray:
        """(ny, nx) bool: free cells neither declared nor cleared in the own map."""
        declared, cleared = belief.resolved(self.q, self.p.q0, self.p.p_declare, self.p.p_clear, self.neg_l)
        return self.grid.free & ~declared & ~cleared

    def _seg_unresolved(self) -> np.ndarray:
        if not self.segments:
            return np.zeros(0)
        flat = self.needs().ravel().astype(np.int64)
        return np.add.reduceat(flat[self._seg_cells], self._seg_starts)

    def _taken(self, t: float) -> dict[int, Claim]:
        return {c.seg: c for u, c in self.claims.items()
                if u != self.p.me and c.seg >= 0 and t - c.asof <= CLAIM_TIMEOUT_S}

    def _choose(self, t: float, x: float, y: float, psi: float) -> None:
        unresolved = self._seg_unresolved()
        taken = self._taken(t)
        v = self.p.airspeed_m_s
        best, best_score = None, 0.0
        # the sweep front: the first n open segments in lane order (west to east), so no holes are left behind
        open_ = [seg for seg in self.segments if unresolved[seg.index] > 0 and seg.index not in taken]
        fresh = [seg for seg in open_ if unresolved[seg.index] >= 0.5 * seg.cells.size]
        partial = [seg for seg in open_ if unresolved[seg.index] < 0.5 * seg.cells.size]
        for seg in fresh[: max(1, self.p.n)] or partial:
            u = float(unresolved[seg.index]) / seg.cells.size
            for d in (1, -1):
                ex, ey, eyaw = seg.entry(d)
                t_go = dubins_length(x, y, psi, ex, ey, eyaw, self.p.turn_radius_m) / v
                score = u / (t_go + seg.length_m / v)
                if score > best_score:
                    best, best_score = (seg, d), score
        if best is None:
            self.seg = None
            return
        self.seg, self.direction = best
        self.entered = False
        self.path = None
        self.claims[self.p.me] = Claim(self.seg.index, t, False, t)

    def _lost_claim(self, t: float) -> bool:
        if self.seg is None:
            return False
        mine = self.claims.get(self.p.me)
        other = self._taken(t).get(self.seg.index)
        if other is None or mine is None:
            return False
        me_key = (not mine.entered, mine.t, self.p.me)
        owner = next(u for u, c in self.claims.items() if c is other)
        return (not other.entered, other.t, owner) < me_key

    def _sweep(self, t: float, x: float, y: float, psi: float) -> float:
        if self.seg is not None:
            s = along_track(x, y, self.seg, self.direction)
            if s >= self.seg.length_m or self._lost_claim(t):
                self.seg = None
            elif t >= self.next_check_t:
                self.next_check_t = t + 4.0
                if self._seg_unresolved()[self.seg.index] == 0:
                    self.seg = None
        if self.seg is None:
            self._choose(t, x, y, psi)
        if self.seg is None:
            return self._voronoi_goal(t, x, y, psi, only_needed=True)
        seg, d = self.seg, self.direction
        ex, ey, eyaw = seg.entry(d)
        s = along_track(x, y, seg, d)
        e = abs(x - seg.x)
        if not self.entered and (s >= -5.0 and e < 20.0 or s >= 0 and self.path is None):
            self.entered = True
        if self.entered:
            return line_follow_yaw(x, y, seg.x, ey, eyaw)
        r = self.p.turn_radius_m * 1.15
        if self.path is not None and self.path_idx < len(self.path) - 2:
            dev = float(np.hypot(*(self.path[self.path_idx] - (x, y))))
            if dev > 60.0:
                self.path = None
        if self.path is None:
            # a Dubins approach to a point 80 m before the entry, aligned with the lane
            self.path = dubins_points(x, y, psi, ex, ey - 80.0 * d, eyaw, r)
            self.path_idx = 0
        if self.path_idx >= len(self.path) - 2:
            return line_follow_yaw(x, y, seg.x, ey, eyaw)
        if not self._nofly_clear(x, y, float(self.path[-1, 0]), float(self.path[-1, 1])):
            return self._path_yaw(x, y, float(self.path[-1, 0]), float(self.path[-1, 1]))
        yaw, self.path_idx = pursue(x, y, self.path, self.path_idx)
        return yaw

    def _nofly_clear(self, x: float, y: float, tx: float, ty: float) -> bool:
        if not self.grid.no_fly.any():
            return True
        n = max(2, int(np.hypot(tx - x, ty - y) / (self.grid.cell_m / 2)) + 1)
        s = np.linspace(0.0, 1.0, n)
        r, c = self.grid.cells_of(np.column_stack([x + (tx - x) * s, y + (ty - y) * s]))
        return not bool(self.grid.no_fly[r, c].any())

    def _path_yaw(self, x: float, y: float, tx: float, ty: float) -> float:
        r0, c0 = self.grid.cell_of(x, y)
        rt, ct = self.grid.cell_of(tx, ty)
        _, _, pred = self.graph.voronoi([(r0, c0)])
        rn, cn = int(self.graph.nearest_free[0, rt, ct]), int(self.graph.nearest_free[1, rt, ct])
        path = self.graph.path_to(pred, rn, cn)
        return self._follow_path(x, y, path, tx, ty)

    def _follow_path(self, x: float, y: float, path: list[tuple[int, int]], tx: float, ty: float) -> float:
        g = self.grid
        if not path:
            return bearing(x, y, tx, ty)
        pick = path[min(len(path) - 1, 1)]
        for k in range(len(path) - 1, 0, -max(1, len(path) // 12)):
            if line_clear(g.free, x, y, path[k][0], path[k][1], g.x0, g.y0, g.cell_m):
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
                goal = max_uncertainty_goal(own, eta, dist)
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
