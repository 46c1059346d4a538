"""Transports: the agents of a run hosted outside the simulator's process.

``zenoh``: every agent its own OS process, talking to one world process over eclipse-zenoh in lockstep
(:mod:`masc.transports.lockstep`). Importing this package registers it with
:func:`masc.runtime.transport.register_transport`; zenoh itself is imported only when a run uses it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from masc.runtime.loop import LoopFn
from masc.runtime.transport import register_transport


def zenoh_transport(settings: Mapping[str, Any]) -> LoopFn:
    """The lockstep loop over zenoh, configured from a scenario's ``runtime.zenoh`` block."""
    from masc.transports.lockstep import LockstepSettings, lockstep_loop

    return lockstep_loop(LockstepSettings.from_mapping(settings))


register_transport("zenoh", zenoh_transport)

__all__ = ["zenoh_transport"]
