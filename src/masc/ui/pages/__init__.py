"""Toolbox pages richer than the generic one, registered by toolbox name."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

SPECIAL: dict[str, Callable[..., Any]] = {}
