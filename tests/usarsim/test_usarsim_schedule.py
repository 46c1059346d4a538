"""Reading the tasking toolbox's per-UAV schedules (.mat with MATLAB's 2-D shapes, and .json)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from usarsim_fixtures import make_schedules, write_run_folder

from masc.bridges.usarsim.mission import feasible_end_s
from masc.bridges.usarsim.schedule import find_schedule_files, load_schedule, load_schedules
from masc.core.errors import InputFileError


def test_mat_and_json_give_the_same_schedule(tmp_path: Path) -> None:
    scheds = make_schedules(2, 3, seed=4)
    write_run_folder(tmp_path, scheds)
    for s in scheds:
        a = load_schedule(tmp_path / "schedules" / f"uav_{s.agent_id}.mat")
        b = load_schedule(tmp_path / "schedules" / f"uav_{s.agent_id}.json")
        for k, v in s.to_dict().items():
            assert a.to_dict()[k] == v, k
            assert b.to_dict()[k] == v, k
        assert a.task_xyz_m.shape == (3, 3) and a.path_xyz_m.shape == (4, 3) and a.task_ids.dtype == np.int64


def test_matlab_shapes_cell_arrays_and_column_storage(tmp_path: Path) -> None:
    """A file as MATLAB would save it: 1x1 scalars, 1xK rows, a cell array of strings, 3xK columns."""
    k = 2
    cell = np.empty((1, k), dtype=object)
    cell[0, 0], cell[0, 1] = "track", "rescue"
    mat = {
        "agent_id": np.array([[3.0]]),
        "agent_type": "quad",
        "nom_vel_m_s": np.array([[2.0]]),
        "avail_s": np.array([[0.0]]),
        "start_xyz_m": np.array([[0.0, 0.0, 0.0]]),
        "task_ids": np.array([[5, 9]]),
        "task_types": cell,
        "task_xyz_m": np.array([[10.0, 20.0], [0.0, 5.0], [3.0, 4.0]]),  # 3xK: one column per task
        "start_times_s": np.array([[10.0, 30.0]]),
        "durations_s": np.array([[5.0, 5.0]]),
        "window_start_s": np.array([[0.0, 0.0]]),
        "window_end_s": np.array([[100.0, 100.0]]),
        "path_xyz_m": np.array([[0, 0, 0], [10, 0, 3], [20, 5, 4]], dtype=float),
    }
    p = tmp_path / "uav_3.mat"
    scipy.io.savemat(str(p), mat)
    s = load_schedule(p)
    assert s.agent_id == 3 and s.agent_type == "quad" and s.task_types == ("track", "rescue")
    assert s.task_ids.tolist() == [5, 9]
    assert s.task_xyz_m.tolist() == [[10.0, 0.0, 3.0], [20.0, 5.0, 4.0]]
    assert feasible_end_s(s, 2.0) >= 35.0


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda d: d.pop("start_times_s"), "start_times_s: required field is missing"),
        (lambda d: d.update(durations_s=[1.0]), "durations_s: must hold 3 values"),
        (lambda d: d.update(task_xyz_m=[[1, 2]]), "task_xyz_m: must be 3x3"),
        (lambda d: d.update(nom_vel_m_s=-1), "nom_vel_m_s: must be > 0"),
        (lambda d: d.update(agent_id=1.5), "agent_id: must be an integer"),
        (lambda d: d.update(start_xyz_m=["a", 1, 2]), "start_xyz_m: must be numbers"),
        (lambda d: d.update(task_types=["a"]), "task_types: must hold 3 strings"),
        (lambda d: d.update(window_end_s=[1, None, 2]), "window_end_s: must be"),
    ],
)
def test_bad_fields_name_the_file_and_field(tmp_path: Path, mutate: object, field: str) -> None:
    d = make_schedules(1, 3)[0].to_dict()
    mutate(d)  # type: ignore[operator]
    p = tmp_path / "uav_1.json"
    p.write_text(json.dumps(d))
    with pytest.raises(InputFileError, match=field.replace("[", r"\[")) as info:
        load_schedule(p)
    assert "uav_1.json" in str(info.value)


def test_bad_files_and_folders(tmp_path: Path) -> None:
    (tmp_path / "uav_1.mat").write_bytes(b"not a mat file at all")
    with pytest.raises(InputFileError, match="not a readable .mat"):
        load_schedule(tmp_path / "uav_1.mat")
    (tmp_path / "uav_2.json").write_text("{oops")
    with pytest.raises(InputFileError, match="not a readable JSON"):
        load_schedule(tmp_path / "uav_2.json")
    (tmp_path / "uav_3.json").write_text("[1, 2]")
    with pytest.raises(InputFileError, match="JSON object"):
        load_schedule(tmp_path / "uav_3.json")
    with pytest.raises(InputFileError, match="not found"):
        load_schedules(tmp_path / "nope")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(InputFileError, match="no uav_<id>.mat"):
        load_schedules(empty)


def test_run_folder_or_schedules_folder_and_mat_preferred(tmp_path: Path) -> None:
    write_run_folder(tmp_path, make_schedules(3, 1), fmt="both")
    files = find_schedule_files(tmp_path)
    assert [f.name for f in files] == ["uav_1.mat", "uav_2.mat", "uav_3.mat"]
    assert find_schedule_files(tmp_path / "schedules") == files
    assert [s.agent_id for s in load_schedules(tmp_path)] == [1, 2, 3]
