"""Helpers and fixtures of the UI tests (imported by the test modules; not a conftest, so that the root
conftest module keeps its name): a simulated NiceGUI user and a real server for the browser tests."""

from __future__ import annotations

import asyncio
import contextlib
import os
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import pytest

HERE = Path(__file__).resolve().parent
SRC = HERE.parents[1] / "src"
sys.path.insert(0, str(HERE))
ARTIFACTS = HERE.parents[1] / "test-artifacts"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]


@contextlib.asynccontextmanager
async def simulated_user(runs_root: Path) -> AsyncIterator[object]:
    """A NiceGUI testing ``User`` on the app of ``ui_main.py`` (runs written under ``runs_root``)."""
    from nicegui.testing.user_simulation import user_simulation

    os.environ["MASC_UI_TEST_RUNS"] = str(runs_root)
    failure: BaseException | None = None
    # NiceGUI's reset drops the modules of the page functions (and their parents: ``masc``) from sys.modules;
    # put them back afterwards so later tests in this process keep one copy of every masc module
    saved = {k: m for k, m in sys.modules.items() if k == "masc" or k.startswith("masc.")}
    async with user_simulation(main_file=HERE / "ui_main.py") as user:
        try:
            yield user
        except BaseException as err:  # leave the app normally (its shutdown stops the timers), then fail
            failure = err
    sys.modules.update(saved)
    if failure is not None:
        raise failure


async def wait_for_marker(user: Any, marker: str, timeout_s: float = 60.0) -> None:
    for _ in range(int(timeout_s / 0.2)):
        try:
            await user.should_see(marker=marker, retries=1)
            return
        except AssertionError:
            await asyncio.sleep(0.2)
    await user.should_see(marker=marker)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_http(url: str, timeout_s: float = 60.0, proc: subprocess.Popen[bytes] | None = None) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"server exited with code {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=2):
                return
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            time.sleep(0.3)
    raise TimeoutError(f"{url} did not answer within {timeout_s} s")


@contextlib.contextmanager
def server_process(args: list[str], port: int, cwd: Path, log: Path) -> Iterator[str]:
    """Start a UI server subprocess, wait until it answers, stop it at the end (bounded in time)."""
    env = {**os.environ, "PYTHONPATH": str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", ""), "MPLBACKEND": "Agg"}
    env.pop("PYTEST_CURRENT_TEST", None)  # NiceGUI would think it runs inside pytest and pick another port
    with log.open("wb") as fh:
        proc = subprocess.Popen(
            [sys.executable, *args], cwd=cwd, env=env, stdout=fh, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL
        )
        base = f"http://127.0.0.1:{port}"
        try:
            try:
                wait_http(base + "/runs", 90, proc)
            except (RuntimeError, TimeoutError) as err:
                raise RuntimeError(f"{err}; server log:\n{log.read_text(errors='replace')[-3000:]}") from None
            yield base
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=15)


def run_ui_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Path]]:
    """The UI (every installed toolbox plus the toy one) on a free port; yields (base URL, runs root)."""
    root = tmp_path_factory.mktemp("ui-server")
    runs = root / "runs"
    port = free_port()
    with server_process([str(HERE / "ui_serve_app.py"), str(port), str(runs)], port, root, root / "server.log") as url:
        yield url, runs
