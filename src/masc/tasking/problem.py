"""The task-allocation problem as arrays: N agents, M tasks, compatibility, bundle depth.

Symbols (Choi, Brunet & How 2009; the MIT CBBA release) -> names:

==========================  =======================  ======================================
symbol                      name                     meaning
==========================  =======================  ======================================
N, M                        ``n_agents, n_tasks``    agents, tasks
L_t                         ``max_depth``            maximum bundle length (MAX_DEPTH)
p_i                         ``agent_xyz`` (N, 3)     start position of agent i, m
v_i                         ``nom_vel`` (N,)         cruise speed, m/s
a_i                         ``avail`` (N,)           availability time, s
f_i                         ``fuel`` (N,)            fuel penalty per metre
q_j                         ``task_xyz`` (M, 3)      task position, m
c_j                         ``value`` (M,)           task reward
[s_j, e_j]                  ``start, end`` (M,)      earliest and latest *start* time, s
d_j                         ``duration`` (M,)        service duration, s
lambda_j                    ``lam`` (M,)             reward discount, 1/s
CM                          ``compat`` (N, M)        agent i may service task j
==========================  =======================  ======================================

Distances are precomputed once: ``dist_at`` (N, M) agent start -> task and ``dist_tt`` (M, M) task -> task.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(len(a), len(b)) Euclidean distances, ``sqrt((dx^2 + dy^2) + dz^2)`` summed left to right.

    The fixed order makes every distance the one a scalar ``math.sqrt(dx**2 + dy**2 + dz**2)`` gives (so
    a plain-Python CBBA finds bitwise-equal times), and ``dist_tt`` symmetric bit for bit.
    """
    p = np.asarray(a, float)
    q = np.asarray(b, float)
    out = np.zeros((p.shape[0], q.shape[0]))
    with np.errstate(invalid="ignore", over="ignore"):  # non-finite input is refused where it is used
        for k in range(p.shape[1]):
            d = p[:, None, k] - q[None, :, k]
            out += d * d
        return np.sqrt(out)


@dataclass(frozen=True)
class Problem:
    """A CBBA instance. Arrays are read-only after construction."""

    agent_ids: np.ndarray
    agent_types: tuple[str, ...]
    agent_xyz: np.ndarray
    nom_vel: np.ndarray
    avail: np.ndarray
    fuel: np.ndarray
    task_ids: np.ndarray
    task_types: tuple[str, ...]
    task_xyz: np.ndarray
    value: np.ndarray
    start: np.ndarray
    end: np.ndarray
    duration: np.ndarray
    lam: np.ndarray
    compat: np.ndarray
    max_depth: int
    dist_at: np.ndarray = field(init=False, repr=False)
    dist_tt: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        n, m = len(self.agent_ids), len(self.task_ids)
        for name, arr, shape in (
            ("agent_xyz", self.agent_xyz, (n, 3)),
            ("task_xyz", self.task_xyz, (m, 3)),
            ("compat", self.compat, (n, m)),
        ):
            if np.shape(arr) != shape:
                raise ValueError(f"{name} must have shape {shape}, got {np.shape(arr)}")
        if self.max_depth < 1:
            raise ValueError("max_depth must be >= 1")
        _check_inputs(self)
        object.__setattr__(self, "dist_at", _distances(self.agent_xyz, self.task_xyz))
        object.__setattr__(self, "dist_tt", _distances(self.task_xyz, self.task_xyz))
        for name in (
            "agent_xyz",
            "nom_vel",
            "avail",
            "fuel",
            "task_xyz",
            "value",
            "start",
            "end",
            "duration",
            "lam",
            "compat",
            "dist_at",
            "dist_tt",
            "agent_ids",
            "task_ids",
        ):
            arr = np.array(getattr(self, name))
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def local(self, agent: int) -> Problem:
        """The part of the problem agent ``agent`` knows: its own row of the agent arrays and every task."""
        sl = slice(agent, agent + 1)
        return Problem(
            agent_ids=self.agent_ids[sl],
            agent_types=self.agent_types[sl],
            agent_xyz=self.agent_xyz[sl],
            nom_vel=self.nom_vel[sl],
            avail=self.avail[sl],
            fuel=self.fuel[sl],
            task_ids=self.task_ids,
            task_types=self.task_types,
            task_xyz=self.task_xyz,
            value=self.value,
            start=self.start,
            end=self.end,
            duration=self.duration,
            lam=self.lam,
            compat=self.compat[sl],
            max_depth=self.max_depth,
        )

    @property
    def n_agents(self) -> int:
        return len(self.agent_ids)

    @property
    def n_tasks(self) -> int:
        return len(self.task_ids)


