"""CBBA consensus: the 17-rule decision table of Choi, Brunet & How 2009 (Table 1), as the MIT release runs it.

Receiver i gets from sender k the winners z_k, winning bids y_k and timestamps s_k (s_kn: time of the
latest information k holds from agent n). For each task j, with m, n agents other than i and k, the receiver
updates (z_ij, y_ij <- z_kj, y_kj), resets (z_ij <- none, y_ij <- 0) or leaves its entry:

====  ===============  ===============  ==========================================================
rule  sender z_kj      receiver z_ij    action
====  ===============  ===============  ==========================================================
1     k                i                update if y_kj > y_ij (+ tie-break)
2     k                k                update
3     k                m                update if s_km > s_im or y_kj > y_ij (+ tie-break)
4     k                none             update
5     i                i                leave
6     i                k                reset
7     i                m                reset if s_km > s_im
8     i                none             leave
9     m                i                update if s_km > s_im and y_kj > y_ij (+ tie-break)
10    m                k                update if s_km > s_im, else reset
11    m                m                update if s_km > s_im
12    m                n                if s_kn > s_in: update if s_km >= s_im else reset;
                                        else update if s_km > s_im and y_kj > y_ij (+ tie-break)
13    m                none             update if s_km > s_im
14    none             i                leave
15    none             k                update
16    none             m                update if s_km > s_im
17    none             none             leave
====  ===============  ===============  ==========================================================

"y_kj > y_ij" means ``y_kj - y_ij > eps``; the tie-break (``|y_kj - y_ij| <= eps``) updates when the
receiver's winner has a larger index than the sender's (the lower index wins). Rule 12 is written as the MIT
CBBA_Communicate.m has it (the paper's version differs only when ``s_km == s_im``).

MIT conventions reproduced: senders are processed in increasing index order against the receiver's
*current* (already updated) entries, with the sender's values as sent; after each sender the receiver's
timestamps become ``s_in <- max(s_in, s_kn)`` (n != i) and ``s_ik <- T`` (the round).

:func:`apply_message` applies one sender's message to a batch of receivers at once; receivers are
independent, so an agent node calls it with a batch of one and the fast engine with all neighbours of the
sender, which gives identical results. Only entries where the receiver differs from the sender are
examined: an entry equal on both sides is left unchanged by every rule.
"""

from __future__ import annotations

import numpy as np

from masc.tasking.bundle import EPS

NONE = -1


def apply_message(
    z: np.ndarray,
    y: np.ndarray,
    s: np.ndarray,
    receivers: np.ndarray,
    sender: int,
    z_k: np.ndarray,
    y_k: np.ndarray,
    s_k: np.ndarray,
    round_t: float,
    eps: float = EPS,
) -> int:
    """Apply sender ``k``'s message to rows ``receivers`` of ``z``, ``y``, ``s`` in place.

    Parameters
    ----------
    z, y : (R, M) winners (int, -1 = none) and winning bids of the receiving agents (R rows)
    s : (R, N) their timestamps
    receivers : (R,) agent index of each row
    sender : k
    z_k, y_k : (M,) the sender's winners and bids as sent; s_k : (N,) its timestamps as sent
    round_t : the round T written into ``s[:, k]``

    Returns
    -------
    Number of (receiver, task) entries changed.
    """
    k = int(sender)
    diff = (z != z_k[None, :]) | (y != y_k[None, :])
    rows, cols = np.nonzero(diff)
    changed = 0
    if rows.size:
        i = receivers[rows]
        zi = z[rows, cols]
        yi = y[rows, cols]
        zk = z_k[cols]
        yk = y_k[cols]
        srow = s[rows]

        def s_i(agent: np.ndarray) -> np.ndarray:
            return srow[np.arange(rows.size), np.maximum(agent, 0)]

        def sk(agent: np.ndarray) -> np.ndarray:
            return s_k[np.maximum(agent, 0)]

        higher = yk - yi > eps
        tie = np.abs(yk - yi) <= eps
        beats = higher | (tie & (zi > zk))
        newer_zk = sk(zk) > s_i(zk)
        newer_zi = sk(zi) > s_i(zi)

        r_is_i = zi == i
        r_is_k = zi == k
        r_none = zi == NONE
        r_other = ~(r_is_i | r_is_k | r_none)

        s_is_k = zk == k
        s_is_i = zk == i
        s_none = zk == NONE
        s_other = ~(s_is_k | s_is_i | s_none)
        r_same = zi == zk

        upd = np.zeros(rows.size, dtype=bool)
        rst = np.zeros(rows.size, dtype=bool)
        # rules 1-4: sender thinks it wins
        upd |= s_is_k & r_is_i & beats
        upd |= s_is_k & r_is_k
        upd |= s_is_k & r_other & (newer_zi | beats)
        upd |= s_is_k & r_none
        # rules 5-8: sender thinks the receiver wins
        rst |= s_is_i & r_is_k
        rst |= s_is_i & r_other & newer_zi
        # rules 9-13: sender thinks a third agent m wins
        upd |= s_other & r_is_i & newer_zk & beats
        upd |= s_other & r_is_k & newer_zk
        rst |= s_other & r_is_k & ~newer_zk
        upd |= s_other & r_same & newer_zk
        r12 = s_other & r_other & ~r_same
        ge_zk = sk(zk) >= s_i(zk)
        upd |= r12 & newer_zi & ge_zk
        rst |= r12 & newer_zi & ~ge_zk
        upd |= r12 & ~newer_zi & newer_zk & beats
        upd |= s_other & r_none & newer_zk
        # rules 14-17: sender thinks nobody wins
        upd |= s_none & r_is_k
        upd |= s_none & r_other & newer_zi

        if upd.any():
            z[rows[upd], cols[upd]] = zk[upd]
            y[rows[upd], cols[upd]] = yk[upd]
        if rst.any():
            z[rows[rst], cols[rst]] = NONE
            y[rows[rst], cols[rst]] = 0.0
        new_z = z[rows, cols]
        new_y = y[rows, cols]
        changed = int(((new_z != zi) | (new_y != yi)).sum())
    # timestamps: s_in <- max(s_in, s_kn) for n != i, then s_ik <- T
    own = s[np.arange(len(receivers)), receivers].copy()
    np.maximum(s, s_k[None, :], out=s)
    s[np.arange(len(receivers)), receivers] = own
    s[:, k] = round_t
    return changed
