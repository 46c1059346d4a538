"""``masc sweep`` as a user runs it: a sweep, bad input (exit 2, one line), an interrupt and its resume."""

from __future__ import annotations

import csv
import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from conftest import SRC, MascCli

SHORT = "kind: formation\nshorten: true\noverrides: {duration_s: 20.0, formation_start_s: 5.0}\n"


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))


def test_a_sweep_from_the_command_line(masc_cli: MascCli, tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(SHORT + "grid: {avoidance.gain: [2.0, 4.0, 0.0]}\nseeds: [1, 2]\n", encoding="utf-8")
    r = masc_cli("sweep", str(spec), "--out", str(tmp_path / "out"), "--workers", "2")
    assert r.returncode == 0, r.stderr
    assert "4 run now" not in r.stdout and "6 run now, 0 already in the table" in r.stdout
    assert "failed: run" in r.stderr and "avoidance.gain=0.0" in r.stderr and "greater than 0" in r.stderr
    assert "Traceback" not in r.stderr
    rows = _rows(tmp_path / "out" / "results.csv")
    assert [r["status"] for r in rows] == ["ok", "ok", "ok", "ok", "failed", "failed"]
    assert (tmp_path / "out" / "plots" / "avoidance.gain.png").is_file()
    again = masc_cli("sweep", str(spec), "--out", str(tmp_path / "out"), "--workers", "1", "--no-plots")
    assert again.returncode == 0 and "0 run now, 6 already in the table" in again.stdout


def test_bad_input_is_one_clear_error_with_exit_code_2(masc_cli: MascCli, tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(SHORT + "grid: {comms.los_prob: [0.1]}\nseedz: [1]\n", encoding="utf-8")
    r = masc_cli("sweep", str(spec), "--out", str(tmp_path / "out"))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"{spec}: seedz: unknown field" in r.stderr
    good = tmp_path / "good.yaml"
    good.write_text(SHORT + "seeds: [1]\n", encoding="utf-8")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "a.txt").write_text("x", encoding="utf-8")
    cases = [
        ((str(spec), "--out", "o"), None),
        ((str(tmp_path / "none.yaml"), "--out", "o"), "none.yaml: file not found"),
        ((str(good), "--out", str(mine)), "not a MASC sweep folder"),
        ((str(good), "--out", "o", "--workers", "0"), "--workers: must be an integer in [1, 1024]"),
        ((str(good), "--out", "o", "--scheduler", "localhost"), "--scheduler: must be an address like tcp://"),
        ((str(good), "--out", "o", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"), "give one"),
    ]
    for args, message in cases:
        r = masc_cli("sweep", *args, cwd=tmp_path)
        assert r.returncode == 2, (args, r.stderr)
        assert "Traceback" not in r.stderr and r.stderr.startswith("error:"), r.stderr
        if message:
            assert message in r.stderr, r.stderr
    assert [p.name for p in mine.iterdir()] == ["a.txt"] and not (tmp_path / "o").exists()


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


def test_an_interrupted_sweep_keeps_what_finished_and_resumes(masc_cli: MascCli, tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(SHORT + "seeds: {start: 0, count: 400}\n", encoding="utf-8")
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(SRC)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "masc", "sweep", str(spec), "--out", str(out), "--workers", "2", "--no-plots"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
        env=env,
    )
    try:
        deadline = time.monotonic() + 120
        while not (out / "results.csv").exists() and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
        assert (out / "results.csv").exists(), "the table is written while the sweep runs"
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, stderr
    assert "interrupted: the runs that finished are in" in stderr and "Traceback" not in stderr
    rows = _rows(out / "results.csv")
    assert 0 < len(rows) < 400 and all(r["status"] == "ok" for r in rows)
    pids = {int(r["worker"].rsplit(":", 1)[1]) for r in rows}
    deadline = time.monotonic() + 10
    while not all(_gone(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert all(_gone(p) for p in pids), "the workers end with the sweep"
    short = tmp_path / "short.yaml"  # the same base and seeds 0..len+1: the recorded ones are not run again
    short.write_text(SHORT + f"seeds: {{start: 0, count: {len(rows) + 2}}}\n", encoding="utf-8")
    r = masc_cli("sweep", str(short), "--out", str(out), "--workers", "1", "--no-plots")
    assert r.returncode == 0, r.stderr
    assert f"2 run now, {len(rows)} already in the table" in r.stdout
