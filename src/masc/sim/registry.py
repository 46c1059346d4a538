"""What a toolbox is to the rest of the product, and the one way to run one.

A toolbox package ``masc.<name>`` that has a module ``toolbox`` exposing ``TOOLBOX`` is discovered by the
CLI, the demo and the UI; nothing else needs editing to add one. :func:`execute` is the only code that
creates a run folder for a toolbox run: resolved scenario, meta, metrics, then an atomic commit.
"""

from __future__ import annotations

import importlib
import importlib.resources
import importlib.util
import pkgutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from masc.core.errors import ScenarioError
from masc.scenario.base import ScenarioBase, dump_yaml, load_yaml_mapping, parse_scenario
from masc.sim.runfolder import RunFolder

ProgressFn = Callable[[float], None]
"""``progress(fraction)``: the completed share (0..1) of one piece of work (a loop, a video, a GIF)."""

StageProgressFn = Callable[[str, float | None], None]
"""``progress(stage, fraction)``: how a run reports its work to the face that started it.

``stage`` names the work being done now; the common names are :data:`STAGES` (``simulate``, ``metrics``,
``plots``, ``animation``), a toolbox adds its own where they say more (``planning``, ``detect and track``,
``geolocation``). ``fraction`` is the completed share of that stage (0..1), or None when the stage cannot
tell how far it is (it is running; the face shows it busy, with its elapsed time). Stages are reported in the
order they run; a stage ends when the next one is reported (or with fraction 1.0). The library only calls
the function it is given: the faces (``cli/``, ``ui/``) draw it.
"""

STAGES = ("simulate", "metrics", "plots", "animation")

TIMING_KEYS = frozenset({"wall_time_s", "cpu_time_s", "realtime_factor", "speedup_vs_real_time", "fps"})
"""Metrics that measure the machine rather than the run (with every key ending in one of TIMING_SUFFIXES)."""
TIMING_SUFFIXES = ("_ms", "_ms_cpu", "_fps", "_fps_cpu")


def is_timing_metric(name: str) -> bool:
    """Whether metric ``name`` measures the machine (differs between two runs of one seed) rather than the run."""
    return name in TIMING_KEYS or name.endswith(TIMING_SUFFIXES)


@dataclass(frozen=True)
class RunOptions:
    """How to run: a seed that overrides the scenario's, whether to animate, a stage progress callback,
    ``force``: when the output folder is not ours to replace, write the run to a fresh timestamped sibling
    instead (see :func:`masc.sim.runfolder.resolve_output`), and ``plots``: whether to draw the run's figures
    (a sweep of many runs wants the metrics and time series only; drawing is most of a short run's time)."""

    seed: int | None = None
    animate: bool = False
    progress: StageProgressFn | None = None
    force: bool = False
    plots: bool = True

    def report(self, stage: str, fraction: float | None = 0.0) -> None:
        """Report ``stage`` at ``fraction`` (None: running, share unknown); nothing without a callback."""
        if self.progress is not None:
            self.progress(stage, None if fraction is None else min(1.0, max(0.0, float(fraction))))

    def stage(self, stage: str) -> ProgressFn | None:
        """A fraction callback for the work of one stage (a loop's or a GIF's ``progress``), or None."""
        if self.progress is None:
            return None
        return lambda fraction: self.report(stage, fraction)

    def steps(self, stage: str, n: int) -> Callable[[int], None]:
        """``done(k)`` reports ``stage`` at ``k / n`` (``done(0)`` at its start): for a stage of ``n`` pieces."""
        return lambda k: self.report(stage, k / max(1, n))


RunFn = Callable[[Any, RunFolder, RunOptions], dict[str, Any]]
"""``(scenario, run_folder, options) -> metrics``: simulate, write artefacts into the folder, return metrics."""


