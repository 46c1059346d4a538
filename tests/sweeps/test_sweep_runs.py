"""Running sweeps: the table, failed runs as rows, resume, output safety, dying workers, kept runs."""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path
from typing import Any

import pytest

from masc.core.errors import OutputError
from masc.sim.registry import Toolbox, discover
from masc.sweeps import worker
from masc.sweeps.engine import run_sweep
from masc.sweeps.executors import LocalPool
from masc.sweeps.spec import RunTask, Sweep, load_sweep
from masc.sweeps.table import is_machine_column

# a formation run of 20 simulated seconds: about 30 ms, so a test sweep of a dozen runs takes a second or two
SHORT = "kind: formation\nshorten: true\noverrides: {duration_s: 20.0, formation_start_s: 5.0}\n"


def _sweep(tmp_path: Path, text: str, name: str = "sweep.yaml", head: str = SHORT) -> Sweep:
    path = tmp_path / name
    path.write_text(head + text, encoding="utf-8")
    return load_sweep(path)


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))


@pytest.fixture(scope="module")
def pool() -> Any:
    p = LocalPool(2)
    yield p
    p.close()


def test_a_sweep_writes_one_row_per_run_with_parameters_metrics_and_failed_runs(tmp_path: Path, pool: Any) -> None:
    sweep = _sweep(tmp_path, "grid: {wind.gusts.sigma_m_s: [0.5, -1.0]}\nseeds: [100, 101, 102]\n")
    seen: list[tuple[int, int]] = []
    outcome = run_sweep(sweep, tmp_path / "out", pool, progress=lambda d, n, row: seen.append((d, n)))
    rows = _rows(tmp_path / "out" / "results.csv")
    assert len(rows) == 6 and seen[0] == (0, 6) and seen[-1] == (6, 6)
    assert outcome.done == 6 and outcome.failed == 3 and outcome.skipped == 0
    assert [r["seed"] for r in rows] == ["100", "101", "102"] * 2
    ok = [r for r in rows if r["param.wind.gusts.sigma_m_s"] == "0.5"]
    bad = [r for r in rows if r["param.wind.gusts.sigma_m_s"] == "-1.0"]
    assert all(r["status"] == "ok" and r["error"] == "" for r in ok)
    assert all(float(r["metric.min_separation_m"]) > 0 for r in ok)
    assert len({r["metric.min_separation_m"] for r in ok}) == 3, "gusts differ by seed"
    assert all(r["status"] == "failed" for r in bad)
    assert all(
        "parameters: wind.gusts.sigma_m_s: Input should be greater than or equal to 0" in r["error"] for r in bad
    )
    assert "metric.saturation_fraction.airspeed" in rows[0], "nested metrics are flattened"
    summary = _rows(tmp_path / "out" / "summary.csv")
    sep = [r for r in summary if r["metric"] == "min_separation_m"]
    assert [(r["value"], r["n"]) for r in sep] == [("0.5", "3")]
    assert float(sep[0]["ci95_low"]) < float(sep[0]["mean"]) < float(sep[0]["ci95_high"])
    assert (tmp_path / "out" / "plots" / "wind.gusts.sigma_m_s.png").stat().st_size > 1000


def test_resume_runs_only_what_the_table_lacks(tmp_path: Path, pool: Any) -> None:
    sweep = _sweep(tmp_path, "grid: {avoidance.gain: [2.0, 3.0]}\nseeds: [1, 2]\n")
    out = tmp_path / "out"
    run_sweep(sweep, out, pool, summary=False)
    table = out / "results.csv"
    first = _rows(table)
    again = run_sweep(sweep, out, pool, summary=False)
    assert (again.total, again.skipped) == (0, 4)
    # an interrupted sweep: its table holds the first two runs only
    lines = table.read_text(encoding="utf-8").splitlines(keepends=True)
    table.write_text("".join(lines[:3]), encoding="utf-8")
    resumed = run_sweep(sweep, out, pool, summary=False)
    assert (resumed.total, resumed.skipped) == (2, 2)
    after = _rows(table)
    keep = [c for c in first[0] if not is_machine_column(c)]
    assert [{c: r[c] for c in keep} for r in after] == [{c: r[c] for c in keep} for r in first]
    # a wider grid in the same folder runs the new values only
    wider = _sweep(tmp_path, "grid: {avoidance.gain: [2.0, 3.0, 4.0]}\nseeds: [1, 2]\n", "wider.yaml")
    extended = run_sweep(wider, out, pool, summary=False)
    assert (extended.total, extended.skipped) == (2, 4) and len(_rows(table)) == 6


