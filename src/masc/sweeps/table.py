"""The results table of a sweep: one row per run, every parameter and every scalar metric.

Columns: ``run`` (the run's key: a hash of toolbox, parameters and seed), ``seed``, ``status`` (``ok`` or
``failed``), ``error``, ``run_s`` (the run's wall time in its worker), ``worker`` (host:pid), then
``param.<dotted field>`` for every swept field and ``metric.<name>`` for every scalar metric (nested metrics
as ``metric.<name>.<part>``). Cells are text as CSV holds it: numbers in Python's round-trip form, booleans
``true`` / ``false``, an absent value empty.

The CSV is always written; a Parquet copy (typed columns) too when ``pyarrow`` is installed. Both are
written atomically (temporary file, then rename).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from masc.core.errors import OutputError
from masc.core.io import atomic_write_text
from masc.sim.registry import is_timing_metric

FIXED_COLUMNS = ("run", "seed", "status", "error", "run_s", "worker")
PARAM = "param."
METRIC = "metric."
MACHINE_COLUMNS = frozenset({"run_s", "worker"})


def cell(value: Any) -> str:
    """A value as its CSV text."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, int | str):
        return str(value)
    return json.dumps(value, sort_keys=True, default=str)


def number(text: str) -> float:
    """A cell as a number: booleans as 1 / 0 (so a mean is a success rate), empty or text as NaN."""
    if text == "true":
        return 1.0
    if text == "false":
        return 0.0
    try:
        return float(text)
    except ValueError:
        return math.nan


def row_cells(result: dict[str, Any]) -> dict[str, str]:
    """A worker's result (:func:`masc.sweeps.worker.run_one`) as table cells."""
    out = {k: cell(result[k]) for k in FIXED_COLUMNS}
    out.update({f"{PARAM}{k}": cell(v) for k, v in result["parameters"].items()})
    out.update({f"{METRIC}{k}": cell(v) for k, v in result["metrics"].items()})
    return out


def is_machine_column(column: str) -> bool:
    """Whether a column measures the machine (wall times, which worker), so differs between two runs of one
    seed; every other column is the same whatever executor ran the sweep."""
    if column in MACHINE_COLUMNS:
        return True
    return column.startswith(METRIC) and any(is_timing_metric(p) for p in column[len(METRIC) :].split("."))


class Table:
    """Rows of cells by column name, in order; a row's key is its ``run`` cell."""

    def __init__(self, rows: Iterable[dict[str, str]] = ()) -> None:
        self.rows: list[dict[str, str]] = []
        self._index: dict[str, int] = {}
        for row in rows:
            self.put(row)

    def __len__(self) -> int:
        return len(self.rows)

    def get(self, key: str) -> dict[str, str] | None:
        i = self._index.get(key)
        return None if i is None else self.rows[i]

    def put(self, row: dict[str, str]) -> None:
        """Add a row, or replace the row of the same run in place."""
        key = row["run"]
        if key in self._index:
            self.rows[self._index[key]] = row
        else:
            self._index[key] = len(self.rows)
            self.rows.append(row)

    def columns(self) -> list[str]:
        seen: dict[str, None] = dict.fromkeys(FIXED_COLUMNS)
        for row in self.rows:
            seen.update(dict.fromkeys(c for c in row if c.startswith(PARAM)))
        metrics = sorted({c for row in self.rows for c in row if c.startswith(METRIC)})
        other = sorted({c for row in self.rows for c in row} - set(seen) - set(metrics))
        return [*seen, *other, *metrics]

    def to_csv(self) -> str:
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=self.columns(), restval="", lineterminator="\n")
        writer.writeheader()
        writer.writerows(self.rows)
        return buf.getvalue()

    @classmethod
    def read_csv(cls, path: Path) -> Table:
        """The table in ``path``; an :class:`OutputError` when it is not a sweep table (it is left as it is)."""
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as err:
            raise OutputError(f"{path}: cannot be read as a sweep table ({err}); it was left untouched") from None
        try:
            return cls._parse(path, text)
        except csv.Error as err:
            raise OutputError(f"{path}: is not a sweep table ({err}); it was left untouched") from None

    @classmethod
    def _parse(cls, path: Path, text: str) -> Table:
        reader = csv.DictReader(io.StringIO(text))
        fields = reader.fieldnames or []
        missing = [c for c in ("run", "seed", "status") if c not in fields]
        if missing:
            raise OutputError(
                f"{path}: is not a sweep table (no column {missing[0]!r}); it was left untouched. "
                "Choose another --out folder"
            )
        rows = []
        for i, raw in enumerate(reader, start=2):
            if None in raw or not raw.get("run"):
                raise OutputError(f"{path}: line {i} is not a row of the table; it was left untouched")
            rows.append({k: v for k, v in raw.items() if v is not None})
        return cls(rows)

    def write(self, csv_path: Path) -> list[Path]:
        """Write the CSV (and the Parquet beside it when pyarrow is installed); returns the files written."""
        written = [atomic_write_text(csv_path, self.to_csv())]
        parquet = write_parquet(self, csv_path.with_suffix(".parquet"))
        return written + ([parquet] if parquet is not None else [])


def _typed(values: list[str]) -> list[Any]:
    """A column's cells as one type: booleans, integers, floats (empty = null), or text."""
    present = [v for v in values if v != ""]
    if present and all(v in ("true", "false") for v in present):
        return [None if v == "" else v == "true" for v in values]
    try:
        if all(str(int(v)) == v for v in present):
            return [None if v == "" else int(v) for v in values]
    except ValueError:
        pass
    try:
        return [None if v == "" else float(v) for v in values]
    except ValueError:
        return [None if v == "" else v for v in values]


def write_parquet(table: Table, path: Path) -> Path | None:
    """The table as Parquet, when pyarrow is installed (None when it is not: the CSV is the table then)."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    columns = table.columns()
    data = {c: _typed([row.get(c, "") for row in table.rows]) for c in columns}
    arrow = pa.table({c: pa.array(v) for c, v in data.items()})
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        pq.write_table(arrow, tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
