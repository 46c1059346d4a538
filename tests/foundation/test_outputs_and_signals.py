"""A run never deletes or moves what it did not write; SIGINT/SIGTERM stop it cleanly."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import SRC, MascCli
from masc.core.errors import OutputError
from masc.sim.runfolder import STAGING_MARKER, RunFolder, clear_stale_staging, resolve_output


def _publish(target: Path, **kw: bool) -> Path:
    with RunFolder(target, **kw) as rf:
        rf.write_meta("demo", 0)
        rf.write_json("metrics.json", {"v": 1})
        return rf.commit()


def test_a_folder_with_user_files_is_refused_and_left_untouched(tmp_path: Path) -> None:
    target = tmp_path / "thesis"
    target.mkdir()
    (target / "thesis.txt").write_text("three years of work")
    with pytest.raises(OutputError) as exc:
        _publish(target)
    msg = str(exc.value)
    assert str(target) in msg and "--force" in msg
    assert (target / "thesis.txt").read_text() == "three years of work"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["thesis"]  # no staging left behind


def test_a_file_as_target_is_refused_and_not_moved(tmp_path: Path) -> None:
    target = tmp_path / "notes.txt"
    target.write_text("mine")
    with pytest.raises(OutputError, match="is a file"):
        _publish(target)
    assert target.read_text() == "mine"
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]


def test_force_writes_a_fresh_sibling_and_touches_nothing(tmp_path: Path) -> None:
    target = tmp_path / "thesis"
    target.mkdir()
    (target / "thesis.txt").write_text("mine")
    published = _publish(target, force=True)
    assert published != target and published.parent == tmp_path and published.name.startswith("thesis-")
    assert json.loads((published / "metrics.json").read_text()) == {"v": 1}
    assert sorted(p.name for p in target.iterdir()) == ["thesis.txt"]
    assert _publish(target, force=True) != published  # a second forced run gets its own folder


def test_our_run_folder_is_replaced_but_not_once_the_user_added_a_file(tmp_path: Path) -> None:
    target = tmp_path / "run"
    _publish(target)
    meta = json.loads((target / "meta.json").read_text())
    assert meta["files"] == ["metrics.json"]
    _publish(target)  # our own folder: replaced atomically
    (target / "my_analysis.py").write_text("print(1)")
    with pytest.raises(OutputError, match="my_analysis.py"):
        _publish(target)
    assert (target / "my_analysis.py").exists()


def test_empty_folder_and_symlinked_run_folder_are_accepted(tmp_path: Path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    assert _publish(empty) == empty.resolve()
    link = tmp_path / "link"
    link.symlink_to(empty)
    assert resolve_output(link) == empty.resolve()
    dangling = tmp_path / "dangling"
    dangling.symlink_to(tmp_path / "nowhere")
    with pytest.raises(OutputError, match="dangling"):
        resolve_output(dangling)


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_stale_staging_of_a_dead_run_is_cleared_but_nothing_else(tmp_path: Path) -> None:
    host = socket.gethostname()
    dead, alive = _dead_pid(), os.getpid()
    stale = tmp_path / f".run.staging-{dead}-0123abcd"
    live = tmp_path / f".run.staging-{alive}-0123abcd"
    unmarked = tmp_path / f".run.staging-{dead}-89abcdef"
    foreign_host = tmp_path / f".other.staging-{dead}-00000000"
    for d, marker in (
        (stale, {"pid": dead, "host": host}),
        (live, {"pid": alive, "host": host}),
        (unmarked, None),
        (foreign_host, {"pid": dead, "host": host + "-elsewhere"}),
    ):
        d.mkdir()
        (d / "metrics.json").write_text("{}")
        if marker is not None:
            (d / STAGING_MARKER).write_text(json.dumps(marker))
    assert clear_stale_staging(tmp_path) == [stale]
    assert not stale.exists() and live.exists() and unmarked.exists() and foreign_host.exists()


def test_cli_refuses_a_user_folder_with_one_line_and_exit_2(masc_cli: MascCli, tmp_path: Path) -> None:
    target = tmp_path / "existing"
    target.mkdir()
    (target / "thesis.txt").write_text("mine")
    r = masc_cli("tasking", "run", "--out", str(target))
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and str(target) in r.stderr and "--force" in r.stderr
    assert [p.name for p in target.iterdir()] == ["thesis.txt"]
    file_target = tmp_path / "results.csv"
    file_target.write_text("a,b\n")
    r = masc_cli("tasking", "run", "--out", str(file_target))
    assert r.returncode == 2 and "is a file" in r.stderr and file_target.read_text() == "a,b\n"
    r = masc_cli("tasking", "run", "--out", str(target), "--force")
    assert r.returncode == 0, r.stderr
    siblings = [p for p in tmp_path.iterdir() if p.name.startswith("existing-")]
    assert len(siblings) == 1 and (siblings[0] / "metrics.json").is_file()
    assert [p.name for p in target.iterdir()] == ["thesis.txt"]


def test_cli_file_outputs_do_not_overwrite_user_files(masc_cli: MascCli, tmp_path: Path) -> None:
    mine = tmp_path / "mine.yaml"
    mine.write_text("my notes\n")
    r = masc_cli("tasking", "random", "--out", str(mine))
    assert r.returncode == 2 and "--force" in r.stderr and mine.read_text() == "my notes\n"
    ours = tmp_path / "ours.yaml"
    for _ in range(2):  # a file this command wrote may be rewritten
        assert masc_cli("tasking", "random", "--out", str(ours)).returncode == 0
    r = masc_cli("tasking", "random", "--out", str(mine), "--force")
    assert r.returncode == 0 and mine.read_text().startswith("# written by `masc tasking random`")


def _start_run(out: Path) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": str(SRC), "COLUMNS": "200"}
    return subprocess.Popen(
        [sys.executable, "-m", "masc", "coverage", "run", "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        stdin=subprocess.DEVNULL,
    )


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_stops_a_run_with_one_line_and_leaves_nothing(tmp_path: Path, sig: int, code: int) -> None:
    out = tmp_path / "run"
    proc = _start_run(out)
    try:
        deadline = time.monotonic() + 120
        while not list(tmp_path.glob(".run.staging-*")) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.05)
        assert list(tmp_path.glob(".run.staging-*")), "the run never started"
        time.sleep(1.0)  # well inside the simulation
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=30)  # a hang bound, not a timing target (see benchmarks/fuzz.py)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, err
    assert f"interrupted: nothing written to {out}" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []
