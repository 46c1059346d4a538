"""Specialised toolbox pages with the simulated user (each skipped when its toolbox is not installed)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from test_pages import _wait_for

from conftest import simulated_user
from masc.sim.registry import discover

pytestmark = pytest.mark.anyio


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
        await _wait_for(user, "assignment", 120)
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
