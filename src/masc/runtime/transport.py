"""Transports by name: how a scenario's ``runtime.transport`` becomes the loop that runs it.

A transport swaps how observations, commands and messages travel between the world and the agents; its loop
has :func:`~masc.runtime.loop.run_loop`'s signature and semantics (:class:`~masc.runtime.loop.LoopFn`).
``inprocess`` is :func:`run_loop` itself. Other transports live above the toolboxes (``masc.transports``), so the
runtime cannot import them: they register a factory here when their package is imported, and an installed
distribution may also name one under the entry-point group ``masc.transports`` (found when first asked for).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from importlib.metadata import entry_points
from typing import Any

from masc.core.errors import MascError
from masc.runtime.loop import LoopFn, run_loop

TransportFactory = Callable[[Mapping[str, Any]], LoopFn]
"""``settings -> loop``: the transport's loop, configured (endpoints, timeouts) from the scenario's block."""

ENTRY_POINT_GROUP = "masc.transports"

_FACTORIES: dict[str, TransportFactory] = {"inprocess": lambda settings: run_loop}


class TransportUnavailable(MascError):
    """A scenario names a transport that is neither registered nor installed."""


def register_transport(name: str, factory: TransportFactory) -> None:
    """Make ``name`` a transport (a later registration of the same name replaces the earlier one)."""
    _FACTORIES[name] = factory


def transport_loop(name: str, settings: Mapping[str, Any] | None = None) -> LoopFn:
    """The loop of transport ``name``, configured with ``settings``."""
    factory = _FACTORIES.get(name)
    if factory is None:
        for ep in entry_points(group=ENTRY_POINT_GROUP, name=name):
            factory = ep.load()
            _FACTORIES[name] = factory
            break
    if factory is None:
        raise TransportUnavailable(
            f"transport {name!r} is not available (known: {sorted(_FACTORIES)}); "
            f"`import masc.transports` registers the project's own (zenoh needs `pip install masc[zenoh]`)"
        )
    return factory(settings or {})
