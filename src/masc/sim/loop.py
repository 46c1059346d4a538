"""The one run loop shared by every toolbox.

Each control step k (time ``t = k * dt``) does, in this order::

    sense    sensed_i = sense(t, world_state, i)          what agent i's own sensors measure
    act      command_i, outbox_i = agent_i.act(t, own_i, sensed_i, inbox_i)
    deliver  network.send(k, outboxes, positions)         inbox_i for step k+1 (+ delay) decided now
    step     world_state = vehicle_step(...)  x substeps   pure vehicle model, many vehicles at once
    record   recorder(k, t, world_state, commands)

An agent node sees only ``own`` (its own vehicle state), ``sensed`` (its sensors) and ``inbox`` (messages that
the network delivered to it). It never receives the world or another agent's object: decentralisation by
construction. The same node code can run as its own process over a middleware.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from masc.comms.network import Message, Network

ProgressFn = Callable[[float], None]


class AgentNode(Protocol):
    """The contract of an agent: a pure decision from what it could know, plus its own memory."""

    def act(self, t: float, own: Any, sensed: Any, inbox: list[Message]) -> tuple[Any, list[Message]]:
        """Return this step's command for its own vehicle and the messages to send."""
        ...


VehicleStep = Callable[[np.ndarray, np.ndarray, float, np.random.Generator], np.ndarray]
"""``(states (n, k), commands (n, c), dt, rng) -> states``: a vehicle model with its parameters bound."""


@dataclass
class LoopResult:
    steps: int
    final_state: np.ndarray


def run_loop(
    agents: Sequence[AgentNode],
    state: np.ndarray,
    vehicle_step: VehicleStep,
    positions: Callable[[np.ndarray], np.ndarray],
    network: Network,
    dt: float,
    n_steps: int,
    rng: np.random.Generator,
    sense: Callable[[float, np.ndarray, int], Any] | None = None,
    stack_commands: Callable[[list[Any]], np.ndarray] = np.asarray,
    record: Callable[[int, float, np.ndarray, np.ndarray], None] | None = None,
    before_step: Callable[[int, float, np.ndarray], np.ndarray] | None = None,
    substeps: int = 1,
    progress: ProgressFn | None = None,
) -> LoopResult:
    """Run ``n_steps`` control steps of sense -> act -> deliver -> step -> record.

    Parameters
    ----------
    agents : one node per vehicle, index = vehicle row in ``state``
    state : (n, k) initial vehicle states
    vehicle_step : pure model step with parameters bound
    positions : maps states to (n, 2 or 3) positions, for the network
    network : the only holder of every position
    dt : control period, s; the vehicle model advances ``substeps`` times by ``dt / substeps``
    sense : own-sensor model ``(t, state, i) -> sensed``; default: nothing sensed
    stack_commands : turns the list of agents' commands into the (n, c) array the model takes
    record : called after each step with ``(k, t_after, state, commands)``
    before_step : world events at step k (failures, wind changes), may return a modified state
    progress : called with the completed fraction, at most about 100 times
    """
    if n_steps < 0 or dt <= 0 or substeps < 1:
        raise ValueError("need n_steps >= 0, dt > 0 and substeps >= 1")
    n = len(agents)
    if state.shape[0] != n or network.n != n:
        raise ValueError("agents, state rows and network size must agree")
    h = dt / substeps
    report_every = max(1, n_steps // 100)
    for k in range(n_steps):
        t = k * dt
        if before_step is not None:
            state = before_step(k, t, state)
        inboxes = network.deliver(k)
        commands: list[Any] = []
        outboxes: list[list[Message]] = []
        for i, agent in enumerate(agents):
            if not network.alive[i]:
                commands.append(None)
                outboxes.append([])
                continue
            sensed = sense(t, state, i) if sense is not None else None
            cmd, out = agent.act(t, state[i].copy(), sensed, inboxes[i])
            commands.append(cmd)
            outboxes.append(out)
        network.send(k, outboxes, positions(state))
        cmd_array = stack_commands(commands)
        for _ in range(substeps):
            state = vehicle_step(state, cmd_array, h, rng)
        if record is not None:
            record(k, t + dt, state, cmd_array)
        if progress is not None and (k % report_every == 0 or k == n_steps - 1):
            progress((k + 1) / n_steps)
    return LoopResult(steps=n_steps, final_state=state)


class Recorder:
    """Collects per-step arrays and stacks them into a columnar time series.

    ``rec.add(t=..., x=array, ...)`` once per step; ``rec.arrays()`` gives ``{name: (T, ...) array}``.
    """

    def __init__(self) -> None:
        self._columns: dict[str, list[np.ndarray]] = {}

    def add(self, **values: Any) -> None:
        for key, val in values.items():
            self._columns.setdefault(key, []).append(np.asarray(val))

    def __len__(self) -> int:
        return max((len(v) for v in self._columns.values()), default=0)

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.stack(v) for k, v in self._columns.items()}
