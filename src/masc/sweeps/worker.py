"""One run of a sweep, as a worker process executes it: never raises, always returns its table row.

Runs go through the toolbox registry (:func:`masc.sim.registry.execute`), like ``masc <toolbox> run``: the
scenario is validated, run and its run folder published. A run the spec does not keep is published into a
private temporary folder that is removed afterwards.
"""

from __future__ import annotations

import copy
import os
import tempfile
import time
import traceback
from pathlib import Path
from typing import Any

import numpy as np

from masc.core.errors import MascError
from masc.scenario.base import parse_scenario
from masc.sim.registry import RunOptions, discover, execute
from masc.sweeps.spec import RunTask, set_path

ERROR_MAX_CHARS = 2000
"""An error message in the table is cut to this length (a validation error can list many fields)."""


def flatten_metrics(metrics: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Every scalar metric (numbers, booleans, text, None), nested mappings as dotted names; lists are not
    scalars and are left out (they stay in a kept run's metrics.json)."""
    out: dict[str, Any] = {}
    for name, value in metrics.items():
        key = f"{prefix}{name}"
        if isinstance(value, dict):
            out.update(flatten_metrics(value, f"{key}."))
        elif isinstance(value, np.bool_ | bool):
            out[key] = bool(value)
        elif isinstance(value, np.integer | int):
            out[key] = int(value)
        elif isinstance(value, np.floating | float):
            out[key] = float(value)
        elif value is None or isinstance(value, str):
            out[key] = value
    return out


def _describe(err: BaseException) -> str:
    """One line: the exception and where it was raised (the innermost frame), for a bug report."""
    frames = traceback.extract_tb(err.__traceback__)
    where = f" (at {Path(frames[-1].filename).name}:{frames[-1].lineno})" if frames else ""
    return f"{type(err).__name__}: {err}{where}"


def run_one(task: RunTask) -> dict[str, Any]:
    """Run ``task``; its row: run, seed, status (ok / failed), error, run_s, worker, parameters, metrics."""
    started = time.perf_counter()
    status, error = "ok", ""
    metrics: dict[str, Any] = {}
    try:
        tb = discover()[task.kind]
        data = copy.deepcopy(task.base)
        for path, value in task.parameters.items():
            set_path(data, path, value)
        scenario = parse_scenario(data, tb.scenario_model, "parameters")
        options = RunOptions(seed=task.seed, plots=task.plots)
        if task.keep_dir is not None:
            _, metrics = execute(tb, scenario, task.keep_dir, options)
        else:
            with tempfile.TemporaryDirectory(prefix="masc-sweep-run-") as scratch:
                _, metrics = execute(tb, scenario, Path(scratch) / "run", options)
    except MascError as err:  # a bad parameter value, an unwritable kept-run folder: the user's to fix
        status, error = "failed", str(err).replace("\n", "; ")
    except Exception as err:  # a run that crashed is one failed row, never the end of the sweep
        status, error = "failed", _describe(err)
    return {
        "run": task.key,
        "seed": task.seed,
        "status": status,
        "error": error[:ERROR_MAX_CHARS],
        "run_s": time.perf_counter() - started,
        "worker": f"{os.uname().nodename}:{os.getpid()}",
        "parameters": dict(task.parameters),
        "metrics": flatten_metrics(metrics),
    }
