"""Summary figures of a sweep: each metric against each swept field, with 95 % confidence intervals."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from pathlib import Path

from masc.sim.plotting import figure, save_figure
from masc.sweeps.summary import Curve

PANELS_PER_FIGURE = 24
COLUMNS = 4


def _file_name(parameter: str, part: int) -> str:
    stem = re.sub(r"[^A-Za-z0-9._-]", "_", parameter)
    return f"{stem}.png" if part == 0 else f"{stem}-{part + 1}.png"


def summary_figures(found: Sequence[Curve], folder: Path) -> list[Path]:
    """One PNG per swept field (``plots/<field>.png``, split past :data:`PANELS_PER_FIGURE` metrics): a panel
    per metric, its mean per value of the field with the 95 % interval as error bars."""
    folder.mkdir(parents=True, exist_ok=True)
    by_parameter: dict[str, list[Curve]] = {}
    for c in found:
        by_parameter.setdefault(c.parameter, []).append(c)
    files = []
    for parameter, group in by_parameter.items():
        for part, start in enumerate(range(0, len(group), PANELS_PER_FIGURE)):
            chunk = group[start : start + PANELS_PER_FIGURE]
            cols = min(COLUMNS, len(chunk))
            rows = math.ceil(len(chunk) / cols)
            fig, axes = figure(3.6 * cols, 2.8 * rows, nrows=rows, ncols=cols, squeeze=False)
            for ax in axes.flat[len(chunk) :]:
                ax.set_visible(False)
            for ax, c in zip(axes.flat, chunk, strict=False):
                xs = [lv.x for lv in c.levels]
                means = [lv.mean for lv in c.levels]
                below = [lv.mean - lv.low if math.isfinite(lv.low) else 0.0 for lv in c.levels]
                above = [lv.high - lv.mean if math.isfinite(lv.high) else 0.0 for lv in c.levels]
                ax.errorbar(xs, means, yerr=[below, above], marker="o", capsize=3, lw=1.2)
                if not c.numeric:
                    ax.set_xticks(xs, [lv.label for lv in c.levels], rotation=30, fontsize=7)
                ax.set_title(c.metric, fontsize=8)
                ax.set_xlabel(parameter, fontsize=8)
                ax.tick_params(labelsize=7)
                ax.grid(alpha=0.3)
            n_max = max((lv.n for c in chunk for lv in c.levels), default=0)
            fig.suptitle(f"Metrics against {parameter} (mean, 95 % interval; up to {n_max} runs a point)", fontsize=10)
            fig.tight_layout()
            files.append(save_figure(fig, folder / _file_name(parameter, part)))
    return files
