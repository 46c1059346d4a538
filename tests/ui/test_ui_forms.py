"""The parameter form generated from a scenario's JSON schema, validated by the same pydantic model."""

from __future__ import annotations

from ui_toy_toolbox import ToyScenario

from masc.ui import forms


def _form() -> tuple[dict[str, object], list[forms.FieldSpec]]:
    values = ToyScenario().model_dump(mode="json")
    return values, forms.form_fields(ToyScenario, values)


def test_fields_follow_the_schema() -> None:
    _, fields = _form()
    kinds = {f.key: f.kind for f in fields}
    assert "kind" not in kinds
    assert kinds == {
        "name": "string",
        "seed": "integer",
        "n_agents": "integer",
        "steps": "integer",
        "gain": "number",
        "mode": "enum",
        "goal_m": "yaml",
        "wind.speed_m_s": "number",
        "wind.heading_deg": "number",
        "mix": "matrix",
        "obstacles": "table",
    }
    by_key = {f.key: f for f in fields}
    assert by_key["mode"].options == ["direct", "spiral"]
    assert by_key["wind.speed_m_s"].maximum == 30 and by_key["wind.speed_m_s"].group == "wind"
    assert by_key["n_agents"].description == "Number of agents"


def test_unchanged_form_gives_the_same_scenario() -> None:
    values, fields = _form()
    raw = {f.key: forms.display_value(f, forms.get_path(values, f.path)) for f in fields}
    scenario, problems = forms.validate_form(ToyScenario, values, fields, raw)
    assert problems == [] and scenario == ToyScenario()


def test_edits_are_applied_and_validated() -> None:
    values, fields = _form()
    scenario, problems = forms.validate_form(
        ToyScenario, values, fields, {"n_agents": 7.0, "goal_m": "[1, 2]", "wind.speed_m_s": 5, "mode": "spiral"}
    )
    assert problems == []
    assert isinstance(scenario, ToyScenario)
    assert scenario.n_agents == 7 and scenario.goal_m == [1.0, 2.0] and scenario.wind.speed_m_s == 5
    assert scenario.mode == "spiral"


def test_bad_values_name_their_field() -> None:
    values, fields = _form()
    scenario, problems = forms.validate_form(ToyScenario, values, fields, {"wind.speed_m_s": 99, "n_agents": 0})
    assert scenario is None
    locs = {p.location for p in problems}
    assert locs == {"wind.speed_m_s", "n_agents"}
    by_field = forms.problems_by_field(fields, problems)
    assert "less than or equal to 30" in by_field["wind.speed_m_s"][0]


def test_yaml_syntax_error_and_wrong_shape() -> None:
    values, fields = _form()
    _, problems = forms.validate_form(ToyScenario, values, fields, {"goal_m": "[1, 2"})
    assert [p.location for p in problems] == ["goal_m"] and "YAML syntax error" in problems[0].reason
    _, problems = forms.validate_form(ToyScenario, values, fields, {"goal_m": "[1, 2, 3]"})
    assert problems and problems[0].location == "goal_m"
    by_field = forms.problems_by_field(fields, problems)
    assert list(by_field) == ["goal_m"]


def test_table_and_matrix_fields() -> None:
    values, fields = _form()
    by_key = {f.key: f for f in fields}
    table = by_key["obstacles"]
    assert [c.column_key for c in table.columns] == ["x_m", "y_m", "radius_m", "label"]
    rows = forms.display_value(table, values["obstacles"])
    assert rows == [{"x_m": 10.0, "y_m": 10.0, "radius_m": 5.0, "label": None}]
    rows = [*rows, {"x_m": "3", "y_m": 4, "radius_m": 2, "label": ""}]
    scenario, problems = forms.validate_form(ToyScenario, values, fields, {"obstacles": rows, "mix": [[2, 0], [0, 1]]})
    assert problems == [] and isinstance(scenario, ToyScenario)
    assert scenario.obstacles[1].x_m == 3.0 and scenario.obstacles[1].label is None
    assert scenario.mix == [[2.0, 0.0], [0.0, 1.0]]
    _, problems = forms.validate_form(ToyScenario, values, fields, {"obstacles": [{"x_m": "abc", "radius_m": 1}]})
    assert problems[0].location == "obstacles" and "row 1, x_m: expected a number" in problems[0].reason
    _, problems = forms.validate_form(
        ToyScenario, values, fields, {"obstacles": [{"x_m": 1, "y_m": 0, "radius_m": -1}]}
    )
    assert problems[0].location == "obstacles[0].radius_m"
    assert forms.problems_by_field(fields, problems) == {
        "obstacles": ["obstacles[0].radius_m: Input should be greater than 0"]
    }


def test_infinite_number_is_shown_as_text_and_read_back() -> None:
    spec = forms.FieldSpec(("range_m",), "number", "range_m")
    assert forms.display_value(spec, float("inf")) == "inf"
    assert forms.parse_input(spec, "inf") == float("inf")
    assert forms.parse_input(spec, " 12.5 ") == 12.5
