"""The vectorised decision table equals a plain per-task port of CBBA_Communicate.m on random states."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.tasking.consensus import apply_message

EPS = 1e-5


def reference_entry(
    i: int, k: int, zi: int, yi: float, zk: int, yk: float, s_i: np.ndarray, s_k: np.ndarray
) -> tuple[int, float]:
    """One task of CBBA_Communicate.m, literally (0-based agents, -1 = none)."""

    def upd() -> tuple[int, float]:
        return zk, yk

    def tie_or_higher() -> bool:
        return yk - yi > EPS or (abs(yk - yi) <= EPS and zi > zk)

    if zk == k:
        if zi == i:
            return upd() if tie_or_higher() else (zi, yi)
        if zi == k:
            return upd()
        if zi >= 0:
            return upd() if (s_k[zi] > s_i[zi] or tie_or_higher()) else (zi, yi)
        return upd()
    if zk == i:
        if zi == i:
            return zi, yi
        if zi == k:
            return -1, 0.0
        if zi >= 0:
            return (-1, 0.0) if s_k[zi] > s_i[zi] else (zi, yi)
        return zi, yi
    if zk >= 0:
        m = zk
        if zi == i:
            return upd() if (s_k[m] > s_i[m] and tie_or_higher()) else (zi, yi)
        if zi == k:
            return upd() if s_k[m] > s_i[m] else (-1, 0.0)
        if zi == m:
            return upd() if s_k[m] > s_i[m] else (zi, yi)
        if zi >= 0:
            n = zi
            if s_k[n] > s_i[n]:
                return upd() if s_k[m] >= s_i[m] else (-1, 0.0)
            return upd() if (s_k[m] > s_i[m] and tie_or_higher()) else (zi, yi)
        return upd() if s_k[m] > s_i[m] else (zi, yi)
    if zi == k:
        return upd()
    if zi >= 0 and zi != i:
        return upd() if s_k[zi] > s_i[zi] else (zi, yi)
    return zi, yi


@settings(max_examples=150, deadline=None)
@given(n=st.integers(2, 5), m=st.integers(1, 12), seed=st.integers(0, 10_000))
def test_vectorised_table_equals_reference(n: int, m: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    i, k = rng.choice(n, 2, replace=False)
    levels = np.array([0.0, 1.0, 1.0 + EPS / 2, 2.0, 3.0])  # include ties within eps

    def state() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        z = rng.integers(-1, n, m)
        y = np.where(z >= 0, rng.choice(levels, m), 0.0)
        s = rng.integers(0, 4, n).astype(float)
        return z, y, s

    zi, yi, si = state()
    zk, yk, sk = state()
    z, y, s = zi[None].copy(), yi[None].copy(), si[None].copy()
    apply_message(z, y, s, np.array([i]), int(k), zk, yk, sk, 7.0)
    for j in range(m):
        ez, ey = reference_entry(int(i), int(k), int(zi[j]), float(yi[j]), int(zk[j]), float(yk[j]), si, sk)
        assert (z[0, j], y[0, j]) == (ez, ey), (j, zi[j], yi[j], zk[j], yk[j])
    expect_s = np.maximum(si, sk)
    expect_s[i] = si[i]
    expect_s[k] = 7.0
    assert np.array_equal(s[0], expect_s)


def test_batch_of_receivers_equals_one_at_a_time() -> None:
    rng = np.random.default_rng(3)
    n, m = 6, 20
    z = rng.integers(-1, n, (n, m))
    y = np.where(z >= 0, rng.choice([1.0, 2.0, 3.0], (n, m)), 0.0)
    s = rng.integers(0, 5, (n, n)).astype(float)
    k = 2
    recv = np.array([0, 1, 4, 5])
    zb, yb, sb = z[recv].copy(), y[recv].copy(), s[recv].copy()
    apply_message(zb, yb, sb, recv, k, z[k], y[k], s[k], 9.0)
    for r, i in enumerate(recv):
        z1, y1, s1 = z[i : i + 1].copy(), y[i : i + 1].copy(), s[i : i + 1].copy()
        apply_message(z1, y1, s1, np.array([i]), k, z[k], y[k], s[k], 9.0)
        assert np.array_equal(z1[0], zb[r]) and np.array_equal(y1[0], yb[r]) and np.array_equal(s1[0], sb[r])
