"""Figures of a CBBA run, after the MIT PlotAssignments.m: 2-D map, 3-D (x, y, time) map, Gantt chart, GIF."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.patches import Patch

from masc.sim.plotting import colour, figure, save_figure, save_gif
from masc.tasking.problem import Problem

TYPE_MARKERS = ("^", "v", "s", "D", "P", "X", "*", "h")


def _type_index(names: tuple[str, ...]) -> tuple[list[str], np.ndarray]:
    order = list(dict.fromkeys(names))
    return order, np.array([order.index(n) for n in names], dtype=int)


def _draw_map(ax: Any, prob: Problem, paths: list[list[int]], world: dict[str, float], title: str) -> None:
    t_order, t_idx = _type_index(prob.task_types)
    a_order, a_idx = _type_index(prob.agent_types)
    assigned = {j for p in paths for j in p}
    for ti, name in enumerate(t_order):
        sel = np.flatnonzero(t_idx == ti)
        done = [j for j in sel if j in assigned]
        free = [j for j in sel if j not in assigned]
        mk = TYPE_MARKERS[ti % len(TYPE_MARKERS)]
        if done:
            ax.scatter(
                prob.task_xyz[done, 0], prob.task_xyz[done, 1], marker=mk, s=70, c="k", zorder=3, label=f"task {name}"
            )
        if free:
            ax.scatter(
                prob.task_xyz[free, 0],
                prob.task_xyz[free, 1],
                marker=mk,
                s=70,
                facecolors="none",
                edgecolors="0.5",
                zorder=3,
                label=f"task {name} (unassigned)",
            )
    span = max(world["x_max_m"] - world["x_min_m"], world["y_max_m"] - world["y_min_m"])
    off = span / 80.0
    for i in range(prob.n_agents):
        c = colour(i)
        xy = prob.agent_xyz[i, :2]
        ax.scatter([xy[0]], [xy[1]], marker="o", s=90, color=c, edgecolors="k", zorder=4)
        ax.text(xy[0] + off, xy[1] + off, f"A{prob.agent_ids[i]}", fontsize=8, color=c, zorder=5)
        if paths[i]:
            pts = np.vstack([xy, prob.task_xyz[paths[i], :2]])
            ax.plot(pts[:, 0], pts[:, 1], "-", color=c, lw=2, alpha=0.85, zorder=2)
    n_label = prob.n_tasks <= 60
    if n_label:
        for j in range(prob.n_tasks):
            ax.text(
                prob.task_xyz[j, 0] + off,
                prob.task_xyz[j, 1] - 2 * off,
                f"T{prob.task_ids[j]}",
                fontsize=7,
                color="0.25",
            )
    ax.set_xlim(world["x_min_m"] - 2 * off, world["x_max_m"] + 4 * off)
    ax.set_ylim(world["y_min_m"] - 2 * off, world["y_max_m"] + 4 * off)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (East), m")
    ax.set_ylabel("y (North), m")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    handles += [Patch(color="none", label=f"agents: {', '.join(a_order)} (o)")]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))


def plot_map(path: Path, prob: Problem, paths: list[list[int]], world: dict[str, float], title: str) -> Path:
    """2-D map: agents (circles, one colour each), tasks (marker per type), paths in agent colours."""
    fig, ax = figure(8.5, 7.0)
    _draw_map(ax, prob, paths, world, title)
    return save_figure(fig, path)


def plot_map_3d(path: Path, prob: Problem, paths: list[list[int]], times: list[list[float]], title: str) -> Path:
    """3-D map as PlotAssignments.m: x, y and time; task windows as vertical bars, paths through time."""
    fig, ax = figure(9.0, 7.0, subplot_kw={"projection": "3d"})
    t_order, t_idx = _type_index(prob.task_types)
    for j in range(prob.n_tasks):
        x, y = prob.task_xyz[j, :2]
        ax.plot([x, x], [y, y], [prob.start[j], prob.end[j] + prob.duration[j]], ":", color="0.55", lw=1.2)
        ax.scatter([x], [y], [prob.start[j]], marker=TYPE_MARKERS[t_idx[j] % len(TYPE_MARKERS)], color="0.3", s=25)
    for i in range(prob.n_agents):
        c = colour(i)
        x0, y0 = prob.agent_xyz[i, :2]
        ax.scatter([x0], [y0], [prob.avail[i]], marker="o", color=c, s=50, edgecolors="k")
        if not paths[i]:
            continue
        xs, ys, ts = [x0], [y0], [float(prob.avail[i])]
        for j, t in zip(paths[i], times[i], strict=True):
            xs += [prob.task_xyz[j, 0], prob.task_xyz[j, 0]]
            ys += [prob.task_xyz[j, 1], prob.task_xyz[j, 1]]
            ts += [t, t + float(prob.duration[j])]
        ax.plot(xs, ys, ts, "-", color=c, lw=2, label=f"A{prob.agent_ids[i]}")
    ax.set_xlabel("x, m")
    ax.set_ylabel("y, m")
    ax.set_zlabel("time, s")
    ax.set_title(title)
    if prob.n_agents <= 20:
        ax.legend(fontsize=7, loc="upper left")
    return save_figure(fig, path)


def plot_gantt(path: Path, prob: Problem, paths: list[list[int]], times: list[list[float]], title: str) -> Path:
    """Each agent's schedule (solid bars) against its tasks' windows (light: earliest start to latest end)."""
    n = prob.n_agents
    fig, ax = figure(10.0, max(2.5, 0.45 * n + 1.5))
    for i in range(n):
        c = colour(i)
        for j, t in zip(paths[i], times[i], strict=True):
            ax.barh(
                i,
                prob.end[j] + prob.duration[j] - prob.start[j],
                left=prob.start[j],
                height=0.7,
                color=c,
                alpha=0.18,
                edgecolor=c,
                lw=0.6,
            )
            ax.barh(i, prob.duration[j], left=t, height=0.42, color=c, edgecolor="k", lw=0.6)
            if n <= 30 and len(paths[i]) <= 8:
                ax.text(
                    t + prob.duration[j] / 2,
                    i,
                    f"T{prob.task_ids[j]}",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="w",
                    fontweight="bold",
                )
    ax.set_yticks(range(n))
    ax.set_yticklabels([f"A{prob.agent_ids[i]} ({prob.agent_types[i]})" for i in range(n)], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(left=min(0.0, float(prob.avail.min()) if n else 0.0))
    ax.set_xlabel("time, s")
    ax.set_title(title)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(
        handles=[
            Patch(color="0.6", alpha=0.3, label="window: earliest start .. latest start + duration"),
            Patch(color="0.3", label="planned service"),
        ],
        fontsize=7,
        loc="lower right",
    )
    return save_figure(fig, path)


def animate_rounds(
    path: Path,
    prob: Problem,
    history: list[list[tuple[int, ...]]],
    world: dict[str, float],
    progress: Callable[[float], None] | None = None,
) -> Path:
    """GIF of every agent's path as it evolves over the consensus rounds."""
    fig, ax = figure(8.5, 7.0)
    frames = max(1, len(history))

    def update(k: int) -> None:
        ax.clear()
        paths = [list(p) for p in history[min(k, len(history) - 1)]] if history else [[] for _ in range(prob.n_agents)]
        _draw_map(ax, prob, paths, world, f"CBBA round {k + 1} of {frames}")

    return save_gif(fig, update, frames, path, fps=2, progress=progress)


