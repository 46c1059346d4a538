"""Base models and the YAML loader.

Every scenario model derives from :class:`ScenarioBase`: unknown keys are errors (``extra="forbid"``), units
are in field names, defaults equal the seed's values, and ``kind`` names the toolbox. Loading never raises a
pydantic or YAML exception to the user: it raises one :class:`~masc.core.errors.ScenarioError` that lists
every problem as ``file: field.path: reason``.

Numbers: every number of every field of every model (also inside tuples, lists and dicts) is checked by one
validator of :class:`StrictModel`: finite, and of magnitude at most :data:`~masc.scenario.limits.MAX_ABS`.
A field may allow infinity (meaning "unlimited") with ``json_schema_extra={"allow_inf": True}`` and a wider
magnitude with ``{"max_abs": X}``.

YAML: files are at most :data:`MAX_YAML_BYTES`, nested at most :data:`MAX_YAML_DEPTH` deep, expand (with
their aliases) to at most :data:`MAX_YAML_NODES` nodes, and hold no key twice in one mapping.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, ClassVar, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator, model_validator

from masc.core.errors import Problem, ScenarioError
from masc.scenario.limits import MAX_ABS

MAX_YAML_BYTES = 5 * 1024 * 1024
MAX_YAML_DEPTH = 40
MAX_YAML_NODES = 1_000_000


def _bad_number(value: Any, allow_inf: bool, max_abs: float, where: str = "") -> str | None:
    """Why some number inside ``value`` is not acceptable (None when all are)."""
    if isinstance(value, bool) or value is None or isinstance(value, str | BaseModel):
        return None
    if isinstance(value, int | float):
        x = float(value) if not isinstance(value, int) or abs(value) < 2**1023 else math.inf
        at = f" (at {where})" if where else ""
        if math.isnan(x):
            return f"must be a number, got NaN{at}"
        if math.isinf(x):
            if allow_inf and isinstance(value, float):
                return None
            return f"must be finite, got {value if isinstance(value, float) else 'a huge integer'}{at}"
        if abs(x) > max_abs:
            return f"{value:.6g} is out of range: numbers are limited to +-{max_abs:.0e}{at}"
        return None
    if isinstance(value, list | tuple):
        for i, item in enumerate(value):
            why = _bad_number(item, allow_inf, max_abs, f"{where}[{i}]")
            if why:
                return why
    elif isinstance(value, dict):
        for k, item in value.items():
            why = _bad_number(k, False, max_abs, f"{where}[key {k!r}]") or _bad_number(
                item, allow_inf, max_abs, f"{where}[{k!r}]"
            )
            if why:
                return why
    return None


class StrictModel(BaseModel):
    """A model that rejects unknown fields, validates defaults and assignments, and bounds every number."""

    model_config = ConfigDict(extra="forbid", validate_default=True, validate_assignment=True)
    moved_fields: ClassVar[dict[str, str]] = {}
    """Fields that have a new home: old name -> where it is spelled now (the error names both)."""

    @model_validator(mode="before")
    @classmethod
    def _no_moved_fields(cls, data: Any) -> Any:
        if isinstance(data, dict):
            for old, new in cls.moved_fields.items():
                if old in data:
                    raise ValueError(f"{old!r} has moved: set {new} instead")
        return data

    @field_validator("*", mode="after")
    @classmethod
    def _finite_and_bounded(cls, value: Any, info: ValidationInfo) -> Any:
        field = cls.model_fields.get(info.field_name or "")
        extra = field.json_schema_extra if field is not None and isinstance(field.json_schema_extra, dict) else {}
        max_abs = extra.get("max_abs", MAX_ABS)
        why = _bad_number(value, bool(extra.get("allow_inf")), float(max_abs))  # type: ignore[arg-type]
        if why:
            raise ValueError(why)
        return value


class ScenarioBase(StrictModel):
    """Fields every scenario has."""

    kind: str = Field(description="Toolbox this scenario is for")
    name: str = Field("", max_length=1000, description="Free-text label of the scenario")
    seed: int = Field(
        0, ge=0, le=2**63 - 1, json_schema_extra={"max_abs": 2**63 - 1}, description="Seed of every random generator"
    )


M = TypeVar("M", bound=BaseModel)


def _location(loc: tuple[int | str, ...]) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def validation_problems(err: ValidationError, source: str) -> list[Problem]:
    """One :class:`Problem` per pydantic error, naming the field path."""
    problems = []
    for e in err.errors():
        reason = e["msg"]
        location = _location(tuple(e["loc"]))
        if e["type"] == "extra_forbidden":
            reason = "unknown field (check the spelling; see `masc schema` for the allowed fields)"
        elif e["type"] == "missing":
            reason = "required field is missing"
        elif e["type"] == "value_error":
            # our own check's words, without pydantic's "Value error, " prefix; a check of the whole scenario
            # names its fields itself, so "(top level)" would only stand in the way
            reason = reason.removeprefix("Value error, ")
            if not e["loc"]:
                location = ""
        problems.append(Problem(source, location, reason))
    return problems


def parse_scenario(data: Any, model: type[M], source: str = "<scenario>") -> M:
    """Validate a mapping against ``model``; raise :class:`ScenarioError` naming ``source`` and fields."""
    if not isinstance(data, dict):
        raise ScenarioError.single(source, "", f"expected a mapping of fields, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise ScenarioError(validation_problems(err, source)) from None


_FastSafeLoader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present


class _StrictLoader(_FastSafeLoader):  # type: ignore[valid-type, misc]
    """The safe loader, refusing a key given twice in one mapping (YAML says keys are unique; PyYAML keeps the
    last one silently)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    first = seen.get(key)
                except TypeError:
                    raise yaml.constructor.ConstructorError(
                        None, None, "a mapping key must be a plain value, not a list or mapping", key_node.start_mark
                    ) from None
                if first is not None:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r} (first given on line {first + 1})", key_node.start_mark
                    )
                seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep)


