"""Opening zenoh sessions for a run: peer mode, no multicast scouting, explicit loopback endpoints.

The world process listens on one endpoint (``tcp/127.0.0.1:<port>`` by default, port 0 meaning a free port
picked at start) and may connect to more (a zenoh router for several hosts). Each agent process, and an outside
program such as ``examples/zenoh_telemetry.py``, connects to the world's endpoint and listens on an ephemeral
port of the same host. Multicast scouting is off; gossip scouting is on, so the peers that reached the world
learn each other's endpoints from it and connect directly (zenoh's peers do not forward for one another): an
outside subscriber hears the agents' telemetry, and nothing is discovered beyond the endpoints given.
"""

from __future__ import annotations

import json
import re
import socket
from collections.abc import Sequence
from typing import Any

from masc.core.errors import MascError


class TransportError(MascError):
    """A run over a transport could not start: zenoh missing, an endpoint taken, an agent not picklable."""


def import_zenoh() -> Any:
    try:
        import zenoh
    except ImportError:
        raise TransportError(
            "runtime.transport: zenoh needs the eclipse-zenoh package (pip install 'masc[zenoh]')"
        ) from None
    if not hasattr(zenoh, "open"):  # a script or folder called zenoh first on the path
        where = getattr(zenoh, "__file__", None) or "a namespace folder"
        raise TransportError(f"runtime.transport: {where} shadows the eclipse-zenoh package (rename it)")
    return zenoh


def resolve_listen(endpoint: str) -> str:
    """``endpoint`` with port 0 replaced by a free TCP port on its host (the world's listening endpoint)."""
    m = re.match(r"^(tcp)/(.+):0$", endpoint)
    if m is None:
        return endpoint
    host = m.group(2).strip("[]")
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        port = s.getsockname()[1]
    return f"tcp/{m.group(2)}:{port}"


def peer_listen(world_endpoint: str) -> str:
    """An ephemeral listening endpoint on the host of ``world_endpoint`` (for a peer that joins the world)."""
    protocol, rest = world_endpoint.split("/", 1)
    host = rest.rsplit(":", 1)[0]
    return f"{protocol}/{host}:0"


def join_session(world_endpoint: str) -> Any:
    """A session of a peer that joins the world listening at ``world_endpoint`` (an agent, an outside program)."""
    return open_session(listen=[peer_listen(world_endpoint)], connect=[world_endpoint])


def config_json(listen: Sequence[str] = (), connect: Sequence[str] = ()) -> str:
    """The zenoh configuration (JSON5) of a session of a run."""
    return json.dumps(
        {
            "mode": "peer",
            "listen": {"endpoints": list(listen)},
            "connect": {"endpoints": list(connect)},
            "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": True}},
        }
    )


def open_session(listen: Sequence[str] = (), connect: Sequence[str] = ()) -> Any:
    """An open zenoh session; a :class:`TransportError` names the endpoints when zenoh refuses them."""
    zenoh = import_zenoh()
    try:
        return zenoh.open(zenoh.Config.from_json5(config_json(listen, connect)))
    except zenoh.ZError as err:
        raise TransportError(
            f"runtime.zenoh: cannot open a session listening on {list(listen)} and connecting to {list(connect)}: {err}"
        ) from None
