"""Sweeps on a Dask cluster (a LocalCluster on 127.0.0.1): the same table as the local pool, clear errors."""

from __future__ import annotations

import csv
import io
import signal
import socket
from collections.abc import Iterator
from pathlib import Path
from types import FrameType
from typing import Any

import pytest

from masc.sweeps.engine import run_sweep
from masc.sweeps.executors import DaskCluster, LocalPool, SweepError
from masc.sweeps.spec import load_sweep
from masc.sweeps.table import is_machine_column

distributed = pytest.importorskip("distributed")

BOUND_S = 180
"""Every test here ends within this (an alarm fails it), whatever the cluster does."""

SPEC = (
    "kind: formation\nshorten: true\noverrides: {duration_s: 20.0, formation_start_s: 5.0}\n"
    "grid: {wind.gusts.sigma_m_s: [0.3, 1.0, -2.0]}\n"
    "random: {samples: 2, seed: 4, parameters: {avoidance.gain: {uniform: [1.0, 5.0]}}}\n"
    "seeds: {start: 100, count: 3}\n"
)


@pytest.fixture(autouse=True)
def bounded() -> Iterator[None]:
    def too_long(signum: int, frame: FrameType | None) -> None:
        raise TimeoutError(f"the Dask test took over {BOUND_S} s")

    previous = signal.signal(signal.SIGALRM, too_long)
    signal.alarm(BOUND_S)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


@pytest.fixture
def cluster() -> Iterator[Any]:
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as c:
        yield c


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))


def test_dask_and_the_local_pool_give_the_same_table(tmp_path: Path, cluster: Any) -> None:
    (tmp_path / "sweep.yaml").write_text(SPEC, encoding="utf-8")
    sweep = load_sweep(tmp_path / "sweep.yaml")
    pool = LocalPool(2)
    try:
        local = run_sweep(sweep, tmp_path / "local", pool, summary=False)
    finally:
        pool.close()
    dask = DaskCluster(cluster.scheduler_address)
    assert dask.workers == 2
    try:
        remote = run_sweep(sweep, tmp_path / "dask", dask, summary=False)
    finally:
        dask.close()
    assert (local.done, local.failed) == (remote.done, remote.failed) == (18, 6)
    a, b = _rows(tmp_path / "local" / "results.csv"), _rows(tmp_path / "dask" / "results.csv")
    columns = [c for c in a[0] if not is_machine_column(c)]
    assert columns == [c for c in b[0] if not is_machine_column(c)]
    assert "metric.min_separation_m" in columns and "metric.wall_time_s" not in columns
    assert [[r[c] for c in columns] for r in a] == [[r[c] for c in columns] for r in b]
    assert {r["worker"] for r in a}.isdisjoint({r["worker"] for r in b})
    # resuming on the cluster what the pool started: nothing is run twice
    again = DaskCluster(cluster.scheduler_address)
    try:
        assert run_sweep(sweep, tmp_path / "local", again, summary=False).total == 0
    finally:
        again.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_no_scheduler_or_no_workers_is_one_clear_error() -> None:
    address = f"tcp://127.0.0.1:{_free_port()}"
    with pytest.raises(SweepError, match=f"--scheduler {address}: no Dask scheduler answered"):
        DaskCluster(address, timeout_s=2.0)
    with distributed.LocalCluster(n_workers=0, host="127.0.0.1", dashboard_address=None) as empty:
        with pytest.raises(SweepError, match="the scheduler has no workers"):
            DaskCluster(empty.scheduler_address, timeout_s=2.0)


def test_the_command_line_on_a_cluster(tmp_path: Path, cluster: Any) -> None:
    from conftest import run_masc

    spec = tmp_path / "s.yaml"
    spec.write_text(SPEC.replace("count: 3", "count: 1"), encoding="utf-8")
    r = run_masc("sweep", str(spec), "--out", str(tmp_path / "out"), "--scheduler", cluster.scheduler_address)
    assert r.returncode == 0, r.stderr
    assert "6 run now, 0 already in the table" in r.stdout and "Traceback" not in r.stderr
    rows = _rows(tmp_path / "out" / "results.csv")
    assert [r["status"] for r in rows].count("ok") == 4
