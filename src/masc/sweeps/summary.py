"""Each metric against each swept field: mean and 95 % confidence interval over the runs of each value.

For a swept field ``p`` and a metric ``m``, the successful runs are grouped by their value of ``p`` (over every
seed and every value of the other swept fields), and each group's mean and Student-t interval is

    mean +- t_{0.975, n-1} * s / sqrt(n),    s the sample standard deviation of the group's n values

(no interval for n = 1). Booleans count as 1 / 0, so the mean of one is a success rate. A numeric field with more
than :data:`MAX_LEVELS` distinct values (random draws) is cut into :data:`BINS` bins of equal count, each at the
mean of its values.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from masc.sweeps.table import METRIC, PARAM, Table, cell, number

MAX_LEVELS = 12
BINS = 10


@dataclass(frozen=True)
class Level:
    """One value (or bin) of a swept field and a metric's statistics over its runs."""

    label: str
    x: float
    n: int
    mean: float
    low: float
    high: float


@dataclass(frozen=True)
class Curve:
    parameter: str
    metric: str
    numeric: bool
    levels: list[Level]


def interval(values: Sequence[float]) -> tuple[float, float, float]:
    """(mean, low, high) of the 95 % Student-t interval of the mean; NaN bounds for fewer than two values."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return math.nan, math.nan, math.nan
    mean = float(v.mean())
    if v.size < 2:
        return mean, math.nan, math.nan
    half = float(stats.t.ppf(0.975, v.size - 1) * v.std(ddof=1) / math.sqrt(v.size))
    return mean, mean - half, mean + half


def _groups(xs: list[str], numeric: bool) -> list[tuple[str, float, list[int]]]:
    """(label, position, row indices) of each value of the field, or of each bin of many numeric values."""
    distinct = sorted(set(xs), key=number) if numeric else sorted(set(xs))
    if not numeric or len(distinct) <= MAX_LEVELS:
        return [
            (v, number(v) if numeric else float(i), [j for j, x in enumerate(xs) if x == v])
            for i, v in enumerate(distinct)
        ]
    values = np.array([number(x) for x in xs])
    order = np.argsort(values, kind="stable")
    out = []
    for chunk in np.array_split(order, BINS):
        if chunk.size:
            lo, hi = values[chunk].min(), values[chunk].max()
            out.append((f"{lo:.4g}..{hi:.4g}", float(values[chunk].mean()), [int(j) for j in chunk]))
    return out


def curves(table: Table, parameters: Sequence[str]) -> list[Curve]:
    """Every (swept field, numeric metric) curve of the successful runs in ``table``."""
    ok = [r for r in table.rows if r.get("status") == "ok"]
    metrics = sorted({c for r in ok for c in r if c.startswith(METRIC)})
    out = []
    for p in parameters:
        col = f"{PARAM}{p}"
        rows = [r for r in ok if r.get(col, "") != ""]
        if not rows:
            continue
        xs = [r[col] for r in rows]
        numeric = all(math.isfinite(number(x)) and x not in ("true", "false") for x in xs)
        groups = _groups(xs, numeric)
        for m in metrics:
            ys = [number(r.get(m, "")) for r in rows]
            if not any(math.isfinite(y) for y in ys):
                continue
            levels = []
            for label, x, idx in groups:
                vals = [ys[j] for j in idx if math.isfinite(ys[j])]
                mean, low, high = interval(vals)
                levels.append(Level(label, x, len(vals), mean, low, high))
            out.append(Curve(p, m[len(METRIC) :], numeric, levels))
    return out


def summary_csv(found: Sequence[Curve]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["parameter", "value", "metric", "n", "mean", "ci95_low", "ci95_high"])
    for c in found:
        for lv in c.levels:
            writer.writerow([c.parameter, lv.label, c.metric, lv.n, *(cell(v) for v in (lv.mean, lv.low, lv.high))])
    return buf.getvalue()
