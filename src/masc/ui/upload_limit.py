"""Upload size limits enforced while the body arrives, before anything is parsed or stored.

NiceGUI's upload route parses the whole multipart body (spooling every file to disk) before a page's
handler can look at a file's size, so a size check in the handler alone lets a client make the server
receive and store 100 MB to refuse it afterwards. :class:`UploadLimitMiddleware` sits in front of the
upload routes (``POST /_nicegui/client/<client>/upload/<element>``): a request that declares a
``Content-Length`` over the element's limit is answered **413** at once, without reading its body; a body
sent without a length (chunked) is counted as it arrives and refused with 413 as soon as it passes the
limit; the rest of it is never read. Other requests pass untouched.

The limit of an upload element is its own (``max-total-size``, else ``max-file-size``, set by
:func:`masc.ui.components.upload_button`) plus :data:`MULTIPART_SLACK_BYTES` for the multipart framing;
``limit_of`` finds it (None: the route will answer 404 anyway, so the smallest limit applies).
"""

from __future__ import annotations

import json
import re
from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

UPLOAD_ROUTE = re.compile(r"^/_nicegui/client/(?P<client>[^/]+)/upload/(?P<element>\d+)$")
MULTIPART_SLACK_BYTES = 64 * 1024
"""Allowance for the multipart boundaries and part headers around the files of one upload request."""


class UploadTooLarge(Exception):
    """Raised inside the request when its body passes the limit (caught by the middleware)."""


def refusal_text(limit: int) -> str:
    return f"the upload is larger than the limit of {limit:,} bytes: nothing was stored"


class UploadLimitMiddleware:
    """ASGI middleware: refuse upload bodies over their element's limit while they are received.

    Parameters
    ----------
    app : the wrapped ASGI app
    limit_of : ``(client_id, element_id) -> limit in bytes`` of that upload element, or None when unknown
    default_limit : the limit when ``limit_of`` knows no such element
    """

    def __init__(self, app: ASGIApp, limit_of: Callable[[str, int], int | None], default_limit: int) -> None:
        self.app = app
        self.limit_of = limit_of
        self.default_limit = default_limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        match = UPLOAD_ROUTE.match(scope.get("path", "")) if scope.get("type") == "http" else None
        if match is None or scope.get("method") != "POST":
            await self.app(scope, receive, send)
            return
        limit = self.limit_of(match["client"], int(match["element"]))
        limit = self.default_limit if limit is None else limit
        body_limit = limit + MULTIPART_SLACK_BYTES
        declared = _content_length(scope)
        if declared is not None and declared > body_limit:
            await _refuse(send, limit)
            return
        received = 0
        started = False

        async def counted_receive() -> Message:
            nonlocal received
            message = await receive()
            if message.get("type") == "http.request":
                received += len(message.get("body", b""))
                if received > body_limit:
                    raise UploadTooLarge
            return message

        async def tracked_send(message: Message) -> None:
            nonlocal started
            if message.get("type") == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, counted_receive, tracked_send)
        except UploadTooLarge:
            if not started:
                await _refuse(send, limit)


def _content_length(scope: Scope) -> int | None:
    for name, value in scope.get("headers", ()):
        if name.lower() == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None
    return None


async def _refuse(send: Send, limit: int) -> None:
    body = json.dumps({"detail": refusal_text(limit)}).encode()
    await send(
        {
            "type": "http.response.start",
            "status": 413,
            "headers": [
                (b"content-type", b"application/json"),
                (b"content-length", str(len(body)).encode()),
                (b"connection", b"close"),
            ],
        }
    )
    await send({"type": "http.response.body", "body": body})


def nicegui_limit_of(client_id: str, element_id: int) -> int | None:
    """The limit of a NiceGUI upload element of a live client (its ``max-total-size`` or ``max-file-size``)."""
    from nicegui import Client

    client = Client.instances.get(client_id)
    element = client.elements.get(element_id) if client is not None else None
    if element is None:
        return None
    props = element.props
    for key in ("max-total-size", "max-file-size"):
        value = props.get(key)
        if isinstance(value, int) and value > 0:
            return value
    return None
