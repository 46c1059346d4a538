"""The team's pass plan: which UAV flies which lane segment, in which order, to find every target soonest.

Each UAV computes the plan itself, from what it knows: the a-priori lane segments (``planner.make_segments``),
the poses its teammates broadcast, and its own fused map (which segments are still fresh). Every UAV runs the
same deterministic search on the same inputs, so on a connected team they agree without a leader; where their
inputs differ (a teammate out of range) the pass claims of the auction (``agent``) settle the overlap.

Model. UAV u flies a sequence of passes s_1, s_2, ... A pass over segment s in direction d (north +1, south -1)
starts at its entry pose e(s, d) (``LEAD_IN_M`` before the segment's end, aligned with it) and ends at the exit
pose x(s, d) at the other end; it lasts tau_s = (L_s + LEAD_IN_M) / v. Between passes the UAV flies the
shortest Dubins path (turn radius R, planned with ``PLAN_RADIUS_FACTOR`` R):

    a_1 = D(p_u, e(s_1, d_1)) / v,        b_j = a_j + tau_{s_j},
    a_{j+1} = b_j + D(x(s_j, d_j), e(s_{j+1}, d_{j+1})) / v,

with the directions d_j chosen by dynamic programming (two states per pass) to end each pass soonest. Pass j
resolves its n_j unresolved cells at a uniform rate over [a_j, b_j], so the resolved fraction of the area is

    F(t) = sum_j n_j clip((t - a_j) / (b_j - a_j), 0, 1) / sum_j n_j.

With k targets placed independently and uniformly over the free cells (the prior p0 = k / free cells), the
chance that all are found by t is F(t)^k, and the expected time to find all of them is

    J = E[T_all] = integral_0^inf (1 - F(t)^k) dt,

the objective the plan minimises. J weighs what the median figure weighs: a plan that leaves a few lanes to
one slow UAV is worse than one that resolves most of the area early, even at the same makespan.

Search. A deterministic local search from the better of two starts (contiguous blocks of lanes in west-to-east
order; a greedy list schedule where the UAV free soonest takes the pass it reaches soonest) with moves
``relocate`` (a pass to another place in any sequence) and ``swap`` (two passes), first improvement accepted,
until no move improves J by more than ``1e-6`` s or ``max_rounds`` rounds pass (only while segments x UAVs
<= ``MAX_SEARCHED``: a larger team flies the better start). Turning to the adjacent lane
costs a fixed-wing UAV a bulb turn (lane spacing w < 2R: about 53 s here) against a half circle to the lane
after it (w >= R: about 34 s), so the search finds interleaved orders (0, 2, 4, ... with a teammate on
1, 3, 5, ...) without being told.

Symbols -> names: D ``dubins_length``, tau ``pass_s``, (a, b) ``starts, ends``, n_j ``weight``, k ``targets``,
J ``expected_time_all``.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from masc.search.planner import Segment
from masc.vehicles.dubins import dubins_length

LEAD_IN_M = 25.0  # straight flight before a pass starts, m
PLAN_RADIUS_FACTOR = 1.08  # Dubins approaches are planned with a turn radius 8 % above the smallest
TIME_STEP_S = 2.0
MAX_SEARCHED = 200  # segments x UAVs up to which the local search runs (larger teams take the better start)
BULB_FACTOR = 2.5  # realised / planned time of a U-turn onto a line nearer than 2 R  # resolution of the integral J, s


@dataclass(frozen=True, eq=False)
class PassTable:
    """Dubins times between every pass: index ``2 s + h`` is segment s flown north (h = 0) or south (h = 1).

    ``entry`` (2S, 3) poses (x, y, yaw) ``LEAD_IN_M`` before each pass; ``exit`` (2S, 3) poses at its end;
    ``turn_s`` (2S, 2S) time from the exit of one pass to the entry of another; ``pass_s`` (S,) duration of
    each pass including its lead-in.
    """

    entry: np.ndarray
    exit: np.ndarray
    turn_s: np.ndarray
    pass_s: np.ndarray
    radius_m: float
    speed_m_s: float

    def start_s(self, pose: tuple[float, float, float]) -> np.ndarray:
        """(2S,) time from ``pose`` (x, y, yaw) to the entry of every pass."""
        e = self.entry
        return dubins_length(pose[0], pose[1], pose[2], e[:, 0], e[:, 1], e[:, 2], self.radius_m) / self.speed_m_s


def pass_table(segments: list[Segment], turn_radius_m: float, speed_m_s: float) -> PassTable:
    """The table of a segment set (see :class:`PassTable`); planned with ``PLAN_RADIUS_FACTOR`` R."""
    geometry = tuple((float(s.x), float(s.y_lo), float(s.y_hi)) for s in segments)
    return _pass_table(geometry, float(turn_radius_m), float(speed_m_s))


@lru_cache(maxsize=16)
def _pass_table(geometry: tuple[tuple[float, float, float], ...], turn_radius_m: float, speed_m_s: float) -> PassTable:
    # one object per geometry, so that plans of teammates with the same inputs hit the same cache entry
    r = turn_radius_m * PLAN_RADIUS_FACTOR
    entry, exit_ = [], []
    for x, y_lo, y_hi in geometry:
        entry += [(x, y_lo - LEAD_IN_M, 0.0), (x, y_hi + LEAD_IN_M, np.pi)]
        exit_ += [(x, y_hi, 0.0), (x, y_lo, np.pi)]
    en, ex = np.array(entry).reshape(-1, 3), np.array(exit_).reshape(-1, 3)
    turn = dubins_length(
        ex[:, None, 0], ex[:, None, 1], ex[:, None, 2], en[None, :, 0], en[None, :, 1], en[None, :, 2], r
    )
    # a U-turn onto a line nearer than 2 R is a bulb (a three-arc Dubins word) that pure pursuit flies far
    # slower than planned (120 s measured against 48 s planned in the square): it is priced at BULB_FACTOR
    bulb = (np.abs(ex[:, None, 0] - en[None, :, 0]) < 2 * r) & (np.cos(ex[:, None, 2] - en[None, :, 2]) < 0)
    turn = np.where(bulb, BULB_FACTOR * turn, turn)
    pass_s = np.array([(y_hi - y_lo + LEAD_IN_M) / speed_m_s for _, y_lo, y_hi in geometry])
    return PassTable(en, ex, np.asarray(turn) / speed_m_s, pass_s, r, speed_m_s)


def schedule(seq: tuple[int, ...], start_s: np.ndarray, table: PassTable) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Start and end times (s) of the passes of one sequence and their directions (0 north, 1 south).

    Dynamic programming over the two directions of every pass: the soonest end of pass j in direction h is
    ``min_h' end(j-1, h') + turn(h' -> h) + tau``.
    """
    m = len(seq)
    if m == 0:
        return np.zeros(0), np.zeros(0), []
    tau = table.pass_s
    best = np.array([start_s[2 * seq[0]], start_s[2 * seq[0] + 1]]) + tau[seq[0]]
    back = np.zeros((m, 2), dtype=np.int64)
    for j in range(1, m):
        a, b = seq[j - 1], seq[j]
        cand = best[:, None] + table.turn_s[2 * a : 2 * a + 2, 2 * b : 2 * b + 2]  # (prev h', this h)
        back[j] = np.argmin(cand, axis=0)
        best = cand[back[j], [0, 1]] + tau[b]
    h = int(np.argmin(best))
    dirs = [0] * m
    ends = np.zeros(m)
    ends[-1] = best[h]
    for j in range(m - 1, -1, -1):
        dirs[j] = h
        if j:
            h = int(back[j, h])
    # recompute the ends along the chosen directions (the DP kept only the last one)
    t = float(start_s[2 * seq[0] + dirs[0]]) + tau[seq[0]]
    ends[0] = t
    for j in range(1, m):
        a, b = seq[j - 1], seq[j]
        t += float(table.turn_s[2 * a + dirs[j - 1], 2 * b + dirs[j]]) + tau[b]
        ends[j] = t
    starts = ends - tau[list(seq)]
    return starts, ends, dirs


