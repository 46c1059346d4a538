"""Summary statistics: Student-t intervals, grouping by value, bins for random draws, booleans as rates."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy import stats

from masc.sweeps.engine import write_summary
from masc.sweeps.summary import BINS, curves, interval
from masc.sweeps.table import Table, cell


def test_interval_is_the_student_t_interval_of_the_mean() -> None:
    values = [1.0, 2.0, 4.0, 7.0]
    mean, low, high = interval(values)
    half = stats.t.ppf(0.975, 3) * np.std(values, ddof=1) / 2.0
    assert mean == 3.5 and math.isclose(high - mean, half) and math.isclose(mean - low, half)
    assert interval([5.0])[0] == 5.0 and math.isnan(interval([5.0])[1])


def _row(i: int, **cells: object) -> dict[str, str]:
    return {"run": f"r{i}", "seed": str(i), "status": "ok", **{k: cell(v) for k, v in cells.items()}}


def test_curves_group_bin_and_count_booleans(tmp_path: Path) -> None:
    rows = [
        _row(
            i,
            **{
                "param.mode": ["a", "b"][i % 2],
                "param.gain": 0.1 * i,
                "metric.found": i % 3 == 0,
                "metric.err": float(i),
            },
        )
        for i in range(40)
    ]
    rows.append({"run": "bad", "seed": "0", "status": "failed", "param.mode": "a", "metric.err": "1e9"})
    found = {(c.parameter, c.metric): c for c in curves(Table(rows), ["mode", "gain"])}
    by_mode = found[("mode", "err")]
    assert not by_mode.numeric and [lv.label for lv in by_mode.levels] == ["a", "b"]
    assert [lv.n for lv in by_mode.levels] == [20, 20], "the failed run is left out"
    assert by_mode.levels[0].mean == np.mean(range(0, 40, 2))
    rate = found[("mode", "found")]
    assert math.isclose(rate.levels[0].mean, np.mean([i % 3 == 0 for i in range(0, 40, 2)]))
    gain = found[("gain", "err")]
    assert gain.numeric and len(gain.levels) == BINS and sum(lv.n for lv in gain.levels) == 40
    assert [lv.x for lv in gain.levels] == sorted(lv.x for lv in gain.levels)
    files = write_summary(Table(rows), ["mode", "gain"], tmp_path)
    assert {f.name for f in files} == {"summary.csv", "mode.png", "gain.png"}
