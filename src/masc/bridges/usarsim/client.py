"""An asyncio client of the USARSim protocol: one connection, i.e. one robot.

``connect()`` opens the socket within ``connect_timeout_s`` (retrying ``connect_attempts`` times with a growing
pause) and reads the server's greeting ``NFO``; ``send()`` writes a message; ``recv()`` returns the next decoded
message, skipping (and logging) malformed or oversized lines and unknown commands; ``close()`` shuts the socket
down. A lost connection raises :class:`ConnectionLost`; the caller decides whether to ``connect()`` again (a new
connection is a new robot, so it must INIT again).

The client is silent apart from :mod:`logging` (logger ``masc.bridges.usarsim.client``).
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections import deque
from dataclasses import dataclass

from masc.bridges.usarsim.protocol import (
    MAX_LINE_BYTES,
    Conf,
    GameInfo,
    GetConf,
    GetStartPoses,
    LineBuffer,
    Message,
    StartPoses,
    TypedMessage,
    encode,
    parse,
)
from masc.core.errors import DeviceError, ProtocolError

log = logging.getLogger(__name__)


class ConnectionLost(DeviceError):
    """The server closed the connection (or the socket failed) while it was in use."""


class ServerRefused(ConnectionLost):
    """The server refused the connection and said why (``ERR {Reason ...}``, e.g. its connection limit)."""


@dataclass(frozen=True)
class ClientConfig:
    """Connection settings (seconds)."""

    host: str = "127.0.0.1"
    port: int = 3000
    connect_timeout_s: float = 5.0
    connect_attempts: int = 3
    retry_delay_s: float = 0.5
    greeting_timeout_s: float = 5.0
    max_line_bytes: int = MAX_LINE_BYTES


class UsarClient:
    """One connection to a USARSim server."""

    def __init__(self, config: ClientConfig | None = None, label: str = "") -> None:
        self.config = config or ClientConfig()
        self.label = label or f"{self.config.host}:{self.config.port}"
        self._reader: asyncio.StreamReader | None = None
        self._writer: asyncio.StreamWriter | None = None
        self._buffer = LineBuffer(self.config.max_line_bytes)
        self._pending: deque[str | None] = deque()
        self._early: deque[TypedMessage] = deque()
        self.game_info: GameInfo | None = None
        self.malformed = 0
        self.connects = 0

    @property
    def connected(self) -> bool:
        return self._writer is not None and not self._writer.is_closing()

    async def connect(self) -> GameInfo | None:
        """Open the connection and read the greeting NFO (None if the server sent another message first).

        Raises
        ------
        DeviceError
            No connection after ``connect_attempts`` tries.
        """
        await self.close()
        cfg = self.config
        last: str = ""
        for attempt in range(1, max(1, cfg.connect_attempts) + 1):
            try:
                self._reader, self._writer = await asyncio.wait_for(
                    asyncio.open_connection(cfg.host, cfg.port, limit=cfg.max_line_bytes * 2), cfg.connect_timeout_s
                )
                break
            except TimeoutError:
                last = f"timed out after {cfg.connect_timeout_s:g} s"
            except OSError as err:
                last = err.strerror or str(err)
            log.info("%s: connect attempt %d failed: %s", self.label, attempt, last)
            if attempt < cfg.connect_attempts:
                await asyncio.sleep(cfg.retry_delay_s * attempt)
        else:
            raise DeviceError(f"cannot connect to USARSim at {cfg.host}:{cfg.port}: {last}")
        self._buffer = LineBuffer(cfg.max_line_bytes)
        self._pending.clear()
        self._early.clear()
        self.connects += 1
        try:
            first = await asyncio.wait_for(self.recv(), cfg.greeting_timeout_s)
        except TimeoutError:
            log.warning("%s: no greeting from the server within %g s", self.label, cfg.greeting_timeout_s)
            return None
        if isinstance(first, GameInfo):
            self.game_info = first
            return first
        self._early.append(first)
        log.info("%s: server did not greet with NFO (got %s)", self.label, type(first).__name__)
        return None

    async def send(self, msg: TypedMessage | Message) -> None:
        """Write one message.

        Raises
        ------
        ConnectionLost
            The connection is closed or broke.
        """
        if self._writer is None or self._writer.is_closing():
            raise ConnectionLost(f"{self.label}: not connected")
        try:
            self._writer.write(encode(msg))
            await self._writer.drain()
        except (ConnectionError, OSError) as err:
            self._drop()
            raise ConnectionLost(f"{self.label}: connection lost while sending: {err}") from None

    def _drop(self) -> None:
        writer, self._writer, self._reader = self._writer, None, None
        if writer is not None:
            with contextlib.suppress(Exception):
                writer.close()

    async def _next_line(self) -> str:
        while True:
            while self._pending:
                line = self._pending.popleft()
                if line is None:
                    continue
                return line
            if self._reader is None:
                raise ConnectionLost(f"{self.label}: not connected")
            try:
                data = await self._reader.read(65536)
            except (ConnectionError, OSError) as err:
                self._drop()
                raise ConnectionLost(f"{self.label}: connection lost: {err}") from None
            if not data:
                self._drop()
                raise ConnectionLost(f"{self.label}: server closed the connection")
            for line in self._buffer.feed(data):
                if line is None:
                    self.malformed += 1
                    log.warning(
                        "%s: oversized line (> %d bytes) from the server dropped",
                        self.label,
                        self.config.max_line_bytes,
                    )
                else:
                    self._pending.append(line)

    async def recv(self) -> TypedMessage:
        """The next well-formed message of a known command (others are logged and skipped).

        Raises
        ------
        ConnectionLost
            The server closed the connection.
        """
        if self._early:
            return self._early.popleft()
        while True:
            line = await self._next_line()
            try:
                msg = parse(line)
            except ProtocolError as err:
                self.malformed += 1
                log.warning("%s: malformed line from the server ignored: %s", self.label, err)
                continue
            if isinstance(msg, Message) and msg.command == "ERR":
                self._drop()
                raise ServerRefused(f"{self.label}: server says: {msg.get('Reason') or 'refused'}")
            if isinstance(msg, Message):
                log.debug("%s: unknown command %s ignored", self.label, msg.command)
                continue
            return msg

    async def request(self, msg: TypedMessage, reply: type, timeout_s: float = 5.0) -> TypedMessage:
        """Send ``msg`` and wait for the first message of type ``reply`` (others are dropped).

        Raises
        ------
        DeviceError
            No reply within ``timeout_s``.
        """
        await self.send(msg)

        async def wait() -> TypedMessage:
            while True:
                m = await self.recv()
                if isinstance(m, reply):
                    return m

        try:
            return await asyncio.wait_for(wait(), timeout_s)
        except TimeoutError:
            raise DeviceError(f"{self.label}: no {reply.__name__} reply within {timeout_s:g} s") from None

    async def start_poses(self, timeout_s: float = 5.0) -> StartPoses:
        m = await self.request(GetStartPoses(), StartPoses, timeout_s)
        assert isinstance(m, StartPoses)
        return m

    async def conf(self, type_: str = "Robot", timeout_s: float = 5.0) -> Conf:
        m = await self.request(GetConf(type_), Conf, timeout_s)
        assert isinstance(m, Conf)
        return m

    async def close(self) -> None:
        """Close the connection (idempotent); waits briefly for the socket to shut."""
        writer, self._writer, self._reader = self._writer, None, None
        if writer is None:
            return
        with contextlib.suppress(Exception):
            writer.close()
            await asyncio.wait_for(writer.wait_closed(), 1.0)

    async def __aenter__(self) -> UsarClient:
        await self.connect()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()