_LOWER_BOUNDS = {"nom_vel": (0.0, True), "avail": (0.0, False), "fuel": (0.0, False), "duration": (0.0, False)}
_LOWER_BOUNDS["lam"] = (0.0, False)


def _check_inputs(p: Problem) -> None:
    """Refuse what would give an impossible schedule: non-finite numbers, negative durations, speeds <= 0.

    A NaN compares false with everything, so a NaN start time or position silently drops a task; an infinite
    discount or speed makes scores NaN. Every number must be finite (``end`` may be ``+inf``: no expiry).
    ``end < start`` stays allowed: such a task is infeasible, and scored so (replanning produces them).
    """
    for name in ("agent_xyz", "nom_vel", "avail", "fuel", "task_xyz", "value", "start", "end", "duration", "lam"):
        arr = np.asarray(getattr(p, name), dtype=float)
        finite = np.isfinite(arr) | ((arr == np.inf) if name == "end" else False)
        if not np.all(finite):
            idx = tuple(int(i) for i in np.argwhere(~finite)[0])
            raise ValueError(f"{name}{list(idx)} must be a finite number, got {arr[idx]}")
        if name in _LOWER_BOUNDS:
            low, strict = _LOWER_BOUNDS[name]
            bad = arr <= low if strict else arr < low
            if np.any(bad):
                idx = tuple(int(i) for i in np.argwhere(bad)[0])
                raise ValueError(f"{name}{list(idx)} must be {'>' if strict else '>='} {low:g}, got {arr[idx]}")


def make_problem(
    agent_xyz: np.ndarray,
    task_xyz: np.ndarray,
    compat: np.ndarray,
    max_depth: int = 3,
    *,
    nom_vel: np.ndarray | float = 2.0,
    avail: np.ndarray | float = 0.0,
    fuel: np.ndarray | float = 1.0,
    value: np.ndarray | float = 100.0,
    start: np.ndarray | float = 0.0,
    end: np.ndarray | float = 3000.0,
    duration: np.ndarray | float = 200.0,
    lam: np.ndarray | float = 0.1,
    agent_types: tuple[str, ...] | None = None,
    task_types: tuple[str, ...] | None = None,
) -> Problem:
    """Build a :class:`Problem` from arrays (scalars broadcast); ids are 1..N and 1..M as in the MIT code."""
    a = np.atleast_2d(np.asarray(agent_xyz, float))
    t = np.asarray(task_xyz, float).reshape(-1, 3)
    n, m = a.shape[0], t.shape[0]

    def vec(x: np.ndarray | float, k: int) -> np.ndarray:
        return np.broadcast_to(np.asarray(x, float), (k,)).copy()

    return Problem(
        agent_ids=np.arange(1, n + 1),
        agent_types=agent_types or tuple("A" for _ in range(n)),
        agent_xyz=a,
        nom_vel=vec(nom_vel, n),
        avail=vec(avail, n),
        fuel=vec(fuel, n),
        task_ids=np.arange(1, m + 1),
        task_types=task_types or tuple("T" for _ in range(m)),
        task_xyz=t,
        value=vec(value, m),
        start=vec(start, m),
        end=vec(end, m),
        duration=vec(duration, m),
        lam=vec(lam, m),
        compat=np.broadcast_to(np.asarray(compat, bool), (n, m)).copy(),
        max_depth=int(max_depth),
    )