def test_failed_runs_are_retried_only_when_asked(tmp_path: Path, pool: Any) -> None:
    sweep = _sweep(tmp_path, "grid: {comms.loss_prob: [0.0, 1.5]}\nseeds: [1]\n")
    out = tmp_path / "out"
    assert run_sweep(sweep, out, pool, summary=False).failed == 1
    assert run_sweep(sweep, out, pool, summary=False).total == 0
    retried = run_sweep(sweep, out, pool, retry_failed=True, summary=False)
    assert (retried.total, retried.failed) == (1, 1) and len(_rows(out / "results.csv")) == 2


def test_nothing_the_user_owns_is_touched(tmp_path: Path, pool: Any) -> None:
    sweep = _sweep(tmp_path, "seeds: [1]\n")
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "notes.txt").write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match="not a MASC sweep folder"):
        run_sweep(sweep, theirs, pool, summary=False)
    assert [p.name for p in theirs.iterdir()] == ["notes.txt"]
    a_file = tmp_path / "file.csv"
    a_file.write_text("x", encoding="utf-8")
    with pytest.raises(OutputError, match="is a file"):
        run_sweep(sweep, a_file, pool, summary=False)
    out = tmp_path / "out"
    run_sweep(sweep, out, pool, summary=False)
    (out / "mine.txt").write_text("kept", encoding="utf-8")
    other = _sweep(tmp_path, "seeds: [1]\n", "other.yaml", SHORT.replace("20.0", "21.0"))
    with pytest.raises(OutputError, match="another base scenario"):
        run_sweep(other, out, pool, summary=False)
    run_sweep(sweep, out, pool, summary=False)
    assert (out / "mine.txt").read_text(encoding="utf-8") == "kept"
    (out / "results.csv").write_text("not,a,table\n1,2,3\n", encoding="utf-8")
    with pytest.raises(OutputError, match="not a sweep table"):
        run_sweep(sweep, out, pool, summary=False)
    assert (out / "results.csv").read_text(encoding="utf-8") == "not,a,table\n1,2,3\n"
    huge = "run,seed,status\n" + '"' + "x" * 200_000 + '",1,ok\n'
    (out / "results.csv").write_text(huge, encoding="utf-8")
    with pytest.raises(OutputError, match="not a sweep table"):
        run_sweep(sweep, out, pool, summary=False)


def test_a_file_in_the_way_of_the_summary_is_one_error_and_kept(tmp_path: Path, pool: Any) -> None:
    sweep = _sweep(tmp_path, "grid: {avoidance.gain: [2.0, 3.0]}\nseeds: [1]\n")
    out = tmp_path / "out"
    run_sweep(sweep, out, pool, summary=False)
    (out / "plots").write_text("my notes", encoding="utf-8")
    with pytest.raises(OutputError, match="the summary cannot be written"):
        run_sweep(sweep, out, pool)
    assert (out / "plots").read_text(encoding="utf-8") == "my notes" and len(_rows(out / "results.csv")) == 2


def _dies_on_seed_2(task: RunTask) -> dict[str, Any]:
    if task.seed == 2:
        os._exit(3)
    return worker.run_one(task)


