"""Coverage, search, formation and CBBA tasking, every agent its own process: the in-process results; a killed
agent fails."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import threading
from typing import Any

import numpy as np
import pytest

pytest.importorskip("zenoh")

from masc.coverage.runner import simulate as simulate_coverage  # noqa: E402
from masc.formation.runner import simulate as simulate_formation  # noqa: E402
from masc.scenario.coverage import CoverageScenario  # noqa: E402
from masc.search.runner import simulate as simulate_search  # noqa: E402
from masc.sim.registry import discover, is_timing_metric, load_packaged_scenario  # noqa: E402
from masc.tasking.toolbox import solve as solve_tasking  # noqa: E402
from masc.transports import keys, wire  # noqa: E402
from masc.transports.session import join_session, resolve_listen  # noqa: E402


def _hosted(scenario: Any, transport: str, **zenoh: Any) -> Any:
    runtime = scenario.runtime.model_copy(update={"transport": transport})
    if zenoh:
        runtime = runtime.model_copy(update={"zenoh": runtime.zenoh.model_copy(update=zenoh)})
    return scenario.model_copy(update={"runtime": runtime})


def _run_figures(metrics: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in metrics.items() if not is_timing_metric(k)}


def _small_coverage(n: int, horizon_s: float) -> CoverageScenario:
    sc = load_packaged_scenario("coverage-matlab.yaml", CoverageScenario)
    return sc.model_copy(update={"n_uavs": n, "horizon_s": horizon_s, "grid_cell_m": 0.05})


def test_coverage_over_zenoh_gives_the_in_process_series_and_metrics() -> None:
    sc = _small_coverage(3, 40.0)
    ref = simulate_coverage(_hosted(sc, "inprocess"))
    got = simulate_coverage(_hosted(sc, "zenoh"))
    for name, series in ref.arrays().items():
        np.testing.assert_array_equal(got.arrays()[name], series, err_msg=name)
    assert _run_figures(got.metrics) == _run_figures(ref.metrics)
    assert got.metrics["lost_agents"] == []
    assert mp.active_children() == []


def test_search_over_zenoh_gives_the_in_process_series_and_metrics() -> None:
    tb = discover()["search"]
    sc = tb.shorten(tb.load_default()).model_copy(update={"duration_s": 120.0})
    ref = simulate_search(_hosted(sc, "inprocess"))
    got = simulate_search(_hosted(sc, "zenoh"))
    for name, series in ref.series.items():
        np.testing.assert_array_equal(got.series[name], series, err_msg=name)
    assert _run_figures(got.metrics) == _run_figures(ref.metrics)
    assert mp.active_children() == []


def test_formation_over_zenoh_gives_the_in_process_series_and_metrics() -> None:
    tb = discover()["formation"]
    sc = tb.shorten(tb.load_default()).model_copy(update={"duration_s": 150.0})
    ref = simulate_formation(_hosted(sc, "inprocess"))
    got = simulate_formation(_hosted(sc, "zenoh"))
    for name, series in ref.arrays.items():
        np.testing.assert_array_equal(got.arrays[name], series, err_msg=name)
    assert _run_figures(got.metrics) == _run_figures(ref.metrics)
    assert mp.active_children() == []


def test_a_killed_coverage_agent_process_is_a_uav_failure_and_the_run_completes() -> None:
    """An outside program follows the telemetry of agent 1 and kills that agent's process at step 15."""
    listen = resolve_listen("tcp/127.0.0.1:0")
    sc = _hosted(_small_coverage(4, 60.0), "zenoh", listen=listen, run_id="killtest")
    killed: dict[str, int] = {}
    done = threading.Event()

    def on_telemetry(sample: Any) -> None:
        tel = wire.decode(sample.payload.to_bytes())
        if tel.k >= 15 and not killed:
            for proc in mp.active_children():
                if proc.name == "masc-agent-1" and proc.pid is not None:
                    killed["k"] = tel.k
                    os.kill(proc.pid, signal.SIGKILL)
            done.set()

    outside = join_session(listen)
    try:
        sub = outside.declare_subscriber(keys.telemetry("killtest", 1), on_telemetry)
        res = simulate_coverage(sc)
        sub.undeclare()
    finally:
        outside.close()
    assert done.is_set() and "k" in killed
    assert res.t[-1] == pytest.approx(60.0)  # the run completed
    lost = res.metrics["lost_agents"]
    assert [x["uav"] for x in lost] == [1] and "exited with code -9" in lost[0]["reason"]
    assert lost[0]["t_s"] >= killed["k"] * sc.dt_s
    assert res.alive[0].all() and res.alive[-1].tolist() == [True, False, True, True]
    # the failure gets the recovery figures of a scheduled one
    assert [r["uav"] for r in res.metrics["recovery_time_s"]] == [1]
    assert mp.active_children() == []


def test_cbba_over_zenoh_gives_the_in_process_plan_rounds_and_messages() -> None:
    # every CBBA agent node its own process, over lossy links: the paths, times, rounds and counts of the nodes
    # in process, and those of the vectorised engine, which the in-process default picks
    tb = discover()["tasking"]
    sc = tb.load_default()
    sc = sc.model_copy(update={"network": sc.network.model_copy(update={"loss_prob": 0.3})})
    _prob, fast = solve_tasking(_hosted(sc, "inprocess"))
    _prob, got = solve_tasking(_hosted(sc, "zenoh"))
    assert got.paths == fast.paths and got.times == fast.times
    assert (got.rounds, got.messages, got.deliveries) == (fast.rounds, fast.messages, fast.deliveries)
    assert got.bytes_sent == fast.bytes_sent
    assert got.converged and got.changes_per_round == fast.changes_per_round
    assert mp.active_children() == []
