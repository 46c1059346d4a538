"""Conformance checks for models and agents plugged into MASC (in the spirit of PettingZoo's API test).

Call these from your own tests on any vehicle model, agent node or toolbox you write:

* :func:`check_vehicle_model` -- a pure ``step(state, command, dt, rng) -> state``: same shape out, inputs not
  mutated, same result for the same generator seed, finite values.
* :func:`check_agent_node` -- ``act(t, own, sensed, inbox) -> (command, outbox)``: the outbox is a list of
  :class:`~masc.comms.Message` sent under the agent's own id, inputs not mutated, two fresh nodes fed the same
  inputs decide the same, and a node pickled half-way with its inputs and outputs pickled (as when it runs as its
  own process, ``runtime.transport: zenoh``) decides the same again.
* :func:`check_toolbox_determinism` -- two runs of a scenario with the same seed give the same metrics
  (timing keys excepted).

Each raises :class:`AssertionError` with a message saying which rule failed.
"""

from __future__ import annotations

import copy
import dataclasses
import pickle
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from masc.comms.network import Message
from masc.sim.registry import is_timing_metric


def _equal(a: Any, b: Any) -> bool:
    if dataclasses.is_dataclass(a) and dataclasses.is_dataclass(b) and not isinstance(a, type):
        if type(a) is not type(b):
            return False
        # fields with compare=False are caches derived from the others (a beacon's predicted track)
        return all(_equal(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a) if f.compare)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float) and np.isnan(a) and np.isnan(b):
        return True
    return bool(a == b)


def check_vehicle_model(
    step: Callable[[np.ndarray, np.ndarray, float, np.random.Generator], np.ndarray],
    state: np.ndarray,
    command: np.ndarray,
    dt: float = 0.1,
    steps: int = 50,
    seed: int = 0,
) -> None:
    """Check the vehicle-model contract on ``steps`` steps from ``state`` under a constant ``command``."""
    runs = []
    for _ in range(2):
        rng = np.random.default_rng(seed)
        s = np.array(state, dtype=float, copy=True)
        for k in range(steps):
            before_s, before_c = s.copy(), np.array(command, copy=True)
            out = step(s, command, dt, rng)
            assert np.array_equal(s, before_s), f"step {k}: the model mutated its input state"
            assert np.array_equal(command, before_c), f"step {k}: the model mutated its command"
            assert out.shape == s.shape, f"step {k}: state shape changed from {s.shape} to {out.shape}"
            assert np.all(np.isfinite(out)), f"step {k}: non-finite state"
            s = out
        runs.append(s)
    assert np.array_equal(runs[0], runs[1]), "the model is not deterministic for a fixed generator seed"


def check_agent_node(
    make_node: Callable[[], Any],
    agent_id: int,
    inputs: Sequence[tuple[float, Any, Any, list[Message]]],
) -> None:
    """Feed the same sequence of ``(t, own, sensed, inbox)`` to two fresh nodes and check the contract."""
    decisions: list[list[tuple[Any, list[Message]]]] = []
    for _ in range(2):
        node = make_node()
        got = []
        for k, (t, own, sensed, inbox) in enumerate(inputs):
            own_copy, sensed_copy, inbox_copy = copy.deepcopy(own), copy.deepcopy(sensed), list(inbox)
            result = node.act(t, own, sensed, inbox)
            assert isinstance(result, tuple) and len(result) == 2, f"input {k}: act must return (command, outbox)"
            command, outbox = result
            assert isinstance(outbox, list), f"input {k}: the outbox must be a list of Message"
            for m in outbox:
                assert isinstance(m, Message), f"input {k}: outbox holds {type(m).__name__}, not Message"
                assert m.sender == agent_id, f"input {k}: message sent as {m.sender}, not as itself ({agent_id})"
            assert _equal(own, own_copy), f"input {k}: the node mutated its own-state input"
            assert _equal(sensed, sensed_copy), f"input {k}: the node mutated its sensed input"
            assert len(inbox) == len(inbox_copy), f"input {k}: the node mutated its inbox"
            got.append((copy.deepcopy(command), [copy.copy(m) for m in outbox]))
        decisions.append(got)
    for k, (a, b) in enumerate(zip(*decisions, strict=True)):
        assert _equal(a[0], b[0]), f"input {k}: two fresh nodes gave different commands"
        assert _equal([m.payload for m in a[1]], [m.payload for m in b[1]]), f"input {k}: different messages"
    _check_travels(make_node, inputs, decisions[0])


def _check_travels(
    make_node: Callable[[], Any],
    inputs: Sequence[tuple[float, Any, Any, list[Message]]],
    reference: list[tuple[Any, list[Message]]],
) -> None:
    """A node that is pickled half-way (as to its own OS process), fed pickled inputs and read through pickled
    outputs (as over a transport) decides what a node that stays in process decides."""
    node = make_node()
    half = len(inputs) // 2
    for k, item in enumerate(inputs):
        if k == half:
            try:
                node = pickle.loads(pickle.dumps(node, protocol=pickle.HIGHEST_PROTOCOL))
            except Exception as err:
                raise AssertionError(
                    f"the node cannot be pickled, so it cannot run as its own process: {err}"
                ) from None
        t, own, sensed, inbox = pickle.loads(pickle.dumps(item, protocol=pickle.HIGHEST_PROTOCOL))
        command, outbox = pickle.loads(pickle.dumps(node.act(t, own, sensed, inbox), protocol=pickle.HIGHEST_PROTOCOL))
        want_command, want_outbox = reference[k]
        assert _equal(command, want_command), f"input {k}: a node that travelled by pickle gave another command"
        assert _equal([m.payload for m in outbox], [m.payload for m in want_outbox]), (
            f"input {k}: a node that travelled by pickle sent other messages"
        )


def strip_timing(metrics: dict[str, Any]) -> dict[str, Any]:
    """Metrics without the keys that measure the machine rather than the run."""
    return {k: v for k, v in metrics.items() if not is_timing_metric(k)}


def check_toolbox_determinism(toolbox: Any, scenario: Any, seed: int = 1) -> dict[str, Any]:
    """Run ``scenario`` twice with ``seed``; the metrics (timing keys excepted) must be identical."""
    from masc.sim.registry import RunOptions, execute

    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(2):
            _, metrics = execute(toolbox, scenario, Path(tmp) / f"run{i}", RunOptions(seed=seed))
            results.append(strip_timing(metrics))
    differ = sorted(
        k for k in results[0].keys() | results[1].keys() if not _equal(results[0].get(k), results[1].get(k))
    )
    assert not differ, f"two runs with the same seed gave different metrics: {differ}"
    return results[0]
