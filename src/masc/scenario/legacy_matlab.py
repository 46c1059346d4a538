"""Reader of the seed's Matlab parameter files: ``UAVinit.m``, ``parametersetting.m``, ``flightpath.m``.

Supported constructs (exactly those the seed shows; anything else is a ScenarioError naming file and line):

* ``glob.X = expr;`` for the seed's parameters (NumUAV, T, Ts, loopnum, LeaderID, amax, dpsimax, vmax, vmin,
  spacing, H0, r2d, yawrate1, tim is reserved);
* ``Name = expr;`` for Kv, Kf, epsa, rhoa, Ra, Rc, disturbance and auxiliary scalars (Tf1, Tp1, ...);
* matrices ``[1 0 0; 0 1 0; 0 0 1]`` (rows by ``;`` or new lines), scaled ``-1*[...]``, ``0.012*[...]``;
* ``state(1,i).field = expr;`` and ``cmd(1,i).field = expr;`` with a literal UAV number ``i``;
* ``if glob.tim < X`` / ``> X`` ... ``else`` / ``elseif`` ... ``end`` schedules whose branches assign the shape
  (``h1 = TT*[...]``, ``glob.hh = [h1; h2; ...]``), ``disturbance = [...]`` or the leader's yaw
  ``cmd(i,glob.LeaderID).yaw = value`` / ``rate*(glob.tim - Tp1)``.

Expressions: numbers, names, ``+ - * /``, parentheses, matrices; ``glob.tim`` only linearly; ``TT`` (the shape
rotation) only as ``TT*[...]``. ``%`` starts a comment, ``...`` continues a line.

Limits: a file of at most :data:`MAX_FILE_BYTES`; brackets and parentheses nested at most
:data:`MAX_NESTING` deep, ``if`` blocks at most :data:`MAX_IF_NESTING`; every number and every result finite;
``NumUAV``, ``loopnum`` and ``LeaderID`` whole numbers; ``state(1,i)`` / ``cmd(1,i)`` only for UAVs
``1..NumUAV``. A file with no statement, and a flightpath.m that never sets the leader's yaw, are refused (the
defaults would silently stand in for what the file was meant to say).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.errors import ScenarioError
from masc.scenario.base import parse_scenario
from masc.scenario.formation import FormationScenario
from masc.scenario.matlab_syntax import Expr, Lin, MatlabError, Stmt, TimeRotation, Value, parse_program

GLOB_FIELDS = {
    "NumUAV": "num_uav",
    "T": "duration_s",
    "Ts": "formation_start_s",
    "loopnum": "loopnum",
    "LeaderID": "leader_id",
    "amax": "envelope.a_max_m_s2",
    "dpsimax": "envelope.turn_rate_max_deg_s",
    "vmax": "envelope.v_max_m_s",
    "vmin": "envelope.v_min_m_s",
    "spacing": "spacing_m",
}
GLOB_AUX = {"H0", "r2d", "yawrate1", "hh"}
TOP_FIELDS = {"Kv": "kv", "Kf": "kf", "epsa": "eps_a_m2", "rhoa": "rho_a_m", "Ra": "r_a_m", "Rc": "comms.range_m"}
STATE_FIELDS = {
    "x": ("x_m", 1.0),
    "y": ("y_m", 1.0),
    "h": ("h_m", 1.0),
    "v": ("v_m_s", 1.0),
    "gamma": ("gamma_deg", 180 / math.pi),
    "psi": ("psi_deg", 180 / math.pi),
    "phi": ("phi_deg", 180 / math.pi),
    "omega": ("omega_deg_s", 180 / math.pi),
    "Cl": ("cl_delta", 1.0),
    "T": ("thrust_delta_n", 1.0),
}
CMD_FIELDS = {"airspeed": "airspeed_m_s", "alt": "altitude_m", "yaw": "yaw_deg"}
INTEGER_GLOBS = {"NumUAV": 50, "loopnum": 100, "LeaderID": 50}
"""Parameters that must be whole numbers, with their largest values (those of FormationScenario)."""
MAX_FILE_BYTES = 1_000_000
# ---------------------------------------------------------------------------------------------- interpreter
_COND = re.compile(r"\(?\s*glob\.tim\s*(<=|>=|<|>)\s*(.+?)\s*\)?$")
_INDEXED = re.compile(r"(state|cmd)\((\w+|glob\.LeaderID),(\w+|glob\.LeaderID)\)\.(\w+)")
SCHEDULE_TARGETS = ("shape", "disturbance", "yaw")


@dataclass
class _Collected:
    glob: dict[str, float] = field(default_factory=dict)
    uav_refs: list[tuple[str, int, str, int]] = field(default_factory=list)  # (file, line, target, UAV number)
    top: dict[str, Any] = field(default_factory=dict)
    state: dict[int, dict[str, float]] = field(default_factory=dict)
    cmd: dict[int, dict[str, float]] = field(default_factory=dict)
    disturbance0: np.ndarray | None = None


class _Interp:
    def __init__(self, source: str) -> None:
        self.source = source
        self.env: dict[str, Value] = {"glob.r2d": 180.0 / math.pi}
        self.out = _Collected()

    def eval(self, expr: str, line: int, tim: float | None = None) -> Value:
        return Expr(expr, self.env, line, tim).parse()

    def scalar(self, expr: str, line: int) -> float:
        v = self.eval(expr, line)
        if isinstance(v, np.ndarray):
            if v.size != 1:
                raise MatlabError(line, f"expected a number, got a {v.shape[0]}x{v.shape[1]} matrix")
            v = float(v.ravel()[0])
        if not isinstance(v, float):
            raise MatlabError(line, f"expected a number in {expr!r}")
        return v

    def run_top(self, stmts: list[Stmt]) -> list[Stmt]:
        """Execute top-level assignments; return the if-statements (schedules) for later."""
        schedules = []
        for st in stmts:
            if st.kind == "if":
                schedules.append(st)
            else:
                self.assign_top(st)
        return schedules

    def assign_top(self, st: Stmt) -> None:
        tgt, line = st.target, st.line
        m = _INDEXED.fullmatch(tgt)
        if m:
            which, row, col, fld = m.groups()
            if row != "1" or not col.isdigit():
                raise MatlabError(line, f"{tgt}: expected {which}(1,<UAV number>).{fld}")
            uav = int(col)
            table = STATE_FIELDS if which == "state" else CMD_FIELDS
            if fld not in table:
                raise MatlabError(line, f"{which}(1,{uav}).{fld}: unknown field (one of {', '.join(table)})")
            (self.out.state if which == "state" else self.out.cmd).setdefault(uav, {})[fld] = self.scalar(st.expr, line)
            self.out.uav_refs.append((self.source, line, tgt, uav))
            return
        if tgt.startswith("glob."):
            name = tgt[5:]
            if name == "tim":
                raise MatlabError(line, "glob.tim is the simulation clock and cannot be assigned")
            if name not in GLOB_FIELDS and name not in GLOB_AUX:
                raise MatlabError(line, f"unknown parameter {tgt} (known: glob.{', glob.'.join(GLOB_FIELDS)})")
            value = self.scalar(st.expr, line)
            if name in INTEGER_GLOBS and (not value.is_integer() or not 1 <= value <= INTEGER_GLOBS[name]):
                raise MatlabError(line, f"{tgt} must be a whole number in 1..{INTEGER_GLOBS[name]}, got {value:g}")
            self.env[tgt] = value
            self.out.glob[name] = value
            return
        if not re.fullmatch(r"[A-Za-z_]\w*", tgt):
            raise MatlabError(line, f"cannot assign to {tgt!r}")
        value = self.eval(st.expr, line)
        if isinstance(value, Lin | TimeRotation):
            raise MatlabError(line, f"{tgt}: glob.tim and TT may only be used inside a schedule")
        self.env[tgt] = value
        if tgt in TOP_FIELDS:
            self.out.top[tgt] = value
        elif tgt == "disturbance":
            self.out.disturbance0 = np.asarray(value, dtype=float).ravel()

    # schedules ---------------------------------------------------------------------------------------
    def thresholds(self, st: Stmt, acc: list[float]) -> None:
        for cond, body in st.branches:
            if cond is not None:
                m = _COND.fullmatch(cond.strip())
                if not m:
                    raise MatlabError(st.line, f"unsupported condition {cond!r} (expected glob.tim < X or > X)")
                acc.append(self.scalar(m.group(2), st.line))
            for sub in body:
                if sub.kind == "if":
                    self.thresholds(sub, acc)

    def run_branch(self, stmts: list[Stmt], tim: float, out: dict[str, Any], local: dict[str, Value]) -> None:
        for st in stmts:
            if st.kind == "if":
                for cond, body in st.branches:
                    if cond is None or self._holds(cond, st.line, tim):
                        self.run_branch(body, tim, out, local)
                        break
                continue
            tgt = st.target
            saved = dict(self.env)
            self.env.update(local)
            try:
                value = self.eval(st.expr, st.line, tim)
            finally:
                self.env = saved
            m = _INDEXED.fullmatch(tgt)
            if m and m.group(1) == "cmd" and m.group(4) == "yaw":
                col = m.group(3)
                lead = self.out.glob.get("LeaderID")
                if not (col == "glob.LeaderID" or (lead is not None and col.isdigit() and int(col) == lead)):
                    raise MatlabError(st.line, f"{tgt}: only the leader's yaw may be scheduled")
                out["yaw"] = value if isinstance(value, Lin) else Lin(_num(value, st.line), 0.0)
            elif re.fullmatch(r"h\d+", tgt):
                local[tgt] = np.asarray(value, dtype=float).ravel()
                out.setdefault("h", {})[int(tgt[1:])] = local[tgt]
            elif tgt == "glob.hh":
                out["hh"] = np.asarray(value, dtype=float).ravel()
            elif tgt == "disturbance":
                out["disturbance"] = np.asarray(value, dtype=float).ravel()
            else:
                raise MatlabError(
                    st.line,
                    f"'{tgt}' cannot be assigned in a schedule (only h1.., glob.hh, "
                    "disturbance and cmd(i,glob.LeaderID).yaw)",
                )

    def _holds(self, cond: str, line: int, tim: float) -> bool:
        m = _COND.fullmatch(cond.strip())
        if not m:
            raise MatlabError(line, f"unsupported condition {cond!r}")
        x = self.scalar(m.group(2), line)
        return {"<": tim < x, ">": tim > x, "<=": tim <= x, ">=": tim >= x}[m.group(1)]

    def piecewise(self, schedules: list[Stmt]) -> list[tuple[float, float, dict[str, Any]]]:
        """[(t_start, t_end, assignments)] over the intervals cut by every threshold."""
        cuts: list[float] = []
        for st in schedules:
            self.thresholds(st, cuts)
        edges = sorted(set(cuts))
        bounds = [-math.inf, *edges, math.inf]
        pieces = []
        for a, b in zip(bounds[:-1], bounds[1:], strict=True):
            rep = (a + b) / 2 if math.isfinite(a) and math.isfinite(b) else (b - 1.0 if math.isfinite(b) else a + 1.0)
            if not math.isfinite(a) and not math.isfinite(b):
                rep = 0.0
            out: dict[str, Any] = {}
            self.run_branch(schedules, rep, out, {})
            pieces.append((a, b, out))
        return pieces


def _num(v: Value, line: int) -> float:
    if isinstance(v, float):
        return v
    arr = np.asarray(v, dtype=float)
    if arr.size != 1:
        raise MatlabError(line, "expected a number")
    return float(arr.ravel()[0])


def _read(path: Path) -> str:
    if not path.is_file():
        raise ScenarioError.single(str(path), "", "file not found")
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ScenarioError.single(str(path), "", f"is larger than {MAX_FILE_BYTES:,} bytes")
        raw = path.read_bytes()
    except OSError as err:
        raise ScenarioError.single(str(path), "", f"cannot be read ({err.strerror})") from None
    if b"\x00" in raw:
        raise ScenarioError.single(str(path), "", "is a binary file, not a Matlab script")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        return raw.decode("latin-1")


def _yaw_assigned(stmts: list[Stmt]) -> bool:
    for st in stmts:
        if st.kind == "if" and any(_yaw_assigned(body) for _, body in st.branches):
            return True
        m = _INDEXED.fullmatch(st.target) if st.kind == "assign" else None
        if m and m.group(1) == "cmd" and m.group(4) == "yaw":
            return True
    return False


def import_matlab(uavinit: str | Path, parametersetting: str | Path, flightpath: str | Path) -> FormationScenario:
    """Read the seed's three parameter files into a validated :class:`FormationScenario`."""
    interp = _Interp("")
    schedules: dict[str, list[Stmt]] = {}
    paths = (Path(uavinit), Path(parametersetting), Path(flightpath))
    for p in paths:
        interp.source = str(p)
        try:
            program = parse_program(_read(p))
            if not program:
                raise ScenarioError.single(
                    str(p), "", "holds no statement (an empty file would silently give defaults)"
                )
            if p == paths[2] and not _yaw_assigned(program):
                raise ScenarioError.single(str(p), "", "never sets the leader's yaw (cmd(i,glob.LeaderID).yaw = ...)")
            schedules[str(p)] = interp.run_top(program)
        except MatlabError as err:
            raise ScenarioError.single(str(p), f"line {err.line}", err.reason) from None
        except RecursionError:
            raise ScenarioError.single(str(p), "", "is nested too deeply to read") from None
    n_uav = int(interp.out.glob.get("NumUAV", 3))
    for src, line, target, uav in interp.out.uav_refs:
        if not 1 <= uav <= n_uav:
            raise ScenarioError.single(src, f"line {line}", f"{target}: there is no UAV {uav} (NumUAV is {n_uav})")
    data = _scenario_fields(interp.out)
    for src, stmts in schedules.items():
        if not stmts:
            continue
        try:
            pieces = interp.piecewise(stmts)
        except MatlabError as err:
            raise ScenarioError.single(src, f"line {err.line}", err.reason) from None
        except RecursionError:
            raise ScenarioError.single(src, "", "is nested too deeply to read") from None
        _apply_schedules(data, pieces, src, interp, stmts[0].line)
    return parse_scenario(data, FormationScenario, f"{uavinit}, {parametersetting}, {flightpath}")


