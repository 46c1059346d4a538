"""Figures of a flown USARSim mission: planned vs flown paths, altitude, lateness per task, an animation."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from masc.bridges.usarsim.mission import MissionResult
from masc.sim.plotting import colour, figure, mark_separation_losses, save_figure, save_gif


def plot_paths(result: MissionResult, path: Path) -> Path:
    """Top view (x East, y North): planned path dashed, flown path solid, tasks numbered by id, each loss of
    separation ringed."""
    fig, ax = figure(8.0, 7.0)
    for i, a in enumerate(result.agents):
        c = colour(i)
        plan = a.schedule.path_xyz_m
        if a.xyz_w.size:
            ax.plot(a.xyz_w[:, 0], a.xyz_w[:, 1], "-", color=c, lw=4.0, alpha=0.45, label=f"{a.name} ({a.phase})")
        ax.plot(plan[:, 0], plan[:, 1], "--", color="k", lw=1.0, alpha=0.8, zorder=3)
        ax.plot(plan[0, 0], plan[0, 1], "s", color=c, ms=8, mec="k")
        for o, p in zip(a.outcomes, a.schedule.task_xyz_m, strict=True):
            ok = o.reached(result.tolerance_m)
            ax.plot(p[0], p[1], "o" if ok else "X", color=c, ms=10, mec="k")
            ax.annotate(f"T{o.task_id}", (p[0], p[1]), textcoords="offset points", xytext=(6, 6), fontsize=9)
    ax.plot([], [], "k--", lw=1.0, label="planned")
    ax.plot([], [], "-", color="grey", lw=4.0, alpha=0.45, label="flown")
    figures, losses = result.separation()
    mark_separation_losses(ax, losses, result.safety_radius_m, figures["separation_violations"])
    ax.set_xlabel("x East (m)")
    ax.set_ylabel("y North (m)")
    ax.set_title("Planned (dashed) vs flown (wide) paths\nsquare: start, o: task reached, X: task missed")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return save_figure(fig, path)


def plot_altitude(result: MissionResult, path: Path) -> Path:
    """Altitude (z up) over mission time, with each task's service interval at its altitude."""
    fig, ax = figure(9.0, 4.5)
    for i, a in enumerate(result.agents):
        c = colour(i)
        if a.t_s.size:
            ax.plot(a.t_s, a.xyz_w[:, 2], color=c, lw=1.5, label=a.name)
        for o, p in zip(a.outcomes, a.schedule.task_xyz_m, strict=True):
            ax.plot([o.planned_start_s, o.planned_start_s + o.duration_s], [p[2], p[2]], color=c, lw=6, alpha=0.35)
    ax.set_xlabel("mission time (s)")
    ax.set_ylabel("altitude z (m, up)")
    ax.set_title("Altitude flown (lines) and planned service intervals (bars)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return save_figure(fig, path)


def plot_lateness(result: MissionResult, path: Path) -> Path:
    """Lateness of each task's service start (s), with the slack to its latest start."""
    rows: list[tuple[str, float, float, int, bool]] = []
    for i, a in enumerate(result.agents):
        for o in a.outcomes:
            late = o.lateness_s
            slack = o.window_end_s - o.planned_start_s
            rows.append(
                (f"{a.name}\nT{o.task_id}", np.nan if late is None else late, slack, i, o.reached(result.tolerance_m))
            )
    fig, ax = figure(max(6.0, 0.6 * len(rows) + 2), 4.5)
    x = np.arange(len(rows))
    if rows:
        lat = np.array([r[1] for r in rows])
        bars = ax.bar(x, np.nan_to_num(lat, nan=0.0), color=[colour(r[3]) for r in rows], edgecolor="k")
        ax.bar_label(bars, labels=["-" if np.isnan(v) else f"{v:.1f}" for v in lat], fontsize=8)
        ax.scatter(
            x, [r[2] for r in rows], marker="_", s=400, color="k", zorder=3, label="latest start - planned start"
        )
        for xi, r in zip(x, rows, strict=True):
            if np.isnan(r[1]) or not r[4]:
                ax.annotate("missed", (xi, 0), ha="center", va="bottom", color="red", fontsize=8)
        ax.set_xticks(x, [r[0] for r in rows], fontsize=8)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), fontsize=8)
    ax.set_ylabel("lateness (s)")
    ax.set_title(f"Service start lateness per task (max {result.metrics()['max_lateness_s']:.2f} s)")
    ax.grid(True, axis="y", alpha=0.3)
    return save_figure(fig, path)


def animate(result: MissionResult, path: Path, n_frames: int = 60) -> Path:
    """GIF of the UAVs moving over the planned paths (top view)."""
    fig, ax = figure(6.0, 5.5)
    tmax = max((float(a.t_s[-1]) for a in result.agents if a.t_s.size), default=1.0)
    markers: list[Any] = []
    trails: list[Any] = []
    for i, a in enumerate(result.agents):
        c = colour(i)
        plan = a.schedule.path_xyz_m
        ax.plot(plan[:, 0], plan[:, 1], "--", color=c, lw=1, alpha=0.6)
        ax.plot(a.schedule.task_xyz_m[:, 0], a.schedule.task_xyz_m[:, 1], "o", color=c, mec="k", ms=7)
        (m,) = ax.plot([], [], "^", color=c, mec="k", ms=10)
        (tr,) = ax.plot([], [], "-", color=c, lw=1.8)
        markers.append(m)
        trails.append(tr)
    ax.set_xlabel("x East (m)")
    ax.set_ylabel("y North (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    title = ax.set_title("")

    def update(frame: int) -> None:
        t = tmax * frame / max(1, n_frames - 1)
        for a, m, tr in zip(result.agents, markers, trails, strict=True):
            if not a.t_s.size:
                continue
            j = int(np.searchsorted(a.t_s, t, side="right"))
            j = max(1, min(j, a.t_s.size))
            m.set_data([a.xyz_w[j - 1, 0]], [a.xyz_w[j - 1, 1]])
            tr.set_data(a.xyz_w[:j, 0], a.xyz_w[:j, 1])
        title.set_text(f"t = {t:.0f} s")

    return save_gif(fig, update, n_frames, path, fps=10)
