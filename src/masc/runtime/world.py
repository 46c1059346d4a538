"""Worlds: what the loop steps, seen only through a few calls.

A world holds the vehicles (and whatever else it simulates: targets, wind, failures) and answers, for each
control step, what each agent's own state and sensors are, where every vehicle is (for the network), and how the
vehicles move under the agents' commands. A vehicle model in the simulator, a USARSim server or a MAVLink
autopilot is one more world behind the same calls; the loop never changes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

VehicleStep = Callable[[np.ndarray, np.ndarray, float, Any], np.ndarray]
"""``(states (n, k), commands (n, c), dt, rng) -> states``: a vehicle model with its parameters bound
(``rng`` is ``None`` for a world whose vehicles are deterministic)."""


class World(Protocol):
    """The loop's view of a world of ``n`` vehicles."""

    n: int

    def begin_step(self, k: int, t: float) -> None:
        """World events at step ``k`` (time ``t``, s) before anyone senses: failures, wind, target motion."""
        ...

    def own(self, i: int) -> Any:
        """Vehicle ``i``'s own state as its agent receives it (a copy: the agent cannot change the world)."""
        ...

    def sense(self, t: float, i: int) -> Any:
        """What vehicle ``i``'s own sensors measure at ``t``."""
        ...

    def positions(self) -> np.ndarray:
        """(n, 2 or 3) positions, m, for the network model (the only other code that sees every position)."""
        ...

    def apply(self, commands: list[Any], dt: float) -> None:
        """Advance the world by one control period ``dt`` (s) under the agents' commands (``None``: no agent)."""
        ...


class ArrayWorld:
    """A world of vehicles whose states are the rows of one array, stepped by a pure vectorised model.

    Parameters
    ----------
    state : (n, k) initial vehicle states
    vehicle_step : the model, parameters bound; it advances ``substeps`` times by ``dt / substeps`` per step
    positions : maps states to (n, 2 or 3) positions
    rng : the model's generator, or ``None`` when the model is deterministic
    sense : own-sensor model ``(t, state, i) -> sensed``; default: nothing sensed
    stack_commands : turns the list of agents' commands into the (n, c) array the model takes
    events : world events ``(k, t, state) -> state`` at the start of step k (failures, wind changes)
    substeps : vehicle-model steps per control step
    """

    def __init__(
        self,
        state: np.ndarray,
        vehicle_step: VehicleStep,
        positions: Callable[[np.ndarray], np.ndarray],
        rng: np.random.Generator | None,
        sense: Callable[[float, np.ndarray, int], Any] | None = None,
        stack_commands: Callable[[list[Any]], np.ndarray] = np.asarray,
        events: Callable[[int, float, np.ndarray], np.ndarray] | None = None,
        substeps: int = 1,
    ) -> None:
        if substeps < 1:
            raise ValueError(f"substeps must be >= 1, got {substeps}")
        self.state = state
        self.n = int(state.shape[0])
        self._step = vehicle_step
        self._positions = positions
        self._rng = rng
        self._sense = sense
        self._stack = stack_commands
        self._events = events
        self.substeps = substeps
        self.last_commands: np.ndarray | None = None

    def begin_step(self, k: int, t: float) -> None:
        if self._events is not None:
            self.state = self._events(k, t, self.state)

    def own(self, i: int) -> np.ndarray:
        return self.state[i].copy()

    def sense(self, t: float, i: int) -> Any:
        return self._sense(t, self.state, i) if self._sense is not None else None

    def positions(self) -> np.ndarray:
        return self._positions(self.state)

    def apply(self, commands: list[Any], dt: float) -> None:
        cmd = self._stack(commands)
        h = dt / self.substeps
        for _ in range(self.substeps):
            self.state = self._step(self.state, cmd, h, self._rng)
        self.last_commands = cmd


class StaticWorld:
    """A world whose vehicles stay where they are: the loop runs rounds of an exchange, not a flight.

    Planning rounds (CBBA's consensus and bundle phases, a flood of reports) happen before anyone moves: step k
    is round k, the network links come from the fixed ``positions`` (n, 2 or 3), each agent's own state is its
    own position, and the agents' commands (``None`` for a planner) move nothing.
    """

    def __init__(self, positions: np.ndarray) -> None:
        self._xyz = np.asarray(positions, dtype=float)
        self.n = int(self._xyz.shape[0])

    def begin_step(self, k: int, t: float) -> None:
        return None

    def own(self, i: int) -> np.ndarray:
        return self._xyz[i].copy()

    def sense(self, t: float, i: int) -> None:
        return None

    def positions(self) -> np.ndarray:
        return self._xyz

    def apply(self, commands: list[Any], dt: float) -> None:
        return None
