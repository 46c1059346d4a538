"""numba-compiled consensus round of :mod:`masc.tasking.consensus_kernel` (imported only by it, after numba
imports). Module-level functions, so that numba's on-disk cache finds them again in a new process.

A round on a dense graph is N (N - 1) comparisons of rows of M winners and bids (200 x 2000: 1.3 GB read a
round, memory-bound; 1000 x 1000: 10^9 table entries). Two exact shortcuts:

* **The sender knows nothing newer.** When s_kq <= s_iq for every third agent q (on a full graph after its
  first round every timestamp is the last round, so this holds for every pair), every "s_km > s_im" of the
  table is false and the table acts only where the sender claims the task (z_kj = k) or the receiver holds
  it for the sender (z_ij = k): rules 1-4, 6, 10 and 15; every other row leaves the entry. Those tasks are
  read from the sender's claim list and from the receiver's per-winner task lists (kept exact as entries
  change), and the timestamps gain only s_ik = T. A pair then costs its bundle sizes, not M.
* **Equal blocks.** Otherwise, for every block of ``BLOCK`` tasks, the rows as sent are sorted into classes
  of exactly equal content (one pass over the views); a receiver block not yet changed in this round whose
  class is the sender's is skipped unread (every rule leaves an entry that is equal on both sides).
  Classes are verified entry by entry, so a hash collision only costs a skip, never a wrong one.

Receivers are handled one after the other, each hearing its senders in increasing index, which is the
order of CBBA_Communicate.m (receivers are independent); the result is the same bits as the table in
numpy (``tests/tasking``).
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


@numba.njit(cache=True, nogil=True, inline="always")  # type: ignore[misc]
def table(  # noqa: PLR0911, PLR0912 -- one branch per table row, as the paper's table
    zk: int, yk: float, zi: int, yi: float, k: int, i: int, newer_zk: bool, newer_zi: bool, ge_zk: bool, eps: float
) -> int:
    """The decision of receiver i on one task from sender k: 0 leave, 1 update, 2 reset.

    ``newer_zk`` is s_k,zk > s_i,zk, ``newer_zi`` s_k,zi > s_i,zi, ``ge_zk`` s_k,zk >= s_i,zk (read only
    where the rules read them: zk, zi a third agent).
    """
    if zi == zk and yi == yk:
        return 0
    d = yk - yi
    beats = d > eps or (abs(d) <= eps and zi > zk)
    if zk == k:  # rules 1-4: the sender thinks it wins
        if zi == i:
            return 1 if beats else 0
        if zi == k or zi == -1:
            return 1
        return 1 if newer_zi or beats else 0
    if zk == i:  # rules 5-8: the sender thinks the receiver wins
        if zi == k:
            return 2
        if zi != i and zi != -1:
            return 2 if newer_zi else 0
        return 0
    if zk == -1:  # rules 14-17: the sender thinks nobody wins
        if zi == k:
            return 1
        if zi != i and zi != -1:
            return 1 if newer_zi else 0
        return 0
    # rules 9-13: the sender thinks a third agent m = zk wins
    if zi == i:
        return 1 if newer_zk and beats else 0
    if zi == k:
        return 1 if newer_zk else 2
    if zi == zk or zi == -1:
        return 1 if newer_zk else 0
    if newer_zi:  # rule 12, third agent n = zi
        return 1 if ge_zk else 2
    return 1 if newer_zk and beats else 0


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def _relink(head: Any, nxt: Any, prv: Any, i: int, j: int, old: int, new: int) -> None:
    """Move task j of receiver i from the list of winner ``old`` to that of ``new`` (-1: no list)."""
    if old == new:
        return
    if old >= 0:
        p, q = prv[i, j], nxt[i, j]
        if p >= 0:
            nxt[i, p] = q
        else:
            head[i, old] = q
        if q >= 0:
            prv[i, q] = p
    if new >= 0:
        q = head[i, new]
        nxt[i, j] = q
        prv[i, j] = -1
        if q >= 0:
            prv[i, q] = j
        head[i, new] = j


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
def consensus_round(  # noqa: PLR0912, PLR0913, PLR0915
    Z: Any, Y: Any, S: Any, Z0: Any, Y0: Any, S0: Any, senders: Any, ptr: Any, recv: Any, round_t: float, eps: float
) -> None:
    """The decision table for every (sender, receiver, task), each receiver hearing its senders in increasing
    index; ``Z0``, ``Y0``, ``S0`` are the rows as sent, ``recv[ptr[a]:ptr[a + 1]]`` the receivers of
    ``senders[a]`` (see the module docstring for the two shortcuts)."""
    n_rows, m = Z.shape
    n = S.shape[1]
    cls = block_classes(Z0, Y0)
    n_blocks = cls.shape[1]
    dirty = np.zeros((n_rows, n_blocks), dtype=np.bool_)
    # per receiver, its tasks by the winner it holds (doubly linked lists), kept exact through the round
    head = np.full((n_rows, n), -1, dtype=np.int64)
    nxt = np.full((n_rows, m), -1, dtype=np.int64)
    prv = np.full((n_rows, m), -1, dtype=np.int64)
    for i in range(n_rows):
        for j in range(m - 1, -1, -1):
            if Z[i, j] >= 0:
                _relink(head, nxt, prv, i, j, -1, Z[i, j])
    # per sender, the tasks it claims itself, as sent
    own_ptr = np.zeros(n_rows + 1, dtype=np.int64)
    for k in range(n_rows):
        c = 0
        for j in range(m):
            c += Z0[k, j] == k
        own_ptr[k + 1] = own_ptr[k] + c
    own = np.empty(own_ptr[n_rows], dtype=np.int64)
    for k in range(n_rows):
        c = own_ptr[k]
        for j in range(m):
            if Z0[k, j] == k:
                own[c] = j
                c += 1
    # newest information a sender holds about the others, oldest a receiver holds, as the round starts
    s_max = np.full(n_rows, -np.inf)
    s_min = np.full(n_rows, np.inf)
    for k in range(n_rows):
        for q in range(n):
            if q != k:
                s_max[k] = max(s_max[k], S0[k, q])
                s_min[k] = min(s_min[k], S0[k, q])
    cand = np.empty(2 * m + 1, dtype=np.int64)
    # receiver-major order (receivers are independent; each hears its senders in increasing index): the
    # receiver's rows stay in the cache while its senders pass
    from_ptr = np.zeros(n_rows + 1, dtype=np.int64)
    for b in range(recv.shape[0]):
        from_ptr[recv[b] + 1] += 1
    for i in range(n_rows):
        from_ptr[i + 1] += from_ptr[i]
    fill = from_ptr[:-1].copy()
    heard = np.empty(recv.shape[0], dtype=np.int64)
    for a in range(senders.shape[0]):  # senders in increasing index
        for b in range(ptr[a], ptr[a + 1]):
            heard[fill[recv[b]]] = senders[a]
            fill[recv[b]] += 1
    for i in range(n_rows):
        for h in range(from_ptr[i], from_ptr[i + 1]):
            k = heard[h]
            # timestamps only grow during a round, so s_k <= s_i (start) means the sender knows nothing newer
            older = s_max[k] <= s_min[i]
            if not older:
                older = True
                for q in range(n):
                    if q != i and q != k and S0[k, q] > S[i, q]:
                        older = False
                        break
            if older:
                # the sender knows nothing newer about any third agent: every "s_km > s_im" is false, and the
                # table acts only where the sender claims the task (zk = k) or the receiver thinks it does
                # (zi = k); the timestamps gain only s_ik = T
                c = 0
                j = head[i, k]
                while j >= 0:
                    cand[c] = j
                    c += 1
                    j = nxt[i, j]
                for t in range(own_ptr[k], own_ptr[k + 1]):
                    j = own[t]
                    if Z[i, j] != k:
                        cand[c] = j
                        c += 1
                for t in range(c):
                    j = cand[t]
                    zk, yk, zi, yi = Z0[k, j], Y0[k, j], Z[i, j], Y[i, j]
                    act = table(zk, yk, zi, yi, k, i, False, False, False, eps)
                    if act != 0:
                        new = zk if act == 1 else -1
                        _relink(head, nxt, prv, i, j, zi, new)
                        Z[i, j] = new
                        Y[i, j] = yk if act == 1 else 0.0
                        dirty[i, j // BLOCK] = True
                S[i, k] = round_t
                continue
            for blk in range(n_blocks):
                if not dirty[i, blk] and cls[i, blk] == cls[k, blk]:
                    continue  # the same tasks, winners and bids on both sides: no rule acts
                for j in range(blk * BLOCK, min((blk + 1) * BLOCK, m)):
                    zk, yk, zi, yi = Z0[k, j], Y0[k, j], Z[i, j], Y[i, j]
                    if zi == zk and yi == yk:
                        continue
                    newer_zk = zk >= 0 and S0[k, zk] > S[i, zk]
                    ge_zk = zk >= 0 and S0[k, zk] >= S[i, zk]
                    newer_zi = zi >= 0 and S0[k, zi] > S[i, zi]
                    act = table(zk, yk, zi, yi, k, i, newer_zk, newer_zi, ge_zk, eps)
                    if act != 0:
                        new = zk if act == 1 else -1
                        _relink(head, nxt, prv, i, j, zi, new)
                        Z[i, j] = new
                        Y[i, j] = yk if act == 1 else 0.0
                        dirty[i, blk] = True
            for q in range(n):
                if q != i and S0[k, q] > S[i, q]:
                    S[i, q] = S0[k, q]
            S[i, k] = round_t
