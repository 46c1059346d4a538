"""Small agents and a world for the transport tests (importable by the agent processes, which are spawned)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.comms.network import Message, Network, NetworkParams
from masc.runtime import ArrayWorld


@dataclass(frozen=True)
class Position:
    x_m: float
    y_m: float


@dataclass(frozen=True)
class ToyReport:
    heard: int
    steps: int


@dataclass
class Gatherer:
    """Flies towards the mean of the positions it has heard; broadcasts its own; remembers how much it heard."""

    me: int
    gain: float = 0.2
    heard: int = 0
    steps: int = 0
    memory: dict[int, tuple[float, float]] = field(default_factory=dict)

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        for m in inbox:
            self.memory[m.sender] = (m.payload.x_m, m.payload.y_m)
            self.heard += 1
        self.steps += 1
        here = np.asarray(own[:2], dtype=float)
        if self.memory:
            target = np.mean(np.array(list(self.memory.values())), axis=0)
            cmd = self.gain * (target - here) + (sensed if sensed is not None else 0.0)
        else:
            cmd = np.zeros(2)
        return cmd, [Message(self.me, Position(float(here[0]), float(here[1])), t_sent=t)]

    def report(self) -> ToyReport:
        return ToyReport(self.heard, self.steps)


@dataclass
class Crasher(Gatherer):
    """A gatherer whose process dies (``os._exit``) when it acts at step ``at_step``."""

    at_step: int = 5

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        if self.steps == self.at_step:
            os._exit(3)
        return super().act(t, own, sensed, inbox)


@dataclass
class Raiser(Gatherer):
    """A gatherer whose ``act`` raises at step ``at_step``."""

    at_step: int = 5

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        if self.steps == self.at_step:
            raise ValueError("planner diverged")
        return super().act(t, own, sensed, inbox)


def toy_world(n: int, seed: int) -> tuple[ArrayWorld, Network]:
    """``n`` single integrators with noisy own-velocity sensing; a lossy, range-limited network."""
    rng = np.random.default_rng(seed)
    state = rng.uniform(-100.0, 100.0, (n, 2))
    noise = np.random.default_rng(seed + 1)

    def step(s: np.ndarray, c: np.ndarray, h: float, _rng: Any) -> np.ndarray:
        return s + h * c

    def sense(t: float, s: np.ndarray, i: int) -> np.ndarray:
        return noise.normal(0.0, 0.01, 2)

    def stack(cmds: list[Any]) -> np.ndarray:
        return np.array([np.zeros(2) if c is None else c for c in cmds])

    world = ArrayWorld(state, step, lambda s: s[:, :2], None, sense=sense, stack_commands=stack)
    net = Network(n, NetworkParams(range_m=150.0, loss_prob=0.2), rng=np.random.default_rng(seed + 2))
    return world, net
