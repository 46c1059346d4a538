"""numba-compiled kernels of :mod:`masc.tasking.bundle_kernel` (imported only by it, after numba imports).

Module-level functions, so that numba's on-disk cache finds them again in a new process (a closure over
another compiled function gets a new cache entry every time).
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np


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
