"""Figures of a search run: map with trajectories, Voronoi cells and targets; probability snapshots;
found and resolved fraction versus time; the animation."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.colors import ListedColormap, LogNorm

from masc.search.runner import SearchResult
from masc.search.voronoi import GeodesicGraph
from masc.sim.plotting import colour, figure, mark_separation_losses, plt, save_figure, save_gif


def _extent(res: SearchResult) -> tuple[float, float, float, float]:
    g = res.grid
    return (g.x0, g.x0 + g.nx * g.cell_m, g.y0, g.y0 + g.ny * g.cell_m)


def _obstacles(ax: Any, res: SearchResult) -> None:
    g = res.grid
    for poly in g.no_fly_polys:
        xs, ys = poly.exterior.xy
        ax.fill(xs, ys, color="red", alpha=0.25, lw=1.0, ec="red", label=None)
    for poly, _h in g.building_polys:
        xs, ys = poly.exterior.xy
        ax.fill(xs, ys, color="0.35", alpha=0.8, lw=0.5)
    shape = g.region.shape
    geoms = getattr(shape, "geoms", [shape])
    for geom in geoms:
        xs, ys = geom.exterior.xy
        ax.plot(xs, ys, color="k", lw=1.2)
        for hole in geom.interiors:
            hx, hy = hole.xy
            ax.plot(hx, hy, color="k", lw=1.0)


def _targets(ax: Any, res: SearchResult, pos: np.ndarray) -> None:
    found = np.isfinite(res.found_t)
    if pos.size:
        ax.scatter(
            pos[found, 0], pos[found, 1], marker="*", s=160, c="gold", edgecolors="k", zorder=5, label="target (found)"
        )
        ax.scatter(
            pos[~found, 0], pos[~found, 1], marker="X", s=90, c="red", edgecolors="k", zorder=5, label="target (missed)"
        )


def plot_map(res: SearchResult, path: Path) -> Path:
    """Trajectories over the geodesic Voronoi cells of the final positions."""
    g = res.grid
    s = res.series
    n = s["x"].shape[1]
    graph = GeodesicGraph(g.free, g.cell_m)
    label, _, _ = graph.voronoi([g.cell_of(float(s["x"][-1, i]), float(s["y"][-1, i])) for i in range(n)])
    fig, ax = figure(8.0, 7.5)
    cmap = ListedColormap([colour(i) for i in range(n)])
    shown = np.ma.masked_less(label, 0)
    ax.imshow(
        shown, origin="lower", extent=_extent(res), cmap=cmap, alpha=0.18, vmin=0, vmax=n - 1, interpolation="nearest"
    )
    _obstacles(ax, res)
    for i in range(n):
        ax.plot(s["x"][:, i], s["y"][:, i], color=colour(i), lw=1.0, label=f"UAV {i}")
        ax.plot(s["x"][0, i], s["y"][0, i], "o", color=colour(i), ms=6)
        ax.plot(s["x"][-1, i], s["y"][-1, i], ">", color=colour(i), ms=8, mec="k")
    _targets(ax, res, res.targets_end)
    for r, c in res.false_cells:
        ax.plot(g.xs[c], g.ys[r], "x", color="m", ms=8)
    mark_separation_losses(ax, s["separation_losses"], res.safety_radius_m)
    m = res.metrics
    t_all = m["t_all_found_s"]
    ax.set_title(
        f"{m['planner']} / {m['fusion']}: {m['found']}/{m['targets']} found"
        + (f", all by {t_all / 60:.1f} min" if t_all is not None else "")
        + f", {m['false_declarations']} false\n(shaded: geodesic Voronoi cells at the end)"
    )
    ax.set_xlabel("East (m)")
    ax.set_ylabel("North (m)")
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=7, ncol=2, framealpha=0.8)
    return save_figure(fig, path)


def plot_snapshots(res: SearchResult, path: Path) -> Path:
    """Target probability of UAV 0's map at four times."""
    k = len(res.snap_t)
    pick = sorted({int(round(x)) for x in np.linspace(0, k - 1, min(4, k))})
    fig, axes = plt.subplots(1, len(pick), figsize=(4.2 * len(pick), 4.4), squeeze=False)
    s = res.series
    x0, x1, y0, y1 = _extent(res)
    lims = (
        (min(x0, float(s["x"].min())) - 20, max(x1, float(s["x"].max())) + 20),
        (min(y0, float(s["y"].min())) - 20, max(y1, float(s["y"].max())) + 20),
    )
    im = None
    for ax, j in zip(axes[0], pick, strict=True):
        p = np.ma.masked_where(~res.grid.free, res.snap_p[j])
        im = ax.imshow(
            np.clip(p, 1e-6, 1),
            origin="lower",
            extent=_extent(res),
            cmap="viridis",
            norm=LogNorm(1e-6, 1),
            interpolation="nearest",
        )
        tt = res.snap_t[j]
        upto = s["t"] <= tt + 1e-9
        for i in range(s["x"].shape[1]):
            ax.plot(s["x"][upto, i], s["y"][upto, i], color=colour(i), lw=0.7)
        tp = res.snap_targets[j]
        if tp.size:
            ax.scatter(tp[:, 0], tp[:, 1], marker="o", s=40, facecolors="none", edgecolors="r")
        ax.set_title(f"t = {tt / 60:.1f} min")
        ax.set_xlim(*lims[0])
        ax.set_ylim(*lims[1])
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    if im is not None:
        fig.colorbar(im, ax=list(axes[0]), fraction=0.02, label="P(target) in UAV 0's map (log scale)")
    return save_figure(fig, path)


