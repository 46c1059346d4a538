"""Random instance families for tests and benchmarks.

* :func:`mit_like`: MainTestScript.m's generator in the seed's unit world (x in [-2, 2.5], y in [-1.5, 5.5],
  z in [0, 2] m): agents QUAD for ``n / N <= 1/2`` else CAR (2 m/s, fuel 1/m, z = 0), tasks TRACK for
  ``m / M <= 1/2`` else RESCUE (value 100, duration 200 / 600 s, lambda 0.1 /s), start ``U(0, spread_s)``,
  latest start = start + duration; QUAD services TRACK, CAR services RESCUE.
* :func:`uav_scale`: a 10 km x 10 km box, 100-400 m altitude; FIXEDWING (25 m/s, fuel 0.004 /m) services
  SURVEY, MULTIROTOR (12 m/s, fuel 0.002 /m) services SURVEY and INSPECT; SURVEY: value 100, 120 s, window
  10 min, lambda 0.002 /s; INSPECT: value 80, 60 s, window 5 min, lambda 0.005 /s; starts ``U(0, 1 h)``.
"""

from __future__ import annotations

import numpy as np

from masc.tasking.problem import Problem, make_problem


def mit_like(n: int, m: int, seed: int, depth: int = 3, spread_s: float = 100.0) -> Problem:
    """The MainTestScript.m family (``spread_s`` = 100 s as the script; larger spreads chain tasks)."""
    rng = np.random.default_rng(seed)
    a = np.c_[rng.uniform(-2.0, 2.5, n), rng.uniform(-1.5, 5.5, n), np.zeros(n)]
    t = np.c_[rng.uniform(-2.0, 2.5, m), rng.uniform(-1.5, 5.5, m), rng.uniform(0.0, 2.0, m)]
    at = np.where(np.arange(1, n + 1) / n <= 0.5, 0, 1)
    tt = np.where(np.arange(1, m + 1) / m <= 0.5, 0, 1)
    dur = np.where(tt == 0, 200.0, 600.0)
    st = rng.uniform(0.0, spread_s, m)
    return make_problem(
        a,
        t,
        at[:, None] == tt[None, :],
        depth,
        start=st,
        end=st + dur,
        duration=dur,
        agent_types=tuple("QUAD" if x == 0 else "CAR" for x in at),
        task_types=tuple("TRACK" if x == 0 else "RESCUE" for x in tt),
    )


def uav_scale(n: int, m: int, seed: int, depth: int = 3, fuel: bool = True) -> Problem:
    """UAV-scale family: 10 km box, tens of m/s, windows of minutes (see the module docstring).

    ``fuel=False`` sets the fuel penalties to 0 (the same draws otherwise).
    """
    rng = np.random.default_rng(seed)
    a = np.c_[rng.uniform(0, 10_000, n), rng.uniform(0, 10_000, n), rng.uniform(100, 400, n)]
    t = np.c_[rng.uniform(0, 10_000, m), rng.uniform(0, 10_000, m), rng.uniform(100, 400, m)]
    at = np.where(np.arange(1, n + 1) / n <= 0.5, 0, 1)  # 0 fixed-wing, 1 multirotor
    tt = np.where(np.arange(1, m + 1) / m <= 0.5, 0, 1)  # 0 survey, 1 inspect
    compat = (tt[None, :] == 0) | (at[:, None] == 1)
    dur = np.where(tt == 0, 120.0, 60.0)
    window = np.where(tt == 0, 600.0, 300.0)
    st = rng.uniform(0.0, 3600.0, m)
    return make_problem(
        a,
        t,
        compat,
        depth,
        nom_vel=np.where(at == 0, 25.0, 12.0),
        fuel=np.where(at == 0, 0.004, 0.002) if fuel else 0.0,
        value=np.where(tt == 0, 100.0, 80.0),
        start=st,
        end=st + window,
        duration=dur,
        lam=np.where(tt == 0, 0.002, 0.005),
        agent_types=tuple("FIXEDWING" if x == 0 else "MULTIROTOR" for x in at),
        task_types=tuple("SURVEY" if x == 0 else "INSPECT" for x in tt),
    )
