"""Headless chromium against a real server: the USARSim page flies the shipped schedules and stops its
simulator when the tab closes; runs show one progress row per stage; long metric values wrap; plots have
human captions. Screenshots go to ``test-artifacts/ui-*.png``."""

from __future__ import annotations

import json
import os
import re
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from ui_helpers import ARTIFACTS, CHROMIUM, CHROMIUM_ARGS, free_port, server_process

from masc.sim.registry import discover

pytestmark = pytest.mark.browser
HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def ui_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Path, int]]:
    """The UI (every toolbox and the toy one) on a free port: (base URL, runs root, server pid)."""
    root = tmp_path_factory.mktemp("ui-more")
    runs = root / "runs"
    port = free_port()
    args = [str(HERE / "ui_serve_app.py"), str(port), str(runs)]
    with server_process(args, port, root, root / "server.log") as url:
        yield url, runs, _pid_listening_on(port)


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, timeout=60_000)
        try:
            yield b
        finally:
            b.close()


@pytest.fixture
def page(browser: Any) -> Iterator[Any]:
    pg = browser.new_page(viewport={"width": 1400, "height": 1000})
    pg.set_default_timeout(60_000)
    try:
        yield pg
    finally:
        if not pg.is_closed():
            pg.close()


def shot(page: Any, name: str) -> None:
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"ui-{name}.png"), full_page=True)


# ------------------------------------------------------------------- listening sockets of the server process


def _listening() -> dict[int, int]:
    """inode -> port of every listening TCP socket (IPv4 and IPv6)."""
    out: dict[int, int] = {}
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        if not os.path.exists(table):
            continue
        for line in Path(table).read_text().splitlines()[1:]:
            f = line.split()
            if f[3] == "0A":  # LISTEN
                out[int(f[9])] = int(f[1].rsplit(":", 1)[1], 16)
    return out


def _ports_of(pid: int) -> set[int]:
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(int(target[8:-1]))
    return {port for inode, port in _listening().items() if inode in inodes}


def _pid_listening_on(port: int) -> int:
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                if port in _ports_of(int(proc.name)):
                    return int(proc.name)
            except OSError:
                continue
    raise RuntimeError(f"no process of ours listens on {port}")


