"""The figure of a mission flown over MAVLink: the tracks, the task points, each loss of separation ringed."""

from __future__ import annotations

from pathlib import Path

from masc.bridges.mavlink.fly import FlightPlan, FlightResult
from masc.sim.plotting import colour, figure, mark_separation_losses, save_figure


def plot_paths(path: Path, plan: FlightPlan, flown: FlightResult, radius_m: float, late_tolerance_s: float) -> Path:
    """Top view (x East, y North): each UAV's track, its start (square), its task points (o reached in the
    window, x not) and the losses of separation (pairs closer than ``radius_m``)."""
    fig, ax = figure(8.5, 7.5)
    for k, (u, rep) in enumerate(zip(plan.uavs, flown.reports, strict=True)):
        c = colour(k)
        if flown.xyz_m.shape[0]:
            ax.plot(flown.xyz_m[:, k, 0], flown.xyz_m[:, k, 1], "-", color=c, lw=1.0, alpha=0.8, label=f"UAV{u.uav_id}")
        ax.plot(u.start_xyz_m[0], u.start_xyz_m[1], "s", color=c, ms=7, mec="k")
        for o in rep.outcomes:
            ok = o.reached(late_tolerance_s)
            ax.plot(o.task.xyz_m[0], o.task.xyz_m[1], "o" if ok else "x", color=c, ms=7, mec="k")
    mark_separation_losses(ax, flown.separation_losses, radius_m, flown.safety.get("separation_violations"))
    s = flown.safety
    sep = s.get("min_separation_m")
    ax.set_title(
        f"Flown over MAVLink: min separation {sep if sep is None else round(sep, 1)} m, "
        f"{s.get('geofence_violation_s', 0.0):g} s outside the geofence"
    )
    ax.set_xlabel("x East (m)")
    ax.set_ylabel("y North (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
    return save_figure(fig, path)
