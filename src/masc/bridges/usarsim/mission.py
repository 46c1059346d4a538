"""The control program: one controller connection per UAV schedule, flown together (the seed's start.bat).

Each :class:`UavAgent` owns a :class:`~masc.bridges.usarsim.client.UsarClient` (one connection = one robot),
a :class:`~masc.bridges.usarsim.controller.UavModel` and a
:class:`~masc.bridges.usarsim.controller.ScheduleFollower`. It INITs its AirRobot at the schedule's start, and on
every GroundTruth sends one DRIVE. Mission time is simulated time minus a common epoch, taken when every UAV has
reported its first pose (or after ``ready_timeout_s``). A lost connection is logged and, while
``reconnect_attempts`` last, re-opened with a new INIT at the last known pose; a UAV that cannot go on is marked
failed and the others carry on. The mission ends when every UAV is done or failed, or at a horizon past the
schedule's feasible end.

The view is a callback (``on_snapshot``) given :class:`AgentSnapshot` rows; the library never prints.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masc.bridges.usarsim.client import ClientConfig, ConnectionLost, UsarClient
from masc.bridges.usarsim.controller import Phase, ScheduleFollower, TaskOutcome, UavModel
from masc.bridges.usarsim.estimator import FilterParams
from masc.bridges.usarsim.frames import usar_to_world, world_to_usar
from masc.bridges.usarsim.kinematics import AirRobotLimits
from masc.bridges.usarsim.protocol import Init
from masc.bridges.usarsim.schedule import Schedule
from masc.bridges.usarsim.separation import separation_metrics
from masc.bridges.usarsim.server import ServerConfig, SimulatorServer
from masc.bridges.usarsim.world import MapSpec
from masc.core.errors import DeviceError

log = logging.getLogger(__name__)


SUMMARY_KEYS = (
    "tasks_reached",
    "tasks_total",
    "max_lateness_s",
    "max_arrival_error_m",
    "uavs_failed",
    "min_separation_m",
    "separation_violations",
    "disconnects",
    "mission_duration_s",
    "wall_time_s",
)
"""The metrics a mission's summary shows first (the CLI table and the UI page)."""


@dataclass(frozen=True)
class MissionConfig:
    """How to fly a mission.

    Attributes
    ----------
    host, port : the USARSim server; ``host`` None starts the simulator in-process (on ``port``, 0 = any free)
    time_scale, tick_hz : of the in-process simulator
    limits : AirRobot DRIVE limits (of the in-process simulator and of the controllers)
    arrive_tol_m : distance under which a task counts as arrived
    tolerance_m : arrival error under which a task counts as reached
    connect_timeout_s, connect_attempts : per connection attempt / attempts per (re)connect
    reconnect_attempts : reconnections a UAV may make after a lost connection
    ready_timeout_s : wall seconds to wait for every UAV's first pose
    snapshot_interval_s : wall seconds between view snapshots
    horizon_slack : the mission stops at ``(1 + slack) * feasible end + 30 s``
    map_spec : the in-process simulator's map (terrain, starts, sensors); None: flat, stock AirRobot sensors
    use_ground_truth : whether the controllers may use a GroundTruth sensor when the robot carries one
    filter_params : noise of the stock-sensor pose filter
    seed : seeds the in-process simulator's sensor noise
    safety_radius_m : Ra: pairs of UAVs closer than this are a loss of separation (counted, not avoided)
    """

    host: str | None = None
    port: int = 0
    time_scale: float = 1.0
    tick_hz: float = 10.0
    limits: AirRobotLimits = field(default_factory=AirRobotLimits)
    arrive_tol_m: float = 0.5
    tolerance_m: float = 1.0
    connect_timeout_s: float = 5.0
    connect_attempts: int = 3
    reconnect_attempts: int = 3
    ready_timeout_s: float = 10.0
    snapshot_interval_s: float = 0.5
    horizon_slack: float = 0.1
    map_spec: MapSpec | None = None
    use_ground_truth: bool = True
    filter_params: FilterParams = field(default_factory=FilterParams)
    seed: int = 0
    safety_radius_m: float = 20.0


