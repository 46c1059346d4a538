"""Runs started from the UI: :func:`masc.sim.registry.execute` in a worker thread, exactly as the CLI calls it.

A :class:`RunJob` holds what the page polls: its stages with their progress (as the run reports them through
:data:`~masc.sim.registry.StageProgressFn`), state, error, the published run folder and its metrics. One run
executes at a time in the server (the plotting back-end and the two-core machines this runs on are not helped
by parallel runs); a second one waits, shown as "queued". The UI computes nothing: everything it later shows
is read back from the run folder.
"""

from __future__ import annotations

import datetime as dt
import logging
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from masc.core.errors import MascError
from masc.scenario.base import ScenarioBase
from masc.sim.registry import RunOptions, Toolbox, execute

log = logging.getLogger(__name__)
_RUN_LOCK = threading.Lock()


def exclusive() -> threading.Lock:
    """The lock a run holds while it computes and plots (one at a time in the server); other faces of the
    server that plot (the USARSim page's run folder) take it too."""
    return _RUN_LOCK


def new_run_dir(runs_root: Path, toolbox: str, label: str = "ui") -> Path:
    """A fresh run folder path ``<runs_root>/<toolbox>/<label>-<UTC timestamp>`` (suffixed when taken)."""
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%d-%H%M%S")
    base = runs_root / toolbox / f"{label}-{stamp}"
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


@dataclass
class StageState:
    """One stage of a run as the page shows it: its share done (None: busy, share unknown) and its times."""

    name: str
    fraction: float | None = 0.0
    started: float = 0.0
    finished: float = 0.0

    @property
    def done(self) -> bool:
        return self.finished > 0.0

    @property
    def elapsed_s(self) -> float:
        return (self.finished or time.perf_counter()) - self.started


@dataclass
class RunJob:
    """One toolbox run in a worker thread."""

    toolbox: Toolbox
    scenario: ScenarioBase
    out_dir: Path
    animate: bool = True
    seed: int | None = None
    state: str = "new"  # new -> queued -> running -> done | failed
    fraction: float = 0.0
    error: str | None = None
    folder: Path | None = None
    metrics: dict[str, Any] = field(default_factory=dict)
    started: float = 0.0
    finished: float = 0.0
    stages: list[StageState] = field(default_factory=list)
    _thread: threading.Thread | None = None

    def start(self) -> RunJob:
        self.state = "queued"
        self._thread = threading.Thread(target=self._work, name=f"masc-ui-{self.toolbox.name}", daemon=True)
        self._thread.start()
        return self

    @property
    def active(self) -> bool:
        return self.state in {"queued", "running"}

    @property
    def elapsed_s(self) -> float:
        if not self.started:
            return 0.0
        return (self.finished or time.perf_counter()) - self.started

    def wait(self, timeout: float | None = None) -> bool:
        """Block until finished (for tests and scripts); True when done or failed."""
        if self._thread is not None:
            self._thread.join(timeout)
        return not self.active

    @property
    def stage(self) -> StageState | None:
        """The stage running now (the last reported), or None before the first report."""
        return self.stages[-1] if self.stages else None

    def _progress(self, stage: str, fraction: float | None) -> None:
        """The run's :data:`~masc.sim.registry.StageProgressFn` (called from the worker thread)."""
        now = time.perf_counter()
        current = self.stage
        if current is None or current.name != stage:
            if current is not None and not current.done:
                current.fraction, current.finished = 1.0, now
            self.stages = [*self.stages, StageState(stage, fraction, started=now)]
            current = self.stages[-1]
        current.fraction = None if fraction is None else min(1.0, max(0.0, float(fraction)))
        if current.fraction is not None and current.fraction >= 1.0 and not current.done:
            current.finished = now
        self.fraction = current.fraction if current.fraction is not None else self.fraction

    def _work(self) -> None:
        with _RUN_LOCK:
            self.state = "running"
            self.started = time.perf_counter()
            try:
                options = RunOptions(seed=self.seed, animate=self.animate, progress=self._progress)
                self.folder, self.metrics = execute(self.toolbox, self.scenario, self.out_dir, options)
                self.fraction = 1.0
                if self.stage is not None and not self.stage.done:
                    self.stage.fraction, self.stage.finished = 1.0, time.perf_counter()
                self.state = "done"
            except MascError as err:
                self.error = str(err)
                self.state = "failed"
            except Exception as err:  # a bug in a toolbox: keep the server alive, show it, log the traceback
                log.exception("run of %s failed", self.toolbox.name)
                self.error = f"internal error in the {self.toolbox.name} run: {type(err).__name__}: {err}"
                self.state = "failed"
            finally:
                self.finished = time.perf_counter()
