"""The conformance checker accepts correct models and agents and catches broken ones."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from masc.comms import Message
from masc.testing import check_agent_node, check_vehicle_model
from masc.vehicles import guidance


def test_guidance_model_conforms() -> None:
    params = guidance.GuidanceParams()
    s = guidance.initial_state(np.zeros(3), np.arange(3.0), 300.0, 14.4, 0.0)
    cmd = np.array([[16.0, 320.0, 1.0]] * 3)
    check_vehicle_model(lambda st, c, dt, rng: guidance.step(st, c, dt, params, rng), s, cmd)


def test_mutating_model_is_caught() -> None:
    def bad(state: np.ndarray, cmd: np.ndarray, dt: float, rng: np.random.Generator) -> np.ndarray:
        state += 1.0
        return state.copy()

    with pytest.raises(AssertionError, match="mutated its input state"):
        check_vehicle_model(bad, np.zeros((2, 3)), np.zeros((2, 3)))


def test_random_model_without_rng_is_caught() -> None:
    global_rng = np.random.default_rng()

    def bad(state: np.ndarray, cmd: np.ndarray, dt: float, rng: np.random.Generator) -> np.ndarray:
        return state + global_rng.normal(size=state.shape)

    with pytest.raises(AssertionError, match="not deterministic"):
        check_vehicle_model(bad, np.zeros((2, 3)), np.zeros((2, 3)))


class Echo:
    def __init__(self, me: int) -> None:
        self.me = me
        self.heard = 0

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        self.heard += len(inbox)
        return np.array([self.heard, t]), [Message(self.me, {"t": t})]


class Impostor(Echo):
    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        return None, [Message(self.me + 1, "spoofed")]


def test_agent_checks() -> None:
    inputs = [(0.1 * k, np.zeros(3), None, [Message(1, k)]) for k in range(5)]
    check_agent_node(lambda: Echo(0), 0, inputs)
    with pytest.raises(AssertionError, match="not as itself"):
        check_agent_node(lambda: Impostor(0), 0, inputs)
