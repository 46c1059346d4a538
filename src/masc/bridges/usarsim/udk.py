"""How the UDK USARSim server reads a line: its lenient parser, number and vector conversions, reproduced.

The simulator server reads client lines with these rules, so that a client that works against UDK works here
(and a client tested here meets no surprise on UDK). Facts from the server's UnrealScript sources
(hrnr/robocup-usarsim, ``Development/Src``):

* ``USARUtility/MessageParser.uc``: a line ends at the first CR or LF; leading CR/LF are skipped.
* ``USARUtility/ParsedMessage.uc``: the line is trimmed of blanks (spaces only); the command is the trimmed text
  before the first ``{`` (so ``DRIVE{...}`` and ``DRIVE junk {...}`` are commands ``DRIVE`` and ``DRIVE junk``);
  then, repeatedly, the text between the first ``{`` and the first ``}`` is one block, the key runs to its first
  space and the value is the trimmed rest; the loop stops when either brace is missing (an unterminated ``{`` is
  dropped, the segments before it kept). A block without a space has an empty key. ``GetArgVal`` compares keys
  case-insensitively (``~=``), returns the first match, and stops at the first empty key (later keys are
  invisible). A missing key reads as the empty string.
* ``BotConnection.uc``: the command is compared upper-cased (``Caps``); unknown commands are ignored.
* UnrealScript's ``float(s)`` reads the longest leading number of ``s`` and 0 when there is none (``"abc"`` -> 0,
  ``"1.5m"`` -> 1.5, ``"1 2 3"`` -> 1).
* ``USARUtility/Utilities.uc`` ``ParseVector``: ``X = float(text before the first ',')``, then
  ``Y = float(text before the next ',')`` and ``Z = float(the rest)``; with no comma the "text before" is empty,
  so ``"a b c"`` reads as ``(0, 0, a)`` and ``"1,2"`` as ``(1, 0, 2)``; ``"1,2,3,4"`` as ``(1, 2, 3)``. It never
  fails.

Where UDK's leniency can hide a user's mistake (a number that is not one, an unterminated segment, a value
after an empty key), :func:`parse_udk` and the conversions report a warning; the server logs it (rate-limited)
and applies the value as UDK would.
"""

from __future__ import annotations

import math
import re

from masc.bridges.usarsim.protocol import Message, Vec3

_NUMBER_PREFIX = re.compile(r"[ \t]*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)")


def udk_float(text: str) -> tuple[float, str | None]:
    """UnrealScript's ``float(text)``: the leading number, 0 without one; and a warning when ``text`` is not one.

    A number too large for a float (``1e999``) reads as 0 with a warning: UDK would carry an infinity into its
    physics, which no plan wants.
    """
    m = _NUMBER_PREFIX.match(text)
    if m is None:
        return 0.0, (f"{text[:40]!r} is not a number (read as 0, as UDK does)" if text.strip() else None)
    x = float(m.group(1))
    if not math.isfinite(x):
        return 0.0, f"{text[:40]!r} overflows (read as 0)"
    rest = text[m.end() :].strip(" \t")
    if rest:
        return x, f"{text[:40]!r} is not a number (read as {x:g}, its leading number, as UDK does)"
    return x, None


def udk_vector(text: str) -> tuple[Vec3, list[str]]:
    """``Utilities.ParseVector`` (see module doc): never fails; warnings for parts that are not numbers."""
    warnings: list[str] = []
    if text == "":
        return (0.0, 0.0, 0.0), warnings

    def num(part: str) -> float:
        x, w = udk_float(part)
        if w:
            warnings.append(w)
        return x

    i = text.find(",")
    x = num(text[:i]) if i >= 0 else 0.0
    rest = text[i + 1 :] if i >= 0 else text
    j = rest.find(",")
    y = num(rest[:j]) if j >= 0 else 0.0
    z = num(rest[j + 1 :] if j >= 0 else rest)
    if text.count(",") != 2:
        warnings.append(f"vector {text[:40]!r} is not 'x,y,z' (read as {x:g},{y:g},{z:g}, as UDK does)")
    return (x, y, z), warnings


def parse_udk(line: str) -> tuple[Message, list[str]]:
    """Parse one line (without its terminator) as ``ParsedMessage.ParseMessage`` does; never fails.

    Returns the message (command as sent, trimmed; segments up to the first empty key, which ``GetArgVal``
    never looks past) and warnings about what UDK silently tolerates.
    """
    warnings: list[str] = []
    text = line.strip(" ")
    brace = text.find("{")
    command = (text if brace < 0 else text[:brace]).strip(" ")
    segments: list[tuple[str, str]] = []
    visible = True
    rest = text
    while True:
        i, j = rest.find("{"), rest.find("}")
        if i < 0 or j < 0:
            if i >= 0:
                warnings.append(f"unterminated segment {rest[i : i + 40]!r} ignored, as UDK does")
            break
        block = rest[i + 1 : j].strip(" ") if j > i else ""
        sp = block.find(" ")
        key, value = (block[:sp].strip(" "), block[sp:].strip(" ")) if sp >= 0 else ("", block)
        if visible:
            if key == "":
                visible = False
                if block:
                    warnings.append(f"segment {{{block[:40]}}} has no value; UDK ignores it and every later one")
            else:
                segments.append((key, value))
        rest = rest[j + 1 :]
    return Message(command, tuple(segments)), warnings


def udk_command(msg: Message) -> str:
    """The command as ``BotConnection.ProcessAction`` switches on it: upper-cased (``Caps``)."""
    return msg.command.upper()
