"""The USARSim (Gamebots) text protocol: line framing, parser, formatter and a typed message model.

Grammar, as the UDK server implements it::

    line    := COMMAND (ws segment)* EOL          EOL: any run of CR/LF (the server sends CR LF)
    segment := "{" KEY (ws VALUE)? "}"            VALUE runs to the first "}", may hold spaces
    vector  := x "," y "," z                      missing parts are 0
    boolean := compared with lowercase "true"

Commands and keys are case-insensitive and the first matching key wins; there is no nesting and no escape.
Text between segments is ignored (the UnrealScript parser searches for ``{Key`` and never looks at it).
Numbers are written fixed-point with 4 decimals and parsed as floats of any digit count.

Every fault in a line raises :class:`masc.core.errors.ProtocolError` and nothing else; :func:`decode` turns a
:class:`Message` into the typed dataclass of its command (or returns it unchanged when the command is unknown).

Reference: USARSim for UDK, ``BotAPI`` socket interface (``USARBotAPI/Classes/BotConnection.uc`` and
``USARVehicle`` sensors), and the Gamebots protocol it derives from.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from masc.core.errors import ProtocolError

Vec3 = tuple[float, float, float]

MAX_LINE_BYTES = 16384
"""Longest line accepted (bytes, without its terminator); longer lines are discarded as oversized."""

_COMMAND_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_FORBIDDEN_IN_VALUE = frozenset("}\r\n")


# ------------------------------------------------------------------------------------------------ generic model
@dataclass(frozen=True)
class Message:
    """One protocol line: an upper-cased command and its ``(key, value)`` segments in order.

    Parameters
    ----------
    command : str
        Command word, upper case (``DRIVE``, ``SEN``).
    segments : tuple of (str, str)
        Segments in wire order; keys keep their spelling, values are stripped of surrounding blanks.
    """

    command: str
    segments: tuple[tuple[str, str], ...] = ()

    def get(self, key: str, default: str | None = None) -> str | None:
        """Value of the first segment whose key matches ``key`` case-insensitively."""
        k = key.lower()
        for name, value in self.segments:
            if name.lower() == k:
                return value
        return default

    def has(self, key: str) -> bool:
        return self.get(key) is not None

    def number(self, key: str) -> float:
        """The value of ``key`` as a finite float (ProtocolError when missing or not a number)."""
        value = self.get(key)
        if value is None:
            raise ProtocolError(f"{self.command}: missing {{{key} ...}}")
        return parse_float(value, f"{self.command} {key}")

    def optional_number(self, key: str) -> float | None:
        return None if self.get(key) is None else self.number(key)

    def vector(self, key: str) -> Vec3:
        value = self.get(key)
        if value is None:
            raise ProtocolError(f"{self.command}: missing {{{key} ...}}")
        return parse_vector(value, f"{self.command} {key}")

    def optional_vector(self, key: str) -> Vec3 | None:
        return None if self.get(key) is None else self.vector(key)

    def flag(self, key: str) -> bool | None:
        value = self.get(key)
        return None if value is None else value.strip().lower() == "true"


def parse_float(text: str, what: str = "value") -> float:
    """A finite float from ``text`` (any digit count); ProtocolError otherwise."""
    try:
        x = float(text)
    except ValueError:
        raise ProtocolError(f"{what}: {text[:40]!r} is not a number") from None
    if not math.isfinite(x):
        raise ProtocolError(f"{what}: {text[:40]!r} is not a finite number")
    return x


def parse_vector(text: str, what: str = "vector") -> Vec3:
    """``x,y,z`` -> floats; missing or empty parts are 0, parts after the third are ignored."""
    parts = [p.strip() for p in text.split(",")][:3]
    vals = [parse_float(p, what) if p else 0.0 for p in parts]
    vals += [0.0] * (3 - len(vals))
    return (vals[0], vals[1], vals[2])


def fmt_float(x: float) -> str:
    """Fixed point with 4 decimals, as USARSim writes numbers (``-0.0000`` is written ``0.0000``)."""
    s = f"{float(x):.4f}"
    return "0.0000" if s == "-0.0000" else s


def fmt_vector(v: Iterable[float]) -> str:
    return ",".join(fmt_float(x) for x in v)


def fmt_bool(b: bool) -> str:
    return "true" if b else "false"


def parse_line(line: str) -> Message:
    """Parse one line (terminator optional) into a :class:`Message`.

    Raises
    ------
    ProtocolError
        Empty or oversized line, missing or invalid command word, unterminated ``{`` segment, empty key.
    """
    if not isinstance(line, str):
        raise ProtocolError("a line must be text")
    if len(line) > MAX_LINE_BYTES:
        raise ProtocolError(f"line of {len(line)} characters exceeds the limit of {MAX_LINE_BYTES}")
    text = line.strip(" \t\r\n")
    if not text:
        raise ProtocolError("empty line")
    m = _COMMAND_RE.match(text)
    if m is None:
        raise ProtocolError(f"line does not start with a command word: {text[:40]!r}")
    command = m.group(0).upper()
    pos = m.end()
    if pos < len(text) and text[pos] not in " \t{":
        raise ProtocolError(f"invalid command word: {text[: pos + 1][:40]!r}")
    segments: list[tuple[str, str]] = []
    n = len(text)
    while True:
        start = text.find("{", pos)
        if start < 0:
            break
        end = text.find("}", start + 1)
        if end < 0:
            raise ProtocolError(f"{command}: unterminated segment {text[start : start + 40]!r}")
        body = text[start + 1 : end].strip(" \t")
        if not body:
            raise ProtocolError(f"{command}: empty segment {{}}")
        split = re.search(r"[ \t]", body)
        if split is None:
            key, value = body, ""
        else:
            key, value = body[: split.start()], body[split.end() :].strip(" \t")
        segments.append((key, value))
        pos = end + 1
        if pos >= n:
            break
    return Message(command, tuple(segments))


def format_message(msg: Message) -> str:
    """The wire form of ``msg`` without terminator: ``CMD {Key value} ...``.

    Raises
    ------
    ProtocolError
        A key holds blanks or braces, or a value holds ``}``, CR or LF (the grammar cannot carry them).
    """
    if not _COMMAND_RE.fullmatch(msg.command):
        raise ProtocolError(f"invalid command word {msg.command!r}")
    out = [msg.command]
    for key, value in msg.segments:
        if not key or any(c in key for c in " \t{}\r\n"):
            raise ProtocolError(f"{msg.command}: invalid key {key!r}")
        if any(c in _FORBIDDEN_IN_VALUE for c in value):
            raise ProtocolError(f"{msg.command} {key}: a value cannot hold '}}', CR or LF")
        out.append(f"{{{key} {value}}}" if value else f"{{{key}}}")
    return " ".join(out)


def encode(msg: Message | TypedMessage) -> bytes:
    """Wire bytes of a message (typed or generic), ended by CR LF."""
    generic = msg if isinstance(msg, Message) else msg.to_message()
    return (format_message(generic) + "\r\n").encode("ascii", errors="replace")


# ------------------------------------------------------------------------------------------------ framing
@dataclass
class LineBuffer:
    """Splits a byte stream into lines: any run of CR/LF ends a line, partial lines are buffered.

    A line longer than ``max_line_bytes`` is dropped (everything up to its next terminator) and counted in
    ``oversized``; :meth:`feed` returns ``None`` in its place so that the reader can log it once.
    """

    max_line_bytes: int = MAX_LINE_BYTES
    oversized: int = 0
    _buf: bytearray = field(default_factory=bytearray)
    _discarding: bool = False

    def feed(self, data: bytes) -> list[str | None]:
        """Add received bytes; return the completed lines (decoded, ``None`` for each oversized one).

        One pass over the buffer (a regex finds the terminators) and one deletion at the end, so a chunk of
        many short lines costs time linear in its size.
        """
        out: list[str | None] = []
        buf = self._buf
        buf.extend(data)
        pos = 0
        for m in _TERMINATORS.finditer(buf):
            raw = bytes(buf[pos : m.start()])
            pos = m.end()
            if self._discarding:
                self._discarding = False
                continue
            if len(raw) > self.max_line_bytes:
                self.oversized += 1
                out.append(None)
            elif raw.strip():
                out.append(raw.decode("utf-8", errors="replace"))
        del buf[:pos]
        if len(buf) > self.max_line_bytes:
            if not self._discarding:
                self.oversized += 1
                out.append(None)
            self._discarding = True
            buf.clear()
        return out


_TERMINATORS = re.compile(rb"[\r\n]+")


# ------------------------------------------------------------------------------------------------ typed model
@dataclass(frozen=True)
class Init:
    """``INIT {ClassName c} {Name n} ({Location x,y,z} {Rotation r,p,y} | {Start PlayerStart_k})``."""

    class_name: str = "USARBot.AirRobot"
    name: str = "UAV1"
    location: Vec3 | None = None
    rotation: Vec3 | None = None
    start: str | None = None

    def to_message(self) -> Message:
        seg = [("ClassName", self.class_name), ("Name", self.name)]
        if self.start is not None:
            seg.append(("Start", self.start))
        if self.location is not None:
            seg.append(("Location", fmt_vector(self.location)))
        if self.rotation is not None:
            seg.append(("Rotation", fmt_vector(self.rotation)))
        return Message("INIT", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> Init:
        return cls(
            class_name=m.get("ClassName") or "",
            name=m.get("Name") or "",
            location=m.optional_vector("Location"),
            rotation=m.optional_vector("Rotation"),
            start=m.get("Start"),
        )


@dataclass(frozen=True)
class Drive:
    """``DRIVE`` for aerial vehicles; a field left ``None`` is not sent and keeps its last value at the robot.

    Units: m/s for the velocities (linear and lateral in the robot's yaw frame, altitude positive up),
    deg/s for ``rotational_velocity``, deg for ``pitch_angle``/``roll_angle``; with ``normalized`` true they are
    percent of the maximum. ``spin1``/``spin2`` set the propeller speeds.
    """

    altitude_velocity: float | None = None
    linear_velocity: float | None = None
    lateral_velocity: float | None = None
    rotational_velocity: float | None = None
    normalized: bool | None = None
    pitch_angle: float | None = None
    roll_angle: float | None = None
    spin1: float | None = None
    spin2: float | None = None

    def to_message(self) -> Message:
        seg: list[tuple[str, str]] = []
        for key, val in (
            ("AltitudeVelocity", self.altitude_velocity),
            ("LinearVelocity", self.linear_velocity),
            ("LateralVelocity", self.lateral_velocity),
            ("RotationalVelocity", self.rotational_velocity),
            ("PitchAngle", self.pitch_angle),
            ("RollAngle", self.roll_angle),
            ("Spin1", self.spin1),
            ("Spin2", self.spin2),
        ):
            if val is not None:
                seg.append((key, fmt_float(val)))
        if self.normalized is not None:
            seg.append(("Normalized", fmt_bool(self.normalized)))
        return Message("DRIVE", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> Drive:
        return cls(
            altitude_velocity=m.optional_number("AltitudeVelocity"),
            linear_velocity=m.optional_number("LinearVelocity"),
            lateral_velocity=m.optional_number("LateralVelocity"),
            rotational_velocity=m.optional_number("RotationalVelocity"),
            normalized=None if m.get("Normalized") is None else m.get("Normalized") == "true",
            pitch_angle=m.optional_number("PitchAngle"),
            roll_angle=m.optional_number("RollAngle"),
            spin1=m.optional_number("Spin1"),
            spin2=m.optional_number("Spin2"),
        )


@dataclass(frozen=True)
class GetStartPoses:
    """``GETSTARTPOSES``: ask for the map's player starts."""

    def to_message(self) -> Message:
        return Message("GETSTARTPOSES")

    @classmethod
    def from_message(cls, m: Message) -> GetStartPoses:
        return cls()


@dataclass(frozen=True)
class GetConf:
    """``GETCONF {Type Robot|GroundTruth|...}`` (optionally ``{Name n}``)."""

    type: str = "Robot"
    name: str | None = None

    def to_message(self) -> Message:
        seg = [("Type", self.type)] + ([("Name", self.name)] if self.name else [])
        return Message("GETCONF", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> GetConf:
        return cls(type=m.get("Type") or "", name=m.get("Name"))


@dataclass(frozen=True)
class Act:
    """``ACT {Name cam} {Link 0} {Value v}``: move actuator link (camera tilt in rad)."""

    name: str = "CameraPanTilt"
    link: int = 0
    value: float = 0.0

    def to_message(self) -> Message:
        return Message("ACT", (("Name", self.name), ("Link", str(int(self.link))), ("Value", fmt_float(self.value))))

    @classmethod
    def from_message(cls, m: Message) -> Act:
        link = m.optional_number("Link")
        return cls(name=m.get("Name") or "", link=int(link or 0), value=m.optional_number("Value") or 0.0)


@dataclass(frozen=True)
class GameInfo:
    """``NFO {Gametype g} {Level map} {TimeLimit n}``: sent by the server on accept."""

    gametype: str = "BotDeathMatch"
    level: str = "MASC-Sim"
    time_limit: float = 0.0

    def to_message(self) -> Message:
        return Message(
            "NFO", (("Gametype", self.gametype), ("Level", self.level), ("TimeLimit", f"{int(self.time_limit)}"))
        )

    @classmethod
    def from_message(cls, m: Message) -> GameInfo:
        return cls(
            gametype=m.get("Gametype") or "",
            level=m.get("Level") or "",
            time_limit=m.optional_number("TimeLimit") or 0.0,
        )


@dataclass(frozen=True)
class StartPose:
    name: str
    location: Vec3
    rotation: Vec3


@dataclass(frozen=True)
class StartPoses:
    """``NFO {StartPoses n} {name x,y,z r,p,y name x,y,z r,p,y ...}``: reply to GETSTARTPOSES."""

    poses: tuple[StartPose, ...] = ()

    def to_message(self) -> Message:
        seg: list[tuple[str, str]] = [("StartPoses", str(len(self.poses)))]
        if self.poses:
            words: list[str] = []
            for p in self.poses:
                words += [p.name, fmt_vector(p.location), fmt_vector(p.rotation)]
            seg.append((words[0], " ".join(words[1:])))
        return Message("NFO", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> StartPoses:
        count = int(m.number("StartPoses"))
        idx = next(i for i, (k, _) in enumerate(m.segments) if k.lower() == "startposes")
        if count <= 0:
            return cls(())
        if idx + 1 >= len(m.segments):
            raise ProtocolError(f"NFO StartPoses: {count} poses announced, none listed")
        key, value = m.segments[idx + 1]
        words = [key, *value.split()]
        if len(words) < 3 * count:
            raise ProtocolError(f"NFO StartPoses: {count} poses announced, {len(words) // 3} listed")
        poses = tuple(
            StartPose(
                words[3 * i],
                parse_vector(words[3 * i + 1], "StartPoses location"),
                parse_vector(words[3 * i + 2], "StartPoses rotation"),
            )
            for i in range(count)
        )
        return cls(poses)


@dataclass(frozen=True)
class Status:
    """``STA {Time t} {Battery b} ...``: the robot's status, every 0.1 s (time in s of simulated time)."""

    time: float
    battery: float | None = None

    def to_message(self) -> Message:
        seg = [("Time", fmt_float(self.time))]
        if self.battery is not None:
            seg.append(("Battery", f"{int(self.battery)}"))
        return Message("STA", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> Status:
        return cls(time=m.number("Time"), battery=m.optional_number("Battery"))


@dataclass(frozen=True)
class GroundTruth:
    """``SEN {Time t} {Type GroundTruth} {Name n} {Location x,y,z} {Orientation r,p,y}`` (m, rad, RightHand).

    ``time`` is None when the line carries no ``Time`` (the model then uses the last STA time); a missing
    ``Orientation`` reads as zeros; ``Location`` is required.
    """

    time: float | None
    location: Vec3
    orientation: Vec3 = (0.0, 0.0, 0.0)
    name: str = "GndTruth"

    def to_message(self) -> Message:
        seg = [] if self.time is None else [("Time", fmt_float(self.time))]
        seg += [
            ("Type", "GroundTruth"),
            ("Name", self.name),
            ("Location", fmt_vector(self.location)),
            ("Orientation", fmt_vector(self.orientation)),
        ]
        return Message("SEN", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> GroundTruth:
        return cls(
            time=m.optional_number("Time"),
            location=m.vector("Location"),
            orientation=m.optional_vector("Orientation") or (0.0, 0.0, 0.0),
            name=m.get("Name") or "",
        )


@dataclass(frozen=True)
class Sensor:
    """Any other ``SEN`` message (IMU, GPS, AltitudeSensor, MagneticCompass, ...), kept as its segments."""

    type: str
    message: Message

    def to_message(self) -> Message:
        return self.message

    @classmethod
    def from_message(cls, m: Message) -> Sensor:
        return cls(type=m.get("Type") or "", message=m)


@dataclass(frozen=True)
class Conf:
    """``CONF {Type t} {Name n} {Key value} ...``: reply to GETCONF; ``fields`` holds the other segments."""

    type: str
    name: str = ""
    fields: tuple[tuple[str, str], ...] = ()

    def to_message(self) -> Message:
        seg = [("Type", self.type)] + ([("Name", self.name)] if self.name else []) + list(self.fields)
        return Message("CONF", tuple(seg))

    @classmethod
    def from_message(cls, m: Message) -> Conf:
        rest = tuple((k, v) for k, v in m.segments if k.lower() not in ("type", "name"))
        return cls(type=m.get("Type") or "", name=m.get("Name") or "", fields=rest)

    def number(self, key: str) -> float | None:
        return Message("CONF", self.fields).optional_number(key)


TypedMessage = (
    Init | Drive | GetStartPoses | GetConf | Act | GameInfo | StartPoses | Status | GroundTruth | Sensor | Conf
)

_CLIENT_COMMANDS: dict[str, Any] = {
    "INIT": Init,
    "DRIVE": Drive,
    "GETSTARTPOSES": GetStartPoses,
    "GETCONF": GetConf,
    "ACT": Act,
}


def decode(m: Message) -> TypedMessage | Message:
    """The typed form of ``m``; an unknown command is returned unchanged (callers ignore it).

    Raises
    ------
    ProtocolError
        A known command with a missing or malformed field.
    """
    cmd = m.command
    if cmd in _CLIENT_COMMANDS:
        return _CLIENT_COMMANDS[cmd].from_message(m)  # type: ignore[no-any-return]
    if cmd == "NFO":
        return StartPoses.from_message(m) if m.has("StartPoses") else GameInfo.from_message(m)
    if cmd == "STA":
        return Status.from_message(m)
    if cmd == "SEN":
        if (m.get("Type") or "").lower() == "groundtruth":
            return GroundTruth.from_message(m)
        return Sensor.from_message(m)
    if cmd == "CONF":
        return Conf.from_message(m)
    return m


def parse(line: str) -> TypedMessage | Message:
    """:func:`parse_line` then :func:`decode`."""
    return decode(parse_line(line))
