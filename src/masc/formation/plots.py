"""Figures of a formation run: trajectories, formation error, separation, commands against limits, animation."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.patches import Circle

from masc.core.units import DEG
from masc.formation.metrics import CONVERGED_M
from masc.scenario.formation import FormationScenario
from masc.sim.plotting import colour, figure, save_figure, save_gif
from masc.vehicles.limits import FixedWingLimits


def _save(
    fig: Any,
    path: Path,
    *,
    left: float,
    right: float,
    bottom: float,
    top: float,
    wspace: float | None = None,
    hspace: float | None = None,
) -> Path:
    """Lay the figure out with fixed margins (inches) and save it: no second layout pass for a tight bounding
    box (a third of the plotting time), and zlib's fastest level (a tenth). Titles are placed with ``y=1.0``
    for the same reason (matplotlib otherwise measures every tick label to place them)."""
    w, h = fig.get_size_inches()
    fig.subplots_adjust(
        left=left / w,
        right=1.0 - right / w,
        bottom=bottom / h,
        top=1.0 - top / h,
        wspace=wspace,
        hspace=hspace,
    )
    return save_figure(fig, path, tight=False, compress_level=1)


def _label(i: int, leader: int) -> str:
    return f"UAV{i + 1} (leader)" if i == leader else f"UAV{i + 1}"


def _events(ax: Any, s: FormationScenario, t_end: float) -> None:
    ax.axvline(s.formation_start_s, color="k", ls=":", lw=1, label="formation start")
    for k, sh in enumerate(s.shapes):
        if 0 < sh.start_s < t_end and sh.start_s > s.formation_start_s:
            ax.axvline(
                sh.start_s,
                color="tab:purple",
                ls="--",
                lw=1,
                label="shape switch" if k == 1 else None,
            )
            ax.text(
                sh.start_s,
                1.0,
                f" {sh.name}",
                transform=ax.get_xaxis_transform(),
                va="top",
                fontsize=8,
                color="tab:purple",
            )


def _turn_spans(ax: Any, t: np.ndarray, turning: np.ndarray) -> None:
    edges = np.flatnonzero(np.diff(turning.astype(int)))
    starts = [t[e + 1] for e in edges if turning[e + 1]]
    ends = [t[e + 1] for e in edges if not turning[e + 1]]
    if turning[0]:
        starts = [t[0], *starts]
    if turning[-1]:
        ends = [*ends, t[-1]]
    for j, (a, b) in enumerate(zip(starts, ends, strict=False)):
        ax.axvspan(a, b, color="0.9", zorder=0, label="leader turning" if j == 0 else None)


def trajectories(a: dict[str, np.ndarray], s: FormationScenario, path: Path) -> Path:
    """Ground tracks (left) and positions in the leader's frame (right: right/forward of the leader)."""
    pos = a["position"]
    t = a["t"]
    lead = s.leader_index
    fig, (ax, bx) = figure(14.0, 7.5, ncols=2, gridspec_kw={"width_ratios": [1.0, 1.1]})
    marks = np.arange(0, len(t), max(1, len(t) // 12))
    for i in range(pos.shape[1]):
        lw = 2.6 if i == lead else 1.2
        ax.plot(
            pos[:, i, 0],
            pos[:, i, 1],
            color=colour(i),
            lw=lw,
            label=_label(i, lead),
            zorder=3 if i == lead else 2,
            alpha=0.8 if i == lead else 1.0,
        )
        ax.plot(pos[marks, i, 0], pos[marks, i, 1], "o", ms=4, color=colour(i))
        ax.plot(pos[0, i, 0], pos[0, i, 1], "s", ms=7, color=colour(i), mec="k")
        ax.plot(pos[-1, i, 0], pos[-1, i, 1], "^", ms=9, color=colour(i), mec="k")
    for k in marks[1:]:
        ax.annotate(
            f"{t[k]:.0f} s",
            (pos[k, lead, 0], pos[k, lead, 1]),
            fontsize=7,
            color="0.3",
            xytext=(6, -4),
            textcoords="offset points",
        )
    ax.set_xlabel("East (m)")
    ax.set_ylabel("North (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.set_title("Ground tracks (square: start, triangle: end)", fontsize=10, y=1.0)
    ax.legend(loc="best", fontsize=8)

    vel = a["ground_velocity"]
    chi = np.arctan2(vel[:, lead, 0], vel[:, lead, 1])
    rel = pos[:, :, :2] - pos[:, lead : lead + 1, :2]
    c, sn = np.cos(chi)[:, None], np.sin(chi)[:, None]
    right = rel[:, :, 0] * c - rel[:, :, 1] * sn
    fwd = rel[:, :, 0] * sn + rel[:, :, 1] * c
    k0 = int(np.searchsorted(t, s.formation_start_s))
    for i in range(pos.shape[1]):
        bx.plot(right[k0:, i], fwd[k0:, i], color=colour(i), lw=1.0, label=_label(i, lead))
        bx.plot(right[0, i], fwd[0, i], "s", ms=7, color=colour(i), mec="k")
    markers = ("o", "D", "P", "X", "*")
    for j, sh in enumerate(s.shapes):
        offs = np.asarray(sh.offsets) * s.spacing_m
        rel_off = offs - offs[lead]
        bx.plot(
            rel_off[:, 0],
            rel_off[:, 1],
            markers[j % len(markers)],
            ms=13,
            mfc="none",
            mec="k",
            mew=1.2,
            label=f"slots from {sh.start_s:.0f} s ({sh.name})",
        )
    bx.add_patch(Circle((0, 0), s.r_a_m, fill=False, color="tab:red", lw=1))
    bx.set_xlabel("right of leader (m)")
    bx.set_ylabel("ahead of leader (m)")
    bx.set_aspect("equal", adjustable="datalim")
    bx.grid(alpha=0.3)
    bx.set_title("Paths in the leader's frame after formation start (red circle: Ra)", fontsize=10, y=1.0)
    bx.legend(loc="best", fontsize=8)
    return _save(fig, path, left=0.9, right=0.2, bottom=0.6, top=0.4, wspace=0.14)


def formation_error(a: dict[str, np.ndarray], s: FormationScenario, path: Path) -> Path:
    t, err = a["t"], a["error_m"]
    fig, ax = figure(10, 5)
    _turn_spans(ax, t, a["turning"])
    for i in range(err.shape[1]):
        if i == s.leader_index:
            continue
        ax.semilogy(t, np.maximum(err[:, i], 1e-2), color=colour(i), lw=1.2, label=f"UAV{i + 1} error")
    ax.axhline(CONVERGED_M, color="tab:red", ls="--", lw=1, label=f"{CONVERGED_M:.0f} m (converged)")
    _events(ax, s, float(t[-1]))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance to slot (m, log scale)")
    ax.set_ylim(1e-2, max(500.0, float(err.max()) * 1.5))
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Formation error per follower", y=1.0)
    return _save(fig, path, left=0.8, right=0.2, bottom=0.6, top=0.45)


def separation(a: dict[str, np.ndarray], s: FormationScenario, path: Path) -> Path:
    t, dist = a["t"], a["pair_distance_m"]
    n = a["position"].shape[1]
    fig, ax = figure(10, 5)
    pairs = list(zip(*np.triu_indices(n, 1), strict=True))
    for k, (i, j) in enumerate(pairs[:12]):
        ax.plot(t, dist[:, k], lw=1.1, color=colour(k), label=f"UAV{i + 1}-UAV{j + 1}")
    ax.axhline(s.r_a_m, color="tab:red", lw=1.5, label=f"Ra = {s.r_a_m:g} m")
    ax.axhline(
        s.avoidance.activation_m,
        color="tab:orange",
        ls=":",
        lw=1,
        label=f"avoidance acts below {s.avoidance.activation_m:g} m (predicted)",
    )
    _events(ax, s, float(t[-1]))
    ax.set_ylim(0, max(3 * s.spacing_m, 1.1 * float(np.percentile(dist, 95)) if dist.size else 1.0))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("separation (m)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8, ncol=2, framealpha=0.9)
    ax.set_title(f"Pairwise separation (min {float(a['min_separation_m'].min()):.1f} m)", y=1.0)
    return _save(fig, path, left=0.8, right=0.2, bottom=0.6, top=0.45)


def commands(a: dict[str, np.ndarray], s: FormationScenario, limits: FixedWingLimits, path: Path) -> Path:
    t, cmd = a["t"], a["command"]
    n = cmd.shape[1]
    fig, axes = figure(10, 9, nrows=4, sharex=True)
    dt = np.diff(t)
    yaw_rate_cmd = np.diff(np.unwrap(cmd[:, :, 2], axis=0), axis=0) / dt[:, None] / DEG
    yaw_rate = np.diff(np.unwrap(a["yaw"], axis=0), axis=0) / dt[:, None] / DEG
    accel = np.diff(a["airspeed"], axis=0) / dt[:, None]
    for i in range(n):
        axes[0].plot(t[:-1], cmd[:-1, i, 0], color=colour(i), lw=0.9, label=_label(i, s.leader_index))
        axes[1].plot(t[1:], yaw_rate[:, i], color=colour(i), lw=0.9)
        axes[1].plot(t[1:], yaw_rate_cmd[:, i], color=colour(i), lw=0.5, ls=":", alpha=0.6)
        axes[2].plot(t[1:], accel[:, i], color=colour(i), lw=0.9)
        axes[3].plot(t, a["bank"][:, i] / DEG, color=colour(i), lw=0.9)
    for ax, lo, hi in (
        (axes[0], limits.v_min_m_s, limits.v_max_m_s),
        (axes[1], -limits.yaw_rate_max_deg_s, limits.yaw_rate_max_deg_s),
        (axes[2], -limits.a_max_m_s2, limits.a_max_m_s2),
        (axes[3], -limits.bank_max_deg, limits.bank_max_deg),
    ):
        ax.axhline(lo, color="tab:red", ls="--", lw=1)
        ax.axhline(hi, color="tab:red", ls="--", lw=1)
        ax.grid(alpha=0.3)
        ax.set_ylim(lo - 0.15 * (hi - lo), hi + 0.15 * (hi - lo))
    axes[0].set_ylabel("airspeed cmd (m/s)")
    axes[1].set_ylabel("yaw rate (deg/s)\n(dotted: command)")
    axes[2].set_ylabel("forward accel (m/s²)")
    axes[3].set_ylabel("bank (deg)")
    axes[3].set_xlabel("time (s)")
    axes[0].legend(loc="upper right", fontsize=8, ncol=min(n, 4))
    axes[0].set_title("Commands and response against the envelope (red: limits)", y=1.0)
    return _save(fig, path, left=1.0, right=0.2, bottom=0.6, top=0.45, hspace=0.25)


def animation(
    a: dict[str, np.ndarray],
    s: FormationScenario,
    path: Path,
    frames: int = 90,
    progress: Callable[[float], None] | None = None,
) -> Path:
    """GIF of the formation seen from the leader (East/North relative to the leader), with trails."""
    pos = a["position"]
    t = a["t"]
    lead = s.leader_index
    rel = pos[:, :, :2] - pos[:, lead : lead + 1, :2]
    idx = np.linspace(0, len(t) - 1, frames).astype(int)
    fig, ax = figure(6, 6)
    lim = max(2.5 * s.spacing_m, float(np.percentile(np.abs(rel), 98)) * 1.1)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("East of leader (m)")
    ax.set_ylabel("North of leader (m)")
    n = pos.shape[1]
    trails = [ax.plot([], [], color=colour(i), lw=1)[0] for i in range(n)]
    dots = [ax.plot([], [], "o", color=colour(i), ms=9, label=_label(i, lead))[0] for i in range(n)]
    circles = [ax.add_patch(Circle((0, 0), s.r_a_m, fill=False, color=colour(i), lw=0.8)) for i in range(n)]
    title = ax.set_title("")
    ax.legend(loc="upper right", fontsize=8)

    def update(f: int) -> None:
        k = idx[f]
        k0 = max(0, k - 120)
        for i in range(n):
            trails[i].set_data(rel[k0 : k + 1, i, 0], rel[k0 : k + 1, i, 1])
            dots[i].set_data([rel[k, i, 0]], [rel[k, i, 1]])
            circles[i].center = (rel[k, i, 0], rel[k, i, 1])
        title.set_text(f"t = {t[k]:.0f} s")

    return save_gif(fig, update, frames, path, fps=10, progress=progress, animated=[*trails, *dots, *circles, title])
