"""Figures of a mission run: map (obstacles, CSG, links, flown paths, requests) and Gantt (visits, revisit chains)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch
from matplotlib.patches import Polygon as MplPolygon
from matplotlib.ticker import MaxNLocator

from masc.sim.plotting import colour, figure, mark_separation_losses, save_figure, save_gif
from masc.tasking.flight import Flight
from masc.tasking.mission import Outcome, adjacency

_PALETTE = (
    "tab:blue",
    "tab:orange",
    "tab:green",
    "tab:purple",
    "tab:brown",
    "tab:pink",
    "tab:olive",
    "tab:cyan",
    "tab:gray",
    "navy",
    "darkgoldenrod",
    "teal",
    "indigo",
    "sienna",
)


def _request_colour(label: str) -> str:
    """A stable colour per request label ``R<id>`` (red is kept for the CSG)."""
    digits = "".join(ch for ch in label if ch.isdigit())
    return _PALETTE[int(digits or 0) % len(_PALETTE)]


def plot_mission_map(path: Path, o: Outcome, title: str, flight: Flight | None = None, radius_m: float = 20.0) -> Path:
    """Obstacles (shaded, heights), the CSG and its range, links at the start, planned paths, requests by k;
    with ``flight``, the tracks flown and a red ring at each loss of separation (pairs closer than ``radius_m``)."""
    s = o.setup
    sc = s.sc
    fig, ax = figure(9.5, 8.0)
    for ob in sc.obstacles:
        ax.add_patch(MplPolygon(ob.polygon_m, closed=True, facecolor="0.55", edgecolor="0.25", alpha=0.45, zorder=1))
        cx, cy = np.mean(np.asarray(ob.polygon_m), axis=0)
        ax.text(cx, cy, f"{ob.height_m:.0f} m", ha="center", va="center", fontsize=7, color="0.1", zorder=2)
    if sc.csg is not None:
        c = sc.csg
        ax.add_patch(Circle((c.x_m, c.y_m), c.range_m, fill=False, ls="--", color="tab:red", alpha=0.5, zorder=1))
        ax.scatter([c.x_m], [c.y_m], marker="^", s=220, color="tab:red", edgecolors="k", zorder=6)
        ax.text(
            c.x_m,
            c.y_m - 0.03 * (sc.world.y_max_m - sc.world.y_min_m),
            "CSG",
            ha="center",
            va="top",
            fontsize=9,
            color="tab:red",
            fontweight="bold",
            zorder=6,
        )
    # links at the start (the graph of the first consensus)
    m0 = o.initial
    from masc.tasking.requests import build_problem, compatibility

    prob = build_problem(m0.fleet, m0.exp, compatibility(m0.fleet, m0.exp), 1)
    adj = adjacency(s, prob)
    p = m0.fleet.xyz
    for i in range(adj.shape[0]):
        for j in range(i + 1, adj.shape[0]):
            if adj[i, j]:
                st = "CSG" in (m0.fleet.types[i], m0.fleet.types[j])
                ax.plot(
                    [p[i, 0], p[j, 0]],
                    [p[i, 1], p[j, 1]],
                    ls=":" if st else "-",
                    color="tab:red" if st else "0.6",
                    lw=0.8,
                    alpha=0.6,
                    zorder=1,
                )
    for k, u in enumerate(o.uav_ids):
        c_ = colour(k)
        for leg in o.legs[u]:
            ax.plot(leg[:, 0], leg[:, 1], "-", color=c_, lw=1.6, alpha=0.9, zorder=3)
        alive_idx = np.flatnonzero(o.alive[:, k])
        x0 = o.pos[0, k]
        ax.scatter([x0[0]], [x0[1]], marker="o", s=70, color=c_, edgecolors="k", zorder=5)
        ax.text(x0[0], x0[1], f" U{u}", fontsize=7, color=c_, zorder=5, va="bottom")
        if alive_idx.size and alive_idx[-1] < o.t_s.size - 1:
            last = o.pos[alive_idx[-1], k]
            ax.scatter([last[0]], [last[1]], marker="X", s=160, color=c_, edgecolors="k", zorder=6)
    rings = None
    if flight is not None:
        for k in range(flight.xyz_m.shape[1]):
            live = flight.alive[:, k]
            xy = flight.xyz_m[live, k, :2]
            ax.plot(xy[:, 0], xy[:, 1], "-", color=colour(k), lw=0.7, alpha=0.45, zorder=2)
        mark_separation_losses(ax, flight.separation_losses, radius_m, flight.metrics["separation_violations"])
        rings = ax.get_lines()[-1]
    m = o.final
    serviced = {m.requests[r].id for r in m.plan.serviced}
    sizes = {1: 60, 2: 110, 3: 170}
    for r in m.requests:
        if r.kind == "csg_relay":
            continue
        ok = r.id in serviced
        mk = "s" if r.interval_s is not None else "D"
        ax.scatter(
            [r.xyz[0]],
            [r.xyz[1]],
            marker=mk,
            s=sizes.get(r.k, 200),
            zorder=4,
            facecolors="gold" if ok else "none",
            edgecolors="k" if ok else "tab:red",
            lw=1.2,
        )
        ax.text(
            r.xyz[0],
            r.xyz[1],
            f"  R{r.id}" + (f" x{r.k}" if r.k > 1 else ""),
            fontsize=6.5,
            zorder=4,
            va="top",
            color="0.1" if ok else "tab:red",
        )
    w = sc.world
    ax.set_xlim(w.x_min_m, w.x_max_m)
    ax.set_ylim(w.y_min_m, w.y_max_m)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (East), m")
    ax.set_ylabel("y (North), m")
    ax.set_title(title)
    ax.grid(alpha=0.25)
    handles = [
        Line2D(
            [],
            [],
            marker="D",
            ls="",
            markerfacecolor="gold",
            markeredgecolor="k",
            label="request serviced (size: k UAVs)",
        ),
        Line2D([], [], marker="s", ls="", markerfacecolor="gold", markeredgecolor="k", label="request with revisits"),
        Line2D(
            [], [], marker="D", ls="", markerfacecolor="none", markeredgecolor="tab:red", label="request not serviced"
        ),
        Line2D([], [], marker="o", ls="", color="0.5", markeredgecolor="k", label="UAV start"),
        Line2D([], [], marker="X", ls="", color="0.5", markeredgecolor="k", label="UAV lost"),
        Line2D([], [], color="0.6", label="air-to-air link at start"),
        Line2D([], [], color="tab:red", ls=":", label="link to the CSG at start"),
        Patch(facecolor="0.55", alpha=0.45, label="obstacle (height)"),
    ]
    if rings is not None:
        handles[4:4] = [Line2D([], [], color="0.5", lw=0.7, alpha=0.6, label="flown track"), rings]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return save_figure(fig, path)


def plot_mission_gantt(path: Path, o: Outcome, title: str) -> Path:
    """One row per UAV: visits as bars labelled by request; the visits of a revisit chain joined by a line."""
    n = len(o.uav_ids)
    fig, ax = figure(11.0, max(3.0, 0.42 * n + 1.8))
    row = {u: k for k, u in enumerate(o.uav_ids)}
    span = max(1.0, float(o.t_s[-1]))
    chains: dict[str, list[tuple[float, int]]] = {}
    m = o.final
    chain_ids = {f"R{r.id}" for r in m.requests if r.interval_s is not None and r.kind != "csg_relay"} | {"CSG"}
    for u, visits in o.schedules.items():
        k = row[u]
        for v in visits:
            col = "tab:red" if v.label == "CSG" else _request_colour(v.label)
            ax.barh(k, v.duration_s, left=v.start_s, height=0.55, color=col, edgecolor="k", lw=0.5, alpha=0.9)
            if n <= 30 and v.duration_s >= 0.025 * span:
                ax.text(
                    v.start_s + v.duration_s / 2,
                    k,
                    v.label,
                    ha="center",
                    va="center",
                    fontsize=6,
                    color="w",
                    fontweight="bold",
                )
            if v.label in chain_ids:
                chains.setdefault(v.label, []).append((v.start_s, k))
    for label, pts in chains.items():
        pts.sort()
        if len(pts) > 1:
            ax.plot(
                [p[0] for p in pts],
                [p[1] for p in pts],
                "--",
                lw=0.9,
                color="tab:red" if label == "CSG" else "0.3",
                alpha=0.7,
            )
    for u, t in m.lost.items():
        if u in row:
            ax.plot([t], [row[u]], marker="X", ms=12, color="k")
    for rep in o.replans:
        ax.axvline(rep.t_s, color="tab:purple", ls="-.", lw=1.0)
    ax.set_yticks(range(n))
    types = {int(u): t for u, t in zip(o.setup.fleet.ids, o.setup.fleet.types, strict=True)}
    ax.set_yticklabels([f"U{u} ({types.get(u, 'new')})" for u in o.uav_ids], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, max(1.0, float(o.t_s[-1])))
    ax.set_xlabel("time, s")
    ax.set_title(title)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(
        handles=[
            Patch(color="tab:red", label="relay visit over the CSG"),
            Line2D([], [], ls="--", color="0.3", label="revisit chain"),
            Line2D([], [], ls="-.", color="tab:purple", label="replanning event"),
            Line2D([], [], marker="X", ls="", color="k", label="UAV lost"),
        ],
        fontsize=7,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
    )
    return save_figure(fig, path)


def plot_csg_link(path: Path, o: Outcome) -> Path:
    """UAVs linked to the CSG over time, with the windows W of the constraint."""
    s = o.setup
    c = s.sc.csg
    assert c is not None and c.window_s is not None
    station = np.array([c.x_m, c.y_m, c.z_m])
    count = np.array(
        [
            int(s.los.linked_to(o.pos[k, o.alive[k]], station, c.range_m).sum()) if o.alive[k].any() else 0
            for k in range(o.t_s.size)
        ]
    )
    fig, ax = figure(10.0, 3.2)
    ax.step(o.t_s, count, where="post", color="tab:red")
    w = c.window_s
    t = s.csg_from_s
    while t < s.horizon_s:
        ax.axvline(t, color="0.7", lw=0.6)
        t += w
    ax.axvspan(0, s.csg_from_s, color="0.85", label="CSG unreachable") if s.csg_from_s > 0 else None
    ax.set_xlabel("time, s")
    ax.set_ylabel("UAVs linked to CSG")
    ax.set_ylim(bottom=0)
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    met = "met" if o.csg is not None and o.csg.met else "NOT met"
    ax.set_title(f"CSG link: some UAV linked in every {w:.0f} s window: {met}")
    ax.grid(alpha=0.3)
    return save_figure(fig, path)


def animate_mission(path: Path, o: Outcome, frames: int = 60, progress: Callable[[float], None] | None = None) -> Path:
    """GIF of the UAVs flying their schedules over the map; links to the CSG drawn while they hold."""
    s = o.setup
    sc = s.sc
    fig, ax = figure(8.0, 7.0)
    for ob in sc.obstacles:
        ax.add_patch(MplPolygon(ob.polygon_m, closed=True, facecolor="0.55", edgecolor="0.25", alpha=0.45))
    c = sc.csg
    if c is not None:
        ax.add_patch(Circle((c.x_m, c.y_m), c.range_m, fill=False, ls="--", color="tab:red", alpha=0.5))
        ax.scatter([c.x_m], [c.y_m], marker="^", s=180, color="tab:red", edgecolors="k", zorder=6)
    for k, u in enumerate(o.uav_ids):
        for leg in o.legs[u]:
            ax.plot(leg[:, 0], leg[:, 1], "-", color=colour(k), lw=0.8, alpha=0.35)
    for r in o.final.requests:
        if r.kind != "csg_relay":
            ax.scatter([r.xyz[0]], [r.xyz[1]], marker="D", s=40, facecolors="none", edgecolors="k", lw=0.8)
    w = sc.world
    ax.set_xlim(w.x_min_m, w.x_max_m)
    ax.set_ylim(w.y_min_m, w.y_max_m)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (East), m")
    ax.set_ylabel("y (North), m")
    dots = ax.scatter(
        o.pos[0, :, 0], o.pos[0, :, 1], s=70, c=[colour(k) for k in range(len(o.uav_ids))], edgecolors="k", zorder=7
    )
    (link_lines,) = ax.plot([], [], ":", color="tab:red", lw=1.0)
    title = ax.set_title("")
    idx = np.linspace(0, o.t_s.size - 1, frames).astype(int)
    station = None if c is None else np.array([c.x_m, c.y_m, c.z_m])

    def update(f: int) -> None:
        k = int(idx[f])
        alive = o.alive[k]
        pts = o.pos[k]
        dots.set_offsets(pts[:, :2])
        dots.set_alpha(None)
        dots.set_sizes(np.where(alive, 70.0, 0.0))
        if station is not None and c is not None:
            linked = s.los.linked_to(pts, station, c.range_m) & alive
            xs: list[float] = []
            ys: list[float] = []
            for p in pts[linked]:
                xs += [float(station[0]), float(p[0]), np.nan]
                ys += [float(station[1]), float(p[1]), np.nan]
            link_lines.set_data(xs, ys)
        title.set_text(f"Mission: t = {o.t_s[k]:.0f} s, {int(alive.sum())} UAVs flying")

    return save_gif(fig, update, frames, path, fps=6, progress=progress)