def _check_structure(text: str, source: str) -> None:
    """Refuse YAML nested too deep or expanding (through aliases) to too many nodes, before building it.

    The event parser is iterative, so this pass itself cannot exhaust the stack or memory.
    """
    depth, total = 0, 0
    open_nodes: list[tuple[str | None, int]] = []  # (anchor, expanded node count so far)
    sizes: dict[str, int] = {}
    for ev in yaml.parse(text, Loader=_StrictLoader):
        line = f"line {ev.start_mark.line + 1}" if ev.start_mark is not None else ""
        n = 0
        if isinstance(ev, yaml.SequenceStartEvent | yaml.MappingStartEvent):
            depth += 1
            if depth > MAX_YAML_DEPTH:
                raise ScenarioError.single(source, line, f"nested more than {MAX_YAML_DEPTH} levels deep")
            open_nodes.append((ev.anchor, 1))
            total += 1
        elif isinstance(ev, yaml.SequenceEndEvent | yaml.MappingEndEvent):
            depth -= 1
            anchor, n = open_nodes.pop()
            if anchor is not None:
                sizes[anchor] = n
        elif isinstance(ev, yaml.ScalarEvent):
            n = 1
            total += 1
            if ev.anchor is not None:
                sizes[ev.anchor] = 1
        elif isinstance(ev, yaml.AliasEvent):
            if ev.anchor in {a for a, _ in open_nodes}:
                raise ScenarioError.single(source, line, f"alias *{ev.anchor} refers to a node that contains it")
            n = sizes.get(ev.anchor or "", 1)
            total += n
        if total > MAX_YAML_NODES:
            raise ScenarioError.single(
                source, line, f"expands to more than {MAX_YAML_NODES:,} values (through its aliases)"
            )
        if n and open_nodes and not isinstance(ev, yaml.SequenceStartEvent | yaml.MappingStartEvent):
            anchor, count = open_nodes[-1]
            open_nodes[-1] = (anchor, count + n)


def load_yaml_mapping(path: str | Path) -> dict[str, Any]:
    """Read a YAML file that must hold a mapping; errors name the file (and line for syntax errors)."""
    p = Path(path)
    if not p.is_file():
        raise ScenarioError.single(str(p), "", "file not found")
    try:
        size = p.stat().st_size
        if size > MAX_YAML_BYTES:
            raise ScenarioError.single(str(p), "", f"is {size:,} bytes, over the limit of {MAX_YAML_BYTES:,} bytes")
        text = p.read_text(encoding="utf-8")
        _check_structure(text, str(p))
        data = yaml.load(text, Loader=_StrictLoader)  # noqa: S506 (a SafeLoader)
    except OSError as err:
        raise ScenarioError.single(str(p), "", f"cannot be read ({err.strerror})") from None
    except UnicodeDecodeError:
        raise ScenarioError.single(str(p), "", "not a UTF-8 text file") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = (getattr(err, "problem", None) or str(err)).splitlines()[0]
        label = "YAML error" if isinstance(err, yaml.constructor.ConstructorError) else "YAML syntax error"
        raise ScenarioError.single(str(p), where, f"{label}: {problem}") from None
    if not isinstance(data, dict):
        raise ScenarioError.single(str(p), "", "expected a YAML mapping of scenario fields at the top level")
    return data


def load_scenario_file(path: str | Path, model: type[M]) -> M:
    return parse_scenario(load_yaml_mapping(path), model, str(path))


_FastSafeDumper: type[yaml.SafeDumper] = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml when present


def dump_yaml(model: BaseModel) -> str:
    """The resolved scenario as YAML (every default filled in).

    libyaml's emitter when present: the same text as PyYAML's (checked on every shipped scenario), five times
    faster, which is half the time of a short run in a sweep."""
    return yaml.dump(model.model_dump(mode="json"), Dumper=_FastSafeDumper, sort_keys=False)


def polygon_problem(
    points: list[tuple[float, float]], holes: list[list[tuple[float, float]]] | None = None
) -> str | None:
    """Why ``points`` (with ``holes``) is not a simple polygon of positive area (None when it is)."""
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    if len(points) < 3:
        return "a polygon needs at least 3 vertices"
    if any(len(h) < 3 for h in holes or []):
        return "a hole needs at least 3 vertices"
    poly = Polygon(points, holes=holes or None)
    if not poly.is_valid:
        return f"is not a simple polygon ({explain_validity(poly)})"
    if poly.area <= 0:
        return "has no area"
    return None


def bbox_cells(points: list[tuple[float, float]], cell: float) -> float:
    """Cells of side ``cell`` covering the bounding box of ``points`` (a float: it may be astronomical)."""
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    return (math.floor((max(xs) - min(xs)) / cell) + 1.0) * (math.floor((max(ys) - min(ys)) / cell) + 1.0)
