"""Random protocol lines for robustness tests of a USARSim server (seeded, from the protocol's own vocabulary).

:func:`random_lines` mixes well-formed commands with the faults a client can send: unknown commands and keys,
numbers that are not (``abc``, ``nan``, ``1e999``, 400 digits), vectors of every shape, unterminated and
stray braces, empty and value-less segments, bare CR or LF, control and non-UTF-8 bytes, very long values
and lines past the server's limit. Randomness only through the given ``numpy.random.Generator``.
"""

from __future__ import annotations

import numpy as np

COMMANDS = (
    "INIT",
    "DRIVE",
    "GETSTARTPOSES",
    "GETCONF",
    "GETGEO",
    "MISPKG",
    "ACT",
    "SET",
    "CAMERA",
    "FOO",
    "drive",
    "Init",
    "",
)
KEYS = (
    "ClassName",
    "Name",
    "Location",
    "Rotation",
    "Start",
    "LinearVelocity",
    "LateralVelocity",
    "AltitudeVelocity",
    "RotationalVelocity",
    "Normalized",
    "PitchAngle",
    "RollAngle",
    "Spin1",
    "Spin2",
    "Type",
    "Link",
    "Value",
    "Order",
    "Bogus",
    "",
)
VALUES = (
    "1",
    "-2.5",
    "0",
    "abc",
    "nan",
    "inf",
    "-inf",
    "1e999",
    "9" * 400,
    "1,2,3",
    "1 2 3",
    "1,2",
    ",,",
    "true",
    "TRUE",
    "false",
    "USARBot.AirRobot",
    "USARBot.P3AT",
    "PlayerStart_0",
    "NoSuch",
    "Robot",
    "Sensor",
    "MisPkg",
    "cam",
    "\x00\x01",
    "é",
    "",
)
JUNK = (b"{", b"}", b"{{", b"}}", b"\r", b"\n", b"\r\n", b"\xff\xfe", b"\x00", b" ", b"\t", b"{ }")


def random_line(rng: np.random.Generator, long_bytes: int = 20000) -> bytes:
    """One random line (ended by CR LF), well-formed or faulty."""
    kind = rng.random()
    if kind < 0.02:
        return b"X" * long_bytes + b"\r\n"  # past the line limit
    if kind < 0.08:
        return b"".join(JUNK[int(i)] for i in rng.integers(0, len(JUNK), int(rng.integers(1, 30)))) + b"\r\n"
    parts = [str(COMMANDS[int(rng.integers(0, len(COMMANDS)))])]
    for _ in range(int(rng.integers(0, 7))):
        key = KEYS[int(rng.integers(0, len(KEYS)))]
        value = VALUES[int(rng.integers(0, len(VALUES)))]
        r = rng.random()
        if r < 0.05:
            parts.append(f"{{{key} {value}")  # unterminated
        elif r < 0.1:
            parts.append(f"{key} {value}}}")  # stray closing brace
        elif r < 0.15:
            parts.append(f"{{{key}}}")  # no value
        else:
            parts.append(f"{{{key} {value}}}")
    sep = " " if rng.random() < 0.9 else ""
    text = sep.join(parts).encode("utf-8", errors="replace")
    if rng.random() < 0.05:
        text += rng.bytes(int(rng.integers(1, 40)))
    end = (b"\r\n", b"\n", b"\r", b"\r\r\n")[int(rng.integers(0, 4))]
    return text + end


def random_lines(rng: np.random.Generator, n: int, long_bytes: int = 20000) -> list[bytes]:
    """``n`` random lines (see :func:`random_line`)."""
    return [random_line(rng, long_bytes) for _ in range(n)]
