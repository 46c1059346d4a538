"""Under packet loss every UAV plans the deployment from the same start poses of the same members.

Each UAV plans the whole cluster's deployment on board; the plans agree only when their inputs do. The start
poses are relayed in the beacons, so a UAV that missed a neighbour learns its pose from a third one, and a UAV
waits (at most ``deploy_wait_s``) for the whole roster before it plans.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from shapely.geometry import box

from masc.comms.network import Message
from masc.coverage.agent import FixedWingCoverageAgent
from masc.coverage.params import CoverageBeacon, CoverageParams
from masc.vehicles.guidance import initial_state

DT = 0.5
PARAMS = CoverageParams(
    area=box(0.0, 0.0, 700.0, 700.0),
    coverage_radius=380.0,
    link_range=380.0,
    link_margin=10.0,
    speed=10.0,
    omega=np.radians(6.0),
    loiter_radius=109.8,
    dt=DT,
    plan_speed=20.0,
    travel_weight=0.25,
    team_size=3,
    deploy_wait_s=3.0,
)
START = initial_state(
    np.array([330.0, 360.0, 350.0]), np.array([340.0, 330.0, 375.0]), 150.0, 10.0, np.array([0.3, 2.0, -1.2])
)


def _step(agents: list[FixedWingCoverageAgent], t: float, inboxes: list[list[Message]]) -> list[Message]:
    """One step of every agent on its own start state (positions do not matter before the deployment)."""
    return [agents[i].act(t, START[i], None, inboxes[i])[1][0] for i in range(len(agents))]


def test_a_uav_that_missed_a_neighbour_waits_and_learns_its_pose_by_relay() -> None:
    agents = [FixedWingCoverageAgent(i, START[i, :2], replace(PARAMS)) for i in range(3)]
    out = _step(agents, 0.0, [[], [], []])
    # step 1: UAV 0 hears only UAV 1; UAVs 1 and 2 hear everybody
    out = _step(agents, DT, [[out[1]], [out[0], out[2]], [out[0], out[1]]])
    assert agents[0].mode == "init"  # UAV 2's start pose is still missing: no plan yet
    assert agents[1].mode == "transit" and agents[2].mode == "transit"
    beacon = out[1].payload
    assert isinstance(beacon, CoverageBeacon) and [j for j, *_ in beacon.start_poses] == [0, 1, 2]
    # step 2: UAV 0 hears UAV 1 again, whose beacon relays UAV 2's start pose
    _step(agents, 2 * DT, [[out[1]], [out[0], out[2]], [out[0], out[1]]])
    assert agents[0].mode == "transit"
    for a in agents[1:]:
        assert a.plan_all.keys() == agents[0].plan_all.keys()
        for j, station in agents[0].plan_all.items():
            assert np.array_equal(a.plan_all[j], station)  # bit for bit the same plan on every member
        assert a.psi_ref0 == agents[0].psi_ref0


def test_the_wait_for_a_silent_member_is_bounded() -> None:
    agents = [FixedWingCoverageAgent(i, START[i, :2], replace(PARAMS)) for i in range(3)]
    out = _step(agents, 0.0, [[], [], []])
    t = DT
    while agents[0].mode == "init":
        assert t < PARAMS.deploy_wait_s + DT  # never past the bound
        # UAV 2 is never heard by anybody
        out = _step(agents, t, [[out[1]], [out[0]], []])
        t += DT
    assert t >= PARAMS.deploy_wait_s  # it did wait for the missing member
    assert sorted(agents[0].plan_all) == [0, 1]
    assert sorted(agents[1].plan_all) == [0, 1]
    assert agents[2].mode == "init"  # heard nobody: nothing to plan with


def test_with_no_roster_size_the_first_uavs_heard_make_the_cluster() -> None:
    params = replace(PARAMS, team_size=0)
    agents = [FixedWingCoverageAgent(i, START[i, :2], params) for i in range(3)]
    out = _step(agents, 0.0, [[], [], []])
    _step(agents, DT, [[out[1]], [out[0]], []])
    assert agents[0].mode == "transit" and sorted(agents[0].plan_all) == [0, 1]
