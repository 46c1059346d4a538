"""Whole runs: matlab mode coverage and connectivity, failures, fixed-wing limits, determinism."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.coverage.runner import simulate
from masc.coverage.toolbox import TOOLBOX
from masc.scenario.coverage import CoverageScenario
from masc.sim.registry import load_packaged_scenario


def matlab(**kw: object) -> CoverageScenario:
    sc = load_packaged_scenario("coverage-matlab.yaml", CoverageScenario)
    assert isinstance(sc, CoverageScenario)
    return sc.model_copy(update=kw)


def test_matlab_mode_reaches_995_percent_and_stays_connected() -> None:
    m = simulate(matlab(seed=2)).metrics
    assert m["final_coverage"] >= 0.995
    assert m["connected_fraction"] == 1.0 and m["min_lambda2"] > 0
    assert m["envelope_violations"] == 0


@settings(max_examples=4, deadline=None)
@given(st.integers(0, 10_000))
def test_matlab_mode_connected_at_every_step_from_random_starts(seed: int) -> None:
    m = simulate(matlab(seed=seed, horizon_s=80.0, grid_cell_m=0.05)).metrics
    assert m["connected_fraction"] == 1.0
    assert m["final_coverage"] > 0.9


def test_after_a_failure_the_others_re_cover() -> None:
    from masc.scenario.coverage import Failure

    sc = matlab(seed=1, horizon_s=200.0, grid_cell_m=0.04, failures=[Failure(uav=0, t_s=100.0)])
    res = simulate(sc)
    k_fail = int(np.searchsorted(res.t, 100.0)) + 1
    assert res.coverage[k_fail] < res.coverage[k_fail - 2]  # the failed UAV's disk is gone
    assert res.coverage[-1] > res.coverage[k_fail] + 0.02  # the others moved into the gap
    assert res.alive[-1].sum() == 5
    assert res.metrics["recovery_time_s"][0]["uav"] == 0


def test_same_seed_same_metrics() -> None:
    sc = TOOLBOX.load_default().model_copy(update={"horizon_s": 40.0, "grid_cell_m": 25.0})
    a = simulate(sc).metrics
    b = simulate(sc).metrics
    a.pop("wall_time_s")
    b.pop("wall_time_s")
    assert a == b
