"""The Matlab subset of the seed's parameter files: statements, ``if`` blocks and expressions.

:func:`parse_program` cuts a file into statements (brackets and ``...`` join lines, ``%`` starts a comment);
:class:`Expr` evaluates one expression: numbers, names, ``+ - * /``, parentheses, matrices, ``glob.tim`` only
linearly (:class:`Lin`), ``TT`` only as ``TT*[...]``. Every number and result is finite, division by zero and
nesting deeper than :data:`MAX_NESTING` (brackets) or :data:`MAX_IF_NESTING` (``if``) are errors with the line.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

MAX_NESTING = 50
MAX_IF_NESTING = 20


class MatlabError(Exception):
    def __init__(self, line: int, reason: str) -> None:
        super().__init__(reason)
        self.line = line
        self.reason = reason


@dataclass(frozen=True)
class Lin:
    """``c0 + c1 * glob.tim``."""

    c0: float
    c1: float


class TimeRotation:
    """The shape rotation TT: only ``TT * [vector]`` is allowed (offsets are in the formation frame)."""


Value = Any


# ----------------------------------------------------------------------------------------------- statements
@dataclass
class Stmt:
    line: int
    kind: str  # "assign" | "if"
    target: str = ""
    expr: str = ""
    branches: list[tuple[str | None, list[Stmt]]] = field(default_factory=list)


def _logical_lines(text: str) -> list[tuple[int, str]]:
    """Comment-free statements with their first line number; brackets and ``...`` join lines."""
    out: list[tuple[int, str]] = []
    buf, start, depth = "", 0, 0
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("%", 1)[0].rstrip()
        cont = line.endswith("...")
        if cont:
            line = line[:-3]
        if not buf:
            start = no
        buf += (" ; " if depth > 0 and buf and not buf.rstrip().endswith(("[", ";")) else " ") + line
        depth += line.count("[") - line.count("]")
        if depth < 0:
            raise MatlabError(no, "unbalanced ']'")
        if depth > 0 or cont:
            continue
        for part in _split_statements(buf):
            if part.strip():
                out.append((start, part.strip()))
        buf = ""
    if buf.strip():
        raise MatlabError(start, "unterminated '[' (missing ']')")
    return out


def _split_statements(s: str) -> list[str]:
    parts, cur, depth = [], "", 0
    for ch in s:
        if ch in "[(":
            depth += 1
        elif ch in "])":
            depth -= 1
        if ch in ";," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    parts.append(cur)
    return parts


def parse_program(text: str) -> list[Stmt]:
    lines = _logical_lines(text)
    pos = 0

    def block(stop: tuple[str, ...], depth: int = 0) -> tuple[list[Stmt], str, int]:
        nonlocal pos
        if depth > MAX_IF_NESTING:
            raise MatlabError(lines[pos - 1][0], f"'if' blocks nested more than {MAX_IF_NESTING} deep")
        body: list[Stmt] = []
        while pos < len(lines):
            no, s = lines[pos]
            kw = re.match(r"(if|elseif|else|end|for|while|switch|function)\b", s)
            word = kw.group(1) if kw else s.split()[0]
            if word in stop:
                pos += 1
                return body, s, no
            if word in ("else", "elseif", "end") and not stop:
                raise MatlabError(no, f"'{word}' without a matching 'if'")
            pos += 1
            if word == "if":
                branches: list[tuple[str | None, list[Stmt]]] = []
                cond: str | None = s[2:].strip()
                while True:
                    sub, ender, eno = block(("else", "elseif", "end"), depth + 1)
                    branches.append((cond, sub))
                    kw2 = re.match(r"(elseif|else|end)\b", ender)
                    w = kw2.group(1) if kw2 else ender
                    if w == "end":
                        break
                    if w == "else":
                        cond = None
                    else:
                        cond = ender[6:].strip()
                body.append(Stmt(no, "if", branches=branches))
                continue
            if word in ("for", "while", "switch", "function", "else", "elseif", "end"):
                raise MatlabError(no, f"'{word}' is not supported here (only if/else schedules on glob.tim)")
            m = re.fullmatch(r"([A-Za-z_][\w.]*(?:\([^)]*\)(?:\.\w+)?)?)\s*=(?!=)\s*(.+)", s)
            if not m:
                raise MatlabError(no, f"cannot read statement {s!r} (expected 'name = value')")
            body.append(Stmt(no, "assign", target=m.group(1).replace(" ", ""), expr=m.group(2).strip()))
        if stop:
            raise MatlabError(lines[-1][0] if lines else 1, "missing 'end'")
        return body, "", 0

    stmts, _, _ = block(())
    return stmts


# ---------------------------------------------------------------------------------------------- expressions
_TOKEN = re.compile(
    r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_][\w]*(?:\.[A-Za-z_]\w*)*)"
    r"|(\S))"
)


class Expr:
    def __init__(self, text: str, env: dict[str, Value], line: int, tim: float | None) -> None:
        self.toks: list[tuple[str, str]] = []
        for m in _TOKEN.finditer(text):
            if m.group(1):
                self.toks.append(("num", m.group(1)))
            elif m.group(2):
                self.toks.append(("name", m.group(2)))
            elif m.group(3):
                self.toks.append(("op", m.group(3)))
        self.i = 0
        self.depth = 0
        self.env, self.line, self.tim, self.text = env, line, tim, text

    def fail(self, why: str) -> MatlabError:
        shown = self.text if len(self.text) <= 80 else f"{self.text[:60]}...{self.text[-12:]}"
        return MatlabError(self.line, f"{why} in {shown!r}")

    def peek(self) -> tuple[str, str] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self) -> tuple[str, str]:
        t = self.peek()
        if t is None:
            raise self.fail("unexpected end of expression")
        self.i += 1
        return t

    def parse(self) -> Value:
        v = self.sum()
        if self.peek() is not None:
            raise self.fail(f"unexpected {self.peek()[1]!r}")  # type: ignore[index]
        return v

    def sum(self) -> Value:
        v = self.product()
        while (t := self.peek()) is not None and t[1] in "+-" and t[0] == "op":
            self.take()
            w = self.product()
            v = arith(v, w, t[1], self)
        return v

    def product(self) -> Value:
        v = self.unary()
        while (t := self.peek()) is not None and t[0] == "op" and t[1] in "*/":
            self.take()
            w = self.unary()
            v = arith(v, w, t[1], self)
        return v

    def unary(self) -> Value:
        sign = 1.0
        while (t := self.peek()) is not None and t in (("op", "-"), ("op", "+")):  # a loop: '- - - 1' is flat
            self.take()
            sign = -sign if t[1] == "-" else sign
        v = self.atom()
        return v if sign > 0 else arith(-1.0, v, "*", self)

    def enter(self) -> None:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise self.fail(f"brackets nested more than {MAX_NESTING} deep")

    def atom(self) -> Value:
        kind, tok = self.take()
        if kind == "num":
            x = float(tok)
            if not math.isfinite(x):
                raise self.fail(f"the number {tok} is too large")
            return x
        if kind == "name":
            if self.peek() == ("op", "("):
                raise self.fail(f"function calls or indexing ('{tok}(...)') are not supported")
            if tok == "glob.tim":
                if self.tim is None:
                    raise self.fail("glob.tim may only appear inside an if/else schedule")
                return Lin(0.0, 1.0)
            if tok == "TT":
                return TimeRotation()
            if tok == "pi":
                return math.pi
            if tok not in self.env:
                raise self.fail(f"'{tok}' is not defined")
            return self.env[tok]
        if tok == "(":
            self.enter()
            v = self.sum()
            if self.take() != ("op", ")"):
                raise self.fail("missing ')'")
            self.depth -= 1
            return v
        if tok == "[":
            self.enter()
            v = self.matrix()
            self.depth -= 1
            return v
        raise self.fail(f"unexpected {tok!r}")

    def matrix(self) -> Value:
        depth, j = 1, self.i
        while j < len(self.toks) and depth:
            if self.toks[j] == ("op", "["):
                depth += 1
            elif self.toks[j] == ("op", "]"):
                depth -= 1
            j += 1
        if depth:
            raise self.fail("missing ']'")
        inner = self.toks[self.i : j - 1]
        self.i = j
        rows: list[list[Value]] = [[]]
        cur: list[tuple[str, str]] = []

        def flush() -> None:
            if cur:
                sub = Expr("", self.env, self.line, self.tim)
                sub.toks, sub.text, sub.depth = list(cur), self.text, self.depth
                rows[-1].append(sub.parse())
                cur.clear()

        prev: tuple[str, str] | None = None
        for t in inner:
            if t == ("op", ";"):
                flush()
                rows.append([])
            elif t == ("op", ","):
                flush()
            else:
                operand_start = t[0] in ("num", "name") or t in (("op", "("), ("op", "["))
                prev_end = prev is not None and (prev[0] in ("num", "name") or prev in (("op", ")"), ("op", "]")))
                if cur and prev_end and operand_start:
                    flush()
                cur.append(t)
            prev = t
        flush()
        rows = [r for r in rows if r]
        try:
            blocks = [np.hstack([np.atleast_2d(np.asarray(x, dtype=float)) for x in r]) for r in rows]
            return np.vstack(blocks) if blocks else np.zeros((0, 0))
        except (TypeError, ValueError):
            raise self.fail("matrices may hold numbers and matrices of matching sizes only") from None


def arith(a: Value, b: Value, op: str, ex: Expr) -> Value:
    """``a op b``, refusing a division by zero and any result that is not finite."""
    out = _arith_raw(a, b, op, ex)
    parts = [out.c0, out.c1] if isinstance(out, Lin) else ([] if isinstance(out, TimeRotation) else np.ravel(out))
    if not np.all(np.isfinite(np.asarray(parts, dtype=float))):
        raise ex.fail("the result is not a finite number")
    return out


def _arith_raw(a: Value, b: Value, op: str, ex: Expr) -> Value:
    if isinstance(a, TimeRotation):
        if op == "*" and isinstance(b, np.ndarray):
            return b
        raise ex.fail("TT may only multiply a vector, as TT*[...]")
    if isinstance(a, Lin) or isinstance(b, Lin):
        la = a if isinstance(a, Lin) else (Lin(float(a), 0.0) if isinstance(a, float) else None)
        lb = b if isinstance(b, Lin) else (Lin(float(b), 0.0) if isinstance(b, float) else None)
        if la is None or lb is None:
            raise ex.fail("glob.tim may only be used with scalars")
        if op == "+":
            return Lin(la.c0 + lb.c0, la.c1 + lb.c1)
        if op == "-":
            return Lin(la.c0 - lb.c0, la.c1 - lb.c1)
        if op == "*" and (la.c1 == 0 or lb.c1 == 0):
            return Lin(la.c0 * lb.c0, la.c0 * lb.c1 + la.c1 * lb.c0)
        if op == "/" and lb.c1 == 0 and lb.c0 != 0:
            return Lin(la.c0 / lb.c0, la.c1 / lb.c0)
        raise ex.fail("only linear expressions of glob.tim are supported")
    if op == "+":
        return a + b
    if op == "-":
        return a - b
    if op == "*":
        return a * b if (np.ndim(a) == 0 or np.ndim(b) == 0) else a @ b
    if np.ndim(b) != 0:
        raise ex.fail("division by a matrix is not supported")
    if float(b) == 0.0:
        raise ex.fail("division by zero")
    return a / b
