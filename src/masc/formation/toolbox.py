"""The formation toolbox as the CLI, the demo and the UI see it."""

from __future__ import annotations

from typing import Any

from masc.formation import plots
from masc.formation.runner import simulate
from masc.scenario.formation import FormationScenario, ShapeSegment, YawSegment
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder

TIMESERIES_KEYS = (
    "t",
    "state",
    "command",
    "position",
    "ground_velocity",
    "airspeed",
    "yaw",
    "bank",
    "gamma",
    "wind",
    "saturation",
    "turning",
    "error_m",
    "min_separation_m",
    "pair_distance_m",
)


def run(scenario: FormationScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    """Simulate, then write timeseries.npz and the plots (and the GIF with ``options.animate``)."""
    result = simulate(scenario, progress=options.progress)
    a = result.arrays
    folder.save_timeseries({k: a[k] for k in TIMESERIES_KEYS})
    if options.plots:
        done = options.steps("plots", 4)
        done(0)
        plots.trajectories(a, scenario, folder.path("trajectories.png"))
        done(1)
        plots.formation_error(a, scenario, folder.path("formation_error.png"))
        done(2)
        plots.separation(a, scenario, folder.path("separation.png"))
        done(3)
        plots.commands(a, scenario, result.limits, folder.path("commands.png"))
        done(4)
    if options.animate:
        options.report("animation", 0.0)
        plots.animation(a, scenario, folder.path("formation.gif"), progress=options.stage("animation"))
    return result.metrics


def shorten(scenario: FormationScenario) -> FormationScenario:
    """A 400 s variant (about a second of run time): followers start 10x closer to their slots' line, the
    formation starts at 20 s, the leader turns at 0.8 deg/s during 150-210 s, the second shape from 260 s."""
    shapes = list(scenario.shapes)
    second = shapes[1] if len(shapes) > 1 else shapes[0]
    lead = scenario.uavs[scenario.leader_index].state
    uavs = [
        u.model_copy(update={"state": u.state.model_copy(update={"y_m": lead.y_m + 0.1 * (u.state.y_m - lead.y_m)})})
        for u in scenario.uavs
    ]
    return scenario.model_copy(
        update={
            "duration_s": 400.0,
            "formation_start_s": 20.0,
            "uavs": uavs,
            "shapes": [
                ShapeSegment(start_s=0.0, name=shapes[0].name, offsets=shapes[0].offsets),
                ShapeSegment(start_s=260.0, name=second.name, offsets=second.offsets),
            ],
            "leader_yaw": [
                YawSegment(start_s=0.0),
                YawSegment(start_s=150.0, rate_deg_s=0.8),
                YawSegment(start_s=210.0, yaw_deg=48.0),
            ],
        }
    )


TOOLBOX = Toolbox(
    name="formation",
    title="Formation control of fixed-wing UAVs",
    order=1,
    scenario_model=FormationScenario,
    run=run,
    default_scenario="formation.yaml",
    summary_keys=("rms_error_m", "convergence_time_s", "min_separation_m", "limit_violations", "realtime_factor"),
    shorten=shorten,
    cli_module="masc.cli.formation",
)