@dataclass(frozen=True)
class AgentSnapshot:
    """One row of the live view."""

    agent_id: int
    name: str
    phase: str
    task_index: int
    n_tasks: int
    position_w: tuple[float, float, float] | None
    distance_m: float | None
    mission_time_s: float | None
    max_lateness_s: float
    disconnects: int
    note: str = ""


@dataclass
class AgentResult:
    """What one UAV did: its trajectory (mission time, world frame) and its task outcomes."""

    schedule: Schedule
    name: str
    outcomes: list[TaskOutcome]
    t_s: np.ndarray
    xyz_w: np.ndarray
    phase: str
    failure: str = ""
    disconnects: int = 0
    malformed_lines: int = 0
    drives_sent: int = 0
    truth_xyz_w: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    pose_source: str = ""

    @property
    def pose_errors_m(self) -> np.ndarray:
        """Distance between the controller's pose and the simulator's truth at each sample (empty without truth)."""
        if self.truth_xyz_w.shape[0] != self.xyz_w.shape[0] or not self.truth_xyz_w.size:
            return np.zeros(0)
        return np.asarray(np.linalg.norm(self.xyz_w - self.truth_xyz_w, axis=1))


@dataclass
class MissionResult:
    agents: list[AgentResult]
    tolerance_m: float
    time_scale: float
    mission_duration_s: float
    wall_time_s: float
    safety_radius_m: float = 20.0

    def tracks(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each UAV's (t (N,), xyz (N, 3)) in the world frame: the simulator's truth where the run has it."""
        return [(a.t_s, a.truth_xyz_w if a.truth_xyz_w.shape == a.xyz_w.shape else a.xyz_w) for a in self.agents]

    def separation(self) -> tuple[dict[str, Any], np.ndarray]:
        """The safety figures of the flown tracks and the losses of separation ((t, x, y) rows)."""
        return separation_metrics(self.tracks(), self.safety_radius_m)

    def metrics(self) -> dict[str, Any]:
        outs = [o for a in self.agents for o in a.outcomes]
        late = [o.lateness_s for o in outs if o.lateness_s is not None]
        errs = [o.arrival_error_m for o in outs if o.arrival_error_m is not None]
        pose_err = np.concatenate([a.pose_errors_m for a in self.agents]) if self.agents else np.zeros(0)
        true_errs = [o.true_arrival_error_m for o in outs if o.true_arrival_error_m is not None]
        truth: dict[str, Any] = {}
        if pose_err.size:
            truth = {
                "pose_error_median_m": float(np.median(pose_err)),
                "pose_error_p95_m": float(np.percentile(pose_err, 95)),
                "max_true_arrival_error_m": max(true_errs) if true_errs else None,
                "tasks_reached_true": sum(
                    o.true_arrival_error_m is not None
                    and o.true_arrival_error_m <= self.tolerance_m
                    and o.reached(math.inf)
                    for o in outs
                ),
            }
        return {
            "tasks_total": len(outs),
            "tasks_reached": sum(o.reached(self.tolerance_m) for o in outs),
            "max_lateness_s": max(late) if late else 0.0,
            "mean_lateness_s": float(np.mean(late)) if late else 0.0,
            "max_arrival_error_m": max(errs) if errs else None,
            "uavs_total": len(self.agents),
            "uavs_failed": sum(a.phase == Phase.FAILED for a in self.agents),
            "disconnects": sum(a.disconnects for a in self.agents),
            "malformed_lines": sum(a.malformed_lines for a in self.agents),
            "mission_duration_s": self.mission_duration_s,
            "time_scale": self.time_scale,
            "tolerance_m": self.tolerance_m,
            "pose_sources": sorted({a.pose_source for a in self.agents if a.pose_source}),
            **truth,
            **self.separation()[0],
        }


def feasible_end_s(s: Schedule, v_max_m_s: float) -> float:
    """End of the last service when flying at ``min(nom_vel, v_max)`` and starting each task no earlier than planned."""
    v = min(s.nom_vel_m_s, v_max_m_s)
    t, pos = s.avail_s, s.start_xyz_m
    for k in range(s.n_tasks):
        t = max(t + float(np.linalg.norm(s.task_xyz_m[k] - pos)) / v, float(s.start_times_s[k]))
        t += float(s.durations_s[k])
        pos = s.task_xyz_m[k]
    return t


class _Clock:
    def __init__(self) -> None:
        self.epoch_s: float | None = None
        self.ready = asyncio.Event()


TruthFn = Callable[[str, float], "tuple[float, float, float] | None"]
"""The simulator's true location of a robot at a simulated time (in-process simulator only; for scoring)."""


class UavAgent:
    """One UAV's controller connection (see module doc)."""

    def __init__(
        self, schedule: Schedule, cfg: MissionConfig, host: str, port: int, clock: _Clock, truth: TruthFn | None = None
    ) -> None:
        self.truth = truth
        self._truth: list[tuple[float, float, float]] = []
        self.schedule = schedule
        self.cfg = cfg
        self.clock = clock
        self.name = f"UAV{schedule.agent_id}"
        self.client = UsarClient(
            ClientConfig(
                host=host, port=port, connect_timeout_s=cfg.connect_timeout_s, connect_attempts=cfg.connect_attempts
            ),
            label=self.name,
        )
        self.model = UavModel(self.name, use_ground_truth=cfg.use_ground_truth)
        outcomes = [
            TaskOutcome(
                int(schedule.task_ids[k]),
                schedule.task_types[k],
                float(schedule.start_times_s[k]),
                float(schedule.durations_s[k]),
                float(schedule.window_start_s[k]),
                float(schedule.window_end_s[k]),
            )
            for k in range(schedule.n_tasks)
        ]
        self.follower = ScheduleFollower(
            world_to_usar(schedule.task_xyz_m).reshape(-1, 3),
            outcomes,
            cruise_m_s=schedule.nom_vel_m_s,
            avail_s=schedule.avail_s,
            limits=cfg.limits,
            arrive_tol_m=cfg.arrive_tol_m,
        )
        self.phase = Phase.CONNECTING
        self.failure = ""
        self.disconnects = 0
        self.drives = 0
        self.first_pose = asyncio.Event()
        self._t: list[float] = []
        self._xyz: list[tuple[float, float, float]] = []

    # ---------------------------------------------------------------------------------------------- running
    async def run(self) -> None:
        """Connect, INIT, and follow the schedule until cancelled; never raises (faults end in FAILED)."""
        reconnects_left = self.cfg.reconnect_attempts
        try:
            while True:
                try:
                    await self.client.connect()
                    init = self._init_message()
                    assert init.location is not None and init.rotation is not None
                    self.model.start_filter(init.location, init.rotation[2], self.cfg.filter_params)
                    await self.client.send(init)
                    if self.phase == Phase.CONNECTING:
                        self.phase = Phase.READY
                    await self._follow()
                except ConnectionLost as err:
                    self.disconnects += 1
                    why = str(err).removeprefix(f"{self.name}: ")
                    if self.phase == Phase.DONE:
                        log.info("%s: connection closed after the mission (%s)", self.name, why)
                        return
                    if reconnects_left <= 0:
                        self._fail(f"connection lost ({why}), no reconnection left")
                        return
                    reconnects_left -= 1
                    log.warning(
                        "%s: connection lost (%s); reconnecting, %d attempt(s) left", self.name, why, reconnects_left
                    )
                except DeviceError as err:
                    self._fail(str(err))
                    return
        except asyncio.CancelledError:
            raise
        except Exception as err:  # a bug must not bring the other UAVs down; log it with its traceback
            log.exception("%s: controller stopped by an unexpected error", self.name)
            self._fail(f"unexpected error: {err!r}")
        finally:
            await self.client.close()

    def _fail(self, reason: str) -> None:
        self.phase = Phase.FAILED
        self.failure = reason
        self.first_pose.set()
        log.error("%s: failed: %s", self.name, reason)

    def _init_message(self) -> Init:
        if self.model.location is not None:  # a reconnection: the robot comes back where it was
            return Init("USARBot.AirRobot", self.name, self.model.location, self.model.orientation)
        loc = world_to_usar(self.schedule.start_xyz_m)
        return Init("USARBot.AirRobot", self.name, (float(loc[0]), float(loc[1]), float(loc[2])), (0.0, 0.0, 0.0))

    async def _follow(self) -> None:
        while True:
            msg = await self.client.recv()
            if not self.model.on_message(msg):
                continue
            self.first_pose.set()
            assert self.model.location is not None and self.model.time_s is not None
            epoch = self.clock.epoch_s
            if epoch is None:
                continue
            if self.model.source == "filter" and self.model.updates < 2:
                continue  # the sensor period is known from the second pose on; a DRIVE needs it
            t = self.model.time_s - epoch
            self._t.append(t)
            self._xyz.append(self.model.location)
            if self.truth is not None:
                true = self.truth(self.name, self.model.time_s)
                self._truth.append(true if true is not None else self.model.location)
            drive = self.follower.command(t, self.model.location, self.model.yaw_rad, self.model.period_s)
            self.phase = self.follower.phase
            await self.client.send(drive)
            self.model.commanded(drive)
            self.drives += 1

    # ---------------------------------------------------------------------------------------------- view
    def snapshot(self) -> AgentSnapshot:
        pos_w = None
        dist = None
        if self.model.location is not None:
            p = usar_to_world(self.model.location)
            pos_w = (float(p[0]), float(p[1]), float(p[2]))
            if not self.follower.done:
                target = self.follower.targets[self.follower.index]
                dist = float(np.linalg.norm(target - np.asarray(self.model.location)))
        late = [o.lateness_s for o in self.follower.outcomes if o.lateness_s is not None]
        t = None if self.clock.epoch_s is None or self.model.time_s is None else self.model.time_s - self.clock.epoch_s
        return AgentSnapshot(
            self.schedule.agent_id,
            self.name,
            str(self.phase),
            self.follower.index,
            len(self.follower.outcomes),
            pos_w,
            dist,
            t,
            max(late) if late else 0.0,
            self.disconnects,
            self.failure,
        )

    def result(self) -> AgentResult:
        t = np.asarray(self._t, dtype=float)
        xyz = usar_to_world(np.asarray(self._xyz, dtype=float).reshape(-1, 3))
        truth_u = np.asarray(self._truth, dtype=float).reshape(-1, 3)
        truth = usar_to_world(truth_u) if truth_u.shape[0] == t.size and t.size else np.zeros((0, 3))
        if truth.size:
            for k, o in enumerate(self.follower.outcomes):
                if o.service_start_s is not None:
                    i = min(int(np.searchsorted(t, o.service_start_s - 1e-9)), t.size - 1)
                    o.true_arrival_error_m = float(np.linalg.norm(truth_u[i] - self.follower.targets[k]))
        return AgentResult(
            self.schedule,
            self.name,
            self.follower.outcomes,
            t,
            xyz,
            str(self.phase),
            self.failure,
            self.disconnects,
            self.client.malformed,
            self.drives,
            truth,
            self.model.source,
        )


SnapshotFn = Callable[[list[AgentSnapshot]], None]


async def run_mission_async(
    schedules: list[Schedule], cfg: MissionConfig, on_snapshot: SnapshotFn | None = None
) -> MissionResult:
    """Fly ``schedules`` (one connection each) against ``cfg.host`` or an in-process simulator.

    Raises
    ------
    DeviceError
        The in-process simulator cannot listen on ``cfg.port``.
    """
    started = time.perf_counter()
    server: SimulatorServer | None = None
    host, port = cfg.host, cfg.port
    truth: TruthFn | None = None
    if host is None:
        server = await SimulatorServer(
            ServerConfig.from_map(
                cfg.map_spec or MapSpec(),
                host="127.0.0.1",
                port=cfg.port,
                time_scale=cfg.time_scale,
                tick_hz=cfg.tick_hz,
                seed=cfg.seed,
            )
        ).start()
        host, port = "127.0.0.1", server.port
        sim = server

        def truth(name: str, t_s: float) -> tuple[float, float, float] | None:
            robot = sim.robots.get(name)
            return None if robot is None else robot.location_at(t_s)

    clock = _Clock()
    agents = [UavAgent(s, cfg, host, port, clock, truth) for s in schedules]
    tasks = [asyncio.create_task(a.run(), name=a.name) for a in agents]
    horizon = max((feasible_end_s(s, cfg.limits.linear_m_s) for s in schedules), default=0.0)
    horizon = horizon * (1.0 + cfg.horizon_slack) + 30.0
    wall_limit = horizon / cfg.time_scale * 2.0 + cfg.ready_timeout_s + 30.0
    try:
        with contextlib.suppress(TimeoutError):
            await asyncio.wait_for(asyncio.gather(*(a.first_pose.wait() for a in agents)), cfg.ready_timeout_s)
        times = [a.model.time_s for a in agents if a.model.time_s is not None]
        clock.epoch_s = max(times) if times else 0.0
        for a in agents:
            if a.model.time_s is None and a.phase != Phase.FAILED:
                log.warning("%s: no pose within %g s; it joins when it can", a.name, cfg.ready_timeout_s)
        loop_start = time.perf_counter()
        while True:
            if on_snapshot is not None:
                on_snapshot([a.snapshot() for a in agents])
            if all(a.phase in (Phase.DONE, Phase.FAILED) for a in agents):
                break
            mission_t = max((a.model.time_s - clock.epoch_s for a in agents if a.model.time_s is not None), default=0.0)
            if mission_t > horizon:
                log.warning("mission horizon of %.0f s reached; stopping", horizon)
                break
            if time.perf_counter() - loop_start > wall_limit:
                log.warning("mission wall-clock limit of %.0f s reached; stopping", wall_limit)
                break
            await asyncio.sleep(min(cfg.snapshot_interval_s, 0.1))
        if on_snapshot is not None:
            on_snapshot([a.snapshot() for a in agents])
    finally:
        for t in tasks:
            t.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
        if server is not None:
            await server.stop()
    results = [a.result() for a in agents]
    duration = max((float(r.t_s[-1]) for r in results if r.t_s.size), default=0.0)
    return MissionResult(
        results, cfg.tolerance_m, cfg.time_scale, duration, time.perf_counter() - started, cfg.safety_radius_m
    )


def run_mission(schedules: list[Schedule], cfg: MissionConfig, on_snapshot: SnapshotFn | None = None) -> MissionResult:
    """Synchronous wrapper of :func:`run_mission_async` (runs its own event loop)."""
    return asyncio.run(run_mission_async(schedules, cfg, on_snapshot))


def lateness_summary(result: MissionResult) -> list[dict[str, Any]]:
    """One row per task: UAV, task, planned/actual start, lateness, arrival error, reached."""
    rows = []
    for a in result.agents:
        for o in a.outcomes:
            rows.append(
                {
                    "agent_id": a.schedule.agent_id,
                    "task_id": o.task_id,
                    "task_type": o.task_type,
                    "planned_start_s": o.planned_start_s,
                    "window_start_s": o.window_start_s,
                    "window_end_s": o.window_end_s,
                    "duration_s": o.duration_s,
                    "arrival_s": o.arrival_s,
                    "service_start_s": o.service_start_s,
                    "service_end_s": o.service_end_s,
                    "lateness_s": o.lateness_s,
                    "arrival_error_m": o.arrival_error_m,
                    "max_hold_error_m": o.max_hold_error_m,
                    "true_arrival_error_m": o.true_arrival_error_m,
                    "reached": o.reached(result.tolerance_m),
                }
            )
    return rows