def test_a_worker_that_dies_is_failed_rows_and_the_sweep_goes_on(tmp_path: Path) -> None:
    sweep = _sweep(tmp_path, "seeds: [1, 2, 3, 4, 5, 6]\n")
    dying = LocalPool(2, fn=_dies_on_seed_2, window=2)
    try:
        outcome = run_sweep(sweep, tmp_path / "out", dying, summary=False)
    finally:
        dying.close()
    rows = {r["seed"]: r for r in _rows(tmp_path / "out" / "results.csv")}
    assert len(rows) == 6 and rows["2"]["status"] == "failed" and "worker process died" in rows["2"]["error"]
    assert outcome.failed >= 1 and rows["6"]["status"] == "ok", "the runs after the death ran on a new pool"


def test_a_pool_that_broke_before_a_run_was_sent_is_replaced(tmp_path: Path) -> None:
    import signal
    import time

    pool = LocalPool(1)
    try:
        pool.warm_up()
        inner: Any = pool._pool  # the stdlib pool under ours: kill its worker while no run is on it
        [proc] = inner._processes.values()
        os.kill(proc.pid, signal.SIGKILL)
        deadline = time.monotonic() + 20
        while not inner._broken and time.monotonic() < deadline:
            time.sleep(0.05)
        assert inner._broken
        outcome = run_sweep(_sweep(tmp_path, "seeds: [1, 2]\n"), tmp_path / "out", pool, summary=False)
    finally:
        pool.close()
    assert (outcome.done, outcome.failed) == (2, 0), outcome.errors


def test_an_exception_in_a_run_is_its_row(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    formation = discover()["formation"]

    def crash(scenario: Any, folder: Any, options: Any) -> dict[str, Any]:
        raise RuntimeError("the model diverged")

    broken = Toolbox(**{**formation.__dict__, "run": crash})
    monkeypatch.setattr(worker, "discover", lambda: {"formation": broken})
    task = _sweep(tmp_path, "seeds: [1]\n").tasks()[0]
    row = worker.run_one(task)
    assert row["status"] == "failed" and row["error"].startswith("RuntimeError: the model diverged (at test_")
    assert row["metrics"] == {}


def test_kept_runs_have_their_folders_and_plots_only_when_asked(tmp_path: Path, pool: Any) -> None:
    plain = _sweep(tmp_path, "seeds: [1]\nruns: {keep: true}\n")
    run_sweep(plain, tmp_path / "plain", pool, summary=False)
    [folder] = (tmp_path / "plain" / "runs").iterdir()
    names = {p.name for p in folder.iterdir()}
    assert {"metrics.json", "scenario.yaml", "timeseries.npz", "meta.json"} <= names
    assert not [n for n in names if n.endswith(".png")]
    assert not (tmp_path / "plain" / "summary.csv").exists()
    drawn = _sweep(tmp_path, "seeds: [1]\nruns: {keep: true, plots: true}\n", "drawn.yaml")
    run_sweep(drawn, tmp_path / "drawn", pool)
    [folder] = (tmp_path / "drawn" / "runs").iterdir()
    assert (folder / "trajectories.png").is_file()


@pytest.mark.parametrize("name", [*sorted(discover()), "tasking-mission.yaml"])
def test_every_toolbox_runs_without_plots_when_asked(name: str, tmp_path: Path) -> None:
    from masc.sim.registry import RunOptions, execute, load_packaged_scenario

    tb = discover()[name.split("-")[0].removesuffix(".yaml")]
    scenario = load_packaged_scenario(name, tb.scenario_model) if name.endswith(".yaml") else tb.load_default()
    if tb.shorten is not None:
        scenario = tb.shorten(scenario)
    if name == "coverage":  # its step-per-second mode: the same run function in seconds instead of a minute
        scenario = scenario.model_copy(update={"mode": "matlab", "dt_s": 1.0})
    folder, metrics = execute(tb, scenario, tmp_path / "run", RunOptions(plots=False))
    assert metrics and not list(folder.rglob("*.png"))
