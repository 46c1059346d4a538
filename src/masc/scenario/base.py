"""Base models and the YAML loader.

Every scenario model derives from :class:`ScenarioBase`: unknown keys are errors (``extra="forbid"``), units
are in field names, defaults equal the seed's values, and ``kind`` names the toolbox. Loading never raises a
pydantic or YAML exception to the user: it raises one :class:`~masc.core.errors.ScenarioError` that lists
every problem as ``file: field.path: reason``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from masc.core.errors import Problem, ScenarioError


class StrictModel(BaseModel):
    """A model that rejects unknown fields and validates defaults and assignments."""

    model_config = ConfigDict(extra="forbid", validate_default=True, validate_assignment=True)


class ScenarioBase(StrictModel):
    """Fields every scenario has."""

    kind: str = Field(description="Toolbox this scenario is for")
    name: str = Field("", description="Free-text label of the scenario")
    seed: int = Field(0, ge=0, description="Seed of every random generator of the run")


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
        if e["type"] == "extra_forbidden":
            reason = "unknown field (check the spelling; see `masc schema` for the allowed fields)"
        elif e["type"] == "missing":
            reason = "required field is missing"
        problems.append(Problem(source, _location(tuple(e["loc"])), reason))
    return problems


def parse_scenario(data: Any, model: type[M], source: str = "<scenario>") -> M:
    """Validate a mapping against ``model``; raise :class:`ScenarioError` naming ``source`` and fields."""
    if not isinstance(data, dict):
        raise ScenarioError.single(source, "", f"expected a mapping of fields, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise ScenarioError(validation_problems(err, source)) from None


def load_yaml_mapping(path: str | Path) -> dict[str, Any]:
    """Read a YAML file that must hold a mapping; errors name the file (and line for syntax errors)."""
    p = Path(path)
    if not p.is_file():
        raise ScenarioError.single(str(p), "", "file not found")
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise ScenarioError.single(str(p), "", "not a UTF-8 text file") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(err, "problem", None) or str(err)
        raise ScenarioError.single(str(p), where, f"YAML syntax error: {problem}") from None
    if not isinstance(data, dict):
        raise ScenarioError.single(str(p), "", "expected a YAML mapping of scenario fields at the top level")
    return data


def load_scenario_file(path: str | Path, model: type[M]) -> M:
    return parse_scenario(load_yaml_mapping(path), model, str(path))


def dump_yaml(model: BaseModel) -> str:
    """The resolved scenario as YAML (every default filled in)."""
    return yaml.safe_dump(model.model_dump(mode="json"), sort_keys=False)
