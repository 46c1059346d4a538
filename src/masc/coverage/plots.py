"""Figures of a coverage run (the seed's Fig. 1 and Fig. 2, coverage vs time, and the movie)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from masc.coverage.runner import CoverageResult
from masc.coverage.voronoi import all_cells
from masc.scenario.coverage import CoverageScenario
from masc.sim.plotting import colour, figure, mark_separation_losses, plt, save_figure, save_gif


def _area(ax: Any, sc: CoverageScenario) -> None:
    xy = np.asarray(sc.area_m + [sc.area_m[0]])
    ax.plot(xy[:, 0], xy[:, 1], "k-", lw=1.5)


def _frame(ax: Any, sc: CoverageScenario, res: CoverageResult, k: int) -> None:
    area = Polygon(sc.area_m)
    alive = res.alive[k]
    pos = res.pos[k]
    th = np.linspace(0, 2 * np.pi, 90)
    cells = all_cells(area, res.station[k][alive])
    for cell in cells:
        for part in getattr(cell, "geoms", [cell]):
            if not part.is_empty:
                x, y = part.exterior.xy
                ax.fill(x, y, alpha=0.08, color="tab:blue")
                ax.plot(x, y, color="tab:blue", lw=0.8)
    idx = np.flatnonzero(alive)
    for i in idx:
        ax.plot(
            pos[i, 0] + sc.coverage_radius_m * np.cos(th),
            pos[i, 1] + sc.coverage_radius_m * np.sin(th),
            "k-",
            lw=0.7,
        )
        ax.plot(*res.station[k][i], "x", color=colour(int(i)), ms=6)
    for a in idx:
        for b in idx:
            if a < b and np.hypot(*(pos[a] - pos[b])) <= sc.comms.range_m:
                ax.plot([pos[a, 0], pos[b, 0]], [pos[a, 1], pos[b, 1]], ":", color="tab:green", lw=0.8)
    ax.plot(pos[idx, 0], pos[idx, 1], "ko", ms=4)
    dead = np.flatnonzero(~alive)
    if dead.size:
        ax.plot(pos[dead, 0], pos[dead, 1], "rx", ms=8, mew=2)
    _area(ax, sc)
    b = Polygon(sc.area_m).bounds
    pad = 0.45 * max(b[2] - b[0], b[3] - b[1])
    ax.set_xlim(b[0] - pad, b[2] + pad)
    ax.set_ylim(b[1] - pad, b[3] + pad)
    ax.set_aspect("equal")
    unit = "step" if sc.mode == "matlab" else "s"
    ax.set_title(
        f"t = {res.t[k]:.0f} {unit}: coverage {100 * res.coverage[k]:.1f} %"
        f"{'' if res.connected[k] else ' (disconnected)'}",
        fontsize=9,
    )


def snapshot_times(sc: CoverageScenario, res: CoverageResult) -> list[int]:
    t_end = float(res.t[-1])
    want = [0.0, 0.1 * t_end, 0.3 * t_end, t_end]
    for f in sc.failures[:2]:
        want.append(min(t_end, f.t_s + 0.1 * t_end))
    ks = sorted({int(np.searchsorted(res.t, w - 1e-9).clip(0, len(res.t) - 1)) for w in want})
    return ks[:6]


def plot_snapshots(sc: CoverageScenario, res: CoverageResult, path: Path) -> Path:
    ks = snapshot_times(sc, res)
    cols = 3 if len(ks) > 4 else 2
    rows = int(np.ceil(len(ks) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 5 * rows))
    axes = np.atleast_1d(axes).ravel()
    for ax, k in zip(axes, ks, strict=False):
        _frame(ax, sc, res, k)
    for ax in axes[len(ks) :]:
        ax.axis("off")
    fig.suptitle(
        "Distributed air-net coverage: communication circles (black), Voronoi cells (blue), "
        "UAVs (dots), stations (x), links (green)",
        fontsize=10,
    )
    return save_figure(fig, path)


def plot_trajectories(sc: CoverageScenario, res: CoverageResult, path: Path) -> Path:
    fig, ax = figure(7, 7)
    for i in range(res.pos.shape[1]):
        alive = res.alive[:, i]
        tr = res.pos[alive, i]
        ax.plot(tr[:, 0], tr[:, 1], "-", color=colour(int(i)), lw=0.8, label=f"UAV {i}")
        ax.plot(*tr[0], "o", color=colour(int(i)), ms=5)
        ax.plot(*tr[-1], "s" if alive[-1] else "X", color=colour(int(i)), ms=7)
    _area(ax, sc)
    mark_separation_losses(ax, res.separation_losses, sc.safety.radius_m)
    ax.set_aspect("equal")
    ax.set_xlabel("x East [m]" if sc.mode == "fixed_wing" else "x")
    ax.set_ylabel("y North [m]" if sc.mode == "fixed_wing" else "y")
    ax.set_title("Trajectories (o start, square end, X failed)")
    ax.legend(fontsize=8, loc="upper right")
    return save_figure(fig, path)


def plot_coverage(sc: CoverageScenario, res: CoverageResult, path: Path) -> Path:
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot(res.t, 100 * res.coverage, "b-", lw=1.2, label="coverage")
    for lvl in (95, 99):
        ax.axhline(lvl, color="gray", ls="--", lw=0.8)
    for f in sc.failures:
        ax.axvline(f.t_s, color="r", ls=":", lw=1)
        ax.text(f.t_s, 101, f"UAV {f.uav} fails", color="r", fontsize=8)
    # the first touch of 95 % and the time from which it is held (they differ when coverage dips again)
    touch, held = res.metrics.get("t95_s"), res.metrics.get("t95_held_s")
    unit = "s" if sc.mode == "fixed_wing" else "steps"
    if touch is not None:
        ax.plot([touch], [95], "v", color="tab:orange", ms=7, label=f"95 % first reached ({touch:.0f} {unit})")
    if held is not None:
        ax.plot([held], [95], "^", color="tab:green", ms=7, label=f"95 % held from ({held:.0f} {unit})")
    ax.set_ylabel("area covered [%]")
    ax.set_ylim(min(50.0, float(100 * res.coverage.min()) - 5), 103)
    ax.legend(loc="lower right")
    ax2.plot(res.t, res.lambda2, "g-", lw=1, label="lambda_2")
    bad = ~res.connected
    if bad.any():
        ax2.plot(res.t[bad], np.zeros(bad.sum()), "r|", ms=8, label="disconnected")
    ax2.set_ylabel("lambda_2")
    ax2.set_xlabel("time [s]" if sc.mode == "fixed_wing" else "step")
    ax2.legend(loc="upper right", fontsize=8)
    return save_figure(fig, path)


def animate(
    sc: CoverageScenario,
    res: CoverageResult,
    path: Path,
    max_frames: int = 100,
    progress: Callable[[float], None] | None = None,
) -> Path:
    ks = np.unique(np.linspace(0, len(res.t) - 1, min(max_frames, len(res.t))).astype(int))
    fig, ax = figure(6, 6)

    def update(f: int) -> None:
        ax.clear()
        _frame(ax, sc, res, int(ks[f]))

    return save_gif(fig, update, len(ks), path, fps=8, progress=progress)
