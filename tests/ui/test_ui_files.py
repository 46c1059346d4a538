"""Which files the UI serves: only inside the runs root and the shipped data; run folders listed and zipped."""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from masc.ui.files import list_runs, resolve_inside, resolve_package_data, resolve_run_dir, zip_run


def _run(root: Path, rel: str, toolbox: str = "toy", created: str = "2026-01-01T00:00:00+00:00") -> Path:
    d = root / rel
    d.mkdir(parents=True)
    (d / "meta.json").write_text(json.dumps({"toolbox": toolbox, "seed": 3, "created_utc": created}))
    (d / "metrics.json").write_text(json.dumps({"err_m": 1.5}))
    (d / "plot.png").write_bytes(b"\x89PNG")
    return d


def test_resolve_inside_accepts_files_in_the_root_only(tmp_path: Path) -> None:
    root = tmp_path / "runs"
    _run(root, "a/r1")
    (tmp_path / "secret.txt").write_text("x")
    assert resolve_inside(root, "a/r1/plot.png") == (root / "a/r1/plot.png").resolve()
    assert resolve_inside(root, "../secret.txt") is None
    assert resolve_inside(root, "a/../../secret.txt") is None
    assert resolve_inside(root, str(tmp_path / "secret.txt")) is None  # absolute
    assert resolve_inside(root, "a/r1") is None  # a folder is not a file
    assert resolve_inside(root, "a/r1/missing.png") is None
    assert resolve_inside(root, "") is None
    assert resolve_inside(root, "a/\x00") is None


def test_symlink_out_of_the_root_is_refused(tmp_path: Path) -> None:
    root = tmp_path / "runs"
    root.mkdir()
    (tmp_path / "secret.txt").write_text("x")
    (root / "link.txt").symlink_to(tmp_path / "secret.txt")
    assert resolve_inside(root, "link.txt") is None


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(["..", ".", "a", "r1", "plot.png", "/", "etc", "passwd", "%2e%2e"]), max_size=6))
def test_no_path_resolves_outside_the_root(tmp_path_factory: object, parts: list[str]) -> None:
    root = Path(__file__).resolve().parent  # any existing folder
    got = resolve_inside(root, "/".join(parts))
    assert got is None or got.is_relative_to(root)


def test_package_data_only_from_the_shipped_folders() -> None:
    assert resolve_package_data("cli/main.py") is None
    assert resolve_package_data("../masc/cli/main.py") is None
    assert resolve_package_data("scenarios/../cli/main.py") is None


def test_list_runs_newest_first_and_skips_staging(tmp_path: Path) -> None:
    root = tmp_path / "runs"
    _run(root, "toy/old", created="2026-01-01T00:00:00+00:00")
    _run(root, "demo-1/toy", created="2026-02-01T00:00:00+00:00")
    _run(root, "toy/.new.staging-1234", created="2026-03-01T00:00:00+00:00")
    runs = list_runs(root)
    assert [r.relative for r in runs] == ["demo-1/toy", "toy/old"]
    assert runs[0].metrics == {"err_m": 1.5} and runs[0].seed == 3 and runs[0].pngs == ["plot.png"]
    assert list_runs(tmp_path / "nothing") == []


def test_run_dir_and_zip(tmp_path: Path) -> None:
    root = tmp_path / "runs"
    d = _run(root, "toy/r1")
    assert resolve_run_dir(root, "toy/r1") == d.resolve()
    assert resolve_run_dir(root, "toy") is None
    assert resolve_run_dir(root, "../runs/toy/r1") == d.resolve()  # still inside
    assert resolve_run_dir(root, "../../") is None
    with zipfile.ZipFile(io.BytesIO(zip_run(d))) as zf:
        assert sorted(zf.namelist()) == ["r1/meta.json", "r1/metrics.json", "r1/plot.png"]
