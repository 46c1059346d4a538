"""A scenario's parameter form, generated from its pydantic JSON schema.

:func:`form_fields` walks the JSON schema of a scenario model together with the current values and yields one
:class:`FieldSpec` per editable leaf:

* numbers, integers, booleans, choices (``enum``/``Literal``) and strings get their own input;
* a list of objects whose fields are scalars (one level of nested objects is flattened, ``state.x_m``) is a
  ``table`` (one row per item, one column per field; rows can be added and removed);
* a list of lists of numbers (``Kf``, ``Kv``) is a ``matrix`` of number inputs;
* anything else (mappings, unions, lists of scalars) is edited as one line of YAML.

:func:`apply_form` writes the edited values back into the nested mapping and :func:`validate_form` validates the
result with the *same* pydantic model the CLI uses, so the form can never accept what ``masc validate`` would
refuse. Problems come back as :class:`~masc.core.errors.Problem` objects whose ``location`` is the dotted field
path. Nothing here imports NiceGUI: the page only renders the specs.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Any, Literal

import yaml
from pydantic import BaseModel

from masc.core.errors import Problem, ScenarioError
from masc.scenario.base import ScenarioBase, parse_scenario

FieldKind = Literal["number", "integer", "boolean", "enum", "string", "yaml", "table", "matrix"]
Path_ = tuple[str | int, ...]

HIDDEN_FIELDS = {"kind"}
SCALAR_KINDS = {"number", "integer", "boolean", "enum", "string"}
COLUMN_SEP = "__"
"""Separator of flattened column keys (``state__x_m``); AG Grid reads dots in field names as nesting."""


@dataclass
class FieldSpec:
    """One input of the form (or one column of a table: then ``path`` is relative to the row)."""

    path: Path_
    kind: FieldKind
    title: str
    description: str = ""
    options: list[Any] = field(default_factory=list)
    minimum: float | None = None
    maximum: float | None = None
    nullable: bool = False
    columns: list[FieldSpec] = field(default_factory=list)
    item_default: dict[str, Any] = field(default_factory=dict)

    @property
    def key(self) -> str:
        """Dotted path as pydantic reports it (``leader.gain``, ``agents[0].x``)."""
        return location_of(self.path)

    @property
    def column_key(self) -> str:
        """Key of a table column (``state__x_m``)."""
        return COLUMN_SEP.join(str(p) for p in self.path)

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
        if isinstance(data, dict) and part not in data:
            data[part] = {}
        data = data[part]
    data[path[-1]] = value


def _resolve(schema: dict[str, Any], defs: dict[str, Any]) -> dict[str, Any]:
    """Follow ``$ref`` and single-element ``allOf`` (pydantic's way of attaching a description to a ref)."""
    for _ in range(20):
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


def _unwrap_optional(schema: dict[str, Any], defs: dict[str, Any]) -> tuple[dict[str, Any], bool, bool]:
    """(schema without ``| None``, nullable, is a union of several non-null types)."""
    schema = _resolve(schema, defs)
    if "anyOf" not in schema:
        return schema, False, False
    options = [_resolve(s, defs) for s in schema["anyOf"]]
    non_null = [s for s in options if s.get("type") != "null"]
    nullable = len(non_null) < len(options)
    if len(non_null) != 1:
        return schema, nullable, True
    inner = {**non_null[0], **{k: v for k, v in schema.items() if k not in {"anyOf", "default"}}}
    return _resolve(inner, defs), nullable, False


def _leaf_kind(schema: dict[str, Any]) -> FieldKind | None:
    if "enum" in schema or "const" in schema:
        return "enum"
    t = schema.get("type")
    if t in {"number", "integer", "boolean", "string"}:
        return t  # type: ignore[no-any-return]
    return None


def _leaf(schema: dict[str, Any], path: Path_, nullable: bool) -> FieldSpec | None:
    kind = _leaf_kind(schema)
    if kind is None:
        return None
    options = list(schema.get("enum", [schema["const"]] if "const" in schema else []))
    low = schema.get("minimum", schema.get("exclusiveMinimum"))
    high = schema.get("maximum", schema.get("exclusiveMaximum"))
    return FieldSpec(path, kind, str(path[-1]), str(schema.get("description", "")), options, low, high, nullable)


def _columns(item: dict[str, Any], defs: dict[str, Any], prefix: Path_ = (), depth: int = 0) -> list[FieldSpec] | None:
    """Columns of a table whose rows follow ``item`` (an object schema), or None when it is not flat enough."""
    if item.get("type") != "object" or "properties" not in item:
        return None
    cols: list[FieldSpec] = []
    for name, sub in item["properties"].items():
        s, nullable, union = _unwrap_optional(sub, defs)
        if union:
            return None
        if s.get("type") == "object" and "properties" in s and depth == 0:
            nested = _columns(s, defs, (*prefix, name), depth + 1)
            if nested is None:
                return None
            cols += nested
            continue
        leaf = _leaf(s, (*prefix, name), nullable)
        if leaf is None:
            return None
        cols.append(leaf)
    return cols


def _is_matrix(schema: dict[str, Any], value: Any, defs: dict[str, Any]) -> bool:
    if schema.get("type") != "array" or not isinstance(value, list) or not value:
        return False
    if not all(isinstance(r, list) and r and all(isinstance(x, int | float) for x in r) for r in value):
        return False
    rows = _resolve(schema.get("items") or (schema.get("prefixItems") or [{}])[0], defs)
    return rows.get("type") == "array"


def _walk(schema: dict[str, Any], value: Any, path: Path_, defs: dict[str, Any], out: list[FieldSpec]) -> None:
    title = str(path[-1]) if path else ""
    raw = _resolve(schema, defs)
    desc = str(raw.get("description", ""))
    schema, nullable, union = _unwrap_optional(schema, defs)
    desc = desc or str(schema.get("description", ""))
    if union:
        out.append(FieldSpec(path, "yaml", title, desc, nullable=nullable))
        return
    if schema.get("type") == "object" and "properties" in schema and isinstance(value, dict):
        for name, sub in schema["properties"].items():
            if not path and name in HIDDEN_FIELDS:
                continue
            if name in value:
                _walk(sub, value[name], (*path, name), defs, out)
        return
    if schema.get("type") == "array" and isinstance(value, list):
        if _is_matrix(schema, value, defs):
            out.append(FieldSpec(path, "matrix", title, desc, nullable=nullable))
            return
        item = _resolve(schema.get("items", {}), defs)
        cols = _columns(item, defs)
        if cols is not None and all(isinstance(v, dict) for v in value):
            out.append(
                FieldSpec(
                    path,
                    "table",
                    title,
                    desc,
                    nullable=nullable,
                    columns=cols,
                    item_default=copy.deepcopy(value[-1]) if value else {},
                )
            )
            return
    leaf = _leaf(schema, path, nullable)
    if leaf is None or (value is None and not nullable and leaf.kind != "string"):
        out.append(FieldSpec(path, "yaml", title, desc, nullable=nullable))
        return
    leaf.description = desc
    out.append(leaf)


def form_fields(model: type[BaseModel], values: dict[str, Any]) -> list[FieldSpec]:
    """The form of ``model`` for the current ``values`` (``model_dump(mode="json")`` of a scenario)."""
    schema = model.model_json_schema()
    out: list[FieldSpec] = []
    _walk(schema, values, (), schema.get("$defs", {}), out)
    return out


def _cell_display(col: FieldSpec, row: dict[str, Any]) -> Any:
    try:
        v = get_path(row, col.path)
    except (KeyError, TypeError, IndexError):
        return None
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    return v


def display_value(spec: FieldSpec, value: Any) -> Any:
    """The value as its input shows it: YAML text, table rows (flat dicts), matrix (list of lists) or scalar."""
    if spec.kind == "yaml":
        return yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=10_000).strip()
    if spec.kind == "table":
        return [{c.column_key: _cell_display(c, row) for c in spec.columns} for row in value or []]
    if spec.kind == "matrix":
        return [list(r) for r in value]
    if spec.kind in {"number", "integer"} and isinstance(value, float) and not math.isfinite(value):
        return str(value)  # shown as text: 'inf'
    return value


