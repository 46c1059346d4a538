"""The results table: cells that read back exactly, typed Parquet columns, which columns time the machine."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from masc.sweeps.table import Table, _typed, cell, is_machine_column, number, row_cells


def test_cells_read_back_exactly() -> None:
    for x in (0.1 + 0.2, 1e-300, -3.0, float("inf")):
        assert float(cell(x)) == x
    assert (cell(True), cell(None), cell(3), cell([1, 2]), cell("a,b")) == ("true", "", "3", "[1, 2]", "a,b")
    assert number("true") == 1.0 and number("false") == 0.0 and number("") != number("")


def test_rows_round_trip_through_the_csv(tmp_path: Path) -> None:
    result = {
        "run": "k1",
        "seed": 3,
        "status": "ok",
        "error": "",
        "run_s": 0.5,
        "worker": "h:1",
        "parameters": {"a.b": 0.25, "mode": "x, y"},
        "metrics": {"m": 1.5, "ok": True, "none": None},
    }
    table = Table([row_cells(result), row_cells({**result, "run": "k2", "metrics": {"m": 2.5, "extra": 1}})])
    written = table.write(tmp_path / "results.csv")
    back = Table.read_csv(tmp_path / "results.csv")
    assert [dict(r) for r in back.rows] == [{c: r.get(c, "") for c in table.columns()} for r in table.rows]
    assert table.columns()[:8] == ["run", "seed", "status", "error", "run_s", "worker", "param.a.b", "param.mode"]
    assert (tmp_path / "results.parquet" in written) == (importlib.util.find_spec("pyarrow") is not None)


def test_typed_columns() -> None:
    assert _typed(["1", "", "3"]) == [1, None, 3]
    assert _typed(["1", "2.5"]) == [1.0, 2.5]
    assert _typed(["true", "", "false"]) == [True, None, False]
    assert _typed(["a", "1"]) == ["a", "1"]


def test_parquet_matches_the_csv(tmp_path: Path) -> None:
    pq = pytest.importorskip("pyarrow.parquet")
    table = Table(
        [{"run": "a", "seed": "1", "status": "ok", "metric.x": "0.5"}, {"run": "b", "seed": "2", "status": "failed"}]
    )
    table.write(tmp_path / "results.csv")
    data = pq.read_table(tmp_path / "results.parquet").to_pydict()
    assert data["seed"] == [1, 2] and data["metric.x"] == [0.5, None] and data["status"] == ["ok", "failed"]


def test_machine_columns() -> None:
    assert all(
        map(
            is_machine_column,
            ["run_s", "worker", "metric.wall_time_s", "metric.realtime_factor", "metric.step_ms", "metric.timing.fps"],
        )
    )
    assert not any(map(is_machine_column, ["seed", "metric.min_separation_m", "param.wall_time_s"]))
