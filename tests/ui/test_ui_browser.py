"""End to end in headless chromium: every page loads, runs a shortened scenario, shows its results.

The server runs in a subprocess on a free 127.0.0.1 port (every installed toolbox plus the toy one); each
test saves a screenshot under ``test-artifacts/``. Skipped only when /usr/bin/chromium is missing.
"""

from __future__ import annotations

import json
import re
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from ui_helpers import ARTIFACTS, CHROMIUM, CHROMIUM_ARGS, run_ui_server

from masc.scenario.base import dump_yaml
from masc.sim.registry import discover

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def ui_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Path]]:
    """The UI (every installed toolbox plus the toy one) on a free port; (base URL, runs root)."""
    yield from run_ui_server(tmp_path_factory)


def _status(url: str) -> int:
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return int(r.status)
    except urllib.error.HTTPError as err:
        return int(err.code)


def test_paths_outside_the_allowed_folders_are_404(ui_server: tuple[str, Path]) -> None:
    base, runs = ui_server
    runs.mkdir(parents=True, exist_ok=True)
    (runs / "ok.txt").write_text("ok")
    (runs.parent / "secret.txt").write_text("secret")
    assert _status(f"{base}/files/runs/ok.txt") == 200
    assert _status(f"{base}/files/data/scenarios/nosuch.yaml") == 404
    for bad in [
        "/files/runs/%2e%2e/secret.txt",
        "/files/runs/..%2fsecret.txt",
        "/files/runs/%2Fetc%2Fpasswd",
        "/files/runs//etc/passwd",
        f"/files/runs/{runs.parent}/secret.txt",
        "/files/data/cli/main.py",
        "/files/data/scenarios/%2e%2e/cli/main.py",
        "/files/data/%2e%2e/%2e%2e/etc/passwd",
        "/download/runs/%2e%2e",
        "/download/runs/ok.txt",
        "/files/runs/",
    ]:
        assert _status(base + bad) == 404, bad


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium, or `make debian-test-deps`)")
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
    pg.set_default_timeout(30_000)
    try:
        yield pg
    finally:
        pg.close()


def shot(page: Any, name: str) -> Path:
    ARTIFACTS.mkdir(exist_ok=True)
    path = ARTIFACTS / f"ui-{name}.png"
    page.evaluate("window.scrollTo(0, 0)")
    page.screenshot(path=str(path), full_page=True)
    return path


def upload_yaml(page: Any, text: str, name: str, tmp_path: Path) -> None:
    f = tmp_path / name
    f.write_text(text, encoding="utf-8")
    page.locator("input[type=file][accept*='.yaml']").set_input_files(str(f))


GENERIC = ["toy"] + [n for n, tb in discover().items() if tb.shorten is not None]


@pytest.mark.parametrize("name", GENERIC)
def test_toolbox_page_runs_a_short_scenario(ui_server: tuple[str, Path], page: Any, tmp_path: Path, name: str) -> None:
    base, runs = ui_server
    page.goto(f"{base}/toolbox/{name}")
    page.get_by_role("button", name="Run", exact=True).wait_for()
    if name == "toy":
        text = "kind: toy\nsteps: 8\nn_agents: 5\n"
        keys: tuple[str, ...] = ("final_error_m", "steps")
    else:
        tb = discover()[name]
        assert tb.shorten is not None
        text = dump_yaml(tb.shorten(tb.load_default()))
        keys = tb.summary_keys
    upload_yaml(page, text, f"short-{name}.yaml", tmp_path)
    page.get_by_text(f"short-{name}.yaml").first.wait_for()
    if name == "toy":  # edit a table cell (AG Grid) and a matrix entry, as a user does
        page.locator(".ag-row[row-index='0'] .ag-cell[col-id='x_m']").click()
        page.keyboard.type("7")
        page.keyboard.press("Enter")
    if name != "toy":  # the toy run checks the playback; the real toolboxes skip their GIF (CPU budget)
        from playwright.sync_api import expect

        switch = page.get_by_role("switch", name="animation (GIF)")
        if switch.get_attribute("aria-checked") == "true":
            switch.click()
        expect(switch).to_have_attribute("aria-checked", "false")
    page.get_by_role("button", name="Run", exact=True).click()
    page.get_by_text("done in").wait_for(timeout=240_000)
    page.locator("img[src*='/files/runs/']").first.wait_for()
    page.wait_for_function(
        "() => [...document.images].filter(i => i.src.includes('/files/runs/'))"
        ".every(i => i.complete && i.naturalWidth > 0)"
    )
    if page.get_by_text(re.compile("step through the recorded frames")).count():
        page.get_by_text(re.compile(r"^frame 1/\d+")).wait_for(timeout=60_000)
        page.wait_for_function("() => [...document.images].some(i => i.src.includes('/.cache/') && i.naturalWidth > 0)")
    shot(page, f"{name}-results")
    if name == "tasking":
        page.get_by_text("Gantt chart: schedules against").wait_for()
        assert page.locator("a[href$='uav_1.mat']").count() == 1
    (run_dir,) = [p.parent for p in runs.glob(f"{name}/ui-*/metrics.json")]
    metrics = json.loads((run_dir / "metrics.json").read_text())
    table = page.locator(".q-table").filter(has_text="metric").first.inner_text()
    for k in [*keys, *metrics]:  # the toolbox's summary keys that it wrote, then every metric
        if k in metrics:
            assert k in table, (k, table)
    if name == "toy":
        import yaml

        saved = yaml.safe_load((run_dir / "scenario.yaml").read_text())
        assert saved["steps"] == 8 and saved["obstacles"][0]["x_m"] == 7.0
    href = page.get_by_role("link", name="Download run folder (.zip)").get_attribute("href")
    assert href is not None and href.startswith("/download/runs/")
    with urllib.request.urlopen(base + href, timeout=30) as r:
        assert r.headers["Content-Type"] == "application/zip" and r.read(2) == b"PK"


