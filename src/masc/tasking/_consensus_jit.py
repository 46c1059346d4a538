"""numba-compiled consensus round of :mod:`masc.tasking.consensus_kernel` (imported only by it, after numba
imports). Module-level functions, so that numba's on-disk cache finds them again in a new process.

On a dense graph a round compares N (N - 1) rows of M winners and bids, which is memory-bound once the
views no longer fit the cache (200 x 2000: 1.3 GB a round). Most of those comparisons find equal entries, so
the round first sorts, for every block of ``BLOCK`` tasks, the agents' rows as sent into classes of exactly
equal content (one pass over the views); a receiver block not yet changed in this round whose class is the
sender's is then skipped without reading it (every rule leaves an entry that is equal on both sides).
Classes are verified entry by entry, so a hash collision only costs a skip, never a wrong one.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

BLOCK = 64
"""Tasks per block of the equality classes."""


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def block_classes(Z0: Any, Y0: Any) -> Any:
    """(N, ceil(M / BLOCK)) class ids: equal ids in a column mean exactly equal winners and bids there."""
    n, m = Z0.shape
    n_blocks = (m + BLOCK - 1) // BLOCK
    cls = np.empty((n, n_blocks), dtype=np.int64)
    h = np.empty(n, dtype=np.int64)
    for blk in range(n_blocks):
        j0, j1 = blk * BLOCK, min((blk + 1) * BLOCK, m)
        for r in range(n):
            acc = np.int64(1469598103934665603)
            for j in range(j0, j1):
                acc = (acc ^ (Z0[r, j] + 2)) * np.int64(1099511628211)
                acc = (acc ^ np.int64(Y0[r, j] * 1048576.0)) * np.int64(1099511628211)
            h[r] = acc
        order = np.argsort(h)
        next_id = blk * n  # ids unique per column are enough; the offset keeps them apart across columns
        rep = order[0]
        cls[rep, blk] = next_id
        for q in range(1, n):
            r = order[q]
            same = h[r] == h[rep]
            if same:
                for j in range(j0, j1):
                    if Z0[r, j] != Z0[rep, j] or Y0[r, j] != Y0[rep, j]:
                        same = False
                        break
            if not same:
                rep = r
                next_id += 1
            cls[r, blk] = next_id
    return cls


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def consensus_round(  # noqa: PLR0912, PLR0915 -- one branch per table row, as the paper's table
    Z: Any, Y: Any, S: Any, Z0: Any, Y0: Any, S0: Any, senders: Any, ptr: Any, recv: Any, round_t: float, eps: float
) -> None:
    """The decision table for every (sender, receiver, task), senders in increasing index; ``Z0``, ``Y0``,
    ``S0`` are the rows as sent. Blocks of tasks that the receiver still holds as it did at the start of
    the round (not changed by an earlier sender) and that are equal to the sender's are skipped whole."""
    m = Z.shape[1]
    n = S.shape[1]
    cls = block_classes(Z0, Y0)
    n_blocks = cls.shape[1]
    dirty = np.zeros((Z.shape[0], n_blocks), dtype=np.bool_)
    for a in range(senders.shape[0]):
        k = senders[a]
        for b in range(ptr[a], ptr[a + 1]):
            i = recv[b]
            for blk in range(n_blocks):
                if not dirty[i, blk] and cls[i, blk] == cls[k, blk]:
                    continue  # the same tasks, winners and bids on both sides: no rule acts
                for j in range(blk * BLOCK, min((blk + 1) * BLOCK, m)):
                    zk = Z0[k, j]
                    yk = Y0[k, j]
                    zi = Z[i, j]
                    yi = Y[i, j]
                    if zi == zk and yi == yk:
                        continue
                    d = yk - yi
                    beats = d > eps or (abs(d) <= eps and zi > zk)
                    upd = False
                    rst = False
                    if zk == k:  # rules 1-4: the sender thinks it wins
                        if zi == i:
                            upd = beats
                        elif zi == k or zi == -1:
                            upd = True
                        else:
                            upd = S0[k, zi] > S[i, zi] or beats
                    elif zk == i:  # rules 5-8: the sender thinks the receiver wins
                        if zi == k:
                            rst = True
                        elif zi != i and zi != -1:
                            rst = S0[k, zi] > S[i, zi]
                    elif zk == -1:  # rules 14-17: the sender thinks nobody wins
                        if zi == k:
                            upd = True
                        elif zi != i and zi != -1:
                            upd = S0[k, zi] > S[i, zi]
                    else:  # rules 9-13: the sender thinks a third agent m = zk wins
                        newer_zk = S0[k, zk] > S[i, zk]
                        if zi == i:
                            upd = newer_zk and beats
                        elif zi == k:
                            upd = newer_zk
                            rst = not newer_zk
                        elif zi == zk or zi == -1:
                            upd = newer_zk
                        elif S0[k, zi] > S[i, zi]:  # rule 12, third agent n = zi
                            if S0[k, zk] >= S[i, zk]:
                                upd = True
                            else:
                                rst = True
                        else:
                            upd = newer_zk and beats
                    if upd:
                        Z[i, j] = zk
                        Y[i, j] = yk
                        dirty[i, blk] = True
                    elif rst:
                        Z[i, j] = -1
                        Y[i, j] = 0.0
                        dirty[i, blk] = True
            for q in range(n):
                if q != i and S0[k, q] > S[i, q]:
                    S[i, q] = S0[k, q]
            S[i, k] = round_t