def animate_schedules(
    path: Path,
    prob: Problem,
    paths: list[list[int]],
    times: list[list[float]],
    positions: np.ndarray,
    t_s: np.ndarray,
    world: dict[str, float],
    progress: Callable[[float], None] | None = None,
) -> Path:
    """GIF of the agents flying their schedules: planned paths, current positions, serviced tasks filled."""
    fig, ax = figure(8.5, 7.0)
    start_of = {j: t for p, ts in zip(paths, times, strict=True) for j, t in zip(p, ts, strict=True)}

    def update(k: int) -> None:
        ax.clear()
        _draw_map(ax, prob, paths, world, f"Agents flying their schedules: t = {t_s[k]:.0f} s")
        for line in ax.get_lines():
            line.set_alpha(0.3)
        done = [j for j, t in start_of.items() if t + prob.duration[j] <= t_s[k]]
        busy = [j for j, t in start_of.items() if t <= t_s[k] < t + prob.duration[j]]
        if done:
            ax.scatter(
                prob.task_xyz[done, 0], prob.task_xyz[done, 1], s=260, facecolors="none", edgecolors="g", lw=2, zorder=6
            )
        if busy:
            ax.scatter(
                prob.task_xyz[busy, 0],
                prob.task_xyz[busy, 1],
                s=260,
                facecolors="none",
                edgecolors="orange",
                lw=2,
                zorder=6,
            )
        for i in range(prob.n_agents):
            ax.scatter(
                [positions[k, i, 0]],
                [positions[k, i, 1]],
                marker="o",
                s=140,
                color=colour(i),
                edgecolors="k",
                lw=1.5,
                zorder=7,
            )

    return save_gif(fig, update, len(t_s), path, fps=8, progress=progress)
