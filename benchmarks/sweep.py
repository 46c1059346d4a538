"""Sweep benchmark (issue 18): 1,000 short runs on 1 and 2 workers, local process pool and Dask LocalCluster.

Run from a checkout::

    PYTHONPATH=src python benchmarks/sweep.py [--runs 1000]

The runs: the short formation scenario cut to 20 simulated seconds (about 30 ms a run), gust strength in
{0.5, 1.0} m/s x 500 seeds (100-599), through the same path as ``masc sweep`` (the registry validates, runs
and publishes each run into a scratch folder; no per-run plots). Each executor is warmed up first (its
workers started and the toolboxes imported): the figures are of the sweep, not of starting Python.

Figures:

* parallel efficiency = T(1 worker) / (2 T(2 workers)), for the local pool and for Dask;
* scheduler overhead per run = (workers x T - sum of the runs' own wall times) / runs: the time a worker
  spends not running a run (queueing, pickling, the round trip to the scheduler, and waiting for a core the
  machine's other work holds), per run; and the same executor's cost of runs that do nothing
  (workers x T / runs), the scheduling cost alone;
* the share of the workers' time spent in runs (sum of run times / (workers x T)), and how much longer a run
  takes on 2 workers than on 1: together they tell an executor's loss from a machine whose cores are busy
  with other work (then efficiency falls with every run slower, at full utilisation);
* identical results: the four tables are the same but for the columns that time the machine.

Targets: efficiency >= 0.9 for both; identical tables; overhead <= 5 ms per run. The machine is shared with
other work (its load average is printed and stored): timings vary with that load.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from masc.core.io import atomic_write_json
from masc.sweeps.engine import run_sweep
from masc.sweeps.executors import DaskCluster, LocalPool
from masc.sweeps.spec import RunTask, SweepSpec, sweep_from_spec
from masc.sweeps.table import Table, is_machine_column

RESULTS = Path(__file__).resolve().parent / "results" / "sweep.json"
EFFICIENCY_TARGET = 0.9
OVERHEAD_TARGET_MS = 5.0


def spec(runs: int) -> SweepSpec:
    return SweepSpec(
        name="benchmark",
        kind="formation",
        shorten=True,
        overrides={"duration_s": 20.0, "formation_start_s": 5.0},
        grid={"wind.gusts.sigma_m_s": [0.5, 1.0]},
        seeds={"start": 100, "count": max(1, runs // 2)},  # type: ignore[arg-type]
    )


def _machine_free(table: Table) -> list[list[str]]:
    columns = [c for c in table.columns() if not is_machine_column(c)]
    return [[row.get(c, "") for c in columns] for row in table.rows]


def empty_run(task: RunTask) -> dict[str, Any]:
    """A run that does nothing: what is left of its time in a sweep is the executor's alone."""
    return {
        "run": task.key,
        "seed": task.seed,
        "status": "ok",
        "error": "",
        "run_s": 0.0,
        "worker": "",
        "parameters": dict(task.parameters),
        "metrics": {},
    }


def scheduling_ms(executor: Any, sweep: Any) -> float:
    """Wall time per run of ``executor`` for runs that do nothing, times its workers: its cost per run."""
    tasks = sweep.tasks()
    started = time.perf_counter()
    n = sum(1 for _ in executor.run(tasks))
    return 1000.0 * executor.workers * (time.perf_counter() - started) / max(1, n)


def _nothing(x: int) -> int:
    return x


def bare_dask_ms(address: str, n: int) -> float:
    """Dask's own cost per task on this machine: ``client.map`` of a function that returns at once, gathered
    (no masc code in it), times the workers: the floor under the sweep's Dask figures."""
    from distributed import Client

    with Client(address, set_as_default=False) as client:
        workers = len(client.scheduler_info(n_workers=-1)["workers"])
        client.gather(client.map(_nothing, range(10), pure=False))
        started = time.perf_counter()
        client.gather(client.map(_nothing, range(n), pure=False))
        return 1000.0 * workers * (time.perf_counter() - started) / n