def test_runs_page_opens_a_run(ui_server: tuple[str, Path], page: Any) -> None:
    base, runs = ui_server
    if not list(runs.glob("toy/ui-*/meta.json")):
        pytest.skip("needs the toy run of test_toolbox_page_runs_a_short_scenario")
    page.goto(f"{base}/")
    page.get_by_text("Toy swarm").first.wait_for()
    shot(page, "home")
    page.goto(f"{base}/runs")
    page.get_by_text("key metrics").wait_for()
    shot(page, "runs")
    page.locator("tr", has_text="Toy swarm").get_by_role("link", name="Open").first.click()
    page.wait_for_url(re.compile(r".*/toolbox/toy\?run=toy(/|%2F)ui-"))
    page.locator("img[src*='trajectories.png']").wait_for()
    assert page.get_by_label("steps", exact=True).input_value() == "8"


def test_bad_upload_shows_the_field(ui_server: tuple[str, Path], page: Any, tmp_path: Path) -> None:
    base, _ = ui_server
    page.goto(f"{base}/toolbox/toy")
    page.get_by_role("button", name="Run", exact=True).wait_for()
    upload_yaml(page, "kind: toy\nstepz: 3\n", "typo.yaml", tmp_path)
    page.get_by_text("typo.yaml: stepz: unknown field").wait_for()
    shot(page, "bad-upload")


FORMATION_FIXTURES = Path(__file__).resolve().parents[1] / "formation" / "fixtures"


def test_formation_lf_gui2_workflow(ui_server: tuple[str, Path], page: Any) -> None:
    """The seed's workflow: select the three files, tables filled, edit a value, Load values, Run, results."""
    if "formation" not in discover() or not (FORMATION_FIXTURES / "UAVinit.m").is_file():
        pytest.skip("the formation toolbox (and its copies of the seed's example files) is not installed")
    from playwright.sync_api import expect

    base, runs = ui_server
    page.goto(f"{base}/toolbox/formation")
    page.get_by_text("Parameter table (the seed").wait_for()
    inputs = page.locator("input[type=file]")
    for i, name in enumerate(("flightpath.m", "parametersetting.m", "UAVinit.m")):
        inputs.nth(i).set_input_files(str(FORMATION_FIXTURES / name))
        page.locator(".font-mono", has_text=name).first.wait_for()
    page.get_by_text("flightpath.m + parametersetting.m + UAVinit.m").wait_for()
    table = page.locator(".ag-root", has_text="NumUAV").first
    expect(table.locator(".ag-row[row-index='0'] .ag-cell[col-id='value']")).to_have_text("3")
    expect(table.locator(".ag-row")).to_have_count(21)
    assert page.locator("input[type=number]").first.input_value() == "0.012"
    shot(page, "formation-tables")
    table.locator(".ag-row[row-index='1'] .ag-cell[col-id='value']").click()
    page.keyboard.press("Control+A")
    page.keyboard.type("150")
    page.keyboard.press("Enter")
    page.get_by_role("button", name="Load values").click()
    page.get_by_text("values loaded and checked").wait_for()
    page.get_by_role("switch", name="animation (GIF)").click()  # on by default here: off (CPU budget)
    page.get_by_role("button", name="Run", exact=True).click()
    page.get_by_text("done in").wait_for(timeout=120_000)
    page.locator("img[src*='trajectories.png']").wait_for()
    page.wait_for_function(
        "() => [...document.images].filter(i => i.src.includes('/files/runs/'))"
        ".every(i => i.complete && i.naturalWidth > 0)"
    )
    shot(page, "formation-results")
    assert "min_separation_m" in page.locator(".q-table").first.inner_text()
    saved = sorted(runs.glob("formation/ui-*/scenario.yaml"))[-1].read_text()
    assert "duration_s: 150.0" in saved


def test_visdet_live_boxes_on_a_synthetic_video(ui_server: tuple[str, Path], page: Any, tmp_path: Path) -> None:
    """Run live on a short synthetic video: streamed frames show the red track box; counters and status fill."""
    if "vision" not in discover():
        pytest.skip("the vision toolbox is not installed")
    import io

    from PIL import Image
    from playwright.sync_api import expect

    base, _ = ui_server
    page.goto(f"{base}/toolbox/vision")
    page.get_by_text("Step 1: source").wait_for()
    upload_yaml(
        page,
        # one airframe the shipped classifiers were trained on: this test is about the live view, not about
        # generalisation to unseen airframes (benchmarks/vision.py measures that)
        "kind: vision\nvideo: {n_frames: 12, absent_from_frame: null, absent_to_frame: null, airframes: [quad_x]}\n"
        "geolocation: {n_runs: 2}\n",
        "short-vision.yaml",
        tmp_path,
    )
    page.get_by_text("short-vision.yaml").first.wait_for()
    page.get_by_role("button", name="Run live").click()
    expect(page.get_by_text("end: 12 frames")).to_be_visible(timeout=120_000)
    img = page.locator("img[src^='data:image/jpeg']").first
    img.wait_for()
    png = img.screenshot()
    import numpy as np

    rgb = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    red = int(((rgb[..., 0] > 180) & (rgb[..., 1] < 80) & (rgb[..., 2] < 80)).sum())
    assert red > 40, f"no red track box in the live frame ({red} red pixels)"
    recall = page.locator(".font-mono.font-bold").nth(4).inner_text()
    assert recall != "n/a" and float(recall) > 0.5
    page.evaluate("window.scrollTo(0, 0)")
    shot(page, "vision-live")
