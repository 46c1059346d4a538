"""Golden values of the MIT score (first, middle and last slot; infeasible window) and its vectorised form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.tasking import MitScore, PathFuelScore, make_problem
from masc.tasking.bundle import AgentPlan, compute_bids
from masc.tasking.scoring import mit_score_scalar

TASK = {"x": 3.0, "y": 4.0, "z": 0.0, "value": 100.0, "start": 100.0, "end": 3000.0, "duration": 200.0, "lambda": 0.01}
PREV = {"x": 0.0, "y": 4.0, "z": 0.0, "value": 100.0, "start": 0.0, "end": 3000.0, "duration": 200.0, "lambda": 0.01}
NEXT = {"x": 3.0, "y": 0.0, "z": 0.0, "value": 100.0, "start": 0.0, "end": 3000.0, "duration": 200.0, "lambda": 0.01}
AGENT = ((0.0, 0.0, 0.0), 0.0, 2.0, 1.0)  # position, avail, nom_vel, fuel


def test_first_slot_golden() -> None:
    # arrival 5 m / 2 m/s = 2.5 s < start 100 s: wait, full reward; penalty 1 * 5 m
    score, lo, hi = mit_score_scalar(*AGENT, TASK)
    assert (lo, hi) == (100.0, 3000.0)
    assert score == pytest.approx(95.0, abs=1e-12)


def test_first_slot_late_golden() -> None:
    task = dict(TASK, start=0.0, **{"lambda": 0.1})
    score, lo, _ = mit_score_scalar(*AGENT, task)
    assert lo == 2.5
    assert score == pytest.approx(100.0 * math.exp(-0.25) - 5.0, abs=1e-12)  # 72.8800783...
    assert score == pytest.approx(72.88007830714049, abs=1e-9)


def test_middle_slot_golden() -> None:
    # prev at (0,4,0) planned at 10 s: 10 + 200 + 3/2 = 211.5 s; next at (3,0,0) planned at 500 s:
    # max start = min(3000, 500 - 200 - 4/2) = 298 s
    score, lo, hi = mit_score_scalar(*AGENT, TASK, PREV, 10.0, NEXT, 500.0)
    assert lo == pytest.approx(211.5)
    assert hi == pytest.approx(298.0)
    assert score == pytest.approx(100.0 * math.exp(-0.01 * 111.5) - 5.0, abs=1e-12)  # 27.79...


def test_last_slot_golden() -> None:
    task = dict(TASK, start=250.0)
    score, lo, hi = mit_score_scalar(*AGENT, task, PREV, 10.0)
    assert (lo, hi) == (250.0, 3000.0)
    assert score == pytest.approx(95.0, abs=1e-12)


def test_infeasible_window_golden() -> None:
    _, lo, hi = mit_score_scalar(*AGENT, TASK, PREV, 10.0, NEXT, 300.0)
    assert lo == pytest.approx(211.5) and hi == pytest.approx(98.0) and lo > hi


def _problem(lam: float = 0.01) -> tuple:
    tasks = np.array([[0.0, 4.0, 0.0], [3.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
    prob = make_problem(
        np.zeros((1, 3)), tasks, np.ones((1, 3), bool), 3, start=[0.0, 0.0, 100.0], end=3000.0, duration=200.0, lam=lam
    )
    return prob, tasks


def test_vectorised_score_equals_scalar() -> None:
    prob, _ = _problem()
    sc, lo, hi = MitScore().insertion(prob, 0, np.array([2]), 0, 10.0, 1, 500.0)
    ref = mit_score_scalar(*AGENT, TASK, PREV, 10.0, NEXT, 500.0)
    assert sc[0] == pytest.approx(ref[0], abs=1e-12) and lo[0] == ref[1] and hi[0] == pytest.approx(ref[2])


def test_compute_bids_picks_best_feasible_slot_and_zero_when_infeasible() -> None:
    prob, _ = _problem(lam=0.001)
    plan = AgentPlan(bundle=[0, 1], bundle_bids=[1.0, 1.0], path=[0, 1], times=[10.0, 300.0], scores=[0.0, 0.0])
    bids, slot, t = compute_bids(prob, MitScore(), 0, plan)
    # slot 0 (before task 0 at 10 s) and slot 1 (between 0 and 1, max start 98 s) are infeasible;
    # slot 2 (after task 1 at 300 s): 300 + 200 + 4/2 = 502 s
    assert slot[2] == 2 and t[2] == pytest.approx(502.0)
    assert bids[2] == pytest.approx(100 * math.exp(-0.001 * 402.0) - 5.0)
    assert bids[0] == 0 and bids[1] == 0 and slot[0] == -1
    late = make_problem(
        np.zeros((1, 3)),
        prob.task_xyz,
        np.ones((1, 3), bool),
        3,
        start=[0.0, 0.0, 100.0],
        end=[3000.0, 3000.0, 400.0],
        duration=200.0,
        lam=0.001,
    )
    bids2, slot2, _ = compute_bids(late, MitScore(), 0, plan)
    assert bids2[2] == 0.0 and slot2[2] == -1  # latest start 400 s < 502 s: no feasible slot


def test_path_fuel_charges_the_detour() -> None:
    prob, _ = _problem()
    sc, _, _ = PathFuelScore().insertion(prob, 0, np.array([2]), 0, 10.0, 1, 500.0)
    detour = 3.0 + 4.0 - 5.0  # (0,4)->(3,4)->(3,0) instead of (0,4)->(3,0)
    assert sc[0] == pytest.approx(100.0 * math.exp(-0.01 * 111.5) - detour)