def plot_found(res: SearchResult, path: Path) -> Path:
    """Targets found, resolved fraction and entropy versus time."""
    m = res.metrics
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    fv = np.asarray(m["found_vs_time"], dtype=float)
    ft = np.sort(res.found_t[np.isfinite(res.found_t)])
    steps_t = np.concatenate([[0.0], ft, [fv[-1, 0]]]) / 60
    steps_n = np.concatenate([[0], np.arange(1, ft.size + 1), [ft.size]])
    a1.step(steps_t, steps_n, where="post", color="tab:blue", lw=2)
    a1.axhline(m["targets"], color="k", ls=":", lw=1)
    a1.set_xlabel("time (min)")
    a1.set_ylabel("targets found")
    a1.set_title("targets declared (any UAV)")
    a1.set_ylim(0, max(1, m["targets"]) + 0.5)
    rf = np.asarray(m["resolved_fraction_vs_time"], dtype=float)
    en = np.asarray(m["entropy_vs_time"], dtype=float)
    a2.plot(rf[:, 0] / 60, rf[:, 1], color="tab:green", label="resolved fraction")
    a2.set_xlabel("time (min)")
    a2.set_ylabel("fraction of free cells resolved")
    a2.set_ylim(0, 1.02)
    b = a2.twinx()
    b.plot(en[:, 0] / 60, en[:, 1], color="tab:red", label="entropy")
    b.set_ylabel("map entropy (bits per cell)", color="tab:red")
    a2.set_title("mean over UAVs")
    return save_figure(fig, path)


def animate(
    res: SearchResult, path: Path, max_frames: int = 110, progress: Callable[[float], None] | None = None
) -> Path:
    """GIF of UAV 0's probability map and every UAV's track."""
    k = len(res.snap_t)
    frames = np.unique(np.linspace(0, k - 1, min(max_frames, k)).round().astype(int))
    s = res.series
    n = s["x"].shape[1]
    fig, ax = figure(6.0, 6.0)
    img = ax.imshow(
        np.ma.masked_where(~res.grid.free, np.clip(res.snap_p[0], 1e-6, 1)),
        origin="lower",
        extent=_extent(res),
        cmap="viridis",
        norm=LogNorm(1e-6, 1),
        interpolation="nearest",
    )
    _obstacles(ax, res)
    lines = [ax.plot([], [], color=colour(i), lw=1.0)[0] for i in range(n)]
    heads = [ax.plot([], [], "o", color=colour(i), mec="w", ms=6)[0] for i in range(n)]
    tg = ax.scatter([], [], marker="o", s=50, facecolors="none", edgecolors="r")
    title = ax.set_title("")
    x0, x1, y0, y1 = _extent(res)
    ax.set_xlim(min(x0, float(s["x"].min())) - 20, max(x1, float(s["x"].max())) + 20)
    ax.set_ylim(min(y0, float(s["y"].min())) - 20, max(y1, float(s["y"].max())) + 20)
    ax.set_aspect("equal")
    ax.set_xlabel("East (m)")
    ax.set_ylabel("North (m)")

    def update(f: int) -> Any:
        j = int(frames[f])
        img.set_data(np.ma.masked_where(~res.grid.free, np.clip(res.snap_p[j], 1e-6, 1)))
        upto = s["t"] <= res.snap_t[j] + 1e-9
        for i in range(n):
            lines[i].set_data(s["x"][upto, i], s["y"][upto, i])
            heads[i].set_data([s["x"][upto, i][-1]], [s["y"][upto, i][-1]])
        tp = res.snap_targets[j]
        tg.set_offsets(tp if tp.size else np.zeros((0, 2)))
        title.set_text(f"t = {res.snap_t[j] / 60:.1f} min  (P in UAV 0's map)")
        return [img, *lines, *heads, tg, title]

    return save_gif(fig, update, len(frames), path, fps=8, progress=progress)
