"""Random mission instances (requests, two UAV types, obstacles, a CSG) for tests and the benchmark.

:func:`mission_instance` draws, in an ``area_m`` square (default 10 km):

* ``n_uav`` fixed-wing UAVs of two types by halves: FAST (25 m/s, fuel 0.004 /m) and SLOW (15 m/s, fuel
  0.002 /m), both with the foundation's yaw-rate limit (7.1 deg/s, so minimum turn radii v / r_max of about
  202 m and 121 m), start positions uniform at 150-250 m altitude, headings uniform;
* ``n_req`` requests: k = 1, 2, 3 with probabilities 0.5, 0.3, 0.2; earliest first visit ``U(0, 1800)`` s,
  latest ``earliest + U(300, 900)`` s; minimum duration ``U(60, 180)`` s; a fraction ``revisit_fraction``
  (default 0.3) with a maximum interval ``U(500, 800)`` s until ``earliest + U(1200, 2400)`` s; 15 % limited
  to one UAV type; value 100;
* ``n_obstacles`` rectangular obstacles of 300-900 m sides and 250-450 m heights (drawn first; UAV starts and
  request locations are kept 150 m clear of them), and the CSG at the area centre on the ground (obstacles
  300 m clear of it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from masc.tasking.links import Obstacle
from masc.tasking.requests import Fleet, Request
from masc.vehicles.limits import FixedWingLimits

if TYPE_CHECKING:
    from masc.scenario.tasking import TaskingScenario

UAV_TYPES = {"FAST": (25.0, 0.004), "SLOW": (15.0, 0.002)}


@dataclass(frozen=True)
class MissionInstance:
    fleet: Fleet
    requests: list[Request]
    obstacles: list[Obstacle]
    csg_xyz: tuple[float, float, float]
    area_m: float


def fleet_from(
    ids: list[int],
    types: list[str],
    xyz: np.ndarray,
    psi: np.ndarray,
    vel: np.ndarray,
    fuel: np.ndarray,
    avail: np.ndarray,
    yaw_rate_deg_s: np.ndarray | float | None = None,
) -> Fleet:
    """A :class:`Fleet` whose turn radii are ``v / yaw_rate_max`` (default the foundation's fixed-wing limit)."""
    lim = FixedWingLimits()
    yaw = np.broadcast_to(
        np.asarray(lim.yaw_rate_max_deg_s if yaw_rate_deg_s is None else yaw_rate_deg_s, float), (len(ids),)
    )
    radius = np.asarray(vel, float) / np.deg2rad(yaw)
    return Fleet(
        np.asarray(ids, dtype=np.int64),
        tuple(types),
        np.asarray(xyz, float).reshape(-1, 3),
        np.asarray(psi, float),
        np.asarray(vel, float),
        np.asarray(fuel, float),
        np.asarray(avail, float),
        radius,
    )


def mission_instance(
    n_uav: int = 20,
    n_req: int = 60,
    seed: int = 0,
    area_m: float = 10_000.0,
    revisit_fraction: float = 0.3,
    n_obstacles: int = 6,
) -> MissionInstance:
    """Draw an instance as the module docstring describes."""
    rng = np.random.default_rng(seed)
    obstacles: list[Obstacle] = []
    while len(obstacles) < n_obstacles:
        cx, cy = rng.uniform(0.1 * area_m, 0.9 * area_m, 2)
        w, h = rng.uniform(300, 900, 2)
        height = float(rng.uniform(250, 450))
        if abs(cx - area_m / 2) < w / 2 + 300 and abs(cy - area_m / 2) < h / 2 + 300:
            continue  # keep the CSG (area centre) 300 m clear
        obstacles.append(
            Obstacle(
                (
                    (cx - w / 2, cy - h / 2),
                    (cx + w / 2, cy - h / 2),
                    (cx + w / 2, cy + h / 2),
                    (cx - w / 2, cy + h / 2),
                ),
                height,
            )
        )
    from shapely.geometry import Point

    polys = [o.polygon.buffer(150.0) for o in obstacles]

    def free_xy() -> tuple[float, float]:
        while True:
            x, y = rng.uniform(0, area_m, 2)
            if not any(p.contains(Point(x, y)) for p in polys):
                return float(x), float(y)

    types = ["FAST" if (i + 1) / n_uav <= 0.5 else "SLOW" for i in range(n_uav)]
    vel = np.array([UAV_TYPES[t][0] for t in types])
    fuel = np.array([UAV_TYPES[t][1] for t in types])
    xy = np.array([free_xy() for _ in range(n_uav)]).reshape(-1, 2)
    xyz = np.c_[xy, rng.uniform(150, 250, n_uav)]
    psi = rng.uniform(-np.pi, np.pi, n_uav)
    fleet = fleet_from(list(range(1, n_uav + 1)), types, xyz, psi, vel, fuel, np.zeros(n_uav))
    reqs: list[Request] = []
    for r in range(n_req):
        k = int(rng.choice([1, 2, 3], p=[0.5, 0.3, 0.2]))
        e = float(rng.uniform(0, 1800))
        lat = e + float(rng.uniform(300, 900))
        d = float(rng.uniform(60, 180))
        revisit = rng.random() < revisit_fraction
        interval = float(rng.uniform(500, 800)) if revisit else None
        horizon = e + float(rng.uniform(1200, 2400)) if revisit else None
        only = rng.random() < 0.15
        ut = (str(rng.choice(list(UAV_TYPES))),) if only else None
        x, y = free_xy()
        reqs.append(
            Request(
                id=r + 1,
                xyz=(float(x), float(y), 200.0),
                k=k,
                earliest_s=round(e, 1),
                latest_s=round(lat, 1),
                duration_s=round(d, 1),
                interval_s=None if interval is None else round(interval, 1),
                horizon_s=None if horizon is None else round(horizon, 1),
                uav_types=ut,
            )
        )
    return MissionInstance(fleet, reqs, obstacles, (area_m / 2, area_m / 2, 10.0), area_m)


def to_scenario(
    inst: MissionInstance,
    loss: float = 0.0,
    seed: int = 0,
    links_range_m: float = 5000.0,
    csg_range_m: float = 3000.0,
    window_s: float | None = 900.0,
    travel: str = "dubins",
    max_depth: int = 15,
    replan_events: list[dict[str, Any]] | None = None,
    verify_variations: bool = False,
) -> TaskingScenario:
    """A tasking scenario (mission sections filled) for an instance: what ``masc tasking run`` would read."""
    from masc.scenario.tasking import TaskingScenario

    f = inst.fleet
    a = inst.area_m
    data: dict[str, Any] = {
        "kind": "tasking",
        "name": f"mission instance: {f.n} UAVs, {len(inst.requests)} requests",
        "seed": seed,
        "world": {"x_min_m": 0.0, "x_max_m": a, "y_min_m": 0.0, "y_max_m": a, "z_min_m": 0.0, "z_max_m": 600.0},
        "agent_types": {t: {"nom_vel_m_s": v, "fuel_per_m": fu} for t, (v, fu) in UAV_TYPES.items()},
        "compatibility": {},
        "agents": [
            {
                "id": int(f.ids[i]),
                "type": f.types[i],
                "x_m": float(f.xyz[i, 0]),
                "y_m": float(f.xyz[i, 1]),
                "z_m": float(f.xyz[i, 2]),
            }
            for i in range(f.n)
        ],
        "requests": [
            {
                "id": r.id,
                "x_m": r.xyz[0],
                "y_m": r.xyz[1],
                "z_m": r.xyz[2],
                "uavs_required": r.k,
                "earliest_first_visit_s": r.earliest_s,
                "latest_first_visit_s": r.latest_s,
                "min_duration_s": r.duration_s,
                "max_interval_s": r.interval_s,
                "revisit_until_s": r.horizon_s,
                "value": r.value,
                "uav_types": None if r.uav_types is None else list(r.uav_types),
            }
            for r in inst.requests
        ],
        "obstacles": [{"polygon_m": [list(v) for v in o.vertices], "height_m": o.height_m} for o in inst.obstacles],
        "csg": {
            "x_m": inst.csg_xyz[0],
            "y_m": inst.csg_xyz[1],
            "z_m": inst.csg_xyz[2],
            "range_m": csg_range_m,
            "window_s": window_s,
        },
        "links": {"range_m": links_range_m},
        "network": {"loss_prob": loss},
        "mission": {
            "travel": travel,
            "max_depth": max_depth,
            "verify_variations": verify_variations,
            "headings_deg": {int(f.ids[i]): float(np.degrees(f.psi[i])) for i in range(f.n)},
        },
        "replan_events": replan_events or [],
    }
    return TaskingScenario.model_validate(data)