def _put(data: dict[str, Any], dotted: str, value: Any) -> None:
    """``data[a][b] = value`` for ``dotted = "a.b"`` (the blocks made as needed)."""
    *blocks, last = dotted.split(".")
    for b in blocks:
        data = data.setdefault(b, {})
    data[last] = value


def _scenario_fields(c: _Collected) -> dict[str, Any]:
    data: dict[str, Any] = {"kind": "formation"}
    for k, v in c.glob.items():
        if k in GLOB_FIELDS:
            _put(data, GLOB_FIELDS[k], int(v) if GLOB_FIELDS[k] in ("num_uav", "loopnum", "leader_id") else v)
    for k, v in c.top.items():
        arr = np.asarray(v, dtype=float)
        _put(data, TOP_FIELDS[k], arr.tolist() if arr.ndim == 2 and arr.shape != (1, 1) else float(arr.ravel()[0]))
    n = int(c.glob.get("NumUAV", 3))
    uavs = []
    for i in range(1, n + 1):
        st = {STATE_FIELDS[k][0]: v * STATE_FIELDS[k][1] for k, v in c.state.get(i, {}).items()}
        cm = {CMD_FIELDS[k]: v for k, v in c.cmd.get(i, {}).items()}
        uavs.append({"state": st, "command": cm})
    data["uavs"] = uavs
    if c.disturbance0 is not None:
        d = c.disturbance0
        if d.size != 4:
            raise ScenarioError.single("UAVinit.m", "disturbance", f"expected 4 values [wx wy ax ay], got {d.size}")
        if d[2] or d[3]:
            raise ScenarioError.single("UAVinit.m", "disturbance", "a constant wind acceleration is not supported")
        if d[0] or d[1]:
            data["wind"] = {"steady_m_s": [float(d[0]), float(d[1])]}
    return data


