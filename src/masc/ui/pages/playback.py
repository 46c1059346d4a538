"""Search and Coverage pages: the main parameters, Run with progress, then the recorded frames with a time
slider (maps, Voronoi cells, sensing circles, trajectories, as the toolbox draws them) and the metrics."""

from __future__ import annotations

from masc.sim.registry import Toolbox
from masc.ui import components as c
from masc.ui.context import UiConfig
from masc.ui.pages.standard import standard_page

SEARCH_MAIN = (
    "uavs.count",
    "targets.count",
    "targets.motion",
    "planning.planner",
    "planning.fusion",
    "sensing.pd",
    "sensing.pf",
    "comms.range_m",
    "comms.loss_prob",
    "duration_s",
    "region.cell_m",
    "stop_when_all_found",
    "seed",
)
SEARCH_PLOTS = {
    "search_map.png": "Map: every UAV's track over the geodesic Voronoi cells at the end, targets found",
    "probability_snapshots.png": "Target probability map of UAV 0 at moments of the search",
    "found_vs_time.png": "Targets found, free cells resolved and map entropy against time",
}
COVERAGE_PLOTS = {
    "coverage_snapshots.png": "Air-net at moments of the run: communication circles, Voronoi cells, links",
    "coverage_vs_time.png": "Area covered and algebraic connectivity (lambda_2) against time",
    "trajectories.png": "Trajectories of the UAVs (o start, square end, X failed)",
}
COVERAGE_MAIN = (
    "mode",
    "n_uavs",
    "coverage_radius_m",
    "comms.range_m",
    "speed_m_s",
    "turn_rate_max_deg_s",
    "horizon_s",
    "comms.loss_prob",
    "failures",
    "seed",
)


def search_page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    standard_page(
        config,
        tb,
        run,
        editor=c.MainParamsEditor(config, tb, SEARCH_MAIN),
        plot_titles=SEARCH_PLOTS,
        gif_titles={"search.gif": "Search: probability map, UAVs, Voronoi cells and tracks"},
        subtitle="Set the main parameters, Run, then step through the recorded maps with the time "
        "slider; the metrics and plots are read from the run folder.",
    )


def coverage_page(config: UiConfig, tb: Toolbox, run: str | None) -> None:
    standard_page(
        config,
        tb,
        run,
        editor=c.MainParamsEditor(config, tb, COVERAGE_MAIN),
        plot_titles=COVERAGE_PLOTS,
        gif_titles={"coverage.gif": "Coverage: UAVs, communication circles, Voronoi cells and links"},
        subtitle="Set the main parameters, Run, then step through the recorded air-net with the time "
        "slider; the metrics and plots are read from the run folder.",
    )
