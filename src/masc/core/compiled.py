"""Importing numba, the optional compiler of MASC's hot loops.

numba probes for coverage.py when it is imported; a module that merely shadows that name (a ``coverage``
folder or script on the path, e.g. a benchmark of the coverage toolbox run from its folder) would break the
import. It is hidden during the import instead, as if coverage.py were absent.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from functools import cache
from pathlib import Path
from typing import Any


def _is_coverage_py(origin: str | None) -> bool:
    return origin is not None and (Path(origin).parent / "control.py").is_file()


def import_numba() -> Any:
    """The numba module (ImportError when it is not installed)."""
    loaded = sys.modules.get("coverage")
    if loaded is not None:
        shadowed = not _is_coverage_py(getattr(loaded, "__file__", None))
    else:
        spec = importlib.util.find_spec("coverage")
        shadowed = spec is not None and not _is_coverage_py(spec.origin)
    if not shadowed:
        import numba

        return numba
    sys.modules["coverage"] = None  # type: ignore[assignment]  # import coverage -> ImportError, as when absent
    try:
        import numba
    finally:
        if loaded is not None:
            sys.modules["coverage"] = loaded
        else:
            del sys.modules["coverage"]
    return numba


@cache
def compiled_or_none(module: str, name: str) -> Any:
    """``module.name``, a compiled kernel, when numba is installed; None when it is not (the numpy version serves).

    Imported on first use, so that commands that never reach the kernel do not pay numba's import."""
    try:
        return getattr(importlib.import_module(module), name)
    except ImportError:
        return None
