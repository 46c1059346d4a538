"""A scenario's parameter form, generated from its pydantic JSON schema.

:func:`form_fields` walks the JSON schema of a scenario model together with the current values and yields one
:class:`FieldSpec` per editable leaf: numbers, integers, booleans, choices (``enum``/``Literal``) and strings get
their own input; lists, matrices, mappings and unions are edited as one line of YAML. :func:`apply_form`
writes the edited values back into the nested mapping and :func:`validate_form` validates the result with the
*same* pydantic model the CLI uses, so the form can never accept what ``masc validate`` would refuse. Problems
come back as :class:`~masc.core.errors.Problem` objects whose ``location`` is the dotted field path.

Nothing here imports NiceGUI: the page only renders the specs.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any, Literal

import yaml
from pydantic import BaseModel

from masc.core.errors import Problem, ScenarioError
from masc.scenario.base import ScenarioBase, parse_scenario

FieldKind = Literal["number", "integer", "boolean", "enum", "string", "yaml"]
Path_ = tuple[str | int, ...]

HIDDEN_FIELDS = {"kind"}


@dataclass
class FieldSpec:
    """One input of the form."""

    path: Path_
    kind: FieldKind
    title: str
    description: str = ""
    options: list[Any] = field(default_factory=list)
    minimum: float | None = None
    maximum: float | None = None
    nullable: bool = False

    @property
    def key(self) -> str:
        """Dotted path as pydantic reports it (``leader.gain``, ``agents[0].x``)."""
        return location_of(self.path)

    @property
    def group(self) -> str:
        """Dotted path of the enclosing object ('' for top-level fields)."""
        return location_of(self.path[:-1])


def location_of(path: Path_) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def get_path(data: Any, path: Path_) -> Any:
    for part in path:
        data = data[part]
    return data


def set_path(data: Any, path: Path_, value: Any) -> None:
    for part in path[:-1]:
        data = data[part]
    data[path[-1]] = value


def _resolve(schema: dict[str, Any], defs: dict[str, Any]) -> dict[str, Any]:
    """Follow ``$ref`` and single-element ``allOf`` (pydantic's way of attaching a description to a ref)."""
    seen = 0
    while seen < 20:
        seen += 1
        if "$ref" in schema:
            ref = schema["$ref"].split("/")[-1]
            extra = {k: v for k, v in schema.items() if k != "$ref"}
            schema = {**defs.get(ref, {}), **extra}
        elif "allOf" in schema and len(schema["allOf"]) == 1:
            extra = {k: v for k, v in schema.items() if k != "allOf"}
            schema = {**schema["allOf"][0], **extra}
        else:
            break
    return schema


def _leaf_kind(schema: dict[str, Any]) -> FieldKind | None:
    if "enum" in schema or "const" in schema:
        return "enum"
    t = schema.get("type")
    if t == "number":
        return "number"
    if t == "integer":
        return "integer"
    if t == "boolean":
        return "boolean"
    if t == "string":
        return "string"
    return None


def _walk(schema: dict[str, Any], value: Any, path: Path_, defs: dict[str, Any], out: list[FieldSpec]) -> None:
    schema = _resolve(schema, defs)
    title = str(path[-1]) if path else ""
    desc = str(schema.get("description", ""))
    nullable = False
    if "anyOf" in schema:
        options = [_resolve(s, defs) for s in schema["anyOf"]]
        non_null = [s for s in options if s.get("type") != "null"]
        nullable = len(non_null) < len(options)
        if len(non_null) == 1:
            inner = {**non_null[0], **{k: v for k, v in schema.items() if k not in {"anyOf", "default"}}}
            schema = _resolve(inner, defs)
        else:
            out.append(FieldSpec(path, "yaml", title, desc, nullable=nullable))
            return
    if schema.get("type") == "object" and "properties" in schema and isinstance(value, dict):
        for name, sub in schema["properties"].items():
            if not path and name in HIDDEN_FIELDS:
                continue
            if name in value:
                _walk(sub, value[name], (*path, name), defs, out)
        return
    kind = _leaf_kind(schema)
    if kind is None or (value is None and not nullable and kind != "string"):
        out.append(FieldSpec(path, "yaml", title, desc, nullable=nullable))
        return
    options = list(schema.get("enum", [schema["const"]] if "const" in schema else []))
    low = schema.get("minimum", schema.get("exclusiveMinimum"))
    high = schema.get("maximum", schema.get("exclusiveMaximum"))
    out.append(FieldSpec(path, kind, title, desc, options, low, high, nullable))


def form_fields(model: type[BaseModel], values: dict[str, Any]) -> list[FieldSpec]:
    """The form of ``model`` for the current ``values`` (``model_dump(mode="json")`` of a scenario)."""
    schema = model.model_json_schema()
    out: list[FieldSpec] = []
    _walk(schema, values, (), schema.get("$defs", {}), out)
    return out


def display_value(spec: FieldSpec, value: Any) -> Any:
    """The value as its input shows it (YAML text for structured values)."""
    if spec.kind == "yaml":
        return yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=10_000).strip()
    return value


def parse_input(spec: FieldSpec, raw: Any) -> Any:
    """An input's raw value back to data; raises ValueError with a reason."""
    if spec.kind == "yaml":
        text = "" if raw is None else str(raw)
        if not text.strip():
            return None
        try:
            return yaml.safe_load(text)
        except yaml.YAMLError as err:
            raise ValueError(f"YAML syntax error: {getattr(err, 'problem', None) or err}") from None
    if spec.kind == "string":
        return None if (raw is None or raw == "") and spec.nullable else ("" if raw is None else str(raw))
    if raw is None or raw == "":
        return None
    if spec.kind == "integer" and isinstance(raw, float) and raw.is_integer():
        return int(raw)
    return raw


def apply_form(
    base: dict[str, Any], fields: list[FieldSpec], raw: dict[str, Any]
) -> tuple[dict[str, Any], list[Problem]]:
    """``base`` with the inputs' raw values (by :attr:`FieldSpec.key`) written in; plus parse problems."""
    data = copy.deepcopy(base)
    problems: list[Problem] = []
    for spec in fields:
        if spec.key not in raw:
            continue
        try:
            set_path(data, spec.path, parse_input(spec, raw[spec.key]))
        except ValueError as err:
            problems.append(Problem("form", spec.key, str(err)))
    return data, problems


def validate_form(
    model: type[ScenarioBase], base: dict[str, Any], fields: list[FieldSpec], raw: dict[str, Any], source: str = "form"
) -> tuple[ScenarioBase | None, list[Problem]]:
    """Apply the inputs to ``base`` and validate with ``model``: (scenario, []) or (None, problems)."""
    data, problems = apply_form(base, fields, raw)
    if problems:
        return None, problems
    try:
        return parse_scenario(data, model, source), []
    except ScenarioError as err:
        return None, list(err.problems)


def problems_by_field(fields: list[FieldSpec], problems: list[Problem]) -> dict[str, list[str]]:
    """Each problem attached to the form field it names (the closest enclosing field), '' for the rest."""
    keys = sorted((f.key for f in fields), key=len, reverse=True)
    out: dict[str, list[str]] = {}
    for p in problems:
        loc = p.location
        match = next((k for k in keys if loc == k or loc.startswith(k + ".") or loc.startswith(k + "[")), "")
        if not match:
            out.setdefault("", []).append(str(p))
        else:
            out.setdefault(match, []).append(p.reason if loc == match else f"{loc}: {p.reason}")
    return out