@dataclass(frozen=True)
class Toolbox:
    """A toolbox as the faces see it.

    Attributes
    ----------
    name : CLI group and scenario ``kind`` (``formation``, ``tasking``, ...)
    title : human title
    order : position in the demo and the UI
    scenario_model : pydantic model of its scenario
    run : the run function
    default_scenario : file name of the default scenario in ``masc/scenarios``
    summary_keys : metrics shown in the demo's summary table
    shorten : returns a short variant of a scenario (tests, ``masc demo --quick``)
    cli_module : module with ``register(app: typer.Typer)`` adding extra commands, or None
    standard_run_command : whether ``masc <name> run [SCENARIO]`` is generated
    """

    name: str
    title: str
    order: int
    scenario_model: type[ScenarioBase]
    run: RunFn
    default_scenario: str
    summary_keys: tuple[str, ...] = ()
    shorten: Callable[[Any], Any] | None = None
    cli_module: str | None = None
    standard_run_command: bool = True
    extra: dict[str, Any] = field(default_factory=dict)

    def load_default(self) -> ScenarioBase:
        return load_packaged_scenario(self.default_scenario, self.scenario_model)

    def load(self, path: str | Path | None) -> ScenarioBase:
        """The scenario in ``path`` (checked to be of this toolbox's kind), or the default."""
        if path is None:
            return self.load_default()
        data = load_yaml_mapping(path)
        kind = data.get("kind", self.name)
        if not isinstance(kind, str):
            raise ScenarioError.single(str(path), "kind", f"must be a toolbox name, got a {type(kind).__name__}")
        if kind != self.name:
            raise ScenarioError.single(str(path), "kind", f"is {kind!r}, but this command runs {self.name!r}")
        return parse_scenario({"kind": self.name, **data}, self.scenario_model, str(path))


def scenario_resource(file_name: str) -> Path:
    return Path(str(importlib.resources.files("masc") / "scenarios" / file_name))


def load_packaged_scenario(file_name: str, model: type[ScenarioBase]) -> ScenarioBase:
    path = scenario_resource(file_name)
    return parse_scenario(load_yaml_mapping(path), model, f"masc/scenarios/{file_name}")


_CACHE: dict[str, Toolbox] | None = None


def discover() -> dict[str, Toolbox]:
    """Every installed toolbox by name, in ``order``."""
    global _CACHE
    if _CACHE is None:
        import masc

        found: list[Toolbox] = []
        for info in pkgutil.iter_modules(masc.__path__):
            if not info.ispkg or importlib.util.find_spec(f"masc.{info.name}.toolbox") is None:
                continue
            tb = importlib.import_module(f"masc.{info.name}.toolbox").TOOLBOX
            found.append(tb)
        _CACHE = {tb.name: tb for tb in sorted(found, key=lambda t: (t.order, t.name))}
    return dict(_CACHE)


def load_any_scenario(path: str | Path) -> tuple[Toolbox, ScenarioBase]:
    """Load a scenario file of any toolbox, dispatching on its ``kind`` field."""
    data = load_yaml_mapping(path)
    kind = data.get("kind")
    toolboxes = discover()
    if kind is None:
        raise ScenarioError.single(str(path), "kind", f"required field is missing (one of {sorted(toolboxes)})")
    if not isinstance(kind, str):
        raise ScenarioError.single(
            str(path), "kind", f"must be a toolbox name (one of {sorted(toolboxes)}), got a {type(kind).__name__}"
        )
    if kind not in toolboxes:
        raise ScenarioError.single(str(path), "kind", f"unknown kind {kind!r} (one of {sorted(toolboxes)})")
    tb = toolboxes[kind]
    return tb, parse_scenario(data, tb.scenario_model, str(path))


def revalidate(scenario: ScenarioBase, seed: int | None = None, source: str = "<scenario>") -> ScenarioBase:
    """``scenario`` validated anew (optionally with another seed); a :class:`ScenarioError` names the fields."""
    data = scenario.model_dump()
    if seed is not None:
        data["seed"] = seed
    return parse_scenario(data, type(scenario), source if seed is None else f"{source} (seed {seed})")


def execute(
    toolbox: Toolbox, scenario: ScenarioBase, out_dir: str | Path, options: RunOptions | None = None
) -> tuple[Path, dict[str, Any]]:
    """Run ``scenario`` and publish its run folder at ``out_dir``; returns (folder, metrics).

    The scenario is validated again (with the seed override) whatever way it was built: a library caller's
    ``model_copy(update=...)`` or ``model_construct`` skips pydantic, and a bad value must not reach a run.
    Raises :class:`~masc.core.errors.ScenarioError` or :class:`~masc.core.errors.OutputError` before any work.
    """
    options = options or RunOptions()
    scenario = revalidate(scenario, seed=options.seed)
    with RunFolder(out_dir, force=options.force) as folder:
        folder.path("scenario.yaml").write_text(dump_yaml(scenario), encoding="utf-8")
        folder.write_meta(toolbox.name, scenario.seed)
        started = time.perf_counter()
        metrics = dict(toolbox.run(scenario, folder, options))
        metrics.setdefault("wall_time_s", time.perf_counter() - started)
        folder.write_json("metrics.json", metrics)
        return folder.commit(), metrics
