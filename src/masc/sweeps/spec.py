"""The sweep spec: a base scenario, the parameters to vary, the seeds; and its expansion into runs.

A spec file (YAML, strict: an unknown field is an error naming it)::

    kind: formation              # the toolbox; without ``base``, its default scenario is the base
    base: my-formation.yaml      # or a scenario file (relative to the spec file)
    shorten: true                # the toolbox's short variant of the base (quick runs)
    overrides:                   # fixed changes to the base, for every run (dotted scenario fields)
      duration_s: 60.0
    grid:                        # every combination of these values ...
      comms.loss_prob: [0.0, 0.2, 0.4]
    random:                      # ... times ``samples`` random draws of these (seeded) ...
      samples: 8
      seed: 1
      parameters:
        avoidance.gain: {uniform: [1.0, 5.0]}
    seeds: {start: 100, count: 10}   # ... times every seed (or a list: [1, 2, 3])
    runs: {keep: false, plots: false}

A dotted field names a path in the resolved scenario (``uavs.0.state.x_m``: an integer part indexes a list).
Paths are checked against the base when the spec is loaded; values are checked by the scenario model when each
run starts, so a bad value makes that run fail (recorded in the table), not the sweep.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import Field, model_validator

from masc.core.errors import Problem, ScenarioError
from masc.scenario.base import StrictModel, load_yaml_mapping, parse_scenario
from masc.sim.registry import Toolbox, discover, load_any_scenario

MAX_RUNS = 1_000_000
"""Most runs one spec may expand to (a grid's size multiplies quickly)."""


class SeedRange(StrictModel):
    """Seeds ``start, start + 1, ..., start + count - 1``."""

    start: int = Field(0, ge=0, le=2**62, json_schema_extra={"max_abs": 2**62}, description="First seed")
    count: int = Field(gt=0, le=MAX_RUNS, description="Number of seeds")


class Distribution(StrictModel):
    """How one parameter is drawn: exactly one of the four fields."""

    uniform: tuple[float, float] | None = Field(None, description="Uniform on [low, high]")
    log_uniform: tuple[float, float] | None = Field(None, description="Log-uniform on [low, high], both > 0")
    integers: tuple[int, int] | None = Field(None, description="Uniform integer in [low, high] (both included)")
    choice: list[Any] | None = Field(None, min_length=1, description="One of these values, equally likely")

    @model_validator(mode="after")
    def _exactly_one(self) -> Distribution:
        given = [k for k in ("uniform", "log_uniform", "integers", "choice") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of uniform, log_uniform, integers, choice (got {given or 'none'})")
        for k in ("uniform", "log_uniform", "integers"):
            bounds = getattr(self, k)
            if bounds is not None and not bounds[0] <= bounds[1]:
                raise ValueError(f"{k}: low ({bounds[0]}) must not exceed high ({bounds[1]})")
        if self.log_uniform is not None and self.log_uniform[0] <= 0:
            raise ValueError(f"log_uniform: low must be > 0, got {self.log_uniform[0]}")
        return self

    def draw(self, rng: np.random.Generator) -> Any:
        if self.uniform is not None:
            return float(rng.uniform(*self.uniform))
        if self.log_uniform is not None:
            lo, hi = self.log_uniform
            return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
        if self.integers is not None:
            return int(rng.integers(self.integers[0], self.integers[1], endpoint=True))
        assert self.choice is not None
        return copy.deepcopy(self.choice[int(rng.integers(len(self.choice)))])


class RandomSamples(StrictModel):
    samples: int = Field(gt=0, le=MAX_RUNS, description="Number of random draws")
    seed: int = Field(0, ge=0, le=2**62, json_schema_extra={"max_abs": 2**62}, description="Seed of the draws")
    parameters: dict[str, Distribution] = Field(min_length=1, description="Dotted field -> distribution")


class RunsOutput(StrictModel):
    keep: bool = Field(False, description="Keep each run's folder under OUT/runs/<run>")
    plots: bool = Field(False, description="Draw each kept run's figures (needs keep)")

    @model_validator(mode="after")
    def _plots_need_folders(self) -> RunsOutput:
        if self.plots and not self.keep:
            raise ValueError("plots: a run's figures are only kept with keep: true")
        return self


class SweepSpec(StrictModel):
    """The fields of a sweep spec file (see the module docstring)."""

    name: str = Field("", max_length=1000, description="Free-text label")
    kind: str | None = Field(None, description="Toolbox (its default scenario is the base unless base is given)")
    base: str | None = Field(None, min_length=1, description="Base scenario file, relative to the spec file")
    shorten: bool = Field(False, description="Use the toolbox's short variant of the base")
    overrides: dict[str, Any] = Field(default_factory=dict, description="Dotted field -> value, for every run")
    grid: dict[str, list[Any]] = Field(default_factory=dict, description="Dotted field -> values (all combinations)")
    random: RandomSamples | None = Field(None, description="Seeded random draws of further fields")
    seeds: list[int] | SeedRange = Field(default_factory=lambda: [0], description="Seeds of every parameter set")
    runs: RunsOutput = Field(default_factory=RunsOutput)

    @model_validator(mode="after")
    def _consistent(self) -> SweepSpec:
        if self.kind is None and self.base is None:
            raise ValueError("give kind (its default scenario is the base) or base (a scenario file)")
        for path, values in self.grid.items():
            if not values:
                raise ValueError(f"grid.{path}: needs at least one value")
        shared = sorted(set(self.grid) & set(self.random.parameters if self.random else {}))
        if shared:
            raise ValueError(f"{shared[0]}: is in both grid and random.parameters")
        if isinstance(self.seeds, list):
            if not self.seeds:
                raise ValueError("seeds: needs at least one seed")
            if any(s < 0 for s in self.seeds):
                raise ValueError("seeds: must be >= 0")
            if len(set(self.seeds)) != len(self.seeds):
                raise ValueError("seeds: a seed is listed twice")
        return self

    def seed_list(self) -> list[int]:
        if isinstance(self.seeds, SeedRange):
            return list(range(self.seeds.start, self.seeds.start + self.seeds.count))
        return list(self.seeds)

    def parameter_names(self) -> list[str]:
        return [*self.grid, *(self.random.parameters if self.random else {})]


# ---------------------------------------------------------------- dotted fields


def _split(path: str) -> list[str]:
    return path.split(".")


def check_path(data: Any, path: str) -> str | None:
    """Why ``path`` does not name a field of ``data`` (None when it does)."""
    if not path or any(not part for part in _split(path)):
        return "is not a dotted field name (like comms.loss_prob or uavs.0.state.x_m)"
    cur, walked = data, ""
    for part in _split(path):
        where = f"'{walked}'" if walked else "the scenario"
        if isinstance(cur, dict):
            if part not in cur:
                known = ", ".join(sorted(map(str, cur))[:12])
                return f"is not a field of the scenario: {where} has no {part!r} (it has {known})"
            cur = cur[part]
        elif isinstance(cur, list | tuple):
            if not part.isdigit() or int(part) >= len(cur):
                return f"is not a field of the scenario: {where} is a list of {len(cur)}, {part!r} is no index in it"
            cur = cur[int(part)]
        else:
            return f"is not a field of the scenario: {where} is a value, it has no field {part!r}"
        walked = f"{walked}.{part}" if walked else part
    return None


def set_path(data: dict[str, Any], path: str, value: Any) -> None:
    """Set the field ``path`` of ``data`` (checked by :func:`check_path`; tuples made lists by :func:`_lists`) to
    a copy of ``value``."""
    parts = _split(path)
    cur: Any = data
    for part in parts[:-1]:
        cur = cur[int(part)] if isinstance(cur, list | tuple) else cur[part]
    last = parts[-1]
    if isinstance(cur, list):
        cur[int(last)] = copy.deepcopy(value)
    else:
        cur[last] = copy.deepcopy(value)


def _lists(value: Any) -> Any:
    """The scenario dump with tuples as lists, so that every dotted field can be set."""
    if isinstance(value, dict):
        return {k: _lists(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_lists(v) for v in value]
    return value


def canonical_json(value: Any) -> str:
    """A stable text of a JSON-like value (for hashes): sorted keys, non-finite floats spelled out."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)


def run_key(kind: str, parameters: dict[str, Any], seed: int) -> str:
    """The run's identity in the table: a hash of the toolbox, its parameter values and seed."""
    text = canonical_json({"kind": kind, "parameters": parameters, "seed": seed})
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


# ---------------------------------------------------------------- the loaded sweep


@dataclass(frozen=True)
class RunTask:
    """One run of a sweep, as a worker receives it (plain, picklable data)."""

    index: int
    key: str
    kind: str
    base: dict[str, Any]
    parameters: dict[str, Any]
    seed: int
    keep_dir: str | None = None
    plots: bool = False


@dataclass(frozen=True)
class Sweep:
    """A loaded, checked spec: the toolbox, the resolved base scenario (a dict) and the spec."""

    spec: SweepSpec
    toolbox: Toolbox
    base: dict[str, Any]
    source: str

    @property
    def base_sha256(self) -> str:
        return hashlib.sha256(canonical_json({"kind": self.toolbox.name, "base": self.base}).encode()).hexdigest()

    def parameter_sets(self) -> list[dict[str, Any]]:
        """Every parameter set: the grid's combinations (in the spec's order), each with every random draw."""
        names = list(self.spec.grid)
        points = [dict(zip(names, combo, strict=True)) for combo in itertools.product(*self.spec.grid.values())]
        rnd = self.spec.random
        if rnd is None:
            return points
        rng = np.random.default_rng(rnd.seed)
        draws = [{p: d.draw(rng) for p, d in rnd.parameters.items()} for _ in range(rnd.samples)]
        return [{**point, **draw} for point in points for draw in draws]

    def tasks(self, runs_dir: Path | None = None) -> list[RunTask]:
        """Every run, in a fixed order (parameter sets, then seeds); ``runs_dir``: where kept runs go."""
        out: list[RunTask] = []
        keep = self.spec.runs.keep and runs_dir is not None
        for params in self.parameter_sets():
            for seed in self.spec.seed_list():
                key = run_key(self.toolbox.name, params, seed)
                out.append(
                    RunTask(
                        index=len(out),
                        key=key,
                        kind=self.toolbox.name,
                        base=self.base,
                        parameters=params,
                        seed=seed,
                        keep_dir=str(runs_dir / key) if keep and runs_dir is not None else None,
                        plots=self.spec.runs.plots,
                    )
                )
        return out


def _count(spec: SweepSpec) -> int:
    n = math.prod(len(v) for v in spec.grid.values()) * len(spec.seed_list())
    return n * (spec.random.samples if spec.random else 1)


def _resolve_base(spec: SweepSpec, source: str, spec_dir: Path) -> tuple[Toolbox, Any]:
    toolboxes = discover()
    if spec.base is None:
        if spec.kind not in toolboxes:
            raise ScenarioError.single(source, "kind", f"unknown kind {spec.kind!r} (one of {sorted(toolboxes)})")
        tb = toolboxes[spec.kind]
        return tb, tb.load_default()
    base_path = Path(spec.base) if Path(spec.base).is_absolute() else spec_dir / spec.base
    tb, scenario = load_any_scenario(base_path)
    if spec.kind is not None and spec.kind != tb.name:
        raise ScenarioError.single(
            source, "kind", f"is {spec.kind!r}, but the base {spec.base} is a {tb.name} scenario"
        )
    return tb, scenario


def sweep_from_spec(spec: SweepSpec, source: str = "<sweep>", spec_dir: Path | None = None) -> Sweep:
    """Resolve the base scenario, apply the overrides, check every dotted field; errors name the spec field."""
    tb, scenario = _resolve_base(spec, source, spec_dir or Path.cwd())
    if spec.shorten:
        if tb.shorten is None:
            raise ScenarioError.single(source, "shorten", f"the {tb.name} toolbox has no short variant")
        scenario = tb.shorten(scenario)
    base = _lists(scenario.model_dump())
    problems = []
    for path, value in spec.overrides.items():
        why = check_path(base, path)
        if why:
            problems.append(Problem(source, f"overrides.{path}", why))
        else:
            set_path(base, path, value)
    if problems:
        raise ScenarioError(problems)
    try:
        base = _lists(parse_scenario(base, tb.scenario_model, f"{source}: the base with its overrides").model_dump())
    except ScenarioError as err:
        raise ScenarioError([Problem(source, f"overrides ({p.location})", p.reason) for p in err.problems]) from None
    random_names = list(spec.random.parameters) if spec.random else []
    for section, names in (("grid", list(spec.grid)), ("random.parameters", random_names)):
        for path in names:
            why = "the seed is swept by seeds, not as a parameter" if path == "seed" else check_path(base, path)
            if path == "kind":
                why = "the toolbox cannot be swept (one sweep runs one toolbox)"
            if why:
                problems.append(Problem(source, f"{section}.{path}", why))
    if problems:
        raise ScenarioError(problems)
    n = _count(spec)
    if n > MAX_RUNS:
        raise ScenarioError.single(source, "grid", f"expands to {n:,} runs, over the limit of {MAX_RUNS:,}")
    return Sweep(spec=spec, toolbox=tb, base=base, source=source)


def load_sweep(path: str | Path) -> Sweep:
    """Load and check a sweep spec file; a :class:`ScenarioError` names the file and the field at fault."""
    p = Path(path)
    spec = parse_scenario(load_yaml_mapping(p), SweepSpec, str(p))
    return sweep_from_spec(spec, str(p), p.parent)
