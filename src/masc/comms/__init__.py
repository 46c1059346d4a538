"""The network model: who hears whom (range, line of sight, loss, delay)."""

from masc.comms.network import (
    Message,
    Network,
    NetworkParams,
    NetworkStats,
    algebraic_connectivity,
    estimate_size_bytes,
    is_connected,
)

__all__ = [
    "Message",
    "Network",
    "NetworkParams",
    "NetworkStats",
    "algebraic_connectivity",
    "estimate_size_bytes",
    "is_connected",
]
