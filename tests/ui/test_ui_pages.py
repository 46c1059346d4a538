"""Page logic with NiceGUI's simulated ``User`` (no browser): load, edit, validate, run, results, Runs page."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Any

import pytest
from nicegui import ui
from nicegui.elements.upload_files import SmallFileUpload
from ui_helpers import simulated_user, wait_for_marker

pytestmark = pytest.mark.anyio


@pytest.fixture
def anyio_backend() -> str:
    """NiceGUI runs on asyncio."""
    return "asyncio"


def _text(user: Any, marker: str) -> str:
    (el,) = user.find(marker=marker).elements
    return str(el.text)


def _value(user: Any, marker: str) -> Any:
    (el,) = user.find(marker=marker).elements
    return el.value


async def test_home_lists_toolboxes(tmp_path: Path) -> None:
    async with simulated_user(tmp_path / "runs") as user:
        await user.open("/")
        await user.should_see("Toy swarm")
        await user.should_see(marker="card:toy")
        await user.open("/toolbox/nosuch")
        await user.should_see("no toolbox named 'nosuch'")


async def test_form_run_results_and_runs_page(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open("/toolbox/toy")
        assert _value(user, "field:n_agents") == 4
        assert _value(user, "field:goal_m") == "[100.0, 50.0]"
        # an invalid value: the run is refused, the message names the field
        user.find(marker="field:wind.speed_m_s").elements.pop().value = 99
        user.find(marker="run").click()
        await user.should_see(marker="error-box")
        await user.should_see(content="form: wind.speed_m_s: Input should be less than or equal to 30")
        assert not runs.exists() or not any(runs.rglob("meta.json"))
        # a valid edit: run, results read from the folder
        user.find(marker="field:wind.speed_m_s").elements.pop().value = 2
        user.find(marker="field:n_agents").elements.pop().value = 6
        user.find(marker="field:steps").elements.pop().value = 12
        user.find(marker="add-row:obstacles").click()
        user.find(marker="cell:mix[0][0]").elements.pop().value = 2.5
        user.find(marker="run").click()
        await wait_for_marker(user, "metrics")
        await user.should_see(marker="plot:trajectories.png")
        await user.should_see(marker="animation:animation.gif")
        for _ in range(50):  # frames are extracted from the GIF in a worker thread
            if _text(user, "playback-time").startswith("frame 1/"):
                break
            await asyncio.sleep(0.1)
        assert _text(user, "playback-time") == "frame 1/13  t = 0.0 s"
        user.find(marker="playback-slider").elements.pop().value = 12
        assert _text(user, "playback-time") == "frame 13/13  t = 6.0 s"
        src = user.find(marker="playback-frame").elements.pop().source
        assert src.startswith("/files/runs/.cache/toy/") and src.endswith("frame-00012.png")
        (run_dir,) = [p.parent for p in runs.rglob("meta.json")]
        metrics = json.loads((run_dir / "metrics.json").read_text())
        assert metrics["n_agents"] == 6 and metrics["steps"] == 12
        assert metrics["obstacles"] == 2 and metrics["mix_trace"] == 3.5
        table = user.find(marker="metrics").elements.pop()
        assert {"metric": "n_agents", "value": "6"} in table.rows
        # the Runs page lists it and links to the toolbox page, which shows that run's scenario and results
        await user.open("/runs")
        rows = user.find(marker="runs-table").elements.pop().rows
        assert [r["run"] for r in rows] == [run_dir.relative_to(runs).as_posix()]
        assert "n_agents" not in rows[0]["metrics"] and "steps = 12" in rows[0]["metrics"]
        await user.open(rows[0]["open"])
        assert _value(user, "field:n_agents") == 6
        await user.should_see(marker="plot:trajectories.png")


async def test_upload_bad_and_good_yaml(tmp_path: Path) -> None:
    async with simulated_user(tmp_path / "runs") as user:
        await user.open("/toolbox/toy")
        upload = user.find(kind=ui.upload, marker="upload-yaml").elements.pop()
        bad = b"kind: toy\nn_agents: 3\nwindd: {speed_m_s: 1}\n"
        await upload.handle_uploads([SmallFileUpload("my scen.yaml", "text/yaml", bad)])
        await user.should_see(content="my_scen.yaml: windd: unknown field")
        other = b"kind: formation\n"
        await upload.handle_uploads([SmallFileUpload("f.yaml", "text/yaml", other)])
        await user.should_see(content="f.yaml: kind: is 'formation', but this command runs 'toy'")
        broken = b"kind: toy\nn_agents: [1,\n"
        await upload.handle_uploads([SmallFileUpload("b.yaml", "text/yaml", broken)])
        await user.should_see(content="b.yaml: line")
        big = b"kind: toy\n" + b"# padding\n" * 1000
        await upload.handle_uploads([SmallFileUpload("big.yaml", "text/yaml", big)])
        await user.should_see(content="larger than the upload limit of 4000 bytes")
        good = b"kind: toy\nn_agents: 9\nwind: {speed_m_s: 3}\n"
        await upload.handle_uploads([SmallFileUpload("good.yaml", "text/yaml", good)])
        await user.should_not_see(marker="error-box")
        assert _value(user, "field:n_agents") == 9 and _value(user, "field:wind.speed_m_s") == 3
        await user.should_see("good.yaml")


async def test_unknown_run_folder_is_reported(tmp_path: Path) -> None:
    async with simulated_user(tmp_path / "runs") as user:
        await user.open("/toolbox/toy?run=../../etc")
        await user.should_see(content="no run folder '../../etc' under the runs root")
        assert _value(user, "field:n_agents") == 4
        await user.open("/runs")
        await user.should_see(marker="no-runs")