def measure(name: str, executor: Any, sweep: Any, out: Path) -> dict[str, Any]:
    executor.warm_up()
    fn = executor.fn
    executor.fn = empty_run
    empty_ms = scheduling_ms(executor, sweep)
    executor.fn = fn
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    outcome = run_sweep(sweep, out, executor, summary=False)
    wall = time.perf_counter() - started
    table = Table.read_csv(outcome.table_path)
    run_s = [float(r["run_s"]) for r in table.rows if r["run_s"]]
    busy = sum(run_s)
    workers = executor.workers
    overhead_ms = 1000.0 * max(0.0, workers * wall - busy) / max(1, len(table))
    figures = {
        "executor": name,
        "workers": workers,
        "runs": outcome.done,
        "failed": outcome.failed,
        "wall_s": wall,
        "runs_per_s": outcome.done / wall,
        "mean_run_ms": 1000.0 * busy / max(1, len(run_s)),
        "overhead_ms_per_run": overhead_ms,
        "worker_utilisation": busy / (workers * wall),
        "empty_run_ms": empty_ms,
        "load_average_before": load_before,
        "load_average_after": os.getloadavg()[0],
    }
    print(
        f"  {name:<6} {workers} worker(s): {outcome.done} runs in {wall:6.1f} s ({figures['runs_per_s']:5.1f}/s), "
        f"run {figures['mean_run_ms']:5.1f} ms, overhead {overhead_ms:5.2f} ms/run (empty runs {empty_ms:4.2f} ms), "
        f"{outcome.failed} failed, "
        f"load {load_before:.2f} -> {figures['load_average_after']:.2f}",
        flush=True,
    )
    figures["_table"] = _machine_free(table)
    return figures


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=1000, help="Runs per measurement (default 1000)")
    args = parser.parse_args()
    from distributed import LocalCluster

    sweep = sweep_from_spec(spec(args.runs), "benchmarks/sweep.py")
    print(f"sweep benchmark: {len(sweep.tasks())} formation runs of 20 simulated s; {os.cpu_count()} cores")
    print("  (the machine is shared and loaded by other work: wall times below depend on that load)")
    results: dict[str, dict[str, Any]] = {}
    bare: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="masc-bench-sweep-") as scratch:
        for workers in (1, 2):
            pool = LocalPool(workers)
            try:
                results[f"local-{workers}"] = measure("local", pool, sweep, Path(scratch) / f"local-{workers}")
            finally:
                pool.close()
        for workers in (1, 2):
            with LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
            ) as cluster:
                bare[f"dask-{workers}"] = bare_dask_ms(cluster.scheduler_address, len(sweep.tasks()))
                print(f"  bare Dask, {workers} worker(s): {bare[f'dask-{workers}']:.2f} ms a task", flush=True)
                dask = DaskCluster(cluster.scheduler_address)
                try:
                    results[f"dask-{workers}"] = measure("dask", dask, sweep, Path(scratch) / f"dask-{workers}")
                finally:
                    dask.close()
    tables = {k: v.pop("_table") for k, v in results.items()}
    identical = all(t == tables["local-1"] for t in tables.values())
    eff = {kind: results[f"{kind}-1"]["wall_s"] / (2.0 * results[f"{kind}-2"]["wall_s"]) for kind in ("local", "dask")}
    overhead = {k: v["overhead_ms_per_run"] for k, v in results.items()}
    empty = {k: v["empty_run_ms"] for k, v in results.items()}
    util = {k: v["worker_utilisation"] for k, v in results.items()}
    slowdown = {
        kind: results[f"{kind}-2"]["mean_run_ms"] / results[f"{kind}-1"]["mean_run_ms"] for kind in ("local", "dask")
    }
    print("figures (shared, loaded machine):")
    for kind in ("local", "dask"):
        ok = "meets" if eff[kind] >= EFFICIENCY_TARGET else "MISSES"
        print(
            f"  parallel efficiency, {kind:<5} 2 vs 1 workers: {eff[kind]:.3f} ({ok} the target >= {EFFICIENCY_TARGET})"
        )
    print(
        "  share of the workers' time spent in runs: "
        + ", ".join(f"{k} {v:.3f}" for k, v in util.items())
        + "; a run on 2 workers takes "
        + ", ".join(f"{k} {v:.2f}x" for k, v in slowdown.items())
        + " its time on 1 (the cores the machine's other work holds)"
    )
    worst = max(overhead.values())
    ok = "meets" if worst <= OVERHEAD_TARGET_MS else "MISSES"
    print(
        f"  scheduler overhead per run: worst {worst:.2f} ms ({ok} the target <= {OVERHEAD_TARGET_MS} ms); "
        + ", ".join(f"{k} {v:.2f}" for k, v in overhead.items())
    )
    print("  cost of an empty run: " + ", ".join(f"{k} {v:.2f} ms" for k, v in empty.items()))
    print("  bare Dask (client.map of a no-op): " + ", ".join(f"{k} {v:.2f} ms" for k, v in bare.items()))
    print(f"  identical results across the four executors: {identical}")
    atomic_write_json(
        RESULTS,
        {
            "benchmark": "sweep",
            "runs": len(sweep.tasks()),
            "scenario": "formation, shortened, 20 simulated s; gusts 0.5 / 1.0 m/s x seeds 100-",
            "machine": {
                "cores": os.cpu_count(),
                "python": platform.python_version(),
                "note": "shared machine under load from other work; timings depend on that load",
            },
            "measurements": results,
            "parallel_efficiency": eff,
            "overhead_ms_per_run": overhead,
            "empty_run_ms": empty,
            "worker_utilisation": util,
            "run_time_2_vs_1_workers": slowdown,
            "bare_dask_task_ms": bare,
            "identical_results": identical,
            "targets": {"parallel_efficiency": EFFICIENCY_TARGET, "overhead_ms_per_run": OVERHEAD_TARGET_MS},
            "met": {
                "parallel_efficiency_local": eff["local"] >= EFFICIENCY_TARGET,
                "parallel_efficiency_dask": eff["dask"] >= EFFICIENCY_TARGET,
                "overhead": worst <= OVERHEAD_TARGET_MS,
                "identical_results": identical,
            },
        },
    )
    print(f"wrote {RESULTS}")
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
