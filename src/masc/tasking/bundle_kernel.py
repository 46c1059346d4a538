"""The bundle-add loop of :mod:`masc.tasking.bundle` compiled with numba, for the two built-in scores.

Long bundles (depth M) make the vectorised bundle phase pay ~100 small array operations per added task; here
the same greedy loop (CBBA_BundleAdd.m / CBBA_ComputeBids.m, steps 1-4 of :mod:`masc.tasking.bundle`) runs
as scalar code: every slot of the path for every compatible task not in it, with exactly the expressions
of :class:`~masc.tasking.scoring.MitScore` and :class:`~masc.tasking.scoring.PathFuelScore` in the same
order (``arrival = (t_prev + d_prev) + |q_prev - q_j| / v``, ``maxStart = min(e_j, (t_next - d_j) -
|q_j - q_next| / v)``, ``reward = c_j exp(-lambda_j (minStart - s_j))``), the same strict ``>`` scans and
tie-breaks, so the bundle, path, times, scores and bids are the same bits (``tests/tasking`` compares it
with the vectorised loop on random instances). After an insertion it re-scores only the two slots the
insertion created, and scans every slot only for a task whose best slot was the split one and got worse
(the argument of :mod:`masc.tasking.bundle`); the score (and its ``exp``) is computed only where the
window is feasible.

Other score functions always use the vectorised loop. numba is optional (see
:mod:`masc.tasking.consensus_kernel`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from masc.tasking.consensus_kernel import _import_numba
from masc.tasking.problem import Problem

_KERNEL: Callable[..., Any] | None = None
_TRIED = False


def available() -> bool:
    """True when numba imports (the kernel is compiled on first use and cached)."""
    global _TRIED, _KERNEL
    if not _TRIED:
        _TRIED = True
        try:
            _KERNEL = _build()
        except Exception:  # noqa: BLE001 -- not installed, or an import that fails: the numpy path is the same
            _KERNEL = None
    return _KERNEL is not None


def _build() -> Callable[..., Any]:
    numba = _import_numba()

    @numba.njit(cache=True, nogil=True, inline="always")  # type: ignore[misc]
    def slot_score(  # noqa: PLR0913
        j: int,
        s: int,
        n_path: int,
        path: Any,
        times: Any,
        start: Any,
        end: Any,
        duration: Any,
        value: Any,
        lam: Any,
        dist_at: Any,
        dist_tt: Any,
        v: float,
        avail: float,
        fuel: float,
        path_fuel: bool,
    ) -> tuple[float, float]:
        """(score, minStart) of task j in slot s; score -inf where minStart > maxStart."""
        prev = path[s - 1] if s > 0 else -1
        nxt = path[s] if s < n_path else -1
        if prev < 0:
            arrival = avail + dist_at[j] / v
        else:
            arrival = times[s - 1] + duration[prev] + dist_tt[prev, j] / v
        min_start = max(start[j], arrival)
        if nxt < 0:
            max_start = end[j]
        else:
            max_start = min(end[j], times[s] - duration[j] - dist_tt[nxt, j] / v)
        if not min_start <= max_start:
            return -np.inf, min_start
        reward = value[j] * np.exp(-lam[j] * (min_start - start[j]))
        if path_fuel:
            d_in = dist_at[j] if prev < 0 else dist_tt[prev, j]
            if nxt < 0:
                detour = d_in
            else:
                d_pn = dist_at[nxt] if prev < 0 else dist_tt[prev, nxt]
                detour = d_in + dist_tt[nxt, j] - d_pn
            return reward - fuel * detour, min_start
        return reward - fuel * dist_at[j], min_start

    @numba.njit(cache=True, nogil=True)  # type: ignore[misc]
    def bundle_add(  # noqa: PLR0912, PLR0913, PLR0915 -- the loop of CBBA_BundleAdd.m in one piece
        agent: int,
        max_depth: int,
        path: Any,
        times: Any,
        scores: Any,
        bundle: Any,
        bundle_bids: Any,
        n_path: int,
        winners: Any,
        winner_bids: Any,
        compat: Any,
        start: Any,
        end: Any,
        duration: Any,
        value: Any,
        lam: Any,
        dist_at: Any,
        dist_tt: Any,
        v: float,
        avail: float,
        fuel: float,
        path_fuel: bool,
        bid_warping: bool,
        eps: float,
        bids: Any,
        slot: Any,
        tstart: Any,
        bids_valid: bool,
    ) -> tuple[int, bool]:
        m = start.shape[0]
        in_path = np.zeros(m, dtype=np.bool_)
        for q in range(n_path):
            in_path[path[q]] = True
        new_bid = False
        n_bundle = n_path
        if m == 0 or n_bundle >= max_depth:
            return n_path, new_bid
        if not bids_valid:
            bids[:] = 0.0
            slot[:] = -1
            tstart[:] = -1.0
        # step 1: best slot of every candidate (strict > from 0: the earliest of equal scores); slots in the
        # outer loop so that the distance rows are read in order (dist_tt is symmetric bit for bit)
        for s in range(0 if bids_valid else n_path + 1):  # bids of an unchanged path are passed in
            for j in range(m):
                if not compat[j] or in_path[j]:
                    continue
                sc, mn = slot_score(
                    j, s, n_path, path, times, start, end, duration, value, lam, dist_at, dist_tt, v, avail, fuel,
                    path_fuel,
                )  # fmt: skip
                if sc > bids[j]:
                    bids[j] = sc
                    slot[j] = s
                    tstart[j] = mn
        while n_bundle < max_depth:
            # steps 2-4: warping, availability, largest bid, ties to the earliest start then the lowest index
            cap = bundle_bids[n_bundle - 1] if bid_warping and n_bundle > 0 else np.inf
            top = -1
            top_value = 0.0
            for j in range(m):
                b = min(bids[j], cap) if bid_warping and n_bundle > 0 else bids[j]
                diff = b - winner_bids[j]
                if diff > eps or (abs(diff) <= eps and agent < winners[j]):
                    if top < 0 or b > top_value:
                        top, top_value = j, b
                    elif b == top_value and start[j] < start[top]:
                        top = j
            if top < 0 or not top_value > 0.0:
                break
            new_bid = True
            winners[top] = agent
            winner_bids[top] = top_value
            s = slot[top]
            for q in range(n_path, s, -1):
                path[q] = path[q - 1]
                times[q] = times[q - 1]
                scores[q] = scores[q - 1]
            path[s] = top
            times[s] = tstart[top]
            scores[s] = bids[top]
            in_path[top] = True
            bids[top] = 0.0
            slot[top] = -1
            tstart[top] = -1.0
            n_path += 1
            bundle[n_bundle] = top
            bundle_bids[n_bundle] = top_value
            n_bundle += 1
            if n_bundle >= max_depth:
                return n_path, new_bid  # full: the bids are not updated (the caller drops them)
            # incremental step 1 (as masc.tasking.bundle._BidCache.inserted): slot s became slots s and s + 1
            for j in range(m):
                if not compat[j] or in_path[j]:
                    continue
                va, ta = slot_score(
                    j, s, n_path, path, times, start, end, duration, value, lam, dist_at, dist_tt, v, avail, fuel,
                    path_fuel,
                )  # fmt: skip
                vb, tb = slot_score(
                    j, s + 1, n_path, path, times, start, end, duration, value, lam, dist_at, dist_tt, v, avail,
                    fuel, path_fuel,
                )  # fmt: skip
                take_b = vb > va
                v_new = vb if take_b else va
                old = slot[j]
                win = v_new >= bids[j] if old >= s else v_new > bids[j]
                if win:
                    bids[j] = v_new
                    slot[j] = s + 1 if take_b else s
                    tstart[j] = tb if take_b else ta
                elif old == s:  # both halves of its best slot got worse: scan every slot
                    bids[j] = 0.0
                    slot[j] = -1
                    tstart[j] = -1.0
                    for q in range(n_path + 1):
                        sc, mn = slot_score(
                            j, q, n_path, path, times, start, end, duration, value, lam, dist_at, dist_tt, v,
                            avail, fuel, path_fuel,
                        )  # fmt: skip
                        if sc > bids[j]:
                            bids[j] = sc
                            slot[j] = q
                            tstart[j] = mn
                elif old > s:
                    slot[j] = old + 1
        return n_path, new_bid

    return bundle_add  # type: ignore[no-any-return]


def bundle_add(
    prob: Problem,
    path_fuel: bool,
    agent: int,
    row: int,
    plan: Any,
    winners: np.ndarray,
    winner_bids: np.ndarray,
    bid_warping: bool,
    eps: float,
) -> bool:
    """:func:`masc.tasking.bundle.bundle_add` for the built-in scores; call :func:`available` first."""
    assert _KERNEL is not None
    cap = min(prob.max_depth, prob.n_tasks) + 1
    n_path = len(plan.path)
    path = np.zeros(cap, dtype=np.int64)
    times = np.zeros(cap)
    scores = np.zeros(cap)
    bundle = np.zeros(cap, dtype=np.int64)
    bundle_bids = np.zeros(cap)
    path[:n_path] = plan.path
    times[:n_path] = plan.times
    scores[:n_path] = plan.scores
    bundle[:n_path] = plan.bundle
    bundle_bids[:n_path] = plan.bundle_bids
    # best slots of the plan's current path from the previous call, kept while the path is unchanged (a
    # release or any edit drops them, see AgentPlan)
    kept = plan._kernel_bids
    valid = kept is not None and kept[0].shape[0] == prob.n_tasks
    if kept is None or not valid:
        kept = (np.zeros(prob.n_tasks), np.full(prob.n_tasks, -1, dtype=np.int64), np.full(prob.n_tasks, -1.0))
    n_new, new_bid = _KERNEL(
        int(agent),
        int(prob.max_depth),
        path,
        times,
        scores,
        bundle,
        bundle_bids,
        n_path,
        winners,
        winner_bids,
        prob.compat[row],
        prob.start,
        prob.end.astype(float),
        prob.duration,
        prob.value,
        prob.lam,
        prob.dist_at[row],
        prob.dist_tt,
        float(prob.nom_vel[row]),
        float(prob.avail[row]),
        float(prob.fuel[row]),
        bool(path_fuel),
        bool(bid_warping),
        float(eps),
        kept[0],
        kept[1],
        kept[2],
        bool(valid),
    )
    if n_new != n_path:
        plan.path = path[:n_new].tolist()
        plan.times = times[:n_new].tolist()
        plan.scores = scores[:n_new].tolist()
        plan.bundle = bundle[:n_new].tolist()
        plan.bundle_bids = bundle_bids[:n_new].tolist()
        plan.invalidate()
    plan._kernel_bids = kept if n_new < min(prob.max_depth, prob.n_tasks) else None
    return bool(new_bid)
