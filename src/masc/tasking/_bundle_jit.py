"""numba-compiled kernels of :mod:`masc.tasking.bundle_kernel` (imported only by it, after numba imports).

Module-level functions, so that numba's on-disk cache finds them again in a new process (a closure over
another compiled function gets a new cache entry every time).

The helper :func:`slot_score` takes scalars only: a compiled helper that takes arrays pays reference
counting on every array at every call (about 150 ns against 10 ns for the whole evaluation, measured), so
the loops gather the per-task numbers themselves and keep the per-slot ones (previous and next task, ready
time, next start) in small arrays that change only when the path does.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np


@numba.njit(cache=True, nogil=True, inline="always")  # type: ignore[misc]
def slot_score(  # noqa: PLR0913
    t_ready: float,
    d_in: float,
    has_next: bool,
    t_next: float,
    d_out: float,
    d_pn: float,
    s_j: float,
    e_j: float,
    dur_j: float,
    c_j: float,
    lam_j: float,
    d0_j: float,
    v: float,
    fuel: float,
    path_fuel: bool,
) -> tuple[float, float]:
    """(score, minStart) of task j in one slot; score -inf where minStart > maxStart.

    ``t_ready`` is ``a_i`` (first slot) or ``t_prev + d_prev``, ``d_in`` / ``d_out`` the distances from the
    slot's start point to q_j and from q_j to the next task, ``d_pn`` from the start point to the next task,
    ``d0_j`` = |p_i - q_j|: the expressions of :mod:`masc.tasking.scoring` in the same order.
    """
    min_start = max(s_j, t_ready + d_in / v)
    max_start = min(e_j, t_next - dur_j - d_out / v) if has_next else e_j
    if not min_start <= max_start:
        return -np.inf, min_start
    reward = c_j * np.exp(-lam_j * (min_start - s_j))
    if path_fuel:
        detour = d_in + d_out - d_pn if has_next else d_in
        return reward - fuel * detour, min_start
    return reward - fuel * d0_j, min_start


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def slot_context(  # noqa: PLR0913
    n_path: int,
    path: Any,
    times: Any,
    duration: Any,
    dist_at: Any,
    dist_tt: Any,
    avail: float,
    ctx_prev: Any,
    ctx_next: Any,
    ctx_ready: Any,
    ctx_tnext: Any,
    ctx_dpn: Any,
) -> None:
    """Per slot s = 0..n_path: previous task (-1 first), next task (-1 last), ready time, next start, and the
    distance from the slot's start point to the next task."""
    for s in range(n_path + 1):
        prev = path[s - 1] if s > 0 else -1
        nxt = path[s] if s < n_path else -1
        ctx_prev[s] = prev
        ctx_next[s] = nxt
        ctx_ready[s] = avail if prev < 0 else times[s - 1] + duration[prev]
        ctx_tnext[s] = times[s] if nxt >= 0 else 0.0
        if nxt < 0:
            ctx_dpn[s] = 0.0
        else:
            ctx_dpn[s] = dist_at[nxt] if prev < 0 else dist_tt[prev, nxt]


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
    cap = path.shape[0] + 1
    ctx_prev = np.empty(cap, dtype=np.int64)
    ctx_next = np.empty(cap, dtype=np.int64)
    ctx_ready = np.empty(cap)
    ctx_tnext = np.empty(cap)
    ctx_dpn = np.empty(cap)
    slot_context(
        n_path, path, times, duration, dist_at, dist_tt, avail, ctx_prev, ctx_next, ctx_ready, ctx_tnext, ctx_dpn
    )
    if not bids_valid:
        bids[:] = 0.0
        slot[:] = -1
        tstart[:] = -1.0
        # step 1: best slot of every candidate (strict > from 0: the earliest of equal scores); slots in the
        # outer loop so that the distance rows are read in order (dist_tt is symmetric bit for bit)
        for s in range(n_path + 1):
            prev, nxt = ctx_prev[s], ctx_next[s]
            for j in range(m):
                if not compat[j] or in_path[j]:
                    continue
                d_in = dist_at[j] if prev < 0 else dist_tt[prev, j]
                d_out = dist_tt[nxt, j] if nxt >= 0 else 0.0
                sc, mn = slot_score(
                    ctx_ready[s], d_in, nxt >= 0, ctx_tnext[s], d_out, ctx_dpn[s], start[j], end[j], duration[j],
                    value[j], lam[j], dist_at[j], v, fuel, path_fuel,
                )  # fmt: skip
                if sc > bids[j]:
                    bids[j] = sc
                    slot[j] = s
                    tstart[j] = mn
    while n_bundle < max_depth:
        # steps 2-4: warping, availability, largest bid, ties to the earliest start then the lowest index
        cap_bid = bundle_bids[n_bundle - 1] if bid_warping and n_bundle > 0 else np.inf
        top = -1
        top_value = 0.0
        for j in range(m):
            b = min(bids[j], cap_bid) if bid_warping and n_bundle > 0 else bids[j]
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
        slot_context(
            n_path, path, times, duration, dist_at, dist_tt, avail, ctx_prev, ctx_next, ctx_ready, ctx_tnext, ctx_dpn
        )
        # incremental step 1 (as masc.tasking.bundle._BidCache.inserted): slot s became slots s and s + 1
        pa, na, nb = ctx_prev[s], ctx_next[s], ctx_next[s + 1]  # the previous task of slot s + 1 is na
        for j in range(m):
            if not compat[j] or in_path[j]:
                continue
            d_a = dist_at[j] if pa < 0 else dist_tt[pa, j]
            d_x = dist_tt[na, j]  # the new task, next of slot s and previous of slot s + 1
            d_b = dist_tt[nb, j] if nb >= 0 else 0.0
            va, ta = slot_score(
                ctx_ready[s], d_a, True, ctx_tnext[s], d_x, ctx_dpn[s], start[j], end[j], duration[j], value[j],
                lam[j], dist_at[j], v, fuel, path_fuel,
            )  # fmt: skip
            vb, tb = slot_score(
                ctx_ready[s + 1], d_x, nb >= 0, ctx_tnext[s + 1], d_b, ctx_dpn[s + 1], start[j], end[j],
                duration[j], value[j], lam[j], dist_at[j], v, fuel, path_fuel,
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
                    prev, nxt = ctx_prev[q], ctx_next[q]
                    d_in = dist_at[j] if prev < 0 else dist_tt[prev, j]
                    d_out = dist_tt[nxt, j] if nxt >= 0 else 0.0
                    sc, mn = slot_score(
                        ctx_ready[q], d_in, nxt >= 0, ctx_tnext[q], d_out, ctx_dpn[q], start[j], end[j],
                        duration[j], value[j], lam[j], dist_at[j], v, fuel, path_fuel,
                    )  # fmt: skip
                    if sc > bids[j]:
                        bids[j] = sc
                        slot[j] = q
                        tstart[j] = mn
            elif old > s:
                slot[j] = old + 1
    return n_path, new_bid
