"""Importing numba, the optional compiler of MASC's hot loops.

numba probes for coverage.py when it is imported; a module that merely shadows that name (a ``coverage``
folder or script on the path, e.g. a benchmark of the coverage toolbox run from its folder) would break the
import. It is hidden during the import instead, as if coverage.py were absent.
"""

from __future__ import annotations

import importlib.util
import sys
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