def _shape_name(offs: list[list[float]]) -> str:
    a = np.asarray(offs)
    if np.allclose(a[:, 1:], 0):
        return "alongside"
    if np.allclose(a[:, [0, 2]], 0):
        return "tandem"
    return "shape"


def _apply_schedules(
    data: dict[str, Any], pieces: list[tuple[float, float, dict[str, Any]]], src: str, interp: _Interp, line: int
) -> None:
    spacing = float(data.get("spacing_m", 100.0))
    n = len(data["uavs"])
    shapes: list[dict[str, Any]] = []
    yaws: list[dict[str, Any]] = []
    winds: list[dict[str, Any]] = []
    for a, b, out in pieces:
        start = max(0.0, a) if math.isfinite(a) else 0.0
        hh = out.get("hh")
        if hh is None and "h" in out:
            hh = np.concatenate([out["h"][k] for k in sorted(out["h"])])
        if hh is not None:
            if hh.size != 3 * n:
                raise ScenarioError.single(src, f"line {line}", f"the shape has {hh.size // 3} offsets for {n} UAVs")
            offs = (hh.reshape(n, 3) / spacing).tolist()
            if not shapes or shapes[-1]["offsets"] != offs:
                shapes.append({"start_s": start, "name": _shape_name(offs), "offsets": offs})
        if "yaw" in out:
            lin: Lin = out["yaw"]
            seg = {"start_s": start, "yaw_deg": lin.c0 + lin.c1 * start, "rate_deg_s": lin.c1}
            if not yaws or (
                yaws[-1]["rate_deg_s"],
                yaws[-1]["yaw_deg"] + yaws[-1]["rate_deg_s"] * (start - yaws[-1]["start_s"]),
            ) != (seg["rate_deg_s"], seg["yaw_deg"]):
                yaws.append(seg)
        if "disturbance" in out:
            d = out["disturbance"]
            if d.size != 4:
                raise ScenarioError.single(src, f"line {line}", f"disturbance needs 4 values, got {d.size}")
            if np.any(d != 0):
                end = b if math.isfinite(b) else float(data.get("duration_s", 2800.0))
                winds.append(
                    {
                        "start_s": start,
                        "end_s": end,
                        "velocity_m_s": [float(d[0]), float(d[1])],
                        "acceleration_m_s2": [float(d[2]), float(d[3])],
                    }
                )
    if shapes:
        shapes[0]["start_s"] = 0.0
        data["shapes"] = shapes
    if yaws:
        yaws[0]["start_s"] = 0.0
        data["leader_yaw"] = yaws
    if winds:
        data.setdefault("wind", {})["segments"] = winds