def _number(raw: Any, integer: bool) -> float | int:
    if isinstance(raw, bool):
        raise ValueError(f"expected a number, got {raw!r}")
    if isinstance(raw, str):
        text = raw.strip()
        try:
            value: float = float(text)
        except ValueError:
            raise ValueError(f"expected a number, got {raw!r}") from None
    else:
        value = float(raw)
    if integer:
        if not value.is_integer():
            raise ValueError(f"expected a whole number, got {raw!r}")
        return int(value)
    return value


def parse_scalar(spec: FieldSpec, raw: Any) -> Any:
    """One input's raw value back to data; raises ValueError with a reason."""
    if spec.kind == "string":
        if (raw is None or raw == "") and spec.nullable:
            return None
        return "" if raw is None else str(raw)
    if raw is None or (isinstance(raw, str) and not raw.strip()):
        return None
    if spec.kind in {"number", "integer"}:
        return _number(raw, spec.kind == "integer")
    if spec.kind == "boolean" and isinstance(raw, str):
        low = raw.strip().lower()
        if low in {"true", "yes", "1"}:
            return True
        if low in {"false", "no", "0"}:
            return False
        raise ValueError(f"expected true or false, got {raw!r}")
    return raw


def parse_input(spec: FieldSpec, raw: Any) -> Any:
    """An input's raw value back to data; raises ValueError with a reason (cells named ``[row].column``)."""
    if spec.kind == "yaml":
        text = "" if raw is None else str(raw)
        if not text.strip():
            return None
        try:
            return yaml.safe_load(text)
        except yaml.YAMLError as err:
            raise ValueError(f"YAML syntax error: {getattr(err, 'problem', None) or err}") from None
    if spec.kind == "table":
        rows: list[dict[str, Any]] = []
        for i, flat in enumerate(raw or []):
            row: dict[str, Any] = {}
            for col in spec.columns:
                try:
                    set_path(row, col.path, parse_scalar(col, flat.get(col.column_key)))
                except ValueError as err:
                    raise ValueError(f"row {i + 1}, {col.key}: {err}") from None
            rows.append(row)
        return rows
    if spec.kind == "matrix":
        try:
            return [[_number(x, False) for x in r] for r in raw]
        except (TypeError, ValueError) as err:
            raise ValueError(f"matrix entry: {err}") from None
    return parse_scalar(spec, raw)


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
