"""Whole fixed-wing runs with a failure: the survivors re-cover, the group joins up again, no false alarms.

In a file of their own: they are the longest coverage tests, and the test runner spreads files over workers.
"""

from __future__ import annotations

import numpy as np

from masc.coverage.runner import simulate
from masc.coverage.toolbox import TOOLBOX
from masc.scenario.coverage import Failure


def test_fixed_wing_survivors_re_cover_within_a_minute_after_a_failure() -> None:
    """Seed 1's UAV 0 holds a leaf of the station tree. The survivors take their own loiter clocks where the
    links allow it and are back at 95 % well within 60 s; the group is cut while they re-station (the
    recovery trades that for the deadline) and joins up again."""
    sc = TOOLBOX.load_default().model_copy(
        update={"seed": 1, "horizon_s": 330.0, "grid_cell_m": 20.0, "failures": [Failure(uav=0, t_s=200.0)]}
    )
    res = simulate(sc)
    rec = res.metrics["recovery_time_s"][0]
    assert rec["recovery_s"] is not None and rec["recovery_s"] <= 55.0  # 50.5 s
    after = res.t >= 200.0
    # 49 s cut: no candidate recovery of this station set stays connected and meets the deadline (36.5 s
    # before seed 1's start was spread out to the safety radius: two UAVs had started 15.7 m apart)
    assert (~res.connected[after]).sum() * sc.dt_s <= 50.0
    assert res.connected[res.t >= 260.0].all()
    k = int(np.searchsorted(res.t, 201.0))
    moved = np.hypot(*(res.station[-1] - res.station[k]).T)[res.alive[-1]]
    assert moved.max() > 50.0  # the survivors re-stationed (not a run that merely lost a redundant disk)
    assert res.coverage[-40:].min() >= 0.95  # and hold 95 % (0.972-0.988 over the last 20 s)
    stations = res.station[-1][res.alive[-1]]
    assert len(stations) == 5
    assert np.hypot(*(res.station[-1][0] - res.station[k][0])) < 1e-9  # the failed UAV's plan is frozen
    assert res.metrics["envelope_violations"] == 0


def test_a_hub_failure_cuts_the_group_without_false_failures() -> None:
    """Seed 0's UAV 0 is a cut vertex: the halves go silent for each other, yet only UAV 0 is declared failed,
    the recovery joins the group again. The five that are left still cover the square, and the recovery
    keeps them covering (never below 95 %) while it reconnects them."""
    sc = TOOLBOX.load_default().model_copy(
        update={"seed": 0, "horizon_s": 300.0, "grid_cell_m": 20.0, "failures": [Failure(uav=0, t_s=200.0)]}
    )
    res = simulate(sc)
    assert res.metrics["false_failures"] == 0
    assert not res.connected[(res.t > 200.0) & (res.t < 210.0)].all()  # the failure did cut the group
    assert res.connected[res.t >= 270.0].all()  # joined again at 266.5 s
    rec = res.metrics["recovery_time_s"][0]
    assert rec["recovery_s"] is not None and rec["recovery_s"] <= 10.0  # 0 s: never below 95 %
    assert rec["lowest_coverage"] > 0.9  # 0.955
