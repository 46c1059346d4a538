"""Specialised toolbox pages with the simulated user (each skipped when its toolbox is not installed)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from ui_helpers import simulated_user, wait_for_marker

from masc.sim.registry import discover

pytestmark = pytest.mark.anyio


@pytest.fixture
def anyio_backend() -> str:
    """NiceGUI runs on asyncio."""
    return "asyncio"


def _needs(name: str) -> None:
    if name not in discover():
        pytest.skip(f"the {name} toolbox is not installed")


def _one(user: Any, marker: str) -> Any:
    (el,) = user.find(marker=marker).elements
    return el


async def test_tasking_random_instance_run_map_gantt_and_mat_files(tmp_path: Path) -> None:
    _needs("tasking")
    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open("/toolbox/tasking")
        await user.should_see("Random instance")
        _one(user, "random-n").value = 3
        _one(user, "random-m").value = 4
        _one(user, "random-seed").value = 7
        user.find(marker="random-generate").click()
        await user.should_see(content="random instance N=3, M=4, seed 7")
        agents = _one(user, "field:agents")
        tasks = _one(user, "field:tasks")
        assert len(agents.options["rowData"]) == 3 and len(tasks.options["rowData"]) == 4
        assert {r["type"] for r in agents.options["rowData"]} <= {"QUAD", "CAR"}
        _one(user, "animate").value = False
        user.find(marker="run").click()
        await wait_for_marker(user, "assignment", 120)
        await user.should_see(marker="plot:map.png")
        await user.should_see(marker="plot:gantt.png")
        await user.should_see(content="Gantt chart")
        (run_dir,) = [p.parent for p in runs.rglob("meta.json")]
        mats = sorted(p.name for p in (run_dir / "schedules").glob("*.mat"))
        assert mats == ["uav_1.mat", "uav_2.mat", "uav_3.mat"]
        for name in mats:
            await user.should_see(marker=f"schedule:{name}")
        table = _one(user, "metrics")
        assert {"metric": "n_agents", "value": "3"} in table.rows
        assert {"metric": "n_tasks", "value": "4"} in table.rows


FORMATION_FIXTURES = Path(__file__).resolve().parents[1] / "formation" / "fixtures"


async def test_formation_matlab_files_fill_the_tables_load_values_and_run(tmp_path: Path) -> None:
    _needs("formation")
    if not (FORMATION_FIXTURES / "UAVinit.m").is_file():
        pytest.skip(f"the seed's example files are not in {FORMATION_FIXTURES}")
    from nicegui import ui
    from nicegui.elements.upload_files import SmallFileUpload

    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open("/toolbox/formation")
        await user.should_see("Parameter files")
        await user.should_see(marker="param-table")
        for name in ("flightpath.m", "parametersetting.m", "UAVinit.m"):
            up = user.find(kind=ui.upload, marker=f"upload-{name}").elements.pop()
            await up.handle_uploads([SmallFileUpload(name, "text/plain", (FORMATION_FIXTURES / name).read_bytes())])
            await user.should_see(content=name, marker=f"chosen-{name}")
        await user.should_not_see(marker="error-box")
        await user.should_see(content="flightpath.m + parametersetting.m + UAVinit.m", marker="scenario-source")
        grid = _one(user, "param-table")
        rows = grid.options["rowData"]
        assert len(rows) == 21
        by_seed = {r["seed"]: r for r in rows}
        assert by_seed["NumUAV"]["value"] == 3 and by_seed["T"]["value"] == 2800
        assert by_seed["dpsimax"]["value"] == 7.1 and by_seed["Rc"]["value"] == 1000
        assert "0.8 deg/s from 400 s" in by_seed["flight path"]["value"]
        assert _one(user, "cell:kf[1][1]").value == 0.012 and _one(user, "cell:kv[2][2]").value == -1
        # edit in the table as a user does (the grid's cellValueChanged event), then Load values and Run
        row = dict(by_seed["T"], value="150")
        user.find(marker="param-table").trigger("cellValueChanged", {"data": row, "rowIndex": 1})
        assert by_seed["T"]["value"] == "150"
        user.find(marker="load-values").click()
        await user.should_see(content="values loaded and checked", marker="load-status")
        _one(user, "animate").value = False
        user.find(marker="run").click()
        await wait_for_marker(user, "metrics", 120)
        await user.should_see(marker="plot:trajectories.png")
        (run_dir,) = [p.parent for p in runs.rglob("meta.json")]
        assert "duration_s: 150.0" in (run_dir / "scenario.yaml").read_text()


async def test_visdet_live_frames_counters_and_run(tmp_path: Path) -> None:
    _needs("vision")
    import asyncio

    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open("/toolbox/vision")
        await user.should_see("Step 1: source")
        await user.should_see(marker="detuav-table")
        assert _one(user, "field:config.min_neighbors_s1").value == 15
        assert _one(user, "field:config.track_sigma_px").value == 10
        _one(user, "field:video.n_frames").value = 8
        _one(user, "field:geolocation.n_runs").value = 2
        user.find(marker="run-live").click()
        for _ in range(300):
            if _one(user, "live-frames").text == "8" and _one(user, "run-live").enabled:
                break
            await asyncio.sleep(0.1)
        assert _one(user, "live-frames").text == "8"
        assert _one(user, "live-frame").source.startswith("data:image/jpeg;base64,")
        assert _one(user, "live-precision").text != "n/a" and _one(user, "live-recall").text != "n/a"
        assert float(_one(user, "live-recall").text) > 0.5
        log_lines = [c.text for c in _one(user, "status-window").default_slot.children]
        assert any("stage S" in line for line in log_lines) and any("with ground truth" in line for line in log_lines)
        user.find(marker="run").click()
        await wait_for_marker(user, "metrics", 180)
        table = _one(user, "metrics")
        names = {r["metric"] for r in table.rows}
        assert {"precision", "recall", "fps"} <= names


@pytest.mark.parametrize("name", ["search", "coverage"])
async def test_search_and_coverage_main_parameters_run_and_playback(tmp_path: Path, name: str) -> None:
    _needs(name)
    import asyncio

    from nicegui import ui
    from nicegui.elements.upload_files import SmallFileUpload

    from masc.scenario.base import dump_yaml

    tb = discover()[name]
    assert tb.shorten is not None
    short = dump_yaml(tb.shorten(tb.load_default())).encode()
    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open(f"/toolbox/{name}")
        await user.should_see("Main parameters")
        upload = user.find(kind=ui.upload, marker="upload-yaml").elements.pop()
        await upload.handle_uploads([SmallFileUpload(f"short-{name}.yaml", "text/yaml", short)])
        await user.should_see(content=f"short-{name}.yaml", marker="scenario-source")
        assert _one(user, "animate").value is True
        user.find(marker="run").click()
        await wait_for_marker(user, "metrics", 240)
        (run_dir,) = [p.parent for p in runs.rglob("meta.json")]
        gifs = sorted(p.name for p in run_dir.glob("*.gif"))
        assert gifs, "the run wrote no animation"
        await user.should_see(marker=f"animation:{gifs[0]}")
        for _ in range(200):
            if _one(user, "playback-time").text.startswith("frame 1/"):
                break
            await asyncio.sleep(0.1)
        label = _one(user, "playback-time").text
        n = int(label.split("/")[1].split()[0])
        assert n > 1
        _one(user, "playback-slider").value = n - 1
        assert _one(user, "playback-time").text.startswith(f"frame {n}/{n}")
        import json

        metrics = json.loads((run_dir / "metrics.json").read_text())
        assert {r["metric"] for r in _one(user, "metrics").rows} == set(metrics)
