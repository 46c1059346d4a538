"""The lockstep loop over zenoh: the in-process loop's results, faults as failures, no process left behind."""

from __future__ import annotations

import multiprocessing as mp
from typing import Any

import numpy as np
import pytest

pytest.importorskip("zenoh")

from toy_agents import Crasher, Gatherer, Raiser, toy_world  # noqa: E402

from masc.runtime import Hooks, run_loop  # noqa: E402
from masc.runtime.loop import LoopFn, LoopResult  # noqa: E402
from masc.runtime.transport import TransportUnavailable, transport_loop  # noqa: E402
from masc.transports.lockstep import LockstepSettings, lockstep_loop  # noqa: E402
from masc.transports.session import TransportError  # noqa: E402

FAST = LockstepSettings(step_timeout_s=20.0, start_timeout_s=60.0)


def _run(loop: LoopFn, agents: list[Any], steps: int = 30, stop_at: int | None = None) -> tuple[Any, ...]:
    world, net = toy_world(len(agents), seed=7)
    states: list[np.ndarray] = []
    reports: list[list[Any]] = []
    hooks = Hooks(
        record=lambda k, t, c: states.append(world.state.copy()),
        reports=lambda k, t, r: reports.append(r),
        stop=None if stop_at is None else (lambda k, t: k + 1 == stop_at),
    )
    result: LoopResult = loop(world, agents, net, 0.5, steps, hooks)
    return result, np.array(states), reports, net


def test_lockstep_gives_the_in_process_run_and_the_agents_final_memory() -> None:
    ref_agents = [Gatherer(i) for i in range(3)]
    ref = _run(run_loop, ref_agents, steps=30, stop_at=25)
    agents = [Gatherer(i) for i in range(3)]
    got = _run(lockstep_loop(FAST), agents, steps=30, stop_at=25)
    assert got[0] == ref[0] and got[0].stopped and got[0].steps == 25
    np.testing.assert_array_equal(got[1], ref[1])  # every state of every step, bit for bit
    assert got[2] == ref[2]  # the typed reports of every step
    assert got[3].stats.messages_sent == ref[3].stats.messages_sent and got[3].stats.dropped == ref[3].stats.dropped
    # the world process's agent objects end with the memory the agent processes ended with
    assert [a.steps for a in agents] == [25, 25, 25]
    assert [vars(a) == vars(b) for a, b in zip(agents, ref_agents, strict=True)] == [True, True, True]
    assert mp.active_children() == []


def test_a_dead_or_raising_agent_process_is_a_failure_and_the_run_goes_on() -> None:
    agents = [Gatherer(0), Crasher(1, at_step=4), Raiser(2, at_step=9), Gatherer(3)]
    result, states, reports, net = _run(lockstep_loop(FAST), agents, steps=20)
    assert result.steps == 20 and not result.stopped
    faults = {f.agent: f for f in result.faults}
    assert sorted(faults) == [1, 2]
    assert faults[1].step == 4 and "exited with code 3" in faults[1].reason
    assert faults[2].step == 9 and "ValueError: planner diverged" in faults[2].reason
    assert net.alive.tolist() == [True, False, False, True]
    # a failed agent reports nothing and its vehicle gets no command (the toy world stops it) from its step on
    assert reports[4][1] is None and reports[3][1] is not None and reports[9][2] is None
    np.testing.assert_array_equal(states[5:, 1], np.repeat(states[4:5, 1], 15, axis=0))
    assert [a.steps for a in (agents[0], agents[3])] == [20, 20]
    assert mp.active_children() == []


def test_an_agent_that_cannot_travel_is_refused_before_any_process_starts() -> None:
    agents: list[Any] = [Gatherer(0), Gatherer(1)]
    agents[1].memory = {0: lambda: None}  # a lambda does not pickle
    with pytest.raises(TransportError, match="agent 1 \\(Gatherer\\) cannot be sent"):
        _run(lockstep_loop(FAST), agents, steps=3)
    assert mp.active_children() == []


def test_transports_are_found_by_name() -> None:
    assert transport_loop("inprocess") is run_loop
    assert callable(transport_loop("zenoh", {"step_timeout_s": 5.0}))
    with pytest.raises(TransportUnavailable, match="'carrier-pigeon' is not available"):
        transport_loop("carrier-pigeon")
    with pytest.raises(ValueError, match="unknown zenoh settings"):
        transport_loop("zenoh", {"step_timeout": 5.0})