def expected_time_all(starts: np.ndarray, ends: np.ndarray, weight: np.ndarray, targets: int) -> float:
    """J = integral of 1 - F(t)^k (s), F the resolved fraction of the passes (see the module docstring)."""
    total = float(weight.sum())
    if total <= 0:
        return 0.0
    t_end = float(ends.max())
    grid = np.arange(0.0, t_end + TIME_STEP_S, TIME_STEP_S)
    frac = np.clip((grid[None, :] - starts[:, None]) / np.maximum(ends - starts, 1e-9)[:, None], 0.0, 1.0)
    f = (weight[:, None] * frac).sum(axis=0) / total
    return float(np.sum(1.0 - f**targets) * TIME_STEP_S)


@dataclass
class _Evaluator:
    table: PassTable
    start_s: list[np.ndarray]
    weight: np.ndarray
    targets: int

    def cost(self, plan: list[tuple[int, ...]]) -> float:
        st, en, w = [], [], []
        for u, seq in enumerate(plan):
            a, b, _ = schedule(seq, self.start_s[u], self.table)
            st.append(a)
            en.append(b)
            w.append(self.weight[list(seq)])
        if not any(len(s) for s in plan):
            return 0.0
        return expected_time_all(np.concatenate(st), np.concatenate(en), np.concatenate(w), self.targets)


