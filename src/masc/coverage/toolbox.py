"""Wiring of the air-net coverage toolbox to the run loop, the run folder and the CLI."""

from __future__ import annotations

from typing import Any

from masc.coverage import plots
from masc.coverage.runner import simulate
from masc.scenario.coverage import CoverageScenario
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder


def run(scenario: CoverageScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    """Simulate, write ``timeseries.npz``, the figures (and the GIF with ``--animate``); return metrics."""
    res = simulate(scenario, progress=options.progress)
    folder.save_timeseries(res.arrays())
    if options.plots:
        done = options.steps("plots", 3)
        done(0)
        plots.plot_snapshots(scenario, res, folder.path("coverage_snapshots.png"))
        done(1)
        plots.plot_trajectories(scenario, res, folder.path("trajectories.png"))
        done(2)
        plots.plot_coverage(scenario, res, folder.path("coverage_vs_time.png"))
        done(3)
    if options.animate:
        options.report("animation", 0.0)
        plots.animate(scenario, res, folder.path("coverage.gif"), progress=options.stage("animation"))
    return res.metrics


def shorten(scenario: CoverageScenario) -> CoverageScenario:
    """A few seconds of run time: 60 s (matlab mode: 60 steps), coarser grid, failures kept if early."""
    horizon = 60.0 if scenario.mode == "fixed_wing" else 60.0 * scenario.dt_s
    fails = [f for f in scenario.failures if f.t_s < horizon]
    return scenario.model_copy(
        update={"horizon_s": horizon, "failures": fails, "grid_cell_m": scenario.grid_cell_m * 2}
    )


TOOLBOX = Toolbox(
    name="coverage",
    title="Distributed air-net coverage",
    order=5,
    scenario_model=CoverageScenario,
    run=run,
    default_scenario="coverage.yaml",
    summary_keys=(
        "t95_s",
        "t95_held_s",
        "t99_s",
        "t99_held_s",
        "mean_coverage_300_600",
        "final_coverage",
        "connected_fraction",
        "connected_by_phase",
        "min_lambda2",
        "recovery_time_s",
        "limit_violations",
    ),
    shorten=shorten,
)
