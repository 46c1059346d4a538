"""Shared test fixtures."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import settings

os.environ.setdefault("MPLBACKEND", "Agg")

# no timing in unit tests: a shared 2-core machine can make any example slow (speed is benchmarked in
# benchmarks/), so hypothesis gets no per-example deadline
settings.register_profile("masc", deadline=None)
settings.load_profile("masc")

SRC = Path(__file__).resolve().parents[1] / "src"

MascCli = Callable[..., subprocess.CompletedProcess[str]]


def run_masc(*args: str, cwd: Path | None = None, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    """Run ``python -m masc ARGS`` on this source tree in a subprocess, as a user would."""
    env = {**os.environ, "PYTHONPATH": str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", ""), "COLUMNS": "200"}
    return subprocess.run(
        [sys.executable, "-m", "masc", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
        env=env,
        stdin=subprocess.DEVNULL,
    )


@pytest.fixture
def masc_cli() -> MascCli:
    """The ``masc`` command of this source tree: ``masc_cli("formation", "run", ...)``."""
    return run_masc