def _greedy(ev: _Evaluator, segs: list[int], n: int) -> list[tuple[int, ...]]:
    """List schedule: the UAV free soonest takes the pass it can end soonest."""
    plan: list[list[int]] = [[] for _ in range(n)]
    free_t = np.zeros(n)
    last: list[int | None] = [None] * n  # the last pass index (2 s + h) of each UAV
    left = list(segs)
    while left:
        u = int(np.argmin(free_t))
        idx = np.array([2 * s + h for s in left for h in (0, 1)])
        reach = ev.start_s[u][idx] if last[u] is None else ev.table.turn_s[last[u], idx]
        k = int(np.argmin(reach))
        s, h = left[k // 2], k % 2
        plan[u].append(s)
        free_t[u] += float(reach[k]) + ev.table.pass_s[s]
        last[u] = 2 * s + h
        left.remove(s)
    return [tuple(p) for p in plan]


def _blocks(segs: list[int], n: int) -> list[tuple[int, ...]]:
    return [tuple(int(s) for s in b) for b in np.array_split(np.asarray(segs, dtype=np.int64), n)]


def _moves(plan: list[tuple[int, ...]]) -> Iterator[list[tuple[int, ...]]]:
    """Every neighbour plan, in a fixed order: all relocations (segment i of UAV u to place j of UAV w), then
    all swaps between two UAVs."""
    n = len(plan)
    for u in range(n):
        for i in range(len(plan[u])):
            for w in range(n):
                for j in range(len(plan[w]) + (0 if w == u else 1)):
                    if w == u and j == i:
                        continue
                    cand = [list(p) for p in plan]
                    cand[w].insert(j, cand[u].pop(i))
                    yield [tuple(p) for p in cand]
    for u in range(n):
        for i in range(len(plan[u])):
            for w in range(u + 1, n):
                for j in range(len(plan[w])):
                    cand = [list(p) for p in plan]
                    cand[u][i], cand[w][j] = cand[w][j], cand[u][i]
                    yield [tuple(p) for p in cand]


def improve(ev: _Evaluator, plan: list[tuple[int, ...]], max_rounds: int = 60) -> tuple[list[tuple[int, ...]], float]:
    """First-improvement local search over relocate and swap moves (deterministic)."""
    best = ev.cost(plan)
    for _ in range(max_rounds):
        for cand in _moves(plan):
            c = ev.cost(cand)
            if c < best - 1e-6:
                plan, best = cand, c
                break
        else:
            break
    return plan, best


def team_plan(
    table: PassTable,
    poses: tuple[tuple[float, float, float], ...],
    segs: tuple[int, ...],
    weight: tuple[float, ...],
    targets: int,
) -> tuple[tuple[int, ...], ...]:
    """Sequences of segment indices, one per pose (UAV), minimising J (see the module docstring).

    ``segs`` the fresh segments to plan, ``weight`` their unresolved cells (same order); ``poses`` the UAVs'
    (x, y, yaw), in id order. Deterministic: the same inputs give the same plan on every UAV.
    """
    return _team_plan_cached(table, poses, segs, weight, targets)


@lru_cache(maxsize=64)
def _team_plan_cached(
    table: PassTable,
    poses: tuple[tuple[float, float, float], ...],
    segs: tuple[int, ...],
    weight: tuple[float, ...],
    targets: int,
) -> tuple[tuple[int, ...], ...]:
    # a pure function of its inputs: teammates in one process that hold the same inputs share the result
    n = len(poses)
    w = np.zeros(table.pass_s.size)
    w[list(segs)] = weight
    ev = _Evaluator(table, [table.start_s(p) for p in poses], w, max(1, int(targets)))
    starts = [_blocks(list(segs), n), _greedy(ev, list(segs), n)]
    if len(segs) * n > MAX_SEARCHED:
        # a large team: the local search would cost O((S n)^2) evaluations per round; the better start it is
        plans = [(p, ev.cost(p)) for p in starts]
    else:
        plans = [improve(ev, p) for p in starts]
    best = min(plans, key=lambda pc: pc[1])[0]
    return tuple(best)


def lawnmower_plan(n_segments: int, n: int) -> list[tuple[int, ...]]:
    """The boustrophedon baseline: UAV i flies the i-th contiguous block of segments in lane order."""
    return _blocks(list(range(n_segments)), n)


def own_passes(
    segments: list[Segment],
    first_pose: dict[int, tuple[float, float, float]],
    me: int,
    n: int,
    lawnmower: bool,
    turn_radius_m: float,
    speed_m_s: float,
    targets: int,
) -> list[tuple[int, int]]:
    """UAV ``me``'s planned passes (segment, direction 0 north / 1 south), from the poses ``first_pose`` it
    heard (uav id -> (x, y, yaw)); the team plan over every segment, or the lawnmower's block."""
    ids = sorted(first_pose)
    poses = tuple(first_pose[j] for j in ids)
    table = pass_table(segments, turn_radius_m, speed_m_s)
    if lawnmower:
        blocks = lawnmower_plan(len(segments), n)
        seq = blocks[me] if me < len(blocks) else ()
    else:
        weight = tuple(float(s.cells.size) for s in segments)
        seq = team_plan(table, poses, tuple(range(len(segments))), weight, targets)[ids.index(me)]
    _, _, dirs = schedule(tuple(seq), table.start_s(poses[ids.index(me)]), table)
    return list(zip(seq, dirs, strict=True))