def _wait(cond: Any, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if cond():
            return True
        time.sleep(0.2)
    return bool(cond())


# ------------------------------------------------------------------------------------------------ tests


def _plan_shipped(page: Any, base: str, time_scale: str, tick_hz: str) -> None:
    page.goto(f"{base}/usarsim")
    page.get_by_text("Step 1: schedules").wait_for()
    page.get_by_role("button", name="Plan the shipped tasking scenario").click()
    page.get_by_text("(just planned) (5 UAVs)").wait_for(timeout=120_000)
    page.get_by_label("time scale").fill(time_scale)
    page.get_by_label("sensor rate, Hz").fill(tick_hz)
    page.get_by_label("sensor rate, Hz").press("Tab")


def test_usarsim_page_flies_the_shipped_schedules(ui_server: tuple[str, Path, int], page: Any) -> None:
    if "tasking" not in discover():
        pytest.skip("the tasking toolbox is not installed")
    base, runs, pid = ui_server
    ui_port = int(base.rsplit(":", 1)[1])
    _plan_shipped(page, base, "200", "20")
    page.get_by_role("button", name="Fly").click()
    assert _wait(lambda: len(_ports_of(pid) - {ui_port}) == 1, 30), "the simulator did not start listening"
    page.get_by_text(re.compile(r"^flying: mission time")).wait_for()
    shot(page, "usarsim-flying")
    page.get_by_text(re.compile(r"^done: 5/5 tasks reached")).wait_for(timeout=120_000)
    assert _ports_of(pid) == {ui_port}, "the simulator still listens after the mission"
    page.wait_for_function(
        "() => { const im = [...document.images].filter(i => i.src.includes('/files/runs/'));"
        " return im.length >= 3 && im.every(i => i.complete && i.naturalWidth > 0); }"
    )
    table = page.locator(".q-table").filter(has_text="x, y, z (m)").inner_text()
    assert table.count("done") == 5, table
    assert "Planned (dashed) and flown paths" in page.content()
    (run_dir,) = [p.parent for p in runs.glob("usarsim/ui-*/metrics.json")]
    metrics = json.loads((run_dir / "metrics.json").read_text())
    assert metrics["tasks_reached"] == metrics["tasks_total"] == 5
    assert {"paths.png", "altitude.png", "lateness.png"} <= {p.name for p in run_dir.iterdir()}
    shot(page, "usarsim-done")


def test_usarsim_simulator_stops_when_the_tab_closes(ui_server: tuple[str, Path, int], page: Any) -> None:
    if "tasking" not in discover():
        pytest.skip("the tasking toolbox is not installed")
    base, runs, pid = ui_server
    ui_port = int(base.rsplit(":", 1)[1])
    before = set(runs.glob("usarsim/ui-*"))
    _plan_shipped(page, base, "10", "10")  # a mission of about a minute
    page.get_by_role("button", name="Fly").click()
    page.get_by_text(re.compile(r"^flying: mission time")).wait_for()
    assert len(_ports_of(pid) - {ui_port}) == 1
    page.close()
    assert _wait(lambda: _ports_of(pid) == {ui_port}, 20), "the simulator kept listening after the tab closed"
    time.sleep(2)
    assert set(runs.glob("usarsim/ui-*")) == before  # the mission was stopped, not flown to its end


def test_a_run_shows_one_progress_row_per_stage(ui_server: tuple[str, Path, int], page: Any) -> None:
    base, _, _ = ui_server
    page.goto(f"{base}/toolbox/toy")
    page.get_by_role("button", name="Run", exact=True).click()
    page.get_by_text("done in").wait_for(timeout=120_000)
    card = page.locator(".q-card").filter(has=page.get_by_role("button", name="Run", exact=True))
    text = card.inner_text()
    for stage in ("simulate", "plots", "animation"):
        assert re.search(rf"{stage}\s+done\s+\d+\.\d s", text), text
    card.screenshot(path=str(ARTIFACTS / "ui-progress-stages.png"))


def test_long_metric_values_wrap_and_plots_have_captions(ui_server: tuple[str, Path, int], page: Any) -> None:
    """A coverage run folder (as the toolbox writes it) with a long metric value, opened from the Runs page."""
    if "coverage" not in discover():
        pytest.skip("the coverage toolbox is not installed")
    from PIL import Image

    base, runs, _ = ui_server
    run = runs / "coverage" / "long-values"
    run.mkdir(parents=True)
    (run / "meta.json").write_text(json.dumps({"toolbox": "coverage", "seed": 3, "created_utc": "2026-12-17T00:00"}))
    long = "recovered after the failure of UAV 2 by moving UAVs 1, 3 and 5 " * 4
    (run / "metrics.json").write_text(json.dumps({"final_coverage": 0.97, "recovery_note": long.strip()}))
    for name in ("coverage_snapshots.png", "coverage_vs_time.png", "trajectories.png"):
        Image.new("RGB", (60, 40), (200, 220, 255)).save(run / name)
    page.goto(f"{base}/toolbox/coverage?run=coverage/long-values")
    cell = page.locator("td", has_text="recovered after the failure").first
    cell.wait_for()
    assert cell.evaluate("el => el.scrollWidth <= el.clientWidth + 1"), "the value is cut off"
    assert cell.evaluate("el => el.getBoundingClientRect().height") > 30  # wrapped onto several lines
    for caption in (
        "Area covered and algebraic connectivity (lambda_2) against time",
        "Air-net at moments of the run",
        "Trajectories of the UAVs",
    ):
        page.get_by_text(caption).first.wait_for()
    assert page.get_by_text("coverage_vs_time.png", exact=True).count() == 0
    shot(page, "coverage-captions")
