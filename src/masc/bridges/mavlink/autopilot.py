"""The flight controller of a simulated vehicle: modes, arming, takeoff, guided targets and missions.

It behaves as the subset of ArduCopter (``quad`` model, :mod:`masc.vehicles.quad`) and ArduPlane (``sbiii``
model, :mod:`masc.vehicles.guidance` with the SB-III envelope) that the bridge uses:

* modes by ArduPilot number (:mod:`masc.bridges.mavlink.dialect`); GUIDED flies to the last guided target
  (a copter stops on it, a plane circles it); LOITER holds (circles) where it was; RTL goes home (a copter
  lands there); LAND descends and disarms on the ground; AUTO runs the mission;
* arming on the ground in any mode; disarming in the air only when forced (``param2 = 21196``, as ArduPilot);
* takeoff (``MAV_CMD_NAV_TAKEOFF``, armed, GUIDED) climbs to ``param7`` m above home; a plane is launched
  at its minimum airspeed along its heading;
* missions in ArduPilot's layout: item 0 is home, AUTO starts at the current item (>= 1). Items flown:
  ``NAV_WAYPOINT`` (param1 hold s, param2 acceptance radius m), ``NAV_LOITER_TIME`` (param1 s),
  ``NAV_LOITER_UNLIM``, ``NAV_TAKEOFF``, ``NAV_LAND``, ``NAV_RETURN_TO_LAUNCH``, ``DO_CHANGE_SPEED``
  (param2 m/s); others are skipped. After the last item a copter holds, a plane circles the last point.

No sockets here: :mod:`masc.bridges.mavlink.vehicle` feeds the decoded messages in and sends the telemetry out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.frames import Home
from masc.bridges.mavlink.guided import loiter_radius_m, plane_command, quad_command
from masc.vehicles import guidance, quad
from masc.vehicles.guidance import GuidanceParams
from masc.vehicles.quad import QuadParams

mav = d.mavlink
FORCE_MAGIC = 21196.0
COPTER_WP_RADIUS_M = 2.0
MAX_STEP_S = 0.2
NAV_COMMANDS = {
    mav.MAV_CMD_NAV_WAYPOINT,
    mav.MAV_CMD_NAV_LOITER_TIME,
    mav.MAV_CMD_NAV_LOITER_UNLIM,
    mav.MAV_CMD_NAV_TAKEOFF,
    mav.MAV_CMD_NAV_LAND,
    mav.MAV_CMD_NAV_RETURN_TO_LAUNCH,
}


@dataclass(frozen=True)
class MissionItem:
    """One stored mission item, as ``MISSION_ITEM_INT`` carries it (x, y: 1e-7 deg; z: m)."""

    seq: int
    frame: int
    command: int
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = 0.0
    x: int = 0
    y: int = 0
    z: float = 0.0
    autocontinue: int = 1


@dataclass(frozen=True)
class Kinematics:
    """What telemetry reports of a vehicle: ENU position and ground velocity, attitude, airspeed."""

    xyz_m: tuple[float, float, float]
    v_enu_m_s: tuple[float, float, float]
    airspeed_m_s: float
    roll_rad: float
    pitch_rad: float
    yaw_rad: float
    yaw_rate_rad_s: float


@dataclass
class AutopilotConfig:
    """A simulated vehicle: its model, home and where it starts (ENU m from home, yaw clockwise from North)."""

    model: str = "quad"
    home: Home = field(default_factory=Home)
    start_xyz_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    start_yaw_rad: float = 0.0
    airborne: bool = False
    cruise_m_s: float | None = None
    start_airspeed_m_s: float | None = None
    guidance_params: GuidanceParams = field(default_factory=GuidanceParams)
    quad_params: QuadParams = field(default_factory=QuadParams)

    def __post_init__(self) -> None:
        if self.model not in d.MODEL_KINDS:
            raise ValueError(f"model must be one of {d.MODEL_KINDS}, got {self.model!r}")


class Autopilot:
    """One vehicle's flight controller and model state (see the module docstring)."""

    def __init__(self, cfg: AutopilotConfig) -> None:
        self.cfg = cfg
        self.model = cfg.model
        self.modes = d.modes_of(cfg.model)
        self.time_s = 0.0
        x, y, z = cfg.start_xyz_m
        if self.is_plane:
            lim = cfg.guidance_params.limits
            self.cruise_m_s = cfg.cruise_m_s or 0.5 * (lim.v_min_m_s + lim.v_max_m_s)
            v0 = (cfg.start_airspeed_m_s or self.cruise_m_s) if cfg.airborne else 0.0
            self.state = guidance.initial_state(np.array([x]), np.array([y]), z, v0, cfg.start_yaw_rad)
        else:
            self.cruise_m_s = cfg.cruise_m_s or 5.0
            self.state = quad.initial_state(np.array([x]), np.array([y]), z, cfg.start_yaw_rad)
        self.landed = not cfg.airborne
        self.armed = cfg.airborne
        self.mode = self.modes["GUIDED"] if cfg.airborne else self.modes["LOITER" if self.is_plane else "STABILIZE"]
        self.target: np.ndarray = np.array([x, y, max(z, 0.0)])
        self.speed_m_s = self.cruise_m_s
        self.takeoff_alt_m: float | None = None
        self.mission: list[MissionItem] = []
        self.current_seq = 0
        self.hold_until_s: float | None = None
        self.complete = False
        self.passing = False  # a plane flies through the target (a waypoint) instead of circling it
        self.leg_start = self.position
        self.reached: list[int] = []
        self._prev = self.state.copy()
        self._last_dt = MAX_STEP_S
        self._kin: Kinematics | None = None

    # --------------------------------------------------------------------------------------------- views
    @property
    def is_plane(self) -> bool:
        return self.model != "quad"

    @property
    def mode_name(self) -> str:
        return d.mode_name(self.model, self.mode)

    @property
    def position(self) -> np.ndarray:
        s = self.state[0]
        return np.array([s[0], s[1], s[2]])

    def kinematics(self) -> Kinematics:
        """Telemetry's view of the state (computed once per step: several messages read it)."""
        if self._kin is None:
            self._kin = self._kinematics()
        return self._kin

    def _kinematics(self) -> Kinematics:
        s = self.state[0]
        if self.is_plane:
            v, psi, gamma = float(s[guidance.V]), float(s[guidance.PSI]), float(s[guidance.GAMMA])
            ground = v * math.cos(gamma)
            vel = (ground * math.sin(psi), ground * math.cos(psi), v * math.sin(gamma))
            rate = (psi - float(self._prev[0, guidance.PSI])) / self._last_dt
            return Kinematics(tuple(self.position), vel, v, float(s[guidance.PHI]), gamma, psi, _wrap(rate))  # type: ignore[arg-type]
        roll, pitch = quad.tilt(self.state, self._prev, self._last_dt)
        vel = (float(s[quad.VX]), float(s[quad.VY]), float(s[quad.VZ]))
        rate = _wrap(float(s[quad.PSI]) - float(self._prev[0, quad.PSI])) / self._last_dt
        return Kinematics(
            tuple(self.position),
            vel,
            math.hypot(vel[0], vel[1]),
            float(roll[0]),
            float(pitch[0]),  # type: ignore[arg-type]
            float(s[quad.PSI]),
            rate,
        )

    def wp_radius_m(self, item: MissionItem | None = None) -> float:
        asked = float(item.param2) if item is not None and item.param2 > 0 else 0.0
        if self.is_plane:  # a plane cannot hit a few metres; it passes within half its loiter radius
            return max(asked, 0.5 * self.loiter_radius_m())
        return asked or COPTER_WP_RADIUS_M

    def loiter_radius_m(self) -> float:
        return loiter_radius_m(self.cfg.guidance_params, self.speed_m_s)

    # --------------------------------------------------------------------------------------------- commands
    def set_mode(self, custom_mode: int) -> int:
        """Switch to an ArduPilot mode number; the MAV_RESULT."""
        if custom_mode not in self.modes.values():
            return d.UNSUPPORTED
        if custom_mode == self.modes["AUTO"] and len(self.mission) <= 1 and not self.landed:
            return d.FAILED  # ArduPilot refuses AUTO without a mission
        previous = self.mode
        self.mode = custom_mode
        self.passing = False
        name = self.mode_name
        if name in ("LOITER", "BRAKE", "ALT_HOLD", "STABILIZE", "GUIDED", "CIRCLE", "FBWA", "MANUAL"):
            if previous != custom_mode and not self.landed:
                self.target = self.position  # hold here until told otherwise
        if name == "AUTO" and previous != custom_mode:
            self.current_seq = max(self.current_seq, 1)
            self.hold_until_s = None
            if self.landed and self.armed:
                self._begin_item()
        if name == "TAKEOFF" and self.landed and self.armed:
            self.takeoff(50.0)
        return d.ACCEPTED

    def arm(self, arm: bool, force: bool) -> int:
        if arm:
            self.armed = True
            return d.ACCEPTED
        if not self.landed and not force:
            return d.DENIED
        self.armed = False
        return d.ACCEPTED

    def takeoff(self, alt_m: float) -> int:
        if not math.isfinite(alt_m) or not -1.0 <= alt_m <= 10000.0:
            return d.DENIED
        if not self.armed:
            return d.TEMPORARILY_REJECTED
        if not self.landed:
            return d.ACCEPTED if self.takeoff_alt_m is not None else d.FAILED
        alt = alt_m if alt_m > 0 else 10.0
        self.takeoff_alt_m = alt
        self._kin = None
        self.landed = False
        p = self.position
        self.target = np.array([p[0], p[1], alt])
        if self.is_plane:
            self.state[0, guidance.V] = self.cfg.guidance_params.limits.v_min_m_s  # launched
            # climb out straight ahead before circling the take-off point
            psi = float(self.state[0, guidance.PSI])
            self.target = np.array([p[0] + 400.0 * math.sin(psi), p[1] + 400.0 * math.cos(psi), alt])
        return d.ACCEPTED

    def guided_target(self, xyz_m: np.ndarray, change_mode: bool = False) -> int:
        """Fly to ``xyz_m`` (ENU); in GUIDED (or with ``change_mode``, as DO_REPOSITION's flag)."""
        if not np.all(np.isfinite(xyz_m)):
            return d.DENIED
        if change_mode and self.mode != self.modes["GUIDED"]:
            self.mode = self.modes["GUIDED"]
        if self.mode != self.modes["GUIDED"] or self.landed:
            return d.TEMPORARILY_REJECTED
        self.target = np.asarray(xyz_m, dtype=float).copy()
        self.takeoff_alt_m = None
        return d.ACCEPTED

    def change_speed(self, speed_m_s: float) -> int:
        if not speed_m_s > 0 or not math.isfinite(speed_m_s):
            return d.DENIED
        if self.is_plane:
            lim = self.cfg.guidance_params.limits
            speed_m_s = min(max(speed_m_s, lim.v_min_m_s), lim.v_max_m_s)
        else:
            speed_m_s = min(speed_m_s, self.cfg.quad_params.v_h_max_m_s)
        self.speed_m_s = speed_m_s
        return d.ACCEPTED

    def set_mission(self, items: list[MissionItem]) -> None:
        self.mission = list(items)
        self.current_seq = 1 if len(items) > 1 else 0
        self.hold_until_s = None
        self.complete = False
        if self.mode == self.modes["AUTO"]:
            self._begin_item()

    def set_current(self, seq: int) -> bool:
        if not 0 <= seq < len(self.mission):
            return False
        self.current_seq = max(seq, 1) if len(self.mission) > 1 else 0
        self.hold_until_s = None
        self.complete = False
        if self.mode == self.modes["AUTO"]:
            self._begin_item()
        return True

    # --------------------------------------------------------------------------------------------- stepping
    def step(self, dt: float) -> list[int]:
        """Advance ``dt`` s of simulated time; the mission items reached meanwhile."""
        step_together([self], dt)
        return self.take_reached()

    def take_reached(self) -> list[int]:
        out, self.reached = self.reached, []
        return out

    def begin_substep(self, h: float) -> tuple[float, ...] | None:
        """Mode logic for a substep of ``h`` s; the model command for it, or None on the ground."""
        self._kin = None
        self.time_s += h
        self._prev = self.state.copy()
        self._last_dt = h
        if self.landed:
            return None
        name = self.mode_name
        if name == "AUTO":
            self._run_mission()
        elif name == "RTL":
            home_alt = max(float(self.position[2]), 15.0 if not self.is_plane else 50.0)
            self.target = np.array([0.0, 0.0, home_alt])
            if not self.is_plane and self._horizontal_distance(self.target) < COPTER_WP_RADIUS_M:
                self.mode = self.modes["LAND"]
        if self.mode_name == "LAND" and not self.is_plane:
            p = self.position
            self.target = np.array([p[0], p[1], -1.0])
        if self.takeoff_alt_m is not None and self.position[2] >= self.takeoff_alt_m - 0.5:
            self.takeoff_alt_m = None
        if self.is_plane:
            radius = 0.0 if self.passing else self.loiter_radius_m()
            return plane_command(self.state[0], self.target, self.speed_m_s, radius)
        return quad_command(self.state[0], self.target, self.speed_m_s, self.cfg.quad_params)

    def end_substep(self, state_row: np.ndarray) -> None:
        """Take the model's new state; the ground stops a descent (a copter that lands there disarms)."""
        self.state = state_row.reshape(1, -1).copy()
        if self.state[0, 2] <= 0.0:
            self.state[0, 2] = 0.0
            if not self.is_plane and (self.mode_name == "LAND" or self.target[2] <= 0.0):
                self.state[0, quad.VX : quad.VZ + 1] = 0.0
                self.landed = True
                self.armed = False

    @property
    def model_key(self) -> tuple[str, object]:
        """Vehicles with equal keys step together in one vectorised model call."""
        return (self.model, self.cfg.guidance_params if self.is_plane else self.cfg.quad_params)

    def _horizontal_distance(self, xyz: np.ndarray) -> float:
        p = self.position
        return math.hypot(float(xyz[0] - p[0]), float(xyz[1] - p[1]))

    def item_xyz(self, item: MissionItem) -> np.ndarray:
        """An item's point in ENU; latitude/longitude 0 means 'here' (as ArduPilot reads a takeoff or land item)."""
        p = self.position
        if item.x == 0 and item.y == 0:
            xy = p[:2]
        else:
            xy = self.cfg.home.from_wire(np.array(item.x), np.array(item.y), np.array(0.0))[:2]
        z = item.z if item.frame not in d.MSL_FRAMES else item.z - self.cfg.home.alt_m
        return np.array([float(xy[0]), float(xy[1]), float(z)])

    def _begin_item(self) -> None:
        self.complete = False
        self.passing = False
        while 0 < self.current_seq < len(self.mission):
            item = self.mission[self.current_seq]
            if item.command not in NAV_COMMANDS:
                if item.command == mav.MAV_CMD_DO_CHANGE_SPEED:
                    self.change_speed(item.param2)
                self.reached.append(self.current_seq)  # done at once, reported as ArduPilot's verify_command does
                if not self._advance():
                    return
                continue
            if item.command == mav.MAV_CMD_NAV_TAKEOFF:
                if self.landed:
                    self.takeoff(float(item.z))
                else:
                    p = self.position
                    self.target = np.array([p[0], p[1], float(item.z)])
            elif item.command == mav.MAV_CMD_NAV_RETURN_TO_LAUNCH:
                self.target = np.array([0.0, 0.0, max(float(self.position[2]), 15.0)])
            else:
                self.target = self.item_xyz(item)
                self.passing = item.command == mav.MAV_CMD_NAV_WAYPOINT  # fly through, do not circle
                self.leg_start = self.position
            return

    def _run_mission(self) -> None:
        if self.complete or not 0 < self.current_seq < len(self.mission):
            self.passing = False
            return  # mission complete: hold (copter) or circle (plane) the last target
        item = self.mission[self.current_seq]
        if item.command not in NAV_COMMANDS:
            self._begin_item()
            return
        if item.command == mav.MAV_CMD_NAV_LOITER_UNLIM:
            return
        if item.command == mav.MAV_CMD_NAV_TAKEOFF:
            done = self.position[2] >= float(item.z) - 0.5
        elif item.command == mav.MAV_CMD_NAV_LAND:
            if not self.is_plane and self._horizontal_distance(self.target) < COPTER_WP_RADIUS_M:
                self.target = np.array([self.target[0], self.target[1], -1.0])
            done = self.landed
        elif item.command == mav.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            done = self._horizontal_distance(self.target) < self.wp_radius_m()
            if done and not self.is_plane:
                self.mode = self.modes["LAND"]
        else:
            radius = self.wp_radius_m(item if item.command == mav.MAV_CMD_NAV_WAYPOINT else None)
            if self.is_plane and item.command == mav.MAV_CMD_NAV_LOITER_TIME:
                radius = self.loiter_radius_m() * 1.1
            arrived = self._horizontal_distance(self.target) <= radius and abs(self.target[2] - self.position[2]) < 5
            if self.is_plane and item.command == mav.MAV_CMD_NAV_WAYPOINT:
                leg = (self.target - self.leg_start)[:2]
                arrived = arrived or float(np.dot(leg, (self.target - self.position)[:2])) < 0.0  # past the point
            hold = float(item.param1) if item.command in (mav.MAV_CMD_NAV_WAYPOINT, mav.MAV_CMD_NAV_LOITER_TIME) else 0
            hold = hold if math.isfinite(hold) else 0.0
            if self.is_plane and item.command == mav.MAV_CMD_NAV_WAYPOINT:
                hold = 0.0  # a plane passes its waypoints
            if arrived and self.hold_until_s is None:
                self.hold_until_s = self.time_s + max(hold, 0.0)
            done = self.hold_until_s is not None and self.time_s >= self.hold_until_s
        if done:
            self.reached.append(self.current_seq)
            self.hold_until_s = None
            if self._advance():
                self._begin_item()

    def _advance(self) -> bool:
        """Next item; False (and the mission complete, its last item current) after the last."""
        if self.current_seq + 1 >= len(self.mission):
            self.complete = True
            return False
        self.current_seq += 1
        return True


def step_together(aps: list[Autopilot], dt: float) -> None:
    """Advance every autopilot by ``dt`` s: per substep, each one's mode logic, then one vectorised model step per
    kind of vehicle (the model's rows are the vehicles, as :class:`masc.runtime.world.ArrayWorld` steps them)."""
    n = max(1, math.ceil(dt / MAX_STEP_S - 1e-9))
    h = dt / n
    groups: dict[tuple[str, object], list[Autopilot]] = {}
    for ap in aps:
        groups.setdefault(ap.model_key, []).append(ap)
    for _ in range(n):
        for (model, params), members in groups.items():
            flying: list[Autopilot] = []
            cmds: list[tuple[float, ...]] = []
            for ap in members:
                cmd = ap.begin_substep(h)
                if cmd is not None:
                    flying.append(ap)
                    cmds.append(cmd)
            if not flying:
                continue
            states = np.vstack([ap.state for ap in flying])
            if model == "quad":
                new = quad.step(states, np.array(cmds), h, params)  # type: ignore[arg-type]
            else:
                new = guidance.step(states, np.array(cmds), h, params)  # type: ignore[arg-type]
            for ap, row in zip(flying, new, strict=True):
                ap.end_substep(row)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi
