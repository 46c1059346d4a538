"""Wiring of the distributed target search (seed Part IV) to the CLI, the demo and the UI."""

from __future__ import annotations

from typing import Any

from masc.scenario.search import SearchScenario
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder


def run(scenario: SearchScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    """Simulate, write time series and plots, return the metrics."""
    from masc.search import plots
    from masc.search.runner import simulate

    options.report("simulate", 0.0)
    res = simulate(scenario, progress=options.stage("simulate"), keep_frames=options.animate)
    folder.save_timeseries(res.series)
    if options.plots:
        done = options.steps("plots", 3)
        done(0)
        plots.plot_map(res, folder.path("search_map.png"))
        done(1)
        plots.plot_snapshots(res, folder.path("probability_snapshots.png"))
        done(2)
        plots.plot_found(res, folder.path("found_vs_time.png"))
        done(3)
    if options.animate:
        options.report("animation", 0.0)
        plots.animate(res, folder.path("search.gif"), progress=options.stage("animation"))
    return res.metrics


def shorten(scenario: SearchScenario) -> SearchScenario:
    """A few seconds of run time: a 600 m square, 2 UAVs, 2 targets, at most 4 simulated minutes."""
    region = scenario.region.model_copy(
        update={
            "outer": [(0.0, 0.0), (600.0, 0.0), (600.0, 600.0), (0.0, 600.0)],
            "holes": [],
            "no_fly": [],
            "buildings": [],
        }
    )
    uavs = scenario.uavs.model_copy(
        update={"count": 2, "starts": None, "cameras": None, "airspeed_m_s": scenario.envelope.v_max_m_s}
    )
    targets = scenario.targets.model_copy(update={"count": 2, "positions": None})
    return scenario.model_copy(update={"region": region, "uavs": uavs, "targets": targets, "duration_s": 240.0})


TOOLBOX = Toolbox(
    name="search",
    title="Distributed target search",
    order=4,
    scenario_model=SearchScenario,
    run=run,
    default_scenario="search.yaml",
    summary_keys=(
        "t_all_found_s",
        "found",
        "targets",
        "false_declarations",
        "min_separation_m",
        "limit_violations",
        "bytes_per_uav_per_s",
        "wall_time_s",
    ),
    shorten=shorten,
)
