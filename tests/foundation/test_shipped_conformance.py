"""Every shipped agent node passes the agent contract on the inputs it really gets, and every shipped toolbox
is deterministic for a seed (the conformance checks of :mod:`masc.testing`, run on our own code)."""

from __future__ import annotations

import copy
import importlib
from collections.abc import Callable
from typing import Any

import pytest

from masc.runtime import loop as runtime_loop
from masc.runtime import transport as runtime_transport
from masc.sim.registry import discover, load_packaged_scenario
from masc.testing import check_agent_node, check_toolbox_determinism

STEPS = 40


def _uncopyable(obj: Any, shared: dict[int, Any], depth: int = 0) -> None:
    """Collect into ``shared`` the parts of ``obj`` that refuse to be deep-copied, looking inside the objects
    that hold them (a guarded agent holds its planner, which holds the shared map) so that only those parts
    are shared and the rest of every node is copied."""
    for value in vars(obj).values():
        try:
            copy.deepcopy(value, dict(shared))
            continue
        except Exception:  # noqa: BLE001 - any object that refuses to be copied is shared
            pass
        if depth < 3 and hasattr(value, "__dict__"):
            _uncopyable(value, shared, depth + 1)
            try:
                copy.deepcopy(value, dict(shared))
                continue
            except Exception:  # noqa: BLE001
                pass
        shared[id(value)] = value


def _pristine(agent: Any) -> Any:
    """A deep copy of a node before it has acted; what cannot be copied (a shared a-priori map with prepared
    geometries) is shared, as every node of a run shares it."""
    shared: dict[int, Any] = {}
    _uncopyable(agent, shared)
    return copy.deepcopy(agent, shared)


def _capture(monkeypatch: pytest.MonkeyPatch) -> list[tuple[Any, list[tuple]]]:
    """Patch the runner's loop: keep a pristine copy of every agent and record the inputs of its acts."""
    captured: list[tuple[Any, list[tuple]]] = []
    real = runtime_loop.run_loop

    def loop(world: Any, agents: Any, network: Any, dt: float, n_steps: int, hooks: Any = None) -> Any:
        for agent in agents:
            inputs: list[tuple] = []
            captured.append((_pristine(agent), inputs))
            act = agent.act

            def recording(t: float, own: Any, sensed: Any, inbox: list, act: Callable = act, log: list = inputs) -> Any:
                log.append((t, copy.deepcopy(own), copy.deepcopy(sensed), list(inbox)))
                return act(t, own, sensed, inbox)

            agent.act = recording
        return real(world, agents, network, dt, min(n_steps, STEPS), hooks)

    # the runners take their loop from the scenario's runtime.transport (in process by default)
    monkeypatch.setitem(runtime_transport._FACTORIES, "inprocess", lambda settings: loop)
    return captured


# (runner module, shipped scenario file, toolbox): every agent node class that ships, on a real scenario
CASES = {
    "formation": ("masc.formation.runner", "formation.yaml", "formation"),
    "formation-wind": ("masc.formation.runner", "formation-wind.yaml", "formation"),
    "coverage": ("masc.coverage.runner", "coverage.yaml", "coverage"),
    "coverage-matlab": ("masc.coverage.runner", "coverage-matlab.yaml", "coverage"),
    "search": ("masc.search.runner", "search.yaml", "search"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_shipped_agent_nodes_keep_the_contract(case: str, monkeypatch: pytest.MonkeyPatch) -> None:
    runner, scenario_file, toolbox = CASES[case]
    captured = _capture(monkeypatch)
    sc = load_packaged_scenario(scenario_file, discover()[toolbox].scenario_model)
    importlib.import_module(runner).simulate(sc)
    assert captured, "the runner did not run the loop"
    kinds = set()
    for i, (pristine, inputs) in enumerate(captured):
        assert len(inputs) > 5, f"agent {i} acted only {len(inputs)} times"
        check_agent_node(lambda p=pristine: _pristine(p), i, inputs)
        kinds.add(type(pristine).__name__)
    assert kinds


# coverage's own suite runs the same check on its default (tests/airnet/test_runs.py::test_same_seed_same_metrics)
@pytest.mark.parametrize("name", sorted(set(discover()) - {"coverage"}))
def test_shipped_toolboxes_are_deterministic(name: str) -> None:
    tb = discover()[name]
    sc = tb.load_default()
    if tb.shorten is not None:
        sc = tb.shorten(sc)
    metrics = check_toolbox_determinism(tb, sc, seed=3)
    assert metrics, f"{name}: no metrics"
