"""Toolbox pages richer than the generic one, by toolbox name (``module:function``, imported when used)."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

SPECIAL: dict[str, str] = {
    "coverage": "masc.ui.pages.playback:coverage_page",
    "formation": "masc.ui.pages.formation:page",
    "search": "masc.ui.pages.playback:search_page",
    "tasking": "masc.ui.pages.tasking:page",
    "vision": "masc.ui.pages.vision:page",
}


def special_builder(name: str) -> Callable[..., Any] | None:
    """The page builder of toolbox ``name``, or None when it has none (the generic page is used)."""
    target = SPECIAL.get(name)
    if target is None:
        return None
    module, func = target.split(":")
    return getattr(importlib.import_module(module), func)  # type: ignore[no-any-return]
