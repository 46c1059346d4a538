"""Failure detection from silence: gossip spreads last-heard times, silence counts only while expected."""

from __future__ import annotations

import numpy as np

from masc.coverage.liveness import SilenceDetector
from masc.coverage.params import CoverageBeacon

DT, T_F, REACH = 0.5, 4.0, 372.0


def beacon(last_heard: tuple[tuple[int, float], ...] = ()) -> CoverageBeacon:
    return CoverageBeacon(np.zeros(2), np.zeros(2), np.zeros(2), (), 0.0, last_heard_s=last_heard)


def test_gossip_keeps_a_uav_alive_that_only_left_this_ones_range() -> None:
    det = SilenceDetector(0, T_F, DT, REACH)
    where = {0: np.zeros(2), 1: np.array([300.0, 0.0]), 2: np.array([600.0, 0.0])}
    for k in range(40):  # UAV 2 is out of 0's range but 1 keeps relaying when it last heard of 2
        t = k * DT
        det.hear(t, {1: beacon(((2, t - DT),))})
        assert det.silent(t, (), where) == set()


def test_a_uav_silent_while_expected_fails_after_the_timeout() -> None:
    det = SilenceDetector(0, T_F, DT, REACH)
    where = {0: np.zeros(2), 1: np.array([300.0, 0.0]), 2: np.array([0.0, 300.0])}
    declared = None
    for k in range(40):
        t = k * DT
        neigh = {1: beacon()} if t >= 5.0 else {1: beacon(), 2: beacon()}  # UAV 2 stops at t = 5 s, in range of 0 and 1
        if det.silent(t, (), where) and declared is None:
            declared = t
        det.hear(t, neigh)
    assert declared is not None
    assert 4.5 - 1e-9 < declared - 5.0 + DT <= T_F + 2 * DT  # after the timeout, within a step or two
    assert det.silent_since(2) == 4.5  # the last time it was heard


def test_a_uav_beyond_a_cut_is_not_failed_when_the_plan_brings_it_back() -> None:
    """UAV 2 is cut off (the plan puts it 600 m beyond UAV 1) and silent since t = 0; at t = 10 s the plan brings it
    into reach: it has 4 s from then to be heard before it counts as failed."""
    det = SilenceDetector(0, T_F, DT, REACH)
    det.hear(0.0, {2: beacon()})
    for k in range(1, 60):
        t = k * DT
        near = t >= 10.0
        where = {0: np.zeros(2), 1: np.array([300.0, 0.0]), 2: np.array([650.0 if near else 900.0, 0.0])}
        failed = det.silent(t, (), where)
        heard2 = t >= 12.0  # the halves hear each other again 2 s after the plan said they would
        det.hear(t, {1: beacon(), **({2: beacon()} if heard2 else {})})
        assert 2 not in failed, f"declared failed at t = {t}"
    # without the expected interval the old test (silent for 4 s, now planned in reach) would have fired
    assert det.last_heard[2] == 29.5


def test_without_a_plan_silence_alone_counts() -> None:
    det = SilenceDetector(0, T_F, DT, REACH)
    det.hear(0.0, {3: beacon()})
    assert det.silent(4.0, (), None) == set()
    assert det.silent(4.5, (), None) == {3}
    assert det.silent(4.5, (3,), None) == set()  # already known failed


def test_the_silence_threshold_grows_with_the_loss_and_keeps_false_alarms_rare() -> None:
    from masc.coverage.liveness import silence_threshold

    losses = [0.0, 0.1, 0.3, 0.5, 0.8]
    t_f = [silence_threshold(p, DT, 600.0, 6) for p in losses]
    assert t_f[0] == T_F and t_f == sorted(t_f)
    assert t_f[3] == 10.0  # 20 missed beacons in a row at 50 % loss
    for p, t in zip(losses[1:], t_f[1:], strict=True):
        k = round(t / DT)
        assert 6 * 1200 * p**k <= 0.01 or t == T_F  # expected false alarms over the run, all UAVs
    # a live neighbour heard through a 50 % lossy link for 600 s is never declared failed
    det = SilenceDetector(0, t_f[3], DT, REACH)
    where = {0: np.zeros(2), 1: np.array([300.0, 0.0])}
    rng = np.random.default_rng(100)
    for k in range(1200):
        t = k * DT
        assert det.silent(t, (), where) == set()
        det.hear(t, {1: beacon()} if rng.random() >= 0.5 else {})
