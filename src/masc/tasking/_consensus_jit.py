"""numba-compiled consensus round of :mod:`masc.tasking.consensus_kernel` (imported only by it, after numba
imports). Module-level functions, so that numba's on-disk cache finds them again in a new process.

A round on a dense graph is N (N - 1) comparisons of rows of M winners and bids (200 x 2000: 1.3 GB read a
round, memory-bound; 1000 x 1000: 10^9 table entries). The exact shortcut: when the sender knows nothing
newer than the receiver about any third agent (s_kq <= s_iq for every q other than i and k; on a full graph
after its first round every timestamp is the last round, so this holds for every pair), every
"s_km > s_im" of the table is false and the table acts only where the sender claims the task (z_kj = k)
or the receiver holds it for the sender (z_ij = k): rules 1-4, 6, 10 and 15; every other row leaves the
entry. Those tasks are read from the sender's claim list and from the receiver's per-winner task lists
(kept exact as entries change), and the timestamps gain only s_ik = T. Such a pair costs its bundle sizes,
not M. Other pairs run the table on every task that differs.

Receivers are handled one after the other, each hearing its senders in increasing index, which is the
order of CBBA_Communicate.m (receivers are independent); the result is the same bits as the table in
numpy (``tests/tasking``).
"""

from __future__ import annotations

from typing import Any

import numba


@numba.njit(cache=True, nogil=True)  # type: ignore[misc]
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
    Z: Any,
    Y: Any,
    S: Any,
    Z0: Any,
    Y0: Any,
    S0: Any,
    from_ptr: Any,
    heard: Any,
    own_ptr: Any,
    own: Any,
    s_max: Any,
    s_min: Any,
    head: Any,
    nxt: Any,
    prv: Any,
    cand: Any,
    round_t: float,
    eps: float,
) -> None:
    """The decision table for every (sender, receiver, task); ``Z0``, ``Y0``, ``S0`` are the rows as sent.

    Receiver i hears ``heard[from_ptr[i]:from_ptr[i + 1]]`` (increasing); sender k claims the tasks
    ``own[own_ptr[k]:own_ptr[k + 1]]`` as sent; ``s_max`` / ``s_min`` are each row's largest / smallest
    timestamp of another agent as the round starts; ``head`` (N, N), ``nxt``, ``prv`` (N, M) are filled with
    -1 and ``cand`` has room for 2 M + 1 tasks (buffers, allocated by the caller: fewer numpy calls keep the
    first compile short). See the module docstring for the two shortcuts.
    """
    n_rows, m = Z.shape
    n = S.shape[1]
    # per receiver, its tasks by the winner it holds (doubly linked lists), kept exact through the round
    for i in range(n_rows):
        for j in range(m - 1, -1, -1):
            if Z[i, j] >= 0:
                _relink(head, nxt, prv, i, j, -1, Z[i, j])
    # receivers one after the other (they are independent; each hears its senders in increasing index), so
    # that the receiver's rows stay in the cache while its senders pass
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
                S[i, k] = round_t
                continue
            for j in range(m):
                zk, yk, zi, yi = Z0[k, j], Y0[k, j], Z[i, j], Y[i, j]
                if zi == zk and yi == yk:
                    continue  # every rule leaves an entry that is equal on both sides
                newer_zk = zk >= 0 and S0[k, zk] > S[i, zk]
                ge_zk = zk >= 0 and S0[k, zk] >= S[i, zk]
                newer_zi = zi >= 0 and S0[k, zi] > S[i, zi]
                act = table(zk, yk, zi, yi, k, i, newer_zk, newer_zi, ge_zk, eps)
                if act != 0:
                    new = zk if act == 1 else -1
                    _relink(head, nxt, prv, i, j, zi, new)
                    Z[i, j] = new
                    Y[i, j] = yk if act == 1 else 0.0
            for q in range(n):
                if q != i and S0[k, q] > S[i, q]:
                    S[i, q] = S0[k, q]
            S[i, k] = round_t
